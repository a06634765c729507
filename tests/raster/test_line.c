/* test_line.c - Bresenham lines: fixed scenes, geometric properties, exact
 * clipping, styles, thickness, XOR and polylines. */
#include "common.h"

static bgi_pen pen_of(bgi_cell color, uint16_t style, int thick, int op)
{
    bgi_pen p = { color, style, thick, op };
    return p;
}

static int64_t fdiv(t_i128 n, t_i128 d) /* d > 0 */
{
    t_i128 q = n / d;
    if (n % d != 0 && n < 0)
        q--;
    return (int64_t)q;
}

/* The definition, written independently of the implementation: orient the
 * line so the major coordinate u grows; the minor one is floor(ideal + 1/2).
 * Returns the minor coordinate at major coordinate u (u within the line). */
static int64_t ref_minor(int64_t u0, int64_t v0, int64_t u1, int64_t v1, int64_t u)
{
    if (u1 < u0) {
        int64_t t = u0; u0 = u1; u1 = t;
        t = v0; v0 = v1; v1 = t;
    }
    int64_t du = u1 - u0, dv = v1 - v0;
    if (du == 0)
        return v0;
    return v0 + fdiv((t_i128)2 * (u - u0) * dv + du, (t_i128)2 * du);
}

/* Marks in `want` (w*h) the reference pixels of a thin line inside clip. */
static void ref_line(int64_t x0, int64_t y0, int64_t x1, int64_t y1, bgi_rect clip, int w, uint8_t *want)
{
    int64_t adx = x1 > x0 ? x1 - x0 : x0 - x1, ady = y1 > y0 ? y1 - y0 : y0 - y1;
    if (adx >= ady) {
        int64_t lo = x0 < x1 ? x0 : x1, hi = x0 < x1 ? x1 : x0;
        for (int64_t x = clip.x0; x <= clip.x1; x++) {
            if (x < lo || x > hi)
                continue;
            int64_t y = ref_minor(x0, y0, x1, y1, x);
            if (y >= clip.y0 && y <= clip.y1)
                want[y * w + x] = 1;
        }
    } else {
        int64_t lo = y0 < y1 ? y0 : y1, hi = y0 < y1 ? y1 : y0;
        for (int64_t y = clip.y0; y <= clip.y1; y++) {
            if (y < lo || y > hi)
                continue;
            int64_t x = ref_minor(y0, x0, y1, x1, y);
            if (x >= clip.x0 && x <= clip.x1)
                want[y * w + x] = 1;
        }
    }
}

/* Hand-checked pixel lists. (0,0)-(5,2): ideal y = 0.4x -> 0 0 1 1 2 2.
 * (0,0)-(2,1) and (0,1)-(2,0) have a tie at x = 1 (y = 0.5): it goes to y = 1. */
static void test_fixed(void)
{
    static const struct {
        int x0, y0, x1, y1, n;
        int px[8][2];
    } cases[] = {
        { 0, 0, 5, 2, 6, { { 0, 0 }, { 1, 0 }, { 2, 1 }, { 3, 1 }, { 4, 2 }, { 5, 2 } } },
        { 5, 2, 0, 0, 6, { { 0, 0 }, { 1, 0 }, { 2, 1 }, { 3, 1 }, { 4, 2 }, { 5, 2 } } },
        { 0, 0, 2, 1, 3, { { 0, 0 }, { 1, 1 }, { 2, 1 } } },
        { 0, 1, 2, 0, 3, { { 0, 1 }, { 1, 1 }, { 2, 0 } } },
        { 2, 0, 0, 1, 3, { { 0, 1 }, { 1, 1 }, { 2, 0 } } },
        { 1, 0, 0, 2, 3, { { 1, 0 }, { 1, 1 }, { 0, 2 } } },
        { 3, 3, 3, 3, 1, { { 3, 3 } } },
        { 0, 6, 6, 0, 7, { { 0, 6 }, { 1, 5 }, { 2, 4 }, { 3, 3 }, { 4, 2 }, { 5, 1 }, { 6, 0 } } },
    };
    bgi_canvas c = t_canvas(8, 8);
    bgi_pen pen = pen_of(1, 0xFFFF, 1, BGI_OP_COPY);
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        t_clear(&c, 0);
        bgi_raster_line(&c, t_full(&c), cases[i].x0, cases[i].y0, cases[i].x1, cases[i].y1, &pen);
        int count = 0;
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++)
                count += t_get(&c, x, y) != 0;
        CHECK(count == cases[i].n, "case %zu: %d pixels, want %d", i, count, cases[i].n);
        for (int k = 0; k < cases[i].n; k++)
            CHECK(t_get(&c, cases[i].px[k][0], cases[i].px[k][1]) == 1, "case %zu pixel %d", i, k);
    }
    bgi_canvas_free(&c);
}

/* A styled, thick and clipped scene; its checksum was verified by eye in the
 * dumped PPM (BGI_TEST_DUMP=dir). */
static void test_scene(void)
{
    bgi_canvas c = t_canvas(40, 30);
    bgi_pen p1 = pen_of(15, 0xFFFF, 1, BGI_OP_COPY);
    bgi_pen dash = pen_of(14, 0xF8F8, 1, BGI_OP_COPY);
    bgi_pen thick = pen_of(12, 0xFFFF, 3, BGI_OP_COPY);
    bgi_pen dotthick = pen_of(10, 0xCCCC, 3, BGI_OP_COPY);
    bgi_raster_line(&c, t_full(&c), 1, 1, 38, 10, &p1);
    bgi_raster_line(&c, t_full(&c), 1, 3, 38, 3, &dash);
    bgi_raster_line(&c, t_full(&c), 3, 5, 9, 28, &thick);
    bgi_raster_line(&c, t_full(&c), 12, 26, 37, 14, &thick);
    bgi_raster_line(&c, t_rect(20, 0, 30, 29), 15, 27, 35, 20, &p1);
    bgi_raster_line(&c, t_full(&c), 20, 6, 24, 25, &dotthick);
    t_dump(&c, "line_scene", 12);
    uint32_t h = t_hash(&c);
    printf("line scene hash %08x\n", h);
    CHECK(h == 0x0acde4d7u, "scene hash %08x", h);
    bgi_canvas_free(&c);
}

static int neighbours8(int x0, int y0, int x1, int y1)
{
    int dx = x0 - x1, dy = y0 - y1;
    return dx >= -1 && dx <= 1 && dy >= -1 && dy <= 1;
}

/* Random unclipped lines: count, ends, closeness, 8-connectedness, symmetry. */
static void test_properties(void)
{
    enum { W = 160, H = 120 };
    bgi_canvas c = t_canvas(W, H);
    bgi_pen pen = pen_of(1, 0xFFFF, 1, BGI_OP_COPY);
    static int px[W * H][2];
    for (int iter = 0; iter < 3000; iter++) {
        int x0 = (int)t_range(0, W - 1), y0 = (int)t_range(0, H - 1);
        int x1 = (int)t_range(0, W - 1), y1 = (int)t_range(0, H - 1);
        if (iter % 4 == 0) { /* short lines exercise the ties */
            x1 = x0 + (int)t_range(-6, 6);
            y1 = y0 + (int)t_range(-6, 6);
            if (x1 < 0 || x1 >= W || y1 < 0 || y1 >= H)
                continue;
        }
        t_clear(&c, 0);
        bgi_raster_line(&c, t_full(&c), x0, y0, x1, y1, &pen);
        int dx = x1 - x0, dy = y1 - y0, adx = abs(dx), ady = abs(dy);
        int major = adx >= ady ? adx : ady;
        int n = 0;
        /* collect in major-axis order */
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                if (t_get(&c, x, y)) {
                    if (n < W * H) {
                        px[n][0] = x;
                        px[n][1] = y;
                    }
                    n++;
                    /* within half a pixel along the minor axis */
                    if (adx >= ady) {
                        long long e = 2LL * adx * (y - y0) - 2LL * (x - x0) * dy * (dx < 0 ? -1 : 1);
                        CHECK(adx == 0 || llabs(e) <= adx, "iter %d: pixel %d,%d off the line", iter, x, y);
                        CHECK((x - x0) * (x - x1) <= 0, "iter %d: x outside", iter);
                    } else {
                        long long e = 2LL * ady * (x - x0) - 2LL * (y - y0) * dx * (dy < 0 ? -1 : 1);
                        CHECK(llabs(e) <= ady, "iter %d: pixel %d,%d off the line", iter, x, y);
                        CHECK((y - y0) * (y - y1) <= 0, "iter %d: y outside", iter);
                    }
                }
        CHECK(n == major + 1, "iter %d: %d pixels for (%d,%d)-(%d,%d)", iter, n, x0, y0, x1, y1);
        CHECK(t_get(&c, x0, y0) && t_get(&c, x1, y1), "iter %d: ends", iter);
        /* one pixel per major coordinate and 8-connected: sort by major coordinate */
        int mi = adx >= ady ? 0 : 1;
        for (int i = 1; i < n && i < W * H; i++)
            for (int j = i; j > 0 && px[j][mi] < px[j - 1][mi]; j--) {
                int t0 = px[j][0], t1 = px[j][1];
                px[j][0] = px[j - 1][0]; px[j][1] = px[j - 1][1];
                px[j - 1][0] = t0; px[j - 1][1] = t1;
            }
        for (int i = 1; i < n && i < W * H; i++) {
            CHECK(px[i][mi] == px[i - 1][mi] + 1, "iter %d: major gap", iter);
            CHECK(neighbours8(px[i][0], px[i][1], px[i - 1][0], px[i - 1][1]), "iter %d: not 8-connected", iter);
        }
        /* symmetric: the reverse line has the same pixels */
        uint32_t h1 = t_hash(&c);
        t_clear(&c, 0);
        bgi_raster_line(&c, t_full(&c), x1, y1, x0, y0, &pen);
        CHECK(t_hash(&c) == h1, "iter %d: reversed line differs", iter);
    }
    bgi_canvas_free(&c);
}

static int64_t far_coord(int kind, int64_t lo, int64_t hi)
{
    switch (kind) {
    case 0: return t_range(lo, hi);
    case 1: return t_range(lo - 300, hi + 300);
    case 2: return t_range(INT32_MIN, INT32_MAX);
    case 3: return t_range(INT32_MIN - 5000LL, INT32_MAX + 5000LL); /* int plus viewport offsets */
    case 4: return t_range(0, 1) ? (int64_t)INT32_MIN - t_range(0, 3) : (int64_t)INT32_MAX + t_range(0, 3);
    default: return t_range(INT64_MIN / 2, INT64_MAX / 2); /* clamped, must stay safe */
    }
}

static int64_t clamp60(int64_t v)
{
    const int64_t lim = (int64_t)1 << 60;
    return v < -lim ? -lim : v > lim ? lim : v;
}

/* Clipped lines equal the definition restricted to the clip, for random
 * clips and endpoints from near to absurdly far; damage covers them. */
static void test_clipping(void)
{
    enum { W = 64, H = 48 };
    bgi_canvas c = t_canvas(W, H);
    static uint8_t want[W * H];
    bgi_pen pen = pen_of(1, 0xFFFF, 1, BGI_OP_COPY);
    for (int iter = 0; iter < 20000; iter++) {
        bgi_rect clip = t_rect((int)t_range(0, W - 1), (int)t_range(0, H - 1), 0, 0);
        clip.x1 = (int)t_range(clip.x0 - 1, W - 1);
        clip.y1 = (int)t_range(clip.y0 - 1, H - 1);
        int kind = (int)t_range(0, 5);
        int64_t x0 = far_coord(kind, 0, W), y0 = far_coord(kind, 0, H);
        int64_t x1 = far_coord((int)t_range(0, 5), 0, W), y1 = far_coord((int)t_range(0, 5), 0, H);
        if (iter % 3 == 0) { /* aim through the clip so the line is visible */
            int64_t mx = t_range(clip.x0, clip.x0 + 3), my = t_range(clip.y0, clip.y0 + 3);
            x1 = 2 * mx - x0 + t_range(-1, 1);
            y1 = 2 * my - y0 + t_range(-1, 1);
        }
        t_clear(&c, 0);
        bgi_raster_line(&c, clip, x0, y0, x1, y1, &pen);
        /* documented: coordinates beyond +-2^60 are clamped to it first */
        x0 = clamp60(x0); y0 = clamp60(y0); x1 = clamp60(x1); y1 = clamp60(y1);
        memset(want, 0, sizeof want);
        if (!bgi_rect_is_empty(clip))
            ref_line(x0, y0, x1, y1, clip, W, want);
        int bad = 0;
        for (int i = 0; i < W * H; i++)
            bad += (t_get(&c, i % W, i / W) != 0) != want[i];
        CHECK(bad == 0, "iter %d: %d wrong pixels for (%lld,%lld)-(%lld,%lld) clip %d,%d,%d,%d", iter, bad,
              (long long)x0, (long long)y0, (long long)x1, (long long)y1, clip.x0, clip.y0, clip.x1, clip.y1);
        CHECK(t_damage_ok(&c, 0, clip), "iter %d: damage/clip", iter);
    }
    bgi_canvas_free(&c);
}

/* Style bit 15 is the first pixel given, one bit per major-axis step, also
 * when the line runs backwards and when it is clipped. */
static void test_style(void)
{
    enum { W = 90, H = 70 };
    bgi_canvas c = t_canvas(W, H);
    for (int iter = 0; iter < 2000; iter++) {
        uint16_t style = (uint16_t)t_rand();
        bgi_pen pen = pen_of(1, style, 1, BGI_OP_COPY);
        int64_t x0 = t_range(-40, W + 40), y0 = t_range(-40, H + 40), x1 = t_range(-40, W + 40), y1 = t_range(-40, H + 40);
        bgi_rect clip = t_rect((int)t_range(0, 20), (int)t_range(0, 20), (int)t_range(40, W - 1), (int)t_range(40, H - 1));
        t_clear(&c, 0);
        bgi_raster_line(&c, clip, x0, y0, x1, y1, &pen);
        int64_t adx = llabs(x1 - x0), ady = llabs(y1 - y0);
        int bad = 0;
        for (int y = clip.y0; y <= clip.y1; y++)
            for (int x = clip.x0; x <= clip.x1; x++) {
                int on = 0;
                int64_t k;
                if (adx >= ady) {
                    on = (x - x0) * (x - x1) <= 0 && ref_minor(x0, y0, x1, y1, x) == y;
                    k = llabs(x - x0);
                } else {
                    on = (y - y0) * (y - y1) <= 0 && ref_minor(y0, x0, y1, x1, y) == x;
                    k = llabs(y - y0);
                }
                int lit = on && ((style >> (15 - (k & 15))) & 1);
                bad += (t_get(&c, x, y) != 0) != lit;
            }
        CHECK(bad == 0, "iter %d style %04x: %d wrong", iter, style, bad);
    }
    bgi_canvas_free(&c);
}

/* Thick lines are three shifted thin lines; XOR twice restores the canvas,
 * for lines, thick lines and polylines; XOR polylines hit each pixel once. */
static void test_thick_xor(void)
{
    enum { W = 100, H = 80 };
    bgi_canvas c = t_canvas(W, H), ref = t_canvas(W, H);
    for (int iter = 0; iter < 1500; iter++) {
        int64_t x0 = t_range(-20, W + 20), y0 = t_range(-20, H + 20), x1 = t_range(-20, W + 20), y1 = t_range(-20, H + 20);
        bgi_rect clip = t_rect((int)t_range(0, 30), (int)t_range(0, 30), (int)t_range(50, W - 1), (int)t_range(40, H - 1));
        uint16_t style = iter % 2 ? 0xFFFF : (uint16_t)t_rand();
        /* thick == union of the three shifted thin lines */
        t_clear(&c, 0);
        t_clear(&ref, 0);
        bgi_pen thick = pen_of(3, style, 3, BGI_OP_XOR);
        bgi_pen thin = pen_of(3, style, 1, BGI_OP_COPY);
        bgi_raster_line(&c, clip, x0, y0, x1, y1, &thick);
        int xmaj = llabs(x1 - x0) >= llabs(y1 - y0);
        for (int o = -1; o <= 1; o++)
            bgi_raster_line(&ref, clip, x0 + (xmaj ? 0 : o), y0 + (xmaj ? o : 0), x1 + (xmaj ? 0 : o), y1 + (xmaj ? o : 0), &thin);
        CHECK(t_hash(&c) == t_hash(&ref), "iter %d: thick != 3 thin (or XOR overlap)", iter);
        CHECK(t_damage_ok(&c, 0, clip), "iter %d: thick damage", iter);
        /* XOR twice restores */
        t_clear(&c, 5);
        for (int i = 0; i < 40; i++)
            bgi_canvas_store(&c, t_range(0, W - 1), (int)t_range(0, H - 1), (bgi_cell)t_range(0, 15));
        uint32_t before = t_hash(&c);
        bgi_raster_line(&c, clip, x0, y0, x1, y1, &thick);
        bgi_raster_line(&c, clip, x0, y0, x1, y1, &thick);
        CHECK(t_hash(&c) == before, "iter %d: thick XOR twice", iter);
        /* polyline */
        int64_t pts[16];
        int n = (int)t_range(2, 8);
        for (int i = 0; i < n; i++) {
            pts[2 * i] = t_range(-10, W + 10);
            pts[2 * i + 1] = t_range(-10, H + 10);
        }
        if (iter % 3 == 0) { /* closed, as drawpoly passes it */
            pts[2 * n - 2] = pts[0];
            pts[2 * n - 1] = pts[1];
        }
        bgi_pen px = pen_of(9, style, iter % 4 < 2 ? 1 : 3, BGI_OP_XOR);
        bgi_raster_polyline(&c, clip, pts, n, &px);
        bgi_raster_polyline(&c, clip, pts, n, &px);
        CHECK(t_hash(&c) == before, "iter %d: polyline XOR twice", iter);
        /* once each: XOR on zero == union of the COPY drawing */
        t_clear(&c, 0);
        t_clear(&ref, 0);
        bgi_raster_polyline(&c, clip, pts, n, &px);
        bgi_pen pc = px;
        pc.op = BGI_OP_COPY;
        pc.style = 0xFFFF;
        /* with a style, union of styled segments: draw each segment with COPY */
        for (int i = 0; i + 1 < n; i++) {
            pc.style = style;
            bgi_raster_line(&ref, clip, pts[2 * i], pts[2 * i + 1], pts[2 * i + 2], pts[2 * i + 3], &pc);
        }
        /* COPY of a later segment can clear nothing, so ref is the union */
        CHECK(t_hash(&c) == t_hash(&ref), "iter %d: XOR polyline not once-per-pixel", iter);
        CHECK(t_damage_ok(&c, 0, clip), "iter %d: polyline damage", iter);
    }
    bgi_canvas_free(&c);
    bgi_canvas_free(&ref);
}

/* Extreme inputs finish at once and write only inside the clip. */
static void test_extreme(void)
{
    bgi_canvas c = t_canvas(64, 64);
    bgi_rect clip = t_rect(10, 10, 50, 50);
    bgi_pen pen = pen_of(1, 0xFFFF, 3, BGI_OP_COPY);
    const int64_t v[] = { INT32_MIN, INT32_MAX, INT64_MIN, INT64_MAX, 0, 30, -1, (int64_t)INT32_MAX + 4000 };
    int nv = (int)(sizeof v / sizeof v[0]);
    for (int a = 0; a < nv; a++)
        for (int b = 0; b < nv; b++)
            for (int d = 0; d < nv; d++)
                for (int e = 0; e < nv; e++) {
                    bgi_raster_line(&c, clip, v[a], v[b], v[d], v[e], &pen);
                    int64_t pts[6] = { v[a], v[b], v[d], v[e], v[b], v[a] };
                    bgi_pen px = pen;
                    px.op = BGI_OP_XOR;
                    bgi_raster_polyline(&c, clip, pts, 3, &px);
                }
    CHECK(t_damage_ok(&c, 0, clip), "extreme lines wrote outside clip");
    bgi_canvas_free(&c);
}

int main(void)
{
    test_fixed();
    test_scene();
    test_properties();
    test_clipping();
    test_style();
    test_thick_xor();
    test_extreme();
    return t_finish("raster_line");
}
