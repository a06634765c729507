/*
 * fuzz_image.c - the image-file loader (src/imageio/: PNG through libpng,
 * PPM/PGM, BMP) from bytes, then what a program does with the result:
 * readimagefile's drawing at its own size, scaled up and down, partly off
 * the screen and in a small viewport, then getimage of a part and putimage
 * of it back with every operation.
 */
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "barebgi.h"
#include "bgi/internal.h"
#include "fuzz.h"

static struct bgi *g;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    setenv("BGI_BACKEND", "memory", 1);
    g = bgi_current();
    return bgi_initwindow(g, 96, 64);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    struct bgi_rgb_image im;
    int r = bgi_image_decode(data, size, &im, NULL, 0);
    if ((r == 0) != (im.rgb != NULL) || (r == 0 && (im.w < 1 || im.h < 1 || im.w > BGI_IMAGE_MAX ||
                                                    im.h > BGI_IMAGE_MAX)))
        abort(); /* an image exactly when the result says so, within the limits */
    if (r != 0 || !g->graphics)
        return 0;
    bgi_setviewport(g, 0, 0, 95, 63, 1);
    bgi_cleardevice(g);
    if (im.w <= 256 && im.h <= 256) /* the whole image only when small: one input, well under a second */
        bgi_draw_rgb(g, &im, 0, 0, INT_MAX, INT_MAX);
    bgi_draw_rgb(g, &im, 90, 60, 10, 5);      /* shrunk, corners swapped */
    bgi_draw_rgb(g, &im, -20, -30, 200, 100); /* enlarged, partly off the screen */
    bgi_setviewport(g, 40, 30, 43, 32, 1);
    bgi_draw_rgb(g, &im, -1, -1, 2, 5);
    bgi_setviewport(g, 0, 0, 95, 63, 1);
    unsigned n = bgi_imagesize(g, 3, 4, 40, 30);
    void *buf = n ? malloc(n) : NULL;
    if (buf) {
        bgi_getimage(g, 3, 4, 40, 30, buf);
        for (int op = COPY_PUT; op <= NOT_PUT; op++)
            bgi_putimage(g, 10 * op - 5, 7 * op - 3, buf, op);
        free(buf);
    }
    bgi_image_free(&im);
    return 0;
}
