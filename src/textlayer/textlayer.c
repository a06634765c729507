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

static uint16_t attr_of(const bgi_textlayer *t)
{
    return (uint16_t)((t->fg & 15) | (t->bg & 7) << 4 | (t->blink ? 0x80 : 0));
}

/* The cells of columns c0..c1, rows r0..r1 (screen cells) become blanks
 * of the current attribute, as a DOS clear or scroll leaves them. */
static void cells_blank(bgi_textlayer *t, int c0, int r0, int c1, int r1)
{
    if (!t->cells)
        return;
    uint16_t blank = (uint16_t)(' ' | attr_of(t) << 8);
    for (int r = r0; r <= r1 && r < t->rows; r++)
        for (int c = c0; c <= c1 && c < t->cols; c++)
            t->cells[(size_t)r * (size_t)t->cols + (size_t)c] = blank;
}

void bgi_textlayer_init(bgi_textlayer *t, const bgi_textlayer_host *host, int w, int h)
{
    uint16_t *cells = t->cells; /* a previous initgraph's, reused */
    memset(t, 0, sizeof *t);
    t->host = *host;
    t->cols = w / CW > 0 ? w / CW : 1;
    t->rows = h / CH > 0 ? h / CH : 1;
    t->fg = 7; /* LIGHTGRAY on BLACK, as DOS started */
    t->bg = 0;
    t->wr = t->cols - 1;
    t->wb = t->rows - 1;
    t->cells = realloc(cells, (size_t)t->cols * (size_t)t->rows * sizeof *t->cells);
    if (!t->cells)
        free(cells);
    cells_blank(t, 0, 0, t->cols - 1, t->rows - 1);
}

int bgi_textlayer_cell(const bgi_textlayer *t, int col, int row)
{
    if (!t->cells || col < 0 || row < 0 || col >= t->cols || row >= t->rows)
        return -1;
    return t->cells[(size_t)row * (size_t)t->cols + (size_t)col];
}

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

static void glyph(bgi_textlayer *t, bgi_canvas *c, unsigned char ch)
{
    int px = t->x * CW, py = t->y * CH;
    if (!bgi_canvas_fit(c, (bgi_cell)t->fg) || !bgi_canvas_fit(c, (bgi_cell)t->bg))
        return;
    for (int r = 0; r < CH && py + r < c->h; r++) {
        uint8_t bits = bgi_font8x8[ch][r];
        for (int i = 0; i < CW && px + i < c->w; i++)
            bgi_canvas_set(c, px + i, py + r, (bits & (0x80 >> i)) ? (bgi_cell)t->fg : (bgi_cell)t->bg);
    }
    bgi_canvas_damage(c, px, py, px + CW - 1, py + CH - 1);
    if (t->cells && t->x < t->cols && t->y < t->rows)
        t->cells[(size_t)t->y * (size_t)t->cols + (size_t)t->x] = (uint16_t)(ch | attr_of(t) << 8);
}

static unsigned char *row(bgi_canvas *c, int y) { return bgi_canvas_row_bytes(c, y); }

/* Moves the window's text rows from..to (cells) by one: up (dir 1, row
 * `to` cleared) or down (dir -1, row `from` cleared). */
static void shift_rows(bgi_textlayer *t, bgi_canvas *c, int from, int to, int dir)
{
    int x0 = t->wl * CW, x1 = (t->wr + 1) * CW - 1;
    if (x1 >= c->w)
        x1 = c->w - 1;
    int y0 = from * CH, y1 = (to + 1) * CH - 1;
    if (y1 >= c->h)
        y1 = c->h - 1;
    if (x0 > x1 || y0 > y1)
        return;
    if (t->cells) {
        size_t w = (size_t)(t->wr - t->wl + 1) * sizeof *t->cells;
        int last = to < t->rows ? to : t->rows - 1;
        if (dir > 0) {
            for (int r = from; r < last; r++)
                memmove(&t->cells[(size_t)r * (size_t)t->cols + (size_t)t->wl],
                        &t->cells[(size_t)(r + 1) * (size_t)t->cols + (size_t)t->wl], w);
            cells_blank(t, t->wl, last, t->wr, last);
        } else {
            for (int r = last; r > from; r--)
                memmove(&t->cells[(size_t)r * (size_t)t->cols + (size_t)t->wl],
                        &t->cells[(size_t)(r - 1) * (size_t)t->cols + (size_t)t->wl], w);
            cells_blank(t, t->wl, from, t->wr, from);
        }
    }
    size_t cs = bgi_canvas_cell_size(c), n = (size_t)(x1 - x0 + 1) * cs;
    if (dir > 0) {
        for (int y = y0; y + CH <= y1; y++)
            memmove(row(c, y) + (size_t)x0 * cs, row(c, y + CH) + (size_t)x0 * cs, n);
        fill(c, x0, y1 - CH + 1 > y0 ? y1 - CH + 1 : y0, x1, y1, (bgi_cell)t->bg);
    } else {
        for (int y = y1; y - CH >= y0; y--)
            memmove(row(c, y) + (size_t)x0 * cs, row(c, y - CH) + (size_t)x0 * cs, n);
        fill(c, x0, y0, x1, y0 + CH - 1 < y1 ? y0 + CH - 1 : y1, (bgi_cell)t->bg);
    }
    bgi_canvas_damage(c, x0, y0, x1, y1);
}

static void newline(bgi_textlayer *t, bgi_canvas *c)
{
    t->x = t->wl;
    if (++t->y > t->wb) {
        t->y = t->wb;
        if (c)
            shift_rows(t, c, t->wt, t->wb, 1);
    }
}

/* A line feed: down one row, column kept; scrolls at the window's bottom. */
static void linefeed(bgi_textlayer *t, bgi_canvas *c)
{
    int x = t->x;
    newline(t, c);
    t->x = x;
}

/* crlf: stdio's \n (CR LF, as DOS's text-mode streams), else conio's (LF). */
static void write_text(bgi_textlayer *t, const char *s, size_t n, bool crlf)
{
    bgi_canvas *c = page(t);
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)s[i];
        switch (ch) {
        case '\n':
            if (crlf)
                newline(t, c);
            else
                linefeed(t, c);
            continue;
        case '\r': t->x = t->wl; continue;
        case '\b': if (t->x > t->wl) t->x--; continue;
        case '\a': continue;
        case '\t':
            do
                write_text(t, " ", 1, crlf);
            while ((t->x - t->wl) % 8 != 0 && t->x != t->wl);
            continue;
        }
        if (c)
            glyph(t, c, ch);
        if (++t->x > t->wr)
            newline(t, c);
    }
    if (c && n && t->host.drawn)
        t->host.drawn(t->host.ctx);
}

void bgi_textlayer_write(bgi_textlayer *t, const char *s, size_t n) { write_text(t, s, n, true); }
void bgi_textlayer_cwrite(bgi_textlayer *t, const char *s, size_t n) { write_text(t, s, n, false); }

void bgi_textlayer_clrscr(bgi_textlayer *t)
{
    bgi_canvas *c = page(t);
    if (c) {
        cells_blank(t, t->wl, t->wt, t->wr, t->wb);
        fill(c, t->wl * CW, t->wt * CH, (t->wr + 1) * CW - 1, (t->wb + 1) * CH - 1, (bgi_cell)t->bg);
        if (t->host.drawn)
            t->host.drawn(t->host.ctx);
    }
    t->x = t->wl;
    t->y = t->wt;
}

void bgi_textlayer_clreol(bgi_textlayer *t)
{
    bgi_canvas *c = page(t);
    if (!c)
        return;
    cells_blank(t, t->x, t->y, t->wr, t->y);
    fill(c, t->x * CW, t->y * CH, (t->wr + 1) * CW - 1, t->y * CH + CH - 1, (bgi_cell)t->bg);
    if (t->host.drawn)
        t->host.drawn(t->host.ctx);
}

void bgi_textlayer_gotoxy(bgi_textlayer *t, int x, int y)
{
    if (x < 1 || y < 1 || x > t->wr - t->wl + 1 || y > t->wb - t->wt + 1)
        return; /* as Turbo C: a position outside the window is ignored */
    t->x = t->wl + x - 1;
    t->y = t->wt + y - 1;
}

int bgi_textlayer_wherex(const bgi_textlayer *t) { return t->x - t->wl + 1; }
int bgi_textlayer_wherey(const bgi_textlayer *t) { return t->y - t->wt + 1; }

bool bgi_textlayer_window(bgi_textlayer *t, int left, int top, int right, int bottom)
{
    if (left < 1 || top < 1 || right > t->cols || bottom > t->rows || left > right || top > bottom)
        return false;
    t->wl = left - 1;
    t->wt = top - 1;
    t->wr = right - 1;
    t->wb = bottom - 1;
    t->x = t->wl;
    t->y = t->wt;
    return true;
}

void bgi_textlayer_delline(bgi_textlayer *t)
{
    bgi_canvas *c = page(t);
    if (!c)
        return;
    shift_rows(t, c, t->y, t->wb, 1);
    if (t->host.drawn)
        t->host.drawn(t->host.ctx);
}

void bgi_textlayer_insline(bgi_textlayer *t)
{
    bgi_canvas *c = page(t);
    if (!c)
        return;
    shift_rows(t, c, t->y, t->wb, -1);
    if (t->host.drawn)
        t->host.drawn(t->host.ctx);
}
/* BLINK (128) is kept in the cells' attributes; the pixels do not blink. */
void bgi_textlayer_textcolor(bgi_textlayer *t, int color)
{
    t->fg = color & 0x0f;
    t->blink = (color & 0x80) != 0;
}
void bgi_textlayer_textbackground(bgi_textlayer *t, int color) { t->bg = color & 0x07; }
void bgi_textlayer_textattr(bgi_textlayer *t, int attr)
{
    t->fg = attr & 0x0f;
    t->bg = (attr >> 4) & 0x07;
    t->blink = (attr & 0x80) != 0;
}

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
