/*
 * test_borland.c - two of Borland's reference examples through graphics.h
 * on the memory backend, measured by the metrics and by the pixels drawn:
 *  - setusercharsize: TRIPLEX_FONT at size 4, "Norm ", then
 *    setusercharsize(1, 3, 1, 1) "Short ", then (3, 1, 1, 1) "Wide" give
 *    three different widths at one height (the ratios act at once);
 *  - VERT_DIR with the default justification reads up from the anchor
 *    (the horizontal text turned counter-clockwise about the anchor).
 */
#include <string.h>

#include "barebgi.h"
#include "graphics.h"
#include "tctx.h"
#include "text/font8x8.h"

/* Bounding box of the non-black pixels of the screen; false if none. */
static bool lit_box(int *x0, int *y0, int *x1, int *y1)
{
    bool any = false;
    for (int y = 0; y <= getmaxy(); y++)
        for (int x = 0; x <= getmaxx(); x++)
            if (getpixel(x, y) != BLACK) {
                if (!any || x < *x0)
                    *x0 = x;
                if (!any || x > *x1)
                    *x1 = x;
                if (!any || y < *y0)
                    *y0 = y;
                if (!any || y > *y1)
                    *y1 = y;
                any = true;
            }
    return any;
}

/* Width in pixels of what outtext draws for s at the CP (screen cleared first). */
static int drawn_width(const char *s)
{
    int x = getx(), y = gety();
    cleardevice();
    moveto(x, y);
    outtext(s);
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    if (!lit_box(&x0, &y0, &x1, &y1))
        return 0;
    return x1 - x0 + 1;
}

static void test_usercharsize(void)
{
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grOk);
    int h4 = textheight("W");
    int norm = textwidth("Wide"); /* the same word at each size, to compare */
    int norm_px = drawn_width("Wide");
    CHECK(norm > 20 && norm_px >= norm - 4 && norm_px <= norm + 2);

    /* the example itself: the CP advances by three different widths */
    cleardevice();
    moveto(0, getmaxy() / 2);
    outtext("Norm ");
    int x1 = getx();
    CHECK_EQ(x1, textwidth("Norm "));
    setusercharsize(1, 3, 1, 1);
    struct textsettingstype ts;
    gettextsettings(&ts);
    CHECK_EQ(ts.charsize, USER_CHAR_SIZE); /* Borland reports the user size from now on */
    CHECK_EQ(ts.font, TRIPLEX_FONT);
    outtext("Short ");
    int x2 = getx();
    setusercharsize(3, 1, 1, 1);
    outtext("Wide");
    int x3 = getx();
    CHECK(x1 > 0 && x2 > x1 && x3 > x2);
    tctx_png(bgi_current(), "borland_usercharsize");

    /* widths: 1/3 and 3 times the size-4 width (rounded once), same height */
    setusercharsize(1, 3, 1, 1);
    int narrow = textwidth("Wide"), narrow_px = drawn_width("Wide");
    CHECK_EQ(textheight("W"), h4);
    setusercharsize(3, 1, 1, 1);
    int wide = textwidth("Wide"), wide_px = drawn_width("Wide");
    CHECK_EQ(textheight("W"), h4);
    CHECK(narrow >= norm / 3 - 1 && narrow <= norm / 3 + 1);
    CHECK(wide >= 3 * norm - 1 && wide <= 3 * norm + 1);
    CHECK(narrow < norm && norm < wide);
    /* the pixels agree: three distinct drawn widths in the same proportions */
    CHECK(narrow_px < norm_px && norm_px < wide_px);
    CHECK(narrow_px >= narrow - 3 && narrow_px <= narrow + 2);
    CHECK(wide_px <= wide + 2);
    /* the glyphs' side bearings scale too: the ink is 1/3 and 3 times as wide */
    CHECK(narrow_px >= norm_px / 3 - 2 && narrow_px <= norm_px / 3 + 2);
    CHECK(wide_px >= 3 * norm_px - 4 && wide_px <= 3 * norm_px + 4);
    /* and the height of the letters does not change with the x ratio */
    int bx0 = 0, by0 = 0, bx1 = -1, by1 = -1;
    cleardevice();
    moveto(10, 100);
    outtext("H");
    lit_box(&bx0, &by0, &bx1, &by1);
    int hh = by1 - by0;
    setusercharsize(1, 3, 1, 1);
    cleardevice();
    moveto(10, 100);
    outtext("H");
    lit_box(&bx0, &by0, &bx1, &by1);
    CHECK_EQ(by1 - by0, hh);

    /* a y ratio scales textheight */
    setusercharsize(1, 1, 2, 1);
    CHECK_EQ(textheight("W"), 2 * h4);
    /* settextstyle with a size takes over again; with 0 the last ratios are kept */
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(textwidth("Wide"), norm);
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, USER_CHAR_SIZE);
    CHECK_EQ(textheight("W"), 2 * h4);
    /* DEFAULT_FONT is not scaled by ratios: its size stays */
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    setusercharsize(3, 1, 3, 1);
    gettextsettings(&ts);
    CHECK_EQ(ts.charsize, 2);
    CHECK_EQ(textwidth("ab"), 32);
    /* a bad ratio: grError, nothing changes */
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    setusercharsize(0, 1, 1, 1);
    CHECK_EQ(graphresult(), grError);
    gettextsettings(&ts);
    CHECK_EQ(ts.charsize, 4);
    CHECK_EQ(textwidth("Wide"), norm);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}

static void test_vertical_default(void)
{
    /* the default justification: LEFT_TEXT, TOP_TEXT */
    settextstyle(DEFAULT_FONT, VERT_DIR, 1);
    cleardevice();
    setcolor(WHITE);
    outtextxy(100, 200, "AB");
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    CHECK(lit_box(&x0, &y0, &x1, &y1));
    CHECK(x0 >= 100 && x1 <= 107 && y0 >= 185 && y1 <= 200); /* above the anchor, right of it */
    /* exact pixels: 'A' on rows 193..200 (the start, at the anchor), 'B' on 185..192 */
    int bad = 0;
    for (int k = 0; k < 2; k++) {
        const uint8_t *gl = bgi_font8x8[k == 0 ? 'A' : 'B'];
        int top = k == 0 ? 193 : 185;
        for (int y = 0; y < 8; y++)
            for (int x = 0; x < 8; x++) {
                bool on = (gl[x] & (0x80 >> (7 - y))) != 0;
                if ((getpixel(100 + x, top + y) == WHITE) != on)
                    bad++;
            }
    }
    CHECK_EQ(bad, 0);
    /* nothing below the anchor row */
    int below = 0;
    for (int y = 201; y <= getmaxy(); y++)
        for (int x = 0; x <= getmaxx(); x++)
            below += getpixel(x, y) != BLACK;
    CHECK_EQ(below, 0);

    /* stroked: TRIPLEX at size 4 stands above the anchor too, textheight wide */
    settextstyle(TRIPLEX_FONT, VERT_DIR, 4);
    int w = textwidth("Vertical"), h = textheight("Vertical");
    cleardevice();
    outtextxy(300, 400, "Vertical");
    CHECK(lit_box(&x0, &y0, &x1, &y1));
    CHECK(y1 <= 401 && y0 >= 400 - w - 1 && y1 - y0 >= w - 8); /* about w tall, ending at the anchor */
    CHECK(x0 >= 300 - 2 && x1 <= 300 + h + 2);
    tctx_png(bgi_current(), "borland_vertical");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}

int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    CHECK_EQ(graphresult(), grOk);
    test_usercharsize();
    test_vertical_default();
    closegraph();
    return tctx_done("borland");
}
