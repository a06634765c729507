/*
 * screen.h - the DOS text screen as a model: cells (character and
 * attribute, as a DOS text screen holds them), conio's window, the cursor,
 * the text attribute and the editing operations (write with wrap and
 * scroll, clrscr, clreol, delline, insline, gotoxy, window). One model,
 * two renderers: the graphics page (textlayer.c: 8x8 glyphs on a canvas)
 * and the ANSI terminal (ansi.c: conio's screen before initgraph). The
 * model says what changed through its renderer's operations, after
 * updating the cells, so a renderer can draw from them.
 *
 * Turbo C's semantics: positions outside the window are ignored, text wraps
 * at the window's right edge and scrolls at its bottom, clears and
 * scrolls leave blanks of the current attribute (fg | bg << 4 | BLINK).
 * All coordinates here are 0-based screen cells; the conio calls' 1-based,
 * window-relative ones are converted at the edges (gotoxy, wherex, window).
 */
#ifndef BAREBGI_TEXTLAYER_SCREEN_H
#define BAREBGI_TEXTLAYER_SCREEN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* What a renderer is told. Any may be NULL. */
typedef struct bgi_tscreen_ops {
    /* character ch (any byte but the handled controls) went into the cell
     * at col, row with attribute attr */
    void (*put)(void *ctx, int col, int row, unsigned char ch, int attr);
    /* columns l..r of rows t..b became blanks of attr; eol: by clreol (the
     * cursor is at l, t), else by clrscr */
    void (*clear)(void *ctx, int l, int t, int r, int b, int attr, bool eol);
    /* the window's rows from..to moved one up (dir 1: row `to` blank) or
     * down (dir -1: row `from` blank), blanks of attr */
    void (*shift)(void *ctx, int from, int to, int dir, int attr);
    /* a control character the model acted on (\n \r \b \a), before it
     * moved the cursor */
    void (*control)(void *ctx, unsigned char ch);
    /* the cursor moved other than by one glyph (a control, a wrap, clrscr,
     * gotoxy, window) */
    void (*moved)(void *ctx);
} bgi_tscreen_ops;

typedef struct bgi_tscreen {
    int cols, rows;     /* of the screen */
    int x, y;           /* cursor, 0-based screen cells */
    int wl, wt, wr, wb; /* conio's window, 0-based screen cells, inclusive */
    int attr;           /* fg (0..15) | bg (0..7) << 4 | BLINK (128) */
    /* cols * rows cells: character in the low byte, attribute in the high
     * one (NULL when there was no memory: then only cursor and window are
     * kept and renderers draw nothing from them) */
    uint16_t *cells;
    const bgi_tscreen_ops *ops;
    void *ctx;
} bgi_tscreen;

/* A screen of cols x rows (at least 1 x 1): all blank, attribute 7
 * (LIGHTGRAY on BLACK, as DOS starts), the whole screen as window, the
 * cursor at its top left. s->cells is reused (realloc) when not NULL:
 * zero the struct before the first init. The renderer is told nothing. */
void bgi_tscreen_init(bgi_tscreen *s, int cols, int rows, const bgi_tscreen_ops *ops, void *ctx);
void bgi_tscreen_free(bgi_tscreen *s);

/* Flags of bgi_tscreen_write. */
enum {
    BGI_TS_CRLF = 1, /* \n is CR LF (stdio's text streams), else LF only (conio's) */
    BGI_TS_TABS = 2, /* \t writes blanks to the next multiple of 8 in the window, else it is a glyph */
};
/* Writes n bytes at the cursor: \n new line, \r window's left edge, \b one
 * left (not erasing, not past the edge), \a nothing but the renderer's
 * control; other bytes are glyphs of the current attribute. */
void bgi_tscreen_write(bgi_tscreen *s, const char *buf, size_t n, int flags);

void bgi_tscreen_clrscr(bgi_tscreen *s); /* the window blank, cursor to its top left */
void bgi_tscreen_clreol(bgi_tscreen *s); /* the cursor's line to the window's right edge */
void bgi_tscreen_delline(bgi_tscreen *s);
void bgi_tscreen_insline(bgi_tscreen *s);
/* 1-based, relative to the window; false (and nothing moves) outside it. */
bool bgi_tscreen_gotoxy(bgi_tscreen *s, int x, int y);
int bgi_tscreen_wherex(const bgi_tscreen *s);
int bgi_tscreen_wherey(const bgi_tscreen *s);
/* 1-based screen cells, inclusive; false (ignored) when not a rectangle on
 * the screen. The cursor goes to its top left. */
bool bgi_tscreen_window(bgi_tscreen *s, int left, int top, int right, int bottom);
/* textattr (bits 0..7 kept), textcolor (foreground and BLINK), textbackground. */
void bgi_tscreen_textattr(bgi_tscreen *s, int attr);
void bgi_tscreen_textcolor(bgi_tscreen *s, int color);
void bgi_tscreen_textbackground(bgi_tscreen *s, int color);
/* The cell at 0-based screen col, row: character | attribute << 8, or -1
 * outside the screen or without cells. */
int bgi_tscreen_cell(const bgi_tscreen *s, int col, int row);

#endif
