/*
 * textlayer.h - DOS-style text on the graphics screen: what printf, cputs,
 * putch write after initgraph appears at a text cursor in the 8x8 font
 * (the text room's bgi_font8x8 glyphs), and scanf/getchar/fgets read lines
 * typed on the keyboard with echo and Backspace editing.
 *
 * Mechanism: bgi_textlayer_attach_stdio replaces the stdio streams stdin
 * and stdout by fopencookie streams serviced on the program's own thread
 * (cookie write draws into the page; cookie read runs the line editor over
 * the key queue), so nothing races the program's drawing and no thread or
 * pipe is needed. fd 0 and 1 are left as they are; output that bypasses
 * stdio (write(1, ...), C++ iostreams bound to the original FILE) still
 * goes to the console tty, which is not shown in graphics mode.
 * The BGI layer attaches it at initgraph when the backend is a real display
 * and stdout is the console's tty, and detaches it at closegraph; with the
 * memory backend, pipes and tests stdio is left alone.
 *
 * Positions are 1-based as conio's gotoxy/wherex/wherey, relative to the
 * window (conio's window(); at first the whole screen, 80x60 cells on
 * 640x480): text wraps and scrolls inside it. Colours are palette indices.
 */
#ifndef BAREBGI_TEXTLAYER_H
#define BAREBGI_TEXTLAYER_H

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#include "../canvas/canvas.h"
#include "screen.h"

/* What the layer needs from the BGI layer. */
typedef struct bgi_textlayer_host {
    bgi_canvas *(*page)(void *ctx); /* the page text goes to (the active one) */
    void (*drawn)(void *ctx);       /* something was drawn: present lazily */
    /* The next getch() byte, waiting (presenting first) as getch does;
     * -1 at end of input. */
    int (*getkey)(void *ctx);
    void *ctx;
} bgi_textlayer_host;

typedef struct bgi_textlayer {
    bgi_textlayer_host host;
    /* The text screen (screen.h: cells, window, cursor, attribute), of
     * the page's size in 8x8 cells; this layer is its graphics renderer.
     * BLINK is kept in the cells' attributes, not drawn blinking. */
    bgi_tscreen s;
    /* the line being typed for a stdin read, and what is left of the last one */
    char line[512];
    int len, pos;
    /* the streams replaced by attach_stdio */
    FILE *saved_in, *saved_out, *in, *out;
} bgi_textlayer;

/* At initgraph: a blank screen of w / 8 x h / 8 cells (the cells of a
 * previous init are reused). _free: the cells. */
void bgi_textlayer_init(bgi_textlayer *t, const bgi_textlayer_host *host, int w, int h);
void bgi_textlayer_free(bgi_textlayer *t);

/* Writes bytes at the cursor: \n new line (as DOS's CR LF), \r column 1,
 * \b one left (not erasing), \t to the next multiple of 8, \a nothing;
 * others are CP437 glyphs on the background colour. Wraps and scrolls. */
void bgi_textlayer_write(bgi_textlayer *t, const char *s, size_t n);

/* conio's output (cprintf, cputs, putch): as bgi_textlayer_write, except
 * that \n only moves down a line (Turbo C's conio does not translate it
 * into CR LF, unlike printf). */
void bgi_textlayer_cwrite(bgi_textlayer *t, const char *s, size_t n);
/* The cell at 0-based screen column col, row row: character | attribute
 * << 8 (bgi_tscreen's cells), or -1 outside the screen or without cells. */
int bgi_textlayer_cell(const bgi_textlayer *t, int col, int row);

/* The conio calls (bgi room's conio wrappers call these in graphics mode). */
void bgi_textlayer_clrscr(bgi_textlayer *t);
void bgi_textlayer_clreol(bgi_textlayer *t);
void bgi_textlayer_gotoxy(bgi_textlayer *t, int x, int y); /* 1-based; outside: ignored */
int bgi_textlayer_wherex(const bgi_textlayer *t);
int bgi_textlayer_wherey(const bgi_textlayer *t);
void bgi_textlayer_textcolor(bgi_textlayer *t, int color);
void bgi_textlayer_textbackground(bgi_textlayer *t, int color);
/* textattr: foreground bits 0..3, background 4..6, BLINK bit 7. */
void bgi_textlayer_textattr(bgi_textlayer *t, int attr);
int bgi_textlayer_putch(bgi_textlayer *t, int c);
/* window(): 1-based screen cells, inclusive; an invalid one is ignored
 * (returns false). The cursor goes to its top left. */
bool bgi_textlayer_window(bgi_textlayer *t, int left, int top, int right, int bottom);
/* delline/insline: the window's lines from the cursor's move up (the
 * bottom one is cleared) or down (the cursor's is cleared). */
void bgi_textlayer_delline(bgi_textlayer *t);
void bgi_textlayer_insline(bgi_textlayer *t);
int bgi_textlayer_cputs(bgi_textlayer *t, const char *s);

/* Reads one edited line (with its '\n') into t->line, echoing: printable
 * keys are inserted, Backspace erases, Esc clears the line, Enter ends it,
 * extended keys are ignored. Returns its length, 0 at end of input. */
int bgi_textlayer_readline(bgi_textlayer *t);

/* Replaces stdin and stdout (see above); the program's own stdin stays
 * known as bgi_real_stdin() (src/base/realstdin.h: the piped stdin key
 * source reads keys from it, not from the layer, which reads its lines
 * from those keys). Returns 0 or a negative errno. */
int bgi_textlayer_attach_stdio(bgi_textlayer *t);
void bgi_textlayer_detach_stdio(bgi_textlayer *t);

#endif
