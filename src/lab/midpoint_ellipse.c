/*
 * midpoint_ellipse.c - syllabus extra: the midpoint ellipse algorithm.
 *
 * f(x,y) = ry^2 x^2 + rx^2 y^2 - rx^2 ry^2 is < 0 inside, > 0 outside.
 * One quadrant is computed, four are plotted. Region 1 (slope magnitude < 1,
 * i.e. 2 ry^2 x < 2 rx^2 y): x steps, p1 = f at the midpoint (x+1, y-1/2).
 * Region 2: y steps, p2 = f at (x+1/2, y-1). The parameters have quarters
 * and halves in them, so the code keeps P = 4p (exact integers, 64 bits)
 * and the trace shows p = P/4, the textbook's values.
 *   p1_0 = ry^2 - rx^2 ry + rx^2/4
 *   p1 < 0: x+1,       p1 += 2ry^2 x' + ry^2
 *   else:   x+1, y-1,  p1 += 2ry^2 x' - 2rx^2 y' + ry^2        (x', y' new)
 *   p2_0 = ry^2 (x + 1/2)^2 + rx^2 (y - 1)^2 - rx^2 ry^2
 *   p2 > 0: y-1,       p2 += -2rx^2 y' + rx^2
 *   else:   y-1, x+1,  p2 += 2ry^2 x' - 2rx^2 y' + rx^2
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
    long long rx2 = rx * rx, ry2 = ry * ry;
    r->ideal = (struct lab_shape){ .kind = LAB_SHAPE_ELLIPSE, .cx = xc, .cy = yc, .rx = (double)rx,
                                   .ry = (double)ry };
    long long x = 0, y = ry;
    int k = 0;
    if (lab_ellipse_degenerate(r, xc, yc, (int)rx, (int)ry, 14))
        return 0;
    long long P = 4 * ry2 - 4 * rx2 * ry + rx2; /* 4 * p1_0 */
    lab_trace_note(&r->trace, "Region 1: p1_0 = ry^2 - rx^2 ry + rx^2/4 = %g", P / 4.0);
    lab_trace_header(&r->trace, "k|x|y|p1|2ry^2x|2rx^2y|(xk+1,yk+1)");
    while (2 * ry2 * x < 2 * rx2 * y) {
        lab_trace_row(&r->trace, "%d|%lld|%lld|%g|%lld|%lld|(%lld,%lld)", k, x, y, P / 4.0, 2 * ry2 * x,
                      2 * rx2 * y, x + 1, P < 0 ? y : y - 1);
        lab_plot4(&r->pixels, xc, yc, (int)x, (int)y, k, 14 /* YELLOW */);
        k++;
        x++;
        if (P < 0) {
            P += 4 * (2 * ry2 * x + ry2);
        } else {
            y--;
            P += 4 * (2 * ry2 * x - 2 * rx2 * y + ry2);
        }
    }
    /* 4 * p2_0 = ry^2 (2x+1)^2 + 4 rx^2 (y-1)^2 - 4 rx^2 ry^2 */
    P = ry2 * (2 * x + 1) * (2 * x + 1) + 4 * rx2 * (y - 1) * (y - 1) - 4 * rx2 * ry2;
    lab_trace_note(&r->trace, "Region 2 from (%lld,%lld): p2_0 = ry^2(x+1/2)^2 + rx^2(y-1)^2 - rx^2ry^2 = %g",
                   x, y, P / 4.0);
    lab_trace_header(&r->trace, "k|x|y|p2|2ry^2x|2rx^2y|(xk+1,yk+1)");
    for (;;) {
        lab_plot4(&r->pixels, xc, yc, (int)x, (int)y, k, 14);
        if (y == 0) {
            lab_trace_row(&r->trace, "%d|%lld|%lld|-|%lld|%lld|-", k, x, y, 2 * ry2 * x, 2 * rx2 * y);
            break;
        }
        lab_trace_row(&r->trace, "%d|%lld|%lld|%g|%lld|%lld|(%lld,%lld)", k, x, y, P / 4.0, 2 * ry2 * x,
                      2 * rx2 * y, P > 0 ? x : x + 1, y - 1);
        k++;
        y--;
        if (P > 0) {
            P += 4 * (-2 * rx2 * y + rx2);
        } else {
            x++;
            P += 4 * (2 * ry2 * x - 2 * rx2 * y + rx2);
        }
    }
    return 0;
}

static const struct lab_qa pre[] = {
    { "Why does the midpoint ellipse algorithm have two regions?",
      "In region 1 the slope magnitude is below 1, so x changes faster and must step by 1; in "
      "region 2 y changes faster. The switch is where 2 ry^2 x >= 2 rx^2 y (slope -1)." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "Which symmetry does an ellipse have?",
      "Four-fold only (about its two axes): (+-x, +-y). Unlike a circle, (y, x) is not on it, "
      "so a whole quadrant has to be computed." },
    { NULL, NULL }
};

const struct lab_module lab_module_midpoint_ellipse = {
    .name = "midpoint-ellipse",
    .number = "S4",
    .title = "Midpoint ellipse algorithm (syllabus)",
    .aim = "Draw an ellipse with the midpoint method in two regions, one quadrant computed.",
    .method = "Region 1 from (0, ry) while 2ry^2x < 2rx^2y: x += 1, y drops when p1 >= 0. Region 2 "
              "until y = 0: y -= 1, x grows when p2 <= 0. Plot the four symmetric points each time.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
    .compare_with = "bresenham-ellipse",
};
