/*
 * png.c - PNG through libpng (no codec of our own): read with the simplified
 * API, written row by row with the low-level one.
 */
#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imageio.h"

int bgi_png_decode(const unsigned char *buf, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen)
{
    png_image png;
    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&png, buf, len))
        return bgi_image_say(err, errlen, -EINVAL, "not a valid PNG (%s)", png.message);
    /* A 16-bit PNG without gAMA or sRGB holds sRGB values in practice (that
     * is what every program writing one meant); the simplified API takes it
     * as linear unless told otherwise, and grey 0x8080 would read as 186,
     * not 128. The flag can only be set after begin_read, which clears the
     * flags. */
    png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
    png.format = PNG_FORMAT_RGB; /* palettes expanded, grey widened, alpha composed over black */
    int rc = bgi_image_alloc(im, (long)png.width, (long)png.height);
    if (rc) {
        png_image_free(&png);
        return bgi_image_say(err, errlen, rc, "%ux%u PNG: %s", png.width, png.height,
                             rc == -EFBIG ? "too large" : "out of memory");
    }
    if (!png_image_finish_read(&png, NULL, im->rgb, 0, NULL)) {
        bgi_image_free(im);
        rc = bgi_image_say(err, errlen, -EINVAL, "damaged PNG (%s)", png.message);
        png_image_free(&png);
        return rc;
    }
    return 0;
}

/* libpng's errors come here (never to stderr): the message is kept for
 * err, and the write ends at the setjmp. */
struct png_failure {
    char msg[128];
};

static void png_fail(png_structp png, png_const_charp msg)
{
    struct png_failure *f = png_get_error_ptr(png);
    snprintf(f->msg, sizeof f->msg, "%s", msg);
    png_longjmp(png, 1);
}

static void png_warned(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg; /* writing 8-bit RGB draws none that would concern the user */
}

/* The low-level API, row by row (the simplified one wants the whole image
 * in memory). */
int bgi_png_write_rows(const char *path, const bgi_image_rows *src, char *err, size_t errlen)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return bgi_image_say(err, errlen, -errno, "%s: %s", path, strerror(errno));
    unsigned char *buf = malloc((size_t)src->w * 3);
    struct png_failure failure = { "" };
    png_structp png = buf ? png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, png_fail, png_warned) : NULL;
    png_infop info = png ? png_create_info_struct(png) : NULL;
    int e = 0;
    if (!info) {
        e = ENOMEM;
    } else if (setjmp(png_jmpbuf(png))) {
        e = errno ? errno : EIO; /* a failed fwrite left its reason */
    } else {
        errno = 0;
        png_init_io(png, f);
        png_set_IHDR(png, info, (png_uint_32)src->w, (png_uint_32)src->h, 8, PNG_COLOR_TYPE_RGB,
                     PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
        png_write_info(png, info);
        for (int y = 0; y < src->h; y++)
            png_write_row(png, src->row(src->ctx, y, buf));
        png_write_end(png, NULL);
    }
    png_destroy_write_struct(png ? &png : NULL, info ? &info : NULL);
    free(buf);
    if (fclose(f) != 0 && e == 0)
        e = errno ? errno : EIO;
    if (!e)
        return 0;
    if (failure.msg[0])
        return bgi_image_say(err, errlen, -e, "%s: cannot write PNG (%s: %s)", path, failure.msg, strerror(e));
    return bgi_image_say(err, errlen, -e, "%s: cannot write PNG (%s)", path, strerror(e));
}

int bgi_png_write(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen)
{
    bgi_image_rows rows = bgi_image_as_rows(im);
    return bgi_png_write_rows(path, &rows, err, errlen);
}
