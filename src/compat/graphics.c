/*
 * graphics.c - graphics.h: each Borland call on the current context.
 * Nothing but one-line forwards belongs here.
 */
#include <stdlib.h>

#include "../bgi/internal.h"

#define G (&bgi_the_context)

BGI_EXPORT void initgraph(int *gd, int *gm, const char *path) { bgi_initgraph(G, gd, gm, path); }
BGI_EXPORT void closegraph(void) { bgi_closegraph(G); }
BGI_EXPORT int graphresult(void) { return bgi_graphresult(G); }
BGI_EXPORT void detectgraph(int *gd, int *gm) { bgi_detectgraph(G, gd, gm); }
BGI_EXPORT void graphdefaults(void) { bgi_graphdefaults(G); }
BGI_EXPORT void setgraphmode(int mode) { bgi_setgraphmode(G, mode); }
BGI_EXPORT int getgraphmode(void) { return bgi_getgraphmode(G); }
BGI_EXPORT void restorecrtmode(void) { bgi_restorecrtmode(G); }
BGI_EXPORT int getmaxmode(void) { return bgi_getmaxmode(G); }
BGI_EXPORT char *getmodename(int mode) { return (char *)bgi_getmodename(G, mode); }
BGI_EXPORT char *getdrivername(void) { return (char *)bgi_getdrivername(G); }
BGI_EXPORT void getmoderange(int gd, int *lo, int *hi) { bgi_getmoderange(G, gd, lo, hi); }

/* Drivers and fonts are built in: registration succeeds and changes nothing. */
BGI_EXPORT int installuserdriver(const char *name, int (*detect)(void)) { (void)name; (void)detect; return VGA; }
/* The linked-in driver and fonts of BGIOBJ: only their addresses matter
 * (register.c). Each does something different so no linker folds them. */
static volatile int linked_object;
BGI_EXPORT void EGAVGA_driver(void) { linked_object = VGA; }
BGI_EXPORT void CGA_driver(void) { linked_object = CGA; }
BGI_EXPORT void Herc_driver(void) { linked_object = HERCMONO; }
BGI_EXPORT void ATT_driver(void) { linked_object = ATT400; }
BGI_EXPORT void PC3270_driver(void) { linked_object = PC3270; }
BGI_EXPORT void IBM8514_driver(void) { linked_object = IBM8514; }
BGI_EXPORT void triplex_font(void) { linked_object = TRIPLEX_FONT; }
BGI_EXPORT void small_font(void) { linked_object = SMALL_FONT; }
BGI_EXPORT void sansserif_font(void) { linked_object = SANS_SERIF_FONT; }
BGI_EXPORT void gothic_font(void) { linked_object = GOTHIC_FONT; }
/* BGIOBJ /F's far objects are data (Turbo C++ declares them int[]) */
BGI_EXPORT int EGAVGA_driver_far[1], CGA_driver_far[1], Herc_driver_far[1], ATT_driver_far[1],
    PC3270_driver_far[1], IBM8514_driver_far[1];
BGI_EXPORT int triplex_font_far[1], small_font_far[1], sansserif_font_far[1], gothic_font_far[1];
BGI_EXPORT int registerbgidriver(void (*driver)(void)) { return bgi_registerbgidriver(G, (const void *)driver); }
BGI_EXPORT int registerbgifont(void (*font)(void)) { return bgi_registerbgifont(G, (const void *)font); }
BGI_EXPORT int registerfarbgidriver(void *driver) { return bgi_registerbgidriver(G, driver); }
BGI_EXPORT int registerfarbgifont(void *font) { return bgi_registerbgifont(G, font); }
/* The flood/scan buffer needs no size here (fills use the heap as they
 * need), but the call returns the previous size, as Borland's does. */
BGI_EXPORT unsigned setgraphbufsize(unsigned size)
{
    static unsigned current = 4096; /* Borland's default */
    unsigned old = current;
    current = size;
    return old;
}
BGI_EXPORT void *_graphgetmem(unsigned size) { return malloc(size); }
BGI_EXPORT void _graphfreemem(void *p, unsigned size) { (void)size; free(p); }

BGI_EXPORT int getmaxx(void) { return bgi_getmaxx(G); }
BGI_EXPORT int getmaxy(void) { return bgi_getmaxy(G); }
BGI_EXPORT int getmaxcolor(void) { return bgi_getmaxcolor(G); }
BGI_EXPORT void getaspectratio(int *xasp, int *yasp) { bgi_getaspectratio(G, xasp, yasp); }
BGI_EXPORT void setaspectratio(int xasp, int yasp) { bgi_setaspectratio(G, xasp, yasp); }

BGI_EXPORT void putpixel(int x, int y, int color) { bgi_putpixel(G, x, y, color); }
BGI_EXPORT unsigned getpixel(int x, int y) { return bgi_getpixel(G, x, y); }
BGI_EXPORT void line(int x1, int y1, int x2, int y2) { bgi_line(G, x1, y1, x2, y2); }
BGI_EXPORT void lineto(int x, int y) { bgi_lineto(G, x, y); }
BGI_EXPORT void linerel(int dx, int dy) { bgi_linerel(G, dx, dy); }
BGI_EXPORT void moveto(int x, int y) { bgi_moveto(G, x, y); }
BGI_EXPORT void moverel(int dx, int dy) { bgi_moverel(G, dx, dy); }
BGI_EXPORT int getx(void) { return bgi_getx(G); }
BGI_EXPORT int gety(void) { return bgi_gety(G); }
BGI_EXPORT void rectangle(int l, int t, int r, int b) { bgi_rectangle(G, l, t, r, b); }
BGI_EXPORT void drawpoly(int n, const int *pts) { bgi_drawpoly(G, n, pts); }
BGI_EXPORT void setlinestyle(int style, unsigned pattern, int thickness) { bgi_setlinestyle(G, style, pattern, thickness); }
BGI_EXPORT void getlinesettings(struct linesettingstype *info) { bgi_getlinesettings(G, info); }
BGI_EXPORT void setwritemode(int mode) { bgi_setwritemode(G, mode); }

BGI_EXPORT void circle(int x, int y, int r) { bgi_circle(G, x, y, r); }
BGI_EXPORT void arc(int x, int y, int st, int end, int r) { bgi_arc(G, x, y, st, end, r); }
BGI_EXPORT void ellipse(int x, int y, int st, int end, int rx, int ry) { bgi_ellipse(G, x, y, st, end, rx, ry); }
BGI_EXPORT void getarccoords(struct arccoordstype *ac) { bgi_getarccoords(G, ac); }

BGI_EXPORT void bar(int l, int t, int r, int b) { bgi_bar(G, l, t, r, b); }
BGI_EXPORT void bar3d(int l, int t, int r, int b, int depth, int top) { bgi_bar3d(G, l, t, r, b, depth, top); }
BGI_EXPORT void fillpoly(int n, const int *pts) { bgi_fillpoly(G, n, pts); }
BGI_EXPORT void fillellipse(int x, int y, int rx, int ry) { bgi_fillellipse(G, x, y, rx, ry); }
BGI_EXPORT void pieslice(int x, int y, int st, int end, int r) { bgi_pieslice(G, x, y, st, end, r); }
BGI_EXPORT void sector(int x, int y, int st, int end, int rx, int ry) { bgi_sector(G, x, y, st, end, rx, ry); }
BGI_EXPORT void floodfill(int x, int y, int border) { bgi_floodfill(G, x, y, border); }
BGI_EXPORT void setfillstyle(int pattern, int color) { bgi_setfillstyle(G, pattern, color); }
BGI_EXPORT void setfillpattern(const char *p, int color) { bgi_setfillpattern(G, p, color); }
BGI_EXPORT void getfillpattern(char *p) { bgi_getfillpattern(G, p); }
BGI_EXPORT void getfillsettings(struct fillsettingstype *info) { bgi_getfillsettings(G, info); }

BGI_EXPORT void outtext(const char *s) { bgi_outtext(G, s); }
BGI_EXPORT void outtextxy(int x, int y, const char *s) { bgi_outtextxy(G, x, y, s); }
BGI_EXPORT void settextstyle(int font, int dir, int size) { bgi_settextstyle(G, font, dir, size); }
BGI_EXPORT void settextjustify(int h, int v) { bgi_settextjustify(G, h, v); }
BGI_EXPORT void setusercharsize(int mx, int dx, int my, int dy) { bgi_setusercharsize(G, mx, dx, my, dy); }
BGI_EXPORT void gettextsettings(struct textsettingstype *info) { bgi_gettextsettings(G, info); }
BGI_EXPORT int textheight(const char *s) { return bgi_textheight(G, s); }
BGI_EXPORT int textwidth(const char *s) { return bgi_textwidth(G, s); }
BGI_EXPORT int installuserfont(const char *name) { return bgi_installuserfont(G, name); }

BGI_EXPORT void setviewport(int l, int t, int r, int b, int clip) { bgi_setviewport(G, l, t, r, b, clip); }
BGI_EXPORT void getviewsettings(struct viewporttype *vp) { bgi_getviewsettings(G, vp); }
BGI_EXPORT void clearviewport(void) { bgi_clearviewport(G); }
BGI_EXPORT void cleardevice(void) { bgi_cleardevice(G); }
BGI_EXPORT void setactivepage(int page) { bgi_setactivepage(G, page); }
BGI_EXPORT void setvisualpage(int page) { bgi_setvisualpage(G, page); }
BGI_EXPORT int getactivepage(void) { return bgi_getactivepage(G); }
BGI_EXPORT int getvisualpage(void) { return bgi_getvisualpage(G); }
BGI_EXPORT void swapbuffers(void) { bgi_swapbuffers(G); }

BGI_EXPORT void setcolor(int color) { bgi_setcolor(G, color); }
BGI_EXPORT int getcolor(void) { return bgi_getcolor(G); }
BGI_EXPORT void setbkcolor(int color) { bgi_setbkcolor(G, color); }
BGI_EXPORT int getbkcolor(void) { return bgi_getbkcolor(G); }
BGI_EXPORT void setpalette(int n, int color) { bgi_setpalette(G, n, color); }
BGI_EXPORT void setallpalette(const struct palettetype *p) { bgi_setallpalette(G, p); }
BGI_EXPORT void setrgbpalette(int n, int r, int g, int b) { bgi_setrgbpalette(G, n, r, g, b); }
BGI_EXPORT void getpalette(struct palettetype *p) { bgi_getpalette(G, p); }
BGI_EXPORT int getpalettesize(void) { return bgi_getpalettesize(G); }

BGI_EXPORT unsigned imagesize(int l, int t, int r, int b) { return bgi_imagesize(G, l, t, r, b); }
BGI_EXPORT void getimage(int l, int t, int r, int b, void *bitmap) { bgi_getimage(G, l, t, r, b, bitmap); }
BGI_EXPORT void putimage(int l, int t, const void *bitmap, int op) { bgi_putimage(G, l, t, bitmap, op); }
BGI_EXPORT void readimagefile(const char *f, int l, int t, int r, int b) { bgi_readimagefile(G, f, l, t, r, b); }
BGI_EXPORT void writeimagefile(const char *f, int l, int t, int r, int b, int active, void *hwnd)
{
    (void)hwnd;
    bgi_writeimagefile(G, f, l, t, r, b, active);
}

BGI_EXPORT int getch(void) { return bgi_getch(G); }
BGI_EXPORT int kbhit(void) { return bgi_kbhit(G); }
BGI_EXPORT void delay(unsigned ms) { bgi_delay(G, ms); }

/* WinBGIm's mouse, on the context's input. */
#define IN (&bgi_the_context.input)
BGI_EXPORT int mousex(void) { return bgi_input_mousex(IN); }
BGI_EXPORT int mousey(void) { return bgi_input_mousey(IN); }
BGI_EXPORT int ismouseclick(int kind) { return bgi_input_ismouseclick(IN, kind); }
BGI_EXPORT void getmouseclick(int kind, int *x, int *y) { bgi_input_getmouseclick(IN, kind, x, y); }
BGI_EXPORT void clearmouseclick(int kind) { bgi_input_clearmouseclick(IN, kind); }
BGI_EXPORT void registermousehandler(int kind, void (*h)(int, int)) { bgi_input_registermousehandler(IN, kind, h); }
