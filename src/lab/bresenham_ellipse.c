/*
 * bresenham_ellipse.c - syllabus extra: Bresenham's ellipse algorithm.
 *
 * As Bresenham's circle, but with f(x,y) = ry^2 x^2 + rx^2 y^2 - rx^2 ry^2:
 * of the two candidates the one with the smaller |f| is chosen, which is
 * the sign test on the sum of both errors.
 * Region 1 (x steps, 2 ry^2 x < 2 rx^2 y): candidates (x+1, y), (x+1, y-1),
 *   d = f(x+1, y) + f(x+1, y-1);   d < 0 keeps y.
 *   keep y:  d += 2 ry^2 (2x + 3)
 *   y - 1:   d += 2 ry^2 (2x + 3) - 4 rx^2 (y - 1)
 * Region 2 (y steps down to 0): candidates (x, y-1), (x+1, y-1),
 *   e = f(x, y-1) + f(x+1, y-1);   e > 0 keeps x.
 *   keep x:  e += -2 rx^2 (2y - 3)
 *   x + 1:   e += -2 rx^2 (2y - 3) + 4 ry^2 (x + 1)
 * (x, y: values before the step). Integers only, 64 bits.
 */
#include "algo.h"
#include "views.h"

static const struct lab_param params[] = {
    { "xc", LAB_INT, -10000, 10000, "0", NULL, "centre x", 0, 0 },
    { "yc", LAB_INT, -10000, 10000, "0", NULL, "centre y", 0, 0 },
    { "rx", LAB_INT, 0, 2000, "8", NULL, "semi-axis along x", 0, 0 },
    { "ry", LAB_INT, 0, 2000, "6", NULL, "semi-axis along y", 0, 0 },
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    int xc = lab_int(a, "xc"), yc = lab_int(a, "yc");
    long long rx = lab_int(a, "rx"), ry = lab_int(a, "ry");
    long long a2 = rx * rx, b2 = ry * ry;
    r->ideal = (struct lab_shape){ .kind = LAB_SHAPE_ELLIPSE, .cx = xc, .cy = yc, .rx = (double)rx,
                                   .ry = (double)ry };
    if (lab_ellipse_degenerate(r, xc, yc, (int)rx, (int)ry, 10))
        return 0;
    long long x = 0, y = ry;
    int k = 0;
    /* d = f(1, ry) + f(1, ry-1) = 2 b2 + a2 (ry^2 + (ry-1)^2) - 2 a2 b2 */
    long long d = 2 * b2 + a2 * (y * y + (y - 1) * (y - 1)) - 2 * a2 * b2;
    lab_trace_note(&r->trace, "Region 1: d0 = f(1,ry) + f(1,ry-1) = %lld", d);
    lab_trace_header(&r->trace, "k|x|y|d|choice|(xk+1,yk+1)");
    while (b2 * x < a2 * y) {
        lab_plot4(&r->pixels, xc, yc, (int)x, (int)y, k, 10 /* LIGHTGREEN */);
        lab_trace_row(&r->trace, "%d|%lld|%lld|%lld|%s|(%lld,%lld)", k, x, y, d, d < 0 ? "keep y" : "y-1", x + 1,
                      d < 0 ? y : y - 1);
        if (d < 0) {
            d += 2 * b2 * (2 * x + 3);
        } else {
            d += 2 * b2 * (2 * x + 3) - 4 * a2 * (y - 1);
            y--;
        }
        x++;
        k++;
    }
    /* e = f(x, y-1) + f(x+1, y-1) */
    long long e = b2 * (x * x + (x + 1) * (x + 1)) + 2 * a2 * (y - 1) * (y - 1) - 2 * a2 * b2;
    lab_trace_note(&r->trace, "Region 2 from (%lld,%lld): e0 = f(x,y-1) + f(x+1,y-1) = %lld", x, y, e);
    lab_trace_header(&r->trace, "k|x|y|e|choice|(xk+1,yk+1)");
    for (;;) {
        lab_plot4(&r->pixels, xc, yc, (int)x, (int)y, k, 10);
        if (y <= 0) {
            lab_trace_row(&r->trace, "%d|%lld|%lld|-|end|-", k, x, y);
            break;
        }
        lab_trace_row(&r->trace, "%d|%lld|%lld|%lld|%s|(%lld,%lld)", k, x, y, e, e > 0 ? "keep x" : "x+1",
                      e > 0 ? x : x + 1, y - 1);
        if (e > 0) {
            e += -2 * a2 * (2 * y - 3);
        } else {
            e += -2 * a2 * (2 * y - 3) + 4 * b2 * (x + 1);
            x++;
        }
        y--;
        k++;
    }
    return 0;
}

static const struct lab_qa pre[] = {
    { "How does Bresenham's ellipse differ from the midpoint ellipse?",
      "Both step one quadrant in two regions. Bresenham's picks the candidate with the smaller "
      "residual |f|, f = ry^2 x^2 + rx^2 y^2 - rx^2 ry^2 (the sign of the sum of both f's); the "
      "midpoint method tests the sign of f at the midpoint between them. For an ellipse |f| is "
      "not proportional to the distance from the curve (it grows faster along the longer axis), "
      "so the smaller |f| is not always the nearer pixel, and the two tests disagree often: for "
      "semi-axes 1..20 in 82 of the 400 pairs, e.g. rx 13, ry 4 gives 12 different pixels "
      "(bgilab compare bresenham-ellipse midpoint-ellipse --rx 13 --ry 4)." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "Why 64-bit integers?",
      "rx^2 ry^2 grows with the fourth power of the size: for radii of a few thousand it no "
      "longer fits in 32 bits." },
    { NULL, NULL }
};

const struct lab_module lab_module_bresenham_ellipse = {
    .name = "bresenham-ellipse",
    .number = "S2",
    .title = "Bresenham's ellipse algorithm (syllabus)",
    .aim = "Draw an ellipse choosing, at each step, the candidate pixel with the smaller |f(x, y)| "
           "(the residual of the ellipse equation, not the distance to the curve).",
    .method = "Region 1 (x steps while ry^2 x < rx^2 y): d = f(x+1,y) + f(x+1,y-1), d < 0 keeps y. "
              "Region 2 (y steps to 0): e = f(x,y-1) + f(x+1,y-1), e > 0 keeps x. Plot 4 symmetric points.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
    .compare_with = "midpoint-ellipse",
};
