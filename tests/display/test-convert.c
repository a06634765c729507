/*
 * test-convert.c - the shared present path, byte for byte: every pixel
 * format, scales 1..4, odd pitches, centring and letterbox borders, dirty
 * sub-rectangles (nothing outside them written), true-colour cells, byte
 * cells of 16- and 256-colour pages (both byte paths, runs of every length
 * from odd starts, repaint after a palette change), cells of 32-bit pages
 * by the kinds the converter tells apart (rows all true colour, all small
 * indices, groups of each and of mixed cells, the same runs and repaints),
 * and cropping when the device is smaller than the page. Built twice: with
 * the library's converter (on x86-64 the clone this CPU picks) and with
 * convert.c compiled -DBGI_PORTABLE (the baseline loops ARM runs).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "graphics.h"
#include "display/convert.h"
#include "check.h"
#include "refpix.h"

#define SENTINEL 0xa5

static void test_known_bytes(void)
{
    /* A few values written out in full, so the reference itself is checked. */
    uint8_t b[4];
    CHECK(bgi_pixfmt_pack(BGI_PIX_XRGB8888, 0x123456) == 0x123456, "xrgb");
    CHECK(bgi_pixfmt_pack(BGI_PIX_XBGR8888, 0x123456) == 0x563412, "xbgr");
    CHECK(bgi_pixfmt_pack(BGI_PIX_RGB565, 0xff0000) == 0xf800, "565 red");
    CHECK(bgi_pixfmt_pack(BGI_PIX_RGB565, 0x00ff00) == 0x07e0, "565 green");
    CHECK(bgi_pixfmt_pack(BGI_PIX_RGB565, 0x0000ff) == 0x001f, "565 blue");
    CHECK(bgi_pixfmt_pack(BGI_PIX_BGR565, 0xff0000) == 0x001f, "bgr565 red");
    CHECK(bgi_pixfmt_pack(BGI_PIX_RGB565, 0xa8a8a8) == 0xad55, "565 light grey");
    ref_bytes(BGI_PIX_RGB888, 0x123456, b);
    CHECK(b[0] == 0x56 && b[1] == 0x34 && b[2] == 0x12, "rgb888 bytes");
    for (size_t i = 0; i < sizeof all_formats / sizeof all_formats[0]; i++) {
        bgi_pixfmt f = all_formats[i];
        for (uint32_t rgb = 0; rgb < 0x1000000; rgb += 0x010307) {
            uint8_t want[4];
            int n = ref_bytes(f, rgb, want);
            uint32_t v = bgi_pixfmt_pack(f, rgb);
            CHECK(n == bgi_pixfmt_bytes(f) && memcmp(&v, want, (size_t)n) == 0,
                  "%s pack %06x", bgi_pixfmt_name(f), rgb);
        }
    }
}

static void test_bitfields(void)
{
    CHECK(bgi_pixfmt_from_bitfields(32, 16, 8, 8, 8, 0, 8) == BGI_PIX_XRGB8888, "32 rgb");
    CHECK(bgi_pixfmt_from_bitfields(32, 0, 8, 8, 8, 16, 8) == BGI_PIX_XBGR8888, "32 bgr");
    CHECK(bgi_pixfmt_from_bitfields(24, 16, 8, 8, 8, 0, 8) == BGI_PIX_RGB888, "24 rgb");
    CHECK(bgi_pixfmt_from_bitfields(24, 0, 8, 8, 8, 16, 8) == BGI_PIX_BGR888, "24 bgr");
    CHECK(bgi_pixfmt_from_bitfields(16, 11, 5, 5, 6, 0, 5) == BGI_PIX_RGB565, "565");
    CHECK(bgi_pixfmt_from_bitfields(16, 0, 5, 5, 6, 11, 5) == BGI_PIX_BGR565, "bgr565");
    CHECK(bgi_pixfmt_from_bitfields(16, 10, 5, 5, 5, 0, 5) == BGI_PIX_NONE, "555 refused");
    CHECK(bgi_pixfmt_from_bitfields(8, 0, 8, 0, 8, 0, 8) == BGI_PIX_NONE, "8 bit refused");
    CHECK(bgi_pixfmt_from_bitfields(32, 24, 8, 16, 8, 8, 8) == BGI_PIX_NONE, "RGBX refused");
}

static void test_fit(void)
{
    CHECK(bgi_fit_scale(640, 480, 1280, 800) == 1, "1280x800");
    CHECK(bgi_fit_scale(640, 480, 1280, 960) == 2, "1280x960");
    CHECK(bgi_fit_scale(640, 480, 1920, 1080) == 2, "1080p");
    CHECK(bgi_fit_scale(640, 480, 3840, 2160) == 4, "4k");
    CHECK(bgi_fit_scale(640, 480, 320, 200) == 1, "smaller");
}

/* A page with distinct colours everywhere: indices and true colours mixed. */

/* Byte pages (never widened), as 16- and 256-colour programs leave them. */
enum page_kind { PAGE_WIDE, PAGE_16, PAGE_MIXED, PAGE_W_RGB, PAGE_W_16, PAGE_W_ROWS, PAGE_W_RUNS };
static bool kind_is_wide(enum page_kind k) { return k == PAGE_WIDE || k >= PAGE_W_RGB; }

static uint32_t hash(uint32_t v) { return (v * 2654435761u) >> 13; }

/*
 * PAGE_16: every cell < 16 (a 16-colour mode). PAGE_MIXED: rows of cells
 * < 16, rows with a single cell >= 16 at a position that moves from row to
 * row (so it falls in every place of an 8-cell word), and rows of any
 * index, so that one row takes both byte paths.
 */
static void fill_byte_page(bgi_canvas *c, enum page_kind kind, uint32_t seed)
{
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            uint32_t v = hash((uint32_t)(x * 7 + y * 131) + seed);
            if (kind == PAGE_16 || y % 3 == 0)
                v &= 15;
            else if (y % 3 == 1)
                v = x == (y * 5 + (int)seed) % c->w ? 16 + v % 240 : v & 15;
            else
                v &= 255;
            bgi_canvas_set(c, x, y, v);
        }
}

/*
 * Pages of 32-bit cells, for the row kinds the converter tells apart
 * (src/display/convert_row32.h: per group of 32 or 16 cells, all true
 * colour, all indices < 16, else cell by cell). PAGE_W_RGB: true colours only, some with the top bits set as NOT
 * writes leave them. PAGE_W_16: indices < 16 only, on a widened page.
 * PAGE_W_ROWS, by row: all true colour; all < 16; < 16 with one true colour
 * at a position that moves from row to row (every place of a group); < 16
 * with one index >= 16 moving likewise; < 16 with one index that has bits
 * above the low byte; any 32-bit value at all. PAGE_W_RUNS: every row runs
 * of one kind each (true colour, < 16, any value) of 15 to 65 cells, around
 * the group sizes, so that groups of every kind follow each other in every
 * order at every place (the converter has a loop per kind).
 */
static void fill_wide_page(bgi_canvas *c, enum page_kind kind, uint32_t seed)
{
    CHECK(bgi_canvas_widen(c) == 0, "widen");
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            uint32_t h = hash((uint32_t)(x * 7 + y * 131) + seed) * 2654435761u;
            uint32_t rgb = BAREBGI_RGB_FLAG | (h & 0xffffff);
            if (h % 7 == 0)
                rgb |= 0xf8000000u; /* what ~index leaves */
            uint32_t v, row = (uint32_t)y % 6;
            bool here = x == (y * 5 + (int)seed) % c->w;
            if (kind == PAGE_W_RUNS) {
                /* the run that x is in: lengths 15..17, 31..33, 47..49, 63..65 */
                uint32_t run = 0, at = 0, k;
                for (;;) {
                    k = hash(run * 977u + (uint32_t)y * 31u + seed);
                    uint32_t len = 16u * (1 + k % 4) + (k >> 8) % 3 - 1;
                    if ((uint32_t)x < at + len)
                        break;
                    at += len;
                    run++;
                }
                row = (k >> 16) % 3 == 0 ? 0 : (k >> 16) % 3 == 1 ? 1 : 5;
            }
            if (kind == PAGE_W_RGB || (kind >= PAGE_W_ROWS && row == 0))
                v = rgb;
            else if (kind == PAGE_W_16 || row == 1)
                v = h & 15;
            else if (row == 2)
                v = here ? rgb : h & 15;
            else if (row == 3)
                v = here ? 16 + h % 240 : h & 15;
            else if (row == 4)
                v = here ? (h & 0x03ffff00u) | (h & 15) : h & 15;
            else
                v = h;
            bgi_canvas_set(c, x, y, v);
        }
    /* Every other row of true colours only is marked so (canvas.h), as the
     * writers mark rows they fill whole: the converter goes through those
     * without its group test, and the others beside them with it. */
    for (int y = 0; y < c->h; y += 2) {
        bool all = true;
        for (int x = 0; x < c->w && all; x++)
            all = (bgi_canvas_get(c, x, y) & BAREBGI_RGB_FLAG) != 0;
        if (all)
            bgi_canvas_mark_rgb_rows(c, y, y, true);
    }
}

/*
 * Converts rectangle r of page onto a device of dw x dh (pitch padded by pad
 * bytes) pre-filled with SENTINEL, optionally drawing the borders first, and
 * checks every byte against the reference.
 */
/*
 * As run_case, on a page of the given kind; when before is not NULL, r is
 * first converted with the palette before (and a 1-cell rectangle with lut),
 * so that what is checked is a repaint by the same converter after a
 * palette change.
 */
/* The instruction set of the 32-bit-cell rows under test (an index for
 * bgi_converter_use_isa): every one this CPU has is tested in turn. */
static int isa;

static void run_page_case(enum page_kind kind, bgi_pixfmt f, int lw, int lh, int dw, int dh,
                          int pad, int scale, bgi_rect r, bool borders, const uint32_t *lut,
                          const uint32_t *before)
{
    int bpp = bgi_pixfmt_bytes(f);
    size_t pitch = (size_t)dw * (size_t)bpp + (size_t)pad;
    uint8_t *fb = malloc(pitch * (size_t)dh);
    memset(fb, SENTINEL, pitch * (size_t)dh);
    bgi_canvas page;
    bgi_canvas_init(&page, lw, lh);
    uint32_t seed = (uint32_t)(lw + dw + scale);
    if (kind == PAGE_WIDE)
        fill_page(&page, seed);
    else if (kind_is_wide(kind))
        fill_wide_page(&page, kind, seed);
    else
        fill_byte_page(&page, kind, seed);
    CHECK(page.wide == kind_is_wide(kind), "page kind %d", (int)kind);

    bgi_surface s = { fb, pitch, dw, dh, f };
    bgi_converter cv;
    int rc = bgi_converter_init(&cv, &s, lw, lh, scale);
    CHECK(rc == 0, "init %d", rc);
    if (rc)
        goto out;
    CHECK(bgi_converter_use_isa(&cv, isa) != NULL, "instruction set %d", isa);
    int sc = cv.scale;
    if (borders)
        bgi_convert_borders(&cv);
    if (before) {
        bgi_convert(&cv, &page, before, r);
        bgi_convert(&cv, &page, lut, (bgi_rect){ r.x0, r.y0, r.x0, r.y0 });
    }
    bgi_convert(&cv, &page, lut, r);

    bgi_rect pr = { 0, 0, lw - 1, lh - 1 };
    bgi_rect rr = bgi_rect_intersect(r, pr);
    int bad = 0;
    for (int y = 0; y < dh && bad < 5; y++) {
        for (size_t xb = 0; xb < pitch && bad < 5; xb++) {
            uint8_t got = fb[(size_t)y * pitch + xb];
            uint8_t want = SENTINEL;
            int x = (int)(xb / (size_t)bpp);
            if (x < dw) {
                int lx = x - cv.ox, ly = y - cv.oy;
                bool inside = lx >= 0 && ly >= 0 && lx < lw * sc && ly < lh * sc;
                lx = lx >= 0 ? lx / sc : -1;
                ly = ly >= 0 ? ly / sc : -1;
                if (inside && lx >= rr.x0 && lx <= rr.x1 && ly >= rr.y0 && ly <= rr.y1) {
                    uint8_t px[4];
                    ref_bytes(f, cell_rgb(bgi_canvas_get(&page, lx, ly), lut), px);
                    want = px[xb % (size_t)bpp];
                } else if (!inside && borders) {
                    want = 0;
                }
            }
            if (got != want) {
                bad++;
                CHECK(got == want,
                      "%s page %d%s %dx%d->%dx%d pad %d scale %d rect %d,%d-%d,%d borders %d: "
                      "byte %zu of row %d is %02x, want %02x",
                      bgi_pixfmt_name(f), (int)kind, before ? " repaint" : "", lw, lh, dw, dh,
                      pad, sc, r.x0, r.y0, r.x1, r.y1, borders, xb, y, got, want);
            }
        }
    }
    bgi_converter_free(&cv);
out:
    bgi_canvas_free(&page);
    free(fb);
}

static void run_case(bgi_pixfmt f, int lw, int lh, int dw, int dh, int pad, int scale,
                     bgi_rect r, bool borders, const uint32_t *lut)
{
    run_page_case(PAGE_WIDE, f, lw, lh, dw, dh, pad, scale, r, borders, lut, NULL);
}

/*
 * Byte pages: runs of every length 1..lw from several odd and even starts
 * (the 16-colour path goes 8 cells at a time, so these are words split at
 * every place plus tails of every length), scales 1..5 (5 has no pair
 * table), and a repaint after the 16 colours changed.
 */
static void test_page_kinds(const uint32_t *lut, const uint32_t *lut2, int first, int last,
                            int lw, const int *starts, size_t nstarts)
{
    for (size_t i = 0; i < sizeof all_formats / sizeof all_formats[0]; i++) {
        bgi_pixfmt f = all_formats[i];
        for (int scale = 1; scale <= 5; scale++) {
            int lh = 6;
            int dw = lw * scale + 3, dh = lh * scale + 1;
            bgi_rect all = { 0, 0, lw - 1, lh - 1 };
            for (int kind = first; kind <= last; kind++) {
                run_page_case(kind, f, lw, lh, dw, dh, 0, scale, all, true, lut, NULL);
                run_page_case(kind, f, lw, lh, dw, dh, 0, scale, all, true, lut, lut2);
                for (size_t k = 0; k < nstarts; k++)
                    for (int x1 = starts[k]; x1 < lw; x1++) {
                        bgi_rect r = { starts[k], 1, x1, 4 };
                        run_page_case(kind, f, lw, lh, dw, dh, 1, scale, r, false, lut, NULL);
                    }
                /* cropped: the device is narrower than the page */
                run_page_case(kind, f, lw, lh, lw - 11, dh, 2, 1, all, true, lut, NULL);
            }
        }
        run_page_case(first, f, 640, 480, 1280, 960, 0, 0, (bgi_rect){ 0, 0, 639, 479 }, true,
                      lut, lut2);
        run_page_case(last, f, 640, 480, 1280, 960, 0, 0, (bgi_rect){ 3, 1, 628, 477 }, false,
                      lut, NULL);
        run_page_case(last, f, 640, 480, 640, 480, 0, 1, (bgi_rect){ 0, 0, 639, 479 }, false,
                      lut, lut2);
    }
}

static void test_byte_pages(const uint32_t *lut, const uint32_t *lut2)
{
    static const int starts[] = { 0, 1, 3, 7, 8, 9, 14 }; /* around 8-cell words */
    test_page_kinds(lut, lut2, PAGE_16, PAGE_MIXED, 41, starts, 7);
}

/* 32-bit pages by group (of 32 cells with AVX2, else 16): rows long
 * enough for two groups of 32 and a tail, runs of every length from starts
 * on and around group edges. */
static void test_wide_kinds(const uint32_t *lut, const uint32_t *lut2)
{
    static const int starts[] = { 0, 1, 15, 33 }; /* around groups of 16 and 32 */
    test_page_kinds(lut, lut2, PAGE_W_RGB, PAGE_W_RUNS, 69, starts, 4);
}

static void test_exhaustive(const uint32_t *lut)
{
    for (size_t i = 0; i < sizeof all_formats / sizeof all_formats[0]; i++) {
        bgi_pixfmt f = all_formats[i];
        for (int scale = 1; scale <= 4; scale++) {
            int lw = 13, lh = 7;
            int dw = lw * scale + 5, dh = lh * scale + 3; /* odd letterbox on every side */
            bgi_rect all = { 0, 0, lw - 1, lh - 1 };
            run_case(f, lw, lh, dw, dh, 0, scale, all, true, lut);
            run_case(f, lw, lh, dw, dh, 6, scale, all, true, lut);
            run_case(f, lw, lh, dw, dh, 3, scale, all, false, lut);
            /* every sub-rectangle of a small page, without borders */
            for (int y0 = 0; y0 < lh; y0 += 2)
                for (int y1 = y0; y1 < lh; y1 += 3)
                    for (int x0 = 0; x0 < lw; x0 += 3)
                        for (int x1 = x0; x1 < lw; x1 += 4) {
                            bgi_rect r = { x0, y0, x1, y1 };
                            run_case(f, lw, lh, dw, dh, 2, scale, r, false, lut);
                        }
            /* rectangles reaching outside the page are clipped */
            bgi_rect big = { -5, -5, lw + 9, 3 };
            run_case(f, lw, lh, dw, dh, 0, scale, big, false, lut);
        }
        /* scale 0 = fit; too large a scale is reduced */
        bgi_rect all = { 0, 0, 9, 9 };
        run_case(f, 10, 10, 35, 31, 0, 0, all, true, lut);
        run_case(f, 10, 10, 35, 31, 0, 9, all, true, lut);
        /* a device smaller than the page shows its middle */
        run_case(f, 20, 16, 11, 9, 1, 1, (bgi_rect){ 0, 0, 19, 15 }, true, lut);
        run_case(f, 20, 16, 11, 9, 1, 1, (bgi_rect){ 6, 5, 8, 6 }, false, lut);
        /* the real sizes: 640x480 on 1280x800 (scale 1, letterbox) and 1280x960 */
        run_case(f, 640, 480, 1280, 800, 0, 0, (bgi_rect){ 0, 0, 639, 479 }, true, lut);
        run_case(f, 640, 480, 1280, 960, 64, 0, (bgi_rect){ 100, 50, 300, 51 }, false, lut);
    }
}

static void test_geometry(void)
{
    uint8_t fb[64 * 40 * 4];
    bgi_surface s = { fb, 64 * 4, 64, 40, BGI_PIX_XRGB8888 };
    bgi_converter cv;
    CHECK(bgi_converter_init(&cv, &s, 20, 12, 0) == 0, "init");
    CHECK(cv.scale == 3 && cv.ox == 2 && cv.oy == 2, "scale %d at %d,%d", cv.scale, cv.ox, cv.oy);
    bgi_rect d = bgi_convert_device_rect(&cv, (bgi_rect){ 1, 2, 3, 4 });
    CHECK(d.x0 == 5 && d.y0 == 8 && d.x1 == 13 && d.y1 == 16, "device rect %d,%d-%d,%d", d.x0,
          d.y0, d.x1, d.y1);
    bgi_converter_free(&cv);
    bgi_surface bad = { fb, 10, 64, 40, BGI_PIX_XRGB8888 };
    CHECK(bgi_converter_init(&cv, &bad, 20, 12, 0) < 0, "short pitch refused");
    bgi_surface none = { fb, 256, 64, 40, BGI_PIX_NONE };
    CHECK(bgi_converter_init(&cv, &none, 20, 12, 0) < 0, "no format refused");
}

/*
 * The marks a present learns (canvas.h): a whole row converted and found
 * all true colours is marked, a row with one index anywhere (in a group,
 * in the tail past the last group) or converted only in part is not; and
 * a marked row is then converted as before. Every format, scales 1-3 (the
 * 24-bit ones, cell by cell, neither learn nor use the marks).
 */
static void test_learning(const uint32_t *lut)
{
    for (size_t i = 0; i < sizeof all_formats / sizeof all_formats[0]; i++)
        for (int sc = 1; sc <= 3; sc++) {
            bgi_pixfmt f = all_formats[i];
            enum { LW = 69, LH = 7 };
            bgi_canvas page;
            bgi_canvas_init(&page, LW, LH);
            CHECK(bgi_canvas_widen(&page) == 0, "widen");
            for (int y = 0; y < LH; y++)
                for (int x = 0; x < LW; x++)
                    bgi_canvas_set(&page, x, y, BAREBGI_RGB_FLAG | hash((uint32_t)(x + 97 * y)));
            bgi_canvas_set(&page, LW - 1, 1, 7); /* in the tail (69 = 2 x 32 + 5, 4 x 16 + 5) */
            bgi_canvas_set(&page, 20, 2, 3);     /* in a group */
            bgi_canvas_set(&page, 40, 3, 300);   /* an index above 16 */
            for (int x = 0; x < 32; x++)         /* whole groups of small indices, then */
                bgi_canvas_set(&page, x, 6, (uint32_t)x & 15); /* true colours: round again */
            int bpp = bgi_pixfmt_bytes(f);
            size_t pitch = (size_t)LW * (size_t)sc * (size_t)bpp;
            uint8_t *fb = malloc(pitch * LH * (size_t)sc);
            bgi_surface s = { fb, pitch, LW * sc, LH * sc, f };
            bgi_converter cv;
            CHECK(bgi_converter_init(&cv, &s, LW, LH, sc) == 0, "init");
            CHECK(bgi_converter_use_isa(&cv, isa) != NULL, "instruction set %d", isa);
            bgi_convert(&cv, &page, lut, (bgi_rect){ 1, 0, LW - 1, LH - 1 }); /* in part */
            bgi_convert(&cv, &page, lut, (bgi_rect){ 0, 0, LW - 2, LH - 1 });
            for (int y = 0; y < LH; y++)
                CHECK(!bgi_canvas_row_rgb(&page, y), "%s: row %d learnt from part of it",
                      bgi_pixfmt_name(f), y);
            bgi_convert(&cv, &page, lut, (bgi_rect){ 0, 0, LW - 1, LH - 1 });
            for (int y = 0; y < LH; y++) {
                /* 24-bit rows go cell by cell */
                bool want = bpp != 3 && (y == 0 || y == 4 || y == 5);
                CHECK(bgi_canvas_row_rgb(&page, y) == want, "%s isa %d scale %d: row %d %s",
                      bgi_pixfmt_name(f), isa, sc, y,
                      want ? "not learnt" : "marked, and it holds an index");
            }
            memset(fb, SENTINEL, pitch * LH * (size_t)sc);
            bgi_convert(&cv, &page, lut, (bgi_rect){ 0, 0, LW - 1, LH - 1 }); /* with the marks */
            for (int y = 0; y < LH * sc; y++)
                for (int x = 0; x < LW * sc; x++) {
                    uint8_t px[4];
                    ref_bytes(f, cell_rgb(bgi_canvas_get(&page, x / sc, y / sc), lut), px);
                    CHECK(!memcmp(fb + (size_t)y * pitch + (size_t)x * (size_t)bpp, px,
                                  (size_t)bpp),
                          "%s isa %d scale %d: pixel %d,%d", bgi_pixfmt_name(f), isa, sc, x, y);
                }
            bgi_converter_free(&cv);
            bgi_canvas_free(&page);
            free(fb);
        }
}

int main(void)
{
    uint32_t lut[256], lut2[256];
    for (int i = 0; i < 256; i++) {
        lut[i] = ((uint32_t)i * 0x9e3779b1u) & 0xffffff;
        lut2[i] = i < 16 ? lut[(i + 5) & 15] ^ 0x102030 : lut[i];
    }
    test_known_bytes();
    test_bitfields();
    test_fit();
    test_geometry();
    test_byte_pages(lut, lut2);
    /* the cell-by-cell cases and the 32-bit pages, once per instruction set
     * of the row converters (byte pages do not use them) */
    int tested = 0;
    for (isa = 0; isa < bgi_convert_isa_count(); isa++) {
        bgi_surface s = { (uint8_t[4]){ 0 }, 4, 1, 1, BGI_PIX_XRGB8888 };
        bgi_converter cv;
        CHECK(bgi_converter_init(&cv, &s, 1, 1, 1) == 0, "init");
        const char *name = bgi_converter_use_isa(&cv, isa);
        bgi_converter_free(&cv);
        if (!name) {
            printf("instruction set %d: not on this CPU, not tested\n", isa);
            continue;
        }
        printf("instruction set %d: %s\n", isa, name);
        test_exhaustive(lut);
        test_wide_kinds(lut, lut2);
        test_learning(lut);
        tested++;
    }
    CHECK(tested > 0 && !bgi_converter_use_isa(&(bgi_converter){ 0 }, isa),
          "the baseline is always there, past the last there is none");
    return check_result("test-convert");
}
