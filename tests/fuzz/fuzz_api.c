/*
 * fuzz_api.c - sequences of graphics.h calls on the memory backend.
 *
 * The input is a little program: a window size, then opcodes with their
 * arguments, each drawn from the following bytes (a missing byte reads as
 * 0). Coordinates are 16-bit with the two extreme values standing for
 * INT_MIN and INT_MAX; colours are indices (negative ones too) or COLOR()
 * values, which widen the pages to 32 bits. Among the calls: thick and
 * patterned lines, viewports of every size from 1x1 up to the window's
 * (8192x1 at most), setgraphmode, setallpalette, stroked text at charsize
 * 0, pages, images, and calls before initgraph and after closegraph.
 * Every call must return; the library's own consistency checks are
 * asserted where Borland defines the answer.
 */
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "barebgi.h"
#include "fuzz.h"
#include "graphics.h"

typedef struct reader {
    const uint8_t *p;
    size_t n, i;
} reader;

static unsigned u8(reader *r) { return r->i < r->n ? r->p[r->i++] : 0; }
static int more(const reader *r) { return r->i < r->n; }
static unsigned u16(reader *r)
{
    unsigned lo = u8(r);
    return lo | u8(r) << 8;
}
static int coord(reader *r)
{
    int v = (int16_t)u16(r);
    return v == INT16_MIN ? INT_MIN : v == INT16_MAX ? INT_MAX : v;
}
/* n coordinates into a[], read in order (a call's arguments are evaluated
 * in an unspecified order, so they are never read inside one) */
static void coords(reader *r, int *a, int n)
{
    for (int i = 0; i < n; i++)
        a[i] = coord(r);
}
static int small(reader *r) { return (int)(int8_t)u8(r); }
static int color(reader *r)
{
    unsigned b = u8(r);
    if (b & 0x80) {
        unsigned red = u8(r), green = u8(r), blue = u8(r);
        return COLOR(red, green, blue);
    }
    return (int)(b & 0x3f) - 4; /* -4..59: negative, valid and too large */
}
static void text(reader *r, char *s, size_t cap)
{
    size_t len = u8(r) % cap;
    for (size_t i = 0; i < len; i++)
        s[i] = (char)u8(r);
    s[len] = 0;
}

static void quiet(enum bgi_log_priority pr, const char *fmt, va_list ap)
{
    (void)pr;
    (void)fmt;
    (void)ap;
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    setenv("BGI_BACKEND", "memory", 1);
    unsetenv("BGI_SNAPSHOT");
    unsetenv("BGI_INPUT");
    unsetenv("BGI_SIZE");
    bgi_set_log_handler(quiet);
    return 0;
}

/* One call of the program; returns 0 at the end of the input. */
static int step(reader *r)
{
    if (!more(r))
        return 0;
    unsigned op = u8(r);
    int pts[2 * 12], a[6], c;
    char s[40];
    switch (op % 48) {
    case 0: coords(r, a, 2); c = color(r); putpixel(a[0], a[1], c); break;
    case 1: coords(r, a, 4); line(a[0], a[1], a[2], a[3]); break;
    case 2: coords(r, a, 4); rectangle(a[0], a[1], a[2], a[3]); break;
    case 3: coords(r, a, 3); circle(a[0], a[1], a[2]); break;
    case 4: coords(r, a, 5); arc(a[0], a[1], a[2], a[3], a[4]); break;
    case 5: coords(r, a, 6); ellipse(a[0], a[1], a[2], a[3], a[4], a[5]); break;
    case 6: coords(r, a, 4); bar(a[0], a[1], a[2], a[3]); break;
    case 7: coords(r, a, 5); c = small(r); bar3d(a[0], a[1], a[2], a[3], a[4], c); break;
    case 8:
    case 9: {
        int n = (int)(u8(r) % 14) - 1; /* -1..12: negative and empty too */
        for (int i = 0; i < 2 * (n > 0 ? n : 0); i++)
            pts[i] = coord(r);
        if (op % 48 == 8)
            fillpoly(n, n > 0 ? pts : NULL);
        else
            drawpoly(n, n > 0 ? pts : NULL);
        break;
    }
    case 10: coords(r, a, 4); fillellipse(a[0], a[1], a[2], a[3]); break;
    case 11: coords(r, a, 5); pieslice(a[0], a[1], a[2], a[3], a[4]); break;
    case 12: coords(r, a, 6); sector(a[0], a[1], a[2], a[3], a[4], a[5]); break;
    case 13: coords(r, a, 2); c = color(r); floodfill(a[0], a[1], c); break;
    case 14: a[0] = small(r); c = color(r); setfillstyle(a[0], c); break;
    case 15: {
        char pat[8];
        for (int i = 0; i < 8; i++)
            pat[i] = (char)u8(r);
        setfillpattern(pat, color(r));
        break;
    }
    case 16: {
        int style = small(r);
        unsigned pattern = u16(r);
        int t = u8(r);
        setlinestyle(style, pattern, t & 0x80 ? t - 128 : (t & 1 ? THICK_WIDTH : NORM_WIDTH));
        break;
    }
    case 17: setwritemode(small(r)); break;
    case 18: setcolor(color(r)); break;
    case 19: setbkcolor(color(r)); break;
    case 20: a[0] = small(r); a[1] = small(r); setpalette(a[0], a[1]); break;
    case 21: {
        struct palettetype pal;
        pal.size = (unsigned char)u8(r);
        for (int i = 0; i <= MAXCOLORS; i++)
            pal.colors[i] = (signed char)u8(r);
        setallpalette(&pal);
        break;
    }
    case 22:
        for (int i = 0; i < 4; i++)
            a[i] = small(r);
        setrgbpalette(a[0], a[1], a[2], a[3]);
        break;
    case 23: coords(r, a, 4); c = small(r); setviewport(a[0], a[1], a[2], a[3], c); break;
    case 24: {
        /* a viewport of w x h at (x, y): every size from 1x1 to the screen's */
        int x = (int)u16(r) % (getmaxx() + 1);
        int y = (int)u16(r) % (getmaxy() + 1);
        int w = 1 + (int)u16(r) % 8192;
        int h = 1 + (int)u8(r);
        setviewport(x, y, x + w - 1, y + h - 1, u8(r) & 1);
        break;
    }
    case 25: clearviewport(); break;
    case 26: cleardevice(); break;
    case 27:
        for (int i = 0; i < 3; i++)
            a[i] = small(r);
        settextstyle(a[0] % 13, a[1] % 3, a[2] % 12); /* charsize 0 and negatives too */
        break;
    case 28: a[0] = small(r); a[1] = small(r); settextjustify(a[0], a[1]); break;
    case 29: coords(r, a, 4); setusercharsize(a[0], a[1], a[2], a[3]); break;
    case 30: {
        coords(r, a, 2);
        text(r, s, sizeof s);
        outtextxy(a[0], a[1], s);
        break;
    }
    case 31: text(r, s, sizeof s); outtext(s); break;
    case 32: {
        text(r, s, sizeof s);
        int w = textwidth(s), h = textheight(s);
        if (w < 0 || h < 0)
            abort(); /* a size is never negative */
        break;
    }
    case 33: {
        coords(r, a, 6);
        c = small(r);
        unsigned size = imagesize(a[0], a[1], a[2], a[3]);
        if (size == 0 || size > (1u << 22))
            break;
        void *img = malloc(size);
        if (!img)
            break;
        getimage(a[0], a[1], a[2], a[3], img);
        putimage(a[4], a[5], img, c);
        free(img);
        break;
    }
    case 34: setactivepage(small(r)); break;
    case 35: setvisualpage(small(r)); break;
    case 36: setgraphmode(small(r)); break;
    case 37: graphdefaults(); break;
    case 38: coords(r, a, 2); moveto(a[0], a[1]); break;
    case 39: coords(r, a, 2); lineto(a[0], a[1]); break;
    case 40: coords(r, a, 2); linerel(a[0], a[1]); break;
    case 41: coords(r, a, 2); moverel(a[0], a[1]); break;
    case 42: coords(r, a, 2); (void)getpixel(a[0], a[1]); break;
    case 43: restorecrtmode(); break;
    case 44: delay(u8(r)); break;
    case 45: coords(r, a, 2); setaspectratio(a[0], a[1]); break;
    case 46: {
        struct viewporttype vp;
        struct arccoordstype ac;
        struct linesettingstype ls;
        struct textsettingstype ts;
        struct fillsettingstype fs;
        struct palettetype pal;
        char pat[8];
        getviewsettings(&vp);
        getarccoords(&ac);
        getlinesettings(&ls);
        gettextsettings(&ts);
        getfillsettings(&fs);
        getfillpattern(pat);
        getpalette(&pal);
        (void)getmaxcolor();
        (void)getpalettesize();
        (void)graphresult();
        break;
    }
    case 47: swapbuffers(); break;
    }
    return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader r = {data, size, 0};
    unsigned how = u8(&r);
    /* some calls before initgraph: they must fail cleanly (grNoInitGraph) */
    for (unsigned i = 0; i < (how & 3); i++)
        step(&r);
    if (how & 4) {
        int gd = DETECT, gm = 0;
        initgraph(&gd, &gm, "");
    } else {
        /* 1..8192 wide (8192x1 viewports need an 8192 screen), at most 64k
         * pixels: a bigger page only makes each run slower */
        int w = 1 + (int)(u16(&r) % 8192);
        int h = 1 + (int)(u16(&r) % 8192);
        if ((long)w * h > (1L << 16))
            h = (int)((1L << 16) / w);
        initwindow(w, h, "fuzz", 0, 0, 0, 0);
    }
    int calls = 0;
    while (calls++ < 400 && step(&r))
        ;
    closegraph();
    /* and some after closegraph */
    for (int i = 0; i < 4 && step(&r); i++)
        ;
    return 0;
}
