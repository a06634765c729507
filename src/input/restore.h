/*
 * restore.h - undoing what the input room changed outside the process
 * (the terminal's mode, grabbed keyboards), on every way out: close,
 * exit(), terminating and crashing signals.
 *
 * Signal handlers are installed once, the first time a terminal is put in
 * raw mode, and chain to whatever handler was there before (the console
 * room's restore, the program's own), then the default action. Grabs need
 * none (the kernel ends them with the process); they are listed for the
 * quit chord, which releases them while the process still runs.
 */
#ifndef BAREBGI_INPUT_RESTORE_H
#define BAREBGI_INPUT_RESTORE_H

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
void bgi_input_emergency_restore(void);
/* Re-applies raw mode and grabs (a chained handler returned: we go on). */
void bgi_restore_reapply(void);

#endif
