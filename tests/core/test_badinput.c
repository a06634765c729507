/* Any int, negative sizes, NULL and empty arguments: no crash, no write
 * outside the screen, and Borland's error codes. Run under ASan+UBSan too. */
#include <limits.h>
#include <stdlib.h>

#include "bgi/ctx.h"
#include "check.h"
#include "graphics.h"

static const int vals[] = { INT_MIN, INT_MIN + 1, -100000, -1, 0, 1, 320, 639, 640, 100000, INT_MAX - 1, INT_MAX };
#define NV (int)(sizeof vals / sizeof vals[0])

/* In the second run, the pages are 32-bit cells again (a bar over the whole
 * screen in an index makes a page bytes again, rightly). */
static void rewiden(int wide)
{
    for (int i = 0; wide && i < 4; i++)
        CHECK_EQ(bgi_canvas_widen(&bgi_current()->pages[i]), 0);
}

/* All of it on byte pages, then again on pages of 32-bit cells (as after a COLOR()). */
static void run(int wide)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    rewiden(wide);
    for (int thick = 1; thick <= 3; thick += 2) {
        setlinestyle(DOTTED_LINE, 0, thick);
        for (int mode = 0; mode < 2; mode++) {
            setwritemode(mode);
            for (int a = 0; a < NV; a++)
                for (int b = 0; b < NV; b++) {
                    line(vals[a], vals[b], vals[b], vals[a]);
                    line(vals[a], 5, vals[b], 470);
                    rectangle(vals[a], vals[b], vals[(a + 3) % NV], vals[(b + 5) % NV]);
                    moveto(vals[a], vals[b]);
                    lineto(vals[b], vals[a]);
                    linerel(vals[a], vals[b]);
                    moverel(vals[a], vals[b]);
                    putpixel(vals[a], vals[b], 14);
                    (void)getpixel(vals[a], vals[b]);
                }
        }
    }
    setwritemode(COPY_PUT);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    const int radii[] = { INT_MIN, -5, 0, 1, 7, 1000000, INT_MAX };
    for (int a = 0; a < NV; a += 2)
        for (unsigned r = 0; r < sizeof radii / sizeof radii[0]; r++) {
            rewiden(wide);
            circle(vals[a], 240, radii[r]);
            arc(320, vals[a], INT_MIN, INT_MAX, radii[r]);
            ellipse(vals[a], vals[a], -720, 1000, radii[r], radii[(r + 2) % 7]);
            fillellipse(vals[a], 200, radii[r], radii[(r + 3) % 7]);
            pieslice(300, vals[a], 45, 10, radii[r]);
            sector(vals[a], 300, 0, 360, radii[r], radii[(r + 1) % 7]);
            bar(vals[a], vals[(a + 1) % NV], radii[r], vals[(a + 4) % NV]);
            bar3d(vals[a], vals[(a + 1) % NV], radii[r], 300, radii[(r + 2) % 7], 1);
        }
    rewiden(wide);
    /* Polygons: NULL, empty, negative counts, huge coordinates. */
    drawpoly(3, NULL);
    CHECK_EQ(graphresult(), grError);
    fillpoly(3, NULL);
    CHECK_EQ(graphresult(), grError);
    fillpoly(-4, NULL);
    CHECK_EQ(graphresult(), grError);
    drawpoly(0, NULL);
    fillpoly(0, NULL);
    int huge[] = { INT_MIN, INT_MIN, INT_MAX, INT_MIN, INT_MAX, INT_MAX, INT_MIN, INT_MAX, 0, 0 };
    fillpoly(5, huge);
    drawpoly(5, huge);
    int one[] = { 10, 10 };
    fillpoly(1, one);
    drawpoly(1, one);
    rewiden(wide);
    /* Floods from anywhere, including off-screen seeds. */
    setfillstyle(HATCH_FILL, RED);
    for (int a = 0; a < NV; a++)
        floodfill(vals[a], vals[(a + 4) % NV], WHITE);
    /* Styles out of range. */
    setlinestyle(7, 0, 1);
    CHECK_EQ(graphresult(), grError);
    setlinestyle(SOLID_LINE, 0, 2);
    CHECK_EQ(graphresult(), grError);
    setfillstyle(13, 1);
    CHECK_EQ(graphresult(), grError);
    setfillstyle(-1, 1);
    CHECK_EQ(graphresult(), grError);
    setfillpattern(NULL, 1);
    CHECK_EQ(graphresult(), grError);
    setwritemode(5);
    CHECK_EQ(graphresult(), grError);
    struct fillsettingstype fs;
    getfillsettings(&fs);
    CHECK_EQ(fs.pattern, HATCH_FILL);
    getfillsettings(NULL);
    getlinesettings(NULL);
    getviewsettings(NULL);
    getpalette(NULL);
    getarccoords(NULL);
    /* Images of absurd size are refused, not allocated. */
    CHECK_EQ(imagesize(INT_MIN, INT_MIN, INT_MAX, INT_MAX), 0);
    getimage(0, 0, 10, 10, NULL);
    CHECK_EQ(graphresult(), grError);
    /* Every pixel is still a valid colour index (nothing wrote garbage). */
    long bad = 0;
    for (int y = 0; y < 480; y++)
        for (int x = 0; x < 640; x++)
            bad += getpixel(x, y) > 15;
    CHECK_EQ(bad, 0);
    CHECK_EQ(bgi_current()->pages[0].wide, wide); /* the second run was on 32-bit cells to the end */
    closegraph();
}

int main(void)
{
    run(0);
    run(1);
    CHECK_DONE();
}
