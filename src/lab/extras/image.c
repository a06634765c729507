/*
 * image.c - RGB images: loading and saving through the library's image
 * files (barebgi.h: PNG, PPM/PGM, BMP), test pictures and the basic
 * operations.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "barebgi.h"
#include "image.h"

int lab_image_new(struct lab_image *im, int w, int h)
{
    im->w = im->h = 0;
    im->rgb = NULL;
    if (w < 1 || h < 1 || w > LAB_IMAGE_MAX || h > LAB_IMAGE_MAX)
        return -EINVAL;
    im->rgb = calloc((size_t)w * h, 3);
    if (!im->rgb)
        return -ENOMEM;
    im->w = w;
    im->h = h;
    return 0;
}

void lab_image_free(struct lab_image *im)
{
    free(im->rgb);
    im->rgb = NULL;
    im->w = im->h = 0;
}

/* ---- files: the library's one loader and writer (PNG, PPM/PGM, BMP) ---- */

int lab_image_load(struct lab_image *im, const char *path, char *err, size_t errlen)
{
    struct bgi_rgb_image r;
    int rc = bgi_image_load(path, &r, err, errlen);
    im->w = r.w;
    im->h = r.h;
    im->rgb = r.rgb; /* malloc'ed by the library: lab_image_free frees it */
    return rc;
}

int lab_image_save(const struct lab_image *im, const char *path, char *err, size_t errlen)
{
    struct bgi_rgb_image r = { im->w, im->h, im->rgb };
    return bgi_image_save(path, &r, err, errlen);
}

/* ---- test pictures ---- */

int lab_image_sample(struct lab_image *im, int which, int w, int h)
{
    /* the eight corners of the RGB cube, as TV colour bars */
    static const unsigned char bars[8][3] = {
        { 255, 255, 255 }, { 255, 255, 0 }, { 0, 255, 255 }, { 0, 255, 0 },
        { 255, 0, 255 },   { 255, 0, 0 },   { 0, 0, 255 },   { 0, 0, 0 },
    };
    int rc = lab_image_new(im, w, h);

    if (rc)
        return rc;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned char *p = lab_px(im, x, y);
            if (which == 0) {
                if (y < h * 2 / 3) {
                    memcpy(p, bars[x * 8 / w], 3);
                } else {
                    p[0] = p[1] = p[2] = (unsigned char)(x * 255 / (w > 1 ? w - 1 : 1));
                }
            } else {
                /* sky to ground gradient, a sun and a house */
                double dx = x - w * 0.75, dy = y - h * 0.25;
                p[0] = (unsigned char)(40 + 100 * y / h);
                p[1] = (unsigned char)(90 + 80 * y / h);
                p[2] = (unsigned char)(220 - 120 * y / h);
                if (y > h * 0.7) {
                    p[0] = 60; p[1] = 150; p[2] = 50;
                }
                if (dx * dx + dy * dy < (h * 0.12) * (h * 0.12)) {
                    p[0] = 255; p[1] = 220; p[2] = 40;
                }
                if (x > w * 0.2 && x < w * 0.45 && y > h * 0.45 && y < h * 0.75) {
                    p[0] = 200; p[1] = 80; p[2] = 60;
                }
            }
        }
    return 0;
}

/* ---- operations ---- */

int lab_luma(const unsigned char *p)
{
    return (299 * p[0] + 587 * p[1] + 114 * p[2] + 500) / 1000;
}

static unsigned char clamp255(long v) { return (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v); }

void lab_image_negative(struct lab_image *im)
{
    for (size_t i = 0; i < (size_t)im->w * im->h * 3; i++)
        im->rgb[i] = (unsigned char)(255 - im->rgb[i]);
}

void lab_image_grayscale(struct lab_image *im)
{
    for (size_t i = 0; i < (size_t)im->w * im->h; i++) {
        unsigned char *p = im->rgb + i * 3;
        p[0] = p[1] = p[2] = (unsigned char)lab_luma(p);
    }
}

void lab_image_brightness(struct lab_image *im, int delta)
{
    for (size_t i = 0; i < (size_t)im->w * im->h * 3; i++)
        im->rgb[i] = clamp255((long)im->rgb[i] + delta);
}

void lab_image_contrast(struct lab_image *im, double factor)
{
    for (size_t i = 0; i < (size_t)im->w * im->h * 3; i++)
        im->rgb[i] = clamp255(lround((im->rgb[i] - 128.0) * factor + 128.0));
}

void lab_image_threshold(struct lab_image *im, int t)
{
    for (size_t i = 0; i < (size_t)im->w * im->h; i++) {
        unsigned char *p = im->rgb + i * 3;
        p[0] = p[1] = p[2] = lab_luma(p) >= t ? 255 : 0;
    }
}

static void swap3(unsigned char *a, unsigned char *b)
{
    unsigned char t[3];
    memcpy(t, a, 3);
    memcpy(a, b, 3);
    memcpy(b, t, 3);
}

void lab_image_flip_h(struct lab_image *im)
{
    for (int y = 0; y < im->h; y++)
        for (int x = 0; x < im->w / 2; x++)
            swap3(lab_px(im, x, y), lab_px(im, im->w - 1 - x, y));
}

void lab_image_flip_v(struct lab_image *im)
{
    for (int y = 0; y < im->h / 2; y++)
        for (int x = 0; x < im->w; x++)
            swap3(lab_px(im, x, y), lab_px(im, x, im->h - 1 - y));
}

int lab_image_rotate(const struct lab_image *in, int q, struct lab_image *out)
{
    int rc;

    q = ((q % 4) + 4) % 4;
    rc = lab_image_new(out, q % 2 ? in->h : in->w, q % 2 ? in->w : in->h);
    if (rc)
        return rc;
    /* counter-clockwise as seen on screen (y down): the top row becomes the left column */
    for (int y = 0; y < in->h; y++)
        for (int x = 0; x < in->w; x++) {
            int nx, ny;
            switch (q) {
            case 1: nx = y; ny = in->w - 1 - x; break;
            case 2: nx = in->w - 1 - x; ny = in->h - 1 - y; break;
            case 3: nx = in->h - 1 - y; ny = x; break;
            default: nx = x; ny = y; break;
            }
            memcpy(lab_px(out, nx, ny), lab_px(in, x, y), 3);
        }
    return 0;
}

int lab_image_crop(const struct lab_image *in, int x, int y, int w, int h, struct lab_image *out)
{
    int rc;

    out->w = out->h = 0;
    out->rgb = NULL;
    if (x < 0 || y < 0 || w < 1 || h < 1 || x > in->w - w || y > in->h - h)
        return -EINVAL;
    rc = lab_image_new(out, w, h);
    if (rc)
        return rc;
    for (int row = 0; row < h; row++)
        memcpy(lab_px(out, 0, row), lab_px(in, x, y + row), (size_t)w * 3);
    return 0;
}

void lab_image_histogram(const struct lab_image *im, unsigned long hist[4][256])
{
    memset(hist, 0, sizeof(unsigned long) * 4 * 256);
    for (size_t i = 0; i < (size_t)im->w * im->h; i++) {
        const unsigned char *p = im->rgb + i * 3;
        hist[0][p[0]]++;
        hist[1][p[1]]++;
        hist[2][p[2]]++;
        hist[3][lab_luma(p)]++;
    }
}
