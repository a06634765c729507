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
/* getche - getch with echo. */
int getche(void);
/* kbhit - nonzero when a key is waiting (presents the screen first); before
 * initgraph, on a terminal, what has been typed counts. */
int kbhit(void);
/* ungetch - pushes one key back; returns it, or -1 (EOF) if the queue is full. */
int ungetch(int ch);
void clrscr(void);
void clreol(void);
/* gotoxy - 1-based column and row of the text cursor. */
void gotoxy(int x, int y);
int wherex(void);
int wherey(void);
void textcolor(int newcolor);
void textbackground(int newcolor);
void textattr(int newattr);
void highvideo(void);
void lowvideo(void);
void normvideo(void);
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
