/*
 * check_run.c - one run of a student's program on the memory backend.
 *
 * The program gets its inputs on stdin, BGI_BACKEND=memory and
 * BGI_SNAPSHOT=shot, so it draws into memory and leaves its picture when
 * it calls closegraph() (or exits without it: the library closes graphics
 * at exit). Waiting for keys ends by itself on the virtual clock (getch()
 * gives Esc when no key can come). A program that computes for ever is
 * stopped by a CPU limit, and one that blocks by a wall-clock timeout: the
 * last resort, since lab programs do loop forever when an input is wrong.
 */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check.h"

static void child(const char *prog, int in_fd, int out_fd, const char *shot, unsigned timeout_s,
                  int text)
{
    setpgid(0, 0);
    dup2(in_fd, 0);
    dup2(out_fd, 1);
    dup2(out_fd, 2);
    close(in_fd);
    close(out_fd);
    setenv("BGI_BACKEND", "memory", 1);
    setenv("BGI_SNAPSHOT", shot, 1);
    /* Borland's screen and no leftovers of the teacher's own session. */
    unsetenv("BGI_SIZE");
    unsetenv("BGI_INPUT");
    unsetenv("BGI_REALTIME");
    if (text)
        setenv("BGI_TEXTLAYER", "1", 1);
    else
        unsetenv("BGI_TEXTLAYER");
    struct rlimit cpu = { timeout_s, timeout_s + 1 };
    setrlimit(RLIMIT_CPU, &cpu);
    char *argv[] = { (char *)prog, NULL };
    execv(prog, argv);
    fprintf(stderr, "cannot run %s: %s\n", prog, strerror(errno));
    _exit(127);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec / 1e9;
}

int check_run_program(const char *prog, const char *input, const char *shot, unsigned timeout_s,
                      int text, struct check_run *o)
{
    memset(o, 0, sizeof *o);
    unlink(shot);
    char out_path[4200];
    snprintf(out_path, sizeof out_path, "%s.out", shot);
    int in[2];
    int out_fd = open(out_path, O_RDWR | O_CREAT | O_TRUNC, 0600);
    if (out_fd < 0 || pipe(in) < 0) {
        fprintf(stderr, "bgilab check: cannot prepare %s: %s\n", out_path, strerror(errno));
        if (out_fd >= 0)
            close(out_fd);
        return -1;
    }
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) {
        fprintf(stderr, "bgilab check: cannot start %s: %s\n", prog, strerror(errno));
        close(in[0]);
        close(in[1]);
        close(out_fd);
        return -1;
    }
    if (pid == 0) {
        close(in[1]);
        child(prog, in[0], out_fd, shot, timeout_s, text);
    }
    close(in[0]);
    /* The inputs are a line or two: far below a pipe's buffer, so this
     * never blocks, even if the program reads nothing. */
    void (*old)(int) = signal(SIGPIPE, SIG_IGN);
    ssize_t wr = write(in[1], input, strlen(input));
    (void)wr;
    close(in[1]);
    signal(SIGPIPE, old);
    int status = 0;
    double deadline = now_s() + timeout_s * 2.0;
    for (;;) {
        pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid)
            break;
        if (r < 0 && errno != EINTR)
            break;
        if (now_s() > deadline) {
            kill(-pid, SIGKILL);
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            o->timed_out = 1;
            break;
        }
        poll(NULL, 0, 5);
    }
    kill(-pid, SIGKILL); /* anything it left running */
    if (WIFEXITED(status)) {
        o->exited = 1;
        o->status = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
        o->signal = WTERMSIG(status);
        if (o->signal == SIGXCPU || o->signal == SIGKILL)
            o->timed_out = 1;
    }
    lseek(out_fd, 0, SEEK_SET);
    ssize_t n = read(out_fd, o->output, sizeof o->output - 1);
    o->output[n > 0 ? n : 0] = '\0';
    close(out_fd);
    unlink(out_path);
    struct stat st;
    o->snapshot = stat(shot, &st) == 0 && st.st_size > 0;
    return 0;
}
