/*
 * scanline_fill.c - Experiment 13: scan-line polygon filling with an edge
 * table and an active edge list.
 *
 * Pixel (x, y) is filled when its centre (x, y) is inside the polygon by
 * the even-odd rule. Each non-horizontal edge covers the scan lines
 * ymin <= y < ymax (half-open, so a vertex shared by two edges is counted
 * once, and horizontal edges, which cover none, are simply left out: no
 * division by zero). On scan line y the active edges' crossings x are
 * sorted and taken in pairs (xa, xb); the pixels xa <= x < xb are filled.
 * Moving to y + 1 adds 1/m = dx/dy to every crossing; the code keeps it as
 * the exact fraction x0 + num/dy, num += dx (the integer form of x += 1/m).
 * Vertices are rounded to whole pixels.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lab.h"
#include "views.h"

static const struct lab_param params[] = {
    { "points", LAB_POINTS, -200, 200, "2,2 14,5 10,14 7,8 2,12", NULL,
      "the polygon's vertices (whole pixels; y up in the grid view)", 3, LAB_MAX_POINTS },
};

struct edge {
    long ymin, ymax, x0, dx, dy; /* crossing at y: x0 + (y - ymin) dx/dy */
    long num;                    /* (y - ymin) * dx for the current scan line */
};

static long floor_div(long a, long b) /* b > 0 */
{
    long q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

static long ceil_div(long a, long b) /* b > 0 */
{
    return -floor_div(-a, b);
}

static int by_x(const void *pa, const void *pb)
{
    const struct edge *a = *(const struct edge *const *)pa, *b = *(const struct edge *const *)pb;
    /* Compare x0a + numa/dya with x0b + numb/dyb exactly. */
    long long l = ((long long)a->x0 * a->dy + a->num) * b->dy;
    long long r = ((long long)b->x0 * b->dy + b->num) * a->dy;
    return (l > r) - (l < r);
}

static int compute(const struct lab_args *a, struct lab_result *r)
{
    const double *xy;
    int n = lab_points(a, "points", &xy);
    struct edge et[LAB_MAX_POINTS];
    int ne = 0;
    long ylo = 0, yhi = 0;
    struct lab_trace *t = &r->trace;
    r->ideal.kind = LAB_SHAPE_POLYGON;
    r->ideal.n = n;
    for (int i = 0; i < n; i++) {
        r->ideal.xy[2 * i] = lab_iround(xy[2 * i]);
        r->ideal.xy[2 * i + 1] = lab_iround(xy[2 * i + 1]);
    }
    /* The edge table is set-up (shown at every step); step k is scan line k. */
    lab_trace_set_step(t, -1);
    lab_trace_note(t, "Edge table (horizontal edges left out):");
    lab_trace_header(t, "edge|ymin|ymax|x at ymin|1/m");
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        long x0 = lab_iround(xy[2 * i]), y0 = lab_iround(xy[2 * i + 1]);
        long x1 = lab_iround(xy[2 * j]), y1 = lab_iround(xy[2 * j + 1]);
        if (i == 0 || y0 < ylo)
            ylo = y0;
        if (i == 0 || y0 > yhi)
            yhi = y0;
        if (y0 == y1)
            continue;
        if (y0 > y1) {
            long tx = x0, ty = y0;
            x0 = x1, y0 = y1, x1 = tx, y1 = ty;
        }
        et[ne] = (struct edge){ y0, y1, x0, x1 - x0, y1 - y0, 0 };
        lab_trace_row(t, "%c%c|%ld|%ld|%ld|%.4f", 'A' + i % 26, 'A' + j % 26, y0, y1, x0, (double)(x1 - x0) / (y1 - y0));
        ne++;
    }
    lab_trace_note(t, "Scan lines: crossings of the active edges, sorted, filled in pairs xa <= x < xb");
    lab_trace_header(t, "y|active edge crossings|spans");
    struct edge *ael[LAB_MAX_POINTS];
    int k = 0;
    for (long y = ylo; y < yhi; y++, k++) {
        int na = 0;
        for (int e = 0; e < ne; e++)
            if (et[e].ymin <= y && y < et[e].ymax) {
                et[e].num = (y - et[e].ymin) * et[e].dx; /* = previous num + dx */
                ael[na++] = &et[e];
            }
        qsort(ael, (size_t)na, sizeof ael[0], by_x);
        char xs[512] = "", spans[512] = "";
        size_t wx = 0, ws = 0;
        for (int i = 0; i < na && wx < sizeof xs; i++)
            wx += (size_t)snprintf(xs + wx, sizeof xs - wx, "%s%.2f", i ? " " : "",
                                   ael[i]->x0 + (double)ael[i]->num / ael[i]->dy);
        for (int i = 0; i + 1 < na; i += 2) {
            /* First x with x >= xa, first x with x >= xb. */
            long from = ael[i]->x0 + ceil_div(ael[i]->num, ael[i]->dy);
            long to = ael[i + 1]->x0 + ceil_div(ael[i + 1]->num, ael[i + 1]->dy);
            for (long x = from; x < to; x++)
                lab_plot(&r->pixels, (int)x, (int)y, k, 14);
            if (from < to && ws < sizeof spans)
                ws += (size_t)snprintf(spans + ws, sizeof spans - ws, "%s%ld..%ld", ws ? " " : "", from, to - 1);
        }
        lab_trace_set_step(t, k);
        lab_trace_row(t, "%ld|%s|%s", y, xs[0] ? xs : "-", spans[0] ? spans : "-");
    }
    return 0;
}

static const struct lab_qa pre[] = {
    { "What are the edge table and the active edge list?",
      "The edge table holds every non-horizontal edge sorted by its lower y, with ymax, the x at "
      "ymin and 1/m. The active edge list holds the edges crossing the current scan line; edges "
      "enter it at their ymin and leave at their ymax." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What do you understand by polygon filling?",
      "Finding and colouring the pixels inside a polygon: scan-line filling computes the spans "
      "between edge crossings line by line; seed fills (flood, boundary) spread from one inside pixel." },
    { "What is a Bezier curve?",
      "A smooth parametric curve defined by control points P0..Pn: P(u) = sum of Bernstein "
      "polynomials C(n,k) u^k (1-u)^(n-k) Pk; it starts at P0, ends at Pn and stays in their convex hull." },
    { NULL, NULL }
};

const struct lab_module lab_module_scanline_fill = {
    .name = "scanline-fill",
    .number = "13",
    .title = "Scan-line polygon filling",
    .aim = "Fill a polygon line by line using an edge table and an active edge list.",
    .method = "Build the edge table; for each scan line activate the edges with ymin <= y < ymax, "
              "sort their crossings, fill between pairs (xa <= x < xb), then add 1/m to each crossing.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
};
