/*
 * figures.c - Experiment 11: figures from graphics primitives (hut, face,
 * kite, fish, boat). compute() builds the list of primitive calls, which is
 * the trace (the program a student would write); draw() makes them.
 */
#include <graphics.h>
#include <stdlib.h>
#include <string.h>

#include "lab.h"
#include "views.h"

static const struct lab_param params[] = {
    { "figure", LAB_CHOICE, 0, 0, "hut", "hut|face|kite|fish|boat", "which figure", 0, 0 },
    { "dx", LAB_INT, -400, 400, "0", NULL, "move the figure right by dx pixels", 0, 0 },
    { "dy", LAB_INT, -300, 300, "0", NULL, "move the figure down by dy pixels", 0, 0 },
};

enum prim_kind { P_LINE, P_CIRCLE, P_ARC, P_ELLIPSE, P_RECT };
struct prim {
    enum prim_kind kind;
    int v[6];
    int color;
};
struct figure {
    int n;
    struct prim p[64];
};

static void add(struct figure *f, struct lab_trace *t, int color, enum prim_kind k, int a, int b, int c, int d,
                int e, int g, int dx, int dy)
{
    if (f->n >= 64)
        return;
    struct prim *p = &f->p[f->n++];
    p->kind = k;
    p->color = color;
    int v[6] = { a, b, c, d, e, g };
    /* x and y coordinates get the offset; angles and radii do not. */
    static const int movex[5][6] = { { 1, 0, 1, 0, 0, 0 }, { 1, 0, 0, 0, 0, 0 }, { 1, 0, 0, 0, 0, 0 },
                                     { 1, 0, 0, 0, 0, 0 }, { 1, 0, 1, 0, 0, 0 } };
    static const int movey[5][6] = { { 0, 1, 0, 1, 0, 0 }, { 0, 1, 0, 0, 0, 0 }, { 0, 1, 0, 0, 0, 0 },
                                     { 0, 1, 0, 0, 0, 0 }, { 0, 1, 0, 1, 0, 0 } };
    for (int i = 0; i < 6; i++)
        p->v[i] = v[i] + movex[k][i] * dx + movey[k][i] * dy;
    switch (k) {
    case P_LINE: lab_trace_row(t, "line(%d, %d, %d, %d)", p->v[0], p->v[1], p->v[2], p->v[3]); break;
    case P_CIRCLE: lab_trace_row(t, "circle(%d, %d, %d)", p->v[0], p->v[1], p->v[2]); break;
    case P_ARC: lab_trace_row(t, "arc(%d, %d, %d, %d, %d)", p->v[0], p->v[1], p->v[2], p->v[3], p->v[4]); break;
    case P_ELLIPSE:
        lab_trace_row(t, "ellipse(%d, %d, %d, %d, %d, %d)", p->v[0], p->v[1], p->v[2], p->v[3], p->v[4], p->v[5]);
        break;
    case P_RECT: lab_trace_row(t, "rectangle(%d, %d, %d, %d)", p->v[0], p->v[1], p->v[2], p->v[3]); break;
    }
}

#define L(c, a, b, x, y) add(f, t, c, P_LINE, a, b, x, y, 0, 0, dx, dy)
#define C(c, x, y, r) add(f, t, c, P_CIRCLE, x, y, r, 0, 0, 0, dx, dy)
#define A(c, x, y, s, e, r) add(f, t, c, P_ARC, x, y, s, e, r, 0, dx, dy)
#define E(c, x, y, s, e, rx, ry) add(f, t, c, P_ELLIPSE, x, y, s, e, rx, ry, dx, dy)
#define R(c, l, tp, r, b) add(f, t, c, P_RECT, l, tp, r, b, 0, 0, dx, dy)

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct figure *f = calloc(1, sizeof *f);
    if (!f)
        return lab_fail(r, "out of memory");
    r->data = f;
    struct lab_trace *t = &r->trace;
    int dx = lab_int(a, "dx"), dy = lab_int(a, "dy");
    const char *fig = lab_choice_word(a, "figure");
    lab_trace_header(t, "call"); /* the k-th call is step k */
    if (!strcmp(fig, "hut")) {
        /* The manual's hut: roof, gable with a round window, two walls,
         * a window with a cross, a door with an arched top. */
        L(LIGHTRED, 100, 100, 150, 50);
        L(LIGHTRED, 150, 50, 200, 100);
        L(LIGHTRED, 100, 100, 200, 100);
        L(LIGHTRED, 150, 50, 350, 50);
        L(LIGHTRED, 200, 100, 350, 100);
        L(LIGHTRED, 350, 50, 350, 100);
        C(YELLOW, 150, 75, 10);
        R(WHITE, 100, 100, 200, 300);
        R(WHITE, 200, 100, 350, 300);
        R(LIGHTCYAN, 250, 175, 300, 225);
        L(LIGHTCYAN, 250, 175, 300, 225);
        L(LIGHTCYAN, 300, 175, 250, 225);
        L(BROWN, 125, 300, 125, 225);
        L(BROWN, 175, 300, 175, 225);
        A(BROWN, 150, 225, 0, 180, 25);
    } else if (!strcmp(fig, "face")) {
        C(YELLOW, 320, 240, 120);
        E(WHITE, 275, 200, 0, 360, 22, 14);
        E(WHITE, 365, 200, 0, 360, 22, 14);
        C(LIGHTBLUE, 275, 200, 7);
        C(LIGHTBLUE, 365, 200, 7);
        A(BROWN, 275, 185, 20, 160, 30);
        A(BROWN, 365, 185, 20, 160, 30);
        L(LIGHTRED, 320, 215, 305, 265);
        L(LIGHTRED, 305, 265, 330, 265);
        A(LIGHTRED, 320, 250, 200, 340, 60);
        E(YELLOW, 198, 240, 90, 270, 10, 28);
        E(YELLOW, 442, 240, 270, 90, 10, 28);
    } else if (!strcmp(fig, "kite")) {
        L(LIGHTMAGENTA, 320, 60, 420, 200);
        L(LIGHTMAGENTA, 420, 200, 320, 380);
        L(LIGHTMAGENTA, 320, 380, 220, 200);
        L(LIGHTMAGENTA, 220, 200, 320, 60);
        L(WHITE, 320, 60, 320, 380);
        L(WHITE, 220, 200, 420, 200);
        /* The tail (the string), and two bows tied on it: at 0.4 and 0.8
         * of its length, (400,416) and (480,452), each two triangles. */
        L(LIGHTGRAY, 320, 380, 520, 470);
        L(LIGHTGREEN, 400, 416, 390, 406);
        L(LIGHTGREEN, 390, 406, 390, 426);
        L(LIGHTGREEN, 390, 426, 410, 406);
        L(LIGHTGREEN, 410, 406, 410, 426);
        L(LIGHTGREEN, 410, 426, 400, 416);
        L(LIGHTGREEN, 480, 452, 470, 442);
        L(LIGHTGREEN, 470, 442, 470, 462);
        L(LIGHTGREEN, 470, 462, 490, 442);
        L(LIGHTGREEN, 490, 442, 490, 462);
        L(LIGHTGREEN, 490, 462, 480, 452);
    } else if (!strcmp(fig, "fish")) {
        E(LIGHTCYAN, 300, 240, 0, 360, 130, 65);
        L(LIGHTCYAN, 430, 240, 510, 170);
        L(LIGHTCYAN, 510, 170, 510, 310);
        L(LIGHTCYAN, 510, 310, 430, 240);
        C(WHITE, 220, 220, 12);
        C(BLUE, 216, 220, 4);
        A(LIGHTCYAN, 260, 240, 300, 60, 40);
        /* The dorsal fin: its ends (300 +- 34.6, 177) lie on the body's outline. */
        A(LIGHTBLUE, 300, 197, 30, 150, 40);
        L(LIGHTGRAY, 190, 260, 210, 270);
        C(LIGHTBLUE, 150, 180, 6);
        C(LIGHTBLUE, 130, 150, 9);
        C(LIGHTBLUE, 115, 112, 12);
    } else { /* boat */
        L(BROWN, 160, 300, 480, 300);
        L(BROWN, 160, 300, 210, 360);
        L(BROWN, 210, 360, 430, 360);
        L(BROWN, 430, 360, 480, 300);
        L(WHITE, 320, 300, 320, 80);
        L(WHITE, 320, 90, 440, 280);
        L(WHITE, 440, 280, 320, 280);
        L(LIGHTRED, 320, 80, 360, 95);
        L(LIGHTRED, 360, 95, 320, 110);
        A(LIGHTBLUE, 180, 390, 0, 180, 30);
        A(LIGHTBLUE, 260, 390, 0, 180, 30);
        A(LIGHTBLUE, 340, 390, 0, 180, 30);
        A(LIGHTBLUE, 420, 390, 0, 180, 30);
        C(YELLOW, 540, 90, 30);
    }
    lab_trace_set_step(t, f->n - 1);
    lab_trace_note(t, "%d primitive calls", f->n);
    return 0;
}

/* Step k: calls 0..k made, call k in yellow; the figure (the manual's
 * screen coordinates) is placed and zoomed to fit the canvas's scene area. */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct figure *f = r->data;
    if (k >= f->n)
        k = f->n - 1;
    char legend[160];
    snprintf(legend, sizeof legend, "%s: %d calls of line, circle, arc, ellipse, rectangle; yellow: call %d",
             lab_choice_word(a, "figure"), f->n, k);
    lab_caption(a->module);
    /* Placed and zoomed by the figure's extent (its calls' bounding boxes). */
    double box[4] = { 1e9, 1e9, -1e9, -1e9 };
    for (int i = 0; i < f->n; i++) {
        const struct prim *p = &f->p[i];
        double bx[4];
        if (p->kind == P_LINE || p->kind == P_RECT)
            bx[0] = p->v[0], bx[1] = p->v[1], bx[2] = p->v[2], bx[3] = p->v[3];
        else {
            double rx = p->kind == P_ELLIPSE ? p->v[4] : p->kind == P_ARC ? p->v[4] : p->v[2];
            double ry = p->kind == P_ELLIPSE ? p->v[5] : rx;
            bx[0] = p->v[0] - rx, bx[1] = p->v[1] - ry, bx[2] = p->v[0] + rx, bx[3] = p->v[1] + ry;
        }
        for (int e = 0; e < 2; e++) {
            double lo = bx[e] < bx[e + 2] ? bx[e] : bx[e + 2], hi = bx[e] < bx[e + 2] ? bx[e + 2] : bx[e];
            if (lo < box[e]) box[e] = lo;
            if (hi > box[e + 2]) box[e + 2] = hi;
        }
    }
    struct lab_screen_map m;
    lab_step_screen(r, k, legend, box[0] - 4, box[1] - 4, box[2] + 4, box[3] + 4, &m);
    for (int i = 0; i <= k; i++) {
        const struct prim *p = &f->p[i];
        setcolor(i == k && k < f->n - 1 ? YELLOW : p->color);
        setlinestyle(SOLID_LINE, 0, i == k && k < f->n - 1 ? THICK_WIDTH : NORM_WIDTH);
        int x = lab_mx(&m, p->v[0]), y = lab_my(&m, p->v[1]);
        switch (p->kind) {
        case P_LINE: line(x, y, lab_mx(&m, p->v[2]), lab_my(&m, p->v[3])); break;
        case P_CIRCLE: circle(x, y, lab_mlen(&m, p->v[2])); break;
        case P_ARC: arc(x, y, p->v[2], p->v[3], lab_mlen(&m, p->v[4])); break;
        case P_ELLIPSE: ellipse(x, y, p->v[2], p->v[3], lab_mlen(&m, p->v[4]), lab_mlen(&m, p->v[5])); break;
        case P_RECT: rectangle(x, y, lab_mx(&m, p->v[2]), lab_my(&m, p->v[3])); break;
        }
    }
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    const struct figure *f = r->data;
    draw_step(a, r, f->n - 1);
}

static const struct lab_qa pre[] = {
    { "What do you understand by animation?",
      "Showing a sequence of slightly different pictures fast enough (about 24 or more per second) "
      "that the eye sees motion; in BGI: draw, delay, erase (or flip pages), move, draw again." },
    { "Write the names of various geometrical figures.",
      "Point, line segment, triangle, rectangle, square, polygon (pentagon, hexagon, decagon), "
      "circle, arc, ellipse, sector; in 3D cube, cuboid, sphere, cylinder, cone." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What do you understand by polygon filling?",
      "Colouring every pixel inside a closed polygon: by scan lines (edge table, active edge list) "
      "or from a seed point (flood fill, boundary fill). See experiment 13." },
    { "Draw the hut on the Linux platform.",
      "bgilab run figures --figure hut, or the manual's program as it is, with barebgi: "
      "bgicc -r hut.c on the console (builds ./hut and runs it; or "
      "cc hut.c $(pkg-config --cflags --libs barebgi) -o hut && ./hut)." },
    { NULL, NULL }
};

const struct lab_module lab_module_figures = {
    .name = "figures",
    .number = "11",
    .title = "Figures: hut, face, kite, fish, boat",
    .aim = "Compose figures from the graphics primitives line, circle, arc, ellipse and rectangle.",
    .method = "Plan the figure on squared paper in screen coordinates (y down), then one call per "
              "part. The trace lists the calls in order.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
};
