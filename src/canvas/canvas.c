#include "canvas.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "graphics.h"

_Static_assert(BGI_CELL_RGB == BAREBGI_RGB_FLAG, "canvas.h names the true-colour bit");

int bgi_canvas_init(bgi_canvas *c, int w, int h)
{
    c->px8 = NULL;
    c->px32 = NULL;
    c->rgb_rows = NULL;
    c->wide = c->widen_failed = c->keep_rgb_rows = false;
    c->w = c->h = c->stride = 0;
    c->dirty = bgi_rect_empty();
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
        return -EINVAL;
    c->px8 = calloc((size_t)w * (size_t)h, 1);
    if (!c->px8)
        return -ENOMEM;
    c->w = w;
    c->h = h;
    c->stride = w;
    return 0;
}

void bgi_canvas_free(bgi_canvas *c)
{
    free(c->px8);
    free(c->px32);
    free(c->rgb_rows);
    c->px8 = NULL;
    c->px32 = NULL;
    c->rgb_rows = NULL;
    c->wide = false;
    c->w = c->h = c->stride = 0;
}

int bgi_canvas_widen(bgi_canvas *c)
{
    if (c->wide)
        return 0;
    size_t n = (size_t)c->stride * (size_t)c->h;
    if (!c->px32) {
        /* On a cache line, as 640-cell rows then all are: the presents
         * load 16 or 32 bytes at a time, and with malloc's 16 bytes past a
         * page every other 32-byte load split across two lines (a 32-row
         * band to RGB565 lost a sixth of its speed). */
        size_t bytes = (n * sizeof *c->px32 + 63) & ~(size_t)63;
        c->px32 = aligned_alloc(64, bytes);
        c->rgb_rows = malloc((size_t)c->h);
        if (!c->px32 || !c->rgb_rows) {
            free(c->px32);
            free(c->rgb_rows);
            c->px32 = NULL;
            c->rgb_rows = NULL;
            c->widen_failed = true;
            return -ENOMEM;
        }
    }
    for (size_t i = 0; i < n; i++)
        c->px32[i] = c->px8[i];
    memset(c->rgb_rows, 0, (size_t)c->h); /* indices, all of them */
    c->wide = true;
    return 0;
}

int bgi_canvas_clear(bgi_canvas *c, bgi_cell v)
{
    size_t n = (size_t)c->stride * (size_t)c->h;
    if (bgi_cell_narrow(v)) {
        /* the 32-bit array stays allocated: a program that clears and draws
         * COLOR() every frame must not pay an allocation per frame */
        c->wide = false;
        memset(c->px8, (int)v, n);
    } else {
        if (bgi_canvas_widen(c) < 0)
            return -ENOMEM;
        for (size_t i = 0; i < n; i++)
            c->px32[i] = v;
        memset(c->rgb_rows, bgi_cell_rgb(v), (size_t)c->h);
    }
    bgi_canvas_repaint_all(c); /* the marks are set above */
    return 0;
}

void bgi_canvas_read_row(const bgi_canvas *c, int y, int x0, int n, bgi_cell *out)
{
    if (c->wide) {
        memcpy(out, bgi_canvas_row32(c, y) + x0, (size_t)n * sizeof *out);
    } else {
        const uint8_t *s = bgi_canvas_row8(c, y) + x0;
        for (int i = 0; i < n; i++)
            out[i] = s[i];
    }
}

static int imin(int a, int b) { return a < b ? a : b; }
static int imax(int a, int b) { return a > b ? a : b; }

bgi_rect bgi_rect_union(bgi_rect a, bgi_rect b)
{
    if (bgi_rect_is_empty(a))
        return b;
    if (bgi_rect_is_empty(b))
        return a;
    bgi_rect r = { imin(a.x0, b.x0), imin(a.y0, b.y0), imax(a.x1, b.x1), imax(a.y1, b.y1) };
    return r;
}

void bgi_canvas_damage(bgi_canvas *c, int x0, int y0, int x1, int y1)
{
    bgi_rect all = { 0, 0, c->w - 1, c->h - 1 };
    bgi_rect r = { x0, y0, x1, y1 };
    r = bgi_rect_intersect(r, all);
    if (bgi_rect_is_empty(r))
        return;
    c->dirty = bgi_rect_union(c->dirty, r);
    if (c->rgb_rows && !c->keep_rgb_rows)
        memset(c->rgb_rows + r.y0, 0, (size_t)(r.y1 - r.y0 + 1));
}

void bgi_canvas_mark_rgb_rows(bgi_canvas *c, int y0, int y1, bool rgb)
{
    if (!c->wide || !c->rgb_rows)
        return;
    if (y0 < 0)
        y0 = 0;
    if (y1 > c->h - 1)
        y1 = c->h - 1;
    if (y0 <= y1)
        memset(c->rgb_rows + y0, rgb, (size_t)(y1 - y0 + 1));
}
