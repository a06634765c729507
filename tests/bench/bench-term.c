/*
 * bench-term.c - the terminal backend's present, measured (never asserted):
 * a fixed 640x480 16-colour scene sent whole in sixel, kitty, iTerm2 and
 * symbols mode (frames/s, CPU per frame also as a percentage of memcpy of the RGB
 * bytes it covers, bytes/frame), animation frames whose damage is one 32x32
 * square or a band of 32 rows, sixel on one chafa thread, the conversion
 * before chafa, and libchafa's own `chafa` command on the same frame. The
 * backend opens a pseudo-terminal of 120x45 cells of 6x13 pixels (160x60
 * for symbols), then writes into a pipe that a thread drains and counts.
 *
 * Usage: bench-term [scale]   (scale < 1 runs shorter: 0.01 is a smoke test)
 */
#include <fcntl.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <chafa.h>

#include "barebgi.h"
#include "graphics.h"
#include "bgi/ctx.h"
#include "bgi/internal.h"
#include "display/convert.h"
#include "display/display.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* CPU time of the process (chafa encodes on worker threads; the drain threads
 * cost little): the encoding's cost, whatever else the machine runs */
static double cpu(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static double children_cpu(void)
{
    struct rusage ru;
    getrusage(RUSAGE_CHILDREN, &ru);
    return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

static atomic_llong drained;
static int master = -1, pipe_rd = -1, pipe_wr = -1;

/* Counts and drops what the backend writes (a pipe: a pty's throughput
 * would be measured instead of the encoding). */
static void *drain(void *arg)
{
    int fd = *(int *)arg;
    char buf[1 << 16];
    for (;;) {
        ssize_t n = read(fd, buf, sizeof buf);
        if (n <= 0)
            return NULL;
        atomic_fetch_add(&drained, (long long)n);
    }
}

/* Waits until the drain thread has read everything written so far. */
static long long settle(void)
{
    long long last = -1, cur;
    while ((cur = atomic_load(&drained)) != last) {
        last = cur;
        usleep(20000);
    }
    return cur;
}

static uint32_t lcg = 12345;
static int rnd(int n)
{
    lcg = lcg * 1664525u + 1013904223u;
    return (int)((lcg >> 8) % (uint32_t)n);
}

static void scene(void)
{
    cleardevice();
    for (int i = 0; i < 40; i++) {
        setfillstyle(SOLID_FILL, 1 + rnd(15));
        int x = rnd(600), y = rnd(440), w = 10 + rnd(120), h = 10 + rnd(90);
        bar(x, y, x + w, y + h);
    }
    for (int i = 0; i < 60; i++) {
        setcolor(1 + rnd(15));
        int x0 = rnd(640), y0 = rnd(480), x1 = rnd(640), y1 = rnd(480);
        line(x0, y0, x1, y1);
        int cx = rnd(640), cy = rnd(480), r = 5 + rnd(80);
        circle(cx, cy, r);
    }
    setcolor(WHITE);
    outtextxy(20, 460, "barebgi terminal bench");
}

static int scale_n(double scale, int n) { return (int)(n * scale) + 1; }

/* CPU time of memcpy of bytes (the present table's yardstick), best of 5. */
static double memcpy_cpu(size_t bytes)
{
    uint8_t *a = calloc(1, bytes), *b = calloc(1, bytes);
    double best = 1e9;
    for (int rep = 0; rep < 5 && a && b; rep++) {
        double c = cpu();
        for (int i = 0; i < 50; i++) {
            memcpy(b, a, bytes);
            __asm__ volatile("" : : "r"(b) : "memory");
        }
        double dc = (cpu() - c) / 50;
        best = dc < best ? dc : best;
    }
    free(a);
    free(b);
    return best;
}

/* n presents, best of 3: the whole page, or an animation frame in which one
 * rectangle changes (a 32x32 square; a band of 32 whole rows, as the
 * present table's bands); with the CPU time as a percentage of memcpy of
 * the RGB frame bytes the change covers (the present table's measure). */
static void time_presents(bgi_display *d, bgi_canvas *page, const uint32_t *lut, const char *mode,
                          const char *what, int n, const bgi_rect *change)
{
    bgi_rect all = { 0, 0, 639, 479 }, sq = change ? *change : all;
    bool square = change != NULL;
    double best = 1e9, bestc = 1e9;
    long long bytes = 0;
    for (int rep = 0; rep < 3; rep++) {
        long long b0 = settle();
        double t = now(), c = cpu();
        for (int i = 0; i < n; i++) {
            if (square) {
                setfillstyle(SOLID_FILL, i & 1 ? LIGHTBLUE : MAGENTA);
                bar(sq.x0, sq.y0, sq.x1, sq.y1);
                page->dirty = bgi_rect_empty();
            }
            d->ops->present(d, page, lut, square ? sq : all, !square);
        }
        double dt = now() - t, dc = cpu() - c;
        bytes = (settle() - b0) / n;
        best = dt / n < best ? dt / n : best;
        bestc = dc / n < bestc ? dc / n : bestc;
    }
    double mc = memcpy_cpu((size_t)(sq.x1 - sq.x0 + 1) * (size_t)(sq.y1 - sq.y0 + 1) * 3);
    printf("term %-8s %s %8.1f frames/s  %8.2f ms (cpu %7.2f ms, %5.2f%% of memcpy)  %9lld "
           "bytes/frame\n", mode, what, 1 / best, best * 1e3, bestc * 1e3, 100 * mc / bestc, bytes);
}

static void bench_mode(const char *mode, int cols, int rows, double scale)
{
    struct winsize ws = { (unsigned short)rows, (unsigned short)cols, (unsigned short)(cols * 6),
                          (unsigned short)(rows * 13) };
    int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
    ioctl(slave, TIOCSWINSZ, &ws);
    setenv("BGI_TERM_MODE", mode, 1);
    setenv("BGI_TERM_FPS", "0", 1);
    setenv("TERM", "xterm-256color", 1);
    setenv("COLORTERM", "truecolor", 1);
    int saved = dup(1);
    dup2(slave, 1);
    bgi_display d;
    int rc = bgi_display_open(&d, "term", 640, 480);
    dup2(saved, 1);
    close(saved);
    close(slave);
    if (rc != 0) {
        printf("term %-8s could not open (%d)\n", mode, rc);
        return;
    }
    /* the backend's own descriptor of the terminal (opened by name): into the pipe */
    char want[256], got[256], link[64];
    snprintf(want, sizeof want, "%s", ptsname(master));
    for (int fd = 3; fd < 256; fd++) {
        snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
        ssize_t k = readlink(link, got, sizeof got - 1);
        if (k > 0 && (got[k] = 0, strcmp(got, want) == 0))
            dup2(pipe_wr, fd);
    }
    struct bgi *g = bgi_current();
    const uint32_t *lut = bgi_palette_lut(g);
    bgi_canvas *page = &g->pages[g->visual];
    bgi_rect all = { 0, 0, 639, 479 };
    d.ops->present(&d, page, lut, all, true); /* the first frame also clears */

    bgi_rect square = { 300, 200, 331, 231 }, band = { 0, 200, 639, 231 };
    time_presents(&d, page, lut, mode, "full frame  ", scale_n(scale, 40), NULL);
    time_presents(&d, page, lut, mode, "32x32 damage", scale_n(scale, 200), &square);
    time_presents(&d, page, lut, mode, "32-row band ", scale_n(scale, 100), &band);
    bgi_display_close(&d);
}

/* What the backend pays before libchafa: the page through the palette into
 * the RGB frame chafa reads (the converter every backend shares), beside
 * memcpy of the frame's bytes; at scales 1 and 2 (sixel and kitty frames
 * are device pixels). */
static void time_convert(bgi_canvas *page, const uint32_t *lut, double scale)
{
    for (int s = 1; s <= 2; s++) {
        size_t pitch = (size_t)640 * s * 3, bytes = pitch * 480 * (size_t)s;
        uint8_t *frame = malloc(bytes), *copy = malloc(bytes);
        bgi_surface dst = { frame, pitch, 640 * s, 480 * s, BGI_PIX_BGR888 };
        bgi_converter cv;
        if (!frame || !copy || bgi_converter_init(&cv, &dst, 640, 480, s) != 0)
            return;
        bgi_rect all = { 0, 0, 639, 479 };
        int n = scale_n(scale, 200);
        double bestc = 1e9, bestm = 1e9;
        for (int rep = 0; rep < 5; rep++) {
            double c = cpu();
            for (int i = 0; i < n; i++)
                bgi_convert(&cv, page, lut, all);
            double dc = (cpu() - c) / n;
            c = cpu();
            for (int i = 0; i < n; i++) {
                memcpy(copy, frame, bytes);
                __asm__ volatile("" : : "r"(copy) : "memory");
            }
            double dm = (cpu() - c) / n;
            bestc = dc < bestc ? dc : bestc;
            bestm = dm < bestm ? dm : bestm;
        }
        printf("term convert x%d  page -> RGB frame  %7.3f ms (memcpy of its %zu bytes %.3f ms: "
               "convert at %.0f%% of memcpy)\n", s, bestc * 1e3, bytes, bestm * 1e3, 100 * bestm / bestc);
        bgi_converter_free(&cv);
        free(frame);
        free(copy);
    }
}

/* libchafa's command on the same frame (a PNG), output to a file. */
static void bench_chafa(const char *format, const char *size, const char *png, double scale)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "chafa -f %s --size %s --dither none %s > /tmp/bench-term-chafa.out "
             "2>/dev/null", format, size, png);
    if (system("command -v chafa >/dev/null 2>&1") != 0) {
        printf("chafa %-7s not installed\n", format);
        return;
    }
    int n = scale_n(scale, 10);
    double best = 1e9, bestc = 1e9;
    for (int rep = 0; rep < 3; rep++) {
        double t = now(), c = children_cpu();
        for (int i = 0; i < n; i++)
            if (system(cmd) != 0)
                return;
        double dt = (now() - t) / n, dc = (children_cpu() - c) / n;
        best = dt < best ? dt : best;
        bestc = dc < bestc ? dc : bestc;
    }
    FILE *f = fopen("/tmp/bench-term-chafa.out", "rb");
    long bytes = 0;
    if (f) {
        fseek(f, 0, SEEK_END);
        bytes = ftell(f);
        fclose(f);
    }
    printf("chafa %-13s command %8.1f frames/s  %8.2f ms (cpu %7.2f ms)  %9ld bytes/frame "
           "(a process, PNG load)\n", format, 1 / best, best * 1e3, bestc * 1e3, bytes);
}

int main(int argc, char **argv)
{
    double scale = argc > 1 ? atof(argv[1]) : 1.0;
    if (scale <= 0)
        scale = 1.0;
    setenv("BGI_BACKEND", "memory", 1);
    const char *png = "/tmp/bench-term-frame.png";
    setenv("BGI_SNAPSHOT", png, 1);
    int gd = VGA, gm = VGAHI;
    initgraph(&gd, &gm, "");
    scene();
    struct bgi *g = bgi_current();
    bgi_snapshot_ctx(g, png);
    master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) < 0 || unlockpt(master) < 0) {
        printf("no pseudo-terminals: skipped\n");
        return 0;
    }
    int fds[2];
    if (pipe(fds) != 0)
        return 1;
    pipe_rd = fds[0];
    pipe_wr = fds[1];
    fcntl(pipe_wr, F_SETPIPE_SZ, 1 << 20);
    pthread_t th[2];
    pthread_create(&th[0], NULL, drain, &master);
    pthread_create(&th[1], NULL, drain, &pipe_rd);
    printf("640x480 16-colour scene; pty of 120x45 cells of 6x13 pixels (symbols: 160x60 cells); "
           "%ld cores online, chafa uses %d threads\n", sysconf(_SC_NPROCESSORS_ONLN),
           chafa_get_n_actual_threads());
    time_convert(&g->pages[g->visual], bgi_palette_lut(g), scale);
    bench_mode("sixel", 120, 45, scale);
    /* chafa's worker threads (one per core by default) spread the work; one
     * thread is what a loaded machine, or a one-core board, gives */
    int threads = chafa_get_n_threads();
    chafa_set_n_threads(1);
    printf("(one chafa thread)\n");
    bench_mode("sixel", 120, 45, scale);
    chafa_set_n_threads(threads);
    bench_mode("kitty", 120, 45, scale);
    bench_mode("iterm", 120, 45, scale);
    bench_mode("symbols", 160, 60, scale);
    chafa_set_n_threads(1);
    printf("(one chafa thread)\n");
    bench_mode("symbols", 160, 60, scale);
    chafa_set_n_threads(threads);
    bench_chafa("sixels", "108x37", png, scale);
    bench_chafa("sixels -c 240", "108x37", png, scale);
    bench_chafa("kitty", "108x37", png, scale);
    bench_chafa("iterm", "108x37", png, scale);
    bench_chafa("symbols", "160x60", png, scale);
    unsetenv("BGI_SNAPSHOT");
    closegraph();
    return 0;
}
