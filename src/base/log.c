#include "log.h"

#include <stdatomic.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static bgi_log_func log_handler;

/* The held lines (bgi_log_hold): written by the program's thread, read by
 * bgi_log_release, which a signal handler may call: the length is
 * published only after the bytes it covers are written. */
#define HELD_MAX 8192
static const char held_full[] = "barebgi: (more notices came; they were not kept)\n";
static struct {
    atomic_bool on;
    void (*show)(const char *line, void *arg);
    void *arg;
    char buf[HELD_MAX];
    atomic_size_t len;
    bool full;
} held;

static void hold_line(const char *line)
{
    size_t len = atomic_load(&held.len), n = strlen(line);
    if (held.full)
        return;
    if (len + n + 1 + sizeof held_full > sizeof held.buf) {
        memcpy(held.buf + len, held_full, sizeof held_full - 1);
        held.full = true;
        atomic_store(&held.len, len + sizeof held_full - 1);
        return;
    }
    memcpy(held.buf + len, line, n);
    held.buf[len + n] = '\n';
    atomic_store(&held.len, len + n + 1);
}

static void default_handler(enum bgi_log_priority prio, const char *fmt, va_list ap)
{
    static int debug = -1;
    if (debug < 0) {
        const char *e = getenv("BGI_DEBUG");
        debug = e && *e && strcmp(e, "0") != 0;
    }
    if (prio >= BGI_LOG_DEBUG && !debug)
        return;
    if (atomic_load(&held.on)) {
        char line[1024] = "barebgi: ";
        vsnprintf(line + 9, sizeof line - 9, fmt, ap);
        hold_line(line);
        if (held.show)
            held.show(line, held.arg);
        return;
    }
    fputs("barebgi: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

__attribute__((visibility("default"))) void bgi_log_default(enum bgi_log_priority prio, const char *fmt,
                                                             va_list ap)
{
    default_handler(prio, fmt, ap);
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

void bgi_log_hold(void (*show)(const char *line, void *arg), void *arg)
{
    held.show = show;
    held.arg = arg;
    atomic_store(&held.on, true);
}

void bgi_log_release(void)
{
    if (!atomic_exchange(&held.on, false))
        return;
    held.show = NULL;
    size_t len = atomic_exchange(&held.len, 0);
    for (size_t done = 0; done < len;) {
        ssize_t n = write(2, held.buf + done, len - done);
        if (n <= 0)
            break; /* EINTR included: a signal's own restore may be writing */
        done += (size_t)n;
    }
    held.full = false;
}
