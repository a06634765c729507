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

/* The text cursor, 1-based as conio's. */
static int cur_x = 1, cur_y = 1;
static int attr = 0x07;

BGI_EXPORT void clrscr(void)
{
    if (layer()) {
        bgi_textlayer_clrscr(layer());
        return;
    }
    if (ansi())
        fputs("\033[2J\033[H", stdout);
    cur_x = cur_y = 1;
    fflush(stdout);
}

BGI_EXPORT void clreol(void)
{
    if (layer()) {
        bgi_textlayer_clreol(layer());
        return;
    }
    if (ansi())
        fputs("\033[K", stdout);
}

BGI_EXPORT void gotoxy(int x, int y)
{
    if (x < 1 || y < 1 || x > 255 || y > 255)
        return; /* Borland ignores positions outside the window */
    if (layer()) {
        bgi_textlayer_gotoxy(layer(), x, y);
        return;
    }
    cur_x = x;
    cur_y = y;
    if (ansi())
        printf("\033[%d;%dH", y, x);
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
    attr = a & 0xff;
    apply_attr();
}
BGI_EXPORT void highvideo(void) { textcolor((attr & 15) | 8); }
BGI_EXPORT void lowvideo(void) { textcolor(attr & 7); }
BGI_EXPORT void normvideo(void) { textattr(0x07); }

static void advance(const char *s)
{
    for (; *s; s++) {
        if (*s == '\n') {
            cur_y++;
        } else if (*s == '\r') {
            cur_x = 1;
        } else if (*s == '\b') {
            if (cur_x > 1)
                cur_x--;
        } else {
            cur_x++;
        }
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
    if (layer()) {
        bgi_textlayer_write(layer(), buf, (size_t)n);
    } else {
        fwrite(buf, 1, (size_t)n, stdout);
        advance(buf);
    }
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
    fputs(s, stdout);
    advance(s);
    return 0;
}

BGI_EXPORT int putch(int c)
{
    char s[2] = { (char)c, 0 };
    if (layer()) {
        return bgi_textlayer_putch(layer(), c);
    }
    putchar(c);
    advance(s);
    return c & 0xff;
}
