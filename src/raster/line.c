/*
 * line.c - Bresenham lines with exact analytic clipping, styles, thickness,
 * and polylines that XOR every pixel once.
 *
 * Which pixels a line has (the definition every other property follows from):
 * let u be the major axis (x when |dx| >= |dy|, else y) and v the minor one,
 * and orient the line so that u grows (u0 <= u1). Then for every integer
 * t = 0..du the pixel is (u0 + t, v0 + sv * m(t)) with
 *     m(t) = floor((2 * t * |dv| + du - (sv < 0)) / (2 * du)),
 * i.e. the minor coordinate is the ideal one rounded to nearest, ties going
 * towards larger v for the oriented line. Because the orientation is
 * canonical, line(a,b) and line(b,a) have exactly the same pixels; the style
 * mask is still counted from the first end the caller gave.
 *
 * Clipping solves m(t) in [A, B] for t in closed form (128-bit exact), then
 * starts the incremental loop at the first visible t with the exact error
 * term, so clipped pixels equal the unclipped ones inside the clip and the
 * cost is the visible length.
 */
#include <stdlib.h>

#include "rast_int.h"

/* Pseudo write op: append cell offsets to a buffer instead of writing. */
#define OP_COLLECT 5

typedef struct pixbuf {
    ptrdiff_t *v;
    size_t n, cap;
    bool failed;
} pixbuf;

static void pixbuf_push(pixbuf *b, ptrdiff_t off)
{
    if (b->n == b->cap) {
        size_t ncap = b->cap ? b->cap * 2 : 1024;
        ptrdiff_t *nv = b->failed ? NULL : realloc(b->v, ncap * sizeof *nv);
        if (!nv) {
            b->failed = true;
            return;
        }
        b->v = nv;
        b->cap = ncap;
    }
    b->v[b->n++] = off;
}

/* The loop state of one clipped line run. */
typedef struct run {
    ptrdiff_t off;            /* cell offset of the first visible pixel */
    ptrdiff_t pmaj, pmin;     /* offset steps along the major axis, and minor (with sign) */
    int64_t r, einc, elim;    /* Bresenham remainder, its increment and modulus */
    int64_t n;                /* visible pixels */
    unsigned k;               /* style bit index of the first visible pixel, mod 16 */
    unsigned dk;              /* +1 or -1 (mod 16) */
} run;

/* One pixel of a run, then one step along it. */
BGI_INLINE void run_pixel(bgi_pix *px, const run *s, ptrdiff_t *off, int64_t *r, unsigned *k, bgi_cell color,
                          uint16_t style, bool solid, int op, pixbuf *pb)
{
    if (solid || ((style >> (15u - *k)) & 1u)) {
        if (op == OP_COLLECT)
            pixbuf_push(pb, *off);
        else
            bgi__put(px + *off, color, op);
    }
    *k = (*k + s->dk) & 15u;
    /* Branch-free minor step: random lines would mispredict a branch, and
     * GCC compiles a ?: here into one. On x86-64 the step is an add that
     * sets the flags and two cmovs (a two-instruction loop-carried chain);
     * elsewhere a mask, all ones while the remainder stays below the
     * modulus (no minor step); -DBGI_PORTABLE builds that one here too. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(BGI_PORTABLE)
    int64_t t = *r, ra;
    ptrdiff_t o = *off + s->pmaj, od = *off + s->pmaj + s->pmin;
    __asm__("lea (%[t],%[einc]), %[ra]\n\t"
            "add %[stepd], %[t]\n\t"
            "cmovns %[t], %[ra]\n\t"
            "cmovns %[od], %[o]"
            : [t] "+&r"(t), [ra] "=&r"(ra), [o] "+r"(o)
            : [einc] "r"(s->einc), [stepd] "r"(s->einc - s->elim), [od] "r"(od)
            : "cc");
    *r = ra;
    *off = o;
#else
    int64_t t = *r + (s->einc - s->elim);
    int64_t m = t < 0 ? -1 : 0;
    *r = t + (s->elim & m);
    *off += s->pmaj + (s->pmin & ~m);
#endif
}

/* Runs a and b (b.n == a.n or a.n - 1) interleaved: each has its own
 * remainder chain, so the CPU steps both at once instead of waiting for
 * one add and cmov per pixel. The pixels are distinct, so the order does
 * not matter, even for XOR. */
BGI_INLINE void run_loop(bgi_pix *px, run a, run b, bgi_cell color, uint16_t style, bool solid, int op, pixbuf *pb)
{
    ptrdiff_t oa = a.off, ob = b.off;
    int64_t ra = a.r, rb = b.r;
    unsigned ka = a.k, kb = b.k;
    for (int64_t i = 0; i < b.n; i++) {
        run_pixel(px, &a, &oa, &ra, &ka, color, style, solid, op, pb);
        run_pixel(px, &b, &ob, &rb, &kb, color, style, solid, op, pb);
    }
    for (int64_t i = b.n; i < a.n; i++)
        run_pixel(px, &a, &oa, &ra, &ka, color, style, solid, op, pb);
}

static void run_dispatch(bgi_pix *px, run a, run b, bgi_cell color, uint16_t style, int op, pixbuf *pb)
{
    bool solid = style == 0xFFFFu;
#define CASE(OP)                                                          \
    case OP:                                                              \
        if (solid)                                                        \
            run_loop(px, a, b, color, style, true, OP, pb);               \
        else                                                              \
            run_loop(px, a, b, color, style, false, OP, pb);              \
        break;
    switch (op) {
    CASE(BGI_OP_XOR)
    CASE(BGI_OP_OR)
    CASE(BGI_OP_AND)
    CASE(BGI_OP_NOT)
    CASE(OP_COLLECT)
    default:
    CASE(BGI_OP_COPY)
    }
#undef CASE
}

/* m(t) and the remainder at t (0 <= t <= du, du > 0): floor and rest of
 * (2 t |dv| + bias) / (2 du), in 64 bits when the numbers allow. */
static void minor_at(int64_t t, int64_t adv, int64_t bias, int64_t d2, int64_t *m, int64_t *r)
{
    if (t < ((int64_t)1 << 30) && adv < ((int64_t)1 << 30)) {
        int64_t num = 2 * t * adv + bias;
        *m = num / d2;
        *r = num % d2;
    } else {
        bgi_i128 num = (bgi_i128)2 * t * adv + bias;
        *m = (int64_t)(num / d2);
        *r = (int64_t)(num % d2);
    }
}

/* One thin line; returns the bounding box of its visible pixels. */
static bgi_rect thin_line(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                          bgi_cell color, uint16_t style, int op, pixbuf *pb)
{
    bgi_rect none = bgi_rect_empty();
    int64_t dx = x1 - x0, dy = y1 - y0; /* |.| <= 2^61: coordinates are clamped */
    bool xmaj = bgi__abs64(dx) >= bgi__abs64(dy);
    int64_t u0, v0, u1, v1, cu0, cu1, cv0, cv1;
    if (xmaj) {
        u0 = x0; v0 = y0; u1 = x1; v1 = y1;
        cu0 = clip.x0; cu1 = clip.x1; cv0 = clip.y0; cv1 = clip.y1;
    } else {
        u0 = y0; v0 = x0; u1 = y1; v1 = x1;
        cu0 = clip.y0; cu1 = clip.y1; cv0 = clip.x0; cv1 = clip.x1;
    }
    bool rev = u1 < u0;
    if (rev) {
        int64_t t = u0; u0 = u1; u1 = t;
        t = v0; v0 = v1; v1 = t;
    }
    int64_t du = u1 - u0, dv = v1 - v0;
    int sv = dv < 0 ? -1 : 1;
    int64_t adv = bgi__abs64(dv);
    int64_t d2 = 2 * du;                 /* modulus of the remainder; 0 for a point */
    int64_t bias = du - (sv < 0);        /* see the definition at the top */

    /* Visible t: major axis first. */
    int64_t tlo = bgi__max64(0, cu0 - u0), thi = bgi__min64(du, cu1 - u0);
    if (tlo > thi)
        return none;
    /* Minor axis: m(t) must lie in [A, B]. */
    int64_t A = sv > 0 ? cv0 - v0 : v0 - cv1;
    int64_t B = sv > 0 ? cv1 - v0 : v0 - cv0;
    if (B < 0 || A > adv)
        return none;
    if (adv == 0) {
        if (A > 0)
            return none;
    } else {
        if (A > 0) { /* first t with m(t) >= A */
            bgi_i128 t = bgi__cdiv((bgi_i128)d2 * A - bias, (bgi_i128)2 * adv);
            if (t > tlo)
                tlo = (int64_t)t;
        }
        if (B < adv) { /* last t with m(t) <= B */
            bgi_i128 t = bgi__cdiv((bgi_i128)d2 * (B + 1) - bias, (bgi_i128)2 * adv) - 1;
            if (t < thi)
                thi = (int64_t)t;
        }
        if (tlo > thi)
            return none;
    }

    /* Exact state at tlo (a point, du == 0, has m == 0). */
    int64_t m0 = 0, r0 = bias, m1 = adv;
    if (du > 0) {
        if (tlo > 0)
            minor_at(tlo, adv, bias, d2, &m0, &r0);
        if (thi < du)
            m1 = (int64_t)(((bgi_i128)2 * thi * adv + bias) / d2);
    } else {
        r0 = 0;
        m1 = 0;
    }
    /* Everything below is inside the clip, hence int. */
    int ua = (int)(u0 + tlo), ub = (int)(u0 + thi);
    int va = (int)(v0 + sv * m0), vb = (int)(v0 + sv * m1);

    run s;
    ptrdiff_t stride = c->stride;
    if (xmaj) {
        s.off = (ptrdiff_t)va * stride + ua;
        s.pmaj = 1;
        s.pmin = sv * stride;
    } else {
        s.off = (ptrdiff_t)ua * stride + va;
        s.pmaj = stride;
        s.pmin = sv;
    }
    s.r = r0;
    s.einc = 2 * adv;
    s.elim = du > 0 ? d2 : 1;
    s.n = thi - tlo + 1;
    /* Style index counts from the caller's first end. */
    if (rev) {
        s.k = (unsigned)((du - tlo) & 15);
        s.dk = 15u;
    } else {
        s.k = (unsigned)(tlo & 15);
        s.dk = 1u;
    }
    /* Long runs are split in two halves stepped together (run_loop); the
     * second starts from its own exact state. */
    run s2 = s;
    s2.n = 0;
    if (s.n >= 32) {
        int64_t n1 = (s.n + 1) / 2, tb = tlo + n1, mb, rb;
        minor_at(tb, adv, bias, d2, &mb, &rb);
        int ubi = (int)(u0 + tb), vbi = (int)(v0 + sv * mb);
        s2.off = xmaj ? (ptrdiff_t)vbi * stride + ubi : (ptrdiff_t)ubi * stride + vbi;
        s2.r = rb;
        s2.n = s.n - n1;
        s2.k = rev ? (unsigned)((du - tb) & 15) : (unsigned)(tb & 15);
        s.n = n1;
    }
    run_dispatch(bgi__row(c, 0), s, s2, color, style, op, pb);

    bgi_rect bb;
    if (xmaj) {
        bb.x0 = ua; bb.x1 = ub;
        bb.y0 = va < vb ? va : vb; bb.y1 = va < vb ? vb : va;
    } else {
        bb.y0 = ua; bb.y1 = ub;
        bb.x0 = va < vb ? va : vb; bb.x1 = va < vb ? vb : va;
    }
    return bb;
}

/* A pen line: one or three thin lines. The three of a thick line are the
 * thin line shifted by -1, 0, +1 along the minor axis; they share the major
 * range and m(t), so they never overlap and XOR needs no de-duplication. */
static bgi_rect pen_line(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                         const bgi_pen *pen, int op, pixbuf *pb)
{
    x0 = bgi__clampc(x0); y0 = bgi__clampc(y0);
    x1 = bgi__clampc(x1); y1 = bgi__clampc(y1);
    if (pen->thickness != 3)
        return thin_line(c, clip, x0, y0, x1, y1, pen->color, pen->style, op, pb);
    bool xmaj = bgi__abs64(x1 - x0) >= bgi__abs64(y1 - y0);
    bgi_rect bb = bgi_rect_empty();
    for (int o = -1; o <= 1; o++) {
        bgi_rect r = xmaj ? thin_line(c, clip, x0, y0 + o, x1, y1 + o, pen->color, pen->style, op, pb)
                          : thin_line(c, clip, x0 + o, y0, x1 + o, y1, pen->color, pen->style, op, pb);
        if (!bgi_rect_is_empty(r))
            bgi__bbox_add(&bb, r.x0, r.y0, r.x1, r.y1);
    }
    return bb;
}

void BGI_RFN(bgi_raster_line)(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                     const bgi_pen *pen)
{
    clip = bgi__safe_clip(c, clip);
    if (bgi_rect_is_empty(clip))
        return;
    bgi__damage(c, pen_line(c, clip, x0, y0, x1, y1, pen, pen->op, NULL));
}

static int cmp_off(const void *a, const void *b)
{
    ptrdiff_t x = *(const ptrdiff_t *)a, y = *(const ptrdiff_t *)b;
    return (x > y) - (x < y);
}

void BGI_RFN(bgi_raster_polyline)(bgi_canvas *c, bgi_rect clip, const int64_t *xy, int n, const bgi_pen *pen)
{
    clip = bgi__safe_clip(c, clip);
    if (n <= 0 || bgi_rect_is_empty(clip))
        return;
    if (n == 1) {
        BGI_RFN(bgi_raster_line)(c, clip, xy[0], xy[1], xy[0], xy[1], pen);
        return;
    }
    bgi_rect bb = bgi_rect_empty();
    /* Only XOR cares about pixels hit twice (shared vertices, crossings,
     * overlapping thick joints): collect cell offsets, sort, XOR each once.
     * Costs O(p log p) in the visible pixels p; idempotent ops draw directly. */
    bool dedup = pen->op == BGI_OP_XOR && n > 2;
    pixbuf pb = { NULL, 0, 0, false };
    for (int i = 0; i + 1 < n; i++) {
        bgi_rect r = pen_line(c, clip, xy[2 * i], xy[2 * i + 1], xy[2 * i + 2], xy[2 * i + 3], pen,
                              dedup ? OP_COLLECT : pen->op, &pb);
        if (!bgi_rect_is_empty(r))
            bgi__bbox_add(&bb, r.x0, r.y0, r.x1, r.y1);
    }
    if (dedup) {
        if (pb.failed) {
            /* Out of memory: XOR directly, accepting doubled pixels rather than drawing nothing. */
            for (int i = 0; i + 1 < n; i++)
                pen_line(c, clip, xy[2 * i], xy[2 * i + 1], xy[2 * i + 2], xy[2 * i + 3], pen, BGI_OP_XOR, NULL);
        } else if (pb.n > 0) {
            qsort(pb.v, pb.n, sizeof *pb.v, cmp_off);
            for (size_t i = 0; i < pb.n; i++)
                if (i == 0 || pb.v[i] != pb.v[i - 1])
                    bgi__put(bgi__row(c, 0) + pb.v[i], pen->color, BGI_OP_XOR);
        }
        free(pb.v);
    }
    bgi__damage(c, bb);
}
