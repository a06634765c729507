/* symmetry.c - plotting the symmetric copies of one octant / quadrant. */
#include "algo.h"

void lab_plot8(struct lab_pixels *px, int xc, int yc, int x, int y, int step, int color)
{
    lab_plot(px, xc + x, yc + y, step, color);
    lab_plot(px, xc + y, yc + x, step, color);
    lab_plot(px, xc - y, yc + x, step, color);
    lab_plot(px, xc - x, yc + y, step, color);
    lab_plot(px, xc - x, yc - y, step, color);
    lab_plot(px, xc - y, yc - x, step, color);
    lab_plot(px, xc + y, yc - x, step, color);
    lab_plot(px, xc + x, yc - y, step, color);
}

void lab_plot4(struct lab_pixels *px, int xc, int yc, int x, int y, int step, int color)
{
    lab_plot(px, xc + x, yc + y, step, color);
    lab_plot(px, xc - x, yc + y, step, color);
    lab_plot(px, xc - x, yc - y, step, color);
    lab_plot(px, xc + x, yc - y, step, color);
}

int lab_ellipse_degenerate(struct lab_result *r, int xc, int yc, int rx, int ry, int color)
{
    if (rx != 0 && ry != 0)
        return 0;
    lab_trace_note(&r->trace, "rx or ry is 0: the ellipse is the segment along the other axis");
    lab_trace_header(&r->trace, "k|x|y");
    int k = 0;
    if (rx == 0)
        for (int y = ry; y >= 0; y--, k++) {
            lab_trace_row(&r->trace, "%d|0|%d", k, y);
            lab_plot4(&r->pixels, xc, yc, 0, y, k, color);
        }
    else
        for (int x = 0; x <= rx; x++, k++) {
            lab_trace_row(&r->trace, "%d|%d|0", k, x);
            lab_plot4(&r->pixels, xc, yc, x, 0, k, color);
        }
    return 1;
}

const char *lab_next_octant(char *buf, size_t len, int x, int y)
{
    if (x > y)
        snprintf(buf, len, "- (x > y)");
    else
        snprintf(buf, len, "(%d,%d)", x, y);
    return buf;
}
