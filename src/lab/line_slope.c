/*
 * line_slope.c - Experiment 1: line from the slope-intercept equation y = mx + b.
 *
 * With m = dy/dx and b = y1 - m*x1 the line is y = m*x + b. Stepping x by 1
 * and rounding y leaves gaps when |m| > 1, so for steep lines we step y by 1
 * and solve the same equation for x: x = (y - b)/m. A vertical line (dx = 0)
 * has no slope at all: it is x = x1 for every y, handled before any
 * division. Both end points equal: one pixel.
 */
#include <math.h>
#include <stdlib.h>

#include "algo.h"
#include "views.h"

static const struct lab_param params[] = {
    /* The manual's example y = 2x + 3: from its intercept (0,3) to x = 4. */
    LAB_LINE_PARAMS("0", "3", "4", "11"),
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    int x1 = lab_int(a, "x1"), y1 = lab_int(a, "y1");
    int x2 = lab_int(a, "x2"), y2 = lab_int(a, "y2");
    int dx = x2 - x1, dy = y2 - y1;
    r->ideal = (struct lab_shape){ .kind = LAB_SHAPE_LINE, .x1 = x1, .y1 = y1, .x2 = x2, .y2 = y2 };

    if (dx == 0) {
        /* Vertical (or a single point): the equation x = x1. */
        int step = dy >= 0 ? 1 : -1;
        lab_trace_note(&r->trace, "dx = 0: vertical line, slope undefined; x = %d for every y", x1);
        lab_trace_header(&r->trace, "k|y|x|plot x|plot y");
        for (int k = 0, y = y1;; k++, y += step) {
            lab_trace_row(&r->trace, "%d|%d|%d|%d|%d", k, y, x1, x1, y);
            lab_plot(&r->pixels, x1, y, k, 13 /* LIGHTMAGENTA */);
            if (y == y2)
                break;
        }
        return 0;
    }
    double m = (double)dy / dx;
    double b = y1 - m * x1;
    lab_trace_note(&r->trace, "m = dy/dx = %d/%d = %.4f, b = y1 - m*x1 = %.4f", dy, dx, m, b);
    if (abs(dy) <= abs(dx)) {
        /* |m| <= 1: one pixel per column. */
        int step = dx > 0 ? 1 : -1;
        lab_trace_note(&r->trace, "|m| <= 1: x steps by %d, y = m*x + b", step);
        lab_trace_header(&r->trace, "k|x|y = mx+b|plot x|plot y");
        for (int k = 0, x = x1;; k++, x += step) {
            double y = m * x + b;
            if (x == x2)
                y = y2; /* exact at the end point, whatever the rounding of m */
            lab_trace_row(&r->trace, "%d|%d|%.3f|%d|%d", k, x, y, x, lab_iround(y));
            lab_plot(&r->pixels, x, lab_iround(y), k, 13);
            if (x == x2)
                break;
        }
    } else {
        /* |m| > 1 (so m != 0): one pixel per row, x = (y - b)/m. */
        int step = dy > 0 ? 1 : -1;
        lab_trace_note(&r->trace, "|m| > 1: y steps by %d, x = (y - b)/m", step);
        lab_trace_header(&r->trace, "k|y|x = (y-b)/m|plot x|plot y");
        for (int k = 0, y = y1;; k++, y += step) {
            double x = (y - b) / m;
            if (y == y2)
                x = x2;
            lab_trace_row(&r->trace, "%d|%d|%.3f|%d|%d", k, y, x, lab_iround(x), y);
            lab_plot(&r->pixels, lab_iround(x), y, k, 13);
            if (y == y2)
                break;
        }
    }
    return 0;
}

static const struct lab_qa pre[] = {
    { "What is the slope?",
      "The steepness of the line: m = (y2 - y1)/(x2 - x1), the change in y for a unit change "
      "in x. It is undefined for a vertical line (x2 = x1)." },
    { "What is the advantage of using slope intercept equations?",
      "It is the most direct method: each pixel comes straight from y = mx + b, with no "
      "accumulated error, and it is easy to understand and to check by hand." },
    { "What is the slope intercept form of the equation of the line?",
      "y = mx + b, where m is the slope and b the y-intercept (the line meets the y axis at (0, b))." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "How to implement this experiment in Linux?",
      "With barebgi: the same graphics.h calls (initgraph, putpixel, getch) build unchanged; "
      "bgicc -r prog.c builds ./prog and runs it on the console (as Turbo C's Ctrl+F9; "
      "or cc prog.c $(pkg-config --cflags --libs barebgi) -o prog); bgilab run line-slope shows this one." },
    { "What are the challenges to face in this experiment?",
      "Floating-point multiplication per pixel (slow), gaps when |m| > 1 unless one steps along "
      "y instead, a division by zero for vertical lines, and end points that must be ordered." },
    { "How do you find the equation of a line with two coordinates?",
      "m = (y2 - y1)/(x2 - x1), then b = y1 - m*x1; the line is y = mx + b (or x = x1 if x1 = x2)." },
    { NULL, NULL }
};

const struct lab_module lab_module_line_slope = {
    .name = "line-slope",
    .number = "1",
    .title = "Line by the slope-intercept equation",
    .aim = "Draw a line between two points from its equation y = mx + b, for every slope.",
    .method = "m = dy/dx, b = y1 - m*x1. If |m| <= 1 step x by 1 and plot (x, round(mx + b)); "
              "otherwise step y by 1 and plot (round((y - b)/m), y). dx = 0 is the vertical line x = x1.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
    .compare_with = "dda-line",
};
