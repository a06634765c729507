/* test_span.c - pixels, spans, bars and the twelve patterns, bit-exact. */
#include "common.h"

static const uint8_t expect_patterns[12][8] = {
    { 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00 }, { 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF },
    { 0xFF, 0xFF, 0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00 }, { 0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80 },
    { 0xE0, 0xC1, 0x83, 0x07, 0x0E, 0x1C, 0x38, 0x70 }, { 0xF0, 0x78, 0x3C, 0x1E, 0x0F, 0x87, 0xC3, 0xE1 },
    { 0xA5, 0xD2, 0x69, 0xB4, 0x5A, 0x2D, 0x96, 0x4B }, { 0xFF, 0x88, 0x88, 0x88, 0xFF, 0x88, 0x88, 0x88 },
    { 0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81 }, { 0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33 },
    { 0x80, 0x00, 0x08, 0x00, 0x80, 0x00, 0x08, 0x00 }, { 0x88, 0x00, 0x22, 0x00, 0x88, 0x00, 0x22, 0x00 },
};

/* The pattern rule, written out: row y%8, bit 7 - x%8. */
#define BAREBGI_RGB_TEST_FG 0x04abcdefu /* a true colour cell (RGB flag set) */

static bgi_cell pat_ref(const uint8_t *pat, bgi_cell fg, bgi_cell bg, int x, int y)
{
    if (!pat)
        return fg;
    return ((pat[y & 7] >> (7 - (x & 7))) & 1) ? fg : bg;
}

static void test_table(void)
{
    CHECK(memcmp(bgi_fill_patterns, expect_patterns, sizeof expect_patterns) == 0, "pattern table");
}

/* Hand-checked: LTSLASH rows on a 10x3 bar at (3,1): row 1 is 0x02 -> only x%8==6 lit,
 * row 2 is 0x04 -> x%8==5, row 3 is 0x08 -> x%8==4 (x = 4 and 12). */
static void test_fixed_bar(void)
{
    bgi_canvas c = t_canvas(16, 6);
    bgi_paint p = { 14, 1, bgi_fill_patterns[3] };
    bgi_raster_bar(&c, t_full(&c), 12, 3, 3, 1, &p);
    static const char *want[6] = {
        "................",
        "...bbbYbbbbbb...",
        "...bbYbbbbbbb...",
        "...bYbbbbbbbY...",
        "................",
        "................",
    };
    for (int y = 0; y < 6; y++)
        for (int x = 0; x < 16; x++) {
            char w = want[y][x];
            bgi_cell e = w == '.' ? 0 : w == 'b' ? 1 : 14;
            CHECK(t_get(&c, x, y) == e, "bar pixel %d,%d = %u want %u", x, y, t_get(&c, x, y), e);
        }
    CHECK(c.dirty.x0 == 3 && c.dirty.y0 == 1 && c.dirty.x1 == 12 && c.dirty.y1 == 3, "bar damage");
    bgi_canvas_free(&c);
}

/* Every pattern, random spans and bars (any corner order, random clip): each
 * cell equals the rule inside the clipped rectangle and is untouched outside. */
static void test_random_bars(void)
{
    bgi_canvas c = t_canvas(70, 40);
    for (int iter = 0; iter < 3000; iter++) {
        t_clear(&c, 7);
        int pi = (int)t_range(-1, 12);
        uint8_t user[8];
        for (int i = 0; i < 8; i++)
            user[i] = (uint8_t)t_rand();
        const uint8_t *pat = pi < 0 ? NULL : pi == 12 ? user : bgi_fill_patterns[pi];
        bgi_paint p = { (bgi_cell)t_range(0, 15), (bgi_cell)t_range(0, 15), pat };
        bgi_rect clip = t_rect((int)t_range(0, 69), (int)t_range(0, 39), (int)t_range(0, 69), (int)t_range(0, 39));
        int64_t x0 = t_range(-20, 90), x1 = t_range(-20, 90), y0 = t_range(-20, 60), y1 = t_range(-20, 60);
        if (iter % 7 == 0)
            y1 = y0;
        if (iter % 5 == 0) { /* far coordinates */
            x0 = t_range(INT32_MIN - 100LL, -1);
            x1 = t_range(0, INT32_MAX + 100LL);
        }
        if (y0 == y1 && iter % 2)
            bgi_raster_hspan(&c, clip, x0, x1, y0, &p);
        else
            bgi_raster_bar(&c, clip, x0, y0, x1, y1, &p);
        int64_t lx = x0 < x1 ? x0 : x1, hx = x0 < x1 ? x1 : x0, ly = y0 < y1 ? y0 : y1, hy = y0 < y1 ? y1 : y0;
        int bad = 0;
        for (int y = 0; y < c.h; y++)
            for (int x = 0; x < c.w; x++) {
                int in = x >= lx && x <= hx && y >= ly && y <= hy && x >= clip.x0 && x <= clip.x1 &&
                         y >= clip.y0 && y <= clip.y1;
                bgi_cell e = in ? pat_ref(pat, p.color, p.bkcolor, x, y) : 7;
                bad += t_get(&c, x, y) != e;
            }
        CHECK(bad == 0, "iter %d: %d wrong cells (pattern %d)", iter, bad, pi);
        /* damage: exactly the written rectangle */
        int any = !(hx < clip.x0 || lx > clip.x1 || hy < clip.y0 || ly > clip.y1) && !bgi_rect_is_empty(clip);
        if (any) {
            CHECK(c.dirty.x0 == (lx > clip.x0 ? lx : clip.x0) && c.dirty.x1 == (hx < clip.x1 ? hx : clip.x1) &&
                      c.dirty.y0 == (ly > clip.y0 ? ly : clip.y0) && c.dirty.y1 == (hy < clip.y1 ? hy : clip.y1),
                  "iter %d damage", iter);
        } else {
            CHECK(bgi_rect_is_empty(c.dirty), "iter %d: damage without pixels", iter);
        }
    }
    bgi_canvas_free(&c);
}

static void test_pixel_ops(void)
{
    bgi_canvas c = t_canvas(4, 4);
    bgi_rect all = t_full(&c);
    bgi_raster_pixel(&c, all, 1, 1, 5, BGI_OP_COPY);
    CHECK(t_get(&c, 1, 1) == 5, "copy");
    bgi_raster_pixel(&c, all, 1, 1, 3, BGI_OP_XOR);
    CHECK(t_get(&c, 1, 1) == 6, "xor");
    bgi_raster_pixel(&c, all, 1, 1, 1, BGI_OP_OR);
    CHECK(t_get(&c, 1, 1) == 7, "or");
    bgi_raster_pixel(&c, all, 1, 1, 12, BGI_OP_AND);
    CHECK(t_get(&c, 1, 1) == 4, "and");
    bgi_raster_pixel(&c, all, 1, 1, 0xFFFFFFF0u, BGI_OP_NOT);
    CHECK(t_get(&c, 1, 1) == 15, "not");
    bgi_raster_pixel(&c, t_rect(0, 0, 0, 0), 1, 2, 9, BGI_OP_COPY);
    bgi_raster_pixel(&c, all, INT64_MIN, INT64_MAX, 9, BGI_OP_COPY);
    bgi_raster_pixel(&c, t_rect(-5, -5, 100, 100), -1, 4, 9, BGI_OP_COPY); /* clip beyond canvas */
    for (int y = 0; y < 4; y++)
        for (int x = 0; x < 4; x++)
            CHECK(t_get(&c, x, y) == (x == 1 && y == 1 ? 15u : 0u), "stray pixel %d,%d", x, y);
    CHECK(c.dirty.x0 == 1 && c.dirty.x1 == 1 && c.dirty.y0 == 1 && c.dirty.y1 == 1, "pixel damage");
    bgi_canvas_free(&c);
}

/* Every start phase and every length up to past the unrolled loop, on
 * each pattern row kind: the vector stores, their overlapping last store
 * and the short cases must put exactly the pattern there and nothing
 * beside it. */
static void test_all_spans(void)
{
    enum { W = 300 };
    bgi_canvas c = t_canvas(W, 8);
    static const uint8_t rows[8] = { 0x00, 0xFF, 0x80, 0x01, 0x5A, 0xC3, 0x7E, 0x96 };
#ifdef T_WIDE
    const bgi_cell fg = BAREBGI_RGB_TEST_FG, bg = 0x12345678u;
#else
    const bgi_cell fg = 201, bg = 13;
#endif
    bgi_paint p = { fg, bg, rows };
    int bad = 0;
    for (int x0 = 0; x0 < 16; x0++)
        for (int n = 1; x0 + n + 1 < W; n++) {
            t_clear(&c, 7);
            for (int y = 0; y < 8; y++)
                bgi_raster_hspan(&c, t_full(&c), x0 + 1, x0 + n, y, &p);
            for (int y = 0; y < 8; y++)
                for (int x = 0; x < W; x++) {
                    bgi_cell e = x > x0 && x <= x0 + n ? pat_ref(rows, fg, bg, x, y) : 7;
                    if (t_get(&c, x, y) != e && bad++ < 5)
                        fprintf(stderr, "span x0=%d n=%d: cell (%d,%d) is %#x, not %#x\n", x0 + 1, n, x, y,
                                (unsigned)t_get(&c, x, y), (unsigned)e);
                }
        }
    CHECK(bad == 0, "%d wrong cells in spans of every phase and length", bad);
    bgi_canvas_free(&c);
}

int main(void)
{
    test_table();
    test_fixed_bar();
    test_random_bars();
    test_pixel_ops();
    test_all_spans();
    return t_finish("raster_span");
}
