/*
 * textmode.h - conio's text modes on the terminal: textmode (the screen's
 * rows: 25, or 50 after textmode(C4350) when the terminal has them),
 * _setcursortype and gettextinfo's screen part. The text screen itself
 * (window, cursor, attribute, cells and their ANSI rendering) is the text
 * layer's (src/textlayer/ansi.h, over its one model, screen.h).
 */
#ifndef BAREBGI_TEXTMODE_H
#define BAREBGI_TEXTMODE_H

#include "../textlayer/screen.h"

struct text_info;

/* textmode's part on the terminal: the mode's screen size, the whole
 * screen as window, attribute 7, cleared. */
void bgi_ts_textmode(int mode);
void bgi_ts_cursortype(int type);
/* gettextinfo's window and screen size from a text screen (the terminal's,
 * or the text layer's in graphics mode; sizes above 255 as 255). */
void bgi_ts_screen_info(const bgi_tscreen *s, struct text_info *r);
/* The same for the terminal's text screen, and the text mode. */
void bgi_ts_info(struct text_info *r);

#endif
