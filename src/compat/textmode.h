/*
 * textmode.h - conio's text modes on the terminal: textmode (the screen's
 * rows: 25, or 50 after textmode(C4350) when the terminal has them),
 * _setcursortype and gettextinfo's screen part. The text screen itself
 * (window, cursor, attribute, cells and their ANSI rendering) is the text
 * layer's (src/textlayer/ansi.h, over its one model, screen.h).
 */
#ifndef BAREBGI_TEXTMODE_H
#define BAREBGI_TEXTMODE_H

struct text_info;

/* textmode's part on the terminal: the mode's screen size, the whole
 * screen as window, attribute 7, cleared. */
void bgi_ts_textmode(int mode);
void bgi_ts_cursortype(int type);
void bgi_ts_info(struct text_info *r);

#endif
