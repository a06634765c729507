/*
 * imageio.h - the image-file room's inside: one decoder per format, each
 * from bytes in memory (so the fuzzer and the file reader share them), and
 * the writers. The public face is barebgi.h's bgi_image_load / _decode /
 * _save / _free and bgi_readimagefile / bgi_writeimagefile.
 *
 * Decoders fill im (w x h, 8-bit R G B, rows top first) and return 0, or a
 * negative errno with one line in err: -EINVAL malformed or unsupported,
 * -EFBIG larger than BGI_IMAGE_MAX a side, -ENOMEM.
 */
#ifndef BAREBGI_IMAGEIO_H
#define BAREBGI_IMAGEIO_H

#include <stdarg.h>
#include <stdbool.h>
#include <stddef.h>

#include "barebgi.h"

int bgi_png_decode(const unsigned char *buf, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen);
/* Netpbm PPM (P3, P6) and PGM (P2, P5), by the netpbm grammar. */
int bgi_pnm_decode(const unsigned char *buf, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen);
/* Windows BMP: 1-, 4- and 8-bit (palette), 24- and 32-bit uncompressed, bottom-up or top-down. */
int bgi_bmp_decode(const unsigned char *buf, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen);

/*
 * The writers take a picture a row at a time, so that the snapshot of a
 * large screen needs one row of memory, not a copy of the screen: row(ctx,
 * y, buf) returns row y (w pixels, 8-bit R G B), either memory of its own
 * or buf (w * 3 bytes) filled in. Rows are asked for top first, once each.
 * They return 0, or a negative errno with one line in err (when not NULL):
 * the file's own reason where there is one (-ENOSPC, -EISDIR, ...), else
 * -EIO; -ENOMEM. Nothing is printed.
 */
typedef struct bgi_image_rows {
    int w, h;
    const unsigned char *(*row)(void *ctx, int y, unsigned char *buf);
    void *ctx;
} bgi_image_rows;
/* 8-bit RGB, no colour-space chunk, libpng's default compression and filters. */
int bgi_png_write_rows(const char *path, const bgi_image_rows *src, char *err, size_t errlen);
/* P6, maxval 255. */
int bgi_ppm_write_rows(const char *path, const bgi_image_rows *src, char *err, size_t errlen);
/* The same, from an image in memory. */
int bgi_png_write(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen);
int bgi_ppm_write(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen);
/* An image in memory as rows (for the writers above). */
bgi_image_rows bgi_image_as_rows(const struct bgi_rgb_image *im);
/* 24-bit bottom-up BMP, as WinBGIm's writeimagefile writes. */
int bgi_bmp_write(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen);

/* What a file of this st_mode is, in words ("a FIFO (named pipe)", ...). */
const char *bgi_file_kind(unsigned mode);
/* Formats err (when not NULL) and returns code. */
int bgi_image_say(char *err, size_t errlen, int code, const char *fmt, ...) __attribute__((format(printf, 4, 5)));
/* im = w x h, black; -EFBIG outside 1..BGI_IMAGE_MAX, -ENOMEM. */
int bgi_image_alloc(struct bgi_rgb_image *im, long w, long h);

#endif
