/*
 * conio.h - the Turbo C console calls lab programs use (barebgi).
 *
 * In graphics mode the keyboard calls read barebgi's input queue (evdev, the
 * terminal, or the scripted BGI_INPUT of the memory backend), and the text
 * calls write to the DOS-style text layer on the graphics screen; outside
 * graphics mode they work on the terminal (ANSI sequences).
 */
#ifndef BAREBGI_CONIO_H
#define BAREBGI_CONIO_H

#include "turboc.h"

#ifdef __cplusplus
extern "C" {
#endif

/* getch - next key without echo: ASCII, 13 Enter, 27 Esc, 8 Backspace, 9 Tab;
 * an extended key gives 0 and then its scan code (up 72, down 80, left 75,
 * right 77, F1 59 ...). The memory backend with no input left waits a bounded
 * virtual time and then gives 27 (Esc); see README "Unattended programs".
 * Before initgraph, on a terminal, the same values (the terminal is raw only
 * during the call, so scanf in between reads lines as usual); the scan code
 * of such a key still comes first if initgraph is called in between. */
int getch(void);
/* getche - getch, then the key shown as putch shows it (Enter: CR, the
 * cursor back to the window's left edge; an extended key's 0: nothing). */
int getche(void);
/* kbhit - nonzero when a key is waiting (presents the screen first); before
 * initgraph, on a terminal, what has been typed counts. */
int kbhit(void);
/* ungetch - pushes one key back; returns it, or -1 (EOF) if the queue is full. */
int ungetch(int ch);
/* clrscr - clears the text window and puts the cursor at its top left. */
void clrscr(void);
/* clreol - clears from the cursor to the end of its line in the window. */
void clreol(void);
/* delline - deletes the cursor's line, the lines below in the window move
 * up and an empty one appears at the bottom; insline - the reverse. */
void delline(void);
void insline(void);
/* gotoxy - 1-based column and row of the text cursor, in the window;
 * outside the window it is ignored, as Borland's. */
void gotoxy(int x, int y);
/* wherex, wherey - the cursor, relative to the window. */
int wherex(void);
int wherey(void);
/* window - the text window, 1-based screen columns and rows inclusive;
 * text wraps and scrolls inside it. Invalid rectangles are ignored. */
void window(int left, int top, int right, int bottom);
void textcolor(int newcolor);
void textbackground(int newcolor);
/* textattr - foreground in bits 0..3, background in bits 4..6, BLINK bit 7. */
void textattr(int newattr);
/* textmode - Turbo C's text modes; the window becomes the whole screen,
 * attributes normal, the screen is cleared. In graphics mode it leaves it
 * (restorecrtmode). The screen is 80x25 from the terminal's top left;
 * C4350 makes it 80x50 where the terminal has 50 rows (else 25, said at
 * info level); BW40/C40 are shown in 80 columns (said); LASTMODE selects
 * the mode before the current one; anything else is C80 (a BUG: line). */
enum text_modes { LASTMODE = -1, BW40 = 0, C40 = 1, BW80 = 2, C80 = 3, MONO = 7, C4350 = 64 };
void textmode(int newmode);
/* _setcursortype - the terminal's text cursor: hidden, a block
 * (_SOLIDCURSOR) or an underline (_NORMALCURSOR). The graphics screen's
 * text layer draws no cursor. */
#define _NOCURSOR 0
#define _SOLIDCURSOR 1
#define _NORMALCURSOR 2
void _setcursortype(int cur_t);
/* gettextinfo - the window, attribute, screen size and cursor. */
struct text_info {
    unsigned char winleft, wintop, winright, winbottom;
    unsigned char attribute, normattr;
    unsigned char currmode;
    unsigned char screenheight, screenwidth;
    unsigned char curx, cury;
};
void gettextinfo(struct text_info *r);
/* cgets - str[0] is the buffer's size from str[2], the NUL included (so
 * at most str[0] - 1 characters, as Borland's: str holds str[0] + 2
 * bytes); reads a line with echo (Backspace edits, Enter echoes CR only),
 * stores its length in str[1] and the text from str[2] (NUL-terminated);
 * returns &str[2]. */
char *cgets(char *str);
/* cscanf - scanf on a line typed at the console, with echo (Enter echoes
 * CR only, as Turbo C's getche-based cscanf). */
int cscanf(const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(scanf, 1, 2)))
#endif
    ;
void highvideo(void);
void lowvideo(void);
void normvideo(void);
/* cprintf, cputs, putch - text at the cursor in the window, wrapping and
 * scrolling inside it. \n only moves down a line (unlike printf, Turbo
 * C's conio does not make it CR LF): write "\r\n". */
int cprintf(const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
int cputs(const char *str);
int putch(int c);

#ifndef BLINK
#define BLINK 128
#endif

#ifndef __COLORS
#define __COLORS
enum COLORS {
    BLACK, BLUE, GREEN, CYAN, RED, MAGENTA, BROWN, LIGHTGRAY,
    DARKGRAY, LIGHTBLUE, LIGHTGREEN, LIGHTCYAN, LIGHTRED, LIGHTMAGENTA, YELLOW, WHITE
};
#endif

#ifdef __cplusplus
}
#endif

#endif
