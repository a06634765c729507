/* logcapture.h - a log handler for tests: the library's error and info lines
 * (not debug) gathered in logbuf, one per line, counted in loglines. */
#ifndef BAREBGI_TEST_LOGCAPTURE_H
#define BAREBGI_TEST_LOGCAPTURE_H

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "barebgi.h"

static char logbuf[8192];
static int loglines;

static void capture(enum bgi_log_priority prio, const char *fmt, va_list ap)
{
    if (prio > BGI_LOG_INFO)
        return;
    size_t n = strlen(logbuf);
    vsnprintf(logbuf + n, sizeof logbuf - n, fmt, ap);
    n = strlen(logbuf);
    if (n + 1 < sizeof logbuf)
        strcpy(logbuf + n, "\n");
    loglines++;
}

static void reset_log(void)
{
    logbuf[0] = 0;
    loglines = 0;
}

#endif
