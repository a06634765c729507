/*
 * bench.c - barebgi's speed, measured (never asserted): fixed pseudo-random
 * scenes (own LCG) on a 640x480 memory canvas; per workload the best of
 * three runs in ops/s, a frame checksum, and the fraction of its limit
 * measured in the same run: memset over the canvas for clears and
 * full-screen bars, a plain one-store-per-pixel loop over exactly the same
 * pixels for lines and circles, memcpy of the destination for presents.
 *
 * Usage: bench [scale] [present [NAME]]   (scale < 1 runs shorter, e.g. 0.01 as a
 *        smoke test; `present` measures only the presents, NAME only those whose
 *        label contains it, e.g. 565-tc-x1)
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "barebgi.h"
#include "graphics.h"
#include "bgi/ctx.h"
#include "display/convert.h"

static uint32_t lcg_state;
static void lcg_seed(uint32_t s) { lcg_state = s; }
static int rnd(int n)
{
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return (int)((lcg_state >> 8) % (uint32_t)n);
}

/* The CPU time this thread has run, not the wall clock: on a shared
 * machine a run that was descheduled for a while would otherwise count the
 * other programs' time as ours. (What other programs do to the caches is
 * still in the figures: hence the ratios to limits measured in turn.) */
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static bgi_canvas *canvas(void) { return &bgi_current()->pages[0]; }

static unsigned long long page_checksum(void)
{
    const bgi_canvas *c = canvas();
    unsigned long long h = 1469598103934665603ull;
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            h ^= bgi_canvas_get(c, x, y);
            h *= 1099511628211ull;
        }
    return h;
}

static double scale = 1.0;
static const char *present_only; /* a part of the present labels to run, or NULL */
/* Drop the rows' true-colour marks before each present (canvas.h), so that
 * every one is timed as the first present of such rows. */
static bool present_unmarked;
static long count(double n) { return (long)(n * scale) + 1; }

/* Runs work() three times (same seed each time) and returns the best ops/s. */
static double best_rate(void (*work)(long), long n)
{
    double best = 0;
    for (int rep = 0; rep < 3; rep++) {
        double t = now();
        work(n);
        double rate = n / (now() - t);
        if (rate > best)
            best = rate;
    }
    return best;
}

static void report(const char *name, double rate, unsigned long long sum, double limit, const char *lname)
{
    printf("%-13s %13.0f ops/s  checksum %016llx", name, rate, sum);
    if (limit > 0)
        printf("  %5.1f%% of %s", 100.0 * rate / limit, lname);
    printf("\n");
}

/* ---- workloads ---- */
static int *line_xy;
static void w_lines(long n)
{
    cleardevice();
    for (long i = 0; i < n; i++) {
        setcolor((int)(i & 15));
        line(line_xy[4 * i], line_xy[4 * i + 1], line_xy[4 * i + 2], line_xy[4 * i + 3]);
    }
}

static int *circ;
static void w_circles(long n)
{
    cleardevice();
    for (long i = 0; i < n; i++) {
        setcolor((int)(i & 15));
        circle(circ[3 * i], circ[3 * i + 1], circ[3 * i + 2]);
    }
}

static void w_bars(long n)
{
    cleardevice();
    lcg_seed(3);
    for (long i = 0; i < n; i++) {
        setfillstyle(1 + (int)(i % 11), (int)(i & 15));
        bar(rnd(640), rnd(480), rnd(640), rnd(480));
    }
}

static void w_fullbar(long n)
{
    for (long i = 0; i < n; i++) {
        setfillstyle(SOLID_FILL, (int)(i & 15));
        bar(0, 0, 639, 479);
    }
}

static void w_fillpoly(long n)
{
    cleardevice();
    lcg_seed(4);
    for (long i = 0; i < n; i++) {
        int pts[10];
        for (int k = 0; k < 10; k += 2) {
            pts[k] = rnd(640);
            pts[k + 1] = rnd(480);
        }
        setfillstyle(1 + (int)(i % 11), (int)(i & 15));
        fillpoly(5, pts);
    }
}

static void w_flood(long n)
{
    for (long i = 0; i < n; i++) {
        setfillstyle(i & 1 ? SOLID_FILL : HATCH_FILL, 1 + (int)(i % 14));
        floodfill(5, 5, WHITE);
    }
}

static void w_text(long n)
{
    cleardevice();
    lcg_seed(5);
    for (long i = 0; i < n; i++) {
        setcolor((int)(i & 15));
        outtextxy(rnd(640), rnd(480), "barebgi lab 0123456");
    }
}

static int *pix;
static void w_putpixel(long n)
{
    for (long i = 0; i < n; i++)
        putpixel(pix[2 * i], pix[2 * i + 1], (int)(i & 15));
}

static volatile unsigned sink;
static void w_getpixel(long n)
{
    unsigned acc = 0;
    for (long i = 0; i < n; i++)
        acc += getpixel(pix[2 * i], pix[2 * i + 1]);
    sink = acc;
}

static void w_clear(long n)
{
    for (long i = 0; i < n; i++)
        cleardevice();
}

static size_t canvas_bytes;
static void w_memset(long n)
{
    for (long i = 0; i < n; i++)
        memset(canvas()->px8, (int)(i & 15), canvas_bytes);
}

/* The plain loop: one store per pixel at precomputed addresses. */
static uint32_t *offs;
static long noffs, offs_ops;
static void w_plain(long n)
{
    uint8_t *px = canvas()->px8;
    for (long r = 0; r < n / offs_ops; r++)
        for (long i = 0; i < noffs; i++)
            px[offs[i]] = (uint8_t)(i & 15);
}

static long add_off(long k, int x, int y)
{
    if (x >= 0 && y >= 0 && x < 640 && y < 480)
        offs[k++] = (uint32_t)(y * canvas()->stride + x);
    return k;
}

static void line_offsets(long n)
{
    noffs = 0;
    for (long i = 0; i < n; i++) {
        int x0 = line_xy[4 * i], y0 = line_xy[4 * i + 1], x1 = line_xy[4 * i + 2], y1 = line_xy[4 * i + 3];
        int dx = abs(x1 - x0), sx = x0 < x1 ? 1 : -1, dy = -abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
        int err = dx + dy;
        for (;;) {
            noffs = add_off(noffs, x0, y0);
            if (x0 == x1 && y0 == y1)
                break;
            int e2 = 2 * err;
            if (e2 >= dy) { err += dy; x0 += sx; }
            if (e2 <= dx) { err += dx; y0 += sy; }
        }
    }
    offs_ops = n;
}

static void circle_offsets(long n)
{
    noffs = 0;
    for (long i = 0; i < n; i++) {
        int cx = circ[3 * i], cy = circ[3 * i + 1], r = circ[3 * i + 2];
        int x = r, y = 0, d = 1 - r;
        while (y <= x) {
            int pts[8][2] = { { x, y }, { y, x }, { -y, x }, { -x, y }, { -x, -y }, { -y, -x }, { y, -x }, { x, -y } };
            for (int k = 0; k < 8; k++)
                noffs = add_off(noffs, cx + pts[k][0], cy + pts[k][1]);
            y++;
            if (d < 0)
                d += 2 * y + 1;
            else {
                x--;
                d += 2 * (y - x) + 1;
            }
        }
    }
    offs_ops = n;
}

/* Presents of the page at scale sc onto a 640*sc x 480*sc surface: the
 * whole page, or (rows 32) a band of 32 damaged rows in the middle, as an
 * animation loop presents. The limit is memcpy of the destination bytes
 * the present writes, timed in turn with it, as like the present as a copy
 * can be: from a source of its own (the page, for the present), always the
 * same way (the page is only read, the destination only written), both
 * buffers as warm as the loop leaves them. The source starts half a page
 * off the destination's place within a 4 KiB page: with both at the same
 * offset (two equal malloc()s) glibc's memcpy takes its `rep movsb` path,
 * which on this AMD machine runs a 40 KB band at a tenth of its usual
 * speed, and the presents looked 5x faster than memcpy. The destination
 * starts on a 4 KiB page, as a mapped framebuffer does: malloc's 16 bytes
 * past one split every other 32-byte store of the present across two cache
 * lines (about 5%), while glibc's memcpy aligns its own stores. Both are
 * timed on the same, aligned, destination. */
static void present_bench(bgi_pixfmt fmt, const char *name, int sc, int rows)
{
    char label[64];
    snprintf(label, sizeof label, "%s-x%d%s", name, sc, rows < 480 ? "-band" : "");
    if (present_only && !strstr(label, present_only))
        return;
    uint32_t lut[256];
    for (int i = 0; i < 256; i++)
        lut[i] = (uint32_t)i * 0x010203u;
    bgi_surface s = { 0 };
    s.w = 640 * sc;
    s.h = 480 * sc;
    s.fmt = fmt;
    s.pitch = (size_t)s.w * (size_t)bgi_pixfmt_bytes(fmt);
    size_t bytes = s.pitch * (size_t)s.h;
    s.base = aligned_alloc(4096, (bytes + 4095) & ~(size_t)4095);
    uint8_t *src_block = malloc(bytes + 4096);
    uint8_t *src = src_block + ((uintptr_t)s.base + 2048 - (uintptr_t)src_block) % 4096;
    memset(s.base, 1, bytes);
    memset(src, 2, bytes);
    bgi_converter cv;
    bgi_converter_init(&cv, &s, 640, 480, sc);
    int y0 = (480 - rows) / 2;
    bgi_rect area = { 0, y0, 639, y0 + rows - 1 };
    size_t off = (size_t)y0 * (size_t)sc * s.pitch, len = (size_t)rows * (size_t)sc * s.pitch;
    /* Many short rounds, the best of each kind: on a shared machine the
     * best round is the one nobody else interrupted, and alternating the two
     * kinds gives both the same chances. */
    long n = count(30.0 * 480 / rows / ((double)sc * sc / 4));
    double best_copy = 0, best_conv = 0;
    for (int rep = 0; rep < 15; rep++) {
        double t = now();
        for (long i = 0; i < n; i++) {
            memcpy(s.base + off, src + off, len);
            __asm__ volatile("" : : "r"(s.base) : "memory"); /* each copy is made */
        }
        double r = n / (now() - t);
        best_copy = r > best_copy ? r : best_copy;
        t = now();
        for (long i = 0; i < n; i++) {
            if (present_unmarked && canvas()->rgb_rows) /* 32 or 480 bytes: counted too */
                memset(canvas()->rgb_rows + y0, 0, (size_t)rows);
            bgi_convert(&cv, canvas(), lut, area);
        }
        r = n / (now() - t);
        best_conv = r > best_conv ? r : best_conv;
    }
    unsigned long long sum = 0;
    for (size_t k = 0; k < bytes; k += 4099)
        sum = sum * 31 + s.base[k];
    report(label, best_conv, sum, best_copy, "memcpy");
    bgi_converter_free(&cv);
    free(s.base);
    free(src_block);
}

/* Every present figure of one page: both formats, scales 1..3 (2 is what
 * 640x480 on a 1280x960 or larger panel gets), the whole page and a band. */
static void present_benches(const char *kind)
{
    static const struct { bgi_pixfmt fmt; const char *name; } fmts[] = {
        { BGI_PIX_XRGB8888, "present-xrgb" },
        { BGI_PIX_RGB565, "present-565" },
    };
    for (int f = 0; f < 2; f++)
        for (int sc = 1; sc <= 3; sc++)
            for (int band = 0; band < 2; band++) {
                char name[40];
                snprintf(name, sizeof name, "%s%s", fmts[f].name, kind);
                present_bench(fmts[f].fmt, name, sc, band ? 32 : 480);
            }
}

/* A display as the real backends are to the BGI layer: present converts the
 * damage into a 1280x960 XRGB8888 frame, at most once per 16 ms refresh. */
static bgi_converter sim_cv;
static long sim_presents;
static double sim_time, sim_total;
static int sim_present(bgi_display *d, const bgi_canvas *page, const uint32_t *lut, bgi_rect r, bool whole)
{
    (void)d;
    (void)whole;
    sim_presents++;
    double t = now();
    bgi_convert(&sim_cv, page, lut, r);
    sim_time += now() - t;
    return 0;
}
static const bgi_backend_ops sim_ops = { .name = "sim", .present = sim_present, .refresh_ms = 16 };

/* The cost of lazy presentation: a million putpixels with the simulated
 * display against the same loop on the memory backend. */
static void lazy_present_bench(void)
{
    struct bgi *g = bgi_current();
    bgi_surface s = { 0 };
    s.w = 1280;
    s.h = 960;
    s.fmt = BGI_PIX_XRGB8888;
    s.pitch = (size_t)s.w * 4;
    s.base = malloc(s.pitch * (size_t)s.h);
    memset(s.base, 0, s.pitch * (size_t)s.h); /* touched, as a mapped framebuffer is */
    bgi_converter_init(&sim_cv, &s, 640, 480, 2);
    long np = count(10000000);
    int *big = malloc(sizeof(int) * 2 * (size_t)np);
    lcg_seed(7);
    for (long i = 0; i < 2 * np; i++)
        big[i] = rnd(i % 2 ? 480 : 640);
    int *saved_pix = pix;
    pix = big;
    const bgi_backend_ops *saved = g->display.ops;
    bool saved_rt = g->realtime;
    double mem = 0, sim = 0;
    for (int rep = 0; rep < 5; rep++) {
        g->display.ops = saved;
        g->realtime = saved_rt;
        double t = now();
        w_putpixel(np);
        double r = np / (now() - t);
        mem = r > mem ? r : mem;
        g->display.ops = &sim_ops;
        g->realtime = true; /* the refresh interval in real milliseconds */
        t = now();
        w_putpixel(np);
        double dt = now() - t;
        sim_total += dt;
        r = np / dt;
        sim = r > sim ? r : sim;
    }
    g->display.ops = saved;
    g->realtime = saved_rt;
    report("putpixel+display", sim, page_checksum(), mem, "memory backend");
    printf("  (%ld putpixels; %ld presents of the damage in the 5 display runs took %.1f%% of their time)\n",
           np, sim_presents, 100.0 * sim_time / sim_total);
    pix = saved_pix;
    free(big);
    bgi_converter_free(&sim_cv);
    free(s.base);
}

/* A page with content (lines of every colour), not a blank one: byte
 * cells, as lab programs have; then with a true-colour bar, which makes it
 * a page of 32-bit cells holding mostly indices; then a page of true
 * colours only (a gradient, as WinBGIm programs draw), each row a line
 * across the page, which marks it all true colours (canvas.h). */
static void present_section(long nl)
{
    w_lines(count(20000) < nl ? count(20000) : nl);
    present_benches("");
    setfillstyle(SOLID_FILL, COLOR(200, 100, 50));
    bar(100, 100, 200, 200);
    present_benches("-tc");
    for (int y = 0; y < 480; y++) {
        setcolor(COLOR(y / 2, 255 - y / 2, (y * 7) & 255));
        line(0, y, 639, y);
    }
    present_benches("-rgb");
    /* The same page with its rows' marks (canvas.h) dropped before each
     * present, so the present tells the kinds of cell apart group by group,
     * as the first present of true-colour rows that were not cleared or
     * filled to the edges in a true colour. */
    present_unmarked = true;
    present_benches("-rgb-unmarked");
    present_unmarked = false;
}

int main(int argc, char **argv)
{
    scale = argc > 1 ? atof(argv[1]) : 1.0;
    if (scale <= 0)
        scale = 1.0;
    setenv("BGI_BACKEND", "memory", 1);
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk)
        return 1;
    canvas_bytes = (size_t)canvas()->w * (size_t)canvas()->h;
    printf("640x480 canvas of 1-byte cells (pages that use COLOR() get 4-byte cells); best of 3 runs each\n");

    double memset_rate = best_rate(w_memset, count(2000));
    report("memset", memset_rate, 0, 0, NULL);

    long nl = count(200000);
    line_xy = malloc(sizeof(int) * 4 * (size_t)nl);
    lcg_seed(1);
    for (long i = 0; i < 4 * nl; i++)
        line_xy[i] = rnd(i % 2 ? 480 : 640);
    if (argc > 2 && !strcmp(argv[2], "present")) { /* bench SCALE present [NAME] */
        present_only = argc > 3 ? argv[3] : NULL;
        present_section(nl);
        closegraph();
        free(line_xy);
        return 0;
    }
    double r = best_rate(w_lines, nl);
    unsigned long long sum = page_checksum();
    offs = malloc(sizeof(uint32_t) * 900 * (size_t)nl);
    line_offsets(nl);
    report("line", r, sum, best_rate(w_plain, nl), "plain store loop");

    long nc = count(20000);
    circ = malloc(sizeof(int) * 3 * (size_t)nc);
    lcg_seed(2);
    for (long i = 0; i < nc; i++) {
        circ[3 * i] = rnd(640);
        circ[3 * i + 1] = rnd(480);
        circ[3 * i + 2] = 1 + rnd(100);
    }
    r = best_rate(w_circles, nc);
    sum = page_checksum();
    free(offs);
    offs = malloc(sizeof(uint32_t) * 8 * 110 * (size_t)nc);
    circle_offsets(nc);
    report("circle", r, sum, best_rate(w_plain, nc), "plain store loop");
    free(offs);

    r = best_rate(w_bars, count(20000));
    report("bar", r, page_checksum(), 0, NULL);
    /* Each limit is measured right beside its workload: the machine's speed drifts. */
    memset_rate = best_rate(w_memset, count(2000));
    r = best_rate(w_fullbar, count(2000));
    report("bar-full", r, page_checksum(), memset_rate, "memset");
    r = best_rate(w_fillpoly, count(5000));
    report("fillpoly", r, page_checksum(), 0, NULL);

    cleardevice();
    setcolor(WHITE);
    rectangle(0, 0, 639, 479);
    circle(320, 240, 100);
    r = best_rate(w_flood, count(200));
    report("floodfill", r, page_checksum(), 0, NULL);

    r = best_rate(w_text, count(50000));
    report("outtextxy", r, page_checksum(), 0, NULL);

    long np = count(1000000);
    pix = malloc(sizeof(int) * 2 * (size_t)np);
    lcg_seed(6);
    for (long i = 0; i < np; i++) {
        pix[2 * i] = rnd(640);
        pix[2 * i + 1] = rnd(480);
    }
    cleardevice();
    r = best_rate(w_putpixel, np);
    report("putpixel", r, page_checksum(), 0, NULL);
    r = best_rate(w_getpixel, np);
    report("getpixel", r, sink, 0, NULL);
    lazy_present_bench();

    memset_rate = best_rate(w_memset, count(2000));
    r = best_rate(w_clear, count(200));
    report("cleardevice", r, page_checksum(), memset_rate, "memset");

    present_section(nl);
    closegraph();
    free(line_xy);
    free(circ);
    free(pix);
    return 0;
}
