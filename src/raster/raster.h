/*
 * raster.h - pure rasterisers on a bgi_canvas.
 *
 * Rules every function here keeps:
 *  - Coordinates are canvas coordinates in int64_t, so that any int the
 *    program passed plus a viewport offset is exact; nothing overflows for
 *    any input in INT_MIN..INT_MAX. Coordinates beyond +-2^60 are clamped
 *    to +-2^60 and radii beyond 2^31 to 2^31 (any int64 is safe; shapes
 *    that large are never visible differently anyway).
 *  - `clip` is intersected with the canvas first, so no argument can make a
 *    function write outside the pixel array.
 *  - Each primitive clips once against `clip` (inclusive, already inside the
 *    canvas) and then writes only visible pixels: a mostly off-screen shape
 *    costs time for its visible part, never for its size.
 *  - Each primitive adds the bounding box of what it wrote to canvas->dirty
 *    (bgi_canvas_damage), once, not per pixel.
 *  - No function pointer per pixel: the write op is a switch outside the
 *    inner loops (or a small inline helper the compiler hoists).
 *  - Nothing here knows about BGI state: colours, styles and patterns come in
 *    as arguments.
 */
#ifndef BAREBGI_RASTER_H
#define BAREBGI_RASTER_H

#include <stdint.h>

#include "../canvas/canvas.h"

/* Write operations (same numbers as graphics.h's putimage_ops). XOR, OR and
 * AND combine the raw cell bits; NOT writes ~color, cut to the cell width
 * (the BGI layer masks colours to the mode if it wants to). */
enum bgi_op { BGI_OP_COPY = 0, BGI_OP_XOR = 1, BGI_OP_OR = 2, BGI_OP_AND = 3, BGI_OP_NOT = 4 };

/* How area fills write: an 8x8 pattern (row y%8, bit 7 is x%8 == 0, i.e. MSB
 * leftmost, anchored at canvas coordinates); 1-bits get `color`, 0-bits get
 * `bkcolor`. pattern == NULL means solid `color`. Fills always COPY. */
typedef struct bgi_paint {
    bgi_cell color;
    bgi_cell bkcolor;
    const uint8_t *pattern;
} bgi_paint;

/* How lines write: 16-bit style mask (bit 15 is the first pixel, pattern
 * restarts at each primitive), thickness 1 or 3, and the write op. */
typedef struct bgi_pen {
    bgi_cell color;
    uint16_t style;     /* 0xFFFF for solid */
    int thickness;      /* 1 (NORM_WIDTH) or 3 (THICK_WIDTH) */
    int op;             /* BGI_OP_COPY or BGI_OP_XOR (others accepted too) */
} bgi_pen;

/* The twelve Borland fill patterns, indexed by fill_patterns (EMPTY_FILL..CLOSE_DOT_FILL). */
extern const uint8_t bgi_fill_patterns[12][8];

/* The end points of an arc of bgi_raster_ellipse_arc (raster_fns.h), as
 * getarccoords reports them: the ellipse
 * points at the start and end parameter, rounded to the nearest pixel (y
 * down). For circles each is within one pixel (8-neighbour or on it) of a
 * drawn arc pixel, for ellipses with both semi-axes >= 5 within two. */
void bgi_raster_arc_ends(int64_t cx, int64_t cy, int64_t rx, int64_t ry, int start_deg, int end_deg,
                         int64_t *xs, int64_t *ys, int64_t *xe, int64_t *ye);

#include "raster_fns.h"

/* Horizontal span x0..x1 (any order) on row y, patterned: a bar one row high
 * (dispatch.c; no per-width variant of its own). */
void bgi_raster_hspan(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t x1, int64_t y, const bgi_paint *p);

#endif
