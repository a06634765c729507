/*
 * The rows' true-colour marks (src/canvas/canvas.h): a present converts a
 * marked row without telling true colours from indices, so a mark left on
 * a row that holds one index shows a wrong colour there. Every kind of
 * writer is called, with true colours and indices, in every write mode,
 * on pages whose rows are marked; after each call every marked row must
 * hold true colours only, and the page converted (with the marks) must
 * show what its cells say. The writes that should set or keep marks must
 * do so, or the fast path is dead and nothing here would say it.
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bgi/ctx.h"
#include "bgi/internal.h"
#include "check.h"
#include "display/convert.h"
#include "graphics.h"
#include "../display/refpix.h"

static bgi_canvas *active(void) { return &bgi_current()->pages[bgi_current()->active]; }

static int marked_rows(const bgi_canvas *c)
{
    int n = 0;
    for (int y = 0; y < c->h; y++)
        n += bgi_canvas_row_rgb(c, y);
    return n;
}

/* The rule: a marked row holds true colours only. Returns the first row
 * that breaks it, or -1. */
static int broken_row(const bgi_canvas *c)
{
    for (int y = 0; y < c->h; y++) {
        if (!bgi_canvas_row_rgb(c, y))
            continue;
        for (int x = 0; x < c->w; x++)
            if (!(bgi_canvas_get(c, x, y) & BAREBGI_RGB_FLAG))
                return y;
    }
    return -1;
}

static uint32_t lcg = 2026;
static int rnd(int lo, int hi)
{
    lcg = lcg * 1664525u + 1013904223u;
    return lo + (int)((lcg >> 8) % (uint32_t)(hi - lo + 1));
}
static int any_color(void)
{
    return rnd(0, 2) ? COLOR(rnd(0, 255), rnd(0, 255), rnd(0, 255)) : rnd(0, 15);
}

/* What the converter makes of the page, with its marks, against each
 * cell's own colour, in XRGB8888 and RGB565 at scale 1 (every instruction
 * set this CPU has; test-convert covers the scales and formats). */
static void check_converted(const char *after)
{
    struct bgi *g = bgi_current();
    const bgi_canvas *page = &g->pages[g->visual];
    const uint32_t *lut = bgi_palette_lut(g);
    int w = page->w, h = page->h;
    static const bgi_pixfmt fmts[] = { BGI_PIX_XRGB8888, BGI_PIX_RGB565 };
    for (int isa = 0; isa < bgi_convert_isa_count(); isa++)
        for (int f = 0; f < 2; f++) {
            int bpp = bgi_pixfmt_bytes(fmts[f]);
            bgi_surface s = { malloc((size_t)w * (size_t)h * (size_t)bpp), (size_t)w * (size_t)bpp,
                              w, h, fmts[f] };
            bgi_converter cv;
            if (bgi_converter_init(&cv, &s, w, h, 1) < 0 || !bgi_converter_use_isa(&cv, isa)) {
                bgi_converter_free(&cv);
                free(s.base);
                continue;
            }
            bgi_convert(&cv, page, lut, (bgi_rect){ 0, 0, w - 1, h - 1 });
            int bad = 0;
            for (int y = 0; y < h && !bad; y++)
                for (int x = 0; x < w && !bad; x++) {
                    bgi_cell c = bgi_canvas_get(page, x, y);
                    uint8_t want[4];
                    ref_bytes(fmts[f], cell_rgb(c, lut), want);
                    const uint8_t *got = s.base + (size_t)y * s.pitch + (size_t)x * (size_t)bpp;
                    if (memcmp(got, want, (size_t)bpp) != 0) {
                        fprintf(stderr, "after %s: %s isa %d pixel %d,%d is not cell %08x's colour %06x\n",
                                after, bgi_pixfmt_name(fmts[f]), isa, x, y, c, cell_rgb(c, lut));
                        bad = 1;
                    }
                }
            check_failures += bad;
            bgi_converter_free(&cv);
            free(s.base);
        }
}

/* The writes that set and keep marks, one by one. */
static void marks_set_and_kept(void)
{
    bgi_canvas *c = active();
    setbkcolor(COLOR(10, 20, 30));
    cleardevice();
    CHECK_EQ(marked_rows(c), c->h); /* a clear to a true colour marks every row */

    putpixel(5, 7, COLOR(1, 2, 3));
    CHECK(bgi_canvas_row_rgb(c, 7)); /* a true colour keeps the mark */
    putpixel(5, 7, YELLOW);
    CHECK(!bgi_canvas_row_rgb(c, 7)); /* an index drops it */
    CHECK(bgi_canvas_row_rgb(c, 6) && bgi_canvas_row_rgb(c, 8)); /* and only that row's */

    setcolor(COLOR(200, 0, 0));
    line(-5, 7, 700, 7); /* a solid thin line across the page */
    CHECK(bgi_canvas_row_rgb(c, 7));
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, 20, 639, 29);
    CHECK(!bgi_canvas_row_rgb(c, 20) && !bgi_canvas_row_rgb(c, 29) && bgi_canvas_row_rgb(c, 30));
    setfillstyle(SOLID_FILL, COLOR(0, 200, 0));
    bar(-10, 15, 650, 25); /* a bar across the page in one true colour marks its rows */
    CHECK(bgi_canvas_row_rgb(c, 20) && bgi_canvas_row_rgb(c, 25) && !bgi_canvas_row_rgb(c, 26));
    bar(1, 26, 639, 29); /* not from the left edge: true colours all, but unmarked */
    CHECK(!bgi_canvas_row_rgb(c, 26));

    setwritemode(XOR_PUT); /* a true colour XOR a true colour is an index */
    line(0, 40, 10, 40);
    CHECK(!bgi_canvas_row_rgb(c, 40));
    CHECK(!(bgi_canvas_get(c, 3, 40) & BAREBGI_RGB_FLAG));
    setwritemode(COPY_PUT);

    setcolor(COLOR(1, 1, 1));
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    outtextxy(0, 50, "kept");
    CHECK(bgi_canvas_row_rgb(c, 52));
    setcolor(WHITE);
    outtextxy(0, 60, "dropped");
    CHECK(!bgi_canvas_row_rgb(c, 62));

    setfillstyle(HATCH_FILL, COLOR(9, 9, 9)); /* its 0-bits are index 0 */
    bar(-1, 70, 640, 75);
    CHECK(!bgi_canvas_row_rgb(c, 72));

    /* images: a copy of true colours keeps the rows' marks, of an index
     * drops them; any other op on a true colour gives one */
    void *img = malloc(imagesize(0, 0, 49, 9));
    getimage(100, 20, 149, 29, img); /* rows 20-25 green, 26-29 marked no more */
    putimage(300, 0, img, COPY_PUT); /* onto rows 0-9: row 7 is the red line */
    CHECK(bgi_canvas_row_rgb(c, 0) && bgi_canvas_row_rgb(c, 9));
    putimage(300, 3, img, XOR_PUT);
    putimage(300, 3, img, NOT_PUT);
    CHECK(bgi_canvas_row_rgb(c, 3) && bgi_canvas_row_rgb(c, 12));
    putpixel(120, 22, GREEN);
    getimage(100, 20, 149, 29, img);
    putimage(300, 0, img, COPY_PUT); /* row 2 gets the index */
    CHECK(!bgi_canvas_row_rgb(c, 2) && bgi_canvas_row_rgb(c, 1) && bgi_canvas_row_rgb(c, 3));
    putpixel(120, 22, COLOR(0, 200, 0));
    free(img);
    CHECK(broken_row(c) < 0);

    putpixel(0, 90, RED); /* row 90: an index, then true colours all over, in two halves */
    setcolor(COLOR(5, 6, 7));
    line(0, 90, 300, 90);
    line(301, 90, 639, 90);
    CHECK(!bgi_canvas_row_rgb(c, 90));
    setfillstyle(SOLID_FILL, COLOR(3, 3, 3)); /* rows 100-109 likewise */
    bar(0, 100, 639, 109);
    putpixel(10, 105, RED);
    putpixel(10, 105, COLOR(3, 3, 3));
    CHECK(!bgi_canvas_row_rgb(c, 105));
    CHECK(bgi_canvas_row_rgb(c, 104));
    /* a present of part of the rows does not learn them (it saw only part) */
    bgi_surface s = { malloc(640 * 480 * 4), 640 * 4, 640, 480, BGI_PIX_XRGB8888 };
    bgi_converter cv;
    CHECK_EQ(bgi_converter_init(&cv, &s, 640, 480, 1), 0);
    bgi_convert(&cv, c, bgi_palette_lut(bgi_current()), (bgi_rect){ 1, 80, 639, 110 });
    bgi_convert(&cv, c, bgi_palette_lut(bgi_current()), (bgi_rect){ 0, 80, 600, 110 });
    CHECK(!bgi_canvas_row_rgb(c, 90) && !bgi_canvas_row_rgb(c, 105));
    bgi_convert(&cv, c, bgi_palette_lut(bgi_current()), (bgi_rect){ 0, 80, 639, 110 });
    CHECK(bgi_canvas_row_rgb(c, 90) && bgi_canvas_row_rgb(c, 105)); /* the whole rows: learnt */
    CHECK(!bgi_canvas_row_rgb(c, 80) || broken_row(c) < 0);
    bgi_converter_free(&cv);
    free(s.base);
    CHECK(broken_row(c) < 0);
    check_converted("the single writes");

    setbkcolor(BLACK);
    cleardevice(); /* to an index: a page of bytes, nothing marked */
    CHECK(!c->wide && marked_rows(c) == 0);
}

static void random_call(void)
{
    static const char pat[8] = { 0x11, 0x22, 0x44, (char)0x88, 0x7F, 0x3E, 0x1C, 0x08 };
    int x = rnd(-50, 690), y = rnd(-50, 530), x2 = rnd(-50, 690), y2 = rnd(-50, 530);
    int r = rnd(0, 150);
    setcolor(any_color());
    setwritemode(rnd(0, 1) ? XOR_PUT : COPY_PUT);
    setlinestyle(rnd(0, 3) ? SOLID_LINE : rnd(1, 4), 0x3C5A, rnd(0, 3) ? NORM_WIDTH : THICK_WIDTH);
    if (rnd(0, 5) == 0)
        setfillpattern(pat, any_color());
    else
        setfillstyle(rnd(0, 3) ? SOLID_FILL : rnd(0, 11), any_color());
    if (rnd(0, 9) == 0)
        setviewport(rnd(0, 100), rnd(0, 100), rnd(300, 639), rnd(300, 479), rnd(0, 1));
    else
        setviewport(0, 0, 639, 479, 1);
    switch (rnd(0, 19)) {
    case 0: line(x, y, x2, y2); break;
    case 1: line(rnd(-20, 0), y, rnd(639, 660), y); break; /* across the page */
    case 2: bar(rnd(-20, 0), y, rnd(639, 660), y2); break;
    case 3: bar(x, y, x2, y2); break;
    case 4: putpixel(x, y, any_color()); break;
    case 5: rectangle(x, y, x2, y2); break;
    case 6: circle(x, y, r); break;
    case 7: arc(x, y, rnd(0, 359), rnd(0, 720), r); break;
    case 8: fillellipse(x, y, r, rnd(0, 100)); break;
    case 9: pieslice(x, y, rnd(0, 359), rnd(0, 720), r); break;
    case 10: {
        int pts[10];
        for (int k = 0; k < 10; k++)
            pts[k] = k % 2 ? rnd(-50, 530) : rnd(-50, 690);
        if (rnd(0, 1))
            fillpoly(5, pts);
        else
            drawpoly(5, pts);
        break;
    }
    case 11: floodfill(rnd(0, 639), rnd(0, 479), any_color()); break;
    case 12:
        settextstyle(rnd(0, 2) ? DEFAULT_FONT : TRIPLEX_FONT, rnd(0, 1), rnd(1, 4));
        outtextxy(x, y, "Lab 7");
        break;
    case 13: clearviewport(); break;
    case 14: {
        int w = rnd(1, 200), h = rnd(1, 60);
        void *img = malloc(imagesize(0, 0, w - 1, h - 1));
        getimage(x, y, x + w - 1, y + h - 1, img);
        putimage(rnd(-20, 0), y2, img, rnd(COPY_PUT, NOT_PUT));
        free(img);
        break;
    }
    case 15: bar3d(x, y, x2, y2, rnd(0, 20), rnd(0, 1)); break;
    case 16: sector(x, y, rnd(0, 359), rnd(0, 720), r, rnd(0, 100)); break;
    case 17: ellipse(x, y, rnd(0, 359), rnd(0, 720), r, rnd(0, 100)); break;
    case 18: /* a new background: marks every row, or makes the page bytes */
        if (rnd(0, 3) == 0) {
            setbkcolor(rnd(0, 3) ? COLOR(rnd(0, 255), 40, 50) : BLACK);
            cleardevice();
        }
        break;
    default: putpixel(x, y, COLOR(x & 255, y & 255, 7)); break;
    }
}

/* Calls of every kind with pseudo-random arguments (own LCG), the rule
 * checked after each one: a broken mark is caught by the call that broke
 * it. Asserts too that marks existed on many of the steps. */
static void random_calls(void)
{
    setbkcolor(COLOR(30, 60, 90));
    cleardevice();
    long marked = 0, wide_steps = 0;
    int broken = 0;
    for (int i = 0; i < 4000 && broken < 3; i++) {
        random_call();
        const bgi_canvas *c = active();
        int b = broken_row(c);
        if (b >= 0) {
            fprintf(stderr, "call %d: row %d is marked and holds an index\n", i, b);
            broken++;
            check_failures++;
        }
        if (c->wide) {
            wide_steps++;
            marked += marked_rows(c);
        }
        if (i % 50 == 49) /* which also marks the whole rows it finds all true colours */
            check_converted("random calls");
    }
    setviewport(0, 0, 639, 479, 1);
    CHECK(wide_steps > 1000);
    CHECK(marked > 1000L * 40); /* rows stay marked through many of the steps */
}

int main(void)
{
    int gd = VGA, gm = VGAHI;
    initgraph(&gd, &gm, "");
    CHECK_EQ(graphresult(), grOk);
    marks_set_and_kept();
    random_calls();
    closegraph();
    CHECK_DONE();
}
