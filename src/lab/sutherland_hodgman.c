/*
 * sutherland_hodgman.c - Experiment 8 (polygon part): Sutherland-Hodgman
 * polygon clipping against the window, one edge at a time.
 *
 * For each window edge (left, right, bottom, top) the polygon's edges
 * S -> P are examined in order:
 *   in  -> in : output P
 *   in  -> out: output the intersection
 *   out -> in : output the intersection, then P
 *   out -> out: nothing
 * The output is the input of the next window edge. An intersection is only
 * computed when S and P are on different sides, so the denominator is
 * never zero.
 */
#include <graphics.h>
#include <stdlib.h>
#include <string.h>

#include "clip.h"
#include "views.h"

static const struct lab_param params[] = {
    LAB_WINDOW_PARAMS("100", "100", "300", "250"),
    { "points", LAB_POINTS, -1000, 1000, "60,180 200,40 340,160 250,320 150,280", NULL,
      "the polygon's vertices in order", 3, LAB_MAX_POINTS },
};

/* Which side of window edge e (0 left, 1 right, 2 bottom, 3 top) is inside. */
static int inside(const struct lab_clip_poly *c, int e, double x, double y)
{
    switch (e) {
    case 0: return x >= c->xmin;
    case 1: return x <= c->xmax;
    case 2: return y >= c->ymin;
    default: return y <= c->ymax;
    }
}

static void intersect(const struct lab_clip_poly *c, int e, double sx, double sy, double px, double py,
                      double *ix, double *iy)
{
    if (e < 2) {
        double x = e == 0 ? c->xmin : c->xmax;
        *ix = x;
        *iy = sy + (py - sy) * (x - sx) / (px - sx);
    } else {
        double y = e == 2 ? c->ymin : c->ymax;
        *iy = y;
        *ix = sx + (px - sx) * (y - sy) / (py - sy);
    }
}

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct lab_clip_poly *c = calloc(1, sizeof *c);
    if (!c)
        return lab_fail(r, "out of memory");
    r->data = c;
    if (lab_window(a, r, &c->xmin, &c->ymin, &c->xmax, &c->ymax) < 0)
        return -1;
    const double *xy;
    c->n = lab_points(a, "points", &xy);
    memcpy(c->in, xy, sizeof(double) * 2 * (size_t)c->n);
    static const char *const edge[4] = { "left", "right", "bottom", "top" };
    double cur[4 * LAB_MAX_POINTS + 8], next[4 * LAB_MAX_POINTS + 8];
    int n = c->n;
    memcpy(cur, c->in, sizeof(double) * 2 * (size_t)n);
    struct lab_trace *t = &r->trace;
    for (int e = 0; e < 4; e++) {
        lab_trace_set_step(t, e); /* one step per window edge */
        lab_trace_note(t, "clip against the %s edge (%s = %g): %d vertices in", edge[e],
                       e < 2 ? "x" : "y", e == 0 ? c->xmin : e == 1 ? c->xmax : e == 2 ? c->ymin : c->ymax, n);
        lab_trace_header(t, "edge|S|P|case|output");
        int m = 0;
        for (int i = 0; i < n; i++) {
            double sx = cur[2 * ((i + n - 1) % n)], sy = cur[2 * ((i + n - 1) % n) + 1];
            double px = cur[2 * i], py = cur[2 * i + 1];
            int sin_ = inside(c, e, sx, sy), pin = inside(c, e, px, py);
            char out[96] = "-";
            double ix, iy;
            if (sin_ && pin) {
                next[2 * m] = px, next[2 * m + 1] = py, m++;
                snprintf(out, sizeof out, "P (%.2f,%.2f)", px, py);
            } else if (sin_ && !pin) {
                intersect(c, e, sx, sy, px, py, &ix, &iy);
                next[2 * m] = ix, next[2 * m + 1] = iy, m++;
                snprintf(out, sizeof out, "I (%.2f,%.2f)", ix, iy);
            } else if (!sin_ && pin) {
                intersect(c, e, sx, sy, px, py, &ix, &iy);
                next[2 * m] = ix, next[2 * m + 1] = iy, m++;
                next[2 * m] = px, next[2 * m + 1] = py, m++;
                snprintf(out, sizeof out, "I (%.2f,%.2f), P", ix, iy);
            }
            lab_trace_row(t, "%s|(%.2f,%.2f)|(%.2f,%.2f)|%s -> %s|%s", edge[e], sx, sy, px, py,
                          sin_ ? "in" : "out", pin ? "in" : "out", out);
        }
        n = m;
        memcpy(cur, next, sizeof(double) * 2 * (size_t)n);
        c->nstage[c->nstages] = n;
        memcpy(c->stage[c->nstages++], cur, sizeof(double) * 2 * (size_t)n);
        if (n == 0)
            break;
    }
    c->nout = n;
    memcpy(c->out, cur, sizeof(double) * 2 * (size_t)n);
    lab_trace_note(t, "result: %d vertices%s", n, n ? "" : " (the polygon is outside the window)");
    return 0;
}

static void hatch(int ox, int oy, int n, const double *xy)
{
    if (n < 3)
        return;
    int pts[2 * (4 * LAB_MAX_POINTS + 8)];
    for (int i = 0; i < n; i++) {
        pts[2 * i] = lab_sx(ox, xy[2 * i]);
        pts[2 * i + 1] = lab_sy(oy, xy[2 * i + 1]);
    }
    setfillstyle(HATCH_FILL, YELLOW);
    setcolor(YELLOW);
    fillpoly(n, pts);
}

/* Step k: window edge k in yellow, the polygon it receives in white, what
 * it gives to the next edge hatched. */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct lab_clip_poly *c = r->data;
    if (k >= c->nstages)
        k = c->nstages - 1;
    static const char legend[] = "dashed: the polygon; white: into this edge; hatched: out of it";
    double bx[4] = { c->xmin, c->ymin, c->xmax, c->ymax };
    for (int i = 0; i < c->n; i++)
        for (int e = 0; e < 2; e++) {
            if (c->in[2 * i + e] < bx[e]) bx[e] = c->in[2 * i + e];
            if (c->in[2 * i + e] > bx[2 + e]) bx[2 + e] = c->in[2 * i + e];
        }
    int ox, oy;
    lab_clip_scene(a->module, r, k, legend, bx[0], bx[1], bx[2], bx[3], &ox, &oy);
    lab_draw_window(c->xmin, c->ymin, c->xmax, c->ymax, ox, oy);
    setlinestyle(DASHED_LINE, 0, NORM_WIDTH);
    lab_poly(ox, oy, c->n, c->in, LIGHTRED);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    if (k > 0)
        lab_poly(ox, oy, c->nstage[k - 1], c->stage[k - 1], WHITE);
    hatch(ox, oy, c->nstage[k], c->stage[k]);
    lab_draw_window_edge(c->xmin, c->ymin, c->xmax, c->ymax, ox, oy, k, YELLOW);
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    const struct lab_clip_poly *c = r->data;
    draw_step(a, r, c->nstages - 1);
}

static const struct lab_qa pre[] = {
    { "Why can polygons not be clipped as separate lines?",
      "Clipping each edge leaves an open set of segments; a filled polygon needs a closed polygon, "
      "including the pieces of the window boundary between where its edges leave and re-enter." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What does Sutherland-Hodgman do with a concave polygon?",
      "It still gives one polygon, which may contain degenerate edges along the window boundary "
      "joining the separate visible parts; Weiler-Atherton produces the separate pieces." },
    { NULL, NULL }
};

const struct lab_module lab_module_sutherland_hodgman = {
    .name = "sutherland-hodgman",
    .number = "8.2",
    .title = "Sutherland-Hodgman polygon clipping",
    .aim = "Clip a polygon against the window, edge by edge, keeping it a closed polygon.",
    .method = "For each window edge, walk the polygon edges S->P: in-in output P; in-out output the "
              "intersection; out-in output the intersection and P; out-out nothing. The result is "
              "the input for the next window edge.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
};
