/*
 * draw.c - pixels, lines, the current position, and curves.
 *
 * The BGI state (viewport offset, colour, style, write mode, aspect) is
 * turned into a pen and canvas coordinates here; the pixels are the
 * rasterisers' business.
 */
#include <stdlib.h>

#include "internal.h"

/* putpixel's rare cases: a true colour, or a page of 32-bit cells. */
static __attribute__((noinline)) void put_wide(struct bgi *g, bgi_canvas *p, int x, int y, int color)
{
    bgi_cell v = bgi_color_cell(g, color);
    if (!bgi_canvas_store(p, x, y, v))
        return;
    p->keep_rgb_rows = bgi_cell_rgb(v); /* a true colour keeps the row's mark (canvas.h) */
    bgi_canvas_damage(p, x, y, x, y);
    p->keep_rgb_rows = false;
    bgi_drawn(g);
}

BGI_EXPORT void bgi_putpixel(struct bgi *g, int x, int y, int color)
{
    if (!bgi_ready(g))
        return;
    /* putpixel is the hottest call of lab programs: one range test per
     * axis (unsigned compare of the offset into the clip), a byte store,
     * and the damage kept inline */
    const bgi_rect c = g->clip;
    int64_t cx = bgi_cx(g, x), cy = bgi_cy(g, y);
    if ((uint64_t)(cx - c.x0) > (uint64_t)(c.x1 - c.x0) || (uint64_t)(cy - c.y0) > (uint64_t)(c.y1 - c.y0))
        return;
    bgi_canvas *p = bgi_active(g);
    if (bgi_is_rgb(color) || p->wide) {
        put_wide(g, p, (int)cx, (int)cy, color);
        return;
    }
    bgi_canvas_row8(p, (int)cy)[cx] = (uint8_t)(color & g->maxcolor);
    bgi_rect *d = &p->dirty;
    if (d->x0 > d->x1) {
        d->x0 = d->x1 = (int)cx;
        d->y0 = d->y1 = (int)cy;
    } else {
        if (cx < d->x0) d->x0 = (int)cx;
        if (cx > d->x1) d->x1 = (int)cx;
        if (cy < d->y0) d->y0 = (int)cy;
        if (cy > d->y1) d->y1 = (int)cy;
    }
    bgi_drawn(g);
}

BGI_EXPORT unsigned bgi_getpixel(struct bgi *g, int x, int y)
{
    if (!bgi_ready(g))
        return 0;
    int64_t cx = bgi_cx(g, x), cy = bgi_cy(g, y);
    if (cx < 0 || cy < 0 || cx >= g->w || cy >= g->h)
        return 0;
    return bgi_canvas_get(bgi_active(g), (int)cx, (int)cy);
}

static void draw_line(struct bgi *g, int64_t x1, int64_t y1, int64_t x2, int64_t y2)
{
    bgi_pen pen = bgi_current_pen(g);
    bgi_raster_line(bgi_active(g), bgi_clip(g), x1, y1, x2, y2, &pen);
    bgi_drawn(g);
}

BGI_EXPORT void bgi_line(struct bgi *g, int x1, int y1, int x2, int y2)
{
    if (!bgi_ready(g))
        return;
    draw_line(g, bgi_cx(g, x1), bgi_cy(g, y1), bgi_cx(g, x2), bgi_cy(g, y2));
}

BGI_EXPORT void bgi_lineto(struct bgi *g, int x, int y)
{
    if (!bgi_ready(g))
        return;
    draw_line(g, bgi_cx(g, g->cpx), bgi_cy(g, g->cpy), bgi_cx(g, x), bgi_cy(g, y));
    g->cpx = x;
    g->cpy = y;
}

BGI_EXPORT void bgi_linerel(struct bgi *g, int dx, int dy)
{
    if (!bgi_ready(g))
        return;
    int64_t x = (int64_t)g->cpx + dx, y = (int64_t)g->cpy + dy;
    draw_line(g, bgi_cx(g, g->cpx), bgi_cy(g, g->cpy), g->vp_left + x, g->vp_top + y);
    g->cpx = bgi_clamp_int(x);
    g->cpy = bgi_clamp_int(y);
}

BGI_EXPORT void bgi_moveto(struct bgi *g, int x, int y)
{
    if (!bgi_ready(g))
        return;
    g->cpx = x;
    g->cpy = y;
}

BGI_EXPORT void bgi_moverel(struct bgi *g, int dx, int dy)
{
    if (!bgi_ready(g))
        return;
    g->cpx = bgi_clamp_int((int64_t)g->cpx + dx);
    g->cpy = bgi_clamp_int((int64_t)g->cpy + dy);
}

BGI_EXPORT int bgi_getx(struct bgi *g) { return g->cpx; }
BGI_EXPORT int bgi_gety(struct bgi *g) { return g->cpy; }

/* A closed outline through the corners: with XOR each corner is written once. */
void bgi_outline_rect(struct bgi *g, int64_t l, int64_t t, int64_t r, int64_t b)
{
    int64_t xy[10] = { l, t, r, t, r, b, l, b, l, t };
    bgi_pen pen = bgi_current_pen(g);
    bgi_raster_polyline(bgi_active(g), bgi_clip(g), xy, 5, &pen);
    bgi_drawn(g);
}

BGI_EXPORT void bgi_rectangle(struct bgi *g, int left, int top, int right, int bottom)
{
    if (!bgi_ready(g))
        return;
    bgi_outline_rect(g, bgi_cx(g, left), bgi_cy(g, top), bgi_cx(g, right), bgi_cy(g, bottom));
}

/* A polygon argument in canvas coordinates, with room for one more point
 * (to close an outline). NULL when there is nothing to draw: n == 0, or a
 * bad argument (grError) or no memory (grNoScanMem) recorded. */
int64_t *bgi_poly_points(struct bgi *g, int n, const int *pts)
{
    if (n < 0 || (n > 0 && !pts)) {
        bgi_seterr(g, grError);
        return NULL;
    }
    if (n == 0)
        return NULL;
    int64_t *xy = malloc(sizeof(int64_t) * 2 * ((size_t)n + 1));
    if (!xy) {
        bgi_seterr(g, grNoScanMem);
        return NULL;
    }
    for (int i = 0; i < n; i++) {
        xy[2 * i] = bgi_cx(g, pts[2 * i]);
        xy[2 * i + 1] = bgi_cy(g, pts[2 * i + 1]);
    }
    return xy;
}

BGI_EXPORT void bgi_drawpoly(struct bgi *g, int n, const int *pts)
{
    if (!bgi_ready(g))
        return;
    int64_t *xy = bgi_poly_points(g, n, pts);
    if (!xy)
        return;
    bgi_pen pen = bgi_current_pen(g);
    bgi_raster_polyline(bgi_active(g), bgi_clip(g), xy, n, &pen);
    free(xy);
    bgi_drawn(g);
}

BGI_EXPORT void bgi_setlinestyle(struct bgi *g, int style, unsigned pattern, int thickness)
{
    if (!bgi_ready(g))
        return;
    if (style < SOLID_LINE || style > USERBIT_LINE || (thickness != NORM_WIDTH && thickness != THICK_WIDTH)) {
        bgi_seterr(g, grError);
        return;
    }
    g->linestyle = style;
    g->upattern = style == USERBIT_LINE ? (pattern & 0xFFFFu) : g->upattern;
    g->thickness = thickness;
}

BGI_EXPORT void bgi_getlinesettings(struct bgi *g, struct linesettingstype *info)
{
    if (!info)
        return;
    info->linestyle = g->linestyle;
    info->upattern = bgi_current_pen(g).style; /* the style's 16 bits, or the user's */
    info->thickness = g->thickness;
}

BGI_EXPORT void bgi_setwritemode(struct bgi *g, int mode)
{
    if (!bgi_ready(g))
        return;
    if (mode != COPY_PUT && mode != XOR_PUT) {
        bgi_seterr(g, grError);
        return;
    }
    g->writemode = mode;
}

/* ---- curves ---- */

/* Borland corrects circles, arcs and pie slices for the pixel aspect: the
 * vertical radius is r * xasp / yasp. */
int64_t bgi_aspect_ry(const struct bgi *g, int r)
{
    int64_t ar = r < 0 ? -(int64_t)r : r;
    return (ar * g->xasp + g->yasp / 2) / g->yasp;
}

void bgi_record_arc(struct bgi *g, int64_t cx, int64_t cy, int64_t rx, int64_t ry, int st, int end)
{
    int64_t xs, ys, xe, ye;
    bgi_raster_arc_ends(cx, cy, rx, ry, st, end, &xs, &ys, &xe, &ye);
    g->arc_x = bgi_clamp_int(cx - g->vp_left);
    g->arc_y = bgi_clamp_int(cy - g->vp_top);
    g->arc_xs = bgi_clamp_int(xs - g->vp_left);
    g->arc_ys = bgi_clamp_int(ys - g->vp_top);
    g->arc_xe = bgi_clamp_int(xe - g->vp_left);
    g->arc_ye = bgi_clamp_int(ye - g->vp_top);
}

static void draw_arc(struct bgi *g, int x, int y, int st, int end, int64_t rx, int64_t ry, bool record)
{
    int64_t cx = bgi_cx(g, x), cy = bgi_cy(g, y);
    bgi_pen pen = bgi_curve_pen(g);
    bgi_raster_ellipse_arc(bgi_active(g), bgi_clip(g), cx, cy, rx, ry, st, end, &pen);
    if (record)
        bgi_record_arc(g, cx, cy, rx, ry, st, end);
    bgi_drawn(g);
}

BGI_EXPORT void bgi_circle(struct bgi *g, int x, int y, int r)
{
    if (!bgi_ready(g))
        return;
    int64_t ar = r < 0 ? -(int64_t)r : r;
    draw_arc(g, x, y, 0, 360, ar, bgi_aspect_ry(g, r), false);
}

BGI_EXPORT void bgi_arc(struct bgi *g, int x, int y, int st, int end, int r)
{
    if (!bgi_ready(g))
        return;
    int64_t ar = r < 0 ? -(int64_t)r : r;
    draw_arc(g, x, y, st, end, ar, bgi_aspect_ry(g, r), true);
}

BGI_EXPORT void bgi_ellipse(struct bgi *g, int x, int y, int st, int end, int rx, int ry)
{
    if (!bgi_ready(g))
        return;
    int64_t arx = rx < 0 ? -(int64_t)rx : rx, ary = ry < 0 ? -(int64_t)ry : ry;
    draw_arc(g, x, y, st, end, arx, ary, true);
}

BGI_EXPORT void bgi_getarccoords(struct bgi *g, struct arccoordstype *ac)
{
    if (!ac)
        return;
    ac->x = g->arc_x;
    ac->y = g->arc_y;
    ac->xstart = g->arc_xs;
    ac->ystart = g->arc_ys;
    ac->xend = g->arc_xe;
    ac->yend = g->arc_ye;
}
