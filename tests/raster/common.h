/* common.h - small helpers for the raster tests: canvases, an LCG, checks, PPM dumps. */
#ifndef RASTER_TEST_COMMON_H
#define RASTER_TEST_COMMON_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "canvas/canvas.h"
#include "raster/raster.h"

__extension__ typedef __int128 t_i128;

static int t_failures;
#define CHECK(cond, ...)                                                          \
    do {                                                                          \
        if (!(cond)) {                                                            \
            if (t_failures < 30) {                                                \
                fprintf(stderr, "%s:%d: CHECK(%s) failed: ", __FILE__, __LINE__, #cond); \
                fprintf(stderr, __VA_ARGS__);                                     \
                fprintf(stderr, "\n");                                            \
            }                                                                     \
            t_failures++;                                                         \
        }                                                                         \
    } while (0)

/* Deterministic LCG (Knuth's MMIX constants); the high bits are the good ones. */
static uint64_t t_seed = 12345;
static inline uint32_t t_rand(void)
{
    t_seed = t_seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return (uint32_t)(t_seed >> 32);
}
/* Uniform-ish integer in [lo, hi]. */
static inline int64_t t_range(int64_t lo, int64_t hi)
{
    uint64_t span = (uint64_t)(hi - lo) + 1;
    uint64_t r = ((uint64_t)t_rand() << 32) | t_rand();
    return lo + (int64_t)(span ? r % span : r);
}

static inline bgi_canvas t_canvas(int w, int h)
{
    bgi_canvas c;
    if (bgi_canvas_init(&c, w, h) != 0) {
        fprintf(stderr, "canvas alloc failed\n");
        exit(2);
    }
#ifdef T_WIDE
    /* the same tests on 32-bit cells (a page that once held a COLOR()) */
    if (bgi_canvas_widen(&c) != 0) {
        fprintf(stderr, "canvas alloc failed\n");
        exit(2);
    }
#endif
    return c;
}
static inline void t_clear(bgi_canvas *c, bgi_cell v)
{
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++)
            bgi_canvas_store(c, x, y, v);
    c->dirty = bgi_rect_empty();
}
static inline bgi_cell t_get(const bgi_canvas *c, int x, int y) { return bgi_canvas_get(c, x, y); }
static inline bgi_rect t_full(const bgi_canvas *c)
{
    bgi_rect r = { 0, 0, c->w - 1, c->h - 1 };
    return r;
}
static inline bgi_rect t_rect(int x0, int y0, int x1, int y1)
{
    bgi_rect r = { x0, y0, x1, y1 };
    return r;
}

/* FNV-1a over the cells: checksums of fixed scenes. */
static inline uint32_t t_hash(const bgi_canvas *c)
{
    uint32_t h = 2166136261u;
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            bgi_cell v = t_get(c, x, y);
            for (int i = 0; i < 4; i++) {
                h ^= (v >> (8 * i)) & 0xFFu;
                h *= 16777619u;
            }
        }
    return h;
}

/* Every pixel that differs from `bg` lies inside c->dirty and inside clip. */
static inline int t_damage_ok(const bgi_canvas *c, bgi_cell bg, bgi_rect clip)
{
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++)
            if (t_get(c, x, y) != bg) {
                if (x < c->dirty.x0 || x > c->dirty.x1 || y < c->dirty.y0 || y > c->dirty.y1)
                    return 0;
                if (x < clip.x0 || x > clip.x1 || y < clip.y0 || y > clip.y1)
                    return 0;
            }
    return 1;
}

/* With BGI_TEST_DUMP=dir set, writes a scaled PPM for looking at by eye. */
static inline void t_dump(const bgi_canvas *c, const char *name, int scale)
{
    const char *dir = getenv("BGI_TEST_DUMP");
    if (!dir)
        return;
    static const uint8_t pal[16][3] = {
        { 0, 0, 0 }, { 0, 0, 170 }, { 0, 170, 0 }, { 0, 170, 170 }, { 170, 0, 0 }, { 170, 0, 170 },
        { 170, 85, 0 }, { 170, 170, 170 }, { 85, 85, 85 }, { 85, 85, 255 }, { 85, 255, 85 },
        { 85, 255, 255 }, { 255, 85, 85 }, { 255, 85, 255 }, { 255, 255, 85 }, { 255, 255, 255 } };
    char path[512];
    snprintf(path, sizeof path, "%s/%s.ppm", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f)
        return;
    fprintf(f, "P6 %d %d 255\n", c->w * scale, c->h * scale);
    for (int y = 0; y < c->h * scale; y++)
        for (int x = 0; x < c->w * scale; x++) {
            bgi_cell v = t_get(c, x / scale, y / scale);
            /* faint grid lines between pixels at large scales */
            int grid = scale >= 6 && (x % scale == 0 || y % scale == 0);
            for (int k = 0; k < 3; k++) {
                int cv = pal[v & 15][k];
                fputc(grid ? cv / 2 + 30 : cv, f);
            }
        }
    fclose(f);
}

static inline int t_finish(const char *name)
{
    if (t_failures)
        fprintf(stderr, "%s: %d failures\n", name, t_failures);
    else
        printf("%s: ok\n", name);
    return t_failures ? 1 : 0;
}

#endif
