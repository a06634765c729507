/*
 * test-tty.c - the terminal source on a pseudo-terminal: raw mode while
 * open, keys parsed, the lone-Esc timeout, the previous state restored.
 *
 * A child becomes session leader with the pty's slave as its controlling
 * terminal (what /dev/tty opens); the parent types into the master.
 * The quit chord Ctrl+\: the reader thread ends the program on it (through
 * the quit hook here) while the program's thread loops elsewhere, with the
 * terminal restored first; with BGI_QUIT_CHORD=none the terminal keeps its
 * own quit character (VQUIT untouched).
 */
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include "check.h"
#include "input/input_int.h"

static int key(bgi_input *in)
{
    if (!bgi_input_poll(in, 5000))
        return -1;
    return bgi_keyq_get(&in->q);
}

static void quit_hook(void)
{
    struct termios t;
    /* the input room restored the terminal before calling us */
    _exit(tcgetattr(0, &t) == 0 && (t.c_lflag & ICANON) ? 7 : 8);
}

static int child(const char *slave, int go)
{
    setsid();
    int fd = open(slave, O_RDWR); /* the session leader's first tty: controlling */
    CHECK(fd >= 0);
    CHECK(dup2(fd, 0) == 0);
    ioctl(fd, TIOCSCTTY, 0);
    struct termios before;
    CHECK(tcgetattr(fd, &before) == 0);
    CHECK(before.c_lflag & ICANON);

    static bgi_input in;
    setenv("BGI_QUIT_CHORD", "none", 1);
    CHECK_EQ(bgi_input_add_source(&in, &bgi_source_tty, false), 0);
    struct termios raw;
    CHECK(tcgetattr(fd, &raw) == 0);
    CHECK(!(raw.c_lflag & (ICANON | ECHO)));
    CHECK(raw.c_lflag & ISIG);
    CHECK(raw.c_cc[VQUIT] == before.c_cc[VQUIT]); /* BGI_QUIT_CHORD=none */
    CHECK(write(go, "r", 1) == 1); /* raw now: the parent may type */

    CHECK_EQ(key(&in), 'h');
    CHECK_EQ(key(&in), 13);
    CHECK_EQ(key(&in), 0);
    CHECK_EQ(key(&in), 72);
    CHECK_EQ(key(&in), 0);
    CHECK_EQ(key(&in), 59);
    CHECK_EQ(key(&in), 8);
    CHECK_EQ(key(&in), 27); /* the lone Esc, after its timeout */
    CHECK(write(go, "e", 1) == 1); /* only now the next key is typed */
    CHECK_EQ(key(&in), 'q');

    bgi_input_close(&in);
    struct termios after;
    CHECK(tcgetattr(fd, &after) == 0);
    CHECK(after.c_lflag == before.c_lflag);
    CHECK(after.c_iflag == before.c_iflag);
    CHECK(after.c_cc[VQUIT] == before.c_cc[VQUIT]);

    unsetenv("BGI_QUIT_CHORD");
    bgi_input_set_quit_hook(quit_hook);
    CHECK_EQ(bgi_input_add_source(&in, &bgi_source_tty, false), 0);
    CHECK(write(go, "c", 1) == 1);
    for (volatile unsigned long i = 0;; i++) /* a student's loop: never reads a key */
        ;
}

int main(void)
{
    int m = posix_openpt(O_RDWR | O_NOCTTY);
    if (m < 0 || grantpt(m) < 0 || unlockpt(m) < 0) {
        fprintf(stderr, "no pseudo-terminals here: skipped\n");
        return 77;
    }
    char slave[128];
    CHECK(ptsname_r(m, slave, sizeof slave) == 0);
    int go[2];
    CHECK(pipe(go) == 0);
    pid_t pid = fork();
    CHECK(pid >= 0);
    if (pid == 0) {
        close(go[0]);
        _exit(child(slave, go[1]));
    }
    close(go[1]);
    char c;
    CHECK(read(go[0], &c, 1) == 1);
    const char *typed = "h\r\x1b[A\x1bOP\x7f\x1b";
    CHECK(write(m, typed, strlen(typed)) == (ssize_t)strlen(typed));
    /* the Esc stands alone: 'q' is typed only once the child has timed it out */
    CHECK(read(go[0], &c, 1) == 1 && c == 'e');
    CHECK(write(m, "q", 1) == 1);
    CHECK(read(go[0], &c, 1) == 1 && c == 'c'); /* the chord is on, the child loops */
    CHECK(write(m, "\x1c", 1) == 1);
    int st = 0;
    CHECK(waitpid(pid, &st, 0) == pid);
    CHECK(WIFEXITED(st));
    CHECK_EQ(WEXITSTATUS(st), 7); /* ended by the chord, the terminal restored first */
    return 0;
}
