/*
 * conio.c - conio.h. Keys come from the context's input queue; text goes to
 * the DOS text layer in graphics mode on a real display, else to Turbo C's
 * text screen on the terminal (src/textlayer/ansi.c: ANSI sequences only
 * when stdout is a terminal; in pipes and tests the text stays plain). Both
 * are renderers of the text layer's one text screen model (screen.h).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "conio.h"
#include "graphics.h"
#include "../bgi/internal.h"
#include "../textlayer/ansi.h"
#include "textmode.h"

BGI_EXPORT int getche(void)
{
    /* Turbo C's getche is getch and putch: Enter echoes as CR (the cursor
     * to the window's left edge), an extended key's 0 is not shown */
    int c = bgi_getch(bgi_current());
    if (c > 0) {
        putch(c);
        fflush(stdout);
    }
    return c;
}

BGI_EXPORT int ungetch(int ch) { return bgi_ungetch(bgi_current(), ch); }

/* In graphics mode on a real display the text goes to the DOS text layer,
 * else to Turbo C's text screen on the terminal (ansi.c). stdout is
 * flushed first, so what the program printf'd before lands before what a
 * conio call does. */
static bgi_textlayer *layer(void)
{
    struct bgi *g = bgi_current();
    if (!g->textlayer_on)
        return NULL;
    fflush(stdout);
    return &g->textlayer;
}

BGI_EXPORT void clrscr(void)
{
    if (layer())
        bgi_textlayer_clrscr(layer());
    else
        bgi_ts_clrscr();
}

BGI_EXPORT void clreol(void)
{
    if (layer())
        bgi_textlayer_clreol(layer());
    else
        bgi_ts_clreol();
}

BGI_EXPORT void delline(void)
{
    if (layer())
        bgi_textlayer_delline(layer());
    else
        bgi_ts_delline();
}

BGI_EXPORT void insline(void)
{
    if (layer())
        bgi_textlayer_insline(layer());
    else
        bgi_ts_insline();
}

BGI_EXPORT void window(int left, int top, int right, int bottom)
{
    bool ok = layer() ? bgi_textlayer_window(layer(), left, top, right, bottom)
                      : bgi_ts_window(left, top, right, bottom);
    if (!ok)
        bgi_log_bug("window(%d, %d, %d, %d): not a rectangle on the screen, ignored", left, top,
                    right, bottom);
}

BGI_EXPORT void gotoxy(int x, int y)
{
    if (layer())
        bgi_textlayer_gotoxy(layer(), x, y);
    else
        bgi_ts_gotoxy(x, y);
}

BGI_EXPORT int wherex(void)
{
    return layer() ? bgi_textlayer_wherex(layer()) : bgi_ts_wherex();
}
BGI_EXPORT int wherey(void)
{
    return layer() ? bgi_textlayer_wherey(layer()) : bgi_ts_wherey();
}

/* One attribute for both screens (the text layer's and the terminal's), as
 * DOS had one: textcolor and textbackground change their part of it. */
BGI_EXPORT void textattr(int a)
{
    if (layer())
        bgi_textlayer_textattr(layer(), a & 0xff);
    bgi_ts_textattr(a); /* kept; the terminal gets it with its next text */
}
BGI_EXPORT void textcolor(int c) { textattr((bgi_ts_attr() & 0x70) | (c & 0x8f)); }
BGI_EXPORT void textbackground(int c) { textattr((bgi_ts_attr() & 0x8f) | ((c & 7) << 4)); }
BGI_EXPORT void highvideo(void) { textcolor((bgi_ts_attr() & 0x8f) | 8); }
BGI_EXPORT void lowvideo(void) { textcolor(bgi_ts_attr() & 0x87); }
BGI_EXPORT void normvideo(void) { textattr(0x07); }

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
        bgi_textlayer_cwrite(layer(), buf, (size_t)n);
    else
        bgi_ts_write(buf);
    if (buf != small)
        free(buf);
    return n;
}

BGI_EXPORT int cputs(const char *s)
{
    if (!s)
        return EOF;
    if (layer())
        return bgi_textlayer_cputs(layer(), s);
    bgi_ts_write(s);
    size_t n = strlen(s);
    return n ? (unsigned char)s[n - 1] : 0; /* the last character written, as Borland's */
}

BGI_EXPORT int putch(int c)
{
    char s[2] = { (char)c, 0 };
    if (layer())
        return bgi_textlayer_putch(layer(), c);
    if (s[0])
        bgi_ts_write(s);
    return c & 0xff;
}

BGI_EXPORT void textmode(int mode)
{
    struct bgi *g = bgi_current();
    if (g->graphics)
        bgi_restorecrtmode(g); /* Turbo C's textmode leaves graphics too */
    bgi_ts_textmode(mode);
}

BGI_EXPORT void _setcursortype(int type)
{
    if (type != _NOCURSOR && type != _SOLIDCURSOR && type != _NORMALCURSOR) {
        bgi_log_bug("_setcursortype(%d): not _NOCURSOR, _SOLIDCURSOR or _NORMALCURSOR", type);
        return;
    }
    /* the graphics screen's text layer draws no cursor (as BGI's text in
     * graphics mode): only the terminal's */
    if (!layer())
        bgi_ts_cursortype(type);
}

BGI_EXPORT void gettextinfo(struct text_info *r)
{
    if (!r)
        return;
    bgi_textlayer *t = layer();
    memset(r, 0, sizeof *r);
    bgi_ts_info(r);
    if (t)
        bgi_ts_screen_info(&t->s, r);
    r->attribute = (unsigned char)bgi_ts_attr();
    r->normattr = 0x07;
    r->curx = (unsigned char)wherex();
    r->cury = (unsigned char)wherey();
}

/* A line typed at the console, echoed, Backspace editing, at most max
 * characters; Enter (not stored) or the end of input ends it. Enter echoes
 * as CR only (the cursor back to the line's start, no new line), as DOS's
 * buffered input (INT 21h function 0Ah) under Turbo C's cgets and the
 * getche under its cscanf: programs print their own "\r\n" after. */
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
    putch('\r');
    return n;
}

BGI_EXPORT char *cgets(char *str)
{
    if (!str)
        return NULL;
    /* str[0] counts the terminating NUL (Borland: "str must be at least
     * str[0] plus 2 bytes long"; its example: 6 leaves room for 5
     * characters), as DOS's count holds the CR */
    int max = (unsigned char)str[0];
    if (max == 0) {
        bgi_log_bug("cgets: str[0] is 0, no room even for the terminating NUL; nothing read");
        str[1] = 0;
        return str + 2;
    }
    int n = read_line(str + 2, max - 1);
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
