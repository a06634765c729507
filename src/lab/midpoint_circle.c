/*
 * midpoint_circle.c - Experiment 6: the midpoint circle algorithm.
 *
 * From (0, r), x steps by 1 while x <= y. The two candidates for the next
 * pixel are (x+1, y) and (x+1, y-1); the decision parameter is the circle
 * function f(x,y) = x^2 + y^2 - r^2 at the midpoint (x+1, y-1/2) between
 * them: p < 0 means the midpoint is inside, so y stays. p0 = 5/4 - r, and
 * since every increment is an integer the integer p0 = 1 - r has the same
 * sign at every step. p += 2x + 3 (keep y) or 2(x - y) + 5 (y - 1), with x
 * and y the values before the step.
 */
#include "algo.h"
#include "views.h"

static const struct lab_param params[] = {
    LAB_CIRCLE_PARAMS("0", "0", "10"),
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    int xc = lab_int(a, "xc"), yc = lab_int(a, "yc"), rad = lab_int(a, "r");
    r->ideal = (struct lab_shape){ .kind = LAB_SHAPE_ELLIPSE, .cx = xc, .cy = yc, .rx = rad, .ry = rad };
    lab_trace_note(&r->trace, "p0 = 1 - r = %d (5/4 - r rounded: same signs)", 1 - rad);
    lab_trace_header(&r->trace, "k|x|y|p|choice|(xk+1,yk+1)");
    int x = 0, y = rad, p = 1 - rad;
    char nb[48];
    for (int k = 0;; k++) {
        lab_plot8(&r->pixels, xc, yc, x, y, k, 14 /* YELLOW */);
        if (x + 1 > y) {
            lab_trace_row(&r->trace, "%d|%d|%d|%d|end|-", k, x, y, p);
            break;
        }
        if (p < 0) {
            lab_trace_row(&r->trace, "%d|%d|%d|%d|keep y|%s", k, x, y, p, lab_next_octant(nb, sizeof nb, x + 1, y));
            p += 2 * x + 3;
        } else {
            lab_trace_row(&r->trace, "%d|%d|%d|%d|y-1|%s", k, x, y, p, lab_next_octant(nb, sizeof nb, x + 1, y - 1));
            p += 2 * (x - y) + 5;
            y--;
        }
        x++;
        if (x > y)
            break; /* crossed 45 degrees: the mirror octant has this pixel */
    }
    return 0;
}

static const struct lab_qa pre[] = {
    { "Compare Bresenham's circle drawing and the midpoint circle algorithm.",
      "Same structure (one octant, x steps, y stays or drops, integers only). Midpoint tests the "
      "sign of the circle function at the midpoint between the candidates (p0 = 1 - r); "
      "Bresenham's sums the errors of both candidates (d0 = 3 - 2r). Here d = 2p + 1 at every "
      "step (d0 = 2 p0 + 1 and d's increments are twice p's), and p is an integer, so d < 0 "
      "exactly when p < 0: both choose the same pixels for every radius. The midpoint form "
      "generalises directly to ellipses and other conics, where the two no longer agree." },
    { "What is the application of circle generating algorithms?",
      "Circles and arcs in every 2D graphics library, CAD, plotters, fonts, pie charts, games." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What is a decision parameter in computer graphics?",
      "An integer (or real) quantity whose sign chooses between the candidate pixels at each "
      "step of an incremental algorithm; it is updated by simple additions instead of being "
      "recomputed from the equation." },
    { "Why is the midpoint circle algorithm so called?",
      "Because it evaluates the circle function at the midpoint between the two candidate pixels: "
      "its sign says on which side of the circle the midpoint lies, and so which candidate the "
      "circle passes closer to." },
    { NULL, NULL }
};

const struct lab_module lab_module_midpoint_circle = {
    .name = "midpoint-circle",
    .number = "6",
    .title = "Midpoint circle algorithm",
    .aim = "Draw a circle by testing the midpoint between candidate pixels, integers only.",
    .method = "x = 0, y = r, p = 1 - r. While x <= y: plot the 8 symmetric points; if p < 0 "
              "p += 2x + 3, else p += 2(x - y) + 5 and y -= 1; x += 1.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
    .compare_with = "bresenham-circle",
};
