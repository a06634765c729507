/*
 * liang_barsky.c - Experiment 9: Liang-Barsky line clipping.
 *
 * The line is P(u) = P1 + u (P2 - P1), 0 <= u <= 1. Being inside the window
 * is four inequalities p_k u <= q_k:
 *   k=1 left   p = -dx  q = x1 - xmin
 *   k=2 right  p =  dx  q = xmax - x1
 *   k=3 bottom p = -dy  q = y1 - ymin
 *   k=4 top    p =  dy  q = ymax - y1
 * p_k = 0: parallel to that edge; q_k < 0 means outside it: reject.
 * p_k < 0: the line enters across that edge at u = q/p: u1 = max(u1, q/p).
 * p_k > 0: it leaves there: u2 = min(u2, q/p).
 * u1 > u2: nothing is visible. Divisions happen only for p_k != 0.
 */
#include <graphics.h>
#include <stdlib.h>

#include "clip.h"
#include "views.h"

static const struct lab_param params[] = {
    LAB_WINDOW_PARAMS("100", "100", "300", "250"),
    { "x1", LAB_REAL, -1000, 1000, "40", NULL, "line start x", 0, 0 },
    { "y1", LAB_REAL, -1000, 1000, "160", NULL, "line start y", 0, 0 },
    { "x2", LAB_REAL, -1000, 1000, "360", NULL, "line end x", 0, 0 },
    { "y2", LAB_REAL, -1000, 1000, "300", NULL, "line end y", 0, 0 },
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct lab_clip_line *c = calloc(1, sizeof *c);
    if (!c)
        return lab_fail(r, "out of memory");
    r->data = c;
    if (lab_window(a, r, &c->xmin, &c->ymin, &c->xmax, &c->ymax) < 0)
        return -1;
    double x1 = c->x1 = lab_real(a, "x1"), y1 = c->y1 = lab_real(a, "y1");
    double x2 = c->x2 = lab_real(a, "x2"), y2 = c->y2 = lab_real(a, "y2");
    double dx = x2 - x1, dy = y2 - y1;
    double p[4] = { -dx, dx, -dy, dy };
    double q[4] = { x1 - c->xmin, c->xmax - x1, y1 - c->ymin, c->ymax - y1 };
    static const char *const edge[4] = { "left", "right", "bottom", "top" };
    double u1 = 0, u2 = 1;
    int visible = 1;
    struct lab_trace *t = &r->trace;
    lab_trace_set_step(t, -1); /* then one step per window edge */
    lab_trace_note(t, "dx = %g, dy = %g; start with u1 = 0, u2 = 1", dx, dy);
    lab_trace_header(t, "k|edge|p|q|u = q/p|effect|u1|u2");
    for (int k = 0; k < 4; k++) {
        struct lab_clip_iter *it = &c->it[c->niter++];
        *it = (struct lab_clip_iter){ .edge = k, .u = -1, .u1 = u1, .u2 = u2 };
        lab_trace_set_step(t, k);
        if (p[k] == 0) {
            if (q[k] < 0) {
                lab_trace_row(t, "%d|%s|0|%g|-|parallel, outside: reject|%.4f|%.4f", k + 1, edge[k], q[k], u1, u2);
                visible = 0;
                break;
            }
            lab_trace_row(t, "%d|%s|0|%g|-|parallel, inside: no limit|%.4f|%.4f", k + 1, edge[k], q[k], u1, u2);
            continue;
        }
        double u = q[k] / p[k];
        const char *effect;
        if (p[k] < 0) {
            effect = u > u1 ? "entering: u1 = u" : "entering: u1 stays";
            if (u > u1)
                u1 = u;
        } else {
            effect = u < u2 ? "leaving: u2 = u" : "leaving: u2 stays";
            if (u < u2)
                u2 = u;
        }
        lab_trace_row(t, "%d|%s|%g|%g|%.4f|%s|%.4f|%.4f", k + 1, edge[k], p[k], q[k], u, effect, u1, u2);
        it->u = u;
        it->u1 = u1;
        it->u2 = u2;
    }
    if (visible && u1 > u2) {
        lab_trace_note(t, "u1 = %.4f > u2 = %.4f: the line is outside the window", u1, u2);
        visible = 0;
    }
    c->u1 = u1;
    c->u2 = u2;
    c->accepted = visible;
    if (visible) {
        c->cx1 = x1 + u1 * dx;
        c->cy1 = y1 + u1 * dy;
        c->cx2 = x1 + u2 * dx;
        c->cy2 = y1 + u2 * dy;
        lab_trace_note(t, "visible part: P(u1) = (%.2f,%.2f) to P(u2) = (%.2f,%.2f)", c->cx1, c->cy1, c->cx2,
                       c->cy2);
    } else if (u1 <= u2)
        lab_trace_note(t, "the line is outside the window");
    return 0;
}

/* Step k: window edge k + 1 in yellow, where the line crosses it (u = q/p),
 * and the part u1..u2 still possible after it; the last step adds the result. */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct lab_clip_line *c = r->data;
    if (k >= c->niter)
        k = c->niter - 1;
    const struct lab_clip_iter *it = &c->it[k];
    static const char legend[] = "P(u) = P1 + u (P2 - P1); visible for u1 <= u <= u2";
    int ox, oy;
    lab_clip_line_scene(a->module, r, k, legend, c, &ox, &oy);
    double dx = c->x2 - c->x1, dy = c->y2 - c->y1;
    struct lab_frame f;
    lab_frame_current(&f);
    const int u = f.scale;
    lab_draw_window(c->xmin, c->ymin, c->xmax, c->ymax, ox, oy);
    lab_draw_window_edge(c->xmin, c->ymin, c->xmax, c->ymax, ox, oy, it->edge, YELLOW);
    setcolor(LIGHTRED);
    setlinestyle(DASHED_LINE, 0, NORM_WIDTH);
    line(lab_sx(ox, c->x1), lab_sy(oy, c->y1), lab_sx(ox, c->x2), lab_sy(oy, c->y2));
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    lab_label(lab_sx(ox, c->x1) + 4 * u, lab_sy(oy, c->y1) + 4 * u, LIGHTRED, "u=0");
    lab_label(lab_sx(ox, c->x2) + 4 * u, lab_sy(oy, c->y2) + 4 * u, LIGHTRED, "u=1");
    int last = k == c->niter - 1;
    if (it->u1 <= it->u2 && !(last && !c->accepted)) {
        int ax = lab_sx(ox, c->x1 + it->u1 * dx), ay = lab_sy(oy, c->y1 + it->u1 * dy);
        int bx = lab_sx(ox, c->x1 + it->u2 * dx), by = lab_sy(oy, c->y1 + it->u2 * dy);
        setcolor(last ? LIGHTCYAN : WHITE);
        setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
        line(ax, ay, bx, by);
        setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
        lab_label(ax - 76 * u, ay - 12 * u, LIGHTCYAN, "u1=%.4f", it->u1);
        lab_label(bx + 4 * u, by - 12 * u, LIGHTCYAN, "u2=%.4f", it->u2);
    }
    if (it->u >= 0 && it->u <= 1) {
        setcolor(YELLOW);
        circle(lab_sx(ox, c->x1 + it->u * dx), lab_sy(oy, c->y1 + it->u * dy), 4 * u);
    }
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    const struct lab_clip_line *c = r->data;
    draw_step(a, r, c->niter - 1);
}

static const struct lab_qa pre[] = {
    { "What is a line clipping algorithm?",
      "A procedure that finds the part of a line segment inside a clip region and discards the "
      "rest; it must handle lines fully inside, fully outside and crossing the boundary." },
    { "What is clipping in computer graphics?",
      "Identifying the portions of a picture inside (or outside) a specified region so that only "
      "they are drawn, e.g. the window of a 2D view." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What is the disadvantage of the Liang-Barsky algorithm?",
      "It works only for rectangular (axis-aligned) windows, uses floating-point divisions, and "
      "clips lines only, not polygons directly." },
    { "How is that problem overcome?",
      "Cyrus-Beck generalises the same parametric idea to any convex window (using edge normals); "
      "polygons are clipped with Sutherland-Hodgman or Weiler-Atherton." },
    { NULL, NULL }
};

const struct lab_module lab_module_liang_barsky = {
    .name = "liang-barsky",
    .number = "9",
    .title = "Liang-Barsky line clipping",
    .aim = "Clip a line with its parametric equation: four inequalities p u <= q give the range u1..u2.",
    .method = "p = (-dx, dx, -dy, dy), q = (x1-xmin, xmax-x1, y1-ymin, ymax-y1). p = 0 and q < 0: "
              "reject. p < 0: u1 = max(u1, q/p); p > 0: u2 = min(u2, q/p). u1 > u2: reject, else "
              "draw P(u1) to P(u2).",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
    .compare_with = "cohen-sutherland",
};
