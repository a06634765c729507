/* Borland's behaviour through graphics.h: current position, styles, write
 * modes, outlines of filled shapes, arcs, fill patterns, flood fill. */
#include <limits.h>
#include <stdlib.h>

#include "check.h"
#include "graphics.h"

static long count_all(unsigned c) { return count_color(0, 0, 639, 479, c); }

int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");

    /* line does not move the CP; lineto and linerel do; moverel is relative. */
    moveto(10, 20);
    line(100, 100, 200, 200);
    CHECK_EQ(getx(), 10);
    CHECK_EQ(gety(), 20);
    lineto(50, 60);
    CHECK_EQ(getx(), 50);
    CHECK_EQ(gety(), 60);
    linerel(5, -10);
    CHECK_EQ(getx(), 55);
    CHECK_EQ(gety(), 50);
    moverel(-5, 5);
    CHECK_EQ(getx(), 50);
    CHECK_EQ(gety(), 55);
    /* both ends of a line are drawn, in the current colour */
    cleardevice();
    setcolor(LIGHTRED);
    line(3, 4, 30, 17);
    CHECK_EQ(getpixel(3, 4), LIGHTRED);
    CHECK_EQ(getpixel(30, 17), LIGHTRED);
    CHECK_EQ(count_all(LIGHTRED), 28); /* max(|dx|,|dy|) + 1 */
    /* cleardevice moves the CP home */
    moveto(7, 7);
    cleardevice();
    CHECK_EQ(getx(), 0);

    /* Line styles: the 16-bit pattern, MSB first, along the line. */
    struct { int style; unsigned bits; } styles[] = {
        { DOTTED_LINE, 0xCCCC }, { CENTER_LINE, 0xFC78 }, { DASHED_LINE, 0xF8F8 }, { USERBIT_LINE, 0xA5F0 } };
    for (int s = 0; s < 4; s++) {
        cleardevice();
        setlinestyle(styles[s].style, 0xA5F0, NORM_WIDTH);
        struct linesettingstype ls;
        getlinesettings(&ls);
        CHECK_EQ(ls.linestyle, styles[s].style);
        CHECK_EQ(ls.upattern, styles[s].bits);
        line(100, 50, 131, 50);
        for (int i = 0; i < 32; i++) {
            unsigned on = (styles[s].bits >> (15 - (i & 15))) & 1;
            CHECK_EQ(getpixel(100 + i, 50) == LIGHTRED, on);
        }
    }
    /* THICK_WIDTH: three pixels across. */
    cleardevice();
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    line(100, 100, 200, 100);
    CHECK_EQ(getpixel(150, 99), LIGHTRED);
    CHECK_EQ(getpixel(150, 100), LIGHTRED);
    CHECK_EQ(getpixel(150, 101), LIGHTRED);
    CHECK_EQ(getpixel(150, 98), 0);
    CHECK_EQ(getpixel(150, 102), 0);
    line(300, 100, 300, 200);
    CHECK_EQ(getpixel(299, 150), LIGHTRED);
    CHECK_EQ(getpixel(301, 150), LIGHTRED);
    CHECK_EQ(getpixel(302, 150), 0);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);

    /* XOR: drawing twice restores; works on indices. */
    cleardevice();
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, 0, 639, 479);
    unsigned long long before = visual_checksum();
    setwritemode(XOR_PUT);
    setcolor(YELLOW);
    line(10, 10, 600, 400);
    rectangle(50, 50, 300, 200);
    int poly[] = { 100, 300, 200, 250, 250, 400, 100, 300 };
    drawpoly(4, poly);
    CHECK_EQ(getpixel(10, 10), BLUE ^ YELLOW);
    CHECK_EQ(getpixel(50, 50), BLUE ^ YELLOW); /* corners written once */
    CHECK_EQ(getpixel(300, 200), BLUE ^ YELLOW);
    line(10, 10, 600, 400);
    rectangle(50, 50, 300, 200);
    drawpoly(4, poly);
    CHECK_EQ(visual_checksum(), before);
    setwritemode(COPY_PUT);

    /* Circles: radius r horizontally, r * xasp / yasp vertically; solid even with a line style. */
    cleardevice();
    setcolor(WHITE);
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    circle(320, 240, 50);
    CHECK_EQ(getpixel(370, 240), WHITE);
    CHECK_EQ(getpixel(270, 240), WHITE);
    CHECK_EQ(getpixel(320, 190), WHITE);
    CHECK_EQ(getpixel(320, 290), WHITE);
    CHECK_EQ(getpixel(320, 240), 0);
    long ring = count_all(WHITE);
    CHECK(ring > 270 && ring < 300); /* about 8 r / sqrt(2) pixels, no gaps */
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);

    /* Arcs: counter-clockwise from 3 o'clock, y up on the screen; getarccoords. */
    cleardevice();
    arc(200, 200, 0, 90, 40);
    CHECK_EQ(getpixel(240, 200), WHITE);
    CHECK_EQ(getpixel(200, 160), WHITE);
    CHECK_EQ(getpixel(160, 200), 0);
    CHECK_EQ(getpixel(200, 240), 0);
    struct arccoordstype ac;
    getarccoords(&ac);
    CHECK_EQ(ac.x, 200);
    CHECK_EQ(ac.y, 200);
    CHECK_EQ(ac.xstart, 240);
    CHECK_EQ(ac.ystart, 200);
    CHECK_EQ(ac.xend, 200);
    CHECK_EQ(ac.yend, 160);
    ellipse(400, 300, 180, 270, 60, 30);
    getarccoords(&ac);
    CHECK_EQ(ac.xstart, 340);
    CHECK_EQ(ac.ystart, 300);
    CHECK_EQ(ac.xend, 400);
    CHECK_EQ(ac.yend, 330);
    CHECK_EQ(getpixel(340, 300), WHITE);
    CHECK_EQ(getpixel(400, 330), WHITE);
    CHECK_EQ(getpixel(460, 300), 0);

    /* bar: fill only; bar3d: outlined, with depth. */
    cleardevice();
    setcolor(WHITE);
    setfillstyle(SOLID_FILL, GREEN);
    bar(10, 10, 19, 19);
    CHECK_EQ(count_all(GREEN), 100);
    CHECK_EQ(count_all(WHITE), 0);
    bar(29, 29, 20, 20); /* corners in any order */
    CHECK_EQ(count_all(GREEN), 200);
    bar3d(100, 100, 150, 150, 10, 1);
    CHECK_EQ(getpixel(100, 100), WHITE);
    CHECK_EQ(getpixel(150, 150), WHITE);
    CHECK_EQ(getpixel(125, 125), GREEN);
    CHECK_EQ(getpixel(160, 90), WHITE);  /* back top-right corner */
    CHECK_EQ(getpixel(110, 90), WHITE);  /* back top-left corner (top face) */
    bar3d(200, 100, 250, 150, 10, 0);
    CHECK_EQ(getpixel(210, 90), 0);      /* no top face */
    CHECK_EQ(getpixel(260, 140), WHITE); /* right face */

    /* Fill patterns: bit-exact, MSB leftmost, anchored at x%8, y%8, 0-bits in the background. */
    static const unsigned char pats[12][8] = {
        { 0 }, { 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF },
        { 0xFF, 0xFF, 0x00, 0x00, 0xFF, 0xFF, 0x00, 0x00 }, { 0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80 },
        { 0xE0, 0xC1, 0x83, 0x07, 0x0E, 0x1C, 0x38, 0x70 }, { 0xF0, 0x78, 0x3C, 0x1E, 0x0F, 0x87, 0xC3, 0xE1 },
        { 0xA5, 0xD2, 0x69, 0xB4, 0x5A, 0x2D, 0x96, 0x4B }, { 0xFF, 0x88, 0x88, 0x88, 0xFF, 0x88, 0x88, 0x88 },
        { 0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81 }, { 0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33, 0xCC, 0x33 },
        { 0x80, 0x00, 0x08, 0x00, 0x80, 0x00, 0x08, 0x00 }, { 0x88, 0x00, 0x22, 0x00, 0x88, 0x00, 0x22, 0x00 } };
    for (int p = 0; p < 12; p++) {
        cleardevice();
        setfillstyle(p, MAGENTA);
        bar(13, 21, 60, 70);
        for (int y = 21; y <= 70; y++)
            for (int x = 13; x <= 60; x++) {
                unsigned on = (pats[p][y % 8] >> (7 - x % 8)) & 1;
                if (getpixel(x, y) != (on ? MAGENTA : 0u)) {
                    CHECK_EQ(getpixel(x, y), on ? MAGENTA : 0u);
                    x = 61;
                    y = 71;
                }
            }
    }
    char user[8] = { 0x3C, 0x42, (char)0x81, (char)0x81, (char)0x81, (char)0x81, 0x42, 0x3C };
    setfillpattern(user, CYAN);
    struct fillsettingstype fs;
    getfillsettings(&fs);
    CHECK_EQ(fs.pattern, USER_FILL);
    CHECK_EQ(fs.color, CYAN);
    char back[8];
    getfillpattern(back);
    for (int i = 0; i < 8; i++)
        CHECK_EQ(back[i], user[i]);
    setfillstyle(USER_FILL, 1);
    CHECK_EQ(graphresult(), grError);
    /* the 0-bits show the background: after setbkcolor they change colour */
    cleardevice();
    setfillstyle(LINE_FILL, RED);
    bar(0, 0, 15, 15);
    CHECK_EQ(getpixel(0, 2), 0);
    CHECK_EQ(getpixel(0, 0), RED);

    /* fillpoly: even-odd fill, outlined in the drawing colour and closed. */
    cleardevice();
    setcolor(WHITE);
    setfillstyle(SOLID_FILL, BLUE);
    int tri[] = { 100, 100, 200, 100, 150, 180 };
    fillpoly(3, tri);
    CHECK_EQ(getpixel(150, 130), BLUE);
    CHECK_EQ(getpixel(150, 100), WHITE);
    CHECK_EQ(getpixel(125, 140), WHITE); /* the closing edge is drawn */
    CHECK_EQ(getpixel(90, 130), 0);

    /* fillellipse, pieslice, sector: filled and outlined. */
    cleardevice();
    setfillstyle(SOLID_FILL, GREEN);
    fillellipse(300, 200, 40, 20);
    CHECK_EQ(getpixel(300, 200), GREEN);
    CHECK_EQ(getpixel(340, 200), WHITE);
    CHECK_EQ(getpixel(300, 180), WHITE);
    CHECK_EQ(getpixel(345, 200), 0);
    cleardevice();
    pieslice(300, 200, 0, 90, 50);
    CHECK_EQ(getpixel(320, 180), GREEN);  /* inside the quarter */
    CHECK_EQ(getpixel(280, 220), 0);      /* the opposite quarter is empty */
    CHECK_EQ(getpixel(325, 200), WHITE);  /* radius along 0 degrees */
    CHECK_EQ(getpixel(300, 175), WHITE);  /* radius along 90 degrees */
    getarccoords(&ac);
    CHECK_EQ(ac.xstart, 350);
    CHECK_EQ(ac.yend, 150);
    cleardevice();
    sector(300, 200, 180, 360, 80, 30);
    CHECK_EQ(getpixel(300, 215), GREEN);
    CHECK_EQ(getpixel(300, 185), 0);

    /* floodfill: up to the border colour, 4-connected, with patterns, from outside too. */
    cleardevice();
    setcolor(WHITE);
    rectangle(100, 100, 200, 200);
    setfillstyle(SOLID_FILL, RED);
    floodfill(150, 150, WHITE);
    CHECK_EQ(count_color(101, 101, 199, 199, RED), 99 * 99);
    CHECK_EQ(getpixel(99, 150), 0);
    setfillstyle(XHATCH_FILL, YELLOW);
    floodfill(10, 10, WHITE); /* the outside, with a pattern: terminates */
    CHECK_EQ(getpixel(150, 150), RED);
    CHECK(count_color(0, 0, 99, 479, YELLOW) > 1000);
    /* a one-pixel diagonal is a wall: the fill is 4-connected */
    cleardevice();
    rectangle(300, 300, 400, 400);
    line(300, 300, 400, 400);
    setfillstyle(SOLID_FILL, BLUE);
    floodfill(380, 320, WHITE); /* the upper right triangle */
    CHECK_EQ(getpixel(381, 319), BLUE);
    CHECK_EQ(getpixel(320, 380), 0);
    CHECK_EQ(count_color(301, 301, 399, 399, BLUE), 99 * 98 / 2);
    floodfill(350, 350, WHITE); /* on the border: nothing */
    CHECK_EQ(getpixel(350, 350), WHITE);

    /* getimage's first two words are Borland's: width - 1, height - 1. */
    {
        unsigned short *img = malloc(imagesize(10, 20, 13, 21));
        getimage(10, 20, 13, 21, img);
        CHECK_EQ(img[0], 3);
        CHECK_EQ(img[1], 1);
        getimage(13, 21, 10, 20, img); /* corners in either order */
        CHECK_EQ(img[0], 3);
        CHECK_EQ(img[1], 1);
        putimage(100, 100, img, COPY_PUT);
        CHECK_EQ(graphresult(), grOk);
        free(img);
    }
    /* setgraphbufsize returns the previous size, 4096 at first. */
    CHECK_EQ(setgraphbufsize(8192), 4096);
    CHECK_EQ(setgraphbufsize(100), 8192);
    CHECK_EQ(setgraphbufsize(4096), 100);
    /* A negative colour is an index, masked as Borland does: -1 is white in 16 colours. */
    putpixel(5, 5, -1);
    CHECK_EQ(getpixel(5, 5), WHITE);
    putpixel(6, 5, -16);
    CHECK_EQ(getpixel(6, 5), 0);
    CHECK(!IS_RGB_COLOR(-1) && IS_RGB_COLOR(COLOR(0, 0, 0)) && IS_RGB_COLOR(COLOR(255, 255, 255)));
    setcolor(-1);
    line(0, 7, 9, 7);
    CHECK_EQ(getpixel(4, 7), WHITE);
    setfillstyle(SOLID_FILL, INT_MIN);
    bar(0, 9, 9, 9);
    CHECK_EQ(getpixel(4, 9), 0);

    /* A flood of a large canvas works and stays within its bounds. */
    closegraph();
    CHECK_EQ(initwindow(4096, 4096, "", 0, 0, 0, 0), 0);
    setfillstyle(SOLID_FILL, RED);
    floodfill(2000, 2000, WHITE);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(getpixel(0, 0), RED);
    CHECK_EQ(getpixel(4095, 4095), RED);
    closegraph();
    CHECK_DONE();
}
