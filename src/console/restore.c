/* restore.c - see restore.h. */
#include <errno.h>
#include <linux/input.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "restore.h"
#include "../base/log.h"

#define MAX_GRABS 32

static struct {
    atomic_int tty_fd; /* -1: nothing to restore */
    struct termios tty_saved, tty_raw;
    atomic_int grab[MAX_GRABS]; /* fd + 1, 0: free slot */
    atomic_bool installed;
    atomic_int out_fd; /* -1: no output sequence to write */
    char out_seq[256];
    size_t out_len;
} R = {.tty_fd = -1, .out_fd = -1};

static const int sigs[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
static struct sigaction old_act[sizeof sigs / sizeof sigs[0]];

void bgi_restore_emergency(void)
{
    int save = errno;
    int fd = atomic_load(&R.tty_fd);
    if (fd >= 0)
        tcsetattr(fd, TCSANOW, &R.tty_saved);
    /* once: a second restore (the console's handler after ours) writes nothing */
    int ofd = atomic_exchange(&R.out_fd, -1);
    for (size_t done = 0; ofd >= 0 && done < R.out_len;) {
        ssize_t n = write(ofd, R.out_seq + done, R.out_len - done);
        if (n <= 0 && errno != EINTR)
            break;
        done += n > 0 ? (size_t)n : 0;
    }
    /* the notices held while the picture was shown, now on the normal screen */
    if (ofd >= 0)
        bgi_log_release();
    for (int i = 0; i < MAX_GRABS; i++) {
        int g = atomic_load(&R.grab[i]);
        if (g > 0)
            ioctl(g - 1, EVIOCGRAB, (void *)0);
    }
    errno = save;
}

void bgi_restore_reapply(void)
{
    int fd = atomic_load(&R.tty_fd);
    if (fd >= 0)
        tcsetattr(fd, TCSANOW, &R.tty_raw);
    for (int i = 0; i < MAX_GRABS; i++) {
        int g = atomic_load(&R.grab[i]);
        if (g > 0)
            ioctl(g - 1, EVIOCGRAB, (void *)1);
    }
}

static void on_signal(int sig, siginfo_t *si, void *uc)
{
    bgi_restore_emergency();
    size_t i = 0;
    while (i < sizeof sigs / sizeof sigs[0] && sigs[i] != sig)
        i++;
    if (i == sizeof sigs / sizeof sigs[0])
        return;
    struct sigaction *old = &old_act[i];
    if ((old->sa_flags & SA_SIGINFO) && old->sa_sigaction) {
        old->sa_sigaction(sig, si, uc);
    } else if (old->sa_handler == SIG_IGN) {
        return;
    } else if (old->sa_handler != SIG_DFL) {
        old->sa_handler(sig);
    } else {
        /* the default action, with our handler out of the way */
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    /* the handler before us returned: the program goes on in graphics */
    bgi_restore_reapply();
}

static void at_exit(void) { bgi_restore_emergency(); }

static void install(void)
{
    if (atomic_exchange(&R.installed, true))
        return;
    for (int i = 0; i < MAX_GRABS; i++)
        atomic_store(&R.grab[i], 0);
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_signal;
    sa.sa_flags = SA_SIGINFO | SA_RESTART;
    sigfillset(&sa.sa_mask);
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++) {
        sigaction(sigs[i], NULL, &old_act[i]);
        if (!(old_act[i].sa_flags & SA_SIGINFO) && old_act[i].sa_handler == SIG_IGN)
            continue; /* e.g. SIGHUP under nohup: leave ignored signals ignored */
        sigaction(sigs[i], &sa, NULL);
    }
    atexit(at_exit);
}

void bgi_restore_tty(int fd, const struct termios *saved, const struct termios *raw)
{
    install();
    R.tty_saved = *saved;
    R.tty_raw = *raw;
    atomic_store(&R.tty_fd, fd);
}

void bgi_restore_tty_done(void) { atomic_store(&R.tty_fd, -1); }

void bgi_restore_tty_output(int fd, const char *seq)
{
    install();
    atomic_store(&R.out_fd, -1);
    size_t n = strlen(seq);
    R.out_len = n < sizeof R.out_seq ? n : sizeof R.out_seq - 1;
    memcpy(R.out_seq, seq, R.out_len);
    atomic_store(&R.out_fd, fd);
}

void bgi_restore_tty_output_done(void) { atomic_store(&R.out_fd, -1); }

void bgi_restore_grab(int fd)
{
    /* no handlers for grabs: the kernel ends a grab with the process */
    for (int i = 0; i < MAX_GRABS; i++) {
        int expect = 0;
        if (atomic_compare_exchange_strong(&R.grab[i], &expect, fd + 1))
            return;
    }
}

void bgi_restore_grab_done(int fd)
{
    for (int i = 0; i < MAX_GRABS; i++) {
        int expect = fd + 1;
        if (atomic_compare_exchange_strong(&R.grab[i], &expect, 0))
            return;
    }
}
