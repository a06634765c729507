/*
 * canvas.h - a page of pixels: what every rasteriser draws on.
 *
 * A cell holds a colour value as the BGI program gave it: a palette index
 * (0..255) or a true colour with BAREBGI_RGB_FLAG set (see graphics.h).
 * Storing values rather than device pixels is what makes getpixel() return
 * what was drawn, XOR act on indices and setpalette() recolour the screen.
 *
 * Two cell widths, one page at a time: lab programs draw palette indices
 * almost always, so a page starts as one byte per cell (px8), a quarter of
 * the memory traffic of every fill, clear and present. The first value that
 * does not fit a byte (a COLOR(r,g,b)) widens the page to 32-bit cells
 * (px32, allocated then and kept); clearing the whole page to an index
 * narrows it again. Exactly one of the two arrays holds the page, `wide`
 * says which; readers that do not care use bgi_canvas_get / _read_row.
 */
#ifndef BAREBGI_CANVAS_H
#define BAREBGI_CANVAS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* A colour value as stored (in a 32-bit cell; an 8-bit cell holds the
 * values 0..255 of it). */
typedef uint32_t bgi_cell;

/* Inclusive rectangle; empty when x0 > x1 or y0 > y1. */
typedef struct bgi_rect {
    int x0, y0, x1, y1;
} bgi_rect;

typedef struct bgi_canvas {
    uint8_t *px8;   /* byte cells: row y starts at px8 + y * stride */
    uint32_t *px32; /* 32-bit cells, same layout; NULL until first needed */
    bool wide;      /* the page is in px32 (else in px8) */
    bool widen_failed; /* a widening ran out of memory (graphresult reports it) */
    int w, h;
    int stride;     /* in cells */
    bgi_rect dirty; /* damage since the last present; empty when clean */
    /* Per row, with px32 (and only meaningful while wide): nonzero when
     * every cell of the row is known to hold a true colour, so that a
     * present may convert it without telling kinds of cell apart (on the
     * 565 pack that test is a sixth of the instructions). A hint that errs
     * only one way: a row not marked may still be all true colours. Set by
     * bgi_canvas_clear and bgi_canvas_mark_rgb_rows, and by a present that
     * converted a whole row and found it so (convert.c writes the marks of
     * a page it is given const: they are a hint about the cells, not
     * cells); dropped by bgi_canvas_damage (and _damage_all), which every
     * writer calls for what it wrote, except while keep_rgb_rows says the
     * write keeps it. */
    uint8_t *rgb_rows;
    /* Set by a writer around a write that leaves every true-colour cell a
     * true colour (COPY, OR or AND of true colours only; putimage, whose
     * every op on a true colour gives one); the damage of that write then
     * keeps the rows' marks. */
    bool keep_rgb_rows;
} bgi_canvas;

/* Allocates a w x h byte canvas filled with 0. Returns 0 or -ENOMEM / -EINVAL. */
int bgi_canvas_init(bgi_canvas *c, int w, int h);
void bgi_canvas_free(bgi_canvas *c);

/* The bit that makes a value a true colour (graphics.h's BAREBGI_RGB_FLAG,
 * which canvas.c checks this against), and whether v has it. */
#define BGI_CELL_RGB 0x04000000u
static inline bool bgi_cell_rgb(bgi_cell v) { return (v & BGI_CELL_RGB) != 0; }

/* True when v can be stored in a byte cell. */
static inline bool bgi_cell_narrow(bgi_cell v) { return v <= 0xFFu; }

/* Makes the page 32-bit (copying what it holds). 0 or -ENOMEM (then the
 * page is unchanged and still narrow). */
int bgi_canvas_widen(bgi_canvas *c);
/* Makes sure value v can be stored: widens the page if v needs it.
 * False only when that widening ran out of memory. */
static inline bool bgi_canvas_fit(bgi_canvas *c, bgi_cell v)
{
    return c->wide || bgi_cell_narrow(v) || bgi_canvas_widen(c) == 0;
}
/* Sets every cell to v (narrowing the page when v fits a byte) and damages
 * everything. -ENOMEM when v needs a widening that failed (page unchanged). */
int bgi_canvas_clear(bgi_canvas *c, bgi_cell v);

/* Bytes per cell of the page as it is now, and the start of row y. */
static inline size_t bgi_canvas_cell_size(const bgi_canvas *c) { return c->wide ? 4 : 1; }
static inline uint8_t *bgi_canvas_row8(const bgi_canvas *c, int y)
{
    return c->px8 + (size_t)y * (size_t)c->stride;
}
static inline uint32_t *bgi_canvas_row32(const bgi_canvas *c, int y)
{
    return c->px32 + (size_t)y * (size_t)c->stride;
}
static inline void *bgi_canvas_row_bytes(const bgi_canvas *c, int y)
{
    return c->wide ? (void *)bgi_canvas_row32(c, y) : (void *)bgi_canvas_row8(c, y);
}

/* One cell, (x, y) inside the canvas. */
static inline bgi_cell bgi_canvas_get(const bgi_canvas *c, int x, int y)
{
    return c->wide ? bgi_canvas_row32(c, y)[x] : bgi_canvas_row8(c, y)[x];
}
/* Stores v at (x, y) inside the canvas; the page must fit v already
 * (bgi_canvas_fit). No damage. */
static inline void bgi_canvas_set(bgi_canvas *c, int x, int y, bgi_cell v)
{
    if (c->wide)
        bgi_canvas_row32(c, y)[x] = v;
    else
        bgi_canvas_row8(c, y)[x] = (uint8_t)v;
}
/* Stores v at (x, y) inside the canvas, widening the page if v needs it;
 * false when that ran out of memory. For code off the hot paths. */
static inline bool bgi_canvas_store(bgi_canvas *c, int x, int y, bgi_cell v)
{
    if (!bgi_canvas_fit(c, v))
        return false;
    bgi_canvas_set(c, x, y, v);
    return true;
}
/* Cells x0..x0+n-1 of row y (inside the canvas) as 32-bit values. */
void bgi_canvas_read_row(const bgi_canvas *c, int y, int x0, int n, bgi_cell *out);

static inline bgi_rect bgi_rect_empty(void)
{
    bgi_rect r = { 0, 0, -1, -1 };
    return r;
}
static inline bool bgi_rect_is_empty(bgi_rect r) { return r.x0 > r.x1 || r.y0 > r.y1; }
static inline bgi_rect bgi_rect_intersect(bgi_rect a, bgi_rect b)
{
    bgi_rect r = { a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0,
                   a.x1 < b.x1 ? a.x1 : b.x1, a.y1 < b.y1 ? a.y1 : b.y1 };
    return r;
}
bgi_rect bgi_rect_union(bgi_rect a, bgi_rect b);

/* Adds a rectangle (clipped to the canvas) to the damage: what a writer
 * calls for the cells it wrote. It drops the true-colour marks of the
 * rows it covers, unless c->keep_rgb_rows. */
void bgi_canvas_damage(bgi_canvas *c, int x0, int y0, int x1, int y1);
/* Rows y0..y1 (clipped) now hold true colours in every cell (rgb), or
 * may not (!rgb): a writer that has just filled them whole with true
 * colours says so, one that knows better than its damage says the other. */
void bgi_canvas_mark_rgb_rows(bgi_canvas *c, int y0, int y1, bool rgb);
/* True when row y (inside the canvas) is marked (see rgb_rows). */
static inline bool bgi_canvas_row_rgb(const bgi_canvas *c, int y)
{
    return c->wide && c->rgb_rows && c->rgb_rows[y];
}
/* The whole page is damaged: bgi_canvas_damage of all of it. */
static inline void bgi_canvas_damage_all(bgi_canvas *c)
{
    bgi_canvas_damage(c, 0, 0, c->w - 1, c->h - 1);
}
/* The whole page is to be shown again though no cell was written (a
 * palette change, a page flip, a console given back): it keeps the marks. */
static inline void bgi_canvas_repaint_all(bgi_canvas *c)
{
    c->dirty.x0 = 0;
    c->dirty.y0 = 0;
    c->dirty.x1 = c->w - 1;
    c->dirty.y1 = c->h - 1;
}

#endif
