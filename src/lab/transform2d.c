/*
 * transform2d.c - Experiment 7: 2D transformations with 3x3 homogeneous matrices.
 *
 * A point is the column (x, y, 1); every transformation is a matrix M and
 * the image of a point is M * (x, y, 1). Transformations about a point
 * other than the origin are composites: move that point to the origin, do
 * the basic transformation, move it back:  T(p) * B * T(-p).
 * Reflection about any line goes through the origin the same way: move the
 * line to pass through the origin, rotate it onto the x axis, reflect about
 * x, rotate and move back. Scenes use mathematical axes (y up) centred on
 * the screen.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <graphics.h>

#include "geom.h"
#include "views.h"

static const struct lab_param params[] = {
    { "op", LAB_CHOICE, 0, 0, "rotate-pivot",
      "translate|rotate|rotate-pivot|scale|scale-fixed|reflect-x|reflect-y|reflect-origin|"
      "reflect-yx|reflect-line|shear-x|shear-y|composite",
      "the transformation (composite: translate, then rotate about the origin, then scale)", 0, 0 },
    { "points", LAB_POINTS, -1000, 1000, "20,20 120,20 120,80 70,120 20,80", NULL,
      "the object's vertices (mathematical axes, origin at the screen centre)", 1, LAB_MAX_POINTS },
    { "tx", LAB_REAL, -300, 300, "100", NULL, "translation along x", 0, 0 },
    { "ty", LAB_REAL, -300, 300, "50", NULL, "translation along y", 0, 0 },
    { "angle", LAB_REAL, -3600, 3600, "90", NULL,
      "rotation angle in degrees, counter-clockwise (reflect-line: direction of the line)", 0, 0 },
    { "sx", LAB_REAL, -10, 10, "1.5", NULL, "scale factor along x", 0, 0 },
    { "sy", LAB_REAL, -10, 10, "0.5", NULL, "scale factor along y", 0, 0 },
    { "px", LAB_REAL, -1000, 1000, "20", NULL, "pivot / fixed point x (reflect-line: a point of the line)", 0, 0 },
    { "py", LAB_REAL, -1000, 1000, "20", NULL, "pivot / fixed point y", 0, 0 },
    { "sh", LAB_REAL, -10, 10, "0.5", NULL, "shear factor (shx for shear-x, shy for shear-y)", 0, 0 },
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct lab_xform2d *d = calloc(1, sizeof *d);
    if (!d)
        return lab_fail(r, "out of memory");
    r->data = d;
    const double *xy;
    d->n = lab_points(a, "points", &xy);
    memcpy(d->in, xy, sizeof(double) * 2 * (size_t)d->n);
    const char *op = lab_choice_word(a, "op");
    double tx = lab_real(a, "tx"), ty = lab_real(a, "ty"), ang = lab_real(a, "angle");
    double sx = lab_real(a, "sx"), sy = lab_real(a, "sy"), px = lab_real(a, "px"), py = lab_real(a, "py");
    double sh = lab_real(a, "sh");
    struct lab_trace *t = &r->trace;
    lab_mat3 m;
    /* Step k shows the object after the first k + 1 matrices; a composite's
     * last step is M and the points, a single matrix has just that step. */
    lab_trace_set_step(t, 0);

    if (!strcmp(op, "translate")) {
        m = lab_mat3_translate(tx, ty);
        lab_mat3_note(t, "T(tx, ty): x' = x + tx, y' = y + ty", &m);
    } else if (!strcmp(op, "rotate")) {
        m = lab_mat3_rotate(ang);
        lab_mat3_note(t, "R(angle) about the origin: x' = x cos - y sin, y' = x sin + y cos", &m);
    } else if (!strcmp(op, "scale")) {
        m = lab_mat3_scale(sx, sy);
        lab_mat3_note(t, "S(sx, sy) about the origin: x' = sx x, y' = sy y", &m);
    } else if (!strcmp(op, "rotate-pivot") || !strcmp(op, "scale-fixed")) {
        int rot = op[0] == 'r';
        lab_mat3 to = lab_mat3_translate(-px, -py), back = lab_mat3_translate(px, py);
        lab_mat3 b = rot ? lab_mat3_rotate(ang) : lab_mat3_scale(sx, sy);
        lab_mat3_note(t, "T(-px, -py): the pivot to the origin", &to);
        lab_trace_set_step(t, 1);
        lab_mat3_note(t, rot ? "R(angle)" : "S(sx, sy)", &b);
        lab_trace_set_step(t, 2);
        lab_mat3_note(t, "T(px, py): back", &back);
        lab_trace_set_step(t, 3);
        m = lab_mat3_mul(back, lab_mat3_mul(b, to));
        d->chain[0] = to, d->chain[1] = b, d->chain[2] = back, d->nchain = 3;
        lab_mat3_note(t, rot ? "M = T(p) R T(-p)" : "M = T(p) S T(-p)", &m);
        d->has_pivot = 1;
    } else if (!strcmp(op, "reflect-x")) {
        m = lab_mat3_scale(1, -1);
        lab_mat3_note(t, "reflection about the x axis: y' = -y", &m);
    } else if (!strcmp(op, "reflect-y")) {
        m = lab_mat3_scale(-1, 1);
        lab_mat3_note(t, "reflection about the y axis: x' = -x", &m);
    } else if (!strcmp(op, "reflect-origin")) {
        m = lab_mat3_scale(-1, -1);
        lab_mat3_note(t, "reflection about the origin: x' = -x, y' = -y", &m);
    } else if (!strcmp(op, "reflect-yx")) {
        m = lab_mat3_identity();
        m.m[0][0] = m.m[1][1] = 0;
        m.m[0][1] = m.m[1][0] = 1;
        lab_mat3_note(t, "reflection about y = x: x' = y, y' = x", &m);
    } else if (!strcmp(op, "reflect-line")) {
        /* The line through (px, py) in direction angle (slope tan(angle)). */
        lab_mat3 to = lab_mat3_translate(-px, -py), back = lab_mat3_translate(px, py);
        lab_mat3 rot = lab_mat3_rotate(-ang), unrot = lab_mat3_rotate(ang), mx = lab_mat3_scale(1, -1);
        lab_trace_set_step(t, -1);
        lab_trace_note(t, "line through (%g, %g) at %g degrees", px, py, ang);
        lab_trace_set_step(t, 0);
        lab_mat3_note(t, "T(-p): the line through the origin", &to);
        lab_trace_set_step(t, 1);
        lab_mat3_note(t, "R(-angle): the line onto the x axis", &rot);
        lab_trace_set_step(t, 2);
        lab_mat3_note(t, "reflect about x", &mx);
        lab_trace_set_step(t, 3);
        lab_mat3 home = lab_mat3_mul(back, unrot);
        lab_mat3_note(t, "R(angle), then T(p): back", &home);
        lab_trace_set_step(t, 4);
        m = lab_mat3_mul(back, lab_mat3_mul(unrot, lab_mat3_mul(mx, lab_mat3_mul(rot, to))));
        d->chain[0] = to, d->chain[1] = rot, d->chain[2] = mx, d->chain[3] = home, d->nchain = 4;
        lab_mat3_note(t, "M = T(p) R(angle) Mx R(-angle) T(-p)", &m);
        d->has_line = 1;
    } else if (!strcmp(op, "shear-x")) {
        m = lab_mat3_shear(sh, 0);
        lab_mat3_note(t, "x-shear: x' = x + shx y", &m);
    } else if (!strcmp(op, "shear-y")) {
        m = lab_mat3_shear(0, sh);
        lab_mat3_note(t, "y-shear: y' = y + shy x", &m);
    } else { /* composite */
        lab_mat3 T = lab_mat3_translate(tx, ty), R = lab_mat3_rotate(ang), S = lab_mat3_scale(sx, sy);
        lab_mat3_note(t, "T(tx, ty) first", &T);
        lab_trace_set_step(t, 1);
        lab_mat3_note(t, "then R(angle)", &R);
        lab_trace_set_step(t, 2);
        lab_mat3_note(t, "then S(sx, sy)", &S);
        lab_trace_set_step(t, 3);
        m = lab_mat3_mul(S, lab_mat3_mul(R, T));
        d->chain[0] = T, d->chain[1] = R, d->chain[2] = S, d->nchain = 3;
        lab_mat3_note(t, "M = S R T (the rightmost applies first)", &m);
    }
    d->m = m;
    if (d->nchain == 0)
        d->chain[0] = m, d->nchain = 1;
    d->px = px;
    d->py = py;
    d->angle = ang;
    lab_trace_header(t, "point|x|y|x'|y'");
    for (int i = 0; i < d->n; i++) {
        lab_mat3_apply(&m, d->in[2 * i], d->in[2 * i + 1], &d->out[2 * i], &d->out[2 * i + 1]);
        double ox = fabs(d->out[2 * i]) < 5e-10 ? 0 : d->out[2 * i];
        double oy = fabs(d->out[2 * i + 1]) < 5e-10 ? 0 : d->out[2 * i + 1];
        lab_trace_row(t, "%c|%g|%g|%.3f|%.3f", 'A' + i % 26, d->in[2 * i], d->in[2 * i + 1], ox, oy);
    }
    return 0;
}

/* The object after the first k + 1 matrices of the chain (all of M past it). */
static void partial(const struct lab_xform2d *d, int k, double *out)
{
    lab_mat3 p = lab_mat3_identity();
    for (int i = 0; i <= k && i < d->nchain; i++)
        p = lab_mat3_mul(d->chain[i], p);
    for (int i = 0; i < d->n; i++)
        lab_mat3_apply(&p, d->in[2 * i], d->in[2 * i + 1], &out[2 * i], &out[2 * i + 1]);
}

static void grow(double *box, double x, double y)
{
    if (x < box[0]) box[0] = x;
    if (y < box[1]) box[1] = y;
    if (x > box[2]) box[2] = x;
    if (y > box[3]) box[3] = y;
}

/* Step k: the object (cyan), before this step's matrix (grey) and after it
 * (yellow); the view fits the object, every image of it and the origin. */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct lab_xform2d *d = r->data;
    int steps = lab_trace_steps(&r->trace);
    if (k >= steps)
        k = steps - 1;
    static const char legend[] = "cyan: the object; grey: before this step; yellow: after it";
    double before[2 * LAB_MAX_POINTS], after[2 * LAB_MAX_POINTS], img[2 * LAB_MAX_POINTS];
    partial(d, k - 1, before);
    partial(d, k, after);
    double box[4] = { 0, 0, 0, 0 };
    for (int s = -1; s < d->nchain; s++) {
        partial(d, s, img);
        for (int i = 0; i < d->n; i++)
            grow(box, img[2 * i], img[2 * i + 1]);
    }
    if (d->has_pivot || d->has_line)
        grow(box, d->px, d->py);
    lab_caption(a->module);
    struct lab_frame f;
    lab_frame_current(&f);
    const int u = f.scale;
    int l, t, rt, b, ox, oy;
    lab_step_area(r, k, legend, &l, &t, &rt, &b);
    double z = lab_scene_fit(box[0] - 20, box[1] - 20, box[2] + 20, box[3] + 20, l, t, rt, b, u, &ox, &oy);
    lab_axes(ox, oy);
    lab_scene_zoomed(z, l, t - f.lh);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, u);
    if (d->has_line) {
        double c, s;
        lab_cos_sin(d->angle, &c, &s);
        double reach = 2 * (box[2] - box[0] + box[3] - box[1]) + 900;
        setcolor(BROWN);
        line(lab_sx(ox, d->px - reach * c), lab_sy(oy, d->py - reach * s), lab_sx(ox, d->px + reach * c),
             lab_sy(oy, d->py + reach * s));
    }
    if (!strcmp(lab_choice_word(a, "op"), "reflect-yx")) {
        double e = box[2] - box[0] + box[3] - box[1] + 240;
        setcolor(BROWN);
        line(lab_sx(ox, -e), lab_sy(oy, -e), lab_sx(ox, e), lab_sy(oy, e));
    }
    lab_poly(ox, oy, d->n, d->in, LIGHTCYAN);
    if (k > 0 && k < d->nchain + 1) {
        setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
        lab_poly(ox, oy, d->n, before, LIGHTGRAY);
        setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    }
    lab_poly(ox, oy, d->n, after, YELLOW);
    for (int i = 0; i < d->n; i++) {
        lab_label(lab_sx(ox, d->in[2 * i]) + 3 * u, lab_sy(oy, d->in[2 * i + 1]) + 3 * u, LIGHTCYAN, "%c",
                  'A' + i % 26);
        lab_label(lab_sx(ox, after[2 * i]) + 3 * u, lab_sy(oy, after[2 * i + 1]) + 3 * u, YELLOW, "%c'",
                  'A' + i % 26);
    }
    if (d->has_pivot || d->has_line) {
        setcolor(LIGHTRED);
        circle(lab_sx(ox, d->px), lab_sy(oy, d->py), 3 * u);
    }
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    draw_step(a, r, lab_trace_steps(&r->trace) - 1);
}

static const struct lab_qa pre[] = {
    { "(As printed: the insertion condition of a linked queue.) What is checked before inserting?",
      "The manual's question belongs to data structures: before inserting into a linked queue "
      "one checks that a new node could be allocated (no overflow). For this experiment: "
      "check that the transformation is defined, e.g. a non-zero scale factor if it must be undone." },
    { "(As printed: the deletion condition of a linked queue.) What is checked before deleting?",
      "That the queue is not empty (front != NULL). Here the analogue is checking that the "
      "object has vertices before transforming it." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What is the matrix form of translation?",
      "In homogeneous coordinates [x' y' 1]^T = [[1 0 tx] [0 1 ty] [0 0 1]] [x y 1]^T; this is "
      "why the third coordinate is used: translation becomes a matrix product like the others." },
    { "How do we differentiate between skewing and shearing?",
      "They are two names for the same transformation: x' = x + shx y (x-shear) or y' = y + shy x "
      "(y-shear). One coordinate changes in proportion to the other, areas are preserved." },
    { NULL, NULL }
};

const struct lab_module lab_module_transform2d = {
    .name = "transform2d",
    .number = "7",
    .title = "2D transformations",
    .aim = "Translate, rotate, scale, reflect and shear a polygon with 3x3 homogeneous matrices, "
           "also about an arbitrary point or line, and compose them.",
    .method = "Each transformation is a 3x3 matrix acting on (x, y, 1). About a pivot p: "
              "T(p) B T(-p). Reflection about a line: move it through the origin, rotate it onto "
              "the x axis, reflect, rotate and move back. Composites multiply the matrices, the "
              "first transformation rightmost.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
};
