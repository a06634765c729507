/*
 * image_ops.c - Syllabus extra S11 (syllabus item 11): basic operations on an image.
 *
 * The picture is a built-in test image or a PNG, PPM/PGM or BMP file; the operation
 * (negative, grey scale, brightness, contrast, threshold, flips, rotations,
 * crop, histogram) makes a new image, shown beside the original in true
 * colour with the grey-level histograms of both below.
 *
 * With --source file the picture is --file PATH (checked when the value is
 * set: it must be a readable file); the environment variable BGILAB_IMAGE
 * is the fallback when --file is not given.
 */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "image.h"
#include "lab.h"
#include "views.h"

enum { OP_NEGATIVE, OP_GRAY, OP_BRIGHT, OP_CONTRAST, OP_THRESHOLD, OP_FLIPH, OP_FLIPV, OP_ROT90,
       OP_ROT180, OP_ROT270, OP_CROP, OP_HISTOGRAM };

static const struct lab_param params[] = {
    { "source", LAB_CHOICE, 0, 0, "scene", "scene|bars|file",
      "built-in scene or colour bars, or the PNG, PPM/PGM or BMP of --file", 0, 0 },
    { "op", LAB_CHOICE, 0, 0, "negative",
      "negative|grayscale|brightness|contrast|threshold|flip-h|flip-v|rotate90|rotate180|"
      "rotate270|crop|histogram",
      "the operation", 0, 0 },
    { "brightness", LAB_INT, -255, 255, "60", NULL, "added to R, G and B (op brightness)", 0, 0 },
    { "contrast", LAB_REAL, 0, 10, "1.8", NULL, "factor about mid-grey 128 (op contrast)", 0, 0 },
    { "threshold", LAB_INT, 0, 256, "128", NULL, "grey >= this is white (op threshold)", 0, 0 },
    { "crop-x", LAB_INT, 0, LAB_IMAGE_MAX - 1, "40", NULL, "left column of the crop", 0, 0 },
    { "crop-y", LAB_INT, 0, LAB_IMAGE_MAX - 1, "30", NULL, "top row of the crop", 0, 0 },
    { "crop-w", LAB_INT, 1, LAB_IMAGE_MAX, "120", NULL, "width of the crop", 0, 0 },
    { "crop-h", LAB_INT, 1, LAB_IMAGE_MAX, "90", NULL, "height of the crop", 0, 0 },
    { "file", LAB_FILE, 0, 0, "", NULL,
      "the PNG, PPM/PGM or BMP read with --source file (default: $BGILAB_IMAGE)", 0, 0 },
};

struct images {
    struct lab_image in, out;
    unsigned long hin[4][256], hout[4][256];
};

static void free_images(void *p)
{
    struct images *d = p;
    lab_image_free(&d->in);
    lab_image_free(&d->out);
    free(d);
}

static double mean_luma(const unsigned long h[256], const struct lab_image *im)
{
    double s = 0;
    for (int v = 0; v < 256; v++)
        s += (double)v * h[v];
    return s / ((double)im->w * im->h);
}

static int compute(const struct lab_args *a, struct lab_result *r)
{
    struct images *d = calloc(1, sizeof *d);
    int op = lab_choice(a, "op"), rc = 0;
    char err[256];

    if (!d)
        return lab_fail(r, "out of memory");
    r->data = d;
    r->free_data = free_images;
    /* A file given is the file used: --file alone means --source file,
     * and a --source that would not read it is a contradiction to say. */
    int source = lab_choice(a, "source");
    if (lab_text(a, "file")[0] && source != 2) {
        if (lab_given(a, "source"))
            return lab_fail(r, "--file %s is read only with --source file, not with --source %s",
                            lab_text(a, "file"), lab_choice_word(a, "source"));
        source = 2;
    }
    switch (source) {
    case 0: rc = lab_image_sample(&d->in, 1, 240, 180); break;
    case 1: rc = lab_image_sample(&d->in, 0, 240, 180); break;
    default: {
        const char *path = lab_text(a, "file");
        if (!path[0])
            path = getenv("BGILAB_IMAGE");
        if (!path || !*path)
            return lab_fail(r, "--source file: name the PNG, PPM/PGM or BMP with --file PATH");
        if (lab_image_load(&d->in, path, err, sizeof err))
            return lab_fail(r, "%s", err);
    }
    }
    if (rc)
        return lab_fail(r, "cannot make the test image");

    if (op == OP_ROT90 || op == OP_ROT180 || op == OP_ROT270) {
        rc = lab_image_rotate(&d->in, op - OP_ROT90 + 1, &d->out);
    } else if (op == OP_CROP) {
        int x = lab_int(a, "crop-x"), y = lab_int(a, "crop-y");
        int w = lab_int(a, "crop-w"), h = lab_int(a, "crop-h");
        if (x + w > d->in.w || y + h > d->in.h)
            return lab_fail(r, "crop %dx%d at (%d,%d) does not fit in the %dx%d image", w, h, x, y,
                            d->in.w, d->in.h);
        rc = lab_image_crop(&d->in, x, y, w, h, &d->out);
    } else {
        rc = lab_image_new(&d->out, d->in.w, d->in.h);
        if (!rc)
            memcpy(d->out.rgb, d->in.rgb, (size_t)d->in.w * d->in.h * 3);
        if (!rc) {
            switch (op) {
            case OP_NEGATIVE: lab_image_negative(&d->out); break;
            case OP_GRAY: lab_image_grayscale(&d->out); break;
            case OP_BRIGHT: lab_image_brightness(&d->out, lab_int(a, "brightness")); break;
            case OP_CONTRAST: lab_image_contrast(&d->out, lab_real(a, "contrast")); break;
            case OP_THRESHOLD: lab_image_threshold(&d->out, lab_int(a, "threshold")); break;
            case OP_FLIPH: lab_image_flip_h(&d->out); break;
            case OP_FLIPV: lab_image_flip_v(&d->out); break;
            default: break; /* histogram: the image stays, the plot is the result */
            }
        }
    }
    if (rc)
        return lab_fail(r, "out of memory");
    lab_image_histogram(&d->in, d->hin);
    lab_image_histogram(&d->out, d->hout);

    lab_trace_note(&r->trace, "input %dx%d, result %dx%d", d->in.w, d->in.h, d->out.w, d->out.h);
    lab_trace_note(&r->trace, "mean grey: input %.2f, result %.2f", mean_luma(d->hin[3], &d->in),
                   mean_luma(d->hout[3], &d->out));
    /* the grey histogram of the result in 16 bins of 16 levels */
    lab_trace_header(&r->trace, "grey levels|input pixels|result pixels");
    for (int b = 0; b < 16; b++) {
        unsigned long ni = 0, no = 0;
        for (int v = b * 16; v < b * 16 + 16; v++) {
            ni += d->hin[3][v];
            no += d->hout[3][v];
        }
        lab_trace_row(&r->trace, "%d-%d|%lu|%lu", b * 16, b * 16 + 15, ni, no);
    }
    return 0;
}

/* im drawn with its top left at (x0,y0), shrunk (nearest pixel) to fit w x h */
static void show(const struct lab_image *im, int x0, int y0, int w, int h)
{
    int den = 1, up = 1;

    while (im->w > w * den || im->h > h * den)
        den++;
    /* a small image on a large canvas: whole screen pixels per image pixel */
    while (den == 1 && im->w * (up + 1) <= w && im->h * (up + 1) <= h)
        up++;
    for (int y = 0; y * den < im->h; y++)
        for (int x = 0; x * den < im->w; x++) {
            const unsigned char *p = lab_px(im, x * den, y * den);
            if (up == 1)
                putpixel(x0 + x, y0 + y, COLOR(p[0], p[1], p[2]));
            else {
                setfillstyle(SOLID_FILL, COLOR(p[0], p[1], p[2]));
                bar(x0 + x * up, y0 + y * up, x0 + x * up + up - 1, y0 + y * up + up - 1);
            }
        }
    setcolor(DARKGRAY);
    rectangle(x0 - 1, y0 - 1, x0 + up * ((im->w + den - 1) / den), y0 + up * ((im->h + den - 1) / den));
}

/* the grey-level histogram as 256 bars bw pixels wide, scaled to the tallest */
static void histogram(const unsigned long h[256], int x0, int y0, int height, int bw, int color)
{
    unsigned long most = 1;

    for (int v = 0; v < 256; v++)
        if (h[v] > most)
            most = h[v];
    setcolor(DARKGRAY);
    rectangle(x0 - 1, y0 - height - 1, x0 + 256 * bw, y0 + 1);
    setfillstyle(SOLID_FILL, color);
    for (int v = 0; v < 256; v++) {
        int bar_h = (int)((h[v] * (unsigned long)height + most - 1) / most);
        if (bar_h > 0)
            bar(x0 + v * bw, y0 - bar_h + 1, x0 + v * bw + bw - 1, y0);
    }
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    const struct images *d = r->data;

    lab_caption(a->module);
    /* The 640x480 layout stretched over the canvas. */
    double z = lab_scene_zoom640();
#define Z(v) lab_iround((v) * z)
    settextstyle(DEFAULT_FONT, HORIZ_DIR, lab_text_scale(getmaxx() + 1, getmaxy() + 1));
    int bw = (int)z, lift = textheight("X") - 8;
    lab_label(Z(20), Z(28) - lift, LIGHTGRAY, "original %dx%d", d->in.w, d->in.h);
    lab_label(Z(330), Z(28) - lift, LIGHTGRAY, "%s %dx%d", lab_choice_word(a, "op"), d->out.w, d->out.h);
    show(&d->in, Z(20), Z(40), Z(290), Z(240));
    show(&d->out, Z(330), Z(40), Z(290), Z(240));
    lab_label(Z(20), Z(300) - lift, LIGHTGRAY, "grey histogram (original)");
    lab_label(Z(330), Z(300) - lift, LIGHTGRAY, "grey histogram (result)");
    histogram(d->hin[3], Z(20), Z(460), Z(140), bw, LIGHTGRAY);
    histogram(d->hout[3], Z(330), Z(460), Z(140), bw, WHITE);
#undef Z
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}

static const struct lab_qa pre[] = {
    { "What is a digital image?",
      "A grid of pixels; in a colour image each pixel holds a red, a green and a blue "
      "intensity, here 0..255 each." },
    { "What is a histogram of an image?",
      "For every grey level, how many pixels have it. It shows whether a picture is dark, "
      "bright, or low in contrast (all its pixels in a narrow band of levels)." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "How is the negative computed?",
      "Every component v becomes 255 - v: black turns white, red turns cyan. Doing it "
      "twice gives the original back." },
    { "Why does grey scale not use (R + G + B) / 3?",
      "The eye finds green much brighter than blue at the same intensity; the luma "
      "0.299 R + 0.587 G + 0.114 B matches perceived brightness." },
    { "What do brightness and contrast do to the histogram?",
      "Brightness shifts it left or right; contrast stretches it about the middle (factor "
      "> 1) or squeezes it (< 1). Levels pushed past 0 or 255 pile up at the ends." },
    { NULL, NULL }
};

const struct lab_module lab_module_image_ops = {
    .name = "image-ops",
    .number = "S11",
    .title = "Basic image operations",
    .aim = "Apply basic operations to an image (negative, grey scale, brightness, contrast, "
           "threshold, flip, rotate, crop) and compare the histograms before and after.",
    .method = "negative: 255 - v.  grey: 0.299R + 0.587G + 0.114B.  brightness: v + d.\n"
              "contrast: (v - 128) c + 128.  threshold: grey >= t ? 255 : 0.  All clamped.\n"
              "flip: mirror the columns or rows; rotate: quarter turns; crop: copy a rectangle.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
};
