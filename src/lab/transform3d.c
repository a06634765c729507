/*
 * transform3d.c - Experiment 10: 3D transformations of a cube with 4x4
 * homogeneous matrices, shown by orthographic, oblique or perspective projection.
 *
 * A point is (x, y, z, 1). Rotation about the x axis turns y towards z,
 * about y turns z towards x, about z turns x towards y (right-handed,
 * counter-clockwise looking down the axis towards the origin).
 * Projections onto the z = 0 plane, the eye on the +z axis:
 *   orthographic  (x, y)
 *   oblique       (x + z/2 cos 45, y + z/2 sin 45)   (cabinet, as the manual's drawing)
 *   perspective   (x d/(d - z), y d/(d - z))   eye at z = d
 * A vertex at or behind the eye (z >= d) has no perspective image: its
 * edges are not drawn, and the trace says so (no division by zero).
 */
#include <graphics.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "geom.h"
#include "views.h"

static const struct lab_param params[] = {
    { "op", LAB_CHOICE, 0, 0, "composite", "translate|rotate-x|rotate-y|rotate-z|scale|composite",
      "the transformation (composite: scale, rotate about x, y and z, then translate)", 0, 0 },
    { "tx", LAB_REAL, -500, 500, "40", NULL, "translation x", 0, 0 },
    { "ty", LAB_REAL, -500, 500, "20", NULL, "translation y", 0, 0 },
    { "tz", LAB_REAL, -500, 500, "0", NULL, "translation z", 0, 0 },
    { "angle", LAB_REAL, -3600, 3600, "30", NULL, "rotation angle in degrees (composite: about each axis)", 0, 0 },
    { "sx", LAB_REAL, -10, 10, "1.2", NULL, "scale x", 0, 0 },
    { "sy", LAB_REAL, -10, 10, "1.2", NULL, "scale y", 0, 0 },
    { "sz", LAB_REAL, -10, 10, "1.2", NULL, "scale z", 0, 0 },
    { "size", LAB_REAL, 1, 200, "60", NULL, "edge of the cube (one corner at the origin)", 0, 0 },
    { "projection", LAB_CHOICE, 0, 0, "oblique", "orthographic|oblique|perspective", "how 3D is drawn in 2D", 0, 0 },
    { "d", LAB_REAL, 10, 5000, "400", NULL, "perspective: distance of the eye from the projection plane", 0, 0 },
};

static lab_mat4 translate(double tx, double ty, double tz)
{
    lab_mat4 m = lab_mat4_identity();
    m.m[0][3] = tx;
    m.m[1][3] = ty;
    m.m[2][3] = tz;
    return m;
}

static lab_mat4 scale(double sx, double sy, double sz)
{
    lab_mat4 m = lab_mat4_identity();
    m.m[0][0] = sx;
    m.m[1][1] = sy;
    m.m[2][2] = sz;
    return m;
}

/* axis 0 = x, 1 = y, 2 = z: the two other coordinates (i, j) turn i -> j. */
static lab_mat4 rotate(int axis, double degrees)
{
    double c, s;
    lab_cos_sin(degrees, &c, &s);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    lab_mat4 m = lab_mat4_identity();
    m.m[i][i] = c;
    m.m[i][j] = -s;
    m.m[j][i] = s;
    m.m[j][j] = c;
    return m;
}

/* Projects p; returns 0 if it has no image (behind the eye). */
static int project(int proj, double d, const double p[3], double out[2])
{
    switch (proj) {
    case 0:
        out[0] = p[0];
        out[1] = p[1];
        return 1;
    case 1:
        out[0] = p[0] + 0.5 * p[2] * M_SQRT1_2;
        out[1] = p[1] + 0.5 * p[2] * M_SQRT1_2;
        return 1;
    default:
        if (d - p[2] < 1e-6)
            return 0;
        out[0] = p[0] * d / (d - p[2]);
        out[1] = p[1] * d / (d - p[2]);
        return 1;
    }
}

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct lab_xform3d *c = calloc(1, sizeof *c);
    if (!c)
        return lab_fail(r, "out of memory");
    r->data = c;
    double s = lab_real(a, "size");
    for (int v = 0; v < 8; v++) {
        c->in[v][0] = (v & 1) ? s : 0;
        c->in[v][1] = (v & 2) ? s : 0;
        c->in[v][2] = (v & 4) ? s : 0;
    }
    const char *op = lab_choice_word(a, "op");
    double ang = lab_real(a, "angle");
    struct lab_trace *t = &r->trace;
    lab_mat4 m;
    /* Steps: one per matrix (a composite then shows M), then the projection. */
    lab_trace_set_step(t, 0);
    if (!strcmp(op, "translate")) {
        m = translate(lab_real(a, "tx"), lab_real(a, "ty"), lab_real(a, "tz"));
        lab_mat4_note(t, "T(tx, ty, tz)", &m);
    } else if (!strncmp(op, "rotate-", 7)) {
        m = rotate(op[7] - 'x', ang);
        lab_mat4_note(t, op[7] == 'x' ? "Rx(angle): y' = y cos - z sin, z' = y sin + z cos"
                         : op[7] == 'y' ? "Ry(angle): z' = z cos - x sin, x' = z sin + x cos"
                                        : "Rz(angle): x' = x cos - y sin, y' = x sin + y cos",
                      &m);
    } else if (!strcmp(op, "scale")) {
        m = scale(lab_real(a, "sx"), lab_real(a, "sy"), lab_real(a, "sz"));
        lab_mat4_note(t, "S(sx, sy, sz) about the origin", &m);
    } else {
        lab_mat4 S = scale(lab_real(a, "sx"), lab_real(a, "sy"), lab_real(a, "sz"));
        lab_mat4 Rx = rotate(0, ang), Ry = rotate(1, ang), Rz = rotate(2, ang);
        lab_mat4 T = translate(lab_real(a, "tx"), lab_real(a, "ty"), lab_real(a, "tz"));
        const lab_mat4 chain[5] = { S, Rx, Ry, Rz, T };
        static const char *const names[5] = { "S(sx, sy, sz) first", "Rx(angle)", "Ry(angle)", "Rz(angle)",
                                              "T(tx, ty, tz) last" };
        for (int i = 0; i < 5; i++) {
            lab_trace_set_step(t, i);
            lab_mat4_note(t, names[i], &chain[i]);
            c->chain[i] = chain[i];
        }
        c->nchain = 5;
        lab_trace_set_step(t, 5);
        m = lab_mat4_mul(T, lab_mat4_mul(Rz, lab_mat4_mul(Ry, lab_mat4_mul(Rx, S))));
        lab_mat4_note(t, "M = T Rz Ry Rx S", &m);
    }
    c->m = m;
    if (c->nchain == 0)
        c->chain[0] = m, c->nchain = 1;
    lab_trace_set_step(t, c->nchain + (c->nchain > 1));
    int proj = c->proj = lab_choice(a, "projection");
    double d = c->d = lab_real(a, "d");
    lab_trace_note(t, "projection: %s%s", lab_choice_word(a, "projection"),
                   proj == 2 ? " (x d/(d-z), y d/(d-z))" : proj == 1 ? " (x + z/2 cos45, y + z/2 sin45)" : " (x, y)");
    lab_trace_header(t, "v|x|y|z|x'|y'|z'|screen x|screen y");
    for (int v = 0; v < 8; v++) {
        lab_mat4_apply(&m, c->in[v], c->out[v]);
        c->vin[v] = project(proj, d, c->in[v], c->pin[v]);
        c->vout[v] = project(proj, d, c->out[v], c->pout[v]);
        for (int k = 0; k < 3; k++)
            if (fabs(c->out[v][k]) < 5e-10)
                c->out[v][k] = 0;
        if (c->vout[v])
            lab_trace_row(t, "%d|%g|%g|%g|%.2f|%.2f|%.2f|%.2f|%.2f", v, c->in[v][0], c->in[v][1], c->in[v][2],
                          c->out[v][0], c->out[v][1], c->out[v][2], c->pout[v][0], c->pout[v][1]);
        else
            lab_trace_row(t, "%d|%g|%g|%g|%.2f|%.2f|%.2f|behind|the eye", v, c->in[v][0], c->in[v][1],
                          c->in[v][2], c->out[v][0], c->out[v][1], c->out[v][2]);
    }
    return 0;
}

/* The 12 edges: vertices differing in one bit. */
static void draw_cube(const double p[8][2], const int ok[8], int ox, int oy, int color)
{
    setcolor(color);
    for (int v = 0; v < 8; v++)
        for (int bit = 1; bit < 8; bit <<= 1) {
            int w = v | bit;
            if (w == v || !ok[v] || !ok[w])
                continue;
            line(lab_sx(ox, p[v][0]), lab_sy(oy, p[v][1]), lab_sx(ox, p[w][0]), lab_sy(oy, p[w][1]));
        }
}

/* The cube after the first k + 1 matrices (all of M from the composite's M
 * step on), projected. */
static void partial(const struct lab_xform3d *c, int k, double p[8][2], int ok[8])
{
    lab_mat4 m = lab_mat4_identity();
    for (int i = 0; i <= k && i < c->nchain; i++)
        m = lab_mat4_mul(c->chain[i], m);
    for (int v = 0; v < 8; v++) {
        double q[3];
        lab_mat4_apply(&m, c->in[v], q);
        ok[v] = project(c->proj, c->d, q, p[v]);
    }
}

/* Step k: the original (left) and the cube after this step's matrix
 * (right; before it dotted), both projected, at one zoom that fits every
 * image; the last step is the projection with the screen coordinates. */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct lab_xform3d *c = r->data;
    int steps = lab_trace_steps(&r->trace);
    if (k >= steps)
        k = steps - 1;
    static const char legend[] = "left: the cube; right: after this step (dotted: before it), projected";
    double box[4] = { 0, 0, 0, 0 }, p[8][2], before[8][2];
    int ok[8], okb[8];
    for (int s = -1; s < c->nchain; s++) {
        partial(c, s, p, ok);
        for (int v = 0; v < 8; v++)
            if (ok[v]) {
                if (p[v][0] < box[0]) box[0] = p[v][0];
                if (p[v][1] < box[1]) box[1] = p[v][1];
                if (p[v][0] > box[2]) box[2] = p[v][0];
                if (p[v][1] > box[3]) box[3] = p[v][1];
            }
    }
    partial(c, k, p, ok);
    partial(c, k - 1, before, okb);
    lab_caption(a->module);
    struct lab_frame f;
    lab_frame_current(&f);
    int l, t, rt, b, ox, oy;
    lab_step_area(r, k, legend, &l, &t, &rt, &b);
    int mid = (l + rt) / 2;
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f.scale);
    lab_label(l, t - f.lh, LIGHTCYAN, "original");
    lab_label(mid + 8 * f.scale, t - f.lh, YELLOW, "%s", k < c->nchain ? "this step" : lab_choice_word(a, "op"));
    setcolor(DARKGRAY);
    line(mid, f.top, mid, b + f.lh);
    double z = lab_scene_fit(box[0] - 10, box[1] - 10, box[2] + 10, box[3] + 10, l, t, mid - 8 * f.scale, b,
                             f.scale, &ox, &oy);
    draw_cube(c->pin, c->vin, ox, oy, LIGHTCYAN);
    lab_scene_fit(box[0] - 10, box[1] - 10, box[2] + 10, box[3] + 10, mid + 8 * f.scale, t, rt, b, f.scale, &ox,
                  &oy);
    if (k > 0 && k < c->nchain) {
        setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
        draw_cube(before, okb, ox, oy, LIGHTGRAY);
        setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    }
    draw_cube(p, ok, ox, oy, YELLOW);
    lab_scene_zoomed(z, l, t);
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    draw_step(a, r, lab_trace_steps(&r->trace) - 1);
}

static const struct lab_qa pre[] = {
    { "What is a transformation in computer graphics?",
      "A rule that changes the position, orientation, size or shape of an object: a function from "
      "points to points, for the affine ones a matrix in homogeneous coordinates." },
    { "What is a composite transformation?",
      "A sequence of transformations combined into one by multiplying their matrices (the first "
      "applied is the rightmost factor); the order matters because matrix products do not commute." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What is the viewing transformation?",
      "The transformation from world coordinates to the viewer's (camera) coordinates, followed by "
      "projection onto the view plane and mapping to the viewport on the screen." },
    { "What is a scaling transformation?",
      "Multiplying the coordinates by factors (sx, sy, sz) about a fixed point (here the origin): "
      "factors > 1 enlarge, < 1 shrink, negative ones also reflect." },
    { NULL, NULL }
};

const struct lab_module lab_module_transform3d = {
    .name = "transform3d",
    .number = "10",
    .title = "3D transformations of a cube",
    .aim = "Translate, rotate about x, y and z, scale and compose on a cube, with 4x4 matrices, "
           "and show it by orthographic, oblique or perspective projection.",
    .method = "Vertices (x, y, z, 1) times M; composite M = T Rz Ry Rx S. Project: orthographic "
              "drops z; oblique adds z/2 along 45 degrees; perspective divides by (d - z)/d.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
};
