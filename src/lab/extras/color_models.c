/*
 * color_models.c - Syllabus extra S9 (AKTU syllabus item 9): converting between colour models.
 *
 * One colour, typed in any of RGB, HSV, HLS, CMY, CMYK or YIQ, shown in all
 * six, with a swatch in true colour (COLOR(r,g,b)) and gradients along the
 * hue, saturation, value and lightness axes through it.
 */
#include <graphics.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "colorspace.h"
#include "lab.h"
#include "views.h"

enum { M_RGB, M_HSV, M_HLS, M_CMY, M_CMYK, M_YIQ };

static const struct lab_param params[] = {
    { "model", LAB_CHOICE, 0, 0, "rgb", "rgb|hsv|hls|cmy|cmyk|yiq",
      "the model c1..c4 are given in", 0, 0 },
    { "c1", LAB_REAL, 0, 360, "255", NULL,
      "R 0-255 | H 0-360 (hsv, hls) | C 0-1 (cmy, cmyk) | Y 0-1 (yiq)", 0, 0 },
    { "c2", LAB_REAL, -1, 255, "140", NULL,
      "G 0-255 | S 0-1 (hsv) | L 0-1 (hls) | M 0-1 | I -0.596..0.596 (yiq)", 0, 0 },
    { "c3", LAB_REAL, -1, 255, "0", NULL,
      "B 0-255 | V 0-1 (hsv) | S 0-1 (hls) | Y 0-1 | Q -0.523..0.523 (yiq)", 0, 0 },
    { "c4", LAB_REAL, 0, 1, "0", NULL, "K 0-1 (cmyk only)", 0, 0 },
};

/* What draw() needs: the colour in every model. */
struct colors {
    double rgb[3];   /* 0..1 */
    double hsv[3], hls[3], cmy[3], cmyk[4], yiq[3];
    int clipped;     /* the input was outside the RGB cube (YIQ) */
};

static int in(double v, double lo, double hi) { return v >= lo - 1e-12 && v <= hi + 1e-12; }

static int compute(const struct lab_args *a, struct lab_result *r)
{
    int model = lab_choice(a, "model");
    double c1 = lab_real(a, "c1"), c2 = lab_real(a, "c2"), c3 = lab_real(a, "c3");
    double c4 = lab_real(a, "c4");
    struct colors *c = calloc(1, sizeof *c);
    double *p = c ? c->rgb : NULL;

    if (!c)
        return lab_fail(r, "out of memory");
    r->data = c;
    r->free_data = free;
    switch (model) {
    case M_RGB:
        if (!in(c1, 0, 255) || !in(c2, 0, 255) || !in(c3, 0, 255))
            return lab_fail(r, "RGB components are 0..255");
        p[0] = c1 / 255;
        p[1] = c2 / 255;
        p[2] = c3 / 255;
        break;
    case M_HSV:
    case M_HLS:
        if (!in(c1, 0, 360) || !in(c2, 0, 1) || !in(c3, 0, 1))
            return lab_fail(r, "%s: the hue c1 is 0..360 degrees, c2 and c3 are 0..1",
                            model == M_HSV ? "HSV" : "HLS");
        if (model == M_HSV)
            lab_hsv_to_rgb(c1, c2, c3, &p[0], &p[1], &p[2]);
        else
            lab_hls_to_rgb(c1, c2, c3, &p[0], &p[1], &p[2]);
        break;
    case M_CMY:
    case M_CMYK:
        if (!in(c1, 0, 1) || !in(c2, 0, 1) || !in(c3, 0, 1))
            return lab_fail(r, "CMY and CMYK components are 0..1");
        if (model == M_CMY)
            lab_cmy_to_rgb(c1, c2, c3, &p[0], &p[1], &p[2]);
        else
            lab_cmyk_to_rgb(c1, c2, c3, c4, &p[0], &p[1], &p[2]);
        break;
    default:
        if (!in(c1, 0, 1) || !in(c2, -0.5957, 0.5957) || !in(c3, -0.5226, 0.5226))
            return lab_fail(r, "YIQ: Y is 0..1, I -0.596..0.596, Q -0.523..0.523");
        lab_yiq_to_rgb(c1, c2, c3, &p[0], &p[1], &p[2]);
        break;
    }
    for (int k = 0; k < 3; k++)
        c->clipped |= lab_color_clamp(&p[k]);

    lab_rgb_to_hsv(p[0], p[1], p[2], &c->hsv[0], &c->hsv[1], &c->hsv[2]);
    lab_rgb_to_hls(p[0], p[1], p[2], &c->hls[0], &c->hls[1], &c->hls[2]);
    lab_rgb_to_cmy(p[0], p[1], p[2], &c->cmy[0], &c->cmy[1], &c->cmy[2]);
    lab_rgb_to_cmyk(p[0], p[1], p[2], &c->cmyk[0], &c->cmyk[1], &c->cmyk[2], &c->cmyk[3]);
    lab_rgb_to_yiq(p[0], p[1], p[2], &c->yiq[0], &c->yiq[1], &c->yiq[2]);

    if (c->clipped)
        lab_trace_note(&r->trace, "outside the RGB cube: each of R, G, B clipped to 0..1");
    lab_trace_header(&r->trace, "model|1|2|3|4");
    lab_trace_row(&r->trace, "RGB (0-255)|%d|%d|%d|", lab_color_byte(p[0]), lab_color_byte(p[1]),
                  lab_color_byte(p[2]));
    lab_trace_row(&r->trace, "RGB|%.4f|%.4f|%.4f|", p[0], p[1], p[2]);
    lab_trace_row(&r->trace, "HSV|%.2f|%.4f|%.4f|", c->hsv[0], c->hsv[1], c->hsv[2]);
    lab_trace_row(&r->trace, "HLS|%.2f|%.4f|%.4f|", c->hls[0], c->hls[1], c->hls[2]);
    lab_trace_row(&r->trace, "CMY|%.4f|%.4f|%.4f|", c->cmy[0], c->cmy[1], c->cmy[2]);
    lab_trace_row(&r->trace, "CMYK|%.4f|%.4f|%.4f|%.4f", c->cmyk[0], c->cmyk[1], c->cmyk[2],
                  c->cmyk[3]);
    lab_trace_row(&r->trace, "YIQ|%.4f|%.4f|%.4f|", c->yiq[0], c->yiq[1], c->yiq[2]);
    return 0;
}

static int rgbcolor(double r, double g, double b)
{
    return COLOR(lab_color_byte(r), lab_color_byte(g), lab_color_byte(b));
}

/* A horizontal strip of 360 z columns (z: the scene's zoom); f gives the
 * colour of column t in 0..1. */
static void strip(int x, int y, const char *label, double mark,
                  void (*f)(const struct colors *, double, double *), const struct colors *c, double z)
{
    double rgb[3];
    int n = lab_iround(360 * z), u = lab_iround(z);

    lab_label(x, y - textheight("X") - 2, LIGHTGRAY, "%s", label);
    for (int i = 0; i < n; i++) {
        f(c, i / (n - 1.0), rgb);
        setcolor(rgbcolor(rgb[0], rgb[1], rgb[2]));
        line(x + i, y, x + i, y + lab_iround(20 * z));
    }
    /* a marker where the colour itself is */
    int mx = x + lab_iround(mark * (n - 1)), my = y + lab_iround(22 * z);
    setcolor(WHITE);
    line(mx, my, mx - 4 * u, my + 6 * u);
    line(mx, my, mx + 4 * u, my + 6 * u);
    line(mx - 4 * u, my + 6 * u, mx + 4 * u, my + 6 * u);
}

static void by_hue(const struct colors *c, double t, double *o)
{
    (void)c;
    lab_hsv_to_rgb(t * 359, 1, 1, &o[0], &o[1], &o[2]); /* column i is hue i degrees */
}
static void by_sat(const struct colors *c, double t, double *o)
{
    lab_hsv_to_rgb(c->hsv[0], t, c->hsv[2], &o[0], &o[1], &o[2]);
}
static void by_value(const struct colors *c, double t, double *o)
{
    lab_hsv_to_rgb(c->hsv[0], c->hsv[1], t, &o[0], &o[1], &o[2]);
}
static void by_light(const struct colors *c, double t, double *o)
{
    lab_hls_to_rgb(c->hls[0], t, c->hls[2], &o[0], &o[1], &o[2]);
}
static void by_luma(const struct colors *c, double t, double *o)
{
    (void)c;
    o[0] = o[1] = o[2] = t;
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    const struct colors *c = r->data;
    const double *p = c->rgb;

    lab_caption(a->module);
    /* The 640x480 layout stretched over the canvas, its text at the views' scale. */
    double z = lab_scene_zoom640();
#define Z(v) lab_iround((v) * z)
    settextstyle(DEFAULT_FONT, HORIZ_DIR, lab_text_scale(getmaxx() + 1, getmaxy() + 1));
    /* the swatch */
    setfillstyle(SOLID_FILL, rgbcolor(p[0], p[1], p[2]));
    bar(Z(20), Z(40), Z(200), Z(200));
    setcolor(WHITE);
    rectangle(Z(20) - 1, Z(40) - 1, Z(200) + 1, Z(200) + 1);
    /* its grey (the Y of YIQ: what a black-and-white set shows) */
    setfillstyle(SOLID_FILL, rgbcolor(c->yiq[0], c->yiq[0], c->yiq[0]));
    bar(Z(20), Z(206), Z(200), Z(236));
    lab_label(Z(24), Z(240), LIGHTGRAY, "Y (luma) %.3f", c->yiq[0]);

    int x = Z(230), y = Z(44), dy = Z(16);
    lab_label(x, y, WHITE, "RGB   %3d %3d %3d", lab_color_byte(p[0]), lab_color_byte(p[1]),
              lab_color_byte(p[2]));
    lab_label(x, y += dy, WHITE, "HSV   H %6.2f  S %.3f  V %.3f", c->hsv[0], c->hsv[1], c->hsv[2]);
    lab_label(x, y += dy, WHITE, "HLS   H %6.2f  L %.3f  S %.3f", c->hls[0], c->hls[1], c->hls[2]);
    lab_label(x, y += dy, WHITE, "CMY   C %.3f  M %.3f  Y %.3f", c->cmy[0], c->cmy[1], c->cmy[2]);
    lab_label(x, y += dy, WHITE, "CMYK  C %.3f  M %.3f  Y %.3f  K %.3f", c->cmyk[0], c->cmyk[1],
              c->cmyk[2], c->cmyk[3]);
    lab_label(x, y += dy, WHITE, "YIQ   Y %.3f  I %+.3f  Q %+.3f", c->yiq[0], c->yiq[1], c->yiq[2]);
    if (c->clipped)
        lab_label(x, y += dy, LIGHTRED, "(outside the RGB cube: clipped)");

    strip(Z(250), Z(190), "hue (HSV, S = V = 1)", c->hsv[0] / 359, by_hue, c, z);
    strip(Z(250), Z(250), "saturation (HSV)", c->hsv[1], by_sat, c, z);
    strip(Z(250), Z(310), "value (HSV)", c->hsv[2], by_value, c, z);
    strip(Z(250), Z(370), "lightness (HLS)", c->hls[1], by_light, c, z);
    strip(Z(250), Z(430), "grey ramp (Y)", c->yiq[0], by_luma, c, z);
#undef Z
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}

static const struct lab_qa pre[] = {
    { "Why are there several colour models?",
      "Each suits a job: RGB drives a screen's red, green and blue light; CMY(K) describes "
      "inks, which subtract light; HSV and HLS are how people pick colours (which hue, how "
      "pure, how bright); YIQ split brightness from colour so black-and-white TV could "
      "use Y alone." },
    { "What is the relation of CMY to RGB?",
      "Each ink absorbs one primary: C = 1 - R, M = 1 - G, Y = 1 - B (components 0..1)." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What are H, S and V of pure yellow (255, 255, 0)?",
      "max = 1, min = 0: V = 1, S = (max - min)/max = 1, and red and green are equal "
      "maxima: H = 60 degrees." },
    { "Why does CMYK add K?",
      "Equal C, M and Y make grey; printing that part with black ink alone is cheaper and "
      "a deeper black: K = 1 - max(R,G,B), the rest scaled by 1/(1 - K)." },
    { "What does YIQ's Y of a colour mean?",
      "Its luminance, 0.299 R + 0.587 G + 0.114 B: green looks brightest to the eye, "
      "blue darkest, so the weights differ." },
    { NULL, NULL }
};

const struct lab_module lab_module_color_models = {
    .name = "color-models",
    .number = "S9",
    .title = "Colour models: RGB, HSV, HLS, CMY, CMYK, YIQ",
    .aim = "Convert one colour between the RGB, HSV, HLS, CMY, CMYK and YIQ models and see "
           "it, and the axes of the hue models through it, in true colour.",
    .method = "Input in any model -> RGB (0..1) -> every other model.\n"
              "HSV: V = max, S = (max-min)/max, H from the largest component's sextant.\n"
              "HLS: L = (max+min)/2, S = (max-min)/(1-|2L-1|), the same H.\n"
              "CMY = 1 - RGB; CMYK: K = 1 - max, C = (max-R)/max ...; YIQ by the NTSC matrix.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
};
