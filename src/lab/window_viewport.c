/*
 * window_viewport.c - Experiment 8 (viewing part): window-to-viewport mapping.
 *
 * A point keeps its relative position: (xw - xwmin)/(xwmax - xwmin) =
 * (xv - xvmin)/(xvmax - xvmin), so
 *   xv = xvmin + (xw - xwmin) * sx,   sx = (xvmax - xvmin)/(xwmax - xwmin)
 *   yv = yvmin + (yw - ywmin) * sy,   sy = (yvmax - yvmin)/(ywmax - ywmin)
 * The window is in world coordinates (y up); the viewport is given in the
 * same orientation on the screen and flipped only when drawn. An empty
 * window (xwmax = xwmin) has no mapping: refused, never divided by.
 */
#include <graphics.h>
#include <stdlib.h>
#include <string.h>

#include "clip.h"
#include "views.h"

static const struct lab_param params[] = {
    { "xwmin", LAB_REAL, -1000, 1000, "0", NULL, "window left (world)", 0, 0 },
    { "ywmin", LAB_REAL, -1000, 1000, "0", NULL, "window bottom (world)", 0, 0 },
    { "xwmax", LAB_REAL, -1000, 1000, "100", NULL, "window right (world)", 0, 0 },
    { "ywmax", LAB_REAL, -1000, 1000, "100", NULL, "window top (world)", 0, 0 },
    { "xvmin", LAB_REAL, 0, 639, "360", NULL, "viewport left (screen)", 0, 0 },
    { "yvmin", LAB_REAL, 0, 479, "120", NULL, "viewport bottom (measured up from the screen bottom)", 0, 0 },
    { "xvmax", LAB_REAL, 0, 639, "600", NULL, "viewport right (screen)", 0, 0 },
    { "yvmax", LAB_REAL, 0, 479, "280", NULL, "viewport top (measured up from the screen bottom)", 0, 0 },
    { "points", LAB_POINTS, -1000, 1000, "20,20 80,20 80,60 50,85 20,60", NULL,
      "the object in world coordinates", 1, LAB_MAX_POINTS },
};

struct wv {
    double w[4], v[4]; /* xmin ymin xmax ymax */
    double sx, sy;
    int n;
    double in[2 * LAB_MAX_POINTS], out[2 * LAB_MAX_POINTS];
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct wv *d = calloc(1, sizeof *d);
    if (!d)
        return lab_fail(r, "out of memory");
    r->data = d;
    static const char *const names[8] = { "xwmin", "ywmin", "xwmax", "ywmax", "xvmin", "yvmin", "xvmax", "yvmax" };
    for (int i = 0; i < 4; i++) {
        d->w[i] = lab_real(a, names[i]);
        d->v[i] = lab_real(a, names[4 + i]);
    }
    if (d->w[2] <= d->w[0] || d->w[3] <= d->w[1])
        return lab_fail(r, "the window needs xwmin < xwmax and ywmin < ywmax");
    if (d->v[2] <= d->v[0] || d->v[3] <= d->v[1])
        return lab_fail(r, "the viewport needs xvmin < xvmax and yvmin < yvmax");
    d->sx = (d->v[2] - d->v[0]) / (d->w[2] - d->w[0]);
    d->sy = (d->v[3] - d->v[1]) / (d->w[3] - d->w[1]);
    struct lab_trace *t = &r->trace;
    lab_trace_note(t, "sx = (xvmax - xvmin)/(xwmax - xwmin) = %g/%g = %.4f", d->v[2] - d->v[0], d->w[2] - d->w[0],
                   d->sx);
    lab_trace_note(t, "sy = (yvmax - yvmin)/(ywmax - ywmin) = %g/%g = %.4f", d->v[3] - d->v[1], d->w[3] - d->w[1],
                   d->sy);
    lab_trace_note(t, "xv = xvmin + (xw - xwmin) sx,  yv = yvmin + (yw - ywmin) sy");
    lab_trace_header(t, "point|xw|yw|xv|yv");
    const double *xy;
    d->n = lab_points(a, "points", &xy);
    memcpy(d->in, xy, sizeof(double) * 2 * (size_t)d->n);
    for (int i = 0; i < d->n; i++) {
        d->out[2 * i] = d->v[0] + (d->in[2 * i] - d->w[0]) * d->sx;
        d->out[2 * i + 1] = d->v[1] + (d->in[2 * i + 1] - d->w[1]) * d->sy;
        lab_trace_row(t, "%c|%g|%g|%.2f|%.2f", 'A' + i % 26, d->in[2 * i], d->in[2 * i + 1], d->out[2 * i],
                      d->out[2 * i + 1]);
    }
    return 0;
}

/* Step k: point k of the object mapped from the window to the viewport;
 * the viewport's picture grows point by point (closed at the last step). */
static void draw_step(const struct lab_args *a, const struct lab_result *r, int k)
{
    const struct wv *d = r->data;
    if (k >= d->n)
        k = d->n - 1;
    char legend[96];
    snprintf(legend, sizeof legend, "sx = %.4f  sy = %.4f; red: point %c in both", d->sx, d->sy, 'A' + k % 26);
    lab_caption(a->module);
    /* The 640x480 layout (the viewport is in its screen coordinates), fitted
     * by its extent to the canvas's scene area. */
    struct lab_frame f;
    lab_frame_current(&f);
    struct lab_screen_map m;
    /* The box: the world pane with its label, the viewport with its label. */
    char vlabel[128];
    snprintf(vlabel, sizeof vlabel, "viewport (%g,%g)-(%g,%g)", d->v[0], d->v[1], d->v[2], d->v[3]);
    double lw = 8.0 * (double)strlen(vlabel);
    double x1 = d->v[0] + lw > d->v[2] ? d->v[0] + lw : d->v[2];
    double y0 = 479 - d->v[3] < 100 ? 479 - d->v[3] : 100, y1 = 479 - d->v[1] + 16 > 392 ? 479 - d->v[1] + 16 : 392;
    lab_step_screen(r, k, legend, d->v[0] < 24 ? d->v[0] : 24, y0 - 4, x1 > 316 ? x1 + 4 : 320, y1, &m);
    /* The world on the left: the window scaled to 280 x 280 at (30, 100). */
    double ww = d->w[2] - d->w[0], wh = d->w[3] - d->w[1];
    double zoom = 280.0 / (ww > wh ? ww : wh);
    int wpx[2 * LAB_MAX_POINTS], vpx[2 * LAB_MAX_POINTS];
    for (int i = 0; i < d->n; i++) {
        wpx[2 * i] = lab_mx(&m, 30 + (d->in[2 * i] - d->w[0]) * zoom);
        wpx[2 * i + 1] = lab_my(&m, 380 - (d->in[2 * i + 1] - d->w[1]) * zoom);
        vpx[2 * i] = lab_mx(&m, d->out[2 * i]);
        vpx[2 * i + 1] = lab_my(&m, 479 - d->out[2 * i + 1]);
    }
    setcolor(WHITE);
    rectangle(lab_mx(&m, 30), lab_my(&m, 380 - wh * zoom), lab_mx(&m, 30 + ww * zoom), lab_my(&m, 380));
    lab_label(lab_mx(&m, 30), lab_my(&m, 380) + 6 * f.scale, WHITE, "window (%g,%g)-(%g,%g)", d->w[0], d->w[1],
              d->w[2], d->w[3]);
    setcolor(LIGHTCYAN);
    for (int i = 0; i < d->n; i++) {
        int j = (i + 1) % d->n;
        line(wpx[2 * i], wpx[2 * i + 1], wpx[2 * j], wpx[2 * j + 1]);
    }
    /* The screen on the right: the viewport as given (y measured up from the bottom). */
    setcolor(YELLOW);
    rectangle(lab_mx(&m, d->v[0]), lab_my(&m, 479 - d->v[3]), lab_mx(&m, d->v[2]), lab_my(&m, 479 - d->v[1]));
    lab_label(lab_mx(&m, d->v[0]), lab_my(&m, 479 - d->v[1]) + 6 * f.scale, YELLOW, "%s", vlabel);
    /* Its picture grows point by point, closed at the last step. */
    setcolor(LIGHTGREEN);
    for (int i = 0; i < (k == d->n - 1 ? d->n : k); i++) {
        int j = (i + 1) % d->n;
        line(vpx[2 * i], vpx[2 * i + 1], vpx[2 * j], vpx[2 * j + 1]);
    }
    setcolor(LIGHTRED);
    circle(wpx[2 * k], wpx[2 * k + 1], 4 * f.scale);
    circle(vpx[2 * k], vpx[2 * k + 1], 4 * f.scale);
    lab_step_view(r, k, legend);
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    const struct wv *d = r->data;
    draw_step(a, r, d->n - 1);
}

static const struct lab_qa pre[] = {
    { "What are a window and a viewport?",
      "The window is the rectangle of the world (in world coordinates) that we want to see; the "
      "viewport is the rectangle of the screen (device coordinates) where it is shown." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What happens when sx != sy?",
      "The picture is stretched differently in x and y (distorted); to keep shapes, choose the "
      "viewport with the window's aspect ratio, or use the smaller factor for both." },
    { NULL, NULL }
};

const struct lab_module lab_module_window_viewport = {
    .name = "window-viewport",
    .number = "8.1",
    .title = "Window-to-viewport mapping",
    .aim = "Map an object from a world window onto a screen viewport, keeping relative positions.",
    .method = "sx = (xvmax-xvmin)/(xwmax-xwmin), sy likewise; xv = xvmin + (xw-xwmin) sx, "
              "yv = yvmin + (yw-ywmin) sy (a scaling about the window corner, then a translation).",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
    .draw_step = draw_step,
};
