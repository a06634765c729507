/*
 * bresenham_circle.c - Experiment 5: Bresenham's circle algorithm.
 *
 * From (0, r), x steps by 1 while x <= y (the octant from 90 to 45
 * degrees); y either stays or drops by one. With f(x,y) = x^2 + y^2 - r^2,
 * the decision d = f(x+1, y) + f(x+1, y-1) compares how far the two
 * candidates are from the circle: d < 0 keeps y, otherwise y - 1.
 * d0 = 3 - 2r, and d changes by 4x + 6 (keep y) or 4(x - y) + 10 (y - 1),
 * x and y being the values before the step. Integers only.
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
    lab_trace_note(&r->trace, "d0 = 3 - 2r = %d", 3 - 2 * rad);
    lab_trace_header(&r->trace, "k|x|y|d|choice|(xk+1,yk+1)");
    int x = 0, y = rad, d = 3 - 2 * rad;
    char nb[48];
    for (int k = 0; x <= y; k++) {
        lab_plot8(&r->pixels, xc, yc, x, y, k, 10 /* LIGHTGREEN */);
        if (x + 1 > y) {
            /* The next x would pass the 45 degree line: the octant is done. */
            lab_trace_row(&r->trace, "%d|%d|%d|%d|end|-", k, x, y, d);
            break;
        }
        if (d < 0) {
            lab_trace_row(&r->trace, "%d|%d|%d|%d|keep y|%s", k, x, y, d, lab_next_octant(nb, sizeof nb, x + 1, y));
            d += 4 * x + 6;
        } else {
            lab_trace_row(&r->trace, "%d|%d|%d|%d|y-1|%s", k, x, y, d, lab_next_octant(nb, sizeof nb, x + 1, y - 1));
            d += 4 * (x - y) + 10;
            y--;
        }
        x++;
        if (x > y) {
            /* The step crossed the 45 degree line; its pixel is the mirror of one we have. */
            break;
        }
    }
    return 0;
}

static const struct lab_qa pre[] = {
    { "What is the difference between Bresenham's circle drawing and the midpoint circle?",
      "Both step x and choose between y and y-1 with an integer parameter. Bresenham's compares "
      "the squared-distance errors of the two candidate pixels (d0 = 3 - 2r, increments 4x+6 and "
      "4(x-y)+10); the midpoint algorithm tests whether the midpoint between them is inside the "
      "circle (p0 = 1 - r, increments 2x+3 and 2(x-y)+5). With these start values they always choose "
      "the same pixels: d0 = 3 - 2r = 2 p0 + 1, and each increment of d is twice that of p "
      "(4x+6 = 2(2x+3), 4(x-y)+10 = 2(2(x-y)+5)), so d = 2p + 1 at every step. p is an integer, "
      "so d < 0 exactly when p < 0: the two tests agree every time (bgilab compare finds no "
      "difference for any radius)." },
    { "What is the symmetry concept of a circle?",
      "A circle centred at the origin is symmetric about both axes and both diagonals: (x,y) on it "
      "gives (+-x,+-y) and (+-y,+-x). Computing one octant (45 degrees) gives all eight." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What is the application of circle generating algorithms?",
      "Drawing circles and arcs in graphics libraries, CAD, plotters, fonts, user interfaces, "
      "games (round objects, radar screens), and as the base of ellipse and conic drawing." },
    { "What do you understand by a pixel?",
      "The smallest addressable element of a raster image: one sample on the regular grid, with "
      "a colour (here an index into the 16-colour palette)." },
    { NULL, NULL }
};

const struct lab_module lab_module_bresenham_circle = {
    .name = "bresenham-circle",
    .number = "5",
    .title = "Bresenham's circle algorithm",
    .aim = "Draw a circle with integer arithmetic, one octant computed and eight plotted.",
    .method = "x = 0, y = r, d = 3 - 2r. While x <= y: plot the 8 symmetric points; if d < 0 "
              "d += 4x + 6, else d += 4(x - y) + 10 and y -= 1; x += 1.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
    .compare_with = "midpoint-circle",
};
