/*
 * bresenham_line.c - Experiment 3: Bresenham's line algorithm, all octants.
 *
 * Integers only. Step along the major axis (the one with the larger
 * difference); the decision parameter p tells whether the minor coordinate
 * also steps. For the major axis x (|dy| <= |dx|), with dx, dy made
 * positive:  p0 = 2dy - dx;  p < 0: keep y, p += 2dy;  p >= 0: step y,
 * p += 2dy - 2dx. The steep case swaps the roles of x and y; sx, sy = +-1
 * carry the direction, so the same loop draws all eight octants.
 */
#include <stdlib.h>

#include "algo.h"
#include "views.h"

static const struct lab_param params[] = {
    LAB_LINE_PARAMS("0", "0", "3", "4"), /* the manual's question: (0,0) to (3,4) */
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    int x1 = lab_int(a, "x1"), y1 = lab_int(a, "y1");
    int x2 = lab_int(a, "x2"), y2 = lab_int(a, "y2");
    long dx = labs((long)x2 - x1), dy = labs((long)y2 - y1);
    int sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
    int steep = dy > dx;
    long major = steep ? dy : dx, minor = steep ? dx : dy;
    r->ideal = (struct lab_shape){ .kind = LAB_SHAPE_LINE, .x1 = x1, .y1 = y1, .x2 = x2, .y2 = y2 };

    lab_trace_note(&r->trace, "dx = %ld, dy = %ld: %s axis is the major one, steps of %+d and %+d",
                   dx, dy, steep ? "y" : "x", sx, sy);
    lab_trace_note(&r->trace, "p0 = 2*%s - %s = %ld; p < 0: add %ld; p >= 0: add %ld and step %s",
                   steep ? "dx" : "dy", steep ? "dy" : "dx", 2 * minor - major, 2 * minor,
                   2 * minor - 2 * major, steep ? "x" : "y");
    lab_trace_header(&r->trace, "k|x|y|p|choice|(xk+1,yk+1)");

    long p = 2 * minor - major;
    int x = x1, y = y1;
    for (long k = 0; k <= major; k++) {
        lab_plot(&r->pixels, x, y, (int)k, 10 /* LIGHTGREEN */);
        if (k == major) {
            lab_trace_row(&r->trace, "%ld|%d|%d|-|end|-", k, x, y);
            break;
        }
        /* The decision: p < 0 keeps the minor coordinate, p >= 0 steps it too. */
        int step_minor = p >= 0;
        int nx = steep ? x + (step_minor ? sx : 0) : x + sx;
        int ny = steep ? y + sy : y + (step_minor ? sy : 0);
        lab_trace_row(&r->trace, "%ld|%d|%d|%ld|%s|(%d,%d)", k, x, y, p,
                      step_minor ? "both" : steep ? "y only" : "x only", nx, ny);
        p += step_minor ? 2 * minor - 2 * major : 2 * minor;
        if (steep) {
            y += sy;
            x += step_minor ? sx : 0;
        } else {
            x += sx;
            y += step_minor ? sy : 0;
        }
    }
    return 0;
}

static const struct lab_qa pre[] = {
    { "Explain Bresenham's algorithm.",
      "It steps one pixel at a time along the major axis and keeps an integer decision "
      "parameter p, proportional to the distance between the true line and the midpoint of the "
      "two candidate pixels. The sign of p chooses the pixel; p is updated by adding 2dy or "
      "2dy - 2dx, so only integer additions are needed." },
    { "How do you compare DDA and Bresenham's line algorithm?",
      "DDA adds floating-point increments and rounds each time (slower, rounding error "
      "accumulates); Bresenham uses integer additions and a sign test only, is exact, and "
      "produces the pixels nearest the line. Both step along the major axis." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "Apply Bresenham's algorithm from (0,0) to (3,4).",
      "dx = 3, dy = 4: y is the major axis, p0 = 2*3 - 4 = 2. k0 (0,0) p=2 -> x+1, p=0; "
      "k1 (1,1) p=0 -> x+1, p=-2; k2 (2,2) p=-2 -> keep x, p=4; k3 (2,3) p=4 -> x+1, p=2; k4 (3,4)." },
    { "What are the advantages of Bresenham's line drawing algorithm?",
      "Integer arithmetic only (addition, subtraction, shift), no rounding, no accumulated "
      "error, fast, suited to hardware; the chosen pixels are the ones closest to the line." },
    { NULL, NULL }
};

const struct lab_module lab_module_bresenham_line = {
    .name = "bresenham-line",
    .number = "3",
    .title = "Bresenham's line algorithm",
    .aim = "Draw a line with integer arithmetic only, in every octant, using the decision parameter.",
    .method = "dx = |x2-x1|, dy = |y2-y1|, sx, sy = direction. Major axis = larger difference. "
              "p = 2*minor - major; repeat major+1 times: plot; if p < 0 p += 2*minor, "
              "else step the minor axis and p += 2*minor - 2*major; step the major axis.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
    .compare_with = "dda-line",
};
