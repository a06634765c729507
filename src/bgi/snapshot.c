/*
 * snapshot.c - the visible page as the screen shows it, to PNG or PPM,
 * written by the image-file room (src/imageio) as writeimagefile is.
 */
#include <errno.h>
#include <string.h>
#include <strings.h>

#include "internal.h"
#include "../imageio/imageio.h"

static inline uint32_t cell_rgb(const uint32_t *lut, bgi_cell v)
{
    return (v & BAREBGI_RGB_FLAG) ? (v & 0xffffffu) : lut[v & 0xffu];
}

/* The visible page's row y as the screen shows it (a bgi_image_rows source). */
static const unsigned char *row_rgb(void *ctx, int y, unsigned char *out)
{
    struct bgi *g = ctx;
    const uint32_t *lut = bgi_palette_lut(g);
    const bgi_canvas *page = &g->pages[g->visual];
    for (int x = 0; x < g->w; x++) {
        uint32_t c = cell_rgb(lut, bgi_canvas_get(page, x, y));
        out[3 * x] = (unsigned char)(c >> 16);
        out[3 * x + 1] = (unsigned char)(c >> 8);
        out[3 * x + 2] = (unsigned char)c;
    }
    return out;
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcasecmp(s + n - m, suffix) == 0;
}

int bgi_snapshot_format(const char *path)
{
    return ends_with(path, ".png") ? 1 : ends_with(path, ".ppm") ? 0 : -1;
}

BGI_EXPORT int bgi_snapshot_ctx(struct bgi *g, const char *path)
{
    if (!g->opened)
        return -ENODEV;
    if (!path || !*path)
        return -EINVAL;
    int png = bgi_snapshot_format(path);
    if (png < 0)
        return -EINVAL; /* the name would say a format the bytes are not */
    /* through the image room's writers, a row at a time; the reason of a
     * failure is the caller's to say (closegraph: bgi_snapshot_lost) */
    bgi_image_rows rows = { g->w, g->h, row_rgb, g };
    return png ? bgi_png_write_rows(path, &rows, NULL, 0) : bgi_ppm_write_rows(path, &rows, NULL, 0);
}

BGI_EXPORT int bgi_snapshot(const char *path) { return bgi_snapshot_ctx(bgi_current(), path); }

BGI_EXPORT int bgi_visual_rgb(unsigned *out, int *w, int *h)
{
    struct bgi *g = bgi_current();
    if (!g->opened || !out)
        return -ENODEV;
    const uint32_t *lut = bgi_palette_lut(g);
    const bgi_canvas *page = &g->pages[g->visual];
    for (int y = 0; y < g->h; y++)
        for (int x = 0; x < g->w; x++)
            out[(size_t)y * (size_t)g->w + (size_t)x] = cell_rgb(lut, bgi_canvas_get(page, x, y));
    if (w)
        *w = g->w;
    if (h)
        *h = g->h;
    return 0;
}
