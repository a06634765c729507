/*
 * snapshot.c - the visible page as the screen shows it, to PNG or PPM.
 */
#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "internal.h"

static inline uint32_t cell_rgb(const uint32_t *lut, bgi_cell v)
{
    return (v & BAREBGI_RGB_FLAG) ? (v & 0xffffffu) : lut[v & 0xffu];
}

static void row_rgb(struct bgi *g, int y, unsigned char *out)
{
    const uint32_t *lut = bgi_palette_lut(g);
    const bgi_canvas *page = &g->pages[g->visual];
    for (int x = 0; x < g->w; x++) {
        uint32_t c = cell_rgb(lut, bgi_canvas_get(page, x, y));
        out[3 * x] = (unsigned char)(c >> 16);
        out[3 * x + 1] = (unsigned char)(c >> 8);
        out[3 * x + 2] = (unsigned char)c;
    }
}

static int write_ppm(struct bgi *g, FILE *f, unsigned char *row)
{
    fprintf(f, "P6\n%d %d\n255\n", g->w, g->h);
    for (int y = 0; y < g->h; y++) {
        row_rgb(g, y, row);
        if (fwrite(row, 3, (size_t)g->w, f) != (size_t)g->w)
            return -EIO;
    }
    return 0;
}

static int write_png(struct bgi *g, FILE *f, unsigned char *row)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    if (!png)
        return -ENOMEM;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return -ENOMEM;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -EIO;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)g->w, (png_uint_32)g->h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < g->h; y++) {
        row_rgb(g, y, row);
        png_write_row(png, row);
    }
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    return 0;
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
    FILE *f = fopen(path, "wb");
    if (!f)
        return -errno;
    unsigned char *row = malloc((size_t)g->w * 3);
    int r = row ? 0 : -ENOMEM;
    if (row)
        r = png ? write_png(g, f, row) : write_ppm(g, f, row);
    free(row);
    if (fclose(f) != 0 && r == 0)
        r = -EIO;
    return r;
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
