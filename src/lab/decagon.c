/*
 * decagon.c - Experiment 12: a decagon.
 *
 * regular: vertex k (k = 0..9) at angle start + 36k degrees on the circle of
 * radius r around (xc, yc): x = xc + r cos, y = yc - r sin (screen y down).
 * manual: the ten-sided figure of the manual's program, its ten lines
 * joined end to end (a closed, self-intersecting ten-sided polygon).
 */
#include <graphics.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "geom.h"
#include "views.h"

static const struct lab_param params[] = {
    { "kind", LAB_CHOICE, 0, 0, "regular", "regular|manual", "a regular decagon, or the manual's figure", 0, 0 },
    { "xc", LAB_INT, 0, 639, "320", NULL, "centre x (regular)", 0, 0 },
    { "yc", LAB_INT, 0, 479, "250", NULL, "centre y (regular)", 0, 0 },
    { "r", LAB_INT, 1, 1000, "180", NULL, "circumradius (regular)", 0, 0 },
    { "start", LAB_REAL, -360, 360, "90", NULL, "angle of the first vertex, degrees (regular)", 0, 0 },
};

struct deca {
    int pts[2 * 11];
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct deca *d = calloc(1, sizeof *d);
    if (!d)
        return lab_fail(r, "out of memory");
    r->data = d;
    struct lab_trace *t = &r->trace;
    if (!strcmp(lab_choice_word(a, "kind"), "manual")) {
        static const int man[20] = { 100, 100, 200, 20, 25, 250, 175, 175, 230, 330,
                                     132, 123, 210, 190, 321, 234, 345, 267, 324, 354 };
        memcpy(d->pts, man, sizeof man);
        lab_trace_note(t, "the manual's ten vertices, joined in order and back to the first");
        lab_trace_header(t, "k|x|y");
        for (int k = 0; k < 10; k++)
            lab_trace_row(t, "%d|%d|%d", k, man[2 * k], man[2 * k + 1]);
    } else {
        int xc = lab_int(a, "xc"), yc = lab_int(a, "yc"), rad = lab_int(a, "r");
        double st = lab_real(a, "start");
        lab_trace_note(t, "interior angle 144 degrees, central angle 36, side = 2 r sin 18 = %.3f",
                       2 * rad * sin(M_PI / 10));
        lab_trace_header(t, "k|angle|x|y");
        for (int k = 0; k < 10; k++) {
            double c, s;
            lab_cos_sin(st + 36.0 * k, &c, &s);
            d->pts[2 * k] = lab_iround(xc + rad * c);
            d->pts[2 * k + 1] = lab_iround(yc - rad * s);
            double ang = fmod(st + 36.0 * k, 360); /* the same direction, as a student writes it */
            lab_trace_row(t, "%d|%g|%d|%d", k, ang < 0 ? ang + 360 : ang, d->pts[2 * k], d->pts[2 * k + 1]);
        }
    }
    d->pts[20] = d->pts[0];
    d->pts[21] = d->pts[1];
    return 0;
}

/* Step k: vertices 0..k joined, vertex k marked; the last step closes the
 * decagon (the manual's screen coordinates, drawn as they say). */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct deca *d = r->data;
    if (k > 9)
        k = 9;
    char legend[128];
    snprintf(legend, sizeof legend, "%s decagon: drawpoly through 10 vertices and back to the first",
             lab_choice_word(a, "kind"));
    lab_caption(a->module);
    /* Placed and zoomed by the decagon's extent. */
    double box[4] = { d->pts[0], d->pts[1], d->pts[0], d->pts[1] };
    for (int i = 1; i < 10; i++)
        for (int e = 0; e < 2; e++) {
            if (d->pts[2 * i + e] < box[e]) box[e] = d->pts[2 * i + e];
            if (d->pts[2 * i + e] > box[e + 2]) box[e + 2] = d->pts[2 * i + e];
        }
    struct lab_frame f;
    lab_frame_current(&f);
    struct lab_screen_map m;
    lab_step_screen(r, k, legend, box[0] - 8, box[1] - 14, box[2] + 16, box[3] + 8, &m);
    int pts[22];
    for (int i = 0; i < 11; i++) {
        pts[2 * i] = lab_mx(&m, d->pts[2 * i]);
        pts[2 * i + 1] = lab_my(&m, d->pts[2 * i + 1]);
    }
    setcolor(YELLOW);
    drawpoly(k == 9 ? 11 : k + 1, pts);
    for (int i = 0; i <= k; i++)
        lab_label(pts[2 * i] + 4 * f.scale, pts[2 * i + 1] - 10 * f.scale, i == k && k < 9 ? YELLOW : LIGHTGRAY,
                  "%d", i);
    if (k < 9) {
        setcolor(LIGHTRED);
        circle(pts[2 * k], pts[2 * k + 1], 4 * f.scale);
    }
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    draw_step(a, r, 9);
}

static const struct lab_qa pre[] = {
    { "Describe blobby objects.",
      "Objects without a fixed shape that change form when they move or meet (drops, molten "
      "metal, molecules), modelled by density functions (e.g. Gaussian bumps) summed and drawn "
      "where the total reaches a threshold." },
    { "Can reflection be done in 3 dimensions?",
      "Yes, each a 4x4 matrix like the 2D ones. About a plane: the xy plane gives z' = -z "
      "(diag(1, 1, -1, 1)); about an axis: the x axis gives y' = -y, z' = -z; about the origin: "
      "all three signs change. A reflection about a plane (or the origin) has determinant -1: it "
      "turns a right-handed object into its mirror image, which no 3D rotation (determinant +1) "
      "can do. Reflection about an axis has determinant +1: it is the 180 degree rotation about "
      "that axis." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What do you understand by colour filling?",
      "Painting the inside of a closed area in a colour or pattern: setfillstyle with fillpoly or "
      "floodfill in BGI; algorithms in experiment 13." },
    { "What is a B-spline?",
      "A smooth curve made of polynomial pieces joined with continuous derivatives, controlled "
      "by control points; each point influences only a few pieces (local control), unlike a "
      "Bezier curve." },
    { NULL, NULL }
};

const struct lab_module lab_module_decagon = {
    .name = "decagon",
    .number = "12",
    .title = "Decagon",
    .aim = "Draw a ten-sided polygon: a regular decagon from its centre and radius, or the manual's figure.",
    .method = "Regular: vertices at start + 36k degrees (k = 0..9) on the circumcircle, joined in order "
              "with drawpoly (11 points, the last equal to the first).",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
};
