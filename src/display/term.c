/*
 * term.c - BGI_BACKEND=term: the picture in a terminal, through libchafa
 * (sixel, the kitty graphics protocol, iTerm2 images, or Unicode blocks).
 *
 * The mode comes from BGI_TERM_MODE, else from chafa's terminal database
 * confirmed by the terminal's own answers (term-reply.c); the layout from
 * term-layout.c. Pages are converted into an RGB frame in memory (the
 * converter every backend shares), and chafa encodes what changed: in sixel
 * and symbols mode only the damaged cells (a sixel band is placed at its
 * cell), in kitty mode the damaged bands of a stack of images (each band
 * replaces the image it covers), in iTerm2 mode the damaged tiles of a
 * fixed grid (an image placed at the cursor overwrites the cells under it;
 * the grid bounds how many images the terminal keeps, term.h). At most one
 * frame per refresh_ms: a frame asked for sooner is held back (d->deferred)
 * and sent by the next present. The terminal's modes are undone on every
 * way out through the input room's restore path (restore.c).
 */
#include "display.h"

#include <chafa.h>
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "convert.h"
#include "term.h"
#include "../base/log.h"
#include "../console/restore.h"

extern char **environ;

#define QUERY_TIMEOUT_MS 400
#define SUB 8 /* chafa's symbol cell, in pixels each way */
#define SMALL_AREA 16384 /* pixels chafa encodes on one thread (see encode_cells) */
#define KITTY_BAND 4 /* cell rows per kitty image (see term_present) */

typedef struct term {
    int fd;
    bgi_term_mode want; /* asked for (pixel modes fall back to symbols when too small) */
    bgi_term_layout L;
    ChafaTermInfo *ti;
    ChafaCanvasMode cmode;
    bool pixel_mouse;
    int lw, lh;
    /* pixel modes: the picture's box (nc*cell_w x nr*cell_h RGB8, black
     * around the picture); symbols: the page at scale 1 and the box in
     * sub-pixels */
    uint8_t *frame;
    size_t frame_pitch;
    uint8_t *sub;
    bgi_converter cv;
    bool too_small;
    int need_cols, need_rows;
    bgi_rect pending; /* held back by the frame rate */
    uint64_t last_us;
    uint64_t frame_us; /* at least this long between frames (BGI_TERM_FPS) */
    bool shown_once;
    bool holds_log; /* stderr is this terminal: notices are held (log.c) */
    char notice[256]; /* the last one, on the bottom row when free */
    char leave[200];
    struct sigaction old_winch;
} term;

static volatile sig_atomic_t winch;
static bgi_display *winch_display;

static uint64_t mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
}

static void on_winch(int sig)
{
    (void)sig;
    winch = 1;
    if (winch_display)
        winch_display->redraw = true; /* the BGI layer presents everything soon */
}

static void write_all(int fd, const char *s, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, s, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w < 0 && errno == EAGAIN) {
            struct pollfd p = { .fd = fd, .events = POLLOUT };
            poll(&p, 1, 100);
            continue;
        }
        if (w <= 0)
            return; /* the terminal went away: nothing to show on */
        s += w;
        n -= (size_t)w;
    }
}

static void put(term *t, const char *s) { write_all(t->fd, s, strlen(s)); }

/* ---- asking the terminal ---- */

/* Writes the queries and reads the answers until DA1's (the last) or the
 * timeout, with echo and line buffering off meanwhile. */
static void query(int fd, bgi_term_reply *out, int timeout_ms)
{
    bgi_term_parser p;
    bgi_term_parser_init(&p);
    struct termios saved, raw;
    if (tcgetattr(fd, &saved) != 0) {
        *out = p.r;
        return;
    }
    raw = saved;
    raw.c_lflag &= ~(tcflag_t)(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    tcsetattr(fd, TCSANOW, &raw);
    write_all(fd, bgi_term_queries, strlen(bgi_term_queries));
    uint64_t end = mono_us() + (uint64_t)timeout_ms * 1000u;
    while (!p.r.da1) {
        uint64_t now = mono_us();
        if (now >= end)
            break;
        struct pollfd pf = { .fd = fd, .events = POLLIN };
        int n = poll(&pf, 1, (int)((end - now + 999) / 1000));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        unsigned char buf[256];
        ssize_t got = read(fd, buf, sizeof buf);
        if (got <= 0)
            break;
        bgi_term_parser_feed(&p, buf, (size_t)got);
    }
    tcsetattr(fd, TCSANOW, &saved);
    *out = p.r;
}

/* ---- layout and buffers ---- */

static void free_buffers(term *t)
{
    bgi_converter_free(&t->cv);
    free(t->frame);
    free(t->sub);
    t->frame = t->sub = NULL;
}

/* Window size now: TIOCGWINSZ, the queried cell size when it gives no pixels. */
static void window_size(term *t, int *cols, int *rows, int *cw, int *ch)
{
    struct winsize ws;
    memset(&ws, 0, sizeof ws);
    ioctl(t->fd, TIOCGWINSZ, &ws);
    if (ws.ws_col > 0 && ws.ws_row > 0) {
        *cols = ws.ws_col;
        *rows = ws.ws_row;
    }
    if (ws.ws_xpixel > 0 && ws.ws_ypixel > 0 && ws.ws_col > 0 && ws.ws_row > 0) {
        *cw = ws.ws_xpixel / ws.ws_col;
        *ch = ws.ws_ypixel / ws.ws_row;
    }
}

static int make_layout(term *t, bgi_display *d, int cols, int rows, int cw, int ch)
{
    bool fell = false;
    free_buffers(t);
    int rc = bgi_term_fit(t->want, t->lw, t->lh, cols, rows, cw, ch, &t->L, &fell,
                          &t->need_cols, &t->need_rows);
    t->too_small = rc != 0;
    if (rc) {
        t->L.cols = cols;
        t->L.rows = rows;
        t->L.cell_w = cw;
        t->L.cell_h = ch;
        return rc;
    }
    if (fell && d->w)
        bgi_log_info("term: the window (%dx%d pixels) is smaller than %dx%d: symbols mode",
                     cols * cw, (rows - 1) * ch, t->lw, t->lh);
    const bgi_term_layout *L = &t->L;
    bgi_surface s;
    if (L->mode == BGI_TERM_SYMBOLS) {
        t->frame_pitch = (size_t)t->lw * 3;
        t->frame = calloc((size_t)t->lh, t->frame_pitch);
        t->sub = calloc((size_t)L->sub_w * (size_t)L->sub_h, 3);
        s = (bgi_surface){ t->frame, t->frame_pitch, t->lw, t->lh, BGI_PIX_BGR888 };
    } else {
        /* rows at a multiple of 4 bytes: libchafa 1.12 (smolscale) steps
         * from row to row in 32-bit words, and an odd pitch (215 cells of 6
         * pixels: 3,870 bytes) came out sheared, 2 bytes a row */
        t->frame_pitch = ((size_t)L->nc * (size_t)L->cell_w * 3 + 3) & ~(size_t)3;
        /* + 6 rows: a sixel band is read up to the next multiple of 6 */
        t->frame = calloc((size_t)L->nr * (size_t)L->cell_h + 6, t->frame_pitch);
        s = (bgi_surface){ t->frame ? t->frame + (size_t)L->py * t->frame_pitch + (size_t)L->px * 3
                                    : NULL,
                           t->frame_pitch, t->lw * L->scale, t->lh * L->scale, BGI_PIX_BGR888 };
    }
    if (!t->frame || (L->mode == BGI_TERM_SYMBOLS && !t->sub))
        return -ENOMEM;
    rc = bgi_converter_init(&t->cv, &s, t->lw, t->lh, L->scale);
    if (rc)
        return rc;
    /* what a kiosk may lay out for (bgi_display_size): the largest picture
     * this window shows at scale 1 (pixel modes), or as densely as symbols may */
    bgi_term_capacity(L->mode, cols, rows, cw, ch, &d->dev_w, &d->dev_h);
    if (L->mode == BGI_TERM_SYMBOLS) {
        d->ox = L->c0;
        d->oy = L->r0;
    } else {
        d->ox = L->c0 * L->cell_w + L->px;
        d->oy = L->r0 * L->cell_h + L->py;
    }
    d->scale = L->scale;
    d->format = bgi_term_mode_name(L->mode);
    return 0;
}

/* ---- chafa ---- */

static ChafaCanvas *new_canvas(term *t, int cols, int rows, int cell_h)
{
    ChafaCanvasConfig *cfg = chafa_canvas_config_new();
    chafa_canvas_config_set_geometry(cfg, cols, rows);
    switch (t->L.mode) {
    case BGI_TERM_SIXEL: chafa_canvas_config_set_pixel_mode(cfg, CHAFA_PIXEL_MODE_SIXELS); break;
    case BGI_TERM_KITTY: chafa_canvas_config_set_pixel_mode(cfg, CHAFA_PIXEL_MODE_KITTY); break;
    case BGI_TERM_ITERM: chafa_canvas_config_set_pixel_mode(cfg, CHAFA_PIXEL_MODE_ITERM2); break;
    case BGI_TERM_SYMBOLS: break;
    }
    if (t->L.mode == BGI_TERM_SYMBOLS) {
        chafa_canvas_config_set_canvas_mode(cfg, t->cmode);
        ChafaSymbolMap *map = chafa_symbol_map_new();
        /* blocks, halves, quadrants and sextants: what a drawing is made of */
        chafa_symbol_map_add_by_tags(map, CHAFA_SYMBOL_TAG_BLOCK | CHAFA_SYMBOL_TAG_SPACE |
                                              CHAFA_SYMBOL_TAG_SOLID | CHAFA_SYMBOL_TAG_HALF |
                                              CHAFA_SYMBOL_TAG_QUAD | CHAFA_SYMBOL_TAG_SEXTANT);
        chafa_canvas_config_set_symbol_map(cfg, map);
        chafa_symbol_map_unref(map);
        chafa_canvas_config_set_cell_geometry(cfg, SUB, SUB);
        /* a page has no photographs: exact colours, no dithering */
        chafa_canvas_config_set_dither_mode(cfg, CHAFA_DITHER_MODE_NONE);
        chafa_canvas_config_set_preprocessing_enabled(cfg, FALSE);
    } else {
        chafa_canvas_config_set_cell_geometry(cfg, t->L.cell_w, cell_h);
        /* Sixel: xterm's fixed 240 colours (the 6x6x6 cube and the grey
         * ramp), not a palette built per frame. libchafa 1.12's per-frame
         * palette (median cut of a sample) merges a page's rarer colours:
         * the kiosk's yellow title came out (197,197,143), its white text
         * (238,238,238), and each damaged band got a palette of its own. The
         * fixed one gives every EGA colour within 10/255 (85 is shown as 95,
         * 170 as 175), the same colour in every band, and costs a third of
         * the time (no palette to build). Kitty and iTerm2 take 24-bit RGB. */
        chafa_canvas_config_set_canvas_mode(cfg, t->L.mode == BGI_TERM_SIXEL
                                                     ? CHAFA_CANVAS_MODE_INDEXED_240
                                                     : CHAFA_CANVAS_MODE_TRUECOLOR);
        chafa_canvas_config_set_dither_mode(cfg, CHAFA_DITHER_MODE_NONE);
    }
    ChafaCanvas *c = chafa_canvas_new(cfg);
    chafa_canvas_config_unref(cfg);
    return c;
}

static void emit_pos(term *t, GString *out, int col, int row)
{
    char seq[CHAFA_TERM_SEQ_LENGTH_MAX + 1];
    char *e = chafa_term_info_emit_cursor_to_pos(t->ti, seq, (guint)col, (guint)row);
    g_string_append_len(out, seq, e - seq);
}

/* The cells [a, b] of a box of n cells that source range [lo, hi] of a
 * picture of src pixels touches, when cell k covers src*k/n .. src*(k+1)/n. */
static void cell_span(int lo, int hi, int n, int src, int *a, int *b)
{
    *a = (int)((long long)lo * n / src);
    *b = (int)((long long)hi * n / src);
    while (*a > 0 && (long long)src * *a / n > lo)
        (*a)--;
    while (*b < n - 1 && (long long)src * (*b + 1) / n <= hi)
        (*b)++;
}

/* Box-averages the page's pixels into sub-pixel rows [y0, y1) of the box. */
static void downscale(term *t, int y0, int y1, int x0, int x1)
{
    const bgi_term_layout *L = &t->L;
    for (int y = y0; y < y1; y++) {
        int sy0 = (int)((long long)y * t->lh / L->sub_h);
        int sy1 = (int)((long long)(y + 1) * t->lh / L->sub_h);
        if (sy1 <= sy0)
            sy1 = sy0 + 1;
        uint8_t *dst = t->sub + ((size_t)y * (size_t)L->sub_w + (size_t)x0) * 3;
        for (int x = x0; x < x1; x++, dst += 3) {
            int sx0 = (int)((long long)x * t->lw / L->sub_w);
            int sx1 = (int)((long long)(x + 1) * t->lw / L->sub_w);
            if (sx1 <= sx0)
                sx1 = sx0 + 1;
            unsigned r = 0, g = 0, b = 0, n = 0;
            for (int sy = sy0; sy < sy1; sy++) {
                const uint8_t *p = t->frame + (size_t)sy * t->frame_pitch + (size_t)sx0 * 3;
                for (int sx = sx0; sx < sx1; sx++, p += 3) {
                    r += p[0];
                    g += p[1];
                    b += p[2];
                }
                n += (unsigned)(sx1 - sx0);
            }
            dst[0] = (uint8_t)((r + n / 2) / n);
            dst[1] = (uint8_t)((g + n / 2) / n);
            dst[2] = (uint8_t)((b + n / 2) / n);
        }
    }
}

/* Cells [ca..cb] x [ra..rb] of the picture's box, encoded, into out; in
 * kitty mode, replace: the image there before goes first. */
static void encode_cells(term *t, GString *out, int ca, int cb, int ra, int rb, bool replace)
{
    const bgi_term_layout *L = &t->L;
    int nc = cb - ca + 1, nr = rb - ra + 1;
    /* chafa sizes a sixel image in whole rows of 6 pixels (scaling what it
     * is given to that): give it rows of 6, the band's picture rows rounded
     * up (what lies below is the frame's own content, or black) */
    int c_h = nr, c_cell_h = L->cell_h;
    if (L->mode == BGI_TERM_SIXEL) {
        int top = ra * L->cell_h, end = (rb + 1) * L->cell_h;
        int pic_end = L->py + t->lh * L->scale;
        if (end > pic_end)
            end = pic_end;
        c_cell_h = 6;
        c_h = (end - top + 5) / 6;
    }
    ChafaCanvas *c = new_canvas(t, nc, c_h, c_cell_h);
    if (!c)
        return;
    /* chafa spreads an image over a thread per core; for a small damaged
     * area (an animation's moving square) starting them costs more CPU than
     * the work (0.70 against 0.25 ms for 32x32 in bench-term), so one */
    int threads = chafa_get_n_threads();
    long long area = L->mode == BGI_TERM_SYMBOLS ? (long long)nc * nr * SUB * SUB
                                                 : (long long)nc * L->cell_w * c_h * c_cell_h;
    if (area < SMALL_AREA)
        chafa_set_n_threads(1);
    if (L->mode == BGI_TERM_SYMBOLS) {
        downscale(t, ra * SUB, (rb + 1) * SUB, ca * SUB, (cb + 1) * SUB);
        const uint8_t *px = t->sub + ((size_t)ra * SUB * (size_t)L->sub_w + (size_t)ca * SUB) * 3;
        chafa_canvas_draw_all_pixels(c, CHAFA_PIXEL_RGB8, px, nc * SUB, nr * SUB,
                                     L->sub_w * 3);
        GString *s = chafa_canvas_print(c, t->ti);
        /* one line per cell row: each goes to its place */
        const char *p = s->str, *end = s->str + s->len;
        for (int row = ra; row <= rb && p < end; row++) {
            const char *nl = memchr(p, '\n', (size_t)(end - p));
            if (!nl)
                nl = end;
            emit_pos(t, out, L->c0 + ca, L->r0 + row);
            g_string_append_len(out, p, nl - p);
            p = nl + 1;
        }
        g_string_free(s, TRUE);
    } else {
        const uint8_t *px = t->frame + (size_t)ra * (size_t)L->cell_h * t->frame_pitch +
                            (size_t)ca * (size_t)L->cell_w * 3;
        chafa_canvas_draw_all_pixels(c, CHAFA_PIXEL_RGB8, px, nc * L->cell_w, c_h * c_cell_h,
                                     (int)t->frame_pitch);
        emit_pos(t, out, L->c0 + ca, L->r0 + ra);
        if (replace) /* the image under the cursor goes, its memory too */
            g_string_append(out, "\033_Ga=d,d=C\033\\");
        GString *s = chafa_canvas_print(c, t->ti);
        g_string_append_len(out, s->str, (gssize)s->len);
        g_string_free(s, TRUE);
    }
    chafa_canvas_unref(c);
    if (area < SMALL_AREA)
        chafa_set_n_threads(threads);
}

/* ---- the terminal's modes ---- */

/* The last notice on the bottom row, when the picture leaves it free (pixel
 * modes always do; symbols when the window is taller than the picture), cut
 * at the window's width; control bytes shown as '?'. */
static void draw_notice(term *t)
{
    const bgi_term_layout *L = &t->L;
    if (!t->notice[0] || t->too_small || L->r0 + L->nr >= L->rows)
        return;
    GString *out = g_string_new(NULL);
    emit_pos(t, out, 0, L->rows - 1);
    g_string_append(out, "\033[0m\033[40m\033[37m\033[2K");
    int shown = 0;
    for (const unsigned char *p = (const unsigned char *)t->notice; *p; p++) {
        bool starts_char = (*p & 0xC0) != 0x80;
        if (starts_char && ++shown > L->cols - 1)
            break;
        g_string_append_c(out, *p < 0x20 || *p == 0x7f ? '?' : (char)*p);
    }
    g_string_append(out, "\033[0m\033[40m");
    write_all(t->fd, out->str, out->len);
    g_string_free(out, TRUE);
}

/* bgi_log_hold's show: a notice while the picture is up. */
static void show_notice(const char *line, void *arg)
{
    term *t = arg;
    snprintf(t->notice, sizeof t->notice, "%s", line);
    draw_notice(t);
}

/* Is stderr this terminal (a notice written there would land in the
 * picture)? /dev/tty, the controlling terminal, counts as this one. */
static bool stderr_is(int fd)
{
    struct stat a, b;
    return isatty(2) && fstat(2, &a) == 0 && fstat(fd, &b) == 0 &&
           (a.st_rdev == b.st_rdev || a.st_rdev == makedev(5, 0));
}

static void enter_screen(term *t)
{
    /* alternate screen, cursor hidden, no wrap (a full last column must not
     * scroll), black, mouse: any motion (for mousex/mousey), SGR coordinates */
    put(t, "\033[?1049h\033[?25l\033[?7l\033[0m\033[40m\033[2J\033[?1003h\033[?1006h");
    if (t->pixel_mouse)
        put(t, "\033[?1016h");
    bgi_restore_tty_output(t->fd, t->leave);
    /* notices wait for the normal screen (and show on the free bottom row) */
    t->holds_log = stderr_is(t->fd);
    t->notice[0] = '\0';
    if (t->holds_log)
        bgi_log_hold(show_notice, t);
}

static void leave_screen(term *t)
{
    put(t, t->leave);
    bgi_restore_tty_output_done();
    if (t->holds_log)
        bgi_log_release();
    t->holds_log = false;
}

/* The notice shown in the window while it is too small (and nothing else),
 * wrapped at its width and centred (a narrow window must still say it all). */
static void show_too_small(term *t)
{
    char msg[160];
    snprintf(msg, sizeof msg, "barebgi: the window is too small: %dx%d cells; %dx%d needs %dx%d",
             t->L.cols, t->L.rows, t->lw, t->lh, t->need_cols, t->need_rows);
    int cols = t->L.cols > 0 ? t->L.cols : 1, rows = t->L.rows > 0 ? t->L.rows : 1;
    /* greedy word wrap: [start, end) of each line */
    int starts[40], lens[40], n = 0;
    for (int at = 0, len = (int)strlen(msg); at < len && n < 40;) {
        while (msg[at] == ' ')
            at++;
        int end = at + cols < len ? at + cols : len;
        if (end < len) { /* break at the last space that fits, else cut the word */
            int sp = end;
            while (sp > at && msg[sp] != ' ')
                sp--;
            if (sp > at)
                end = sp;
        }
        starts[n] = at;
        lens[n++] = end - at;
        at = end;
    }
    if (n > rows)
        n = rows;
    GString *out = g_string_new("\033[0m\033[40m\033[2J");
    for (int i = 0; i < n; i++) {
        emit_pos(t, out, (cols - lens[i]) / 2, (rows - n) / 2 + i);
        g_string_append_len(out, msg + starts[i], lens[i]);
    }
    write_all(t->fd, out->str, out->len);
    g_string_free(out, TRUE);
}

/* ---- backend ---- */

static bool is_linux_vt(int fd)
{
    struct stat st;
    return fstat(fd, &st) == 0 && S_ISCHR(st.st_mode) && major(st.st_rdev) == 4 &&
           minor(st.st_rdev) >= 1 && minor(st.st_rdev) <= 63;
}

static void term_free(term *t)
{
    free_buffers(t);
    if (t->ti)
        chafa_term_info_unref(t->ti);
    if (t->fd >= 0)
        close(t->fd);
    free(t);
}

/* The mode from BGI_TERM_MODE, else chafa's database and the answers. */
/* What chafa's database says of the terminal (before it is supplemented). */
typedef struct db_says {
    bool kitty, sixel, iterm;
} db_says;

static int choose_mode(term *t, const bgi_term_reply *r, db_says db, char *why, size_t whylen,
                       char *how, size_t howlen)
{
    const char *env = getenv("BGI_TERM_MODE");
    if (env && *env) {
        bgi_term_mode_parse(env, &t->want); /* checked at open */
        snprintf(how, howlen, "BGI_TERM_MODE=%s", env);
        return 0;
    }
    bool db_kitty = db.kitty, db_sixel = db.sixel, db_iterm = db.iterm;
    t->want = BGI_TERM_SYMBOLS;
    if (!r->da1) {
        snprintf(how, howlen, "no answer to the terminal queries in %d ms", QUERY_TIMEOUT_MS);
    } else if (r->kitty) {
        t->want = BGI_TERM_KITTY;
        snprintf(how, howlen, "the terminal answered the kitty graphics query");
    } else if (r->sixel) {
        t->want = BGI_TERM_SIXEL;
        snprintf(how, howlen, "the terminal reports sixel graphics");
    } else if (db_iterm && !db_kitty && !db_sixel) {
        t->want = BGI_TERM_ITERM;
        snprintf(how, howlen, "chafa's terminal database: iTerm2 images");
    } else if (db_kitty || db_sixel) {
        snprintf(how, howlen, "chafa's database says %s but the terminal did not confirm it",
                 db_kitty ? "kitty" : "sixel");
    } else {
        snprintf(how, howlen, "no pixel graphics reported");
    }
    return 0;
}

/* Symbols' colours. chafa's database is generous (it gives plain "xterm"
 * 24-bit colour), so 24 bits only when the terminal says so (COLORTERM, a
 * -direct TERM) or chafa recognised the terminal itself by its own variable;
 * else 256 for a TERM that says 256, else 16. */
static ChafaCanvasMode colour_mode(ChafaTermInfo *ti)
{
    const char *ct = getenv("COLORTERM"), *tn = getenv("TERM");
    static const char *const own[] = { "KITTY_WINDOW_ID", "VTE_VERSION", "WEZTERM_EXECUTABLE",
                                       "KONSOLE_VERSION", "WT_SESSION", "TERM_PROGRAM" };
    bool known = false;
    for (unsigned i = 0; i < sizeof own / sizeof own[0]; i++)
        known |= getenv(own[i]) != NULL;
    if ((ct && (strcmp(ct, "truecolor") == 0 || strcmp(ct, "24bit") == 0)) ||
        (tn && strstr(tn, "-direct")) ||
        (known && chafa_term_info_have_seq(ti, CHAFA_TERM_SEQ_SET_COLOR_FGBG_DIRECT)))
        return CHAFA_CANVAS_MODE_TRUECOLOR;
    if (tn && strstr(tn, "256"))
        return CHAFA_CANVAS_MODE_INDEXED_240; /* 240: leaves the 16 the user may have changed */
    return CHAFA_CANVAS_MODE_INDEXED_16;
}

static const char *colour_name(ChafaCanvasMode m)
{
    return m == CHAFA_CANVAS_MODE_TRUECOLOR ? "24-bit colour"
           : m == CHAFA_CANVAS_MODE_INDEXED_240 ? "256 colours" : "16 colours";
}

static int term_open(bgi_display *d, int w, int h, char *why, size_t whylen)
{
    if (!isatty(1)) {
        snprintf(why, whylen, "standard output is not a terminal (a pipe or a file)");
        return -ENOTTY;
    }
    if (d->probing && is_linux_vt(1)) {
        /* the console's own backends (drm, fbdev) draw there; they failed */
        snprintf(why, whylen, "standard output is a Linux console, left to drm and fbdev "
                              "(BGI_BACKEND=term draws there in text cells)");
        return -ENOTTY;
    }
    const char *tn = getenv("TERM");
    if (!tn || !*tn || strcmp(tn, "dumb") == 0) {
        snprintf(why, whylen, "TERM=%s: this terminal cannot place text or pictures",
                 tn && *tn ? tn : "(unset)");
        return -ENOTTY;
    }
    const char *tm = getenv("BGI_TERM_MODE");
    bgi_term_mode m;
    if (tm && *tm && bgi_term_mode_parse(tm, &m) != 0) {
        snprintf(why, whylen, "BGI_TERM_MODE=%s: unknown (use sixel, kitty, iterm or symbols)", tm);
        return -EINVAL;
    }
    term *t = calloc(1, sizeof *t);
    if (!t) {
        snprintf(why, whylen, "out of memory");
        return -ENOMEM;
    }
    t->lw = w;
    t->lh = h;
    /* BGI_TERM_FPS: fewer frames for a slow link; 0: every present (benchmarks) */
    t->frame_us = (uint64_t)d->ops->refresh_ms * 1000u;
    const char *fps = getenv("BGI_TERM_FPS");
    if (fps && *fps) {
        char *end;
        long v = strtol(fps, &end, 10);
        if (*end || v < 0 || v > 1000)
            bgi_log_error("term: BGI_TERM_FPS=%s: not 0..1000; at most 30 frames a second", fps);
        else
            t->frame_us = v ? 1000000u / (uint64_t)v : 0;
    }
    char *name = ttyname(1);
    t->fd = name ? open(name, O_RDWR | O_NOCTTY | O_CLOEXEC) : -1;
    if (t->fd < 0)
        t->fd = fcntl(1, F_DUPFD_CLOEXEC, 3);
    if (t->fd < 0) {
        int e = errno;
        snprintf(why, whylen, "standard output: %s", strerror(e));
        free(t);
        return -e;
    }
    /* what chafa knows of this terminal, with every sequence it lacks from
     * chafa's fallback (the answers decide what is used, not the database) */
    ChafaTermDb *db = chafa_term_db_get_default();
    t->ti = chafa_term_db_detect(db, environ);
    db_says says = {
        chafa_term_info_have_seq(t->ti, CHAFA_TERM_SEQ_BEGIN_KITTY_IMMEDIATE_IMAGE_V1),
        chafa_term_info_have_seq(t->ti, CHAFA_TERM_SEQ_BEGIN_SIXELS),
        chafa_term_info_have_seq(t->ti, CHAFA_TERM_SEQ_BEGIN_ITERM2_IMAGE),
    };
    t->cmode = colour_mode(t->ti);
    ChafaTermInfo *fb = chafa_term_db_get_fallback_info(db);
    chafa_term_info_supplement(t->ti, fb);
    chafa_term_info_unref(fb);
    bgi_term_reply r;
    query(t->fd, &r, QUERY_TIMEOUT_MS);
    char how[160] = "";
    int rc = choose_mode(t, &r, says, why, whylen, how, sizeof how);
    if (rc) {
        term_free(t);
        return rc;
    }
    t->pixel_mouse = r.pixel_mouse == 1;
    int cols = r.cols > 0 ? r.cols : 80, rows = r.rows > 0 ? r.rows : 24;
    int cw = r.cell_w, ch = r.cell_h;
    if ((cw <= 0 || ch <= 0) && r.win_w > 0 && r.win_h > 0 && r.cols > 0 && r.rows > 0) {
        cw = r.win_w / r.cols;
        ch = r.win_h / r.rows;
    }
    window_size(t, &cols, &rows, &cw, &ch);
    if (t->want != BGI_TERM_SYMBOLS && (cw <= 0 || ch <= 0)) {
        bgi_log_info("term: the terminal did not tell its cell size in pixels: assuming 10x20");
        cw = 10;
        ch = 20;
    }
    rc = make_layout(t, d, cols, rows, cw, ch);
    if (rc == -ENOSPC) {
        snprintf(why, whylen,
                 "the terminal (%dx%d cells) is too small for %dx%d: it needs %dx%d (enlarge "
                 "the window or use a smaller font)",
                 cols, rows, w, h, t->need_cols, t->need_rows);
        term_free(t);
        return rc;
    }
    if (rc) {
        snprintf(why, whylen, "%s", strerror(-rc));
        term_free(t);
        return rc;
    }
    snprintf(t->leave, sizeof t->leave, "%s\033[0m\033[?1016l\033[?1006l\033[?1003l\033[?1000l"
             "\033[?7h\033[?25h\033[?1049l",
             t->L.mode == BGI_TERM_KITTY ? "\033_Ga=d,d=A\033\\" : "");
    const char *where = is_linux_vt(t->fd) ? "a Linux console" : tn;
    if (t->L.mode == BGI_TERM_SYMBOLS && t->L.reduced)
        bgi_log_info("term: %s in symbols mode (%s; %s), %dx%d cells for %dx%d: reduced, "
                     "thin lines may fade; %dx%d cells show every pixel", where,
                     colour_name(t->cmode), how, t->L.nc, t->L.nr, w, h, t->L.full_cols,
                     t->L.full_rows);
    else if (t->L.mode == BGI_TERM_SYMBOLS)
        bgi_log_info("term: %s in symbols mode (%s; %s), %dx%d cells for %dx%d", where,
                     colour_name(t->cmode), how, t->L.nc, t->L.nr, w, h);
    else
        bgi_log_info("term: %s in %s mode (%s), %dx%d cells of %dx%d pixels, scale %d", where,
                     bgi_term_mode_name(t->L.mode), how, cols, rows, t->L.cell_w, t->L.cell_h,
                     t->L.scale);
    d->priv = t;
    t->pending = bgi_rect_empty();
    enter_screen(t);
    winch = 0;
    winch_display = d;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_winch;
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGWINCH, &sa, &t->old_winch);
    return 0;
}

/* The window changed size: a new layout, the screen cleared. */
static void relayout(bgi_display *d, term *t)
{
    winch = 0;
    int cols = t->L.cols, rows = t->L.rows, cw = t->L.cell_w, ch = t->L.cell_h;
    window_size(t, &cols, &rows, &cw, &ch);
    make_layout(t, d, cols, rows, cw, ch);
    put(t, t->L.mode == BGI_TERM_KITTY ? "\033_Ga=d,d=A\033\\\033[0m\033[40m\033[2J"
                                       : "\033[0m\033[40m\033[2J");
    draw_notice(t);
}

static int term_present(bgi_display *d, const bgi_canvas *page, const uint32_t *lut, bgi_rect r,
                        bool whole)
{
    term *t = d->priv;
    if (d->suspended)
        return 0;
    bgi_rect all = { 0, 0, page->w - 1, page->h - 1 };
    if (winch) {
        relayout(d, t);
        r = all;
        t->shown_once = false;
    }
    if (t->too_small) {
        show_too_small(t);
        d->deferred = false;
        return 0;
    }
    if (whole || !t->shown_once)
        r = all;
    r = bgi_rect_union(r, t->pending);
    if (bgi_rect_is_empty(r))
        return 0;
    /* at most one frame per refresh_ms: sooner ones wait for the next present */
    uint64_t now = mono_us();
    if (t->shown_once && now - t->last_us < t->frame_us) {
        t->pending = r;
        d->deferred = true;
        return 0;
    }
    t->pending = bgi_rect_empty();
    d->deferred = false;
    t->last_us = now;
    bgi_convert(&t->cv, page, lut, r);
    const bgi_term_layout *L = &t->L;
    int ca, cb, ra, rb;
    if (L->mode == BGI_TERM_SYMBOLS) {
        cell_span(r.x0, r.x1, L->nc, t->lw, &ca, &cb);
        cell_span(r.y0, r.y1, L->nr, t->lh, &ra, &rb);
    } else {
        bgi_term_damage_cells(L, r.x0, r.y0, r.x1, r.y1, &ca, &cb, &ra, &rb);
        if (L->mode == BGI_TERM_KITTY) {
            /* a stack of images of KITTY_BAND cell rows: the damaged bands
             * are replaced, the others stay (one image would be resent
             * whole, 1.7 MB for a moving square; an image per row would put
             * a small image on one thread each, see encode_cells) */
            ca = 0;
            cb = L->nc - 1;
            ra = ra / KITTY_BAND * KITTY_BAND;
        } else if (L->mode == BGI_TERM_ITERM) {
            /* the damaged cells' tiles, one image at the cursor (term.h):
             * it lies inside the box, whose last row is above the free
             * bottom row, so placing it never scrolls the screen */
            bgi_term_iterm_tiles(L, &ca, &cb, &ra, &rb);
        }
    }
    GString *out = g_string_sized_new(4096);
    if (L->mode == BGI_TERM_KITTY) {
        bool every = ra == 0 && rb >= L->nr - 1;
        if (every) /* every image goes (their memory too), then the new stack */
            g_string_append(out, "\033_Ga=d,d=A\033\\");
        for (int b = ra; b <= rb && b < L->nr; b += KITTY_BAND) {
            int last = b + KITTY_BAND - 1 < L->nr ? b + KITTY_BAND - 1 : L->nr - 1;
            encode_cells(t, out, ca, cb, b, last, !every);
        }
    } else {
        encode_cells(t, out, ca, cb, ra, rb, false);
    }
    write_all(t->fd, out->str, out->len);
    g_string_free(out, TRUE);
    t->shown_once = true;
    return 0;
}

static void term_close(bgi_display *d)
{
    term *t = d->priv;
    if (!t)
        return;
    sigaction(SIGWINCH, &t->old_winch, NULL);
    winch_display = NULL;
    if (!d->suspended)
        leave_screen(t);
    term_free(t);
    d->priv = NULL;
}

static void term_suspend(bgi_display *d)
{
    term *t = d->priv;
    leave_screen(t);
    d->suspended = true;
}

static int term_resume(bgi_display *d)
{
    term *t = d->priv;
    enter_screen(t);
    winch = 1; /* the window may have changed meanwhile */
    t->shown_once = false;
    d->suspended = false;
    d->redraw = true;
    return 0;
}

static bool term_pointer(bgi_display *d, int x, int y, bool pixels, int *lx, int *ly)
{
    term *t = d->priv;
    if (!t || t->too_small) {
        *lx = *ly = 0;
        return false;
    }
    return bgi_term_to_logical(&t->L, t->lw, t->lh, x, y, pixels && t->pixel_mouse, lx, ly);
}

const bgi_backend_ops bgi_backend_term = {
    .name = "term",
    .open = term_open,
    .close = term_close,
    .present = term_present,
    .suspend = term_suspend,
    .resume = term_resume,
    .refresh_ms = 33,
    .pointer = term_pointer,
};
