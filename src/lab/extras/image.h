/*
 * image.h - small RGB images and the basic image operations of the
 * syllabus, pure C (no graphics). Pixels are 8-bit R, G, B, row-major.
 *
 * Functions that make an image return 0 or a negative errno, with one line
 * in err[] (when err is not NULL) saying why.
 */
#ifndef BAREBGI_LAB_IMAGE_H
#define BAREBGI_LAB_IMAGE_H

#include <stddef.h>

#define LAB_IMAGE_MAX 4096 /* largest width or height loaded (BGI_IMAGE_MAX) */

struct lab_image {
    int w, h;
    unsigned char *rgb; /* w * h * 3 bytes */
};

/* lab_image_new - w x h, black. -EINVAL for a size out of 1..LAB_IMAGE_MAX, -ENOMEM. */
int lab_image_new(struct lab_image *im, int w, int h);
void lab_image_free(struct lab_image *im);
static inline unsigned char *lab_px(const struct lab_image *im, int x, int y)
{
    return im->rgb + ((size_t)y * im->w + x) * 3;
}

/* lab_image_load - a PNG, PPM/PGM or BMP through the library's loader
 * (bgi_image_load, barebgi.h: the kind by the first bytes; a FIFO or
 * device is refused without blocking). */
int lab_image_load(struct lab_image *im, const char *path, char *err, size_t errlen);
/* lab_image_save - .png, .ppm or .bmp by the name (bgi_image_save). */
int lab_image_save(const struct lab_image *im, const char *path, char *err, size_t errlen);

/* Built-in test pictures: colour bars over a grey ramp, and shapes. */
int lab_image_sample(struct lab_image *im, int which, int w, int h);

/* Grey value of a pixel: the luma 0.299 R + 0.587 G + 0.114 B, rounded. */
int lab_luma(const unsigned char *p);

/* In place, same size. */
void lab_image_negative(struct lab_image *im);
void lab_image_grayscale(struct lab_image *im);
/* brightness: v + delta; contrast: (v - 128) * factor + 128; both rounded, clamped to 0..255 */
void lab_image_brightness(struct lab_image *im, int delta);
void lab_image_contrast(struct lab_image *im, double factor);
/* threshold: luma >= t white, else black */
void lab_image_threshold(struct lab_image *im, int t);
void lab_image_flip_h(struct lab_image *im); /* mirror left-right */
void lab_image_flip_v(struct lab_image *im); /* upside down */

/* New images (out is overwritten; in is unchanged). */
/* rotate by quarter turns counter-clockwise: 1 = 90, 2 = 180, 3 = 270 degrees */
int lab_image_rotate(const struct lab_image *in, int quarter_turns, struct lab_image *out);
/* crop the w x h rectangle at (x, y); -EINVAL unless it lies inside in */
int lab_image_crop(const struct lab_image *in, int x, int y, int w, int h, struct lab_image *out);

/* Histograms: hist[0..2][v] pixels with R, G, B = v; hist[3][v] with luma v. */
void lab_image_histogram(const struct lab_image *im, unsigned long hist[4][256]);

#endif
