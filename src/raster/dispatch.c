/*
 * dispatch.c - the public rasterisers: pick the cell width of the page.
 *
 * Once per primitive, never per pixel: a page is byte cells until a colour
 * needs more (a COLOR(r,g,b), or the complement a NOT writes), then it is
 * widened first, so the pixels a page holds never depend on its width.
 * A widening that runs out of memory draws nothing (fills report -ENOMEM).
 */
#include <errno.h>

#include "rast_int.h"

#undef BGI_RFN
#define BGI_RFN(name) name##_c8
#include "raster_fns.h"
#undef BGI_RFN
#define BGI_RFN(name) name##_c32
#include "raster_fns.h"
#undef BGI_RFN

/* Calls the variant of fn for the page's cell width. */
#define BY_WIDTH(fn, ...) (c->wide ? fn##_c32(__VA_ARGS__) : fn##_c8(__VA_ARGS__))

/* The value a write op can leave in a cell that held an index. */
static bgi_cell op_result(bgi_cell v, int op)
{
    switch (op) {
    case BGI_OP_NOT: return ~v;
    case BGI_OP_AND: return 0; /* index & v is an index */
    default: return v;
    }
}

static bool pen_fits(bgi_canvas *c, const bgi_pen *pen)
{
    return bgi_canvas_fit(c, op_result(pen->color, pen->op));
}

static bool paint_fits(bgi_canvas *c, const bgi_paint *p)
{
    return bgi_canvas_fit(c, p->color) && (!p->pattern || bgi_canvas_fit(c, p->bkcolor));
}

/*
 * The rows' true-colour marks (canvas.h): a write that leaves every true
 * colour a true colour keeps them (KEEPING around it: its damage then does
 * not drop them), and a bar or a solid line that covers whole rows in one
 * true colour marks them. Everything else drops the marks of the rows it
 * damages. COPY, OR and AND of a true colour leave the flag wherever it
 * was; XOR and NOT of one clear it.
 */
static bool op_keeps_rgb(bgi_cell v, int op)
{
    return bgi_cell_rgb(v) && (op == BGI_OP_COPY || op == BGI_OP_OR || op == BGI_OP_AND);
}
static bool paint_keeps_rgb(const bgi_paint *p)
{
    return bgi_cell_rgb(p->color) && (!p->pattern || bgi_cell_rgb(p->bkcolor));
}
#define KEEPING(keep, call)                                                                  \
    do {                                                                                     \
        c->keep_rgb_rows = (keep);                                                           \
        call;                                                                                \
        c->keep_rgb_rows = false;                                                            \
    } while (0)

/* Marks the rows y0..y1 a write covered from the left edge of the page to
 * the right one (x0..x1 and the clip both spanning the page's width). */
static void mark_whole_rows(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1,
                            int64_t y1)
{
    bgi_rect k = bgi_rect_intersect(clip, (bgi_rect){ 0, 0, c->w - 1, c->h - 1 });
    if (bgi_rect_is_empty(k) || k.x0 != 0 || k.x1 != c->w - 1 || bgi__min64(x0, x1) > 0 ||
        bgi__max64(x0, x1) < c->w - 1)
        return;
    int64_t lo = bgi__max64(bgi__min64(y0, y1), k.y0), hi = bgi__min64(bgi__max64(y0, y1), k.y1);
    if (lo <= hi)
        bgi_canvas_mark_rgb_rows(c, (int)lo, (int)hi, true);
}

void bgi_raster_pixel(bgi_canvas *c, bgi_rect clip, int64_t x, int64_t y, bgi_cell color, int op)
{
    if (bgi_canvas_fit(c, op_result(color, op)))
        KEEPING(op_keeps_rgb(color, op), BY_WIDTH(bgi_raster_pixel, c, clip, x, y, color, op));
}

void bgi_raster_hspan(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t x1, int64_t y, const bgi_paint *p)
{
    bgi_raster_bar(c, clip, x0, y, x1, y, p);
}

/* The one colour a paint puts everywhere, if it is one. */
static bool paint_uniform(const bgi_paint *p, bgi_cell *v)
{
    if (!p->pattern) {
        *v = p->color;
        return true;
    }
    uint8_t all = p->pattern[0];
    for (int i = 1; i < 8; i++)
        if (p->pattern[i] != all)
            return false;
    if (all != 0x00 && all != 0xFF)
        return false;
    *v = all ? p->color : p->bkcolor;
    return true;
}

void bgi_raster_bar(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                    const bgi_paint *p)
{
    /* A bar over the whole page in one index is a clear: it makes a wide
     * page narrow again, so COLOR() in one frame does not slow the next. */
    bgi_cell v;
    if (c->wide && paint_uniform(p, &v) && bgi_cell_narrow(v)) {
        bgi_rect k = bgi_rect_intersect(clip, (bgi_rect){ 0, 0, c->w - 1, c->h - 1 });
        if (k.x0 == 0 && k.y0 == 0 && k.x1 == c->w - 1 && k.y1 == c->h - 1 &&
            bgi__min64(x0, x1) <= 0 && bgi__min64(y0, y1) <= 0 &&
            bgi__max64(x0, x1) >= c->w - 1 && bgi__max64(y0, y1) >= c->h - 1) {
            bgi_canvas_clear(c, v);
            return;
        }
    }
    if (!paint_fits(c, p))
        return;
    KEEPING(paint_keeps_rgb(p), BY_WIDTH(bgi_raster_bar, c, clip, x0, y0, x1, y1, p));
    if (c->wide && paint_uniform(p, &v) && bgi_cell_rgb(v))
        mark_whole_rows(c, clip, x0, y0, x1, y1);
}

void bgi_raster_line(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                     const bgi_pen *pen)
{
    if (!pen_fits(c, pen))
        return;
    KEEPING(op_keeps_rgb(pen->color, pen->op), BY_WIDTH(bgi_raster_line, c, clip, x0, y0, x1, y1, pen));
    /* a solid thin horizontal line writes every cell from x0 to x1 */
    if (c->wide && y0 == y1 && pen->style == 0xFFFF && pen->thickness == 1 &&
        pen->op == BGI_OP_COPY && bgi_cell_rgb(pen->color))
        mark_whole_rows(c, clip, x0, y0, x1, y1);
}

void bgi_raster_polyline(bgi_canvas *c, bgi_rect clip, const int64_t *xy, int n, const bgi_pen *pen)
{
    if (pen_fits(c, pen))
        KEEPING(op_keeps_rgb(pen->color, pen->op), BY_WIDTH(bgi_raster_polyline, c, clip, xy, n, pen));
}

void bgi_raster_ellipse_arc(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                            int start_deg, int end_deg, const bgi_pen *pen)
{
    if (pen_fits(c, pen))
        KEEPING(op_keeps_rgb(pen->color, pen->op),
                BY_WIDTH(bgi_raster_ellipse_arc, c, clip, cx, cy, rx, ry, start_deg, end_deg, pen));
}

void bgi_raster_fill_ellipse(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                             const bgi_paint *p)
{
    if (paint_fits(c, p))
        KEEPING(paint_keeps_rgb(p), BY_WIDTH(bgi_raster_fill_ellipse, c, clip, cx, cy, rx, ry, p));
}

void bgi_raster_fill_sector(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                            int start_deg, int end_deg, const bgi_paint *p)
{
    if (paint_fits(c, p))
        KEEPING(paint_keeps_rgb(p),
                BY_WIDTH(bgi_raster_fill_sector, c, clip, cx, cy, rx, ry, start_deg, end_deg, p));
}

int bgi_raster_fill_poly(bgi_canvas *c, bgi_rect clip, const int64_t *xy, int n, const bgi_paint *p)
{
    if (!paint_fits(c, p))
        return -ENOMEM;
    int r;
    KEEPING(paint_keeps_rgb(p), r = BY_WIDTH(bgi_raster_fill_poly, c, clip, xy, n, p));
    return r;
}

int bgi_raster_flood(bgi_canvas *c, bgi_rect clip, int64_t x, int64_t y, bgi_cell border, const bgi_paint *p)
{
    if (!paint_fits(c, p))
        return -ENOMEM;
    int r;
    KEEPING(paint_keeps_rgb(p), r = BY_WIDTH(bgi_raster_flood, c, clip, x, y, border, p));
    return r;
}
