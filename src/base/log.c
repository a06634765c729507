#include "log.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bgi_log_func log_handler;

static void default_handler(enum bgi_log_priority prio, const char *fmt, va_list ap)
{
    static int debug = -1;
    if (debug < 0) {
        const char *e = getenv("BGI_DEBUG");
        debug = e && *e && strcmp(e, "0") != 0;
    }
    if (prio >= BGI_LOG_DEBUG && !debug)
        return;
    fputs("barebgi: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

__attribute__((visibility("default"))) void bgi_set_log_handler(bgi_log_func handler)
{
    log_handler = handler;
}

void bgi_log(enum bgi_log_priority prio, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    (log_handler ? log_handler : default_handler)(prio, fmt, ap);
    va_end(ap);
}
