/*
 * restore.h - the console room's restore path for what others changed
 * outside the process (the input room's terminal mode and grabbed
 * keyboards, the terminal backend's output modes), on every way out:
 * close, exit(), terminating and crashing signals. It sits below the rooms
 * that register here (input, display, bgi) and uses none of them.
 *
 * Signal handlers are installed once, the first time a terminal is put in
 * raw mode, and chain to whatever handler was there before (the VT's
 * restore in console.c, the program's own), then the default action. Grabs need
 * none (the kernel ends them with the process); they are listed for the
 * quit chord, which releases them while the process still runs.
 */
#ifndef BAREBGI_CONSOLE_RESTORE_H
#define BAREBGI_CONSOLE_RESTORE_H

#include <stdbool.h>
#include <termios.h>

/* The terminal fd was put in raw mode; saved is its previous state. */
void bgi_restore_tty(int fd, const struct termios *saved, const struct termios *raw);
void bgi_restore_tty_done(void); /* restored normally: forget it */
/* A terminal was put in modes its output undoes (the terminal backend: the
 * alternate screen, hidden cursor, mouse reporting): seq (at most 255
 * bytes, copied) is written to fd on every way out. _done: undone normally. */
void bgi_restore_tty_output(int fd, const char *seq);
void bgi_restore_tty_output_done(void);
/* An evdev fd was grabbed (EVIOCGRAB) / released. */
void bgi_restore_grab(int fd);
void bgi_restore_grab_done(int fd);

/* Restores everything registered now. Async-signal-safe (tcsetattr and
 * ioctl only), callable from any thread and from a signal handler. */
void bgi_restore_emergency(void);
/* Re-applies raw mode and grabs (a chained handler returned: we go on). */
void bgi_restore_reapply(void);

#endif
