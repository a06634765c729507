/* test_ellipse.c - circles, ellipses, arcs, thick rings, filled ellipses and
 * sectors: fixed scenes, distance bounds, symmetry, connectivity, XOR, clipping. */
#include <math.h>

#include "common.h"
#include "raster/ell.h"

static bgi_pen pen_of(bgi_cell color, int thick, int op)
{
    bgi_pen p = { color, 0xFFFF, thick, op };
    return p;
}

static double get_root(double r0, double z0, double z1, double g)
{
    double n0 = r0 * z0, s0 = z1 - 1, s1 = (g < 0 ? 0 : hypot(n0, z1) - 1), s = 0;
    for (int i = 0; i < 200; i++) {
        s = (s0 + s1) / 2;
        if (s == s0 || s == s1) break;
        double q0 = n0 / (s + r0), q1 = z1 / (s + 1);
        g = q0 * q0 + q1 * q1 - 1;
        if (g > 0) s0 = s; else if (g < 0) s1 = s; else break;
    }
    return s;
}
/* Eberly's distance from a point to an ellipse, e0 >= e1 > 0, y >= 0 */
static double dist_pe(double e0, double e1, double y0, double y1)
{
    if (y1 > 0) {
        if (y0 > 0) {
            double z0 = y0 / e0, z1 = y1 / e1, g = z0 * z0 + z1 * z1 - 1;
            if (g == 0) return 0;
            double r0 = (e0 / e1) * (e0 / e1), sb = get_root(r0, z0, z1, g);
            double x0 = r0 * y0 / (sb + r0), x1 = y1 / (sb + 1);
            return hypot(x0 - y0, x1 - y1);
        }
        return fabs(y1 - e1);
    }
    double n0 = e0 * y0, d0 = e0 * e0 - e1 * e1;
    if (n0 < d0) {
        double xd = n0 / d0, x0 = e0 * xd, x1 = e1 * sqrt(1 - xd * xd);
        return hypot(x0 - y0, x1);
    }
    return fabs(y0 - e0);
}
static double dist_ell(double a, double b, double x, double y)
{
    x = fabs(x); y = fabs(y);
    return a >= b ? dist_pe(a, b, x, y) : dist_pe(b, a, y, x);
}

/* Incremental tables equal the exact per-row formula. */
static void test_tables(void)
{
    static int32_t tab[BGI_ELL_TAB_MAX + 3];
    for (int a = 0; a <= 70; a++)
        for (int b = 0; b <= 70; b++) {
            bgi__ell_table(a, b, tab);
            for (int y = 0; y <= b + 1; y++)
                CHECK(tab[y] == bgi__ell_w_exact(a, b, y), "W(%d,%d,%d)", a, b, y);
        }
    for (int i = 0; i < 60; i++) {
        int64_t a = t_range(0, BGI_ELL_TAB_MAX), b = t_range(0, BGI_ELL_TAB_MAX);
        bgi__ell_table(a, b, tab);
        int bad = 0;
        for (int64_t y = 0; y <= b + 1; y++)
            bad += tab[y] != bgi__ell_w_exact(a, b, y);
        CHECK(bad == 0, "table %lld %lld: %d rows differ", (long long)a, (long long)b, bad);
    }
}

/* Pixels set on the canvas, as offsets from (cx, cy), y down. */
typedef struct pts {
    int n;
    int x[20000], y[20000];
} pts;
static pts P;

static void collect(const bgi_canvas *c, int cx, int cy, pts *p)
{
    p->n = 0;
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++)
            if (t_get(c, x, y) && p->n < 20000) {
                p->x[p->n] = x - cx;
                p->y[p->n] = y - cy;
                p->n++;
            }
}

/* 8-connected: a flood over the set from its first pixel reaches all of it. */
static int connected8(const bgi_canvas *c)
{
    static uint8_t seen[1024 * 1024];
    static int stack[1024 * 1024];
    int w = c->w, h = c->h, sp = 0, total = 0, reached = 0;
    memset(seen, 0, (size_t)w * h);
    for (int i = 0; i < w * h; i++)
        if (t_get(c, i % w, i / w)) {
            total++;
            if (!sp && !reached) {
                stack[sp++] = i;
                seen[i] = 1;
                reached = 1;
            }
        }
    while (sp) {
        int i = stack[--sp], x = i % w, y = i / w;
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++) {
                int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h)
                    continue;
                int j = ny * w + nx;
                if (!seen[j] && t_get(c, nx, ny)) {
                    seen[j] = 1;
                    reached++;
                    stack[sp++] = j;
                }
            }
    }
    return reached == total;
}

/* Outlines: within half a pixel of the ideal curve (Euclidean, measured with
 * Eberly's point-ellipse distance; for circles exactly |d - r| <= 1/2 in
 * integers), 4-fold / 8-fold symmetric, 8-connected, each pixel written once. */
static void test_outline_props(void)
{
    bgi_pen pen = pen_of(1, 1, BGI_OP_XOR), cp = pen_of(1, 1, BGI_OP_COPY);
    double worst = 0;
    for (int it = 0; it < 700; it++) {
        int64_t a, b;
        if (it <= 250) { /* every circle radius 0..250 */
            a = b = it;
        } else {
            a = t_range(0, it < 550 ? 40 : 255);
            b = t_range(0, it < 550 ? 40 : 255);
        }
        /* a canvas just big enough, centre (CX, CY) */
        int CX = (int)a + 2, CY = (int)b + 2;
        bgi_canvas c = t_canvas(2 * CX + 1, 2 * CY + 1);
        /* XOR on zero: a pixel written twice would vanish */
        bgi_raster_ellipse_arc(&c, t_full(&c), CX, CY, a, b, 0, 360, &pen);
        collect(&c, CX, CY, &P);
        int bad = 0, asym = 0;
        for (int i = 0; i < P.n; i++) {
            int x = P.x[i], y = P.y[i];
            if (a == b && a > 0) {
                int64_t d2 = 4LL * ((int64_t)x * x + (int64_t)y * y);
                bad += d2 < (2 * a - 1) * (2 * a - 1) || d2 > (2 * a + 1) * (2 * a + 1);
                asym += !t_get(&c, CX + y, CY + x);
            } else if (a > 0 && b > 0) {
                double d = dist_ell((double)a, (double)b, x, y);
                if (d > worst)
                    worst = d;
                bad += d > 0.5;
            } else { /* degenerate: the centre or a segment */
                bad += (a == 0 && x != 0) || (b == 0 && y != 0) || abs(x) > a || abs(y) > b;
            }
            asym += !t_get(&c, CX - x, CY + y) || !t_get(&c, CX + x, CY - y);
        }
        if (a == 0 || b == 0)
            CHECK(P.n == 2 * (a + b) + 1, "%lldx%lld: segment has %d pixels", (long long)a, (long long)b, P.n);
        CHECK(bad == 0, "%lldx%lld: %d pixels off the curve", (long long)a, (long long)b, bad);
        CHECK(asym == 0, "%lldx%lld: %d asymmetric pixels", (long long)a, (long long)b, asym);
        CHECK(connected8(&c), "%lldx%lld: not 8-connected", (long long)a, (long long)b);
        /* the XOR drawing equals the COPY drawing: nothing hit twice */
        uint32_t hx = t_hash(&c);
        t_clear(&c, 0);
        bgi_raster_ellipse_arc(&c, t_full(&c), CX, CY, a, b, 0, 360, &cp);
        CHECK(t_hash(&c) == hx, "%lldx%lld: XOR differs from COPY", (long long)a, (long long)b);
        CHECK(t_damage_ok(&c, 0, t_full(&c)), "%lldx%lld: damage", (long long)a, (long long)b);
        CHECK(t_get(&c, CX + (int)a, CY) && t_get(&c, CX - (int)a, CY) && t_get(&c, CX, CY + (int)b) &&
                  t_get(&c, CX, CY - (int)b),
              "%lldx%lld: axis ends", (long long)a, (long long)b);
        bgi_canvas_free(&c);
    }
    printf("worst ellipse pixel distance %.6f\n", worst);
}

/* Parametric angle of an offset (x right, yup up) in degrees [0, 360), or -1 when
 * too close to s or e (within 1e-6 degree) to judge independently. */
static int ref_in_range(int64_t a, int64_t b, int x, int yup, int s, int e)
{
    if (x == 0 && yup == 0)
        return 1;
    if (e - s >= 360)
        return 1;
    s = ((s % 360) + 360) % 360;
    e = ((e % 360) + 360) % 360;
    if (e < s)
        e += 360;
    double sx = (a > 0 && b > 0) ? (double)b : 1, sy = (a > 0 && b > 0) ? (double)a : 1;
    long double th = atan2l((long double)yup * sy, (long double)x * sx) * 180.0L / 3.14159265358979323846264L;
    long double d = fmodl(th - s + 720.0L, 360.0L);
    long double span = e - s;
    if (fabsl(d) < 1e-6L || fabsl(d - span) < 1e-6L || fabsl(d - 360.0L) < 1e-6L)
        return -1;
    return d <= span;
}

/* Filled ellipses paint exactly the outline and what it encloses; every
 * centre inside the ideal ellipse is painted, nothing beyond E(a+1/2, b+1/2). */
static void test_fill_props(void)
{
    bgi_pen cp = pen_of(1, 1, BGI_OP_COPY);
    for (int it = 0; it < 400; it++) {
        int64_t a = t_range(0, it < 300 ? 30 : 200), b = t_range(0, it < 300 ? 30 : 200);
        if (it % 5 == 0)
            b = a;
        int CX = (int)a + 2, CY = (int)b + 2, w = 2 * CX + 1, h = 2 * CY + 1;
        bgi_canvas o = t_canvas(w, h), f = t_canvas(w, h);
        bgi_raster_ellipse_arc(&o, t_full(&o), CX, CY, a, b, 0, 360, &cp);
        uint8_t user[8];
        for (int i = 0; i < 8; i++)
            user[i] = (uint8_t)t_rand();
        bgi_paint p = { 3, 5, it % 2 ? user : NULL };
        bgi_raster_fill_ellipse(&f, t_full(&f), CX, CY, a, b, &p);
        int bad = 0, badpat = 0, badin = 0;
        for (int y = 0; y < h; y++) {
            int lo = w, hi = -1;
            for (int x = 0; x < w; x++)
                if (t_get(&o, x, y)) {
                    if (x < lo) lo = x;
                    if (x > hi) hi = x;
                }
            for (int x = 0; x < w; x++) {
                int filled = t_get(&f, x, y) != 0;
                bad += filled != (x >= lo && x <= hi);
                if (filled && p.pattern)
                    badpat += t_get(&f, x, y) != (((p.pattern[y & 7] >> (7 - (x & 7))) & 1) ? 3u : 5u);
                int64_t X = x - CX, Y = y - CY;
                if (X * X * b * b + Y * Y * a * a < a * a * b * b)
                    badin += !filled;
                if (filled)
                    badin += X * X * (2 * b + 1) * (2 * b + 1) + Y * Y * (2 * a + 1) * (2 * a + 1) >
                             (2 * a + 1) * (2 * a + 1) * (2 * b + 1) * (2 * b + 1);
            }
        }
        CHECK(bad == 0, "fill %lldx%lld: %d pixels differ from the outline's span", (long long)a, (long long)b, bad);
        CHECK(badpat == 0, "fill %lldx%lld: pattern", (long long)a, (long long)b);
        CHECK(badin == 0, "fill %lldx%lld: %d pixels fail the inside bounds", (long long)a, (long long)b, badin);
        CHECK(t_damage_ok(&f, 0, t_full(&f)), "fill damage");
        bgi_canvas_free(&o);
        bgi_canvas_free(&f);
    }
}

/* 4-components of the unset pixels (the ring's complement). */
static int holes(const bgi_canvas *c)
{
    static uint8_t seen[700 * 700];
    static int stack[700 * 700];
    int w = c->w, h = c->h, comps = 0;
    memset(seen, 0, (size_t)w * h);
    for (int i = 0; i < w * h; i++) {
        if (seen[i] || t_get(c, i % w, i / w))
            continue;
        comps++;
        int sp = 0;
        stack[sp++] = i;
        seen[i] = 1;
        while (sp) {
            int j = stack[--sp], x = j % w, y = j / w;
            const int d[4][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
            for (int k = 0; k < 4; k++) {
                int nx = x + d[k][0], ny = y + d[k][1];
                if (nx < 0 || ny < 0 || nx >= w || ny >= h)
                    continue;
                int q = ny * w + nx;
                if (!seen[q] && !t_get(c, nx, ny)) {
                    seen[q] = 1;
                    stack[sp++] = q;
                }
            }
        }
    }
    return comps;
}

/* Thick curves: a solid ring covering the outlines of radii r-1, r, r+1,
 * without holes (its complement is exactly inside + outside), written once. */
static void test_thick_ring(void)
{
    bgi_pen x3 = pen_of(1, 3, BGI_OP_XOR), c3 = pen_of(1, 3, BGI_OP_COPY), c1 = pen_of(1, 1, BGI_OP_COPY);
    for (int it = 0; it < 300; it++) {
        int64_t a = t_range(0, it < 200 ? 30 : 250), b = t_range(0, it < 200 ? 30 : 250);
        if (it % 3 == 0)
            b = a;
        int CX = (int)a + 4, CY = (int)b + 4, w = 2 * CX + 1, h = 2 * CY + 1;
        bgi_canvas r = t_canvas(w, h), t = t_canvas(w, h);
        bgi_raster_ellipse_arc(&r, t_full(&r), CX, CY, a, b, 0, 360, &x3);
        uint32_t hx = t_hash(&r);
        t_clear(&r, 0);
        bgi_raster_ellipse_arc(&r, t_full(&r), CX, CY, a, b, 0, 360, &c3);
        CHECK(t_hash(&r) == hx, "thick %lldx%lld: XOR differs from COPY", (long long)a, (long long)b);
        int missing = 0;
        for (int d = -1; d <= 1; d++) {
            if (a + d < 0 || b + d < 0)
                continue;
            t_clear(&t, 0);
            bgi_raster_ellipse_arc(&t, t_full(&t), CX, CY, a + d, b + d, 0, 360, &c1);
            for (int i = 0; i < w * h; i++)
                missing += t_get(&t, i % w, i / w) && !t_get(&r, i % w, i / w);
        }
        CHECK(missing == 0, "thick %lldx%lld: %d outline pixels missing", (long long)a, (long long)b, missing);
        if (a >= 2 && b >= 2)
            CHECK(holes(&r) == 2, "thick %lldx%lld: %d complement components", (long long)a, (long long)b, holes(&r));
        CHECK(connected8(&r), "thick %lldx%lld: not connected", (long long)a, (long long)b);
        bgi_canvas_free(&r);
        bgi_canvas_free(&t);
    }
}

/* Arcs are the full outline restricted to the angle range; sectors the
 * filled ellipse restricted to it; arc ends are next to the drawn arc. */
static void test_arcs(void)
{
    for (int it = 0; it < 600; it++) {
        int64_t a = t_range(0, 60), b = t_range(0, 60);
        if (it % 3 == 0)
            b = a;
        int s = (int)t_range(-400, 400), e = (int)t_range(-400, 400);
        if (it % 7 == 0)
            e = s + (int)t_range(0, 3) * 90;
        if (it % 11 == 0)
            s = (int)t_range(0, 8) * 45, e = (int)t_range(0, 8) * 45;
        int thick = it % 4 == 3 ? 3 : 1;
        bgi_pen pen = pen_of(1, thick, it % 2 ? BGI_OP_XOR : BGI_OP_COPY);
        int CX = (int)a + 3, CY = (int)b + 3, w = 2 * CX + 1, h = 2 * CY + 1;
        bgi_canvas full = t_canvas(w, h), arc = t_canvas(w, h), ef = t_canvas(w, h), sec = t_canvas(w, h);
        bgi_pen fp = pen;
        fp.op = BGI_OP_COPY;
        bgi_raster_ellipse_arc(&full, t_full(&full), CX, CY, a, b, 0, 360, &fp);
        bgi_raster_ellipse_arc(&arc, t_full(&arc), CX, CY, a, b, s, e, &pen);
        bgi_paint p = { 1, 0, NULL };
        bgi_raster_fill_ellipse(&ef, t_full(&ef), CX, CY, a, b, &p);
        bgi_raster_fill_sector(&sec, t_full(&sec), CX, CY, a, b, s, e, &p);
        int bad = 0, bads = 0;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                int in = ref_in_range(a, b, x - CX, CY - y, s, e);
                int on = t_get(&arc, x, y) != 0;
                if (in >= 0)
                    bad += on != (t_get(&full, x, y) && in);
                else
                    bad += on && !t_get(&full, x, y);
                int fs = t_get(&sec, x, y) != 0;
                if (in >= 0)
                    bads += fs != (t_get(&ef, x, y) && in);
                else
                    bads += fs && !t_get(&ef, x, y);
            }
        CHECK(bad == 0, "arc %lldx%lld %d..%d th%d: %d pixels wrong", (long long)a, (long long)b, s, e, thick, bad);
        CHECK(bads == 0, "sector %lldx%lld %d..%d: %d pixels wrong", (long long)a, (long long)b, s, e, bads);
        CHECK(t_damage_ok(&arc, 0, t_full(&arc)) && t_damage_ok(&sec, 0, t_full(&sec)), "arc damage");
        /* getarccoords points touch the drawn thin arc: within one pixel for
         * circles, two for ellipses (rounding the parametric point can move
         * its angle past the end on eccentric ellipses; below 5 pixels
         * of semi-axis it can be further, not checked). Zero ranges
         * draw only pixels exactly on the ray; degenerate ellipses test
         * polar angles; neither is checked here. */
        int zero = bgi__arc_range(s, e).span == 0;
        int reach = a == b ? 1 : 2;
        if (thick == 1 && !zero && (a == b || (a >= 5 && b >= 5))) {
            int64_t xs, ys, xe, ye;
            bgi_raster_arc_ends(CX, CY, a, b, s, e, &xs, &ys, &xe, &ye);
            int64_t ex[2] = { xs, xe }, ey[2] = { ys, ye };
            for (int k = 0; k < 2; k++) {
                int near = 0;
                for (int dy = -reach; dy <= reach; dy++)
                    for (int dx = -reach; dx <= reach; dx++) {
                        int64_t qx = ex[k] + dx, qy = ey[k] + dy;
                        if (qx >= 0 && qy >= 0 && qx < w && qy < h && t_get(&arc, (int)qx, (int)qy))
                            near = 1;
                    }
                CHECK(near, "arc %lldx%lld %d..%d: end %d (%lld,%lld) not next to the arc", (long long)a,
                      (long long)b, s, e, k, (long long)ex[k], (long long)ey[k]);
            }
        }
        bgi_canvas_free(&full);
        bgi_canvas_free(&arc);
        bgi_canvas_free(&ef);
        bgi_canvas_free(&sec);
    }
    /* getarccoords values, by hand: r = 10 circle at (100, 50), 0..90 */
    int64_t xs, ys, xe, ye;
    bgi_raster_arc_ends(100, 50, 10, 10, 0, 90, &xs, &ys, &xe, &ye);
    CHECK(xs == 110 && ys == 50 && xe == 100 && ye == 40, "arc ends 0..90: %lld %lld %lld %lld", (long long)xs,
          (long long)ys, (long long)xe, (long long)ye);
    bgi_raster_arc_ends(0, 0, 20, 10, 45, 180, &xs, &ys, &xe, &ye);
    CHECK(xs == 14 && ys == -7 && xe == -20 && ye == 0, "arc ends 45..180");
    bgi_raster_arc_ends(0, 0, -20, -10, 300, -30, &xs, &ys, &xe, &ye);
    CHECK(xs == 10 && ys == 9 && xe == 17 && ye == 5, "arc ends 300..330: %lld %lld %lld %lld", (long long)xs,
          (long long)ys, (long long)xe, (long long)ye);
}

/* Clipping never moves a pixel: every primitive clipped equals the unclipped
 * drawing restricted to the clip, and writes nothing outside the clip. */
static void test_clipping(void)
{
    enum { W = 100, H = 90 };
    bgi_canvas u = t_canvas(W, H), k = t_canvas(W, H);
    for (int it = 0; it < 1500; it++) {
        int64_t a = t_range(0, 70), b = t_range(0, 70), cx = t_range(-30, W + 30), cy = t_range(-30, H + 30);
        int s = (int)t_range(0, 359), e = (int)t_range(0, 720);
        bgi_rect clip = t_rect((int)t_range(0, W - 1), (int)t_range(0, H - 1), 0, 0);
        clip.x1 = (int)t_range(clip.x0, W - 1);
        clip.y1 = (int)t_range(clip.y0, H - 1);
        t_clear(&u, 0);
        t_clear(&k, 0);
        int kind = it % 4;
        bgi_pen pen = pen_of(2, it % 8 < 4 ? 1 : 3, BGI_OP_XOR);
        bgi_paint p = { 2, 4, bgi_fill_patterns[it % 12] };
        for (int pass = 0; pass < 2; pass++) {
            bgi_canvas *c = pass ? &k : &u;
            bgi_rect r = pass ? clip : t_full(c);
            switch (kind) {
            case 0: bgi_raster_ellipse_arc(c, r, cx, cy, a, b, 0, 360, &pen); break;
            case 1: bgi_raster_ellipse_arc(c, r, cx, cy, a, b, s, e, &pen); break;
            case 2: bgi_raster_fill_ellipse(c, r, cx, cy, a, b, &p); break;
            default: bgi_raster_fill_sector(c, r, cx, cy, a, b, s, e, &p); break;
            }
        }
        int bad = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int in = x >= clip.x0 && x <= clip.x1 && y >= clip.y0 && y <= clip.y1;
                bad += t_get(&k, x, y) != (in ? t_get(&u, x, y) : 0u);
            }
        CHECK(bad == 0, "clip kind %d: %d pixels differ", kind, bad);
        CHECK(t_damage_ok(&k, 0, clip), "clip kind %d: damage", kind);
    }
    bgi_canvas_free(&u);
    bgi_canvas_free(&k);
}

/* Huge and extreme: radius 2^31-1 circles through the screen are exact and
 * cheap; absurd centres and radii write nothing outside the clip. */
static void test_huge(void)
{
    enum { W = 640, H = 480 };
    bgi_canvas c = t_canvas(W, H);
    bgi_rect clip = t_rect(5, 5, W - 6, H - 6);
    const int64_t R = INT32_MAX;
    const struct { int64_t cx, cy; } centres[] = {
        { -R + 100, 240 }, { W + R - 100, 200 }, { 320, -R + 50 }, { 320, H + R - 50 },
        { -R / 2, -R / 2 }, /* the curve misses the screen by far */
    };
    bgi_pen pens[2] = { pen_of(1, 1, BGI_OP_XOR), pen_of(1, 3, BGI_OP_XOR) };
    for (size_t i = 0; i < sizeof centres / sizeof centres[0]; i++)
        for (int pi = 0; pi < 2; pi++) {
            t_clear(&c, 0);
            bgi_raster_ellipse_arc(&c, clip, centres[i].cx, centres[i].cy, R, R, 0, 360, &pens[pi]);
            int n = 0, bad = 0;
            for (int y = 0; y < H; y++)
                for (int x = 0; x < W; x++)
                    if (t_get(&c, x, y)) {
                        n++;
                        t_i128 dx = x - centres[i].cx, dy = y - centres[i].cy, d2 = 4 * (dx * dx + dy * dy);
                        t_i128 r = R + (pi ? 1 : 0), lo = 2 * (R - (pi ? 1 : 0)) - 1;
                        bad += d2 < lo * lo || d2 > (2 * r + 1) * (2 * r + 1);
                    }
            CHECK(bad == 0, "huge circle %zu: %d pixels off", i, bad);
            CHECK(i == 4 ? n == 0 : n >= H - 10, "huge circle %zu: %d pixels", i, n);
            CHECK(t_damage_ok(&c, 0, clip), "huge circle %zu: clip", i);
            if (i < 4 && pi == 0)
                CHECK(connected8(&c), "huge circle %zu: not connected", i);
        }
    /* huge fill: row extents exact too */
    t_clear(&c, 0);
    bgi_paint p = { 1, 0, NULL };
    bgi_raster_fill_ellipse(&c, clip, -R + 100, 240, R, R, &p);
    int bad = 0;
    for (int y = clip.y0; y <= clip.y1; y++)
        for (int x = clip.x0; x <= clip.x1; x++) {
            t_i128 dx = x - (-R + 100), dy = y - 240;
            t_i128 d2 = dx * dx + dy * dy;
            if (d2 < (t_i128)R * R)
                bad += !t_get(&c, x, y);
            if (4 * d2 > (t_i128)(2 * R + 1) * (2 * R + 1))
                bad += t_get(&c, x, y) != 0;
        }
    CHECK(bad == 0, "huge fill: %d pixels wrong", bad);
    const int64_t v[] = { INT64_MIN, INT64_MAX, INT32_MIN, INT32_MAX, 0, 300, -5 };
    int nv = (int)(sizeof v / sizeof v[0]);
    t_clear(&c, 0);
    for (int i = 0; i < nv; i++)
        for (int j = 0; j < nv; j++)
            for (int r = 0; r < nv; r++) {
                bgi_raster_ellipse_arc(&c, clip, v[i], v[j], v[r], v[(r + 1) % nv], 10, 350, &pens[r % 2]);
                bgi_raster_fill_ellipse(&c, clip, v[i], v[j], v[r], v[(r + 3) % nv], &p);
                bgi_raster_fill_sector(&c, clip, v[i], v[j], v[r], v[r], -100, 100, &p);
                int64_t xs, ys, xe, ye;
                bgi_raster_arc_ends(v[i], v[j], v[r], v[r], 0, 45, &xs, &ys, &xe, &ye);
            }
    CHECK(t_damage_ok(&c, 0, clip), "extreme ellipses wrote outside the clip");
    bgi_canvas_free(&c);
}

/* For circles the outline is the classic midpoint circle (the lab manual's
 * experiment 6): decision variable d = 1 - r, eight-way symmetric plotting. */
static void test_midpoint_circle(void)
{
    bgi_pen cp = pen_of(1, 1, BGI_OP_COPY);
    for (int r = 0; r <= 120; r++) {
        int C = r + 2, w = 2 * C + 1;
        bgi_canvas ours = t_canvas(w, w), mid = t_canvas(w, w);
        bgi_raster_ellipse_arc(&ours, t_full(&ours), C, C, r, r, 0, 360, &cp);
        int x = 0, y = r, d = 1 - r;
        while (x <= y) {
            const int oct[8][2] = { { x, y }, { y, x }, { -x, y }, { -y, x }, { x, -y }, { y, -x }, { -x, -y }, { -y, -x } };
            for (int k = 0; k < 8; k++)
                bgi_canvas_store(&mid, C + oct[k][0], C + oct[k][1], 1);
            if (d < 0) {
                d += 2 * x + 3;
            } else {
                d += 2 * (x - y) + 5;
                y--;
            }
            x++;
        }
        CHECK(t_hash(&ours) == t_hash(&mid), "r %d: differs from the midpoint circle", r);
        /* and drawn clipped (the row path) it is the same too */
        t_clear(&ours, 0);
        bgi_raster_ellipse_arc(&ours, t_rect(0, 0, w - 1, w - 2), C, C, r, r, 0, 360, &cp);
        for (int x2 = 0; x2 < w; x2++)
            bgi_canvas_store(&ours, x2, w - 1, t_get(&mid, x2, w - 1));
        CHECK(t_hash(&ours) == t_hash(&mid), "r %d: clipped differs from the midpoint circle", r);
        bgi_canvas_free(&ours);
        bgi_canvas_free(&mid);
    }
    /* every r up to the table limit, cheaply: the midpoint quadrant's rows
     * are exactly G's boundary runs [min(W(y), W(y+1)+1), W(y)] */
    static int32_t tab[BGI_ELL_TAB_MAX + 3], lo[BGI_ELL_TAB_MAX + 2], hi[BGI_ELL_TAB_MAX + 2], cnt[BGI_ELL_TAB_MAX + 2];
    int bad = 0;
    for (int r = 1; r <= BGI_ELL_TAB_MAX; r++) {
        for (int y = 0; y <= r; y++) {
            lo[y] = 1 << 30;
            hi[y] = -1;
            cnt[y] = 0;
        }
        int x = r, y = 0, d = 1 - r;
        while (y <= x) { /* quadrant points (x,y) and (y,x), distinct ones */
            int px2[2][2] = { { x, y }, { y, x } };
            for (int k = 0; k < (x == y ? 1 : 2); k++) {
                int qx = px2[k][0], qy = px2[k][1];
                if (qx < lo[qy]) lo[qy] = qx;
                if (qx > hi[qy]) hi[qy] = qx;
                cnt[qy]++;
            }
            y++;
            if (d < 0) {
                d += 2 * y + 1;
            } else {
                x--;
                d += 2 * (y - x) + 1;
            }
        }
        bgi__ell_table(r, r, tab);
        for (int q = 0; q <= r; q++) {
            int h = tab[q], l = tab[q + 1] + 1 < h ? tab[q + 1] + 1 : h;
            bad += hi[q] != h || lo[q] != l || cnt[q] != h - l + 1;
        }
    }
    CHECK(bad == 0, "midpoint quadrants differ from G in %d rows", bad);
}

/* XOR drawn twice restores the canvas: circles, ellipses, arcs, thick, clipped. */
static void test_xor_restore(void)
{
    enum { W = 120, H = 100 };
    bgi_canvas c = t_canvas(W, H);
    for (int it = 0; it < 800; it++) {
        for (int i = 0; i < W * H; i++)
            bgi_canvas_store(&c, i % W, i / W, (bgi_cell)(t_rand() & 15));
        uint32_t before = t_hash(&c);
        int64_t a = t_range(0, 80), b = it % 2 ? a : t_range(0, 80), cx = t_range(-20, W + 20), cy = t_range(-20, H + 20);
        int s = (int)t_range(-360, 360), e = it % 3 ? (int)t_range(-360, 720) : s + 360;
        bgi_pen pen = pen_of((bgi_cell)t_range(1, 15), it % 4 < 2 ? 1 : 3, BGI_OP_XOR);
        bgi_rect clip = t_rect((int)t_range(0, 40), (int)t_range(0, 40), (int)t_range(50, W - 1), (int)t_range(50, H - 1));
        bgi_raster_ellipse_arc(&c, clip, cx, cy, a, b, s, e, &pen);
        bgi_raster_ellipse_arc(&c, clip, cx, cy, a, b, s, e, &pen);
        CHECK(t_hash(&c) == before, "XOR twice: %lldx%lld %d..%d thick %d", (long long)a, (long long)b, s, e, pen.thickness);
    }
    bgi_canvas_free(&c);
}

static void test_scene(void)
{
    bgi_canvas c = t_canvas(64, 48);
    bgi_rect all = t_full(&c);
    bgi_pen p1 = pen_of(15, 1, BGI_OP_COPY), p3 = pen_of(12, 3, BGI_OP_COPY);
    bgi_paint solid = { 1, 0, NULL }, hatch = { 2, 0, bgi_fill_patterns[7] };
    bgi_raster_fill_ellipse(&c, all, 12, 12, 9, 6, &hatch);
    bgi_raster_ellipse_arc(&c, all, 12, 12, 9, 6, 0, 360, &p1);
    bgi_raster_ellipse_arc(&c, all, 40, 12, 8, 8, 0, 360, &p3);
    bgi_raster_fill_sector(&c, all, 14, 34, 10, 10, 30, 300, &solid);
    bgi_raster_ellipse_arc(&c, all, 14, 34, 10, 10, 30, 300, &p1);
    bgi_raster_ellipse_arc(&c, all, 44, 36, 14, 7, 0, 90, &p1);
    bgi_raster_ellipse_arc(&c, all, 44, 36, 3, 3, 180, 90, &p1);
    for (int r = 0; r < 4; r++)
        bgi_raster_ellipse_arc(&c, all, 56 + (r % 2) * 4 - 2, 3 + r * 5, r, r, 0, 360, &p1);
    t_dump(&c, "ellipse_scene", 10);
    uint32_t h = t_hash(&c);
    printf("ellipse scene hash %08x\n", h);
    CHECK(h == 0xb79f1218u, "scene hash %08x", h);
    bgi_canvas_free(&c);
}

int main(void)
{
    test_scene();
    test_tables();
    test_midpoint_circle();
    test_outline_props();
    test_fill_props();
    test_thick_ring();
    test_arcs();
    test_clipping();
    test_huge();
    test_xor_restore();
    return t_finish("raster_ellipse");
}
