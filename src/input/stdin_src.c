/*
 * stdin_src.c - keys from a piped stdin, read through stdio.
 *
 * Lab programs scanf() their inputs and then getch() at the end (or the
 * other way round), and a test feeds both from one pipe. So this source
 * never read()s fd 0 itself: it takes bytes with fgetc(stdin), sharing
 * stdio's buffer with the program's own scanf, and it takes a byte only
 * when the queue is empty and the program is asking (getch/kbhit), one at a
 * time, so that what scanf is to read stays in stdin.
 *
 * "Available now" is: stdio's buffer holds a byte, or poll(fd 0, 0) says
 * readable; then one fgetc() does at most one read(2), which a pipe or file
 * answers without blocking. A newline is given as Enter (13), what getch()
 * returns for the key that ends a line.
 */
#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <unistd.h>

#include "input_int.h"
#include "../base/realstdin.h"

/* Bytes stdio has read from fd 0 and not yet handed out. glibc exposes the
 * read pointers in FILE; elsewhere only poll(2) is consulted, which can miss
 * a byte a scanf left buffered (a getch() then waits for the next one). */
static bool stdio_buffered(FILE *f)
{
#if defined(__GLIBC__)
    return f->_IO_read_ptr < f->_IO_read_end;
#else
    (void)f;
    return false;
#endif
}

bool bgi_stdin_ready(void)
{
    if (stdio_buffered(bgi_real_stdin()))
        return true;
    struct pollfd p = {.fd = 0, .events = POLLIN};
    int r;
    do
        r = poll(&p, 1, 0);
    while (r < 0 && errno == EINTR);
    return r > 0 && (p.revents & (POLLIN | POLLHUP | POLLERR));
}

static int stdin_open(bgi_input_source *s, char *why, size_t whylen)
{
    if (isatty(0)) {
        snprintf(why, whylen, "stdin is a terminal");
        return -ENOTTY;
    }
    struct pollfd p = {.fd = 0, .events = POLLIN};
    if (poll(&p, 1, 0) < 0 || (p.revents & POLLNVAL)) {
        snprintf(why, whylen, "stdin is closed");
        return -EBADF;
    }
    return 0;
}

static void stdin_close(bgi_input_source *s) { (void)s; }

/* Only a wait in poll(2) when stdio holds nothing: input.c reads first. */
static int stdin_fd(bgi_input_source *s) { return 0; }

static int stdin_read(bgi_input_source *s, bgi_keyq *q)
{
    if (!bgi_keyq_empty(q) || !bgi_stdin_ready())
        return 0;
    FILE *in = bgi_real_stdin(); /* the pipe, even when stdin is the text layer */
    int c = fgetc(in);
    if (c == EOF) {
        if (feof(in))
            return -1;
        int err = errno;
        clearerr(in);
        /* EAGAIN on a non-blocking fd, EINTR: not an end, try again later */
        return err == EAGAIN || err == EWOULDBLOCK || err == EINTR ? 0 : -1;
    }
    /* a line of text ends in LF; the key that ends a line is Enter, 13 */
    bgi_keyq_put(q, c == '\n' ? 13 : (unsigned char)c);
    return 1;
}

const bgi_input_source_ops bgi_source_stdin = {
    .name = "stdin",
    .open = stdin_open,
    .close = stdin_close,
    .fd = stdin_fd,
    .read = stdin_read,
};
