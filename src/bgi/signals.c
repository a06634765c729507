/*
 * signals.c - SIGINT, SIGTERM and SIGHUP on the memory backend: the
 * snapshot is written, it is said, and the program then ends by the signal.
 *
 * A CI job's `timeout`, a teacher's Ctrl-C or a closed SSH session would
 * otherwise lose the one picture that shows what the program was doing.
 * Writing a PNG is not async-signal-safe (libpng allocates), so the handler
 * only records the signal and wakes a watchdog thread (sem_post is
 * async-signal-safe). The program's own thread acts at its next library
 * call (every drawing call, present, getch, kbhit and delay look); if it
 * makes none within WATCHDOG_MS (a loop of pure arithmetic), the watchdog
 * writes the snapshot itself. Whoever claims the signal first acts; the
 * other waits to be ended. A second signal ends the program at once.
 * Installed only where the program left these signals at their default.
 */
#include <errno.h>
#include <pthread.h>
#include <semaphore.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "internal.h"

#define WATCHDOG_MS 1000

volatile sig_atomic_t bgi_signal_pending;

static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
#define NSIGS (int)(sizeof sigs / sizeof sigs[0])
static bool installed[NSIGS];
static struct bgi *watched;
static atomic_int claimed; /* 0 free, 1 the program's thread, 2 the watchdog */
static sem_t wake;
static bool watchdog_started;
static _Thread_local bool is_watchdog;

static void handler(int sig)
{
    if (bgi_signal_pending) {
        static const char msg[] = "barebgi: a second signal: ending without waiting for the snapshot\n";
        ssize_t r = write(2, msg, sizeof msg - 1);
        (void)r;
        signal(sig, SIG_DFL);
        raise(sig);
        return;
    }
    bgi_signal_pending = sig;
    sem_post(&wake);
}

static const char *sig_name(int sig)
{
    return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : "a signal";
}

/* Writes the snapshot (closegraph does) and ends by the signal. */
static void act(struct bgi *g, int sig, const char *who)
{
    const char *path = g->snapshot_path ? g->snapshot_path : "";
    bgi_log_error("memory backend: %s: writing the snapshot %s%s, then ending as the signal asks", sig_name(sig),
                  path, who);
    fflush(NULL);
    bgi_signals_remove();
    bgi_closegraph(g);
    fflush(NULL);
    signal(sig, SIG_DFL);
    sigset_t one; /* the watchdog blocks every signal: let this one in */
    sigemptyset(&one);
    sigaddset(&one, sig);
    pthread_sigmask(SIG_UNBLOCK, &one, NULL);
    raise(sig);
    _exit(128 + sig); /* not reached: the default action of these three ends the process */
}

void bgi_signal_act(struct bgi *g)
{
    if (is_watchdog)
        return; /* its own closegraph inside act */
    int expected = 0;
    if (!atomic_compare_exchange_strong(&claimed, &expected, 1)) {
        if (expected == 2)
            for (;;)
                pause(); /* the watchdog is writing it: wait to be ended */
        return;          /* already acting (closegraph inside act) */
    }
    act(g, bgi_signal_pending, "");
}

static void *watchdog(void *arg)
{
    (void)arg;
    is_watchdog = true;
    for (;;) {
        while (sem_wait(&wake) < 0 && errno == EINTR)
            ;
        if (!bgi_signal_pending || !watched)
            continue;
        struct timespec ts = {0, 10 * 1000000L};
        for (int t = 0; t < WATCHDOG_MS / 10 && atomic_load(&claimed) == 0; t++)
            nanosleep(&ts, NULL);
        int expected = 0;
        if (atomic_compare_exchange_strong(&claimed, &expected, 2))
            act(watched, bgi_signal_pending, " (the program made no library call for 1 s)");
    }
    return NULL;
}

void bgi_signals_install(struct bgi *g)
{
    if (!g->snapshot_path)
        return;
    if (!watchdog_started) {
        if (sem_init(&wake, 0, 0) < 0)
            return;
        /* the watchdog never takes the signals itself */
        sigset_t all, old;
        sigfillset(&all);
        pthread_sigmask(SIG_BLOCK, &all, &old);
        pthread_t t;
        watchdog_started = pthread_create(&t, NULL, watchdog, NULL) == 0;
        pthread_sigmask(SIG_SETMASK, &old, NULL);
        if (!watchdog_started)
            return;
        pthread_detach(t);
    }
    watched = g;
    for (int i = 0; i < NSIGS; i++) {
        struct sigaction now;
        if (installed[i] || sigaction(sigs[i], NULL, &now) < 0 || now.sa_handler != SIG_DFL)
            continue; /* the program's own handler, or an ignored SIGHUP (nohup): theirs */
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = handler;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = 0; /* no SA_RESTART: a waiting poll returns to look */
        installed[i] = sigaction(sigs[i], &sa, NULL) == 0;
    }
}

void bgi_signals_remove(void)
{
    for (int i = 0; i < NSIGS; i++) {
        if (!installed[i])
            continue;
        signal(sigs[i], SIG_DFL);
        installed[i] = false;
    }
    watched = NULL;
}
