/*
 * test_bitmap.c - DEFAULT_FONT through the BGI text calls: metrics, exact
 * pixels, justification in both directions, per-character clipping,
 * vertical text, the CP rule, errors and hostile arguments.
 */
#include <limits.h>
#include <string.h>

#include "tctx.h"
#include "text/font8x8.h"

#define W 320
#define H 200

static const char BLK2[] = "\xDB\xDB"; /* two full blocks: the drawn box is the text box */

/* Draws s at (x, y) and returns the bounding box of what was drawn. */
static bgi_rect box_of(struct bgi *g, int x, int y, const char *s)
{
    tctx_clear(g);
    bgi_outtextxy(g, x, y, s);
    bgi_rect b;
    tctx_count(g, &b);
    return b;
}

static void check_box(bgi_rect b, int x0, int y0, int x1, int y1, int line)
{
    if (b.x0 != x0 || b.y0 != y0 || b.x1 != x1 || b.y1 != y1) {
        fprintf(stderr, "line %d: box (%d,%d)-(%d,%d), expected (%d,%d)-(%d,%d)\n", line, b.x0, b.y0, b.x1, b.y1,
                x0, y0, x1, y1);
        tctx_failures++;
    }
}
#define CHECK_BOX(b, x0, y0, x1, y1) check_box(b, x0, y0, x1, y1, __LINE__)

static void test_metrics(struct bgi *g)
{
    CHECK_EQ(bgi_textwidth(g, "Hello"), 40);
    CHECK_EQ(bgi_textheight(g, "Hello"), 8);
    for (int n = 1; n <= 10; n++) {
        bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, n);
        CHECK_EQ(bgi_textwidth(g, "Hello"), 40 * n);
        CHECK_EQ(bgi_textheight(g, "Hello"), 8 * n);
        bgi_settextstyle(g, DEFAULT_FONT, VERT_DIR, n); /* direction does not change the metrics */
        CHECK_EQ(bgi_textwidth(g, "Hello"), 40 * n);
        CHECK_EQ(bgi_textheight(g, "Hello"), 8 * n);
    }
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 2);
    CHECK_EQ(bgi_textwidth(g, "Hello"), 80);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 11); /* clamped */
    CHECK_EQ(bgi_textheight(g, "x"), 80);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 0); /* user size means nothing to the bitmap font */
    CHECK_EQ(bgi_textheight(g, "x"), 8);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, -5);
    CHECK_EQ(bgi_textheight(g, "x"), 8);
    CHECK_EQ(bgi_textwidth(g, NULL), 0);
    CHECK_EQ(bgi_textwidth(g, ""), 0);
    CHECK_EQ(bgi_textwidth(g, "\xC9\xCD\xBB"), 24);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
    CHECK_EQ(g->result, grOk);
}

static void test_glyph_pixels(struct bgi *g)
{
    /* size 1: the cell is the glyph */
    const unsigned char chars[] = { 'A', 'g', 0xC9, 0xB0, 0x01, 0xFE };
    for (size_t k = 0; k < sizeof chars; k++) {
        char s[2] = { (char)chars[k], 0 };
        tctx_clear(g);
        bgi_outtextxy(g, 17, 9, s);
        int bad = 0;
        for (int y = 0; y < 10; y++)
            for (int x = 0; x < 10; x++) {
                int on = x < 8 && y < 8 && (bgi_font8x8[chars[k]][y] & (0x80 >> x));
                if ((tctx_px(g, 17 + x, 9 + y) == 15) != (on != 0))
                    bad++;
            }
        CHECK_EQ(bad, 0);
    }
    /* size 3: each glyph pixel a 3x3 block */
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 3);
    tctx_clear(g);
    bgi_outtextxy(g, 5, 6, "A");
    int bad = 0;
    for (int y = 0; y < 24; y++)
        for (int x = 0; x < 24; x++) {
            int on = (bgi_font8x8['A'][y / 3] & (0x80 >> (x / 3))) != 0;
            if ((tctx_px(g, 5 + x, 6 + y) == 15) != on)
                bad++;
        }
    CHECK_EQ(bad, 0);
    CHECK_EQ(tctx_count(g, NULL), 9L * 30); /* 'A' has 30 pixels in the VGA font */
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
}

/* Fixed scenes whose PNGs were looked at (TEXT_PNG_DIR=... to write them). */
static void test_scenes(struct bgi *g)
{
    static const uint32_t expect[4] = { 0, 0x8611845au, 0xdefcc165u, 0xaf06c50au };
    for (int n = 1; n <= 3; n++) {
        tctx_clear(g);
        bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, n);
        bgi_outtextxy(g, 2, 2, "Hello, BGI!");
        bgi_outtextxy(g, 2, 2 + 10 * n, "\xC9\xCD\xCD\xBB \xDA\xC4\xBF \xB0\xB1\xB2\xDB \x01\x02\x03");
        bgi_settextstyle(g, DEFAULT_FONT, VERT_DIR, n);
        /* reads upwards from the anchor, the box right of it: the picture of
         * the old LEFT_TEXT, BOTTOM_TEXT at H - 2 (same checksums) */
        bgi_outtextxy(g, W - 10 * n, H - 3, "Vertical");
        char name[32];
        snprintf(name, sizeof name, "bitmap_size%d", n);
        tctx_png(g, name);
        uint32_t sum = tctx_checksum(g);
        if (sum != expect[n]) {
            fprintf(stderr, "scene size %d: checksum 0x%08x, expected 0x%08x\n", n, sum, expect[n]);
            tctx_failures++;
        }
    }
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
}

static void test_justify(struct bgi *g)
{
    /* horizontal: 16 x 8 box around the anchor (100, 50) */
    bgi_settextjustify(g, LEFT_TEXT, TOP_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 100, 50, 115, 57);
    bgi_settextjustify(g, CENTER_TEXT, TOP_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 92, 50, 107, 57);
    bgi_settextjustify(g, RIGHT_TEXT, TOP_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 84, 50, 99, 57);
    bgi_settextjustify(g, LEFT_TEXT, CENTER_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 100, 46, 115, 53);
    bgi_settextjustify(g, LEFT_TEXT, BOTTOM_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 100, 42, 115, 49);
    bgi_settextjustify(g, RIGHT_TEXT, BOTTOM_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 84, 42, 99, 49);
    /* vertical: the box is 8 wide and 16 tall, the horizontal box turned
     * counter-clockwise about the anchor: (dx, dy) -> (dy, -dx) */
    bgi_settextstyle(g, DEFAULT_FONT, VERT_DIR, 1);
    bgi_settextjustify(g, LEFT_TEXT, TOP_TEXT); /* starts at the anchor, reads up */
    CHECK_BOX(box_of(g, 100, 50, BLK2), 100, 35, 107, 50);
    bgi_settextjustify(g, CENTER_TEXT, CENTER_TEXT); /* columns 92..107 -> rows 43..58 */
    CHECK_BOX(box_of(g, 100, 50, BLK2), 96, 43, 103, 58);
    bgi_settextjustify(g, RIGHT_TEXT, BOTTOM_TEXT); /* ends at the anchor, left of it */
    CHECK_BOX(box_of(g, 100, 50, BLK2), 92, 51, 99, 66);
    bgi_settextjustify(g, LEFT_TEXT, BOTTOM_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 92, 35, 99, 50);
    bgi_settextjustify(g, RIGHT_TEXT, TOP_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 100, 51, 107, 66);
    /* size 2, centered both ways: 32 x 16 */
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 2);
    bgi_settextjustify(g, CENTER_TEXT, CENTER_TEXT);
    CHECK_BOX(box_of(g, 100, 50, BLK2), 84, 42, 115, 57);
    /* invalid justification: grError, nothing changes */
    bgi_settextjustify(g, 3, 0);
    CHECK_EQ(g->result, grError);
    g->result = grOk;
    bgi_settextjustify(g, 0, -1);
    CHECK_EQ(g->result, grError);
    g->result = grOk;
    CHECK_EQ(g->text.horiz, CENTER_TEXT);
    CHECK_EQ(g->text.vert, VCENTER_TEXT);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
    bgi_settextjustify(g, LEFT_TEXT, TOP_TEXT);
}

static void test_vertical(struct bgi *g)
{
    bgi_settextstyle(g, DEFAULT_FONT, VERT_DIR, 1);
    tctx_clear(g);
    bgi_outtextxy(g, 40, 20, "AB");
    /* 90 degrees counter-clockwise: screen (x, y) of a cell shows glyph
     * pixel (column 7 - y, row x); the first character is at the bottom. */
    int bad = 0;
    for (int k = 0; k < 2; k++) {
        const uint8_t *gl = bgi_font8x8[k == 0 ? 'A' : 'B'];
        int top = 5 + (k == 0 ? 8 : 0); /* LEFT_TEXT: the text ends on row 20, the anchor's */
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                int on = (gl[x] & (0x80 >> (7 - y))) != 0;
                if ((tctx_px(g, 40 + x, top + y) == 15) != on)
                    bad++;
            }
    }
    CHECK_EQ(bad, 0);
    bgi_rect b;
    tctx_count(g, &b);
    CHECK(b.x0 >= 40 && b.x1 <= 47 && b.y0 >= 5 && b.y1 <= 20);
    /* size 2 vertical: same mapping, 2x2 blocks */
    bgi_settextstyle(g, DEFAULT_FONT, VERT_DIR, 2);
    tctx_clear(g);
    bgi_outtextxy(g, 40, 20, "A");
    bad = 0;
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            int on = (bgi_font8x8['A'][x / 2] & (0x80 >> (7 - y / 2))) != 0;
            if ((tctx_px(g, 40 + x, 5 + y) == 15) != on)
                bad++;
        }
    CHECK_EQ(bad, 0);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
}

static void test_clipping(struct bgi *g)
{
    const char *six = "\xDB\xDB\xDB\xDB\xDB\xDB";
    bgi_viewport_set(g, 10, 10, 50, 30, true);
    /* cells at 10, 18, 26, 34, 42 fit; the one at 50..57 does not: not drawn at all */
    bgi_rect b = box_of(g, 0, 0, six);
    CHECK_BOX(b, 10, 10, 49, 17);
    CHECK_EQ(tctx_count(g, NULL), 5 * 64);
    /* starting left of the viewport: the first cell is dropped too */
    b = box_of(g, -3, 5, six);
    CHECK_BOX(b, 15, 15, 54 - 8, 22);
    CHECK_EQ(tctx_count(g, NULL), 4 * 64);
    /* a row sticking out at the bottom: nothing */
    b = box_of(g, 0, 14, six);
    CHECK(bgi_rect_is_empty(b));
    /* a row exactly fitting at the bottom: drawn */
    b = box_of(g, 0, 13, "\xDB");
    CHECK_BOX(b, 10, 23, 17, 30);
    /* vertical text: per character too */
    bgi_settextstyle(g, DEFAULT_FONT, VERT_DIR, 1);
    b = box_of(g, 0, 20, "\xDB\xDB\xDB\xDB"); /* cells (bottom up) at y 23..30, 15..22, 7..14, -1..6 */
    CHECK_BOX(b, 10, 15, 17, 30);            /* the two inside the viewport's rows 10..30 */
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
    /* clipping off: per pixel, to the screen */
    bgi_viewport_set(g, 10, 10, 50, 30, false);
    b = box_of(g, 0, 0, six);
    CHECK_BOX(b, 10, 10, 57, 17);
    b = box_of(g, -14, -13, six);
    CHECK_BOX(b, 0, 0, 43, 4);
    CHECK_EQ(tctx_count(g, NULL), 44 * 5);
    b = box_of(g, W - 13, 0, six); /* off the right edge of the screen */
    CHECK_BOX(b, W - 3, 10, W - 1, 17);
    bgi_viewport_set(g, 0, 0, W - 1, H - 1, true);
    /* the damage is what was drawn */
    tctx_clear(g);
    bgi_outtextxy(g, 30, 40, "Hi");
    bgi_rect d = g->pages[0].dirty;
    CHECK_BOX(d, 30, 40, 45, 47);
}

static void test_cp(struct bgi *g)
{
    g->cpx = 5;
    g->cpy = 7;
    bgi_outtext(g, "Hi!");
    CHECK_EQ(g->cpx, 5 + 24);
    CHECK_EQ(g->cpy, 7);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 2);
    bgi_outtext(g, "ab");
    CHECK_EQ(g->cpx, 5 + 24 + 32);
    bgi_settextjustify(g, CENTER_TEXT, TOP_TEXT);
    bgi_outtext(g, "ab");
    CHECK_EQ(g->cpx, 5 + 24 + 32);
    bgi_settextjustify(g, RIGHT_TEXT, TOP_TEXT);
    bgi_outtext(g, "ab");
    CHECK_EQ(g->cpx, 5 + 24 + 32);
    bgi_settextjustify(g, LEFT_TEXT, BOTTOM_TEXT); /* vertical justification does not matter */
    bgi_outtext(g, "ab");
    CHECK_EQ(g->cpx, 5 + 24 + 32 + 32);
    bgi_settextjustify(g, LEFT_TEXT, TOP_TEXT);
    bgi_settextstyle(g, DEFAULT_FONT, VERT_DIR, 1);
    bgi_outtext(g, "ab");
    CHECK_EQ(g->cpx, 5 + 24 + 32 + 32);
    CHECK_EQ(g->cpy, 7);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
    /* outtext draws at the CP */
    g->cpx = 60;
    g->cpy = 70;
    CHECK_BOX(({ tctx_clear(g); bgi_outtext(g, "\xDB"); bgi_rect r; tctx_count(g, &r); r; }), 60, 70, 67, 77);
    /* the CP saturates instead of overflowing */
    g->cpx = INT_MAX - 4;
    bgi_outtext(g, "abc");
    CHECK_EQ(g->cpx, INT_MAX);
    g->cpx = g->cpy = 0;
}

static void test_errors_and_hostile(struct bgi *g)
{
    /* invalid font number: grInvalidFontNum, nothing changes */
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 3);
    bgi_settextstyle(g, 99, VERT_DIR, 5);
    CHECK_EQ(g->result, grInvalidFontNum);
    CHECK_EQ(g->text.charsize, 3);
    CHECK_EQ(g->text.direction, HORIZ_DIR);
    g->result = grOk;
    bgi_settextstyle(g, -1, HORIZ_DIR, 1);
    CHECK_EQ(g->result, grInvalidFontNum);
    g->result = grOk;
    bgi_settextstyle(g, BGI_FIRST_USER_FONT, HORIZ_DIR, 1); /* nothing installed there */
    CHECK_EQ(g->result, grInvalidFontNum);
    g->result = grOk;
    bgi_settextstyle(g, DEFAULT_FONT, 2, 1);
    CHECK_EQ(g->result, grError);
    g->result = grOk;
    CHECK_EQ(g->text.charsize, 3);
    struct textsettingstype ts;
    bgi_gettextsettings(g, &ts);
    CHECK_EQ(ts.font, DEFAULT_FONT);
    CHECK_EQ(ts.direction, HORIZ_DIR);
    CHECK_EQ(ts.charsize, 3);
    CHECK_EQ(ts.horiz, LEFT_TEXT);
    CHECK_EQ(ts.vert, TOP_TEXT);
    bgi_gettextsettings(g, NULL);
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);

    /* NULL and empty strings draw nothing */
    tctx_clear(g);
    bgi_outtextxy(g, 10, 10, NULL);
    bgi_outtext(g, NULL);
    bgi_outtextxy(g, 10, 10, "");
    CHECK_EQ(tctx_count(g, NULL), 0);
    /* far away anchors: nothing drawn, nothing crashes */
    bgi_outtextxy(g, INT_MAX, INT_MAX, "far away");
    bgi_outtextxy(g, INT_MIN, INT_MIN, "far away");
    bgi_outtextxy(g, INT_MAX - 3, 0, "AB");
    bgi_outtextxy(g, INT_MIN + 3, 0, "AB");
    bgi_settextjustify(g, RIGHT_TEXT, BOTTOM_TEXT);
    bgi_outtextxy(g, INT_MIN, INT_MIN, "AB");
    bgi_settextjustify(g, CENTER_TEXT, CENTER_TEXT);
    bgi_outtextxy(g, INT_MAX, INT_MIN, "AB");
    bgi_settextjustify(g, LEFT_TEXT, TOP_TEXT);
    CHECK_EQ(tctx_count(g, NULL), 0);
    /* a long string mostly off-screen: only the visible part is visited */
    size_t n = 1u << 20;
    char *big = malloc(n + 1);
    memset(big, 'M', n);
    big[n] = 0;
    bgi_outtextxy(g, -8 * 1000, 0, big);
    bgi_rect b;
    CHECK(tctx_count(g, &b) > 0);
    CHECK_BOX(b, 0, 0, W - 2, 6); /* column 7 of M is empty */
    CHECK_EQ(bgi_textwidth(g, big), 8 << 20);
    free(big);

    /* colours: masked index, and true colour kept */
    tctx_clear(g);
    g->color = 20;
    bgi_outtextxy(g, 0, 0, "\xDB");
    CHECK_EQ(tctx_px(g, 3, 3), 4);
    g->color = COLOR(1, 2, 3);
    bgi_outtextxy(g, 8, 0, "\xDB");
    CHECK_EQ(tctx_px(g, 11, 3), (bgi_cell)COLOR(1, 2, 3));
    g->color = 15;
    /* text is drawn transparently: the background stays */
    tctx_clear(g);
    g->color = 2;
    bgi_outtextxy(g, 0, 0, "\xDB");
    g->color = 15;
    bgi_outtextxy(g, 0, 0, "A");
    CHECK_EQ(tctx_px(g, 7, 7), 2);   /* 'A' has no pixel in column 7 */
    CHECK_EQ(tctx_px(g, 2, 0), 15);

    /* outside graphics mode: nothing, grNoInitGraph */
    tctx_clear(g);
    g->graphics = false;
    bgi_outtextxy(g, 0, 0, "x");
    CHECK_EQ(g->result, grNoInitGraph);
    CHECK_EQ(tctx_count(g, NULL), 0);
    g->graphics = true;
    g->result = grOk;

    /* setusercharsize: bad ratios refused */
    bgi_setusercharsize(g, 0, 1, 1, 1);
    CHECK_EQ(g->result, grError);
    g->result = grOk;
    bgi_setusercharsize(g, 3, 2, 5, 4);
    CHECK_EQ(g->result, grOk);
    CHECK_EQ(g->text.multx * 100 + g->text.divx * 10 + g->text.multy, 325);
}

int main(void)
{
    struct bgi *g = tctx_new(W, H);
    test_metrics(g);
    test_glyph_pixels(g);
    test_scenes(g);
    test_justify(g);
    test_vertical(g);
    test_clipping(g);
    test_cp(g);
    test_errors_and_hostile(g);
    tctx_free(g);
    return tctx_done("bitmap");
}
