/* tctx.c - see tctx.h. */
#include "tctx.h"

#include <png.h>
#include <string.h>

int tctx_failures;

struct bgi *tctx_new(int w, int h)
{
    struct bgi *g = calloc(1, sizeof *g);
    if (!g || bgi_canvas_init(&g->pages[0], w, h) != 0) {
        fprintf(stderr, "out of memory\n");
        exit(99);
    }
    g->graphics = g->opened = true;
    g->npages = 1;
    g->w = w;
    g->h = h;
    g->maxcolor = 15;
    bgi_graphdefaults(g); /* the state initgraph leaves: white, default font, whole-screen viewport */
    g->pages[0].dirty = bgi_rect_empty();
    g->fonts = bgi_fonts_new();
    return g;
}

void tctx_free(struct bgi *g)
{
    bgi_fonts_free(g->fonts);
    bgi_canvas_free(&g->pages[0]);
    free(g);
}

void tctx_clear(struct bgi *g)
{
    bgi_canvas *c = &g->pages[0];
    bgi_canvas_clear(c, 0);
    c->dirty = bgi_rect_empty();
}

uint32_t tctx_checksum(const struct bgi *g)
{
    const bgi_canvas *c = &g->pages[0];
    uint32_t hsh = 2166136261u;
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            bgi_cell v = bgi_canvas_get(c, x, y);
            for (int i = 0; i < 4; i++) {
                hsh ^= (v >> (8 * i)) & 0xFF;
                hsh *= 16777619u;
            }
        }
    return hsh;
}

long tctx_count(const struct bgi *g, bgi_rect *box)
{
    const bgi_canvas *c = &g->pages[0];
    long n = 0;
    bgi_rect b = bgi_rect_empty();
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++)
            if (bgi_canvas_get(c, x, y)) {
                bgi_rect p = { x, y, x, y };
                b = bgi_rect_union(b, p);
                n++;
            }
    if (box)
        *box = b;
    return n;
}

void tctx_png(const struct bgi *g, const char *name)
{
    const char *dir = getenv("TEXT_PNG_DIR");
    if (!dir)
        return;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.png", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f)
        return;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        fclose(f);
        return;
    }
    const bgi_canvas *c = &g->pages[0];
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)c->w, (png_uint_32)c->h, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    unsigned char *row = malloc((size_t)c->w);
    for (int y = 0; y < c->h; y++) {
        for (int x = 0; x < c->w; x++) {
            bgi_cell v = bgi_canvas_get(c, x, y);
            row[x] = v == 0 ? 0 : v == 15 ? 255 : (unsigned char)(64 + 12 * (v & 15));
        }
        png_write_row(png, row);
    }
    free(row);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
}

int tctx_done(const char *name)
{
    if (tctx_failures) {
        fprintf(stderr, "%s: %d check(s) failed\n", name, tctx_failures);
        return 1;
    }
    printf("%s: all checks passed\n", name);
    return 0;
}
