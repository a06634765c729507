/* draw_util.c - small drawing helpers every scene uses. */
#include <graphics.h>

#include "lab.h"
#include "views.h"

void lab_caption(const struct lab_module *m)
{
    char buf[160];
    snprintf(buf, sizeof buf, "Experiment %s: %s", m->number, m->title);
    /* The text scale of the views (lab_text_scale), so the bar is as high as
     * lab_frame's top says. */
    int s = lab_text_scale(getmaxx() + 1, getmaxy() + 1);
    setcolor(WHITE);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, s);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    outtextxy(8 * s, 6 * s, buf);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    setcolor(DARKGRAY);
    line(0, 18 * s, getmaxx(), 18 * s);
}

void lab_label(int x, int y, int color, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    int old = getcolor();
    setcolor(color);
    outtextxy(x, y, buf);
    setcolor(old);
}

void lab_axes(int ox, int oy)
{
    setcolor(DARKGRAY);
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    line(0, oy, getmaxx(), oy);
    line(ox, 20, ox, getmaxy());
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    lab_label(getmaxx() - 10, oy + 4, DARKGRAY, "x");
    lab_label(ox + 4, 24, DARKGRAY, "y");
}

int lab_sx(int ox, double x)
{
    return lab_iround(ox + x);
}

int lab_sy(int oy, double y)
{
    return lab_iround(oy - y);
}

void lab_poly(int ox, int oy, int n, const double *xy, int color)
{
    if (n < 1)
        return;
    setcolor(color);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        line(lab_sx(ox, xy[2 * i]), lab_sy(oy, xy[2 * i + 1]), lab_sx(ox, xy[2 * j]),
             lab_sy(oy, xy[2 * j + 1]));
    }
}
