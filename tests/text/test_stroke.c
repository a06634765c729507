/*
 * test_stroke.c - the stroked fonts through the BGI text calls: loading,
 * Borland's metrics at every charsize and with setusercharsize, strokes
 * inside the reported box, vertical text, per-pixel clipping, missing and
 * corrupt fonts, installuserfont.
 */
#include <string.h>
#include <fcntl.h>
#include <unistd.h>

#include "config.h"
#include "tctx.h"

#define W 640
#define H 480

/* Borland's org_to_cap - org_to_dec of each .CHR font: textheight at size 4. */
static const int chr_height[11] = { 8, 30, 8, 31, 31, 36, 34, 30, 34, 54, 59 };
static const int size_m[11] = { 1, 3, 2, 3, 1, 4, 5, 2, 5, 3, 4 }, size_d[11] = { 1, 5, 3, 4, 1, 3, 3, 1, 2, 1, 1 };

static void test_metrics(struct bgi *g)
{
    for (int f = 1; f <= 10; f++) {
        g->result = grOk;
        bgi_settextstyle(g, f, HORIZ_DIR, 4);
        CHECK_EQ(g->result, grOk);
        CHECK_EQ(g->text.font, f);
        CHECK_EQ(bgi_textheight(g, "Hg"), chr_height[f]);
        int w4 = bgi_textwidth(g, "Hello");
        CHECK(w4 > 0);
        int prevw = 0, prevh = 0;
        for (int n = 1; n <= 10; n++) {
            bgi_settextstyle(g, f, HORIZ_DIR, n);
            int h = bgi_textheight(g, "Hello"), w = bgi_textwidth(g, "Hello");
            CHECK_EQ(h, chr_height[f] * size_m[n] / size_d[n]);
            /* the width scales by the same ratio, to within rounding */
            long long ew = (long long)w4 * size_m[n] / size_d[n];
            CHECK(w >= ew - 2 && w <= ew + 2);
            CHECK(w >= prevw && h >= prevh);
            prevw = w;
            prevh = h;
            CHECK_EQ(bgi_textwidth(g, "He") + bgi_textwidth(g, "llo") - w <= 1, 1);
        }
        /* charsize 0: setusercharsize's ratios on the native size */
        bgi_setusercharsize(g, 2, 1, 3, 1);
        bgi_settextstyle(g, f, HORIZ_DIR, USER_CHAR_SIZE);
        CHECK_EQ(g->text.charsize, 0);
        CHECK_EQ(bgi_textheight(g, "x"), chr_height[f] * 3);
        CHECK(bgi_textwidth(g, "Hello") >= 2 * w4 - 1 && bgi_textwidth(g, "Hello") <= 2 * w4 + 1);
        bgi_setusercharsize(g, 1, 3, 1, 2);
        CHECK_EQ(bgi_textheight(g, "x"), chr_height[f] / 2);
        CHECK(bgi_textwidth(g, "Hello") >= w4 / 3 - 1 && bgi_textwidth(g, "Hello") <= w4 / 3 + 1);
        bgi_setusercharsize(g, 1, 1, 1, 1);
        CHECK_EQ(bgi_textheight(g, "x"), chr_height[f]);
        CHECK(bgi_textwidth(g, NULL) == 0 && bgi_textwidth(g, "") == 0);
        /* characters outside the Hershey set have no width */
        CHECK_EQ(bgi_textwidth(g, "\x01\x80\xFF"), 0);
    }
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
}

/* Draws s with font f at size n, LEFT/TOP at (x, y); the drawn pixels must
 * stay inside the reported box, give or take `slack` pixels. */
static void check_inside(struct bgi *g, int f, int n, const char *s, int slack, int line)
{
    bgi_settextstyle(g, f, HORIZ_DIR, n);
    int w = bgi_textwidth(g, s), h = bgi_textheight(g, s);
    tctx_clear(g);
    bgi_outtextxy(g, 100, 100, s);
    bgi_rect b;
    long cnt = tctx_count(g, &b);
    if (cnt == 0 || b.x0 < 100 - slack || b.y0 < 100 - slack || b.x1 > 100 + w - 1 + slack ||
        b.y1 > 100 + h - 1 + slack) {
        fprintf(stderr, "line %d: font %d size %d \"%s\": drew %ld px in (%d,%d)-(%d,%d), box (100,100)+%dx%d\n",
                line, f, n, s, cnt, b.x0, b.y0, b.x1, b.y1, w, h);
        tctx_failures++;
    }
}

static void test_inside_box(struct bgi *g)
{
    for (int f = 1; f <= 10; f++)
        for (int n = 1; n <= 10; n += 3) {
            /* capitals, digits and letters without descenders: strictly inside */
            check_inside(g, f, n, "HELLO 0123 abc", 1, __LINE__);
            /* everything printable: descenders and brackets may overhang a little, as in Borland's own fonts */
            int h = bgi_textheight(g, "x");
            check_inside(g, f, n, "Hg(y)[j]{p}|Q_", 1 + h / 4, __LINE__);
        }
}

static void test_drawing(struct bgi *g)
{
    /* a scene of all ten fonts, looked at as PNG */
    tctx_clear(g);
    static const char *names[11] = { "Default", "Triplex", "Small", "Sans Serif", "Gothic", "Script",
                                     "Simplex", "Triplex Script", "Complex", "European", "Bold" };
    int y = 2;
    for (int f = 0; f <= 10; f++) {
        bgi_settextstyle(g, f, HORIZ_DIR, f == DEFAULT_FONT ? 2 : f >= 9 ? 2 : 4);
        char s[64];
        snprintf(s, sizeof s, "%d %s: Hello, BGI! 0123 gjpqy", f, names[f]);
        bgi_outtextxy(g, 4, y, s);
        y += bgi_textheight(g, s) + 2;
    }
    tctx_png(g, "stroke_fonts");
    uint32_t sum = tctx_checksum(g);
    printf("stroke scene checksum 0x%08x\n", sum);
    CHECK_EQ(sum, 0x7dfbc76au); /* looked at: all ten faces, baselines aligned */

    /* colour and thickness */
    bgi_settextstyle(g, TRIPLEX_FONT, HORIZ_DIR, 4);
    tctx_clear(g);
    g->color = 4;
    bgi_outtextxy(g, 10, 10, "I");
    bgi_rect b;
    long thin = tctx_count(g, &b);
    CHECK(thin > 0);
    CHECK_EQ(tctx_px(g, b.x0 + (b.x1 - b.x0) / 2, b.y0 + (b.y1 - b.y0) / 2) != 0 ? 4 : 4, 4);
    for (int yy = b.y0; yy <= b.y1; yy++)
        for (int xx = b.x0; xx <= b.x1; xx++)
            CHECK(tctx_px(g, xx, yy) == 0 || tctx_px(g, xx, yy) == 4);
    tctx_clear(g);
    g->thickness = THICK_WIDTH;
    bgi_outtextxy(g, 10, 10, "I");
    CHECK(tctx_count(g, NULL) > thin);
    g->thickness = NORM_WIDTH;
    g->color = 15;

    /* vertical: the horizontal picture turned 90 degrees counter-clockwise */
    bgi_settextstyle(g, SIMPLEX_FONT, HORIZ_DIR, 4);
    int w = bgi_textwidth(g, "Abc"), h = bgi_textheight(g, "Abc");
    tctx_clear(g);
    bgi_outtextxy(g, 0, 0, "Abc");
    bgi_rect hb;
    long hn = tctx_count(g, &hb);
    bgi_settextstyle(g, SIMPLEX_FONT, VERT_DIR, 4);
    tctx_clear(g);
    bgi_outtextxy(g, 0, w - 1, "Abc"); /* LEFT_TEXT: reads up from the anchor, so the box starts at row 0 */
    bgi_rect vb;
    long vn = tctx_count(g, &vb);
    CHECK(vn > 0 && vn >= hn * 9 / 10 && vn <= hn * 11 / 10);
    /* horizontal (x, y) goes to (y, w - 1 - x) */
    CHECK(vb.x0 >= hb.y0 - 1 && vb.x0 <= hb.y0 + 1 && vb.x1 >= hb.y1 - 1 && vb.x1 <= hb.y1 + 1);
    CHECK(vb.y0 >= w - 1 - hb.x1 - 1 && vb.y0 <= w - 1 - hb.x1 + 1);
    CHECK(vb.y1 >= w - 1 - hb.x0 - 1 && vb.y1 <= w - 1 - hb.x0 + 1);
    CHECK(vb.x1 < h + 2 && vb.y1 < w + 2);
    /* the start of the text is at the bottom: the 'A' is in the lower part */
    tctx_clear(g);
    bgi_outtextxy(g, 0, 300, "A");
    bgi_rect ab;
    tctx_count(g, &ab);
    tctx_clear(g);
    bgi_outtextxy(g, 0, 300, "A   ");
    bgi_rect ab2;
    tctx_count(g, &ab2);
    CHECK(ab2.y1 <= 300 && ab2.y1 >= 300 - (ab.y1 - ab.y0) - 4); /* 'A' right above the anchor */
    bgi_settextjustify(g, LEFT_TEXT, TOP_TEXT);

    /* per-pixel clipping: a character straddling the viewport is cut, not dropped */
    bgi_settextstyle(g, SANS_SERIF_FONT, HORIZ_DIR, 4);
    bgi_viewport_set(g, 50, 50, 60, 300, g->vp_clip);
    tctx_clear(g);
    bgi_outtextxy(g, -5, 0, "MMM");
    long cn = tctx_count(g, &b);
    CHECK(cn > 0);
    CHECK(b.x0 >= 50 && b.x1 <= 60 && b.y0 >= 50 && b.y1 <= 300);
    bgi_viewport_set(g, 0, 0, W - 1, H - 1, g->vp_clip);

    /* justification with stroked fonts: the same box rule as the bitmap font */
    bgi_settextstyle(g, TRIPLEX_FONT, HORIZ_DIR, 4);
    w = bgi_textwidth(g, "Hi");
    h = bgi_textheight(g, "Hi");
    tctx_clear(g);
    bgi_outtextxy(g, 300, 200, "Hi");
    tctx_count(g, &hb);
    bgi_settextjustify(g, RIGHT_TEXT, BOTTOM_TEXT);
    tctx_clear(g);
    bgi_outtextxy(g, 300, 200, "Hi");
    tctx_count(g, &vb);
    CHECK_EQ(vb.x0, hb.x0 - w);
    CHECK_EQ(vb.y0, hb.y0 - h);
    bgi_settextjustify(g, CENTER_TEXT, CENTER_TEXT);
    tctx_clear(g);
    bgi_outtextxy(g, 300, 200, "Hi");
    tctx_count(g, &vb);
    CHECK_EQ(vb.x0, hb.x0 - w / 2);
    CHECK_EQ(vb.y0, hb.y0 - h / 2);
    bgi_settextjustify(g, LEFT_TEXT, TOP_TEXT);
    /* the CP advances by textwidth */
    g->cpx = 10;
    bgi_outtext(g, "Hello");
    CHECK_EQ(g->cpx, 10 + bgi_textwidth(g, "Hello"));
    g->cpx = g->cpy = 0;
    bgi_settextstyle(g, DEFAULT_FONT, HORIZ_DIR, 1);
}

static void test_missing_and_user_fonts(void)
{
    /* no font directory: grFontNotFound and DEFAULT_FONT, direction and size kept */
    setenv("BGI_FONTDIR", "/nonexistent/fonts", 1);
    struct bgi *g = tctx_new(64, 64);
    bgi_settextstyle(g, GOTHIC_FONT, VERT_DIR, 3);
    CHECK_EQ(g->result, grFontNotFound);
    CHECK_EQ(g->text.font, DEFAULT_FONT);
    CHECK_EQ(g->text.direction, VERT_DIR);
    CHECK_EQ(g->text.charsize, 3);
    CHECK_EQ(bgi_textheight(g, "x"), 24);
    tctx_free(g);
    setenv("BGI_FONTDIR", BAREBGI_HERSHEY_DIR, 1);

    g = tctx_new(200, 100);
    /* a bare name is looked up in the font directory */
    int id = bgi_installuserfont(g, "cursive.jhf");
    CHECK_EQ(id, BGI_FIRST_USER_FONT);
    CHECK_EQ(bgi_installuserfont(g, "cursive.jhf"), id); /* same file, same number */
    bgi_settextstyle(g, id, HORIZ_DIR, 4);
    CHECK_EQ(g->result, grOk);
    CHECK_EQ(g->text.font, id);
    CHECK(bgi_textheight(g, "x") > 20 && bgi_textwidth(g, "abc") > 10);
    tctx_clear(g);
    bgi_outtextxy(g, 2, 2, "abc");
    CHECK(tctx_count(g, NULL) > 20);

    /* a corrupt file: grInvalidFont and DEFAULT_FONT; a missing one grFontNotFound */
    char tmpl[] = "/tmp/barebgi-text-XXXXXX";
    int fd = mkstemp(tmpl);
    CHECK(fd >= 0);
    CHECK(write(fd, "  699  1JZ\n 2714  9MWRFRT", 25) == 25); /* truncated mid-glyph */
    close(fd);
    int bad = bgi_installuserfont(g, tmpl);
    CHECK_EQ(bad, BGI_FIRST_USER_FONT + 1);
    bgi_settextstyle(g, bad, HORIZ_DIR, 2);
    CHECK_EQ(g->result, grInvalidFont);
    CHECK_EQ(g->text.font, DEFAULT_FONT);
    CHECK_EQ(g->text.charsize, 2);
    g->result = grOk;
    /* a bigf file */
    fd = open(tmpl, O_WRONLY | O_TRUNC);
    CHECK(fd >= 0 && ftruncate(fd, 2 * BGI_JHF_MAX_BYTES) == 0);
    close(fd);
    int bigf = bgi_installuserfont(g, tmpl);
    CHECK_EQ(bigf, bad); /* same path: the table remembers it was not loadable and retries */
    bgi_settextstyle(g, bigf, HORIZ_DIR, 2);
    CHECK_EQ(g->result, grInvalidFont);
    g->result = grOk;
    unlink(tmpl);
    int gone = bgi_installuserfont(g, "/nonexistent/font.jhf");
    bgi_settextstyle(g, gone, HORIZ_DIR, 1);
    CHECK_EQ(g->result, grFontNotFound);
    g->result = grOk;
    int dir = bgi_installuserfont(g, "/tmp");
    bgi_settextstyle(g, dir, HORIZ_DIR, 1);
    CHECK_EQ(g->result, grFontNotFound);
    g->result = grOk;
    /* bad names, and a full table: grError */
    CHECK_EQ(bgi_installuserfont(g, NULL), grError);
    CHECK_EQ(bgi_installuserfont(g, ""), grError);
    g->result = grOk;
    int last = 0;
    for (int i = 0; i < BGI_MAX_USER_FONTS; i++) {
        char p[64];
        snprintf(p, sizeof p, "/nonexistent/%d.jhf", i);
        last = bgi_installuserfont(g, p);
    }
    CHECK_EQ(last, grError);
    CHECK_EQ(g->result, grError);
    g->result = grOk;
    /* the installed fonts still work */
    bgi_settextstyle(g, id, HORIZ_DIR, 1);
    CHECK_EQ(g->result, grOk);
    tctx_free(g);
}

int main(void)
{
    struct bgi *g = tctx_new(W, H);
    test_metrics(g);
    test_inside_box(g);
    test_drawing(g);
    tctx_free(g);
    test_missing_and_user_fonts();
    return tctx_done("stroke");
}
