/* test_flood.c - flood fill against a reference BFS: random obstacles, every
 * pattern (including ones that paint the border or the seed colour), clips,
 * outside seeds, a 4096 x 4096 canvas. */
#include "common.h"

/* Reference: plain 4-connected BFS over the original canvas, clip-bounded. */
static int ref_region(const bgi_canvas *c, bgi_rect clip, int sx, int sy, bgi_cell border, uint8_t *in)
{
    int w = c->w, h = c->h, n = 0;
    memset(in, 0, (size_t)w * h);
    if (sx < clip.x0 || sx > clip.x1 || sy < clip.y0 || sy > clip.y1 || t_get(c, sx, sy) == border)
        return 0;
    int *q = malloc(sizeof(int) * (size_t)w * h);
    int head = 0, tail = 0;
    q[tail++] = sy * w + sx;
    in[sy * w + sx] = 1;
    while (head < tail) {
        int i = q[head++], x = i % w, y = i / w;
        n++;
        const int d[4][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
        for (int k = 0; k < 4; k++) {
            int nx = x + d[k][0], ny = y + d[k][1];
            if (nx < clip.x0 || nx > clip.x1 || ny < clip.y0 || ny > clip.y1)
                continue;
            int j = ny * w + nx;
            if (!in[j] && t_get(c, nx, ny) != border) {
                in[j] = 1;
                q[tail++] = j;
            }
        }
    }
    free(q);
    return n;
}

static bgi_cell pat_ref(const bgi_paint *p, int x, int y)
{
    if (!p->pattern)
        return p->color;
    return ((p->pattern[y & 7] >> (7 - (x & 7))) & 1) ? p->color : p->bkcolor;
}

static void test_random(void)
{
    enum { W = 80, H = 60 };
    bgi_canvas c = t_canvas(W, H), orig = t_canvas(W, H);
    static uint8_t in[W * H];
    for (int it = 0; it < 1500; it++) {
        bgi_cell border = (bgi_cell)t_range(1, 3);
        /* background of mixed colours incl. the border colour, plus random lines and boxes */
        t_clear(&c, 0);
        int dens = (int)t_range(0, 45);
        for (int i = 0; i < W * H; i++)
            bgi_canvas_store(&c, i % W, i / W, t_range(0, 99) < dens ? (bgi_cell)t_range(0, 4) : 0);
        bgi_pen pen = { border, 0xFFFF, 1, BGI_OP_COPY };
        for (int k = 0; k < (int)t_range(0, 6); k++)
            bgi_raster_line(&c, t_full(&c), t_range(0, W), t_range(0, H), t_range(0, W), t_range(0, H), &pen);
        for (int i = 0; i < W * H; i++)
            bgi_canvas_store(&orig, i % W, i / W, t_get(&c, i % W, i / W));
        c.dirty = bgi_rect_empty();
        bgi_rect clip = it % 2 ? t_full(&c) : t_rect((int)t_range(0, 30), (int)t_range(0, 20), (int)t_range(30, W - 1), (int)t_range(25, H - 1));
        int sx = (int)t_range(-2, W + 1), sy = (int)t_range(-2, H + 1);
        /* patterns that write the border and the seed colour too */
        uint8_t user[8];
        for (int i = 0; i < 8; i++)
            user[i] = (uint8_t)t_rand();
        int pi = (int)t_range(-1, 12);
        bgi_cell seedc = sx >= 0 && sy >= 0 && sx < W && sy < H ? t_get(&c, sx, sy) : 0;
        bgi_paint p = { it % 3 == 0 ? border : (bgi_cell)t_range(0, 6), it % 3 == 1 ? seedc : (bgi_cell)t_range(0, 6),
                        pi < 0 ? NULL : pi == 12 ? user : bgi_fill_patterns[pi] };
        int rc = bgi_raster_flood(&c, clip, sx, sy, border, &p);
        CHECK(rc == 0, "rc %d", rc);
        int n = (sx >= 0 && sy >= 0 && sx < W && sy < H) ? ref_region(&orig, clip, sx, sy, border, in) : 0;
        if (!(sx >= 0 && sy >= 0 && sx < W && sy < H))
            memset(in, 0, sizeof in);
        int bad = 0;
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                bgi_cell want = in[y * W + x] ? pat_ref(&p, x, y) : t_get(&orig, x, y);
                bad += t_get(&c, x, y) != want;
            }
        CHECK(bad == 0, "iter %d: %d pixels wrong (region %d)", it, bad, n);
        if (n) {
            int ok = 1;
            for (int i = 0; i < W * H; i++)
                if (in[i] && (i % W < c.dirty.x0 || i % W > c.dirty.x1 || i / W < c.dirty.y0 || i / W > c.dirty.y1))
                    ok = 0;
            CHECK(ok, "iter %d: damage misses filled pixels", it);
        } else {
            CHECK(bgi_rect_is_empty(c.dirty), "iter %d: damage without fill", it);
        }
    }
    bgi_canvas_free(&c);
    bgi_canvas_free(&orig);
}

/* A hand-checked scene: a ring with a gap and a closed box; seeds inside the
 * box, outside everything (fills around), and on the border (nothing). */
static void test_scene(void)
{
    bgi_canvas c = t_canvas(40, 30);
    bgi_pen pen = { 15, 0xFFFF, 1, BGI_OP_COPY };
    int64_t box[] = { 2, 2, 16, 2, 16, 12, 2, 12, 2, 2 };
    bgi_raster_polyline(&c, t_full(&c), box, 5, &pen);
    bgi_raster_ellipse_arc(&c, t_full(&c), 28, 18, 9, 8, 20, 340, &pen);
    bgi_paint in = { 4, 0, bgi_fill_patterns[6] }, out = { 1, 0, bgi_fill_patterns[10] };
    CHECK(bgi_raster_flood(&c, t_full(&c), 9, 7, 15, &in) == 0, "box");
    CHECK(bgi_raster_flood(&c, t_full(&c), 2, 2, 15, &out) == 0, "on border");
    CHECK(bgi_raster_flood(&c, t_full(&c), 0, 29, 15, &out) == 0, "outside");
    t_dump(&c, "flood_scene", 12);
    uint32_t h = t_hash(&c);
    printf("flood scene hash %08x\n", h);
    CHECK(h == 0x3368b13bu, "scene hash %08x", h);
    bgi_canvas_free(&c);
}

/* 4096 x 4096: a comb of walls makes a long snake-shaped region. */
static void test_big(void)
{
    enum { N = 4096 };
    bgi_canvas c = t_canvas(N, N);
    for (int x = 8; x < N - 8; x += 8) {
        int gap_top = (x / 8) % 2;
        for (int y = 0; y < N; y++)
            if (gap_top ? y > 2 : y < N - 3)
                bgi_canvas_store(&c, x, y, 9);
    }
    bgi_paint p = { 5, 6, bgi_fill_patterns[9] };
    CHECK(bgi_raster_flood(&c, t_full(&c), 1, 1, 9, &p) == 0, "big rc");
    long filled = 0, walls = 0, zero = 0;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            bgi_cell v = t_get(&c, x, y);
            filled += v == 5 || v == 6;
            walls += v == 9;
            zero += v == 0;
        }
    CHECK(zero == 0 && filled + walls == (long)N * N, "big: %ld pixels left unfilled", zero);
    CHECK(c.dirty.x0 == 0 && c.dirty.y0 == 0 && c.dirty.x1 == N - 1 && c.dirty.y1 == N - 1, "big damage");
    bgi_canvas_free(&c);
}

int main(void)
{
    test_scene();
    test_random();
    test_big();
    return t_finish("raster_flood");
}
