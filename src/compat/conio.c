/*
 * conio.c - conio.h. Keys come from the context's input queue; text goes to
 * stdout, with ANSI sequences for cursor and colour only when stdout is a
 * terminal (in pipes and tests the text stays plain).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "conio.h"
#include "graphics.h"
#include "../bgi/internal.h"

BGI_EXPORT int getche(void)
{
    int c = bgi_getch(bgi_current());
    if (c > 0) {
        putchar(c == 13 ? '\n' : c);
        fflush(stdout);
    }
    return c;
}

BGI_EXPORT int ungetch(int ch) { return bgi_ungetch(bgi_current(), ch); }

static bool ansi(void) { return isatty(1); }

/* In graphics mode on a real display the text goes to the DOS text layer.
 * stdout is flushed first, so what the program printf'd before lands before
 * what a conio call does. */
static bgi_textlayer *layer(void)
{
    struct bgi *g = bgi_current();
    if (!g->textlayer_on)
        return NULL;
    fflush(stdout);
    return &g->textlayer;
}

/* The text cursor, 1-based and relative to the window, as conio's; the
 * window in 1-based screen cells (an 80x25 screen, as Turbo C's C80). */
static int cur_x = 1, cur_y = 1;
static int attr = 0x07;
static int win_l = 1, win_t = 1, win_r = 80, win_b = 25;

/* The terminal's cursor to the conio cursor. */
static void place(void)
{
    if (ansi())
        printf("\033[%d;%dH", win_t + cur_y - 1, win_l + cur_x - 1);
}

BGI_EXPORT void clrscr(void)
{
    if (layer()) {
        bgi_textlayer_clrscr(layer());
        return;
    }
    if (ansi()) {
        if (win_l == 1 && win_t == 1 && win_r == 80 && win_b == 25) {
            fputs("\033[2J\033[H", stdout);
        } else {
            for (int y = win_t; y <= win_b; y++)
                printf("\033[%d;%dH%*s", y, win_l, win_r - win_l + 1, "");
        }
    }
    cur_x = cur_y = 1;
    place();
    fflush(stdout);
}

BGI_EXPORT void clreol(void)
{
    if (layer()) {
        bgi_textlayer_clreol(layer());
        return;
    }
    if (ansi()) {
        printf("%*s", win_r - win_l + 1 - (cur_x - 1), "");
        place();
    }
}

/* delline/insline on a terminal: the lines from the cursor's to the
 * window's bottom, through a scrolling region (whole terminal lines). */
static void shift_lines(const char *op)
{
    if (!ansi())
        return;
    printf("\033[%d;%dr\033[%d;1H%s\033[r", win_t + cur_y - 1, win_b, win_t + cur_y - 1, op);
    place();
    fflush(stdout);
}

BGI_EXPORT void delline(void)
{
    if (layer()) {
        bgi_textlayer_delline(layer());
        return;
    }
    shift_lines("\033[M");
}

BGI_EXPORT void insline(void)
{
    if (layer()) {
        bgi_textlayer_insline(layer());
        return;
    }
    shift_lines("\033[L");
}

BGI_EXPORT void window(int left, int top, int right, int bottom)
{
    if (layer()) {
        if (!bgi_textlayer_window(layer(), left, top, right, bottom))
            bgi_log_bug("window(%d, %d, %d, %d): not a rectangle on the screen, ignored", left, top,
                        right, bottom);
        return;
    }
    if (left < 1 || top < 1 || right > 80 || bottom > 25 || left > right || top > bottom) {
        bgi_log_bug("window(%d, %d, %d, %d): not a rectangle on the 80x25 screen, ignored", left,
                    top, right, bottom);
        return;
    }
    win_l = left;
    win_t = top;
    win_r = right;
    win_b = bottom;
    cur_x = cur_y = 1;
    place();
}

BGI_EXPORT void gotoxy(int x, int y)
{
    if (layer()) {
        bgi_textlayer_gotoxy(layer(), x, y);
        return;
    }
    if (x < 1 || y < 1 || x > win_r - win_l + 1 || y > win_b - win_t + 1)
        return; /* Borland ignores positions outside the window */
    cur_x = x;
    cur_y = y;
    place();
}

BGI_EXPORT int wherex(void)
{
    return layer() ? bgi_textlayer_wherex(layer()) : cur_x;
}
BGI_EXPORT int wherey(void)
{
    return layer() ? bgi_textlayer_wherey(layer()) : cur_y;
}

static void apply_attr(void)
{
    if (!ansi())
        return;
    /* CGA colour order (blue=1, red=4) to ANSI's (red=1, blue=4). */
    static const int ansi_of[8] = { 0, 4, 2, 6, 1, 5, 3, 7 };
    int fg = attr & 15, bg = (attr >> 4) & 7;
    printf("\033[0;%d;%dm", (fg & 8 ? 90 : 30) + ansi_of[fg & 7], 40 + ansi_of[bg]);
}

BGI_EXPORT void textcolor(int c)
{
    if (layer())
        bgi_textlayer_textcolor(layer(), c & 15);
    attr = (attr & 0x70) | (c & 0x8f);
    apply_attr();
}
BGI_EXPORT void textbackground(int c)
{
    if (layer())
        bgi_textlayer_textbackground(layer(), c & 7);
    attr = (attr & 0x8f) | ((c & 7) << 4);
    apply_attr();
}
BGI_EXPORT void textattr(int a)
{
    if (layer()) {
        bgi_textlayer_textcolor(layer(), a & 15);
        bgi_textlayer_textbackground(layer(), (a >> 4) & 7);
    }
    attr = a & 0xff;
    apply_attr();
}
BGI_EXPORT void highvideo(void) { textcolor((attr & 15) | 8); }
BGI_EXPORT void lowvideo(void) { textcolor(attr & 7); }
BGI_EXPORT void normvideo(void) { textattr(0x07); }

/* Follows the cursor over text written to the terminal (conio's LF only
 * moves down; CR returns), wrapping and scrolling inside the window. */
static void advance(const char *s)
{
    int w = win_r - win_l + 1, h = win_b - win_t + 1;
    for (; *s; s++) {
        if (*s == '\n') {
            cur_y++;
        } else if (*s == '\r') {
            cur_x = 1;
        } else if (*s == '\b') {
            if (cur_x > 1)
                cur_x--;
        } else if (++cur_x > w) {
            cur_x = 1;
            cur_y++;
        }
        if (cur_y > h)
            cur_y = h;
    }
}

/* Text to the terminal. In a window smaller than the screen each character
 * is placed, so that lines wrap at the window's right edge. */
static void emit(const char *s)
{
    if (!ansi() || (win_l == 1 && win_r == 80)) {
        fputs(s, stdout);
        advance(s);
        return;
    }
    for (; *s; s++) {
        char one[2] = { *s, 0 };
        if (*s != '\n' && *s != '\r')
            fputc(*s, stdout);
        advance(one);
        place();
    }
}

BGI_EXPORT int cprintf(const char *fmt, ...)
{
    /* Any length: Borland's returns the number of characters output, all
     * of them written; a short stack buffer serves the usual prompt */
    char small[1024], *buf = small;
    va_list ap, again;
    va_start(ap, fmt);
    va_copy(again, ap);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n >= (int)sizeof small) {
        buf = malloc((size_t)n + 1);
        if (buf)
            vsnprintf(buf, (size_t)n + 1, fmt, again);
    }
    va_end(again);
    if (n < 0 || !buf)
        return -1; /* EOF: a bad format, or no memory for the whole text */
    if (layer())
        bgi_textlayer_write(layer(), buf, (size_t)n);
    else
        emit(buf);
    if (buf != small)
        free(buf);
    return n;
}

BGI_EXPORT int cputs(const char *s)
{
    if (!s)
        return EOF;
    if (layer()) {
        return bgi_textlayer_cputs(layer(), s);
    }
    emit(s);
    return 0;
}

BGI_EXPORT int putch(int c)
{
    char s[2] = { (char)c, 0 };
    if (layer()) {
        return bgi_textlayer_putch(layer(), c);
    }
    emit(s);
    return c & 0xff;
}

BGI_EXPORT void textmode(int mode)
{
    struct bgi *g = bgi_current();
    if (mode != C80 && mode != LASTMODE)
        bgi_log_debug("textmode(%d): only the 80x25 colour screen (C80) exists here", mode);
    if (g->graphics)
        bgi_restorecrtmode(g);
    win_l = win_t = 1;
    win_r = 80;
    win_b = 25;
    textattr(0x07);
    clrscr();
}

BGI_EXPORT void _setcursortype(int type)
{
    if (type != _NOCURSOR && type != _SOLIDCURSOR && type != _NORMALCURSOR) {
        bgi_log_bug("_setcursortype(%d): not _NOCURSOR, _SOLIDCURSOR or _NORMALCURSOR", type);
        return;
    }
    /* the graphics screen's text layer draws no cursor: only the terminal's */
    if (ansi() && !layer()) {
        fputs(type == _NOCURSOR ? "\033[?25l" : "\033[?25h", stdout);
        fflush(stdout);
    }
}

BGI_EXPORT void gettextinfo(struct text_info *r)
{
    if (!r)
        return;
    bgi_textlayer *t = layer();
    memset(r, 0, sizeof *r);
    if (t) {
        r->winleft = (unsigned char)(t->wl + 1);
        r->wintop = (unsigned char)(t->wt + 1);
        r->winright = (unsigned char)(t->wr + 1);
        r->winbottom = (unsigned char)(t->wb + 1);
        r->screenwidth = (unsigned char)(t->cols > 255 ? 255 : t->cols);
        r->screenheight = (unsigned char)(t->rows > 255 ? 255 : t->rows);
    } else {
        r->winleft = (unsigned char)win_l;
        r->wintop = (unsigned char)win_t;
        r->winright = (unsigned char)win_r;
        r->winbottom = (unsigned char)win_b;
        r->screenwidth = 80;
        r->screenheight = 25;
    }
    r->attribute = (unsigned char)attr;
    r->normattr = 0x07;
    r->currmode = C80;
    r->curx = (unsigned char)wherex();
    r->cury = (unsigned char)wherey();
}

/* A line typed at the console, echoed, Backspace editing, at most max
 * characters; Enter (not stored) or the end of input ends it. */
static int read_line(char *buf, int max)
{
    int n = 0;
    for (;;) {
        int k = getch();
        if (k == 0) { /* an extended key: its scan code follows; ignored */
            getch();
            continue;
        }
        if (k == 13 || k == 10 || k < 0)
            break;
        if (k == 27) {
            /* Esc clears the line; on an empty one it ends it (getch's
             * answer when no input is left, so this never loops) */
            if (n == 0)
                break;
            while (n > 0) {
                n--;
                cputs("\b \b");
            }
            continue;
        }
        if (k == 8) {
            if (n > 0) {
                n--;
                cputs("\b \b");
            }
            continue;
        }
        if (k < 32 || n >= max)
            continue;
        buf[n++] = (char)k;
        putch(k);
    }
    buf[n] = 0;
    cputs("\r\n");
    return n;
}

BGI_EXPORT char *cgets(char *str)
{
    if (!str)
        return NULL;
    int max = (unsigned char)str[0];
    int n = read_line(str + 2, max);
    str[1] = (char)n;
    return str + 2;
}

BGI_EXPORT int cscanf(const char *fmt, ...)
{
    char line[256];
    read_line(line, (int)sizeof line - 1);
    va_list ap;
    va_start(ap, fmt);
    int n = vsscanf(line, fmt, ap);
    va_end(ap);
    return n;
}
