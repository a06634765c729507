/*
 * ellipse.c - ellipse outlines and arcs (thin and 3 pixels thick), filled
 * ellipses and sectors. Geometry in ell.h; here we walk the visible rows.
 *
 * Every primitive visits each visible screen row once and writes, per row,
 * the right run and the mirrored left run (column 0 only once), so no pixel
 * is written twice and XOR is safe. Rows and runs are clipped before any
 * pixel is touched: a huge ellipse costs its visible rows, not its size.
 *
 * Angles are parametric: (x, y) is in the range when the angle of
 * (x * b, y * a) is, i.e. the point (a cos t, b sin t) at parameter t; for a
 * circle this is the ordinary polar angle. getarccoords' points are then the
 * ellipse points at the start and end parameters (bgi_raster_arc_ends).
 */
#include "ell.h"

/* Sets up one ellipse: clamped radii, a W table when small. */
static void ell_init(bgi_ell *e, int64_t a, int64_t b, int32_t *buf)
{
    e->a = a;
    e->b = b;
    e->tab = NULL;
    if (a >= 0 && b >= 0 && a <= BGI_ELL_TAB_MAX && b <= BGI_ELL_TAB_MAX) {
        bgi__ell_table(a, b, buf);
        e->tab = buf;
    }
}

static int64_t clamp_radius(int64_t r)
{
    if (r < 0)
        r = r < -BGI_RADIUS_MAX ? BGI_RADIUS_MAX : -r;
    return r > BGI_RADIUS_MAX ? BGI_RADIUS_MAX : r;
}

/* n cells from p with op; the switch is outside the loops. */
static void run_op(bgi_pix *p, int64_t n, bgi_cell v, int op)
{
    switch (op) {
    case BGI_OP_XOR: for (int64_t i = 0; i < n; i++) p[i] ^= v; break;
    case BGI_OP_OR: for (int64_t i = 0; i < n; i++) p[i] |= v; break;
    case BGI_OP_AND: for (int64_t i = 0; i < n; i++) p[i] &= v; break;
    case BGI_OP_NOT: for (int64_t i = 0; i < n; i++) p[i] = ~v; break;
    default: for (int64_t i = 0; i < n; i++) p[i] = v; break;
    }
}

typedef struct arcctx {
    bgi_canvas *c;
    bgi_rect clip;
    int64_t cx, cy;
    bgi_arcrange ar;
    double sx, sy;      /* parametric scaling of the angle test */
    bgi_cell color;
    int op;
    bgi_rect bb;
} arcctx;

/* Quadrant-x run [x0, x1] on screen row Y, on the side sgn (+1 right, -1
 * left); x0..x1 already clipped to the screen columns. */
static void arc_run(arcctx *k, int Y, int64_t x0, int64_t x1, int sgn)
{
    bgi_pix *row = bgi__row(k->c, Y);
    if (k->ar.full) {
        int X0 = (int)(k->cx + sgn * (sgn > 0 ? x0 : x1));
        int64_t n = x1 - x0 + 1;
        run_op(row + X0, n, k->color, k->op);
        bgi__bbox_add(&k->bb, X0, Y, X0 + (int)n - 1, Y);
        return;
    }
    double yy = (double)(k->cy - Y) * k->sy;
    int64_t start = -1;
    /* Walk left to right on screen, collecting runs that pass the angle test. */
    for (int64_t i = 0; i <= x1 - x0 + 1; i++) {
        bool in = false;
        int64_t x = 0;
        if (i <= x1 - x0) {
            x = sgn > 0 ? x0 + i : x1 - i;
            in = bgi__in_arc(&k->ar, (double)(sgn * x) * k->sx, yy);
        }
        if (in && start < 0)
            start = i;
        if (!in && start >= 0) {
            int64_t xa = sgn > 0 ? x0 + start : x1 - start;
            int X0 = (int)(k->cx + sgn * xa);
            run_op(row + X0, i - start, k->color, k->op);
            bgi__bbox_add(&k->bb, X0, Y, X0 + (int)(i - start) - 1, Y);
            start = -1;
        }
    }
}

/* The ring between inner's boundary and outer's edge; thin when inner == outer.
 * `op` and `full` are constants in each instantiation (see draw_ring). */
BGI_INLINE void ring_rows(arcctx *k, const bgi_ell *in, const bgi_ell *out, bool full, int op)
{
    int64_t ylo = bgi__max64(k->clip.y0, k->cy - out->b), yhi = bgi__min64(k->clip.y1, k->cy + out->b);
    for (int64_t Y = ylo; Y <= yhi; Y++) {
        int64_t qy = Y < k->cy ? k->cy - Y : Y - k->cy;
        int64_t hi = bgi__ell_w(out, qy);
        if (hi < 0)
            continue;
        int64_t lo = bgi__min64(bgi__ell_w(in, qy), bgi__ell_w(in, qy + 1) + 1);
        if (lo < 0)
            lo = 0;
        if (lo > hi)
            continue;
        /* right: X = cx + x */
        int64_t r0 = bgi__max64(lo, k->clip.x0 - k->cx), r1 = bgi__min64(hi, k->clip.x1 - k->cx);
        /* left: X = cx - x, x >= 1 so column cx is written once */
        int64_t l0 = bgi__max64(bgi__max64(lo, 1), k->cx - k->clip.x1), l1 = bgi__min64(hi, k->cx - k->clip.x0);
        if (!full) {
            if (l0 <= l1)
                arc_run(k, (int)Y, l0, l1, -1);
            if (r0 <= r1)
                arc_run(k, (int)Y, r0, r1, +1);
            continue;
        }
        bgi_pix *row = bgi__row(k->c, (int)Y);
        int xa = (int)k->clip.x1 + 1, xb = -1;
        if (l0 <= l1) {
            int X0 = (int)(k->cx - l1), X1 = (int)(k->cx - l0);
            for (int X = X0; X <= X1; X++)
                bgi__put(row + X, k->color, op);
            xa = X0;
            xb = X1;
        }
        if (r0 <= r1) {
            int X0 = (int)(k->cx + r0), X1 = (int)(k->cx + r1);
            for (int X = X0; X <= X1; X++)
                bgi__put(row + X, k->color, op);
            if (X0 < xa)
                xa = X0;
            xb = X1;
        }
        if (xb >= 0)
            bgi__bbox_add(&k->bb, xa, (int)Y, xb, (int)Y);
    }
}

static void draw_ring(arcctx *k, const bgi_ell *in, const bgi_ell *out)
{
    if (out->a < 0 || out->b < 0)
        return;
    if (!k->ar.full) {
        ring_rows(k, in, out, false, BGI_OP_COPY); /* arc_run dispatches the op per run */
        return;
    }
    switch (k->op) {
    case BGI_OP_XOR: ring_rows(k, in, out, true, BGI_OP_XOR); break;
    case BGI_OP_OR: ring_rows(k, in, out, true, BGI_OP_OR); break;
    case BGI_OP_AND: ring_rows(k, in, out, true, BGI_OP_AND); break;
    case BGI_OP_NOT: ring_rows(k, in, out, true, BGI_OP_NOT); break;
    default: ring_rows(k, in, out, true, BGI_OP_COPY); break;
    }
}

/* The common case gets its own loop: a whole thin ellipse from a W table,
 * entirely inside the clip, so no clipping, no angle test, and the op is a
 * constant in each instantiation. Same pixels as draw_ring. */
BGI_INLINE void quick_outline(bgi_pix *px, ptrdiff_t stride, bgi_pix *ctr, const int32_t *W, int b, bgi_cell v,
                              int op)
{
    (void)px;
    for (int qy = 0; qy <= b; qy++) {
        int hi = W[qy], lo = W[qy + 1] + 1 < hi ? W[qy + 1] + 1 : hi;
        int l1 = lo > 1 ? lo : 1;
        for (int s = 0; s < (qy ? 2 : 1); s++) {
            bgi_pix *r = ctr + (s ? qy : -qy) * stride;
            for (int x = lo; x <= hi; x++)
                bgi__put(r + x, v, op);
            for (int x = l1; x <= hi; x++)
                bgi__put(r - x, v, op);
        }
    }
}

/* A whole thin ellipse from its W table, clipped: rows by quadrant row qy
 * (both screen rows at once, W(qy+1) read once), int arithmetic only. The
 * caller checked that the bounding box meets the clip, so every coordinate
 * here is within a table size of the clip. Same pixels as ring_rows. */
BGI_INLINE void table_outline(bgi_canvas *c, bgi_rect k, int cx, int cy, const int32_t *W, int b, bgi_cell v,
                              int op, bgi_rect *bb)
{
    int q0 = cy < k.y0 ? k.y0 - cy : cy > k.y1 ? cy - k.y1 : 0;
    int q1 = cy - k.y0 > k.y1 - cy ? cy - k.y0 : k.y1 - cy;
    if (q1 > b)
        q1 = b;
    for (int qy = q0; qy <= q1; qy++) {
        int hi = W[qy], lo = W[qy + 1] + 1 < hi ? W[qy + 1] + 1 : hi;
        int r0 = cx + lo < k.x0 ? k.x0 : cx + lo, r1 = cx + hi > k.x1 ? k.x1 : cx + hi;
        int l1 = cx - (lo > 1 ? lo : 1), l0 = cx - hi;
        if (l0 < k.x0)
            l0 = k.x0;
        if (l1 > k.x1)
            l1 = k.x1;
        for (int s = 0; s < (qy ? 2 : 1); s++) {
            int Y = s ? cy + qy : cy - qy;
            if (Y < k.y0 || Y > k.y1)
                continue;
            bgi_pix *row = bgi__row(c, Y);
            for (int X = l0; X <= l1; X++)
                bgi__put(row + X, v, op);
            for (int X = r0; X <= r1; X++)
                bgi__put(row + X, v, op);
            int xa = l0 <= l1 ? l0 : r0, xb = r0 <= r1 ? r1 : l1;
            if (xa <= xb)
                bgi__bbox_add(bb, xa, Y, xb, Y);
        }
    }
}

static void table_dispatch(bgi_canvas *c, bgi_rect k, int cx, int cy, const int32_t *W, int b, bgi_cell v, int op,
                           bgi_rect *bb)
{
    switch (op) {
    case BGI_OP_XOR: table_outline(c, k, cx, cy, W, b, v, BGI_OP_XOR, bb); break;
    case BGI_OP_OR: table_outline(c, k, cx, cy, W, b, v, BGI_OP_OR, bb); break;
    case BGI_OP_AND: table_outline(c, k, cx, cy, W, b, v, BGI_OP_AND, bb); break;
    case BGI_OP_NOT: table_outline(c, k, cx, cy, W, b, v, BGI_OP_NOT, bb); break;
    default: table_outline(c, k, cx, cy, W, b, v, BGI_OP_COPY, bb); break;
    }
}

/* Whole circles inside the clip: the midpoint circle itself (equal pixel for
 * pixel to G's boundary, tested for every r <= BGI_ELL_TAB_MAX), plotted
 * eight ways with the coinciding points of the axes and diagonals written
 * once. No table, no rows: the cheapest loop there is for the commonest
 * curve. */
BGI_INLINE void midpoint_circle(bgi_pix *ctr, ptrdiff_t stride, int r, bgi_cell v, int op)
{
    if (r == 0) {
        bgi__put(ctr, v, op);
        return;
    }
    int x = r, y = 0, d = 1 - r;
    while (y <= x) {
        ptrdiff_t ys = y * stride, xs = x * stride;
        if (y == 0) {
            bgi__put(ctr + x, v, op);
            bgi__put(ctr - x, v, op);
            bgi__put(ctr + xs, v, op);
            bgi__put(ctr - xs, v, op);
        } else if (y == x) {
            bgi__put(ctr + x + ys, v, op);
            bgi__put(ctr - x + ys, v, op);
            bgi__put(ctr + x - ys, v, op);
            bgi__put(ctr - x - ys, v, op);
        } else {
            bgi__put(ctr + x + ys, v, op);
            bgi__put(ctr - x + ys, v, op);
            bgi__put(ctr + x - ys, v, op);
            bgi__put(ctr - x - ys, v, op);
            bgi__put(ctr + y + xs, v, op);
            bgi__put(ctr - y + xs, v, op);
            bgi__put(ctr + y - xs, v, op);
            bgi__put(ctr - y - xs, v, op);
        }
        y++;
        if (d < 0) {
            d += 2 * y + 1;
        } else {
            x--;
            d += 2 * (y - x) + 1;
        }
    }
}

/* The same midpoint circle when the clip cuts it: each of the eight points
 * is tested against the clip. Cheaper than building a row table for the
 * circles that merely touch a viewport edge, and the same pixels. */
BGI_INLINE void midpoint_circle_clipped(bgi_canvas *c, bgi_rect k, int cx, int cy, int r, bgi_cell v, int op)
{
    ptrdiff_t stride = c->stride;
#define PLOT(X, Y)                                                                          \
    do {                                                                                    \
        int X_ = (X), Y_ = (Y);                                                             \
        if (X_ >= k.x0 && X_ <= k.x1 && Y_ >= k.y0 && Y_ <= k.y1)                           \
            bgi__put(bgi__row(c, 0) + (ptrdiff_t)Y_ * stride + X_, v, op);                           \
    } while (0)
    if (r == 0) {
        PLOT(cx, cy);
        return;
    }
    int x = r, y = 0, d = 1 - r;
    while (y <= x) {
        if (y == 0) {
            PLOT(cx + x, cy);
            PLOT(cx - x, cy);
            PLOT(cx, cy + x);
            PLOT(cx, cy - x);
        } else if (y == x) {
            PLOT(cx + x, cy + y);
            PLOT(cx - x, cy + y);
            PLOT(cx + x, cy - y);
            PLOT(cx - x, cy - y);
        } else {
            PLOT(cx + x, cy + y);
            PLOT(cx - x, cy + y);
            PLOT(cx + x, cy - y);
            PLOT(cx - x, cy - y);
            PLOT(cx + y, cy + x);
            PLOT(cx - y, cy + x);
            PLOT(cx + y, cy - x);
            PLOT(cx - y, cy - x);
        }
        y++;
        if (d < 0) {
            d += 2 * y + 1;
        } else {
            x--;
            d += 2 * (y - x) + 1;
        }
    }
#undef PLOT
}

static void clipped_circle_dispatch(bgi_canvas *c, bgi_rect k, int cx, int cy, int r, bgi_cell v, int op)
{
    switch (op) {
    case BGI_OP_XOR: midpoint_circle_clipped(c, k, cx, cy, r, v, BGI_OP_XOR); break;
    case BGI_OP_OR: midpoint_circle_clipped(c, k, cx, cy, r, v, BGI_OP_OR); break;
    case BGI_OP_AND: midpoint_circle_clipped(c, k, cx, cy, r, v, BGI_OP_AND); break;
    case BGI_OP_NOT: midpoint_circle_clipped(c, k, cx, cy, r, v, BGI_OP_NOT); break;
    default: midpoint_circle_clipped(c, k, cx, cy, r, v, BGI_OP_COPY); break;
    }
}

static void circle_dispatch(bgi_canvas *c, int cx, int cy, int r, bgi_cell v, int op)
{
    ptrdiff_t stride = c->stride;
    bgi_pix *ctr = bgi__row(c, 0) + (ptrdiff_t)cy * stride + cx;
    switch (op) {
    case BGI_OP_XOR: midpoint_circle(ctr, stride, r, v, BGI_OP_XOR); break;
    case BGI_OP_OR: midpoint_circle(ctr, stride, r, v, BGI_OP_OR); break;
    case BGI_OP_AND: midpoint_circle(ctr, stride, r, v, BGI_OP_AND); break;
    case BGI_OP_NOT: midpoint_circle(ctr, stride, r, v, BGI_OP_NOT); break;
    default: midpoint_circle(ctr, stride, r, v, BGI_OP_COPY); break;
    }
}

static void quick_dispatch(bgi_canvas *c, int cx, int cy, const int32_t *W, int b, bgi_cell v, int op)
{
    ptrdiff_t stride = c->stride;
    bgi_pix *ctr = bgi__row(c, 0) + (ptrdiff_t)cy * stride + cx;
    switch (op) {
    case BGI_OP_XOR: quick_outline(bgi__row(c, 0), stride, ctr, W, b, v, BGI_OP_XOR); break;
    case BGI_OP_OR: quick_outline(bgi__row(c, 0), stride, ctr, W, b, v, BGI_OP_OR); break;
    case BGI_OP_AND: quick_outline(bgi__row(c, 0), stride, ctr, W, b, v, BGI_OP_AND); break;
    case BGI_OP_NOT: quick_outline(bgi__row(c, 0), stride, ctr, W, b, v, BGI_OP_NOT); break;
    default: quick_outline(bgi__row(c, 0), stride, ctr, W, b, v, BGI_OP_COPY); break;
    }
}

void BGI_RFN(bgi_raster_ellipse_arc)(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                            int start_deg, int end_deg, const bgi_pen *pen)
{
    arcctx k;
    k.c = c;
    k.clip = bgi__safe_clip(c, clip);
    if (bgi_rect_is_empty(k.clip))
        return;
    k.cx = bgi__clampc(cx);
    k.cy = bgi__clampc(cy);
    int64_t a = clamp_radius(rx), b = clamp_radius(ry);
    k.ar = bgi__arc_range(start_deg, end_deg);
    k.sx = (a > 0 && b > 0) ? (double)b : 1.0;
    k.sy = (a > 0 && b > 0) ? (double)a : 1.0;
    k.color = pen->color;
    k.op = pen->op;
    k.bb = bgi_rect_empty();
    int32_t t1[BGI_ELL_TAB_MAX + 3], t2[BGI_ELL_TAB_MAX + 3];
    bgi_ell in, out;
    if (pen->thickness == 3) {
        ell_init(&in, a - 1, b - 1, t1);
        ell_init(&out, a + 1, b + 1, t2);
        draw_ring(&k, &in, &out);
    } else {
        bool inside = k.cx - a >= k.clip.x0 && k.cx + a <= k.clip.x1 && k.cy - b >= k.clip.y0 && k.cy + b <= k.clip.y1;
        if (k.ar.full && a == b && a <= BGI_ELL_TAB_MAX && inside) {
            circle_dispatch(c, (int)k.cx, (int)k.cy, (int)a, k.color, k.op);
            bgi_canvas_damage(c, (int)(k.cx - a), (int)(k.cy - b), (int)(k.cx + a), (int)(k.cy + b));
            return;
        }
        bool meets = k.cx + a >= k.clip.x0 && k.cx - a <= k.clip.x1 && k.cy + b >= k.clip.y0 && k.cy - b <= k.clip.y1;
        if (!meets)
            return;
        if (k.ar.full && a == b && a <= 1024) {
            /* Small enough that testing every point costs less than rows. */
            clipped_circle_dispatch(c, k.clip, (int)k.cx, (int)k.cy, (int)a, k.color, k.op);
            bgi_rect box = { (int)bgi__max64(k.cx - a, k.clip.x0), (int)bgi__max64(k.cy - b, k.clip.y0),
                             (int)bgi__min64(k.cx + a, k.clip.x1), (int)bgi__min64(k.cy + b, k.clip.y1) };
            bgi__damage(c, box);
            return;
        }
        ell_init(&out, a, b, t2);
        if (k.ar.full && out.tab && inside) {
            quick_dispatch(c, (int)k.cx, (int)k.cy, out.tab, (int)b, k.color, k.op);
            bgi_canvas_damage(c, (int)(k.cx - a), (int)(k.cy - b), (int)(k.cx + a), (int)(k.cy + b));
            return;
        }
        if (k.ar.full && out.tab) {
            table_dispatch(c, k.clip, (int)k.cx, (int)k.cy, out.tab, (int)b, k.color, k.op, &k.bb);
            bgi__damage(c, k.bb);
            return;
        }
        draw_ring(&k, &out, &out);
    }
    bgi__damage(c, k.bb);
}

/* ---- fills ---- */

/* Which monotone half-line test (see mono_iv). */
enum { H_CA_GE, H_CB_LE, H_CA_LE, H_DOT_GE };

static bool half_test(const bgi_arcrange *r, int kind, double x, double y)
{
    switch (kind) {
    case H_CA_GE: return r->ax * y - r->ay * x >= 0;
    case H_CB_LE: return r->bx * y - r->by * x <= 0;
    case H_CA_LE: return r->ax * y - r->ay * x <= 0;
    default: return r->ax * x + r->ay * y >= 0;
    }
}

typedef struct iv {
    int64_t l, r;
} iv;

/* The x in [lo, hi] passing a half-plane test on a row. The tests are the
 * same double expressions bgi__in_arc evaluates and are monotone in x, so a
 * binary search finds the exact switch point of that very predicate: fills
 * and outlines agree pixel for pixel. */
static iv mono_iv(const bgi_arcrange *r, int kind, double sx, double yy, int64_t lo, int64_t hi)
{
    bool pl = half_test(r, kind, (double)lo * sx, yy), ph = half_test(r, kind, (double)hi * sx, yy);
    iv out = { lo, hi };
    if (pl == ph) {
        if (!pl)
            out.l = hi + 1;
        return out;
    }
    int64_t a = lo, b = hi; /* pl != ph: find the last x with the value of lo */
    while (b - a > 1) {
        int64_t m = a + (b - a) / 2;
        if (half_test(r, kind, (double)m * sx, yy) == pl)
            a = m;
        else
            b = m;
    }
    if (pl)
        out.r = a;
    else
        out.l = b;
    return out;
}

static iv iv_and(iv a, iv b)
{
    iv r = { bgi__max64(a.l, b.l), bgi__min64(a.r, b.r) };
    return r;
}

typedef struct fillctx {
    bgi_canvas *c;
    bgi_rect clip;
    int64_t cx, cy;
    const bgi_paint *p;
    bgi_rect bb;
} fillctx;

static void fill_x(fillctx *f, int Y, int64_t x0, int64_t x1) /* screen columns */
{
    x0 = bgi__max64(x0, f->clip.x0);
    x1 = bgi__min64(x1, f->clip.x1);
    if (x0 > x1)
        return;
    bgi__span(f->c, (int)x0, (int)x1, Y, f->p);
    bgi__bbox_add(&f->bb, (int)x0, Y, (int)x1, Y);
}

static void fill_common(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                        const bgi_arcrange *ar, const bgi_paint *p)
{
    fillctx f = { c, bgi__safe_clip(c, clip), bgi__clampc(cx), bgi__clampc(cy), p, bgi_rect_empty() };
    if (bgi_rect_is_empty(f.clip))
        return;
    int64_t a = clamp_radius(rx), b = clamp_radius(ry);
    int32_t tab[BGI_ELL_TAB_MAX + 3];
    bgi_ell e;
    ell_init(&e, a, b, tab);
    double sx = (a > 0 && b > 0) ? (double)b : 1.0, sy = (a > 0 && b > 0) ? (double)a : 1.0;
    int64_t ylo = bgi__max64(f.clip.y0, f.cy - b), yhi = bgi__min64(f.clip.y1, f.cy + b);
    for (int64_t Y = ylo; Y <= yhi; Y++) {
        int64_t w = bgi__ell_w(&e, Y < f.cy ? f.cy - Y : Y - f.cy);
        if (w < 0)
            continue;
        /* quadrant-free x offsets visible on screen */
        int64_t lo = bgi__max64(-w, f.clip.x0 - f.cx), hi = bgi__min64(w, f.clip.x1 - f.cx);
        if (lo > hi)
            continue;
        if (ar->full) {
            fill_x(&f, (int)Y, f.cx + lo, f.cx + hi);
            continue;
        }
        double yy = (double)(f.cy - Y) * sy;
        iv A = mono_iv(ar, H_CA_GE, sx, yy, lo, hi);
        iv B = mono_iv(ar, H_CB_LE, sx, yy, lo, hi);
        if (ar->span == 0) {
            iv z = iv_and(iv_and(A, mono_iv(ar, H_CA_LE, sx, yy, lo, hi)), mono_iv(ar, H_DOT_GE, sx, yy, lo, hi));
            if (z.l <= z.r)
                fill_x(&f, (int)Y, f.cx + z.l, f.cx + z.r);
        } else if (ar->span <= 180) {
            iv z = iv_and(A, B);
            if (z.l <= z.r)
                fill_x(&f, (int)Y, f.cx + z.l, f.cx + z.r);
        } else { /* union of two intervals, written without overlap */
            if (A.l > A.r) {
                A = B;
                B.l = 1;
                B.r = 0;
            }
            if (B.l <= B.r && B.l < A.l) {
                iv t = A; A = B; B = t;
            }
            if (B.l <= B.r && B.l <= A.r + 1) { /* touching or overlapping: merge */
                A.r = bgi__max64(A.r, B.r);
                B.l = 1;
                B.r = 0;
            }
            if (A.l <= A.r)
                fill_x(&f, (int)Y, f.cx + A.l, f.cx + A.r);
            if (B.l <= B.r)
                fill_x(&f, (int)Y, f.cx + B.l, f.cx + B.r);
        }
    }
    bgi__damage(c, f.bb);
}

void BGI_RFN(bgi_raster_fill_ellipse)(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                             const bgi_paint *p)
{
    bgi_arcrange full = bgi__arc_range(0, 360);
    fill_common(c, clip, cx, cy, rx, ry, &full, p);
}

void BGI_RFN(bgi_raster_fill_sector)(bgi_canvas *c, bgi_rect clip, int64_t cx, int64_t cy, int64_t rx, int64_t ry,
                            int start_deg, int end_deg, const bgi_paint *p)
{
    bgi_arcrange ar = bgi__arc_range(start_deg, end_deg);
    fill_common(c, clip, cx, cy, rx, ry, &ar, p);
}
