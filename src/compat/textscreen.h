/*
 * textscreen.h - Turbo C's text screen on a terminal (conio outside
 * graphics mode): 80 columns by 25 rows (50 after textmode(C4350) when the
 * terminal has them) from the terminal's top left, a window, a cursor
 * relative to it and an attribute, drawn with ANSI sequences when stdout is
 * a terminal; in pipes the text stays plain and only the cursor is followed.
 *
 * Turbo C's semantics: \n moves down only (cprintf does not make it CR LF),
 * the window scrolls at its bottom, delline/insline/clreol/clrscr work
 * inside the window only, attributes are fg | bg << 4 | BLINK (128). A
 * window narrower than the screen is scrolled by drawing its cells again
 * from what conio wrote there (a terminal scrolls whole lines only); text
 * printed there by other means (printf) is not known to it.
 */
#ifndef BAREBGI_TEXTSCREEN_H
#define BAREBGI_TEXTSCREEN_H

#include <stdbool.h>

struct text_info;

void bgi_ts_write(const char *s); /* cprintf, cputs, putch */
void bgi_ts_clrscr(void);
void bgi_ts_clreol(void);
void bgi_ts_delline(void);
void bgi_ts_insline(void);
bool bgi_ts_window(int left, int top, int right, int bottom); /* false: invalid, ignored */
void bgi_ts_gotoxy(int x, int y);
int bgi_ts_wherex(void);
int bgi_ts_wherey(void);
void bgi_ts_textattr(int attr);
int bgi_ts_attr(void);
/* textmode's part on the terminal: the mode's screen size, the whole
 * screen as window, attribute 7, cleared. */
void bgi_ts_textmode(int mode);
void bgi_ts_cursortype(int type);
void bgi_ts_info(struct text_info *r);

#endif
