/*
 * tty_src.c - keys from the controlling terminal in raw mode: the fallback
 * when no evdev keyboard can be read (a user not in the input group, over
 * SSH, in a terminal emulator).
 *
 * The terminal keeps ISIG for Ctrl+C (SIGINT ends the program, as Ctrl+Break
 * did under DOS, unless the program catches or ignores it) and OPOST
 * (printf's newlines); it loses echo, line editing, CR->NL, flow control and
 * its quit character: Ctrl+\ is our quit chord here (Ctrl+Alt+Backspace
 * cannot be told apart through a terminal), seen by a reader thread, so it
 * works while the program loops without calling us and whatever it does
 * with signals (BGI_QUIT_CHORD=none leaves the terminal its own Ctrl+\,
 * SIGQUIT). The thread
 * passes every other byte on through a pipe, the source's descriptor.
 * The terminal's previous state is restored at close, at exit and on
 * signals (restore.c).
 */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include "../base/log.h"
#include "../console/console.h"
#include "input_int.h"
#include "kbd.h"
#include "../console/restore.h"
#include "termesc.h"

#define TTY_QUIT_BYTE 0x1c /* Ctrl+\ */

typedef struct tty_src {
    int fd;
    struct termios saved;
    bgi_termesc esc;
    uint64_t pending_since;
    bool quit_chord;
    int stop[2], keys[2]; /* thread stop; bytes from the thread */
    pthread_t thread;
    bool running, dropped;
} tty_src;

static uint64_t now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000u + (uint64_t)ts.tv_nsec / 1000000u;
}

/* The reader: terminal bytes to the pipe, the quit byte to the chord. */
static void *reader(void *arg)
{
    tty_src *p = arg;
    unsigned char buf[256];
    for (;;) {
        struct pollfd fds[2] = { { .fd = p->fd, .events = POLLIN }, { .fd = p->stop[0], .events = POLLIN } };
        if (poll(fds, 2, -1) < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        if (fds[1].revents)
            break;
        ssize_t n = read(p->fd, buf, sizeof buf);
        if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK))
            continue;
        if (n <= 0)
            break; /* hung up: closing the pipe tells the program's thread */
        ssize_t k = 0;
        for (ssize_t i = 0; i < n; i++) {
            if (p->quit_chord && buf[i] == TTY_QUIT_BYTE)
                bgi_input_quit_now("Ctrl+\\ on the terminal");
            else
                buf[k++] = buf[i];
        }
        /* 64 KiB unread in the pipe: the program reads no keys; drop (the
         * quit byte above is still seen) */
        if (k > 0 && write(p->keys[1], buf, (size_t)k) < 0 && !p->dropped) {
            p->dropped = true;
            bgi_log_debug("input: terminal: the program reads no keys; dropping what is typed");
        }
    }
    close(p->keys[1]);
    p->keys[1] = -1;
    return NULL;
}

static bool quit_chord_wanted(void)
{
    bgi_kbd k;
    bgi_keymap km;
    bgi_keymap_us(&km);
    bgi_kbd_init(&k, &km);
    const char *chord = getenv("BGI_QUIT_CHORD");
    return !chord || bgi_kbd_set_quit_chord(&k, chord) < 0 || k.quit_key != 0;
}

static void free_src(tty_src *p)
{
    int fds[] = { p->stop[0], p->stop[1], p->keys[0], p->keys[1] };
    for (size_t i = 0; i < sizeof fds / sizeof fds[0]; i++)
        if (fds[i] >= 0)
            close(fds[i]);
    free(p);
}

static int tty_open(bgi_input_source *s, char *why, size_t whylen)
{
    int fd = open("/dev/tty", O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0 && bgi_console_fd() >= 0) {
        /* no controlling terminal: the VT the console room owns, opened
         * afresh so that O_NONBLOCK stays ours */
        char path[64];
        snprintf(path, sizeof path, "/proc/self/fd/%d", bgi_console_fd());
        fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    }
    if (fd < 0) {
        int e = errno;
        snprintf(why, whylen, "/dev/tty: %s (no controlling terminal: no keyboard)", strerror(e));
        return -e;
    }
    tty_src *p = calloc(1, sizeof *p);
    if (!p || tcgetattr(fd, &p->saved) < 0) {
        int e = p ? errno : ENOMEM;
        snprintf(why, whylen, "/dev/tty: %s", strerror(e));
        free(p);
        close(fd);
        return -e;
    }
    p->stop[0] = p->stop[1] = p->keys[0] = p->keys[1] = -1;
    if (pipe2(p->stop, O_CLOEXEC) < 0 || pipe2(p->keys, O_CLOEXEC | O_NONBLOCK) < 0) {
        int e = errno;
        snprintf(why, whylen, "/dev/tty: pipe: %s", strerror(e));
        free_src(p);
        close(fd);
        return -e;
    }
    p->quit_chord = quit_chord_wanted();
    struct termios raw = p->saved;
    raw.c_iflag &= ~(tcflag_t)(ICRNL | INLCR | IGNCR | IXON | ISTRIP | BRKINT);
    raw.c_lflag &= ~(tcflag_t)(ICANON | ECHO | ECHONL | IEXTEN);
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    if (p->quit_chord)
        raw.c_cc[VQUIT] = _POSIX_VDISABLE; /* Ctrl+\ reaches the reader as a byte */
    bgi_restore_tty(fd, &p->saved, &raw);
    if (tcsetattr(fd, TCSANOW, &raw) < 0) {
        int e = errno;
        bgi_restore_tty_done();
        snprintf(why, whylen, "/dev/tty: raw mode: %s", strerror(e));
        free_src(p);
        close(fd);
        return -e;
    }
    p->fd = fd;
    /* the thread takes no signals: they go to the program's thread */
    sigset_t all, old;
    sigfillset(&all);
    pthread_sigmask(SIG_SETMASK, &all, &old);
    int r = pthread_create(&p->thread, NULL, reader, p);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (r != 0) {
        tcsetattr(fd, TCSANOW, &p->saved);
        bgi_restore_tty_done();
        snprintf(why, whylen, "/dev/tty: reader thread: %s", strerror(r));
        free_src(p);
        close(fd);
        return -r;
    }
    p->running = true;
    s->priv = p;
    return 0;
}

static void tty_close(bgi_input_source *s)
{
    tty_src *p = s->priv;
    if (p->running) {
        if (write(p->stop[1], "x", 1) < 0) {
            /* cannot fail on a fresh pipe */
        }
        pthread_join(p->thread, NULL);
    }
    tcsetattr(p->fd, TCSANOW, &p->saved);
    bgi_restore_tty_done();
    close(p->fd);
    free_src(p);
    s->priv = NULL;
}

void bgi_tty_src_set_mouse(bgi_input_source *s, void (*fn)(void *ctx, int b, int x, int y, bool press),
                           void *ctx)
{
    tty_src *p = s->priv;
    p->esc.mouse = fn;
    p->esc.mouse_ctx = ctx;
}

static int tty_fd(bgi_input_source *s) { return ((tty_src *)s->priv)->keys[0]; }

static int tty_read(bgi_input_source *s, bgi_keyq *q)
{
    tty_src *p = s->priv;
    unsigned char buf[256];
    int added = 0;
    /* leave room for what one read can produce */
    while (bgi_keyq_room(q) >= 2 * sizeof buf) {
        ssize_t n = read(p->keys[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR)
            continue;
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK))
            return -1; /* hung up */
        if (n < 0)
            break;
        unsigned before = bgi_keyq_room(q);
        for (ssize_t i = 0; i < n; i++)
            bgi_termesc_feed(&p->esc, buf[i], q);
        added += (int)(before - bgi_keyq_room(q));
        p->pending_since = now_ms();
    }
    if (bgi_termesc_pending(&p->esc) && now_ms() - p->pending_since >= BGI_ESC_TIMEOUT_MS) {
        unsigned before = bgi_keyq_room(q);
        bgi_termesc_flush(&p->esc, q);
        added += (int)(before - bgi_keyq_room(q));
    }
    return added;
}

static int tty_timeout(bgi_input_source *s)
{
    tty_src *p = s->priv;
    if (!bgi_termesc_pending(&p->esc))
        return -1;
    uint64_t t = now_ms() - p->pending_since;
    return t >= BGI_ESC_TIMEOUT_MS ? 0 : (int)(BGI_ESC_TIMEOUT_MS - t);
}

const bgi_input_source_ops bgi_source_tty = {
    .name = "terminal",
    .open = tty_open,
    .close = tty_close,
    .fd = tty_fd,
    .read = tty_read,
    .timeout_ms = tty_timeout,
};
