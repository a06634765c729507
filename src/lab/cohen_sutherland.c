/*
 * cohen_sutherland.c - Experiment 8: Cohen-Sutherland line clipping.
 *
 * Each end point gets a 4-bit outcode, TBRL: top (y > ymax) 1000, bottom
 * (y < ymin) 0100, right (x > xmax) 0010, left (x < xmin) 0001.
 *   code1 | code2 == 0: both inside, accept.
 *   code1 & code2 != 0: both outside the same edge, reject.
 *   otherwise: take an end point that is outside, move it to where the line
 *   meets the edge of one of its set bits, recompute its code, repeat.
 * The intersection with a vertical edge x = e is y = y1 + (y2-y1)(e-x1)/(x2-x1);
 * that edge's bit is set in exactly one end point's code, so x1 != x2 there
 * and there is no division by zero (likewise for horizontal edges).
 */
#include <graphics.h>
#include <stdlib.h>

#include "clip.h"
#include "views.h"

static const struct lab_param params[] = {
    LAB_WINDOW_PARAMS("100", "100", "300", "250"),
    /* The manual's sample input: (70,80) to (250,280). */
    { "x1", LAB_REAL, -1000, 1000, "70", NULL, "line start x", 0, 0 },
    { "y1", LAB_REAL, -1000, 1000, "80", NULL, "line start y", 0, 0 },
    { "x2", LAB_REAL, -1000, 1000, "250", NULL, "line end x", 0, 0 },
    { "y2", LAB_REAL, -1000, 1000, "280", NULL, "line end y", 0, 0 },
};

enum { LEFT = 1, RIGHT = 2, BOTTOM = 4, TOP = 8 };

static int outcode(const struct lab_clip_line *c, double x, double y)
{
    int code = 0;
    if (y > c->ymax)
        code |= TOP;
    else if (y < c->ymin)
        code |= BOTTOM;
    if (x > c->xmax)
        code |= RIGHT;
    else if (x < c->xmin)
        code |= LEFT;
    return code;
}

static const char *bits(int code)
{
    static char s[4][5];
    static int k;
    char *b = s[k++ & 3];
    for (int i = 0; i < 4; i++)
        b[i] = (code & (8 >> i)) ? '1' : '0';
    b[4] = '\0';
    return b;
}

int lab_window(const struct lab_args *a, struct lab_result *r, double *xmin, double *ymin, double *xmax,
               double *ymax)
{
    *xmin = lab_int(a, "xmin");
    *ymin = lab_int(a, "ymin");
    *xmax = lab_int(a, "xmax");
    *ymax = lab_int(a, "ymax");
    if (*xmin >= *xmax)
        return lab_fail(r, "the window needs xmin < xmax (got %g and %g)", *xmin, *xmax);
    if (*ymin >= *ymax)
        return lab_fail(r, "the window needs ymin < ymax (got %g and %g)", *ymin, *ymax);
    return 0;
}

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct lab_clip_line *c = calloc(1, sizeof *c);
    if (!c)
        return lab_fail(r, "out of memory");
    r->data = c;
    if (lab_window(a, r, &c->xmin, &c->ymin, &c->xmax, &c->ymax) < 0)
        return -1;
    c->x1 = lab_real(a, "x1");
    c->y1 = lab_real(a, "y1");
    c->x2 = lab_real(a, "x2");
    c->y2 = lab_real(a, "y2");
    double x1 = c->x1, y1 = c->y1, x2 = c->x2, y2 = c->y2;
    struct lab_trace *t = &r->trace;
    lab_trace_set_step(t, -1); /* then one step per iteration */
    lab_trace_note(t, "window x %g..%g, y %g..%g; outcode bits TBRL (top bottom right left)", c->xmin,
                   c->xmax, c->ymin, c->ymax);
    lab_trace_header(t, "iter|P1|code1|P2|code2|decision");
    int code1 = outcode(c, x1, y1), code2 = outcode(c, x2, y2);
    for (int iter = 1; iter <= 8; iter++) {
        char p1[48], p2[48];
        snprintf(p1, sizeof p1, "(%.2f,%.2f)", x1, y1);
        snprintf(p2, sizeof p2, "(%.2f,%.2f)", x2, y2);
        struct lab_clip_iter *it = &c->it[c->niter++];
        *it = (struct lab_clip_iter){ x1, y1, x2, y2, code1, code2, 0, 0, 0, -1, 0, 0, 0 };
        lab_trace_set_step(t, iter - 1);
        if ((code1 | code2) == 0) {
            lab_trace_row(t, "%d|%s|%s|%s|%s|OR = 0000: accept", iter, p1, bits(code1), p2, bits(code2));
            c->accepted = 1;
            break;
        }
        if (code1 & code2) {
            lab_trace_row(t, "%d|%s|%s|%s|%s|AND = %s: reject", iter, p1, bits(code1), p2, bits(code2),
                          bits(code1 & code2));
            break;
        }
        /* Clip the end point that is outside (P1 first). */
        int out = code1 ? code1 : code2;
        double x, y;
        const char *edge;
        it->edge = out & TOP ? 3 : out & BOTTOM ? 2 : out & RIGHT ? 1 : 0;
        if (out & TOP) {
            edge = "top";
            x = x1 + (x2 - x1) * (c->ymax - y1) / (y2 - y1);
            y = c->ymax;
        } else if (out & BOTTOM) {
            edge = "bottom";
            x = x1 + (x2 - x1) * (c->ymin - y1) / (y2 - y1);
            y = c->ymin;
        } else if (out & RIGHT) {
            edge = "right";
            y = y1 + (y2 - y1) * (c->xmax - x1) / (x2 - x1);
            x = c->xmax;
        } else {
            edge = "left";
            y = y1 + (y2 - y1) * (c->xmin - x1) / (x2 - x1);
            x = c->xmin;
        }
        lab_trace_row(t, "%d|%s|%s|%s|%s|%s outside: meets %s at (%.2f,%.2f)", iter, p1, bits(code1), p2,
                      bits(code2), out == code1 ? "P1" : "P2", edge, x, y);
        it->moved = out == code1 ? 1 : 2;
        it->ix = x;
        it->iy = y;
        if (out == code1) {
            x1 = x;
            y1 = y;
            code1 = outcode(c, x1, y1);
        } else {
            x2 = x;
            y2 = y;
            code2 = outcode(c, x2, y2);
        }
    }
    if (c->accepted) {
        c->cx1 = x1;
        c->cy1 = y1;
        c->cx2 = x2;
        c->cy2 = y2;
        lab_trace_note(t, "visible part: (%.2f,%.2f) to (%.2f,%.2f)", x1, y1, x2, y2);
    } else
        lab_trace_note(t, "the line is entirely outside the window");
    return 0;
}

void lab_draw_window(double xmin, double ymin, double xmax, double ymax, int ox, int oy)
{
    /* The nine regions: the window's edges extended, with their outcodes. */
    setcolor(DARKGRAY);
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    line(0, lab_sy(oy, ymin), getmaxx(), lab_sy(oy, ymin));
    line(0, lab_sy(oy, ymax), getmaxx(), lab_sy(oy, ymax));
    line(lab_sx(ox, xmin), 20, lab_sx(ox, xmin), getmaxy());
    line(lab_sx(ox, xmax), 20, lab_sx(ox, xmax), getmaxy());
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setcolor(WHITE);
    rectangle(lab_sx(ox, xmin), lab_sy(oy, ymax), lab_sx(ox, xmax), lab_sy(oy, ymin));
}

void lab_draw_window_edge(double xmin, double ymin, double xmax, double ymax, int ox, int oy, int e,
                          int color)
{
    double x1 = e == 1 ? xmax : xmin, x2 = e == 0 ? xmin : xmax;
    double y1 = e == 3 ? ymax : ymin, y2 = e == 2 ? ymin : ymax;
    setcolor(color);
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    line(lab_sx(ox, x1), lab_sy(oy, y1), lab_sx(ox, x2), lab_sy(oy, y2));
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
}

void lab_clip_scene(const struct lab_module *m, const struct lab_result *r, int k, const char *legend,
                    double xmin, double ymin, double xmax, double ymax, int *ox, int *oy)
{
    int l, t, rt, b;
    lab_caption(m);
    lab_step_area(r, k, legend, &l, &t, &rt, &b);
    /* Room for the region codes around the window and the end point labels. */
    double mx = 50 + (xmax - xmin) * 0.05, my = 30 + (ymax - ymin) * 0.05;
    struct lab_frame f;
    lab_frame_current(&f);
    double z = lab_scene_fit(xmin - mx, ymin - my, xmax + mx, ymax + my, l, t, rt, b, f.scale, ox, oy);
    lab_scene_zoomed(z, l, t - f.lh);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f.scale); /* the scene's labels */
}

void lab_clip_line_scene(const struct lab_module *m, const struct lab_result *r, int k, const char *legend,
                         const struct lab_clip_line *c, int *ox, int *oy)
{
    double box[4] = { c->xmin, c->ymin, c->xmax, c->ymax };
    const double ends[4] = { c->x1, c->y1, c->x2, c->y2 };
    for (int i = 0; i < 4; i += 2)
        for (int e = 0; e < 2; e++) {
            if (ends[i + e] < box[e]) box[e] = ends[i + e];
            if (ends[i + e] > box[2 + e]) box[2 + e] = ends[i + e];
        }
    lab_clip_scene(m, r, k, legend, box[0], box[1], box[2], box[3], ox, oy);
}

/* Do two labels (top left corners, 8 pixels high) overlap? */
static int overlap(int ax, int ay, int aw, int bx, int by, int bw, int u)
{
    return ax < bx + bw && bx < ax + aw && ay < by + 10 * u && by < ay + 10 * u;
}

/* Step k: iteration k + 1, its end points with their outcodes in yellow,
 * the edge it clips against and the intersection; the last step adds the
 * visible part. */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct lab_clip_line *c = r->data;
    if (k >= c->niter)
        k = c->niter - 1;
    const struct lab_clip_iter *it = &c->it[k];
    static const char legend[] = "dashed: the line; white: the segment now; yellow: this step";
    int ox, oy;
    lab_clip_line_scene(a->module, r, k, legend, c, &ox, &oy);
    lab_draw_window(c->xmin, c->ymin, c->xmax, c->ymax, ox, oy);
    /* The end point labels first, so the region codes can keep clear of them. */
    struct lab_frame f;
    lab_frame_current(&f);
    const int u = f.scale;
    int lx[2] = { lab_sx(ox, it->x1) + 6 * u, lab_sx(ox, it->x2) + 6 * u };
    int ly[2] = { lab_sy(oy, it->y1) + 4 * u, lab_sy(oy, it->y2) - 12 * u };
    static const int codes[3][3] = { { 9, 8, 10 }, { 1, 0, 2 }, { 5, 4, 6 } };
    double cxs[3] = { c->xmin - 40, (c->xmin + c->xmax) / 2 - 12, c->xmax + 10 };
    double cys[3] = { c->ymax + 20, (c->ymin + c->ymax) / 2, c->ymin - 20 };
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int x = lab_sx(ox, cxs[j]), y = lab_sy(oy, cys[i]);
            for (int tries = 0; tries < 4; tries++)
                if (overlap(x, y, 32 * u, lx[0], ly[0], 56 * u, u) || overlap(x, y, 32 * u, lx[1], ly[1], 56 * u, u))
                    y += (i == 2 ? 12 : -12) * u; /* away from the window */
            lab_label(x, y, DARKGRAY, "%s", bits(codes[i][j]));
        }
    setcolor(LIGHTRED);
    setlinestyle(DASHED_LINE, 0, NORM_WIDTH);
    line(lab_sx(ox, c->x1), lab_sy(oy, c->y1), lab_sx(ox, c->x2), lab_sy(oy, c->y2));
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setcolor(WHITE);
    line(lab_sx(ox, it->x1), lab_sy(oy, it->y1), lab_sx(ox, it->x2), lab_sy(oy, it->y2));
    if (it->moved) {
        lab_draw_window_edge(c->xmin, c->ymin, c->xmax, c->ymax, ox, oy, it->edge, YELLOW);
        setcolor(YELLOW);
        circle(lab_sx(ox, it->ix), lab_sy(oy, it->iy), 4 * u);
    }
    if (k == c->niter - 1 && c->accepted) {
        setcolor(YELLOW);
        setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
        line(lab_sx(ox, c->cx1), lab_sy(oy, c->cy1), lab_sx(ox, c->cx2), lab_sy(oy, c->cy2));
        setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    }
    lab_label(lx[0], ly[0], it->moved == 1 ? YELLOW : LIGHTRED, "P1 %s", bits(it->code1));
    lab_label(lx[1], ly[1], it->moved == 2 ? YELLOW : LIGHTRED, "P2 %s", bits(it->code2));
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    const struct lab_clip_line *c = r->data;
    draw_step(a, r, c->niter - 1);
}

static const struct lab_qa pre[] = {
    { "What is the Cohen-Sutherland line clipping algorithm?",
      "A line clipping method for a rectangular window: outcodes of the end points decide "
      "trivial accept (both 0000) and trivial reject (common bit); otherwise an outside end point "
      "is moved to the window edge and the test repeats." },
    { "What is 2D clipping?",
      "Removing the parts of a picture that lie outside a region (the clip window) so that only "
      "what is inside is displayed." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What is 2D viewing in computer graphics?",
      "Selecting a part of a 2D world (the window) and mapping it onto a part of the screen (the "
      "viewport): clipping to the window and the window-to-viewport transformation." },
    { "What are the types of clipping?",
      "Point, line (Cohen-Sutherland, Liang-Barsky, midpoint subdivision, Cyrus-Beck), polygon "
      "(Sutherland-Hodgman, Weiler-Atherton), curve and text clipping." },
    { NULL, NULL }
};

const struct lab_module lab_module_cohen_sutherland = {
    .name = "cohen-sutherland",
    .number = "8",
    .title = "Cohen-Sutherland line clipping",
    .aim = "Clip a line against a rectangular window using region outcodes.",
    .method = "Outcode TBRL for each end point. OR = 0: accept. AND != 0: reject. Else move an "
              "outside end point to the edge of one of its bits (top, bottom, right, left), "
              "recompute its code, repeat.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
};
