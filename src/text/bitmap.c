/*
 * bitmap.c - drawing with DEFAULT_FONT, the 8x8 CP437 bitmap font.
 *
 * Speed matters here (menus, labels, the lab's status lines): only the
 * characters that can touch the clip rectangle are visited, a fully visible
 * character is blitted from its 8 glyph rows with no per-pixel clipping, and
 * only a character straddling the clip edge (when per-pixel clipping is
 * wanted) takes the slow path.
 */
#include "text.h"

#include "font8x8.h"

static int64_t floordiv(int64_t a, int64_t b) /* b > 0 */
{
    int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

/* The blitters are inlined twice, once per cell width of the page (`wide`
 * is a constant in each copy), so the pixel loops never test it. */
#define BLIT_INLINE static inline __attribute__((always_inline))

BLIT_INLINE void put(bgi_canvas *c, int x, int y, bgi_cell color, bool wide)
{
    if (wide)
        bgi_canvas_row32(c, y)[x] = color;
    else
        bgi_canvas_row8(c, y)[x] = (uint8_t)color;
}

BLIT_INLINE void fill_block(bgi_canvas *c, int x, int y, int size, bgi_cell color, bool wide)
{
    for (int k = 0; k < size; k++)
        for (int m = 0; m < size; m++)
            put(c, x + m, y + k, color, wide);
}

/* A whole character cell at (x, y), known to be inside the canvas. */
BLIT_INLINE void blit_char(bgi_canvas *c, const uint8_t *glyph, int x, int y, int size, int dir, bgi_cell color,
                           bool wide)
{
    if (dir == 0 && size == 1) {
        for (int r = 0; r < 8; r++) {
            unsigned bits = glyph[r];
            if (!bits)
                continue;
            for (int b = 0; b < 8; b++)
                if (bits & (0x80u >> b))
                    put(c, x + b, y + r, color, wide);
        }
        return;
    }
    for (int r = 0; r < 8; r++) {
        unsigned bits = glyph[r];
        for (int b = 0; bits && b < 8; b++) {
            if (!(bits & (0x80u >> b)))
                continue;
            /* Horizontal: glyph (b, r) at (b, r). Vertical (90 degrees
             * counter-clockwise): glyph right is screen up, glyph down is
             * screen right, so (b, r) goes to (r, 7 - b). */
            if (dir == 0)
                fill_block(c, x + b * size, y + r * size, size, color, wide);
            else
                fill_block(c, x + r * size, y + (7 - b) * size, size, color, wide);
        }
    }
}

/* The part of a character cell at (x, y) inside clip r (non-empty). */
static void blit_char_clipped(bgi_canvas *c, const uint8_t *glyph, int64_t x, int64_t y, int size, int dir,
                              bgi_rect r, bgi_cell color)
{
    for (int sy = r.y0; sy <= r.y1; sy++) {
        int cy = (int)((sy - y) / size);
        for (int sx = r.x0; sx <= r.x1; sx++) {
            int cx = (int)((sx - x) / size);
            int gx = dir == 0 ? cx : 7 - cy, gy = dir == 0 ? cy : cx;
            if (glyph[gy] & (0x80u >> gx))
                bgi_canvas_set(c, sx, sy, color);
        }
    }
}

bool bgi_text_bitmap_draw(bgi_canvas *c, bgi_rect clip, bool whole_chars, int64_t x, int64_t y,
                          const unsigned char *s, size_t n, int size, int dir, bgi_cell color)
{
    if (n == 0 || bgi_rect_is_empty(clip) || !bgi_canvas_fit(c, color))
        return false;
    if (size < 1)
        size = 1;
    if (size > 10)
        size = 10;
    const int64_t cw = 8 * (int64_t)size;
    /* Character i's cell: horizontally at (x + i*cw, y); vertically the
     * string starts at the bottom: (x, y + (n-1-i)*cw). Only i in
     * [first, last] can touch the clip. */
    int64_t lo, hi; /* range of cell offsets k (in cells along the string axis) that touch clip */
    int64_t across0, across1, base_along;
    if (dir == 0) {
        across0 = y; /* the fixed axis: rows */
        across1 = y + cw - 1;
        if (across1 < clip.y0 || across0 > clip.y1)
            return false;
        lo = floordiv(clip.x0 - x, cw);
        hi = floordiv(clip.x1 - x, cw);
        base_along = x;
    } else {
        across0 = x;
        across1 = x + cw - 1;
        if (across1 < clip.x0 || across0 > clip.x1)
            return false;
        lo = floordiv(clip.y0 - y, cw);
        hi = floordiv(clip.y1 - y, cw);
        base_along = y;
    }
    if (lo < 0)
        lo = 0;
    if (hi > (int64_t)n - 1)
        hi = (int64_t)n - 1;
    if (lo > hi)
        return false;
    bool across_inside = dir == 0 ? (across0 >= clip.y0 && across1 <= clip.y1)
                                  : (across0 >= clip.x0 && across1 <= clip.x1);
    if (whole_chars && !across_inside)
        return false;

    bgi_rect drawn = bgi_rect_empty();
    for (int64_t k = lo; k <= hi; k++) {
        size_t i = dir == 0 ? (size_t)k : n - 1 - (size_t)k;
        const uint8_t *glyph = bgi_font8x8[s[i]];
        int64_t along = base_along + k * cw;
        int64_t cx = dir == 0 ? along : x, cy = dir == 0 ? y : along;
        bgi_rect cell = { (int)(cx > clip.x0 ? cx : clip.x0), (int)(cy > clip.y0 ? cy : clip.y0),
                          (int)(cx + cw - 1 < clip.x1 ? cx + cw - 1 : clip.x1),
                          (int)(cy + cw - 1 < clip.y1 ? cy + cw - 1 : clip.y1) };
        bool inside = cx >= clip.x0 && cy >= clip.y0 && cx + cw - 1 <= clip.x1 && cy + cw - 1 <= clip.y1;
        if (inside && c->wide)
            blit_char(c, glyph, (int)cx, (int)cy, size, dir, color, true);
        else if (inside)
            blit_char(c, glyph, (int)cx, (int)cy, size, dir, color, false);
        else if (!whole_chars)
            blit_char_clipped(c, glyph, cx, cy, size, dir, cell, color);
        else
            continue;
        drawn = bgi_rect_union(drawn, cell);
    }
    if (bgi_rect_is_empty(drawn))
        return false;
    c->keep_rgb_rows = bgi_cell_rgb(color); /* only color was written (canvas.h) */
    bgi_canvas_damage(c, drawn.x0, drawn.y0, drawn.x1, drawn.y1);
    c->keep_rgb_rows = false;
    return true;
}
