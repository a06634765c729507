/* ansi.c - see ansi.h: the ANSI terminal renderer of the text screen model. */
#include "ansi.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#define COLS 80

static bgi_tscreen screen;
static bool made;
static int term_attr = -1; /* what the terminal was last told (-1: not known) */

static bool ansi(void) { return isatty(1); }

/* The terminal's cursor to the model's. */
static void place(void)
{
    if (ansi())
        printf("\033[%d;%dH", screen.y + 1, screen.x + 1);
}

/* CGA colour order (blue=1, red=4) to ANSI's (red=1, blue=4); bright
 * foregrounds as 90..97, BLINK as 5 (a Linux VT stores all of it in its
 * cell attributes exactly as a DOS screen does). */
static void sgr(int a)
{
    static const int ansi_of[8] = { 0, 4, 2, 6, 1, 5, 3, 7 };
    int fg = a & 15, bg = (a >> 4) & 7;
    printf("\033[0;%s%d;%dm", a & 0x80 ? "5;" : "", (fg & 8 ? 90 : 30) + ansi_of[fg & 7],
           40 + ansi_of[bg]);
}

/* The terminal's colours to attr, before text or blanks go out. */
static void sync_attr(int attr)
{
    if (ansi() && term_attr != attr)
        sgr(term_attr = attr);
}

/* Draws screen rows t..b, columns l..r (0-based) from the model's cells. */
static void redraw(int l, int t, int r, int b)
{
    int shown = -1;
    for (int y = t; y <= b; y++) {
        printf("\033[%d;%dH", y + 1, l + 1);
        for (int x = l; x <= r; x++) {
            int c = bgi_tscreen_cell(&screen, x, y);
            int a = c > 0 ? c >> 8 : 0x07, ch = c > 0 ? c & 0xff : ' ';
            if (a != shown)
                sgr(shown = a);
            putchar(ch < 32 || ch == 127 ? ' ' : ch);
        }
    }
    term_attr = shown;
}

static void on_put(void *ctx, int col, int row, unsigned char ch, int attr)
{
    (void)ctx, (void)col, (void)row;
    sync_attr(attr);
    putchar(ch);
}

static void on_clear(void *ctx, int l, int t, int r, int b, int attr, bool eol)
{
    (void)ctx;
    if (!ansi())
        return;
    sync_attr(attr);
    if (eol) { /* the cursor is at l: blanks from there, and back */
        printf("%*s", r - l + 1, "");
        place();
    } else if (l == 0 && t == 0 && r == screen.cols - 1 && b == screen.rows - 1) {
        fputs("\033[2J", stdout);
    } else {
        for (int y = t; y <= b; y++)
            printf("\033[%d;%dH%*s", y + 1, l + 1, r - l + 1, "");
    }
}

static void on_shift(void *ctx, int from, int to, int dir, int attr)
{
    (void)ctx;
    if (!ansi())
        return;
    sync_attr(attr); /* the new line's blanks */
    if (screen.wl == 0 && screen.wr == screen.cols - 1 && from < to) {
        /* The window spans the screen: the terminal scrolls the lines itself
         * (keeping what other output put there), inside a scrolling region. */
        printf("\033[%d;%dr\033[%d;1H%s\033[r", from + 1, to + 1, from + 1, dir > 0 ? "\033[M" : "\033[L");
    } else {
        redraw(screen.wl, from, screen.wr, to);
    }
    place();
}

/* In pipes the controls pass as they are; \a always (the terminal rings). */
static void on_control(void *ctx, unsigned char ch)
{
    (void)ctx;
    if (ch == '\a' || !ansi())
        putchar(ch);
}

static void on_moved(void *ctx)
{
    (void)ctx;
    place();
}

static const bgi_tscreen_ops terminal_ops = {
    .put = on_put, .clear = on_clear, .shift = on_shift, .control = on_control, .moved = on_moved,
};

/* The model, made at first use: 80 x 25, as DOS starts. */
static bgi_tscreen *ts(void)
{
    if (!made) {
        bgi_tscreen_init(&screen, COLS, 25, &terminal_ops, NULL);
        made = true;
    }
    return &screen;
}

void bgi_ts_write(const char *s) { bgi_tscreen_write(ts(), s, strlen(s), 0); }

void bgi_ts_clrscr(void)
{
    bgi_tscreen_clrscr(ts());
    fflush(stdout);
}

void bgi_ts_clreol(void) { bgi_tscreen_clreol(ts()); }

void bgi_ts_delline(void)
{
    bgi_tscreen_delline(ts());
    fflush(stdout);
}

void bgi_ts_insline(void)
{
    bgi_tscreen_insline(ts());
    fflush(stdout);
}

bool bgi_ts_window(int left, int top, int right, int bottom)
{
    return bgi_tscreen_window(ts(), left, top, right, bottom);
}

void bgi_ts_gotoxy(int x, int y) { bgi_tscreen_gotoxy(ts(), x, y); }
int bgi_ts_wherex(void) { return bgi_tscreen_wherex(ts()); }
int bgi_ts_wherey(void) { return bgi_tscreen_wherey(ts()); }
int bgi_ts_attr(void) { return ts()->attr; }
void bgi_ts_textattr(int a) { bgi_tscreen_textattr(ts(), a); }

void bgi_ts_reset(int rows)
{
    bgi_tscreen_init(ts(), COLS, rows, &terminal_ops, NULL);
    term_attr = -1; /* a mode set starts the colours afresh */
    bgi_ts_clrscr();
}

const bgi_tscreen *bgi_ts_screen(void) { return ts(); }
