/*
 * init.c - entering and leaving graphics mode, drivers and modes.
 */
#include <stdio.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "internal.h"
#include "modes.h"
#include "present.h"

static void free_pages(struct bgi *g)
{
    for (int i = 0; i < BGI_MAX_PAGES; i++)
        bgi_canvas_free(&g->pages[i]);
    g->npages = 0;
}

static int alloc_pages(struct bgi *g, int w, int h)
{
    free_pages(g);
    for (int i = 0; i < BGI_MAX_PAGES; i++) {
        if (bgi_canvas_init(&g->pages[i], w, h) < 0) {
            free_pages(g);
            return -1;
        }
    }
    g->npages = BGI_MAX_PAGES;
    return 0;
}

BGI_EXPORT void bgi_graphdefaults(struct bgi *g)
{
    if (!bgi_ready(g))
        return;
    bgi_viewport_set(g, 0, 0, g->w - 1, g->h - 1, true);
    g->cpx = g->cpy = 0;
    g->color = g->maxcolor;
    g->bkcolor = 0;
    g->linestyle = SOLID_LINE;
    g->upattern = 0xFFFF;
    g->thickness = NORM_WIDTH;
    g->writemode = COPY_PUT;
    g->fillpattern = SOLID_FILL;
    g->fillcolor = g->maxcolor;
    memset(g->userfill, 0xff, sizeof g->userfill);
    g->text.font = DEFAULT_FONT;
    g->text.direction = HORIZ_DIR;
    g->text.charsize = 1;
    g->text.horiz = LEFT_TEXT;
    g->text.vert = TOP_TEXT;
    g->text.multx = g->text.divx = g->text.multy = g->text.divy = 1;
    const bgi_mode_info *m = bgi_mode_lookup(g->driver, g->mode);
    g->xasp = m ? m->xasp : 10000;
    g->yasp = 10000;
    bgi_palette_reset(g);
    bgi_canvas_repaint_all(&g->pages[g->visual]);
}

/* BGI_SIZE's limits: at least two 8x8 characters each way (a smaller
 * screen cannot show a line of text), at most 8192 (initwindow's limit; a
 * page of 8192x8192 32-bit cells is already 256 MB). */
#define BGI_SIZE_MIN 16
#define BGI_SIZE_MAX 8192

/* One decimal number of BGI_SIZE at *s, strictly: digits only, no sign, no
 * spaces, within BGI_SIZE_MIN..BGI_SIZE_MAX. Returns the number or -1 with why. */
static long size_number(const char **s, const char *what, char *why, size_t whylen)
{
    const char *p = *s, *start = *s;
    long v = 0;
    if (*p < '0' || *p > '9') {
        snprintf(why, whylen, "the %s is not a decimal number", what);
        return -1;
    }
    while (*p >= '0' && *p <= '9') {
        if (v <= BGI_SIZE_MAX) /* stops growing once too large: no overflow */
            v = v * 10 + (*p - '0');
        p++;
    }
    if (v < BGI_SIZE_MIN || v > BGI_SIZE_MAX) {
        snprintf(why, whylen, "the %s %.*s is %s %d", what, (int)(p - start > 20 ? 20 : p - start), start,
                 v < BGI_SIZE_MIN ? "below" : "above", v < BGI_SIZE_MIN ? BGI_SIZE_MIN : BGI_SIZE_MAX);
        return -1;
    }
    *s = p;
    return v;
}

int bgi_parse_size(const char *e, int *w, int *h, char *why, size_t whylen)
{
    const char *p = e;
    long ew = size_number(&p, "width", why, whylen);
    if (ew < 0)
        return -1;
    if (*p != 'x' && *p != 'X') {
        if (*p)
            snprintf(why, whylen, "expected x after the width, found '%c'", *p);
        else
            snprintf(why, whylen, "no x and height after the width");
        return -1;
    }
    p++;
    long eh = size_number(&p, "height", why, whylen);
    if (eh < 0)
        return -1;
    if (*p) {
        snprintf(why, whylen, "there is more after the height");
        return -1;
    }
    *w = (int)ew;
    *h = (int)eh;
    return 0;
}

/* BGI_SIZE when it is set and valid (bgi_check_environment has made
 * initgraph fail on an invalid one before anything opened). */
bool bgi_env_size(int *w, int *h)
{
    const char *e = getenv("BGI_SIZE");
    char why[128];
    int ew, eh;
    if (e && *e && bgi_parse_size(e, &ew, &eh, why, sizeof why) == 0) {
        *w = ew;
        *h = eh;
        return true;
    }
    return false;
}

/* The logical size: the mode's, or BGI_SIZE=WxH for programs that want more. */
static void mode_size(const bgi_mode_info *m, int *w, int *h)
{
    *w = m->w;
    *h = m->h;
    bgi_env_size(w, h);
}

static bgi_canvas *tl_page(void *ctx) { return bgi_active(ctx); }
static void tl_drawn(void *ctx) { bgi_drawn(ctx); }
static int tl_getkey(void *ctx) { return bgi_getch(ctx); }

/* On a real display printf and scanf show on the graphics screen, as on DOS. */
static void attach_textlayer(struct bgi *g)
{
    bgi_textlayer_host host = { tl_page, tl_drawn, tl_getkey, g };
    bgi_textlayer_init(&g->textlayer, &host, g->w, g->h);
    g->textlayer_on = bgi_textlayer_attach_stdio(&g->textlayer) == 0;
}

/* The term backend's mouse reports, for the input room. */
static bool display_pointer(void *ctx, int x, int y, bool pixels, int *lx, int *ly)
{
    bgi_display *d = ctx;
    return d->ops && d->ops->pointer && d->ops->pointer(d, x, y, pixels, lx, ly);
}

static void at_exit(void)
{
    struct bgi *g = bgi_current();
    if (g->opened)
        bgi_closegraph(g);
}

/* Opens display, pages and input for a w x h screen of `colors` colours. */
static int open_graphics(struct bgi *g, int w, int h, int colors)
{
    static bool atexit_done;
    int refused = bgi_check_environment();
    if (refused != grOk)
        return refused; /* said; nothing opened, an open screen stays */
    if (g->opened)
        bgi_closegraph(g);
    if (alloc_pages(g, w, h) < 0)
        return grNoLoadMem;
    g->w = w;
    g->h = h;
    g->maxcolor = colors - 1;
    g->active = g->visual = 0;
    const char *backend = getenv("BGI_BACKEND");
    if (!backend || strcmp(backend, "memory") != 0)
        bgi_input_prepare(&g->input); /* the keymap, before the VT keyboard goes off */
    if (bgi_display_open(&g->display, backend, w, h) < 0) {
        free_pages(g);
        return grNotDetected;
    }
    bool console = g->display.ops != &bgi_backend_memory;
    const char *rt = getenv("BGI_REALTIME");
    g->realtime = console || (rt && *rt && strcmp(rt, "0") != 0);
    g->idle = false;
    bgi_clock_start(g);
    if (g->display.ops->pointer)
        bgi_input_set_terminal(&g->input, display_pointer, &g->display);
    bgi_input_open(&g->input, console);
    bgi_input_set_screen(&g->input, w, h);
    if (!g->fonts)
        g->fonts = bgi_fonts_new();
    free(g->snapshot_path);
    const char *snap = getenv("BGI_SNAPSHOT");
    g->snapshot_path = snap && *snap ? strdup(snap) : NULL;
    /* The auto fallback has just said why no display opened; without a
     * snapshot the drawing would then vanish without a word. */
    if (!console && !g->snapshot_path && (!backend || strcmp(backend, "memory") != 0))
        bgi_log_info("no display: drawing into memory only; BGI_SNAPSHOT=FILE.png saves the "
                     "picture at closegraph (see barebgi(3))");
    g->opened = true;
    g->graphics = true;
    if (!console)
        bgi_signals_install(g);
    if (!atexit_done) {
        atexit(at_exit);
        atexit_done = true;
    }
    bgi_graphdefaults(g);
    bgi_cleardevice(g);
    /* On the memory backend only when asked (BGI_TEXTLAYER=1): there stdout
     * is normally a pipe a test or CI reads, but a snapshot may want the
     * prompts and answers on the screen, as DOS showed them. */
    const char *tl = getenv("BGI_TEXTLAYER");
    if (console ? isatty(1) : tl && !strcmp(tl, "1"))
        attach_textlayer(g);
    return grOk;
}

BGI_EXPORT void bgi_initgraph(struct bgi *g, int *graphdriver, int *graphmode, const char *path)
{
    /* the DOS directory of the .BGI and .CHR files: drivers are built in,
     * Borland's fonts are looked for there when it is a directory here */
    int driver = graphdriver ? *graphdriver : DETECT;
    int mode = graphmode ? *graphmode : VGAHI;
    if (driver == DETECT) {
        driver = VGA;
        mode = VGAHI;
    }
    const bgi_mode_info *m = NULL;
    int err = grOk;
    if (bgi_mode_max(driver) < 0)
        err = grInvalidDriver;
    else if (!(m = bgi_mode_lookup(driver, mode)))
        err = grInvalidMode;
    if (err == grOk) {
        int w, h;
        mode_size(m, &w, &h);
        g->driver = driver;
        g->mode = mode;
        err = open_graphics(g, w, h, m->colors);
    }
    g->result = err;
    if (err != grOk) {
        if (graphdriver)
            *graphdriver = err;
        return;
    }
    if (graphdriver)
        *graphdriver = driver;
    if (graphmode)
        *graphmode = mode;
    if (g->fonts)
        bgi_fonts_set_driver_dir(g->fonts, path);
}

BGI_EXPORT int bgi_initwindow(struct bgi *g, int width, int height)
{
    if (width < 1 || height < 1 || width > 8192 || height > 8192) {
        g->result = grInvalidMode;
        return -1;
    }
    g->driver = VGA;
    g->mode = VGAHI;
    int err = open_graphics(g, width, height, 16);
    g->result = err;
    return err == grOk ? 0 : -1;
}

BGI_EXPORT void bgi_closegraph(struct bgi *g)
{
    if (bgi_signal_pending)
        bgi_signal_act(g); /* comes back only when already acting */
    if (!g->opened)
        return;
    bgi_signals_remove();
    if (g->graphics)
        bgi_present(g, true);
    if (g->snapshot_path) {
        int r = bgi_snapshot_ctx(g, g->snapshot_path);
        if (r < 0)
            bgi_snapshot_lost(g->snapshot_path, r);
    }
    if (g->textlayer_on) {
        fflush(stdout);
        bgi_textlayer_detach_stdio(&g->textlayer);
        g->textlayer_on = false;
    }
    bgi_input_close(&g->input);
    bgi_display_close(&g->display);
    free_pages(g);
    free(g->snapshot_path);
    g->snapshot_path = NULL;
    g->textlayer_parked = false;
    g->opened = false;
    g->graphics = false;
}

BGI_EXPORT void bgi_detectgraph(struct bgi *g, int *graphdriver, int *graphmode)
{
    (void)g;
    if (graphdriver)
        *graphdriver = VGA;
    if (graphmode)
        *graphmode = VGAHI;
}

BGI_EXPORT void bgi_setgraphmode(struct bgi *g, int mode)
{
    if (!g->opened) {
        g->result = grNoInitGraph;
        return;
    }
    const bgi_mode_info *m = bgi_mode_lookup(g->driver, mode);
    if (!m) {
        g->result = grInvalidMode;
        return;
    }
    int w, h;
    mode_size(m, &w, &h);
    if (w != g->w || h != g->h || m->colors != g->maxcolor + 1) {
        int driver = g->driver;
        g->mode = mode;
        int err = open_graphics(g, w, h, m->colors);
        g->driver = driver;
        g->mode = mode;
        if (err != grOk)
            g->result = err;
        return;
    }
    bool was_text = !g->graphics;
    if (was_text && g->display.ops->resume)
        g->display.ops->resume(&g->display);
    if (was_text)
        bgi_keys_leave_text(g);
    g->display.suspended = false;
    g->mode = mode;
    g->graphics = true;
    bgi_graphdefaults(g);
    bgi_cleardevice(g);
    /* Back in graphics: printf shows on the screen again. */
    if (was_text && g->textlayer_parked)
        attach_textlayer(g);
    g->textlayer_parked = false;
}

BGI_EXPORT int bgi_getgraphmode(struct bgi *g)
{
    /* Also in text mode after restorecrtmode: Borland's own example returns
     * to graphics with setgraphmode(getgraphmode()). */
    if (!g->opened) {
        g->result = grNoInitGraph;
        return grNoInitGraph;
    }
    return g->mode;
}

BGI_EXPORT void bgi_restorecrtmode(struct bgi *g)
{
    if (!g->graphics)
        return;
    bgi_present(g, true);
    /* In text mode printf goes to the terminal again, as on DOS. */
    if (g->textlayer_on) {
        fflush(stdout);
        bgi_textlayer_detach_stdio(&g->textlayer);
        g->textlayer_on = false;
        g->textlayer_parked = true;
    }
    if (g->display.ops->suspend)
        g->display.ops->suspend(&g->display);
    g->display.suspended = true;
    g->graphics = false;
}

BGI_EXPORT int bgi_getmaxmode(struct bgi *g)
{
    if (!bgi_ready(g))
        return grNoInitGraph;
    return bgi_mode_max(g->driver);
}

BGI_EXPORT const char *bgi_getmodename(struct bgi *g, int mode)
{
    const bgi_mode_info *m = bgi_mode_lookup(g->opened ? g->driver : VGA, mode);
    return m ? m->name : "Invalid mode";
}

BGI_EXPORT const char *bgi_getdrivername(struct bgi *g)
{
    return bgi_driver_name(g->opened ? g->driver : VGA);
}

BGI_EXPORT void bgi_getmoderange(struct bgi *g, int driver, int *lo, int *hi)
{
    if (driver == CURRENT_DRIVER)
        driver = g->opened ? g->driver : VGA;
    int max = bgi_mode_max(driver);
    int low = -1;
    for (int m = 0; m <= max; m++) {
        if (bgi_mode_lookup(driver, m)) {
            low = m;
            break;
        }
    }
    if (max < 0) {
        g->result = grInvalidDriver;
        low = max = -1;
    }
    if (lo)
        *lo = low;
    if (hi)
        *hi = max;
}

BGI_EXPORT int bgi_getmaxx(struct bgi *g) { return g->opened ? g->w - 1 : 0; }
BGI_EXPORT int bgi_getmaxy(struct bgi *g) { return g->opened ? g->h - 1 : 0; }
BGI_EXPORT int bgi_getmaxcolor(struct bgi *g) { return g->opened ? g->maxcolor : 15; }

BGI_EXPORT void bgi_getaspectratio(struct bgi *g, int *xasp, int *yasp)
{
    if (xasp)
        *xasp = g->opened ? g->xasp : 10000;
    if (yasp)
        *yasp = g->opened ? g->yasp : 10000;
}

BGI_EXPORT void bgi_setaspectratio(struct bgi *g, int xasp, int yasp)
{
    if (!bgi_ready(g))
        return;
    if (xasp <= 0 || yasp <= 0) {
        bgi_seterr(g, grError);
        return;
    }
    g->xasp = xasp;
    g->yasp = yasp;
}

BGI_EXPORT const char *bgi_backend_name(void)
{
    struct bgi *g = bgi_current();
    return g->opened && g->display.ops ? g->display.ops->name : NULL;
}

BGI_EXPORT int bgi_display_size(int *w, int *h)
{
    struct bgi *g = bgi_current();
    if (!g->opened || !g->display.ops)
        return -ENODEV;
    int dw = g->display.dev_w > 0 ? g->display.dev_w : g->w;
    int dh = g->display.dev_h > 0 ? g->display.dev_h : g->h;
    if (w)
        *w = dw;
    if (h)
        *h = dh;
    return 0;
}
