/*
 * raster_fns.h - the rasterisers that write cells (included by raster.h;
 * no include guard on purpose).
 *
 * The files that write cells are compiled twice, once per cell width (see
 * rast_int.h): BGI_RFN(name) is name##_c8 or name##_c32 there, and the
 * plain name everywhere else, where dispatch.c picks the variant from the
 * page (widening it first when a colour needs 32 bits). What follows holds
 * for the plain names; the variants assume the page fits every colour.
 */
#ifndef BGI_RFN
#define BGI_RFN(name) name
#endif

/* ---- spans and rectangles ---- */
/* Pixel (x,y) with op, if inside clip. */
void BGI_RFN(bgi_raster_pixel)(bgi_canvas *c, bgi_rect clip, int64_t x, int64_t y, bgi_cell color, int op);
/* Filled rectangle (corners in any order), patterned. */
void BGI_RFN(bgi_raster_bar)(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                    const bgi_paint *p);

/* ---- lines ---- */
/* Bresenham line, both ends drawn, with the pen's style, thickness and op.
 * Pixels: let u be the major axis (x when |dx| >= |dy|, else y); for every
 * u from one end to the other the minor coordinate is the ideal one rounded
 * to nearest, exact halves rounding towards +v (larger y for x-major lines,
 * larger x for y-major), so line(a,b) and line(b,a) have the same pixels,
 * max(|dx|,|dy|)+1 of them, each within half a pixel of the segment along
 * the minor axis. Style bit 15 is the pixel at the first end given, one bit
 * per major-axis step. Identical pixels to an unclipped run restricted to
 * the clip (clipping never shifts a pixel; cost is the visible length).
 * A thick line is three parallel one-pixel lines offset by -1, 0, +1
 * vertically (|dx| >= |dy|) or horizontally (steeper), as Borland draws
 * them; they never overlap, so with XOR no pixel is written twice. */
void BGI_RFN(bgi_raster_line)(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                     const bgi_pen *pen);
/* Polyline through n points (xy = x0,y0,x1,y1,...); with XOR every pixel
 * of the union is written once (shared vertices, crossings, overlapping
 * thick joints; if memory for that runs out it XORs segment by segment).
 * The style pattern restarts at each segment. n == 1 draws the point. */
void BGI_RFN(bgi_raster_polyline)(bgi_canvas *c, bgi_rect clip, const int64_t *xy, int n, const bgi_pen *pen);

/* ---- ellipses and arcs ----
 * Angles in degrees, counter-clockwise from 3 o'clock (y up on screen, so 90
 * is straight up), any int: both are taken mod 360 and then end < start
 * means end + 360; end - start >= 360 as given is the whole curve; equal
 * angles (mod 360) select only pixels exactly on that ray. For ellipses the
 * angle is parametric, i.e. the point (rx cos t, ry sin t); for circles
 * that is the polar angle (degenerate rx or ry == 0: polar).
 * rx, ry < 0 are treated as |rx|, |ry|.
 *
 * The digital ellipse G (see ell.h): in each row, up to the curve rounded
 * along x where it is steep, or along y where it is flat. The outline is
 * G's boundary: 4-fold symmetric (8-fold for circles), 8-connected, each
 * pixel once (XOR-safe), both axis ends on it, and every pixel centre
 * within half a pixel of the ideal curve: for circles exactly
 * r - 1/2 <= |p - c| <= r + 1/2 (pixel for pixel the classic midpoint
 * circle, d = 1 - r, tested for every r <= 4096); for
 * ellipses Euclidean distance <= 1/2 (tested with an exact point-ellipse
 * distance, worst seen 0.49998). r = 0 is the centre pixel; rx or ry = 0 a
 * segment. Thickness 3 draws the solid ring from the outline of
 * (rx-1, ry-1) to the outline of (rx+1, ry+1) inclusive: no holes. Curves
 * ignore the pen's style (Borland draws them solid).
 * Partial arcs are exactly the outline pixels whose angle is in range. */
void BGI_RFN(bgi_raster_ellipse_arc)(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                            int start_deg, int end_deg, const bgi_pen *pen);
/* Filled ellipse: exactly G, i.e. the outline and every pixel it encloses,
 * so fill and outline meet with no gap and no overlap beyond the outline.
 * It contains every pixel centre strictly inside (x/rx)^2 + (y/ry)^2 = 1
 * and nothing outside the ellipse with semi-axes rx + 1/2, ry + 1/2. */
void BGI_RFN(bgi_raster_fill_ellipse)(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                             const bgi_paint *p);
/* Filled elliptical sector between the angles (pieslice and sector): the
 * pixels of G whose angle is in range, with the same angle test as the arc
 * outline, by spans. The centre pixel is always in. */
void BGI_RFN(bgi_raster_fill_sector)(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                            int start_deg, int end_deg, const bgi_paint *p);

/* ---- polygons ---- */
/* Scanline fill of n points by the even-odd rule at pixel centres: pixel
 * (x,y) is in when the line through (x+1/2, y+1/2) crosses an odd number of
 * edges at or left of the centre (exact integer arithmetic; the polygon is
 * closed implicitly, self-intersections allowed). O(n log n) set-up plus
 * per visible row O(active edges) (sorting, or a parity row when busy).
 * Returns 0, or -ENOMEM (the BGI layer maps it to grNoScanMem) before
 * drawing anything. n < 3 fills nothing. */
int BGI_RFN(bgi_raster_fill_poly)(bgi_canvas *c, bgi_rect clip, const int64_t *xy, int n, const bgi_paint *p);

/* ---- flood fill ----
 * Fills the 4-connected region containing (x,y) whose pixels are not
 * `border`, stopping at border pixels and at the clip. The region is that
 * of the canvas before the call, whatever the pattern paints (also the
 * border or the seed colour). Span-based, no recursion, explicit heap stack
 * and a visited bitmap of clip width x height bits. Seed outside clip or on
 * a border pixel: nothing. Returns 0 or -ENOMEM (what was painted by then
 * stays painted and is in the damage). */
int BGI_RFN(bgi_raster_flood)(bgi_canvas *c, bgi_rect clip, int64_t x, int64_t y, bgi_cell border, const bgi_paint *p);
