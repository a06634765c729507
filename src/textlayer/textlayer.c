/* textlayer.c - see textlayer.h. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>

#include "../base/realstdin.h"
#include "../text/font8x8.h"
#include "textlayer.h"

#define CW 8
#define CH 8

/* ---- the graphics page renderer of the model (screen.h) ---- */

static bgi_canvas *page(bgi_textlayer *t) { return t->host.page ? t->host.page(t->host.ctx) : NULL; }

static void fill(bgi_canvas *c, int x0, int y0, int x1, int y1, bgi_cell v)
{
    if (x1 >= c->w)
        x1 = c->w - 1;
    if (y1 >= c->h)
        y1 = c->h - 1;
    if (!bgi_canvas_fit(c, v))
        return;
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++)
            bgi_canvas_set(c, x, y, v);
    bgi_canvas_damage(c, x0, y0, x1, y1);
}

static bgi_cell fg_of(int attr) { return (bgi_cell)(attr & 15); }
static bgi_cell bg_of(int attr) { return (bgi_cell)((attr >> 4) & 7); }

static void draw_glyph(void *ctx, int col, int row, unsigned char ch, int attr)
{
    bgi_canvas *c = page(ctx);
    int px = col * CW, py = row * CH;
    bgi_cell fg = fg_of(attr), bg = bg_of(attr);
    if (!c || !bgi_canvas_fit(c, fg) || !bgi_canvas_fit(c, bg))
        return;
    for (int r = 0; r < CH && py + r < c->h; r++) {
        uint8_t bits = bgi_font8x8[ch][r];
        for (int i = 0; i < CW && px + i < c->w; i++)
            bgi_canvas_set(c, px + i, py + r, (bits & (0x80 >> i)) ? fg : bg);
    }
    bgi_canvas_damage(c, px, py, px + CW - 1, py + CH - 1);
}

static void draw_clear(void *ctx, int l, int t, int r, int b, int attr, bool eol)
{
    (void)eol;
    bgi_canvas *c = page(ctx);
    if (c)
        fill(c, l * CW, t * CH, (r + 1) * CW - 1, (b + 1) * CH - 1, bg_of(attr));
}

static unsigned char *row(bgi_canvas *c, int y) { return bgi_canvas_row_bytes(c, y); }

/* The window's text rows from..to (cells) move by one: up (dir 1, row
 * `to` cleared) or down (dir -1, row `from` cleared). */
static void draw_shift(void *ctx, int from, int to, int dir, int attr)
{
    bgi_textlayer *t = ctx;
    bgi_canvas *c = page(t);
    if (!c)
        return;
    int x0 = t->s.wl * CW, x1 = (t->s.wr + 1) * CW - 1;
    if (x1 >= c->w)
        x1 = c->w - 1;
    int y0 = from * CH, y1 = (to + 1) * CH - 1;
    if (y1 >= c->h)
        y1 = c->h - 1;
    if (x0 > x1 || y0 > y1)
        return;
    size_t cs = bgi_canvas_cell_size(c), n = (size_t)(x1 - x0 + 1) * cs;
    if (dir > 0) {
        for (int y = y0; y + CH <= y1; y++)
            memmove(row(c, y) + (size_t)x0 * cs, row(c, y + CH) + (size_t)x0 * cs, n);
        fill(c, x0, y1 - CH + 1 > y0 ? y1 - CH + 1 : y0, x1, y1, bg_of(attr));
    } else {
        for (int y = y1; y - CH >= y0; y--)
            memmove(row(c, y) + (size_t)x0 * cs, row(c, y - CH) + (size_t)x0 * cs, n);
        fill(c, x0, y0, x1, y0 + CH - 1 < y1 ? y0 + CH - 1 : y1, bg_of(attr));
    }
    bgi_canvas_damage(c, x0, y0, x1, y1);
}

static const bgi_tscreen_ops page_ops = {
    .put = draw_glyph, .clear = draw_clear, .shift = draw_shift,
};

void bgi_textlayer_init(bgi_textlayer *t, const bgi_textlayer_host *host, int w, int h)
{
    bgi_tscreen s = {.cells = t->s.cells}; /* a previous initgraph's cells, reused */
    memset(t, 0, sizeof *t);
    t->host = *host;
    t->s = s;
    bgi_tscreen_init(&t->s, w / CW, h / CH, &page_ops, t);
}

void bgi_textlayer_free(bgi_textlayer *t) { bgi_tscreen_free(&t->s); }

int bgi_textlayer_cell(const bgi_textlayer *t, int col, int row) { return bgi_tscreen_cell(&t->s, col, row); }

/* Something was drawn (when there is a page to draw to): present lazily. */
static void drawn(bgi_textlayer *t)
{
    if (t->host.drawn && page(t))
        t->host.drawn(t->host.ctx);
}

void bgi_textlayer_write(bgi_textlayer *t, const char *s, size_t n)
{
    bgi_tscreen_write(&t->s, s, n, BGI_TS_CRLF | BGI_TS_TABS);
    if (n)
        drawn(t);
}

/* conio's: \n is a line feed only, as Turbo C's cprintf */
void bgi_textlayer_cwrite(bgi_textlayer *t, const char *s, size_t n)
{
    bgi_tscreen_write(&t->s, s, n, BGI_TS_TABS);
    if (n)
        drawn(t);
}

void bgi_textlayer_clrscr(bgi_textlayer *t)
{
    bgi_tscreen_clrscr(&t->s);
    drawn(t);
}

void bgi_textlayer_clreol(bgi_textlayer *t)
{
    bgi_tscreen_clreol(&t->s);
    drawn(t);
}

void bgi_textlayer_gotoxy(bgi_textlayer *t, int x, int y) { bgi_tscreen_gotoxy(&t->s, x, y); }
int bgi_textlayer_wherex(const bgi_textlayer *t) { return bgi_tscreen_wherex(&t->s); }
int bgi_textlayer_wherey(const bgi_textlayer *t) { return bgi_tscreen_wherey(&t->s); }

bool bgi_textlayer_window(bgi_textlayer *t, int left, int top, int right, int bottom)
{
    return bgi_tscreen_window(&t->s, left, top, right, bottom);
}

void bgi_textlayer_delline(bgi_textlayer *t)
{
    bgi_tscreen_delline(&t->s);
    drawn(t);
}

void bgi_textlayer_insline(bgi_textlayer *t)
{
    bgi_tscreen_insline(&t->s);
    drawn(t);
}

/* BLINK (128) is kept in the cells' attributes; the pixels do not blink. */
void bgi_textlayer_textcolor(bgi_textlayer *t, int color) { bgi_tscreen_textcolor(&t->s, color); }
void bgi_textlayer_textbackground(bgi_textlayer *t, int color) { bgi_tscreen_textbackground(&t->s, color); }
void bgi_textlayer_textattr(bgi_textlayer *t, int attr) { bgi_tscreen_textattr(&t->s, attr); }

int bgi_textlayer_putch(bgi_textlayer *t, int c)
{
    char b = (char)c;
    bgi_textlayer_cwrite(t, &b, 1);
    return c & 0xff;
}

int bgi_textlayer_cputs(bgi_textlayer *t, const char *s)
{
    size_t n = strlen(s);
    bgi_textlayer_cwrite(t, s, n);
    return n ? (unsigned char)s[n - 1] : 0;
}

/* ---- the line editor ---- */

int bgi_textlayer_readline(bgi_textlayer *t)
{
    t->len = t->pos = 0;
    for (;;) {
        int k = t->host.getkey ? t->host.getkey(t->host.ctx) : -1;
        if (k < 0) { /* end of input: what was typed, then EOF */
            return t->len;
        }
        if (k == 0) { /* an extended key: its scan code follows, both ignored */
            t->host.getkey(t->host.ctx);
            continue;
        }
        if (k == 13 || k == 10) {
            t->line[t->len++] = '\n';
            bgi_textlayer_write(t, "\n", 1);
            return t->len;
        }
        if (k == 8 || k == 127) {
            if (t->len > 0) {
                t->len--;
                bgi_textlayer_write(t, "\b \b", 3);
            }
            continue;
        }
        if (k == 27) {
            while (t->len > 0) {
                t->len--;
                bgi_textlayer_write(t, "\b \b", 3);
            }
            continue;
        }
        if (k == 26 && t->len == 0) /* Ctrl+Z on an empty line: end of file, as DOS */
            return 0;
        if (k < 32 && k != 9)
            continue;
        if (t->len < (int)sizeof t->line - 1) {
            char b = (char)k;
            t->line[t->len++] = b;
            bgi_textlayer_write(t, &b, 1);
        }
    }
}

/* ---- stdio streams ---- */

static ssize_t cookie_write(void *cookie, const char *buf, size_t n)
{
    bgi_textlayer_write(cookie, buf, n);
    return (ssize_t)n;
}

static ssize_t cookie_read(void *cookie, char *buf, size_t n)
{
    bgi_textlayer *t = cookie;
    if (t->pos >= t->len) {
        /* whatever the program printed as a prompt shows before we wait */
        if (t->out)
            fflush(t->out);
        if (bgi_textlayer_readline(t) == 0)
            return 0;
        t->pos = 0;
    }
    size_t k = (size_t)(t->len - t->pos) < n ? (size_t)(t->len - t->pos) : n;
    memcpy(buf, t->line + t->pos, k);
    t->pos += (int)k;
    return (ssize_t)k;
}

int bgi_textlayer_attach_stdio(bgi_textlayer *t)
{
    if (t->in)
        return 0;
    cookie_io_functions_t outf = {.write = cookie_write};
    cookie_io_functions_t inf = {.read = cookie_read};
    FILE *out = fopencookie(t, "w", outf);
    FILE *in = fopencookie(t, "r", inf);
    if (!out || !in) {
        if (out)
            fclose(out);
        if (in)
            fclose(in);
        return -ENOMEM;
    }
    fflush(stdout);
    setvbuf(out, NULL, _IONBF, 0); /* as on DOS, printf shows at once */
    t->saved_in = stdin;
    t->saved_out = stdout;
    bgi_real_stdin_set(stdin);
    t->in = in;
    t->out = out;
    stdin = in;
    stdout = out;
    return 0;
}

void bgi_textlayer_detach_stdio(bgi_textlayer *t)
{
    if (!t->in)
        return;
    if (stdout == t->out)
        stdout = t->saved_out;
    if (stdin == t->in)
        stdin = t->saved_in;
    bgi_real_stdin_set(NULL);
    fclose(t->out);
    fclose(t->in);
    t->in = t->out = NULL;
}
