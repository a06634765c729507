/* screen.c - see screen.h. */
#include "screen.h"

#include <stdlib.h>
#include <string.h>

#define OP(s, name, ...)                                                                           \
    do {                                                                                           \
        if ((s)->ops && (s)->ops->name)                                                            \
            (s)->ops->name((s)->ctx, __VA_ARGS__);                                                 \
    } while (0)

static void moved(bgi_tscreen *s)
{
    if (s->ops && s->ops->moved)
        s->ops->moved(s->ctx);
}

static uint16_t *at(bgi_tscreen *s, int col, int row)
{
    return &s->cells[(size_t)row * (size_t)s->cols + (size_t)col];
}

/* Columns c0..c1 of rows r0..r1 become blanks of the current attribute. */
static void blank(bgi_tscreen *s, int c0, int r0, int c1, int r1)
{
    if (!s->cells)
        return;
    uint16_t b = (uint16_t)(' ' | s->attr << 8);
    for (int r = r0; r <= r1 && r < s->rows; r++)
        for (int c = c0; c <= c1 && c < s->cols; c++)
            *at(s, c, r) = b;
}

void bgi_tscreen_init(bgi_tscreen *s, int cols, int rows, const bgi_tscreen_ops *ops, void *ctx)
{
    uint16_t *old = s->cells;
    s->cols = cols > 0 ? cols : 1;
    s->rows = rows > 0 ? rows : 1;
    s->x = s->y = s->wl = s->wt = 0;
    s->wr = s->cols - 1;
    s->wb = s->rows - 1;
    s->attr = 0x07;
    s->ops = ops;
    s->ctx = ctx;
    s->cells = realloc(old, (size_t)s->cols * (size_t)s->rows * sizeof *s->cells);
    if (!s->cells)
        free(old);
    blank(s, 0, 0, s->cols - 1, s->rows - 1);
}

void bgi_tscreen_free(bgi_tscreen *s)
{
    free(s->cells);
    s->cells = NULL;
}

int bgi_tscreen_cell(const bgi_tscreen *s, int col, int row)
{
    if (!s->cells || col < 0 || row < 0 || col >= s->cols || row >= s->rows)
        return -1;
    return s->cells[(size_t)row * (size_t)s->cols + (size_t)col];
}

/* The window's rows from..to move one up (dir 1) or down (dir -1). */
static void shift(bgi_tscreen *s, int from, int to, int dir)
{
    if (to >= s->rows)
        to = s->rows - 1;
    if (s->cells && from <= to) {
        size_t w = (size_t)(s->wr - s->wl + 1) * sizeof *s->cells;
        if (dir > 0) {
            for (int r = from; r < to; r++)
                memmove(at(s, s->wl, r), at(s, s->wl, r + 1), w);
            blank(s, s->wl, to, s->wr, to);
        } else {
            for (int r = to; r > from; r--)
                memmove(at(s, s->wl, r), at(s, s->wl, r - 1), w);
            blank(s, s->wl, from, s->wr, from);
        }
    }
    OP(s, shift, from, to, dir, s->attr);
}

/* Down one row, column kept; scrolls at the window's bottom. */
static void linefeed(bgi_tscreen *s)
{
    if (s->y < s->wb)
        s->y++;
    else
        shift(s, s->wt, s->wb, 1);
}

static void glyph(bgi_tscreen *s, unsigned char ch)
{
    if (s->cells && s->x < s->cols && s->y < s->rows)
        *at(s, s->x, s->y) = (uint16_t)(ch | s->attr << 8);
    OP(s, put, s->x, s->y, ch, s->attr);
    if (++s->x > s->wr) {
        s->x = s->wl;
        linefeed(s);
        moved(s);
    }
}

void bgi_tscreen_write(bgi_tscreen *s, const char *buf, size_t n, int flags)
{
    for (size_t i = 0; i < n; i++) {
        unsigned char ch = (unsigned char)buf[i];
        switch (ch) {
        case '\n':
            OP(s, control, ch);
            if (flags & BGI_TS_CRLF)
                s->x = s->wl;
            linefeed(s);
            moved(s);
            continue;
        case '\r':
            OP(s, control, ch);
            s->x = s->wl;
            moved(s);
            continue;
        case '\b':
            OP(s, control, ch);
            if (s->x > s->wl)
                s->x--;
            moved(s);
            continue;
        case '\a':
            OP(s, control, ch);
            continue;
        case '\t':
            if (flags & BGI_TS_TABS) {
                do
                    glyph(s, ' ');
                while ((s->x - s->wl) % 8 != 0 && s->x != s->wl);
                continue;
            }
            break;
        }
        glyph(s, ch);
    }
}

void bgi_tscreen_clrscr(bgi_tscreen *s)
{
    blank(s, s->wl, s->wt, s->wr, s->wb);
    OP(s, clear, s->wl, s->wt, s->wr, s->wb, s->attr, false);
    s->x = s->wl;
    s->y = s->wt;
    moved(s);
}

void bgi_tscreen_clreol(bgi_tscreen *s)
{
    blank(s, s->x, s->y, s->wr, s->y);
    OP(s, clear, s->x, s->y, s->wr, s->y, s->attr, true);
}

void bgi_tscreen_delline(bgi_tscreen *s) { shift(s, s->y, s->wb, 1); }
void bgi_tscreen_insline(bgi_tscreen *s) { shift(s, s->y, s->wb, -1); }

bool bgi_tscreen_gotoxy(bgi_tscreen *s, int x, int y)
{
    if (x < 1 || y < 1 || x > s->wr - s->wl + 1 || y > s->wb - s->wt + 1)
        return false; /* as Turbo C: a position outside the window is ignored */
    s->x = s->wl + x - 1;
    s->y = s->wt + y - 1;
    moved(s);
    return true;
}

int bgi_tscreen_wherex(const bgi_tscreen *s) { return s->x - s->wl + 1; }
int bgi_tscreen_wherey(const bgi_tscreen *s) { return s->y - s->wt + 1; }

bool bgi_tscreen_window(bgi_tscreen *s, int left, int top, int right, int bottom)
{
    if (left < 1 || top < 1 || right > s->cols || bottom > s->rows || left > right || top > bottom)
        return false;
    s->wl = left - 1;
    s->wt = top - 1;
    s->wr = right - 1;
    s->wb = bottom - 1;
    s->x = s->wl;
    s->y = s->wt;
    moved(s);
    return true;
}

void bgi_tscreen_textattr(bgi_tscreen *s, int attr) { s->attr = attr & 0xff; }
void bgi_tscreen_textcolor(bgi_tscreen *s, int color) { s->attr = (s->attr & 0x70) | (color & 0x8f); }
void bgi_tscreen_textbackground(bgi_tscreen *s, int color)
{
    s->attr = (s->attr & 0x8f) | (color & 7) << 4;
}
