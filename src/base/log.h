/* log.h - the library's only way to say something (replaceable, see bgi_set_log_handler). */
#ifndef BAREBGI_LOG_H
#define BAREBGI_LOG_H

#include "barebgi.h"

void bgi_log(enum bgi_log_priority prio, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
#define bgi_log_error(...) bgi_log(BGI_LOG_ERROR, __VA_ARGS__)
#define bgi_log_info(...) bgi_log(BGI_LOG_INFO, __VA_ARGS__)
#define bgi_log_debug(...) bgi_log(BGI_LOG_DEBUG, __VA_ARGS__)
/* Misuse by the program (bad argument the BGI tolerates): logged at debug level with "BUG: ". */
#define bgi_log_bug(...) bgi_log(BGI_LOG_DEBUG, "BUG: " __VA_ARGS__)

/*
 * While a terminal shows the picture on the screen stderr writes to (the
 * terminal backend), a line of the default handler would print into the
 * picture. bgi_log_hold keeps the lines from then on, giving each to show
 * (when not NULL: the backend puts it where the picture is not), and
 * bgi_log_release writes them all to stderr once the terminal shows its
 * normal screen again (closegraph, restorecrtmode, exit, a signal). A
 * program's own log handler gets every line as always. bgi_log_release is
 * async-signal-safe (the restore path of a signal calls it).
 */
void bgi_log_hold(void (*show)(const char *line, void *arg), void *arg);
void bgi_log_release(void);

#endif
