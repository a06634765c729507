/*
 * rast_int.h - helpers shared by the rasterisers of src/raster (not a
 * contract: only files in this directory include it).
 *
 * Exactness rules: every coordinate is first clamped to +-BGI_COORD_LIM so
 * that differences fit in int64 and products of two differences fit in a
 * 128-bit integer; clipped set-up maths is done in bgi_i128, per-pixel loops
 * then run in int64/ptrdiff_t on values already known to be in range.
 */
#ifndef BAREBGI_RAST_INT_H
#define BAREBGI_RAST_INT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

/*
 * Files that write cells are compiled once per cell width, with
 * BGI_CELL_BITS 8 or 32 (meson.build): bgi_pix is then the cell type,
 * bgi__row() the row of the page's array, and BGI_RFN() gives every
 * function that raster_fns.h declares (and bgi__span) its width suffix.
 * The rest of this directory (geometry, no cells) is compiled once.
 */
#if defined(BGI_CELL_BITS) && BGI_CELL_BITS == 8
typedef uint8_t bgi_pix;
#define BGI_RFN(name) name##_c8
#define bgi__row bgi_canvas_row8
#elif defined(BGI_CELL_BITS) && BGI_CELL_BITS == 32
typedef uint32_t bgi_pix;
#define BGI_RFN(name) name##_c32
#define bgi__row bgi_canvas_row32
#elif defined(BGI_CELL_BITS)
#error "BGI_CELL_BITS is 8 or 32"
#endif

#include "raster.h"

__extension__ typedef __int128 bgi_i128;
__extension__ typedef unsigned __int128 bgi_u128;

#define BGI_INLINE static inline __attribute__((always_inline))

/* 2^60: far beyond any int plus viewport offset, small enough that
 * 2 * (difference)^2 fits in an i128 with room to spare. */
#define BGI_COORD_LIM ((int64_t)1 << 60)

BGI_INLINE int64_t bgi__clampc(int64_t v)
{
    return v < -BGI_COORD_LIM ? -BGI_COORD_LIM : v > BGI_COORD_LIM ? BGI_COORD_LIM : v;
}
BGI_INLINE int64_t bgi__min64(int64_t a, int64_t b) { return a < b ? a : b; }
BGI_INLINE int64_t bgi__max64(int64_t a, int64_t b) { return a > b ? a : b; }
BGI_INLINE int64_t bgi__abs64(int64_t a) { return a < 0 ? -a : a; } /* callers keep |a| < 2^63 */

/* Floor and ceiling division, d > 0. */
BGI_INLINE bgi_i128 bgi__fdiv(bgi_i128 n, bgi_i128 d)
{
    bgi_i128 q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}
BGI_INLINE bgi_i128 bgi__cdiv(bgi_i128 n, bgi_i128 d)
{
    bgi_i128 q = n / d;
    return (n % d != 0 && n > 0) ? q + 1 : q;
}

/* The clip, made safe: intersected with the canvas so that nothing a caller
 * passes can make us write outside the pixel array. */
BGI_INLINE bgi_rect bgi__safe_clip(const bgi_canvas *c, bgi_rect clip)
{
    bgi_rect all = { 0, 0, c->w - 1, c->h - 1 };
    return bgi_rect_intersect(clip, all);
}

/* Growing bounding box of what a primitive wrote; one damage call at the end. */
BGI_INLINE void bgi__bbox_add(bgi_rect *b, int x0, int y0, int x1, int y1)
{
    if (bgi_rect_is_empty(*b)) {
        b->x0 = x0; b->y0 = y0; b->x1 = x1; b->y1 = y1;
        return;
    }
    if (x0 < b->x0) b->x0 = x0;
    if (y0 < b->y0) b->y0 = y0;
    if (x1 > b->x1) b->x1 = x1;
    if (y1 > b->y1) b->y1 = y1;
}
BGI_INLINE void bgi__damage(bgi_canvas *c, bgi_rect b)
{
    if (!bgi_rect_is_empty(b))
        bgi_canvas_damage(c, b.x0, b.y0, b.x1, b.y1);
}

#ifdef BGI_CELL_BITS
/* One cell written with a write op. `op` is a constant at every call site
 * inside a specialised loop, so the switch folds away. NOT writes the
 * complement of the pen colour (putimage's NOT_PUT copies the inverted
 * source); the BGI layer masks colours to the mode if it wants to. Values
 * are cut to the cell width: dispatch.c has made sure they fit. */
BGI_INLINE void bgi__put(bgi_pix *p, bgi_cell v, int op)
{
    switch (op) {
    case BGI_OP_XOR: *p = (bgi_pix)(*p ^ v); break;
    case BGI_OP_OR: *p = (bgi_pix)(*p | v); break;
    case BGI_OP_AND: *p = (bgi_pix)(*p & v); break;
    case BGI_OP_NOT: *p = (bgi_pix)~v; break;
    default: *p = (bgi_pix)v; break;
    }
}

/* Pre-clipped span (x0 <= x1 inside the canvas row y), patterned: the one
 * inner loop of all area fills. Adds no damage; callers do. */
#define bgi__span BGI_RFN(bgi__span)
void bgi__span(bgi_canvas *c, int x0, int x1, int y, const bgi_paint *p);
#endif

/* Byte masks of the 256 pattern rows (pattern.c): byte i in memory order
 * is 0xFF when the row's bit 7 - i (column i % 8) is set. */
extern const uint64_t bgi__pattern_bytes[256];

/* Integer square root: floor(sqrt(n)). */
uint64_t bgi__isqrt(bgi_u128 n);

#endif
