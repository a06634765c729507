/*
 * test-cursor.c - the mouse cursor overlay of the present path, byte for
 * byte: the shape (black 'X', white '.', ' ' showing the page) at its hot
 * spot, scaled like the page, clipped at the page's edges; the page's cells
 * never written; the old place shows the page again after a move or a hide,
 * with nothing but the cursor's rectangles converted.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "graphics.h"
#include "display/convert.h"
#include "display/cursor.h"
#include "input/input.h"
#include "check.h"
#include "refpix.h"

/* What logical pixel (lx, ly) must show: the shape over the page. */
static uint32_t want_rgb(const bgi_canvas *page, const uint32_t *lut, bool shown, int cx, int cy,
                         int lx, int ly)
{
    if (shown && lx >= cx && ly >= cy && lx < cx + BGI_CURSOR_W && ly < cy + BGI_CURSOR_H) {
        char c = bgi_cursor_shape[ly - cy][lx - cx];
        if (c == 'X')
            return 0x000000;
        if (c == '.')
            return 0xffffff;
    }
    return cell_rgb(bgi_canvas_get(page, lx, ly), lut);
}

/* Every byte of the device: black letterbox, the page, the cursor. */
static int compare(const bgi_converter *cv, const bgi_canvas *page, const uint32_t *lut,
                   bool shown, int cx, int cy, const char *what)
{
    const bgi_surface *s = &cv->dst;
    int bpp = bgi_pixfmt_bytes(s->fmt), sc = cv->scale, bad = 0;
    for (int y = 0; y < s->h; y++)
        for (int x = 0; x < s->w; x++) {
            uint8_t want[4] = { 0, 0, 0, 0 };
            int lx = x - cv->ox, ly = y - cv->oy;
            if (lx >= 0 && ly >= 0 && lx < cv->lw * sc && ly < cv->lh * sc)
                ref_bytes(s->fmt, want_rgb(page, lut, shown, cx, cy, lx / sc, ly / sc), want);
            const uint8_t *got = s->base + (size_t)y * s->pitch + (size_t)x * (size_t)bpp;
            if (memcmp(got, want, (size_t)bpp) != 0 && bad++ < 3)
                CHECK(0, "%s %s scale %d: device pixel %d,%d (logical %d,%d) differs", what,
                      bgi_pixfmt_name(s->fmt), sc, x, y, lx / sc, ly / sc);
        }
    return bad;
}

static bool contains(bgi_rect outer, bgi_rect in)
{
    return in.x0 >= outer.x0 && in.y0 >= outer.y0 && in.x1 <= outer.x1 && in.y1 <= outer.y1;
}

static void run(bgi_pixfmt f, int scale, const uint32_t *lut)
{
    enum { LW = 40, LH = 30 };
    int bpp = bgi_pixfmt_bytes(f);
    int dw = LW * scale + 7, dh = LH * scale + 4;
    size_t pitch = (size_t)dw * (size_t)bpp + 5;
    uint8_t *fb = malloc(pitch * (size_t)dh);
    memset(fb, 0xa5, pitch * (size_t)dh);
    bgi_canvas page, copy;
    bgi_canvas_init(&page, LW, LH);
    bgi_canvas_init(&copy, LW, LH);
    fill_page(&page, (uint32_t)scale);
    bgi_surface s = { fb, pitch, dw, dh, f };
    bgi_converter cv;
    CHECK(bgi_converter_init(&cv, &s, LW, LH, scale) == 0, "init");
    bgi_convert_borders(&cv);
    bgi_rect all = { 0, 0, LW - 1, LH - 1 };
    bgi_cursor_drawn cur = { false, 0, 0 };
    size_t cells = bgi_canvas_cell_size(&page) * (size_t)page.stride * (size_t)LH;
    CHECK(bgi_canvas_fit(&copy, page.wide ? BAREBGI_RGB_FLAG : 0), "copy canvas as wide as the page");
    memcpy(bgi_canvas_row_bytes(&copy, 0), bgi_canvas_row_bytes(&page, 0), cells);

    /* the whole page with the cursor at 5,4 */
    bgi_convert_with_cursor(&cv, &page, lut, all, &cur, true, 5, 4);
    compare(&cv, &page, lut, true, 5, 4, "first present");
    CHECK(memcmp(bgi_canvas_row_bytes(&copy, 0), bgi_canvas_row_bytes(&page, 0), cells) == 0, "page cells written by the overlay");

    /* a move, nothing drawn: only the two cursor rectangles are converted */
    memset(cv.dlut, 0, sizeof cv.dlut); /* stale device colours, marked so: rebuilt from lut */
    cv.dlut_ok = false;
    bgi_rect t = bgi_convert_with_cursor(&cv, &page, lut, bgi_rect_empty(), &cur, true, 20, 10);
    compare(&cv, &page, lut, true, 20, 10, "after a move");
    CHECK(contains(t, bgi_cursor_rect(5, 4)) && contains(t, bgi_cursor_rect(20, 10)) &&
              (t.x1 - t.x0 + 1) * (t.y1 - t.y0 + 1) <= (20 - 5 + BGI_CURSOR_W) * (10 - 4 + BGI_CURSOR_H),
          "changed rect %d,%d-%d,%d", t.x0, t.y0, t.x1, t.y1);

    /* the page changes under the cursor: the cursor stays on top */
    for (int y = 12; y < 16; y++)
        for (int x = 18; x < 26; x++)
            bgi_canvas_store(&page, x, y, (bgi_cell)(BAREBGI_RGB_FLAG | 0x123456));
    bgi_convert_with_cursor(&cv, &page, lut, (bgi_rect){ 18, 12, 25, 15 }, &cur, true, 20, 10);
    compare(&cv, &page, lut, true, 20, 10, "damage under the cursor");

    /* damage elsewhere while the cursor moves to the corner (clipped there) */
    bgi_canvas_store(&page, 30, 1, 3);
    bgi_convert_with_cursor(&cv, &page, lut, (bgi_rect){ 30, 1, 30, 1 }, &cur, true, LW - 3, LH - 2);
    compare(&cv, &page, lut, true, LW - 3, LH - 2, "clipped at the corner");

    /* hidden: the page comes back */
    bgi_convert_with_cursor(&cv, &page, lut, bgi_rect_empty(), &cur, false, LW - 3, LH - 2);
    compare(&cv, &page, lut, false, 0, 0, "hidden");
    CHECK(!cur.shown, "cursor state after hiding");

    bgi_converter_free(&cv);
    bgi_canvas_free(&page);
    bgi_canvas_free(&copy);
    free(fb);
}

int main(void)
{
    uint32_t lut[256];
    for (int i = 0; i < 256; i++)
        lut[i] = (uint32_t)(i * 0x010203u + 0x405060u) & 0xffffff;
    for (size_t i = 0; i < sizeof all_formats / sizeof all_formats[0]; i++)
        for (int scale = 1; scale <= 3; scale++)
            run(all_formats[i], scale, lut);
    return check_result("test-cursor");
}
