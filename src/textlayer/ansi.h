/*
 * ansi.h - Turbo C's text screen on a terminal (conio outside graphics
 * mode): the text screen model (screen.h) of 80 columns by 25 rows (50
 * after textmode(C4350) when the terminal has them) from the terminal's top
 * left, rendered with ANSI sequences when stdout is a terminal; in pipes
 * the text stays plain (\n, \r, \b and \a pass as they are) and only the
 * cursor is followed.
 *
 * The terminal scrolls whole lines only: a window narrower than the
 * screen is scrolled by drawing its cells again from the model (what conio
 * wrote there; text printed by other means, printf, is not known to it).
 * A window as wide as the screen is scrolled by the terminal itself,
 * inside a scrolling region, keeping what other output put there.
 * A tab is written as it is (the terminal moves to its tab stop; the model
 * counts one cell, as Turbo C's conio stores it in one).
 */
#ifndef BAREBGI_TEXTLAYER_ANSI_H
#define BAREBGI_TEXTLAYER_ANSI_H

#include <stdbool.h>

#include "screen.h"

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
/* A new screen of 80 x rows (textmode's part on the terminal): the whole
 * screen as window, attribute 7, the terminal's colours told afresh,
 * cleared. */
void bgi_ts_reset(int rows);
/* The model, for gettextinfo. */
const bgi_tscreen *bgi_ts_screen(void);

#endif
