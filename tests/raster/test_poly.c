/* test_poly.c - polygon fill: fixed shapes, even-odd at pixel centres against
 * a brute-force point-in-polygon test, clipping, huge coordinates, big n. */
#include "common.h"

/* Brute force: crossings of the centre line (x+1/2, y+1/2) at or left of the
 * centre, with exact rational comparisons. */
static int inside_ref(const int64_t *xy, int n, int64_t x, int64_t y)
{
    int odd = 0;
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        int64_t xa = xy[2 * i], ya = xy[2 * i + 1], xb = xy[2 * j], yb = xy[2 * j + 1];
        if (ya == yb)
            continue;
        if (ya > yb) {
            int64_t t = xa; xa = xb; xb = t;
            t = ya; ya = yb; yb = t;
        }
        if (!(ya <= y && y < yb)) /* ya <= y + 1/2 < yb */
            continue;
        int64_t dx = xb - xa, dy = yb - ya;
        /* xi <= x + 1/2  <=>  2 xa dy + (2(y - ya) + 1) dx <= (2x + 1) dy */
        t_i128 lhs = (t_i128)2 * xa * dy + (t_i128)(2 * (y - ya) + 1) * dx;
        t_i128 rhs = (t_i128)(2 * x + 1) * dy;
        odd ^= lhs <= rhs;
    }
    return odd;
}

static void test_fixed(void)
{
    bgi_canvas c = t_canvas(12, 10);
    bgi_paint p = { 1, 0, NULL };
    /* a 4x3 rectangle with corners (2,2)-(6,5): pixels x 2..5, y 2..4 */
    int64_t rect[] = { 2, 2, 6, 2, 6, 5, 2, 5 };
    CHECK(bgi_raster_fill_poly(&c, t_full(&c), rect, 4, &p) == 0, "rc");
    int n = 0;
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 12; x++) {
            int want = x >= 2 && x <= 5 && y >= 2 && y <= 4;
            n += (t_get(&c, x, y) != 0) != want;
        }
    CHECK(n == 0, "rectangle: %d wrong", n);
    CHECK(c.dirty.x0 == 2 && c.dirty.y0 == 2 && c.dirty.x1 == 5 && c.dirty.y1 == 4, "rectangle damage");
    /* triangle (0,0) (8,0) (0,8): the hypotenuse crosses row y at 7.5 - y and counts
     * when <= x + 1/2 (it is a right edge), so inside is x + 1/2 < 7.5 - y: x <= 6 - y */
    t_clear(&c, 0);
    int64_t tri[] = { 0, 0, 8, 0, 0, 8 };
    bgi_raster_fill_poly(&c, t_full(&c), tri, 3, &p);
    n = 0;
    for (int y = 0; y < 10; y++)
        for (int x = 0; x < 12; x++)
            n += (t_get(&c, x, y) != 0) != (y < 8 && x <= 6 - y);
    CHECK(n == 0, "triangle: %d wrong", n);
    CHECK(bgi_raster_fill_poly(&c, t_full(&c), tri, 2, &p) == 0, "n < 3");
    bgi_canvas_free(&c);
}

static void test_scene(void)
{
    bgi_canvas c = t_canvas(40, 30);
    bgi_paint hatch = { 14, 1, bgi_fill_patterns[8] }, solid = { 12, 0, NULL };
    int64_t star[] = { 20, 1, 26, 28, 3, 10, 37, 10, 14, 28 }; /* self-intersecting: centre is a hole */
    bgi_raster_fill_poly(&c, t_full(&c), star, 5, &hatch);
    int64_t tri[] = { 1, 20, 10, 29, 1, 29 };
    bgi_raster_fill_poly(&c, t_full(&c), tri, 3, &solid);
    t_dump(&c, "poly_scene", 12);
    uint32_t h = t_hash(&c);
    printf("poly scene hash %08x\n", h);
    CHECK(h == 0xdfdb36d5u, "scene hash %08x", h);
    bgi_canvas_free(&c);
}

/* Random polygons (self-intersecting, degenerate, collinear, far vertices)
 * against the brute force at every pixel centre, under random clips. */
static void test_random(void)
{
    enum { W = 60, H = 50 };
    bgi_canvas c = t_canvas(W, H);
    int64_t xy[2 * 40];
    for (int it = 0; it < 2000; it++) {
        int n = (int)t_range(3, it % 10 == 0 ? 40 : 9);
        int far = it % 5;
        for (int i = 0; i < n; i++) {
            if (far == 0 && i % 2) {
                xy[2 * i] = t_range(INT32_MIN - 1000LL, INT32_MAX + 1000LL);
                xy[2 * i + 1] = t_range(INT32_MIN - 1000LL, INT32_MAX + 1000LL);
            } else if (far == 1) { /* a small grid: many collinear / repeated points */
                xy[2 * i] = t_range(0, 6) * 10;
                xy[2 * i + 1] = t_range(0, 5) * 10;
            } else {
                xy[2 * i] = t_range(-15, W + 15);
                xy[2 * i + 1] = t_range(-15, H + 15);
            }
        }
        bgi_rect clip = it % 3 ? t_full(&c) : t_rect((int)t_range(0, 30), (int)t_range(0, 25), (int)t_range(20, W - 1), (int)t_range(15, H - 1));
        t_clear(&c, 0);
        bgi_paint p = { 1, 0, NULL };
        CHECK(bgi_raster_fill_poly(&c, clip, xy, n, &p) == 0, "rc");
        int bad = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int in = x >= clip.x0 && x <= clip.x1 && y >= clip.y0 && y <= clip.y1 && inside_ref(xy, n, x, y);
                bad += (t_get(&c, x, y) != 0) != in;
            }
        CHECK(bad == 0, "iter %d (n %d, far %d): %d pixels wrong", it, n, far, bad);
        CHECK(t_damage_ok(&c, 0, clip), "iter %d damage", it);
    }
    bgi_canvas_free(&c);
}

/* Many vertices: a 100000-point star (every row crosses many edges) and a
 * million-point zig-zag, checked against the brute force on sample pixels. */
static void test_big(void)
{
    enum { W = 300, H = 200 };
    bgi_canvas c = t_canvas(W, H);
    int n = 100000;
    int64_t *xy = malloc(sizeof(int64_t) * 2 * 1000000);
    for (int i = 0; i < n; i++) {
        xy[2 * i] = t_range(0, W - 1);
        xy[2 * i + 1] = i % 2 ? t_range(0, 5) : t_range(H - 6, H - 1);
    }
    bgi_paint p = { 1, 0, NULL };
    CHECK(bgi_raster_fill_poly(&c, t_full(&c), xy, n, &p) == 0, "big rc");
    int bad = 0;
    for (int k = 0; k < 40; k++) {
        int x = (int)t_range(0, W - 1), y = (int)t_range(0, H - 1);
        bad += (t_get(&c, x, y) != 0) != inside_ref(xy, n, x, y);
    }
    CHECK(bad == 0, "big star: %d samples wrong", bad);
    /* zig-zag comb: 1M points, teeth 1 pixel apart */
    n = 1000000;
    for (int i = 0; i < n / 2; i++) {
        xy[2 * i] = i * W / (n / 2);
        xy[2 * i + 1] = i % 2 ? 10 : 150;
    }
    for (int i = n / 2; i < n; i++) {
        xy[2 * i] = (n - 1 - i) * W / (n / 2);
        xy[2 * i + 1] = 190;
    }
    t_clear(&c, 0);
    CHECK(bgi_raster_fill_poly(&c, t_full(&c), xy, n, &p) == 0, "comb rc");
    bad = 0;
    for (int k = 0; k < 20; k++) {
        int x = (int)t_range(0, W - 1), y = (int)t_range(0, H - 1);
        bad += (t_get(&c, x, y) != 0) != inside_ref(xy, n, x, y);
    }
    CHECK(bad == 0, "comb: %d samples wrong", bad);
    free(xy);
    bgi_canvas_free(&c);
}

/* Extreme coordinates: nothing outside the clip, exact inside. */
static void test_extreme(void)
{
    bgi_canvas c = t_canvas(64, 48);
    bgi_rect clip = t_rect(3, 4, 60, 40);
    bgi_paint p = { 1, 0, NULL };
    int64_t big[] = { INT32_MIN, INT32_MIN, INT32_MAX, INT32_MIN + 7, INT32_MAX, INT32_MAX, INT32_MIN + 3, INT32_MAX };
    bgi_raster_fill_poly(&c, clip, big, 4, &p);
    int bad = 0;
    for (int y = 0; y < 48; y++)
        for (int x = 0; x < 64; x++) {
            int in = x >= clip.x0 && x <= clip.x1 && y >= clip.y0 && y <= clip.y1 && inside_ref(big, 4, x, y);
            bad += (t_get(&c, x, y) != 0) != in;
        }
    CHECK(bad == 0, "int extremes: %d wrong", bad);
    int64_t huge[] = { INT64_MIN, INT64_MIN, INT64_MAX, 0, 5, INT64_MAX, -7, 20 };
    t_clear(&c, 0);
    bgi_raster_fill_poly(&c, clip, huge, 4, &p);
    CHECK(t_damage_ok(&c, 0, clip), "int64 extremes outside clip");
    bgi_canvas_free(&c);
}

/* Vertices around 2^29, where the edge set-up switches between int64 and
 * 128-bit arithmetic, mixed with near ones: exact against the brute force,
 * and the damage is exactly the box of the painted pixels. */
static void test_set_up_ranges(void)
{
    enum { W = 48, H = 40 };
    bgi_canvas c = t_canvas(W, H);
    int64_t xy[2 * 8];
    const int64_t lim = (int64_t)1 << 29;
    for (int it = 0; it < 600; it++) {
        int n = (int)t_range(3, 8);
        for (int i = 0; i < 2 * n; i++) {
            int64_t v = t_range(-10, (i % 2 ? H : W) + 10);
            if (t_range(0, 2) == 0)
                v = (t_range(0, 1) ? lim : -lim) + t_range(-3, 3);
            xy[i] = v;
        }
        bgi_rect clip = it % 2 ? t_full(&c) : t_rect((int)t_range(0, 20), (int)t_range(0, 15), (int)t_range(20, W - 1), (int)t_range(15, H - 1));
        t_clear(&c, 0);
        c.dirty = bgi_rect_empty();
        bgi_paint p = { 1, 0, NULL };
        CHECK(bgi_raster_fill_poly(&c, clip, xy, n, &p) == 0, "rc");
        int bad = 0;
        bgi_rect box = bgi_rect_empty();
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                int in = x >= clip.x0 && x <= clip.x1 && y >= clip.y0 && y <= clip.y1 && inside_ref(xy, n, x, y);
                bad += (t_get(&c, x, y) != 0) != in;
                if (in)
                    box = bgi_rect_is_empty(box) ? t_rect(x, y, x, y)
                                                 : t_rect(x < box.x0 ? x : box.x0, box.y0, x > box.x1 ? x : box.x1, y);
            }
        CHECK(bad == 0, "iter %d (n %d): %d pixels wrong", it, n, bad);
        CHECK(bgi_rect_is_empty(box) ? bgi_rect_is_empty(c.dirty)
                                     : memcmp(&box, &c.dirty, sizeof box) == 0,
              "iter %d: damage not the painted box", it);
    }
    bgi_canvas_free(&c);
}

int main(void)
{
    test_fixed();
    test_scene();
    test_random();
    test_big();
    test_extreme();
    test_set_up_ranges();
    return t_finish("raster_poly");
}
