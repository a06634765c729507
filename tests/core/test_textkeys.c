/*
 * getch() before initgraph, on a real terminal (a pseudo-terminal here):
 * keys as Borland's getch gives them (Enter 13, arrows and F-keys as 0 then
 * the scan code, a lone Esc after a short wait), no echo, and the terminal
 * back in its normal mode between calls, so scanf after getch still works.
 *
 * The child runs the lab-program side on the pty's slave end and reports
 * on a pipe; the parent types on the master end.
 */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include "check.h"
#include "conio.h"
#include "graphics.h"

static void child(const char *slave, int report)
{
    setsid();
    int fd = open(slave, O_RDWR);
    if (fd < 0)
        _exit(90);
    dup2(fd, 0);
    unsetenv("BGI_INPUT");
    FILE *out = fdopen(report, "w");
    setvbuf(out, NULL, _IONBF, 0);
    for (int i = 0; i < 12; i++) {
        if (i == 3) /* after the 0 of the up arrow: its scan code is waiting */
            fprintf(out, "kbhit %d\n", kbhit() ? 1 : 0);
        int c = getch();
        struct termios t;
        tcgetattr(0, &t);
        /* the value, and whether the terminal is cooked again after the call */
        fprintf(out, "%d %d\n", c, (t.c_lflag & ICANON) && (t.c_lflag & ECHO) ? 1 : 0);
    }
    /* a line read the normal way after getch */
    int n = 0;
    if (scanf("%d", &n) == 1)
        fprintf(out, "scanf %d\n", n);
    /* a text-mode kbhit loop ends when a key is typed */
    fprintf(out, "looping\n");
    long spins = 0;
    while (!kbhit())
        spins++;
    fprintf(out, "kbhit-getch %d\n", getch());
    /* an arrow read in text mode: its scan code still comes first after initgraph */
    fprintf(out, "text %d\n", getch());
    setenv("BGI_BACKEND", "memory", 1);
    setenv("BGI_INPUT", "q", 1);
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    int a = getch(), b = getch();
    fprintf(out, "graphics %d %d\n", a, b);
    closegraph();
    _exit(0);
}

/* Waits (up to 10 s) until the child's getch has the terminal raw: keys
 * typed ahead of that are echoed by the terminal itself, as on any Unix
 * terminal, before the program could ask for them. The master end sees
 * the slave's modes. */
static void wait_raw(int m)
{
    for (int i = 0; i < 10000; i++) {
        struct termios t;
        if (tcgetattr(m, &t) == 0 && !(t.c_lflag & ICANON))
            return;
        usleep(1000);
    }
    fprintf(stderr, "the child never put the terminal in raw mode\n");
    check_failures++;
}

static int read_report(FILE *in, int *c, int *cooked)
{
    return fscanf(in, "%d %d", c, cooked) == 2;
}

int main(void)
{
    int m = posix_openpt(O_RDWR | O_NOCTTY);
    char slave[128];
    if (m < 0 || grantpt(m) < 0 || unlockpt(m) < 0 || ptsname_r(m, slave, sizeof slave) != 0) {
        printf("no pseudo-terminals here: skipped\n");
        return 77;
    }
    int pfd[2];
    CHECK(pipe(pfd) == 0);
    pid_t pid = fork();
    if (pid == 0) {
        close(m);
        close(pfd[0]);
        child(slave, pfd[1]);
    }
    close(pfd[1]);
    FILE *in = fdopen(pfd[0], "r");
    /* one key sequence per write; the lone Esc gets a pause before the next key */
    static const struct {
        const char *bytes;
        int want[2];
    } keys[] = {
        { "a", { 'a', -1 } },     { "\r", { 13, -1 } },      { "\x1b[A", { 0, 72 } },
        { "\x1bOP", { 0, 59 } },  { "\x1b[3~", { 0, 83 } },  { "\x1b", { 27, -1 } },
        { "\x1b[6~", { 0, 81 } }, { "Z", { 'Z', -1 } },
    };
    int got = 0;
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
        wait_raw(m);
        CHECK(write(m, keys[k].bytes, strlen(keys[k].bytes)) == (ssize_t)strlen(keys[k].bytes));
        for (int j = 0; j < 2 && keys[k].want[j] >= 0; j++) {
            int c = -9, cooked = -9;
            if (got == 3) {
                int hit = -1;
                CHECK(fscanf(in, " kbhit %d", &hit) == 1);
                CHECK_EQ(hit, 1);
            }
            if (!read_report(in, &c, &cooked)) {
                fprintf(stderr, "key %zu: no report\n", k);
                check_failures++;
                break;
            }
            got++;
            if (c != keys[k].want[j])
                fprintf(stderr, "key %zu (%zu bytes): getch gave %d, expected %d\n", k,
                        strlen(keys[k].bytes), c, keys[k].want[j]);
            CHECK_EQ(c, keys[k].want[j]);
            CHECK_EQ(cooked, 1);
        }
    }
    CHECK_EQ(got, 12);
    /* now a normal line for scanf: the terminal is cooked, so it arrives at Enter */
    CHECK(write(m, "42\r", 3) == 3);
    char line[64] = "";
    CHECK(fscanf(in, " %63[^\n]", line) == 1);
    CHECK(strcmp(line, "scanf 42") == 0);
    /* nothing was echoed to the terminal by getch: only the cooked "42" line */
    char echo[256];
    struct pollfd p = { m, POLLIN, 0 };
    size_t ne = 0;
    while (poll(&p, 1, 200) > 0 && ne < sizeof echo - 1) {
        ssize_t n = read(m, echo + ne, sizeof echo - 1 - ne);
        if (n <= 0)
            break;
        ne += (size_t)n;
    }
    echo[ne] = 0;
    CHECK(strstr(echo, "42") != NULL);
    CHECK(strchr(echo, 'a') == NULL && strchr(echo, 'Z') == NULL);
    /* kbhit before initgraph */
    CHECK(fscanf(in, " %63s", line) == 1 && strcmp(line, "looping") == 0);
    CHECK(write(m, "k", 1) == 1);
    int k = -1;
    CHECK(fscanf(in, " kbhit-getch %d", &k) == 1);
    CHECK_EQ(k, 'k');
    /* Down in text mode, then initgraph: 0 in text mode, 80 first in graphics */
    wait_raw(m);
    CHECK(write(m, "\x1b[B", 3) == 3);
    int t0 = -1, g1 = -1, g2 = -1;
    CHECK(fscanf(in, " text %d", &t0) == 1);
    CHECK_EQ(t0, 0);
    CHECK(fscanf(in, " graphics %d %d", &g1, &g2) == 2);
    CHECK_EQ(g1, 80);
    CHECK_EQ(g2, 'q');
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    CHECK_DONE();
}
