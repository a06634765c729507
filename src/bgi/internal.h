/*
 * internal.h - what the files of the BGI layer (src/bgi/) share.
 */
#ifndef BAREBGI_INTERNAL_H
#define BAREBGI_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include "barebgi.h"
#include "ctx.h"
#include "../base/log.h"
#include "../raster/raster.h"

/* On every function that graphics.h, conio.h, dos.h or barebgi.h declares. */
#define BGI_EXPORT __attribute__((visibility("default")))

/* Records a Borland error code for graphresult(). */
static inline void bgi_seterr(struct bgi *g, int code) { g->result = code; }

/* The one context graphics.h acts on (bgi_current() returns it). */
extern struct bgi bgi_the_context;

/* SIGINT, SIGTERM, SIGHUP on the memory backend (signals.c): the signal
 * waiting to be acted on (the snapshot written, then the program ended by
 * it) at the next library call, 0 if none. Installed at initgraph when there
 * is a snapshot to write, removed at closegraph. */
#include <signal.h>
extern volatile sig_atomic_t bgi_signal_pending;
void bgi_signal_act(struct bgi *g);
void bgi_signals_install(struct bgi *g);
void bgi_signals_remove(void);

/* True in graphics mode; otherwise records grNoInitGraph and returns false.
 * Every drawing call starts with it (and so acts on a pending signal). */
static inline bool bgi_ready(struct bgi *g)
{
    if (bgi_signal_pending)
        bgi_signal_act(g);
    if (g->graphics)
        return true;
    g->result = grNoInitGraph;
    return false;
}

/* The page drawing goes to. */
static inline bgi_canvas *bgi_active(struct bgi *g) { return &g->pages[g->active]; }

/* The clip rectangle in canvas coordinates: the viewport when clipping is on,
 * else the whole screen. */
static inline bgi_rect bgi_clip(const struct bgi *g) { return g->clip; }
/* Sets the viewport (already checked to be on the screen) and the clip. */
void bgi_viewport_set(struct bgi *g, int left, int top, int right, int bottom, bool clip);

/* Viewport-relative to canvas coordinates, exact for any int. */
static inline int64_t bgi_cx(const struct bgi *g, int x) { return (int64_t)g->vp_left + x; }
static inline int64_t bgi_cy(const struct bgi *g, int y) { return (int64_t)g->vp_top + y; }

/* A colour argument as stored in a cell: indices masked to the mode's
 * colours (as VGA planes do), COLOR(r,g,b) kept as is. */
static inline bool bgi_is_rgb(int color) { return IS_RGB_COLOR(color); }
static inline bgi_cell bgi_color_cell(const struct bgi *g, int color)
{
    if (bgi_is_rgb(color))
        return (bgi_cell)color & (BAREBGI_RGB_FLAG | 0xffffffu);
    return (bgi_cell)color & (bgi_cell)g->maxcolor;
}

/* The current pen (colour, line style, thickness, write mode) and fill paint. */
bgi_pen bgi_current_pen(const struct bgi *g);
bgi_paint bgi_current_paint(const struct bgi *g);
/* The pen of curves and of the outlines of filled shapes: Borland draws them
 * solid (whatever the line style) and always COPY, in the line thickness. */
bgi_pen bgi_curve_pen(const struct bgi *g);

/* Clamps an int64 to int (for the CP and reported coordinates). */
static inline int bgi_clamp_int(int64_t v)
{
    return v > INT32_MAX ? INT32_MAX : v < INT32_MIN ? INT32_MIN : (int)v;
}

/* Something was drawn: lazy presentation may show it (see present.c).
 * Only real displays need to look at the clock, every 256th call. */
void bgi_drawn_slow(struct bgi *g);
static inline void bgi_drawn(struct bgi *g)
{
    if (g->display.ops && g->display.ops->present && (++g->drawn_calls & 255u) == 0)
        bgi_drawn_slow(g);
}

/* init.c: BGI_SIZE=WxH when set and valid (else w, h are left alone). */
bool bgi_env_size(int *w, int *h);

/* keys.c: the bytes pushed back for getch (ungetch's one, or the one or
 * two bioskey(1) looked at) and pushing some back (at most two in all). */
int bgi_getch_pushed(struct bgi *g, int bytes[2]);
/* setgraphmode after restorecrtmode: the keys the evdev keyboard kept
 * while the terminal was read in text mode are dropped (keys.c). */
void bgi_keys_leave_text(struct bgi *g);
void bgi_getch_push(struct bgi *g, const int *bytes, int n);

/* palette.c */
void bgi_palette_reset(struct bgi *g);
const uint32_t *bgi_palette_lut(struct bgi *g);

/* The text room's font cache (src/text/text.h). */
struct bgi_fonts *bgi_fonts_new(void);
void bgi_fonts_free(struct bgi_fonts *fonts);
void bgi_fonts_set_driver_dir(struct bgi_fonts *fonts, const char *path);
/* The context's font table, created on first need (NULL: out of memory). */
struct bgi_fonts *bgi_fonts_of(struct bgi *g);

/* putimage's work (image.c): w x h cells (w, h < 2^31) with their top left
 * at canvas (x0, y0), combined by op, clipped to the viewport; widens a byte
 * page for true colours. Also readimagefile's. */
void bgi_put_cells(struct bgi *g, int64_t x0, int64_t y0, int64_t w, int64_t h, const bgi_cell *src, int op);

/* readimagefile's drawing (imagefile_calls.c): im scaled to the rectangle
 * (right/bottom INT_MAX: its own size), viewport-relative, clipped. grOk or
 * grNoLoadMem. Also the image fuzzer's. */
struct bgi_rgb_image;
int bgi_draw_rgb(struct bgi *g, const struct bgi_rgb_image *im, int left, int top, int right, int bottom);

/* Shared by draw.c and fill.c. */
void bgi_outline_rect(struct bgi *g, int64_t l, int64_t t, int64_t r, int64_t b);
int64_t *bgi_poly_points(struct bgi *g, int n, const int *pts);
int64_t bgi_aspect_ry(const struct bgi *g, int r);
void bgi_record_arc(struct bgi *g, int64_t cx, int64_t cy, int64_t rx, int64_t ry, int st, int end);

/* The environment a run is configured by, checked before anything opens
 * (environ.c): a malformed BGI_INPUT, BGI_SIZE or BGI_SNAPSHOT is said
 * (what is wrong, where and why), and the program's exit status becomes
 * BGI_EXIT_ENV_REFUSED whatever main returns; nothing ends the program.
 * The first checks them all for initgraph and returns grOk or what
 * graphresult() becomes (grInvalidMode for BGI_SIZE, grIOerror for the
 * others; the first wrong one's in that order). The second checks BGI_INPUT
 * alone for getch in text mode: 0, or -1 when no keys may be read. */
#define BGI_EXIT_ENV_REFUSED 2
int bgi_check_environment(void);
int bgi_require_good_script(void);
/* BGI_SIZE's syntax: WxH, decimal, each 16..8192 (init.c). Returns 0, or
 * -1 with why. */
int bgi_parse_size(const char *s, int *w, int *h, char *why, size_t whylen);
/* BGI_SNAPSHOT could not be written (err a negative errno): says so, and
 * the program's exit status becomes BGI_EXIT_SNAPSHOT_LOST whatever main
 * returns, so an unattended run does not pass without its result. */
#define BGI_EXIT_SNAPSHOT_LOST 3
void bgi_snapshot_lost(const char *path, int err);
/* A snapshot path's format from its extension: 1 PNG, 0 PPM, -1 neither. */
int bgi_snapshot_format(const char *path);

#endif
