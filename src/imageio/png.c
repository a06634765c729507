/*
 * png.c - PNG through libpng's simplified API (no codec of our own).
 */
#include <errno.h>
#include <png.h>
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

int bgi_png_write(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen)
{
    png_image png;
    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = (png_uint_32)im->w;
    png.height = (png_uint_32)im->h;
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, path, 0, im->rgb, 0, NULL)) {
        int e = errno ? -errno : -EIO;
        bgi_image_say(err, errlen, e, "%s: cannot write PNG (%s)", path, png.message);
        png_image_free(&png);
        return e;
    }
    return 0;
}
