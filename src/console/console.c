/*
 * console.c - VT ownership and putting everything back (see console.h).
 *
 * State is static: there is one VT per process, and the signal handlers must
 * reach it without locks. Everything the restore path needs is saved at open,
 * so that restoring is a handful of ioctls (async-signal-safe).
 */
#include "console.h"

#include <errno.h>
#include <fcntl.h>
#include <linux/kd.h>
#include <linux/vt.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include "../base/log.h"
#include "restore.h"

#define SIG_RELEASE SIGUSR1
#define SIG_ACQUIRE SIGUSR2

static const int exit_signals[] = { SIGINT, SIGTERM, SIGHUP };
static const int fatal_signals[] = { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT };
#define NEXIT (sizeof exit_signals / sizeof exit_signals[0])
#define NFATAL (sizeof fatal_signals / sizeof fatal_signals[0])

static struct {
    volatile sig_atomic_t active; /* graphics owned; the restore path runs once */
    int fd;                       /* our VT */
    int vtnum;
    bgi_console_hooks hooks;
    int kdmode_restore;       /* what the VT goes back to: as found, unless a dead program's */
    int kbmode_restore;       /* what the keyboard goes back to */
    volatile sig_atomic_t kb_off;
    bool vtmode_saved_ok;
    struct vt_mode vtmode_saved;
    bool termios_saved_ok;
    struct termios termios_saved;
    struct sigaction old_exit[NEXIT], old_fatal[NFATAL], old_rel, old_acq;
    bool exit_installed[NEXIT];
    bool atexit_done;
} con = { .fd = -1 };

/* ---- restoring (async-signal-safe) ---- */

static void restore_all(void)
{
    if (!con.active)
        return;
    con.active = 0;
    int saved_errno = errno;
    if (con.hooks.restore)
        con.hooks.restore(con.hooks.ctx);
    if (con.vtmode_saved_ok) {
        struct vt_mode m = con.vtmode_saved;
        if (m.mode == VT_PROCESS) /* ours or a dead predecessor's: automatic again */
            m.mode = VT_AUTO;
        ioctl(con.fd, VT_SETMODE, &m);
    }
    ioctl(con.fd, KDSETMODE, con.kdmode_restore);
    ioctl(con.fd, KDSKBMODE, con.kbmode_restore);
    con.kb_off = 0;
    if (con.termios_saved_ok)
        tcsetattr(con.fd, TCSANOW, &con.termios_saved);
    errno = saved_errno;
}

static int signal_index(const int *list, size_t n, int sig)
{
    for (size_t i = 0; i < n; i++)
        if (list[i] == sig)
            return (int)i;
    return -1;
}

/* Exit and fatal signals: restore, then deliver the signal again to what was
 * there before us (the default action, usually). */
static void on_deadly_signal(int sig)
{
    /* The terminal mode and evdev grabs first (restore.c's own handler
     * chains to ours only when it was installed after us, and is gone after
     * restorecrtmode/setgraphmode reinstalled ours); idempotent. Then the VT. */
    bgi_restore_emergency();
    restore_all();
    int i = signal_index(exit_signals, NEXIT, sig);
    if (i >= 0) {
        sigaction(sig, &con.old_exit[i], NULL);
    } else {
        i = signal_index(fatal_signals, NFATAL, sig);
        if (i >= 0)
            sigaction(sig, &con.old_fatal[i], NULL);
    }
    /* Blocked while we run; delivered when this handler returns (a synchronous
     * fault would recur on return anyway). */
    raise(sig);
}

/* ---- VT switching ---- */

static void on_release(int sig)
{
    (void)sig;
    int saved_errno = errno;
    if (con.active) {
        if (con.hooks.suspended)
            *con.hooks.suspended = true;
        if (con.hooks.release)
            con.hooks.release(con.hooks.ctx);
        ioctl(con.fd, VT_RELDISP, 1);
    }
    errno = saved_errno;
}

static void on_acquire(int sig)
{
    (void)sig;
    int saved_errno = errno;
    if (con.active) {
        ioctl(con.fd, VT_RELDISP, VT_ACKACQ);
        if (con.hooks.acquire)
            con.hooks.acquire(con.hooks.ctx);
        if (con.hooks.redraw)
            *con.hooks.redraw = true;
        if (con.hooks.suspended)
            *con.hooks.suspended = false;
    }
    errno = saved_errno;
}

static void vt_sigset(sigset_t *s)
{
    sigemptyset(s);
    sigaddset(s, SIG_RELEASE);
    sigaddset(s, SIG_ACQUIRE);
}

void bgi_console_lock(void)
{
    sigset_t s;
    vt_sigset(&s);
    pthread_sigmask(SIG_BLOCK, &s, NULL);
}

void bgi_console_unlock(void)
{
    sigset_t s;
    vt_sigset(&s);
    pthread_sigmask(SIG_UNBLOCK, &s, NULL);
}

/* ---- opening ---- */

/* A VT's number from its device, 0 when fd is not a VT (/dev/tty0 included). */
static int vt_number(int fd)
{
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISCHR(st.st_mode) || major(st.st_rdev) != 4)
        return 0;
    unsigned m = minor(st.st_rdev);
    return m >= 1 && m <= 63 ? (int)m : 0;
}

int bgi_console_own_vt(void)
{
    for (int fd = 0; fd <= 2; fd++) {
        int n = vt_number(fd);
        if (n)
            return n;
    }
    return 0;
}

/* Our own open file description of VT n: its lock must not be shared with
 * the shell that gave us fd 0 (a dup would be, and outlive us). */
static int open_vt(int n)
{
    char path[32];
    snprintf(path, sizeof path, "/dev/tty%d", n);
    int fd = open(path, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        for (int i = 0; i <= 2 && fd < 0; i++)
            if (vt_number(i) == n) {
                snprintf(path, sizeof path, "/proc/self/fd/%d", i);
                fd = open(path, O_RDWR | O_NOCTTY | O_CLOEXEC);
                if (fd < 0) /* no /proc, no access by name: share fd i's (no lock then) */
                    fd = fcntl(i, F_DUPFD_CLOEXEC, 3);
            }
    }
    return fd;
}

static int find_vt(int *vtnum, char *why, size_t whylen)
{
    int n = bgi_console_own_vt();
    if (n) {
        int fd = open_vt(n);
        if (fd >= 0) {
            *vtnum = n;
            return fd;
        }
    }
    /* Not started from a VT (a service, a job without a terminal): the active one. */
    int t0 = open("/dev/tty0", O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (t0 < 0)
        t0 = open("/dev/tty0", O_RDONLY | O_NOCTTY | O_CLOEXEC);
    if (t0 < 0) {
        int e = errno;
        snprintf(why, whylen, "no virtual terminal: /dev/tty0: %s%s", strerror(e),
                 e == EACCES ? " (run the program from a console login)"
                             : "");
        return -e;
    }
    struct vt_stat vs;
    int rc = ioctl(t0, VT_GETSTATE, &vs);
    int e = errno;
    close(t0);
    if (rc != 0) {
        snprintf(why, whylen, "no virtual terminal: /dev/tty0: VT_GETSTATE: %s", strerror(e));
        return -e;
    }
    char path[32];
    snprintf(path, sizeof path, "/dev/tty%d", vs.v_active);
    int fd = open(path, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        e = errno;
        snprintf(why, whylen, "no virtual terminal: %s: %s", path, strerror(e));
        return -e;
    }
    *vtnum = vs.v_active;
    return fd;
}

/* The keyboard mode to restore when the saved one is unusable (K_OFF, K_RAW). */
static int console_text_kbmode(void)
{
    char c = '1';
    int fd = open("/sys/module/vt/parameters/default_utf8", O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
        if (read(fd, &c, 1) != 1)
            c = '1';
        close(fd);
    }
    return c == '0' ? K_XLATE : K_UNICODE;
}

static void atexit_restore(void) { bgi_console_close(); }

static void install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sigfillset(&sa.sa_mask);
    sa.sa_handler = on_deadly_signal;
    for (size_t i = 0; i < NEXIT; i++) {
        /* Only where nobody else listens: a program that catches SIGINT itself
         * keeps its handler (and its closegraph). */
        con.exit_installed[i] = false;
        if (sigaction(exit_signals[i], NULL, &con.old_exit[i]) == 0 &&
            con.old_exit[i].sa_handler == SIG_DFL && !(con.old_exit[i].sa_flags & SA_SIGINFO))
            con.exit_installed[i] = sigaction(exit_signals[i], &sa, NULL) == 0;
    }
    /* Fatal signals: always restore first, then pass on to what was there. */
    sa.sa_flags = SA_ONSTACK;
    for (size_t i = 0; i < NFATAL; i++)
        sigaction(fatal_signals[i], &sa, &con.old_fatal[i]);

    memset(&sa, 0, sizeof sa);
    sa.sa_flags = SA_RESTART;
    vt_sigset(&sa.sa_mask);
    sa.sa_handler = on_release;
    sigaction(SIG_RELEASE, &sa, &con.old_rel);
    sa.sa_handler = on_acquire;
    sigaction(SIG_ACQUIRE, &sa, &con.old_acq);
}

static void uninstall_signals(void)
{
    for (size_t i = 0; i < NEXIT; i++)
        if (con.exit_installed[i])
            sigaction(exit_signals[i], &con.old_exit[i], NULL);
    for (size_t i = 0; i < NFATAL; i++)
        sigaction(fatal_signals[i], &con.old_fatal[i], NULL);
    sigaction(SIG_RELEASE, &con.old_rel, NULL);
    sigaction(SIG_ACQUIRE, &con.old_acq, NULL);
}

int bgi_console_open(const bgi_console_hooks *hooks, char *why, size_t whylen)
{
    if (con.active) {
        snprintf(why, whylen, "the console is already in graphics mode");
        return -EBUSY;
    }
    const char *env = getenv("BGI_CONSOLE");
    if (env && strcmp(env, "0") == 0) {
        snprintf(why, whylen, "BGI_CONSOLE=0: not taking the virtual terminal");
        return -ENOTTY;
    }
    int vtnum = 0;
    int fd = find_vt(&vtnum, why, whylen);
    if (fd < 0)
        return fd;

    /* One graphics program per VT. The lock is an open file description's:
     * it goes when the holder dies however it dies, so a VT left in graphics
     * with its lock free is a dead program's state, repaired at our exit. */
    bool locked = flock(fd, LOCK_EX | LOCK_NB) == 0;
    if (!locked && errno == EWOULDBLOCK) {
        snprintf(why, whylen,
                 "/dev/tty%d: another graphics program is running on this console; "
                 "end it first (or run this one on another console)", vtnum);
        close(fd);
        return -EBUSY;
    }
    int kdmode = KD_TEXT;
    if (ioctl(fd, KDGETMODE, &kdmode) != 0 || ioctl(fd, KDSETMODE, KD_GRAPHICS) != 0) {
        int e = errno;
        snprintf(why, whylen, "/dev/tty%d: KDSETMODE: %s%s", vtnum, strerror(e),
                 e == EPERM ? " (run the program from that console's own login)" : "");
        close(fd);
        return -e;
    }

    /* Bring our VT to the front if it is not (started from a background VT). */
    struct vt_stat vs;
    if (ioctl(fd, VT_GETSTATE, &vs) == 0 && vs.v_active != vtnum) {
        ioctl(fd, VT_ACTIVATE, vtnum);
        ioctl(fd, VT_WAITACTIVE, vtnum);
    }

    con.fd = fd;
    con.vtnum = vtnum;
    con.hooks = *hooks;
    /* KD_GRAPHICS found with the lock free: a program that died in graphics. */
    con.kdmode_restore = kdmode == KD_GRAPHICS && locked ? KD_TEXT : kdmode;
    if (kdmode == KD_GRAPHICS && locked)
        bgi_log_info("console: /dev/tty%d was left in graphics mode by a program that ended; "
                     "it goes back to text mode when this one ends", vtnum);

    int kb = K_UNICODE;
    if (ioctl(fd, KDGKBMODE, &kb) != 0)
        kb = -1;
    /* A predecessor that died with the keyboard off (or raw) is not copied. */
    con.kbmode_restore = (kb == K_XLATE || kb == K_UNICODE) ? kb : console_text_kbmode();
    con.kb_off = ioctl(fd, KDSKBMODE, K_OFF) == 0;

    con.termios_saved_ok = tcgetattr(fd, &con.termios_saved) == 0;
    con.vtmode_saved_ok = ioctl(fd, VT_GETMODE, &con.vtmode_saved) == 0;

    con.active = 1;
    install_signals();
    if (!con.atexit_done)
        con.atexit_done = atexit(atexit_restore) == 0;

    struct vt_mode vm;
    memset(&vm, 0, sizeof vm);
    vm.mode = VT_PROCESS;
    vm.relsig = SIG_RELEASE;
    vm.acqsig = SIG_ACQUIRE;
    if (ioctl(fd, VT_SETMODE, &vm) != 0)
        con.vtmode_saved_ok = false; /* stays VT_AUTO: switching just is not announced */
    return 0;
}

void bgi_console_close(void)
{
    if (con.fd < 0)
        return;
    bgi_console_lock();
    restore_all();
    uninstall_signals();
    close(con.fd);
    con.fd = -1;
    memset(&con.hooks, 0, sizeof con.hooks);
    bgi_console_unlock();
}

bool bgi_console_active(void) { return con.active; }
bool bgi_console_keyboard_off(void) { return con.active && con.kb_off; }
int bgi_console_fd(void) { return con.active ? con.fd : -1; }

int bgi_console_keyboard_on(void)
{
    if (!con.active)
        return -ENOTTY;
    if (ioctl(con.fd, KDSKBMODE, con.kbmode_restore) != 0)
        return -errno;
    con.kb_off = 0;
    return 0;
}

int bgi_console_switch_vt(int n)
{
    if (!con.active)
        return -ENOTTY;
    if (n < 1 || n > 63)
        return -EINVAL;
    return ioctl(con.fd, VT_ACTIVATE, n) == 0 ? 0 : -errno;
}
