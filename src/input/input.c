/*
 * input.c - the sources of one context and the wait for keys.
 *
 * Sources are read in the order they were opened (script first), each read
 * moving what it has now into the queue; the wait is one poll(2) over the
 * sources' descriptors. A source that reports its end is closed and dropped.
 */
#include <errno.h>
#include <poll.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../base/log.h"
#include "input_int.h"

uint64_t bgi_input_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u;
}

int bgi_input_add_source(bgi_input *in, const bgi_input_source_ops *ops, bool quiet)
{
    if (in->nsrc >= (int)(sizeof in->src / sizeof in->src[0]))
        return -ENOSPC;
    bgi_input_source *s = &in->src[in->nsrc];
    char why[256] = "";
    s->ops = ops;
    s->priv = NULL;
    int r = ops->open(s, why, sizeof why);
    if (r < 0) {
        if (!quiet)
            bgi_log_error("input: %s", why);
        else
            bgi_log_debug("input: %s: %s", ops->name, why);
        s->ops = NULL;
        return r;
    }
    bgi_log_debug("input: reading %s", ops->name);
    in->nsrc++;
    return 0;
}

static void drop_source(bgi_input *in, int i)
{
    bgi_log_debug("input: %s ended", in->src[i].ops->name);
    in->src[i].ops->close(&in->src[i]);
    memmove(&in->src[i], &in->src[i + 1], (size_t)(in->nsrc - i - 1) * sizeof in->src[0]);
    in->nsrc--;
    in->src[in->nsrc].ops = NULL;
    in->src[in->nsrc].priv = NULL;
}

void bgi_input_open(bgi_input *in, bool console)
{
    in->console = console;
    /* quiet: an unset BGI_INPUT is the normal case, and a malformed one
     * never gets here (initgraph failed on it, and text mode's getch reads
     * no keys then: the bgi room's environ.c) */
    if (bgi_input_add_source(in, &bgi_source_script, true) == 0 &&
        bgi_script_source_has_mouse(&in->src[in->nsrc - 1])) {
        bgi_input_priv *p = bgi_input_priv_of(in);
        if (p)
            bgi_script_source_attach(&in->src[in->nsrc - 1], &p->mouse);
    }
    if (console)
        bgi_input_open_console(in);
    else
        bgi_input_add_source(in, &bgi_source_stdin, true);
}

void bgi_input_close(bgi_input *in)
{
    if (in->console)
        bgi_input_close_console(in);
    while (in->nsrc > 0)
        drop_source(in, in->nsrc - 1);
    in->console = false;
    bgi_input_priv *p = in->priv;
    if (p) {
        bgi_mouse_fini(&p->mouse);
        free(p);
        in->priv = NULL;
    }
}

/* Reads every source once; returns the shortest source timeout, or -1. */
static int pump(bgi_input *in)
{
    int hint = -1;
    for (int i = 0; i < in->nsrc; i++) {
        bgi_input_source *s = &in->src[i];
        if (s->ops->read(s, &in->q) < 0) {
            drop_source(in, i--);
            continue;
        }
        if (s->ops->timeout_ms) {
            int t = s->ops->timeout_ms(s);
            if (t >= 0 && (hint < 0 || t < hint))
                hint = t;
        }
    }
    return hint;
}

bool bgi_input_poll(bgi_input *in, int timeout_ms)
{
    uint64_t deadline = timeout_ms > 0 ? bgi_input_now_ms() + (uint64_t)timeout_ms : 0;
    for (;;) {
        int hint = pump(in);
        bgi_input_service(in);
        if (!bgi_keyq_empty(&in->q))
            return true;
        if (timeout_ms == 0 || in->nsrc == 0 || bgi_input_cursor_unseen(in))
            return false;

        struct pollfd fds[sizeof in->src / sizeof in->src[0]];
        int n = 0;
        for (int i = 0; i < in->nsrc; i++) {
            int fd = in->src[i].ops->fd(&in->src[i]);
            if (fd >= 0)
                fds[n++] = (struct pollfd){.fd = fd, .events = POLLIN};
        }
        int wait = -1;
        if (timeout_ms > 0) {
            uint64_t t = bgi_input_now_ms();
            if (t >= deadline)
                return false;
            wait = (int)(deadline - t);
        }
        if (hint >= 0 && (wait < 0 || hint < wait))
            wait = hint;
        if (n == 0 && wait < 0)
            wait = 10; /* sources without descriptors: look again soon */
        /* a signal (the terminal was resized, our VT came back, SIGTERM on the memory backend) may want a
         * present: the callers present and wait again */
        if (poll(fds, (nfds_t)n, wait) < 0)
            return false;
    }
}

bool bgi_input_exhausted(const bgi_input *in) { return in->nsrc == 0; }

void bgi_input_release_stdin(bgi_input *in)
{
    for (int i = 0; i < in->nsrc; i++)
        if (in->src[i].ops == &bgi_source_stdin)
            drop_source(in, i--);
}
