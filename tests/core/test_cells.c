/*
 * The two cell widths of a page, seen through graphics.h: a page is byte
 * cells until a COLOR() needs more, then 32-bit cells holding the same
 * values; a whole-page clear makes it bytes again. Whatever the width,
 * every call must leave exactly the same values (getpixel) and the same
 * screen (bgi_visual_rgb): each scene below is drawn on a byte page and on
 * a page widened first, and the two are compared pixel by pixel.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bgi/ctx.h"
#include "check.h"
#include "graphics.h"

static bgi_canvas *page(int i) { return &bgi_current()->pages[i]; }

static unsigned *values(void)
{
    int w = getmaxx() + 1, h = getmaxy() + 1;
    unsigned *v = malloc(sizeof *v * (size_t)w * (size_t)h);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            v[(size_t)y * (size_t)w + (size_t)x] = getpixel(x, y);
    return v;
}

static unsigned *screen(void)
{
    int w = getmaxx() + 1, h = getmaxy() + 1;
    unsigned *v = malloc(sizeof *v * (size_t)w * (size_t)h);
    bgi_visual_rgb(v, &w, &h);
    return v;
}

/* ---- scenes: no whole-page clear inside (that would narrow the page) ---- */
static void s_lines(void)
{
    for (int i = 0; i < 40; i++) {
        setcolor(i % 16);
        setlinestyle(i % 5, 0x3C5A, i % 3 ? NORM_WIDTH : THICK_WIDTH);
        setwritemode(i % 4 == 0 ? XOR_PUT : COPY_PUT);
        line(i * 13 % 640, i * 7 % 480, 639 - i * 11 % 640, (i * 29) % 480);
    }
    setwritemode(XOR_PUT);
    rectangle(10, 10, 600, 400);
    int pts[] = { 5, 5, 300, 50, 200, 300, 5, 5 };
    drawpoly(4, pts);
    moveto(100, 100);
    lineto(500, 450);
    linerel(-50, -300);
}

static void s_curves(void)
{
    for (int i = 0; i < 12; i++) {
        setcolor(15 - i);
        setlinestyle(SOLID_LINE, 0, i % 2 ? THICK_WIDTH : NORM_WIDTH);
        circle(320, 240, 10 + i * 17);
        arc(100, 100, i * 30, i * 30 + 200, 20 + i * 5);
        ellipse(500, 300, i * 40, i * 40 + 270, 30 + i * 6, 10 + i * 4);
    }
}

static void s_fills(void)
{
    for (int i = 0; i < 12; i++) {
        setfillstyle(i, 15 - i);
        setcolor(i + 1);
        bar(10 + i * 50, 10, 50 + i * 50, 100);
        bar3d(10 + i * 50, 150, 40 + i * 50, 200, 8, i % 2);
        fillellipse(40 + i * 50, 260, 20, 12);
        pieslice(40 + i * 50, 330, i * 30, i * 30 + 120, 22);
        sector(40 + i * 50, 400, 30, 300, 20, 14);
    }
    static const char user[8] = { 0x18, 0x3C, 0x7E, (char)0xFF, 0x7E, 0x3C, 0x18, 0x00 };
    setfillpattern(user, 13);
    int poly[] = { 300, 420, 630, 440, 450, 479, 620, 300, 310, 470 };
    fillpoly(5, poly);
    setcolor(WHITE);
    rectangle(560, 420, 639, 479);
    setfillstyle(HATCH_FILL, 6);
    floodfill(600, 450, WHITE);
}

static void s_text(void)
{
    setcolor(LIGHTGREEN);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    outtextxy(5, 5, "\xC9\xCD\xCD\xBB byte and wide cells");
    settextstyle(DEFAULT_FONT, VERT_DIR, 2);
    outtextxy(620, 73, "VERT"); /* reads up from the anchor */
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 3);
    outtextxy(20, 200, "Triplex");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 4);
    setviewport(100, 300, 300, 330, 1);
    outtextxy(-10, 0, "clipped");
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
}

static void s_images(void)
{
    setfillstyle(XHATCH_FILL, 5);
    bar(0, 0, 63, 47);
    setcolor(YELLOW);
    circle(32, 24, 20);
    unsigned n = imagesize(0, 0, 63, 47);
    void *img = malloc(n);
    getimage(0, 0, 63, 47, img);
    for (int op = COPY_PUT; op <= NOT_PUT; op++) {
        putimage(100 + op * 70, 100, img, op);
        putimage(100 + op * 70, 120, img, op); /* over the first: combines */
    }
    putimage(600, 450, img, COPY_PUT); /* clipped at the corner */
    free(img);
}

static void s_viewport(void)
{
    setbkcolor(BLUE);
    setviewport(50, 50, 250, 200, 1);
    setfillstyle(SOLID_FILL, 3);
    bar(-20, -20, 100, 80);
    clearviewport(); /* background (index 0) inside the viewport only */
    setcolor(4);
    line(0, 0, 400, 400);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    setpalette(4, 60);
}

static void s_putpixels(void)
{
    for (int i = 0; i < 5000; i++)
        putpixel((i * 37) % 640, (i * 91) % 480, i % 16);
    for (int i = 0; i < 200; i++)
        putpixel(i * 3, 470, i % 3 ? COLOR(i, 255 - i, 7) : i % 16);
}

/* 1500 calls of every kind with pseudo-random arguments (own LCG), mostly
 * on or near the screen, each made on page 0 (byte cells) and then on page
 * 1 (kept at 32-bit cells: a whole-screen bar in an index makes a page
 * bytes again, rightly, so it is widened once more), and the two pages
 * compared cell by cell after every call: a difference is caught where it
 * happens, before later calls paint over it. */
static uint32_t lcg = 12345;
static int rnd(int lo, int hi)
{
    lcg = lcg * 1664525u + 1013904223u;
    return lo + (int)((lcg >> 8) % (uint32_t)(hi - lo + 1));
}

typedef struct call {
    int kind, x, y, x2, y2, r, a[6], pts[12], color, xor, style, pattern, thick, fill, fillcolor, user;
} call;

static void apply(const call *c)
{
    static const char pat[8] = { 0x11, 0x22, 0x44, (char)0x88, 0x7F, 0x3E, 0x1C, 0x08 };
    setcolor(c->color);
    setwritemode(c->xor ? XOR_PUT : COPY_PUT);
    setlinestyle(c->style, (unsigned)c->pattern, c->thick ? THICK_WIDTH : NORM_WIDTH);
    if (c->user)
        setfillpattern(pat, c->fillcolor);
    else
        setfillstyle(c->fill, c->fillcolor);
    switch (c->kind) {
    case 0: line(c->x, c->y, c->x2, c->y2); break;
    case 1: rectangle(c->x, c->y, c->x2, c->y2); break;
    case 2: circle(c->x, c->y, c->r); break;
    case 3: arc(c->x, c->y, c->a[0], c->a[1], c->r); break;
    case 4: ellipse(c->x, c->y, c->a[0], c->a[1], c->r, c->a[2]); break;
    case 5: bar(c->x, c->y, c->x2, c->y2); break;
    case 6: bar3d(c->x, c->y, c->x2, c->y2, c->a[2] % 20, c->a[3] & 1); break;
    case 7: fillellipse(c->x, c->y, c->r, c->a[2]); break;
    case 8: pieslice(c->x, c->y, c->a[0], c->a[1], c->r); break;
    case 9: sector(c->x, c->y, c->a[0], c->a[1], c->r, c->a[2]); break;
    case 10: fillpoly(3 + c->a[3] % 4, c->pts); break;
    case 11: drawpoly(2 + c->a[3] % 5, c->pts); break;
    case 12: floodfill(c->a[4], c->a[5], c->color ^ 5); break;
    case 13: putpixel(c->x, c->y, c->color ^ 3); break;
    case 14:
        settextstyle(c->a[3] % 3 ? DEFAULT_FONT : SMALL_FONT, c->a[3] & 1, 1 + c->a[2] % 4);
        outtextxy(c->x, c->y, "Lab 7 \xDB\xB0");
        break;
    case 15: clearviewport(); break;
    default: {
        int w = 1 + c->a[2] % 80, h = 1 + c->a[3] % 60;
        void *img = malloc(imagesize(0, 0, w - 1, h - 1));
        getimage(c->x, c->y, c->x + w - 1, c->y + h - 1, img);
        putimage(c->x2, c->y2, img, c->a[3] % 5);
        free(img);
    }
    }
}

static void random_calls_on_both_widths(void)
{
    int gd = VGA, gm = VGAHI;
    initgraph(&gd, &gm, "");
    long differ = 0;
    int first = -1;
    for (int i = 0; i < 1500; i++) {
        call c;
        c.kind = rnd(0, 16);
        c.x = rnd(-60, 700), c.y = rnd(-60, 540), c.x2 = rnd(-60, 700), c.y2 = rnd(-60, 540);
        c.r = rnd(0, 150);
        c.a[0] = rnd(-400, 400), c.a[1] = rnd(-400, 720), c.a[2] = rnd(0, 100), c.a[3] = rnd(0, 1000);
        c.a[4] = rnd(0, 639), c.a[5] = rnd(0, 479);
        for (int k = 0; k < 12; k++)
            c.pts[k] = k % 2 ? rnd(-20, 500) : rnd(-20, 660);
        c.color = rnd(0, 15), c.xor = rnd(0, 3) == 0, c.style = rnd(0, 4), c.pattern = rnd(0, 0xFFFF);
        c.thick = rnd(0, 1), c.user = rnd(0, 10) == 0, c.fill = rnd(0, 11), c.fillcolor = rnd(0, 15);
        if (rnd(0, 20) == 0)
            setviewport(rnd(0, 300), rnd(0, 200), rnd(301, 639), rnd(201, 479), rnd(0, 1));
        for (int pg = 0; pg < 2; pg++) {
            setactivepage(pg);
            apply(&c);
        }
        if (!page(1)->wide)
            CHECK_EQ(bgi_canvas_widen(page(1)), 0);
        CHECK(!page(0)->wide);
        const uint8_t *b = page(0)->px8;
        const uint32_t *w = page(1)->px32;
        long n = 0;
        for (size_t k = 0; k < 640 * 480; k++)
            n += b[k] != w[k];
        if (n && first < 0)
            first = i;
        differ += n;
    }
    if (differ)
        fprintf(stderr, "random calls: %ld cells differ between byte and wide pages, first after call %d\n",
                differ, first);
    CHECK_EQ(differ, 0);
    closegraph();
}

static const struct {
    const char *name;
    void (*draw)(void);
} scenes[] = {
    { "lines", s_lines },   { "curves", s_curves },     { "fills", s_fills },
    { "text", s_text },     { "images", s_images },     { "viewport", s_viewport },
    { "putpixels", s_putpixels },
};

static void same_on_both_widths(void)
{
    int w = 640, h = 480;
    for (size_t i = 0; i < sizeof scenes / sizeof scenes[0]; i++) {
        unsigned *v[2], *s[2];
        bool was_wide[2];
        for (int wide = 0; wide < 2; wide++) {
            int gd = VGA, gm = VGAHI;
            initgraph(&gd, &gm, "");
            CHECK(!page(0)->wide);
            if (wide)
                CHECK_EQ(bgi_canvas_widen(page(0)), 0);
            scenes[i].draw();
            was_wide[wide] = page(0)->wide;
            v[wide] = values();
            s[wide] = screen();
            closegraph();
        }
        CHECK(was_wide[1]); /* the scene did not narrow the wide page: it was tested wide */
        size_t dv = 0, ds = 0, first = 0;
        for (size_t k = 0; k < (size_t)w * (size_t)h; k++) {
            if (v[0][k] != v[1][k] && !dv++)
                first = k;
            ds += s[0][k] != s[1][k];
        }
        if (dv || ds)
            fprintf(stderr, "scene %s: %zu values and %zu screen pixels differ between byte and wide cells"
                    " (first at %zu,%zu: %#x vs %#x)\n", scenes[i].name, dv, ds, first % (size_t)w,
                    first / (size_t)w, v[0][first], v[1][first]);
        CHECK(dv == 0 && ds == 0);
        for (int k = 0; k < 2; k++) {
            free(v[k]);
            free(s[k]);
        }
    }
}

static void widening_and_narrowing(void)
{
    int gd = VGA, gm = VGAHI;
    initgraph(&gd, &gm, "");
    for (int i = 0; i < 4; i++)
        CHECK(!page(i)->wide && page(i)->px32 == NULL);
    setcolor(RED);
    line(0, 0, 639, 479);
    unsigned *before = values();

    /* the first true colour widens the page and keeps every value */
    putpixel(600, 20, COLOR(10, 20, 30));
    CHECK(page(0)->wide);
    CHECK_EQ(getpixel(600, 20), COLOR(10, 20, 30));
    unsigned *after = values();
    after[20 * 640 + 600] = before[20 * 640 + 600];
    CHECK(memcmp(before, after, sizeof *before * 640 * 480) == 0);
    CHECK(!page(1)->wide); /* only the page drawn on */
    free(before);
    free(after);

    /* a whole-page clear in an index: bytes again, the 32-bit cells kept for next time */
    uint32_t *kept = page(0)->px32;
    cleardevice();
    CHECK(!page(0)->wide);
    CHECK_EQ(getpixel(600, 20), 0);
    CHECK_EQ(getpixel(320, 240), 0);
    setfillstyle(SOLID_FILL, COLOR(1, 2, 3));
    bar(10, 10, 20, 20);
    CHECK(page(0)->wide && page(0)->px32 == kept);
    CHECK_EQ(getpixel(15, 15), COLOR(1, 2, 3));
    CHECK_EQ(getpixel(25, 25), 0);
    /* a full-screen bar of an index is a clear too; a partial one is not */
    setfillstyle(SOLID_FILL, GREEN);
    bar(0, 0, 638, 479);
    CHECK(page(0)->wide);
    bar(0, 0, 639, 479);
    CHECK(!page(0)->wide);
    CHECK_EQ(getpixel(639, 479), GREEN);

    /* a true-colour background clears to 32-bit cells */
    setbkcolor(COLOR(0, 0, 90));
    cleardevice();
    CHECK(page(0)->wide);
    CHECK_EQ(getpixel(0, 0), COLOR(0, 0, 90));
    setbkcolor(BLACK);
    cleardevice();
    CHECK(!page(0)->wide);

    /* an image with true colours widens the page it is put on */
    setactivepage(1);
    putpixel(1, 1, COLOR(200, 0, 0));
    putpixel(2, 1, YELLOW);
    unsigned n = imagesize(0, 0, 3, 3);
    void *img = malloc(n);
    getimage(0, 0, 3, 3, img);
    setactivepage(2);
    CHECK(!page(2)->wide);
    putimage(100, 100, img, XOR_PUT);
    CHECK(page(2)->wide);
    CHECK_EQ(getpixel(101, 101), COLOR(200, 0, 0));
    CHECK_EQ(getpixel(102, 101), YELLOW);
    /* an image of indices leaves a byte page as it is */
    setactivepage(3);
    setfillstyle(SOLID_FILL, CYAN);
    bar(0, 0, 3, 3);
    getimage(0, 0, 3, 3, img);
    putimage(200, 200, img, OR_PUT);
    CHECK(!page(3)->wide);
    CHECK_EQ(getpixel(201, 201), CYAN);
    free(img);

    /* text in a true colour, and a flood in one */
    setactivepage(3);
    setcolor(COLOR(0, 255, 0));
    outtextxy(300, 300, "W");
    CHECK(page(3)->wide);
    closegraph();
}

int main(void)
{
    widening_and_narrowing();
    same_on_both_widths();
    random_calls_on_both_widths();
    CHECK_DONE();
}
