/*
 * winbgim.c - the WinBGIm calls of graphics.h beyond Borland's: one
 * "window" (the whole screen), its largest size, and colour conversion.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <glob.h>

#include "graphics.h"
#include "../bgi/internal.h"

#define G (&bgi_the_context)

BGI_EXPORT int initwindow(int w, int h, const char *title, int left, int top, int dbflag, int closeflag)
{
    (void)title; (void)left; (void)top; (void)dbflag; (void)closeflag;
    return bgi_initwindow(G, w, h);
}

BGI_EXPORT void closewindow(int id)
{
    if (id != 0 && id != -1) { /* -1: WinBGIm's "the current one" */
        bgi_log_bug("closewindow(%d): only window 0 exists", id);
        bgi_seterr(G, grError);
        return;
    }
    bgi_closegraph(G);
}
BGI_EXPORT int getwindowwidth(void) { return bgi_getmaxx(G) + 1; }
BGI_EXPORT int getwindowheight(void) { return bgi_getmaxy(G) + 1; }
BGI_EXPORT int getcurrentwindow(void) { return G->opened ? 0 : -1; }

BGI_EXPORT void setcurrentwindow(int id)
{
    if (id != 0) {
        bgi_log_bug("setcurrentwindow(%d): only window 0 exists", id);
        bgi_seterr(G, grError);
    }
}

/* The first "WxH" in a file (sysfs modes, fbdev virtual_size "W,H"). */
static bool read_size(const char *path, int *w, int *h)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return false;
    int a, b;
    char sep;
    bool ok = fscanf(f, "%d%c%d", &a, &sep, &b) == 3 && (sep == 'x' || sep == ',') && a > 0 && b > 0;
    fclose(f);
    if (ok) {
        *w = a;
        *h = b;
    }
    return ok;
}

/* The size a full-screen window would have, without opening the display:
 * the open one's; BGI_SIZE or 640x480 on the memory backend; else the
 * preferred mode of a connected DRM output or fbdev's size (sysfs). */
static void max_size(int *w, int *h)
{
    *w = 640;
    *h = 480;
    struct bgi *g = G;
    if (g->opened) {
        *w = g->display.dev_w > 0 ? g->display.dev_w : g->w;
        *h = g->display.dev_h > 0 ? g->display.dev_h : g->h;
        return;
    }
    const char *b = getenv("BGI_BACKEND");
    if (b && strcmp(b, "memory") == 0) {
        bgi_env_size(w, h);
        return;
    }
    glob_t gl;
    if (glob("/sys/class/drm/card*-*/modes", 0, NULL, &gl) == 0) {
        bool found = false;
        for (size_t i = 0; i < gl.gl_pathc && !found; i++)
            found = read_size(gl.gl_pathv[i], w, h);
        globfree(&gl);
        if (found)
            return;
    }
    read_size("/sys/class/graphics/fb0/virtual_size", w, h);
}

BGI_EXPORT int getmaxwidth(void)
{
    int w, h;
    max_size(&w, &h);
    return w;
}

BGI_EXPORT int getmaxheight(void)
{
    int w, h;
    max_size(&w, &h);
    return h;
}

/* The default palette's colours, for a program that asks before initgraph. */
static const uint32_t ega_rgb[16] = {
    0x000000, 0x0000AA, 0x00AA00, 0x00AAAA, 0xAA0000, 0xAA00AA, 0xAA5500, 0xAAAAAA,
    0x555555, 0x5555FF, 0x55FF55, 0x55FFFF, 0xFF5555, 0xFF55FF, 0xFFFF55, 0xFFFFFF,
};

BGI_EXPORT int converttorgb(int color)
{
    if (IS_RGB_COLOR(color))
        return color;
    struct bgi *g = G;
    uint32_t rgb;
    if (g->opened) {
        int max = g->maxcolor > 0 ? g->maxcolor : 15;
        rgb = bgi_palette_lut(g)[(unsigned)color & (unsigned)max & 0xffu];
    } else {
        rgb = ega_rgb[(unsigned)color & 15u];
    }
    return COLOR((int)(rgb >> 16) & 0xff, (int)(rgb >> 8) & 0xff, (int)rgb & 0xff);
}
