/* textscreen.c - see textscreen.h. */
#include "textscreen.h"

#include <linux/kd.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "conio.h"
#include "../base/log.h"

#define COLS 80
#define MAXROWS 50

static int rows = 25;
static int mode_now = C80, mode_before = C80;
/* the cursor, 1-based and relative to the window; the window in 1-based
 * screen cells */
static int cur_x = 1, cur_y = 1;
static int attr = 0x07;
static int term_attr = -1; /* what the terminal was last told (-1: not known) */
static int win_l = 1, win_t = 1, win_r = COLS, win_b = 25;
/* What conio wrote in each cell (character | attribute << 8; 0: not
 * written by conio, shown as a blank when a narrow window moves it). */
static uint16_t shadow[MAXROWS][COLS];

static bool ansi(void) { return isatty(1); }

/* The terminal's cursor to the conio cursor. */
static void place(void)
{
    if (ansi())
        printf("\033[%d;%dH", win_t + cur_y - 1, win_l + cur_x - 1);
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
static void sync_attr(void)
{
    if (ansi() && term_attr != attr)
        sgr(term_attr = attr);
}

static uint16_t blank(void) { return (uint16_t)(' ' | attr << 8); }

static void shadow_fill(int l, int t, int r, int b)
{
    for (int y = t; y <= b; y++)
        for (int x = l; x <= r; x++)
            shadow[y - 1][x - 1] = blank();
}

/* Draws screen rows t..b, columns l..r from the shadow. */
static void redraw(int l, int t, int r, int b)
{
    if (!ansi())
        return;
    int shown = -1;
    for (int y = t; y <= b; y++) {
        printf("\033[%d;%dH", y, l);
        for (int x = l; x <= r; x++) {
            uint16_t c = shadow[y - 1][x - 1];
            int a = c ? c >> 8 : 0x07, ch = c ? c & 0xff : ' ';
            if (a != shown)
                sgr(shown = a);
            putchar(ch < 32 || ch == 127 ? ' ' : ch);
        }
    }
    term_attr = shown;
}

/* Window rows from..to (screen rows) move one up (dir 1: a blank line at
 * the bottom) or down (dir -1: a blank line at the top). */
static void shift(int from, int to, int dir)
{
    size_t n = (size_t)(win_r - win_l + 1) * sizeof shadow[0][0];
    if (dir > 0) {
        for (int y = from; y < to; y++)
            memmove(&shadow[y - 1][win_l - 1], &shadow[y][win_l - 1], n);
        shadow_fill(win_l, to, win_r, to);
    } else {
        for (int y = to; y > from; y--)
            memmove(&shadow[y - 1][win_l - 1], &shadow[y - 2][win_l - 1], n);
        shadow_fill(win_l, from, win_r, from);
    }
    if (!ansi())
        return;
    sync_attr(); /* the new line's blanks */
    if (win_l == 1 && win_r == COLS && from < to) {
        /* The window spans the screen: the terminal scrolls the lines itself
         * (keeping what other output put there), inside a scrolling region. */
        printf("\033[%d;%dr\033[%d;1H%s\033[r", from, to, from, dir > 0 ? "\033[M" : "\033[L");
    } else {
        redraw(win_l, from, win_r, to);
    }
    place();
}

static void linefeed(void)
{
    if (cur_y < win_b - win_t + 1)
        cur_y++;
    else
        shift(win_t, win_b, 1);
}

void bgi_ts_write(const char *s)
{
    bool tty = ansi();
    int w = win_r - win_l + 1;
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        switch (ch) {
        case '\n': /* down only, as Turbo C's conio */
            if (!tty)
                putchar('\n');
            linefeed();
            place();
            continue;
        case '\r':
            if (!tty)
                putchar('\r');
            cur_x = 1;
            place();
            continue;
        case '\b':
            if (!tty)
                putchar('\b');
            if (cur_x > 1)
                cur_x--;
            place();
            continue;
        case '\a':
            putchar('\a');
            continue;
        }
        sync_attr();
        putchar(ch);
        shadow[win_t + cur_y - 2][win_l + cur_x - 2] = (uint16_t)(ch | attr << 8);
        if (++cur_x > w) {
            cur_x = 1;
            linefeed();
            place();
        }
    }
}

void bgi_ts_clrscr(void)
{
    shadow_fill(win_l, win_t, win_r, win_b);
    if (ansi()) {
        sync_attr();
        if (win_l == 1 && win_t == 1 && win_r == COLS && win_b == rows) {
            fputs("\033[2J", stdout);
        } else {
            for (int y = win_t; y <= win_b; y++)
                printf("\033[%d;%dH%*s", y, win_l, win_r - win_l + 1, "");
        }
    }
    cur_x = cur_y = 1;
    place();
    fflush(stdout);
}

void bgi_ts_clreol(void)
{
    int y = win_t + cur_y - 1;
    shadow_fill(win_l + cur_x - 1, y, win_r, y);
    if (ansi()) {
        sync_attr();
        printf("%*s", win_r - win_l + 1 - (cur_x - 1), "");
        place();
    }
}

void bgi_ts_delline(void)
{
    shift(win_t + cur_y - 1, win_b, 1);
    fflush(stdout);
}

void bgi_ts_insline(void)
{
    shift(win_t + cur_y - 1, win_b, -1);
    fflush(stdout);
}

bool bgi_ts_window(int left, int top, int right, int bottom)
{
    if (left < 1 || top < 1 || right > COLS || bottom > rows || left > right || top > bottom)
        return false;
    win_l = left;
    win_t = top;
    win_r = right;
    win_b = bottom;
    cur_x = cur_y = 1;
    place();
    return true;
}

void bgi_ts_gotoxy(int x, int y)
{
    if (x < 1 || y < 1 || x > win_r - win_l + 1 || y > win_b - win_t + 1)
        return; /* Borland ignores positions outside the window */
    cur_x = x;
    cur_y = y;
    place();
}

int bgi_ts_wherex(void) { return cur_x; }
int bgi_ts_wherey(void) { return cur_y; }
int bgi_ts_attr(void) { return attr; }

void bgi_ts_textattr(int a)
{
    attr = a & 0xff;
}

/* The terminal's rows (TIOCGWINSZ), 0 when it does not say. */
static int terminal_rows(void)
{
    struct winsize ws;
    return ioctl(1, TIOCGWINSZ, &ws) == 0 ? ws.ws_row : 0;
}

void bgi_ts_textmode(int mode)
{
    int m = mode == LASTMODE ? mode_before : mode;
    int h = 25;
    switch (m) {
    case BW40:
    case C40:
        bgi_log_info("textmode(%d): 40-column text is shown in 80 columns here", m);
        break;
    case BW80:
    case C80:
    case MONO:
        break;
    case C4350:
        h = 50;
        if (ansi() && terminal_rows() > 0 && terminal_rows() < 50) {
            bgi_log_info("textmode(C4350): the terminal has %d rows, not 50: 25 rows", terminal_rows());
            h = 25;
        }
        break;
    default:
        bgi_log_bug("textmode(%d): not a Turbo C text mode; C80 instead", mode);
        m = C80;
        break;
    }
    mode_before = mode_now;
    mode_now = m;
    rows = h;
    win_l = win_t = 1;
    win_r = COLS;
    win_b = rows;
    bgi_ts_textattr(0x07);
    term_attr = -1; /* a mode set starts the colours afresh */
    bgi_ts_clrscr();
}

/* True when stdout is a Linux virtual terminal (its own cursor sequence). */
static bool linux_vt(void)
{
    int kd;
    return ioctl(1, KDGETMODE, &kd) == 0;
}

void bgi_ts_cursortype(int type)
{
    if (!ansi())
        return;
    /* Hidden; or shown as a block (_SOLIDCURSOR) or an underline
     * (_NORMALCURSOR): the Linux console's "ESC [ ? n c" (6 block, 2
     * underline), DECSCUSR (2 block, 4 underline; steady, as DOS's) on
     * other terminals. */
    if (type == _NOCURSOR)
        fputs("\033[?25l", stdout);
    else if (linux_vt())
        fputs(type == _SOLIDCURSOR ? "\033[?25h\033[?6c" : "\033[?25h\033[?2c", stdout);
    else
        fputs(type == _SOLIDCURSOR ? "\033[?25h\033[2 q" : "\033[?25h\033[4 q", stdout);
    fflush(stdout);
}

void bgi_ts_info(struct text_info *r)
{
    r->winleft = (unsigned char)win_l;
    r->wintop = (unsigned char)win_t;
    r->winright = (unsigned char)win_r;
    r->winbottom = (unsigned char)win_b;
    r->screenwidth = COLS;
    r->screenheight = (unsigned char)rows;
    r->currmode = (unsigned char)mode_now;
}
