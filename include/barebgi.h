/*
 * barebgi.h - the native API under graphics.h.
 *
 * One context, `struct bgi`, holds everything a BGI program's state was on
 * DOS: pages, palette, styles, viewport, input. Each bgi_X(g, ...) below does
 * what X(...) of graphics.h does (see its documentation there), on context g
 * instead of the current one; graphics.h's calls are one-line wrappers.
 *
 * Errors: calls record Borland's code in the context (bgi_graphresult);
 * calls that return int return 0 or a negative errno. Nothing here exits the
 * program or prints except through the log handler.
 */
#ifndef BAREBGI_H
#define BAREBGI_H

#include <stdarg.h>
#include <stddef.h>

#include "graphics.h"

#ifdef __cplusplus
extern "C" {
#endif

struct bgi;

/* ---- context ---- */
/* bgi_current - the context graphics.h acts on (created on first use, never NULL). */
struct bgi *bgi_current(void);

/* ---- logging ---- */
enum bgi_log_priority { BGI_LOG_ERROR = 10, BGI_LOG_INFO = 20, BGI_LOG_DEBUG = 30 };
typedef void (*bgi_log_func)(enum bgi_log_priority priority, const char *format, va_list args);
/* Replaces the handler (NULL restores the default: "barebgi: ..." lines on stderr,
 * errors and info only, debug with BGI_DEBUG=1). Misuse is logged with "BUG: ". */
void bgi_set_log_handler(bgi_log_func handler);
/* bgi_log_default - the default handler itself, for a handler of the
 * program's that keeps some lines and passes the others on. */
void bgi_log_default(enum bgi_log_priority priority, const char *format, va_list args);

/* ---- snapshots and the memory backend ---- */
/* bgi_snapshot - writes the visible page as PNG (path ends in .png) or binary PPM.
 * Returns 0 or a negative errno (-ENODEV before initgraph). */
int bgi_snapshot(const char *path);
int bgi_snapshot_ctx(struct bgi *g, const char *path);
/* bgi_backend_name - "drm", "fbdev" or "memory"; NULL outside graphics mode. */
const char *bgi_backend_name(void);
/* bgi_display_size - the device's size in pixels (w, h), which a larger
 * logical screen can fill (initwindow(w, h)); on the memory backend the
 * logical size. Returns 0, or -ENODEV outside graphics mode. */
int bgi_display_size(int *w, int *h);
/* bgi_clock_ms - milliseconds of (virtual, on the memory backend) time since initgraph. */
unsigned long bgi_clock_ms(void);
/* bgi_input_script - queues keys as BGI_INPUT does (same syntax). Returns 0, -EINVAL, or
 * -ENOTSUP for mouse events (they need BGI_INPUT's pacing, see README). */
int bgi_input_script(const char *script);
/* bgi_input_ended - 1 when no key can ever come again (a BGI_INPUT script
 * has run out and nothing else types: getch gives the documented Esc), 0
 * while a keyboard, terminal or script may still type; -ENODEV outside
 * graphics mode. A menu that ignores Esc (bgilab kiosk --no-quit) ends on
 * it all the same: nobody could ever leave it otherwise. */
int bgi_input_ended(void);
/* bgi_settings_refused - 1 when a BGI_ setting of this run was malformed and
 * refused (said on stderr; initgraph failed with graphresult()'s code, and
 * the exit status will be 2), else 0. For a program that would otherwise
 * try something else after the failed initgraph: nothing else can work
 * with the same settings. */
int bgi_settings_refused(void);
/* bgi_visual_rgb - the visible page as 0x00RRGGBB, w*h values, row-major, into
 * out (at least w*h entries). Returns 0 or -ENODEV. For tests and snapshots. */
int bgi_visual_rgb(unsigned *out, int *w, int *h);

/* bgi_sound_frequency - what sound() last set (0 after nosound()): there is no speaker. */
unsigned bgi_sound_frequency(void);

/* ---- native drawing API: bgi_X(g, ...) is graphics.h's X(...) on g ---- */
void bgi_initgraph(struct bgi *g, int *graphdriver, int *graphmode, const char *path);
int bgi_initwindow(struct bgi *g, int width, int height);
void bgi_closegraph(struct bgi *g);
int bgi_graphresult(struct bgi *g);
void bgi_detectgraph(struct bgi *g, int *graphdriver, int *graphmode);
void bgi_graphdefaults(struct bgi *g);
void bgi_setgraphmode(struct bgi *g, int mode);
int bgi_getgraphmode(struct bgi *g);
void bgi_restorecrtmode(struct bgi *g);
int bgi_getmaxmode(struct bgi *g);
const char *bgi_getmodename(struct bgi *g, int mode);
const char *bgi_getdrivername(struct bgi *g);
void bgi_getmoderange(struct bgi *g, int driver, int *lo, int *hi);
int bgi_getmaxx(struct bgi *g);
int bgi_getmaxy(struct bgi *g);
int bgi_getmaxcolor(struct bgi *g);
void bgi_getaspectratio(struct bgi *g, int *xasp, int *yasp);
void bgi_setaspectratio(struct bgi *g, int xasp, int yasp);

void bgi_putpixel(struct bgi *g, int x, int y, int color);
unsigned bgi_getpixel(struct bgi *g, int x, int y);
void bgi_line(struct bgi *g, int x1, int y1, int x2, int y2);
void bgi_lineto(struct bgi *g, int x, int y);
void bgi_linerel(struct bgi *g, int dx, int dy);
void bgi_moveto(struct bgi *g, int x, int y);
void bgi_moverel(struct bgi *g, int dx, int dy);
int bgi_getx(struct bgi *g);
int bgi_gety(struct bgi *g);
void bgi_rectangle(struct bgi *g, int left, int top, int right, int bottom);
void bgi_drawpoly(struct bgi *g, int n, const int *pts);
void bgi_setlinestyle(struct bgi *g, int style, unsigned pattern, int thickness);
void bgi_getlinesettings(struct bgi *g, struct linesettingstype *info);
void bgi_setwritemode(struct bgi *g, int mode);

void bgi_circle(struct bgi *g, int x, int y, int r);
void bgi_arc(struct bgi *g, int x, int y, int st, int end, int r);
void bgi_ellipse(struct bgi *g, int x, int y, int st, int end, int rx, int ry);
void bgi_getarccoords(struct bgi *g, struct arccoordstype *ac);

void bgi_bar(struct bgi *g, int left, int top, int right, int bottom);
void bgi_bar3d(struct bgi *g, int left, int top, int right, int bottom, int depth, int topflag);
void bgi_fillpoly(struct bgi *g, int n, const int *pts);
void bgi_fillellipse(struct bgi *g, int x, int y, int rx, int ry);
void bgi_pieslice(struct bgi *g, int x, int y, int st, int end, int r);
void bgi_sector(struct bgi *g, int x, int y, int st, int end, int rx, int ry);
void bgi_floodfill(struct bgi *g, int x, int y, int border);
void bgi_setfillstyle(struct bgi *g, int pattern, int color);
void bgi_setfillpattern(struct bgi *g, const char *pattern, int color);
void bgi_getfillpattern(struct bgi *g, char *pattern);
void bgi_getfillsettings(struct bgi *g, struct fillsettingstype *info);

void bgi_outtext(struct bgi *g, const char *s);
void bgi_outtextxy(struct bgi *g, int x, int y, const char *s);
void bgi_settextstyle(struct bgi *g, int font, int direction, int charsize);
void bgi_settextjustify(struct bgi *g, int horiz, int vert);
void bgi_setusercharsize(struct bgi *g, int multx, int divx, int multy, int divy);
void bgi_gettextsettings(struct bgi *g, struct textsettingstype *info);
int bgi_textheight(struct bgi *g, const char *s);
int bgi_textwidth(struct bgi *g, const char *s);
int bgi_installuserfont(struct bgi *g, const char *path);
/* registerbgidriver / registerbgifont, the object as an address (far or near). */
int bgi_registerbgidriver(struct bgi *g, const void *driver);
int bgi_registerbgifont(struct bgi *g, const void *font);

void bgi_setviewport(struct bgi *g, int left, int top, int right, int bottom, int clip);
void bgi_getviewsettings(struct bgi *g, struct viewporttype *vp);
void bgi_clearviewport(struct bgi *g);
void bgi_cleardevice(struct bgi *g);
void bgi_setactivepage(struct bgi *g, int page);
void bgi_setvisualpage(struct bgi *g, int page);
int bgi_getactivepage(struct bgi *g);
int bgi_getvisualpage(struct bgi *g);
void bgi_swapbuffers(struct bgi *g);

void bgi_setcolor(struct bgi *g, int color);
int bgi_getcolor(struct bgi *g);
void bgi_setbkcolor(struct bgi *g, int color);
int bgi_getbkcolor(struct bgi *g);
void bgi_setpalette(struct bgi *g, int colornum, int color);
void bgi_setallpalette(struct bgi *g, const struct palettetype *pal);
void bgi_setrgbpalette(struct bgi *g, int colornum, int r, int gr, int b);
void bgi_getpalette(struct bgi *g, struct palettetype *pal);
int bgi_getpalettesize(struct bgi *g);

unsigned bgi_imagesize(struct bgi *g, int left, int top, int right, int bottom);
void bgi_getimage(struct bgi *g, int left, int top, int right, int bottom, void *bitmap);
void bgi_putimage(struct bgi *g, int left, int top, const void *bitmap, int op);

/* ---- image files: PNG (libpng), PPM/PGM (netpbm grammar), BMP ----
 * One loader for the library (readimagefile) and bgilab (image-ops). The
 * kind is told by the first bytes: PNG (any colour type and depth; 16-bit
 * files without gAMA/sRGB taken as sRGB, alpha composed over black), PPM
 * P3/P6 and PGM P2/P5 (maxval 1..65535), BMP 1-, 4- and 8-bit (palette), 24- and
 * 32-bit uncompressed, bottom-up or top-down. Functions return 0 or a
 * negative errno with one line in err (when not NULL) saying why: -ENOENT
 * and such from open, -EISDIR, -EINVAL for a FIFO, device or socket (said
 * what it is: the file is opened without blocking and checked first) or a
 * malformed or unsupported file, -EFBIG over BGI_IMAGE_MAX pixels a side,
 * -ENOMEM. */
#define BGI_IMAGE_MAX 4096
struct bgi_rgb_image {
    int w, h;
    unsigned char *rgb; /* w * h * 3 bytes: R, G, B, rows top first; free with bgi_image_free */
};
int bgi_image_load(const char *path, struct bgi_rgb_image *im, char *err, size_t errlen);
int bgi_image_decode(const void *buf, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen);
/* bgi_image_save - by the name's extension: .bmp (24-bit), .png, .ppm (P6); any other: -EINVAL. */
int bgi_image_save(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen);
void bgi_image_free(struct bgi_rgb_image *im);
/* WinBGIm's readimagefile: the image scaled (nearest pixel) to fill the
 * rectangle (corners in any order, viewport coordinates, clipped); right or
 * bottom INT_MAX: the image's own width / height. On error graphresult is
 * grFileNotFound (no such file), grIOerror (unreadable or malformed, or not
 * a regular file), grNoLoadMem; nothing is drawn and the reason is logged.
 * Returns the graphresult code. */
int bgi_readimagefile(struct bgi *g, const char *path, int left, int top, int right, int bottom);
/* WinBGIm's writeimagefile: the rectangle (clipped to the screen; right or
 * bottom INT_MAX: to its edge) of the active page (active != 0) or the
 * visual one, as the screen shows it, to path: .png, .ppm, else BMP (as
 * WinBGIm writes; a name with another extension is said). grIOerror or
 * grError when it cannot be written. Returns the graphresult code. */
int bgi_writeimagefile(struct bgi *g, const char *path, int left, int top, int right, int bottom, int active);

/* Keyboard and time on context g (conio.h / dos.h counterparts). */
int bgi_getch(struct bgi *g);
int bgi_kbhit(struct bgi *g);
int bgi_ungetch(struct bgi *g, int ch);
void bgi_delay(struct bgi *g, unsigned ms);

#ifdef __cplusplus
}
#endif

#endif
