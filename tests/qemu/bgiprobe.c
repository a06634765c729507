/*
 * bgiprobe.c - the guest side of the qemu tests (linked statically), also
 * run on the host to render what the screen must show.
 *
 *   bgiprobe expect STEP OUT.ppm   the logical page after STEP, as PPM (no display)
 *   bgiprobe show                  opens the display, presents each step, and
 *                                  before each screendump prints
 *                                  "@@SHOT <step> <backend> <format> <w>x<h> <scale> <ox> <oy>"
 *                                  then waits for a line on fd 3 (the host's ack)
 *   bgiprobe hold close|wait|segv|abort
 *                                  opens, presents the first step, prints "@@HELD <pid>";
 *                                  then closes / waits for signals (redrawing on VT
 *                                  return) / crashes
 *   bgiprobe which                 opens (BGI_BACKEND or auto), prints "@@BACKEND <name>"
 *   bgiprobe state [TTY]           prints "kd=<KDGETMODE> kb=<KDGKBMODE> vt=<VT mode> fg=<active VT>"
 *   bgiprobe kboff [TTY]           sets K_OFF (a crashed predecessor)
 *   bgiprobe kbmode N              sets tty1's keyboard mode to N (K_XLATE 1, K_UNICODE 3)
 *   bgiprobe crtcwatch FILE [CARD] keeps CARD (/dev/dri/card0) open, writes the scanned-out fb id to FILE
 *   bgiprobe planes CARD           prints "@@PLANES <fourcc>..." (sorted, each once): the
 *                                  formats CARD's primary planes take
 *   bgiprobe conio | conio-memory | vcsa TAG [N]
 *                                  conio.h on the console and its cells (conioscene.c)
 * Options before the command: --uid N --gid N (drop privileges first).
 */
#include <errno.h>
#include <fcntl.h>
#include <linux/kd.h>
#include <linux/vt.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "config.h"
#include "conioscene.h"
#include "graphics.h"
#include "guest_user.h"
#include "display/cursor.h"
#include "display/display.h"
#include "input/input.h"

#define W 640
#define H 480

static const char *const steps[] = { "fill", "pageB", "damage1", "damage2", "band", "again", NULL };

static uint32_t lut[256];

static void make_lut(void)
{
    /* The EGA colours, then a ramp, as a BGI palette would give. */
    static const uint32_t ega[16] = { 0x000000, 0x0000aa, 0x00aa00, 0x00aaaa, 0xaa0000, 0xaa00aa,
                                      0xaa5500, 0xaaaaaa, 0x555555, 0x5555ff, 0x55ff55, 0x55ffff,
                                      0xff5555, 0xff55ff, 0xffff55, 0xffffff };
    for (int i = 0; i < 256; i++)
        lut[i] = i < 16 ? ega[i] : (uint32_t)((i * 0x010305u) & 0xffffff);
}

static void put(bgi_canvas *c, int x, int y, bgi_cell v) { bgi_canvas_store(c, x, y, v); }

static void rect(bgi_canvas *c, int x0, int y0, int x1, int y1, bgi_cell v)
{
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++)
            put(c, x, y, v);
    bgi_canvas_damage(c, x0, y0, x1, y1);
}

/* Page A: palette stripes, a true-colour gradient, one-pixel detail. */
static void draw_fill(bgi_canvas *c)
{
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            bgi_cell v;
            if (y < 160)
                v = (bgi_cell)((x / 40) % 16);
            else if (y < 320)
                v = (bgi_cell)COLOR(x * 255 / (W - 1), (y - 160) * 255 / 159, 255 - x * 255 / (W - 1));
            else if (x < 320)
                v = ((x + y) & 1) ? 15 : 1;
            else
                v = (bgi_cell)(16 + ((x * 3 + y * 5) % 240));
            put(c, x, y, v);
        }
    for (int i = 0; i < 480; i++) /* a diagonal and the frame: edges must be exact */
        put(c, i * (W - 1) / (H - 1), i, 14);
    for (int x = 0; x < W; x++)
        put(c, x, 0, 15), put(c, x, H - 1, 15);
    for (int y = 0; y < H; y++)
        put(c, 0, y, 12), put(c, W - 1, y, 12);
    bgi_canvas_damage_all(c);
}

/* Page B: bands and a frame, different everywhere from page A. */
static void draw_pageb(bgi_canvas *c)
{
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            put(c, x, y, (bgi_cell)(((y / 30) + 3) % 16));
    rect(c, 10, 10, 629, 12, 15);
    bgi_canvas_damage_all(c);
}

/* Applies step i to the pages; returns the page to present and sets *r, *whole. */
static bgi_canvas *apply(bgi_canvas pages[2], int i, bgi_rect *r, bool *whole)
{
    bgi_canvas *c = &pages[i == 0 ? 0 : 1];
    c->dirty = bgi_rect_empty();
    switch (i) {
    case 0: draw_fill(c); break;
    case 1: draw_pageb(c); break;
    case 2: rect(c, 100, 100, 199, 149, 14); break;
    case 3: rect(c, 300, 200, 420, 260, (bgi_cell)COLOR(0x12, 0x34, 0x56)); break;
    /* Rows of true colours only, damaged whole: the present learns them
     * (canvas.h's marks), and the next one converts them without telling
     * kinds of cell apart, beside rows converted with the test. */
    case 4: rect(c, 0, 300, W - 1, 339, (bgi_cell)COLOR(0x20, 0x90, 0x40)); break;
    case 5: bgi_canvas_repaint_all(c); break;
    }
    *r = c->dirty;
    *whole = i <= 1;
    return c;
}

static int step_index(const char *name)
{
    for (int i = 0; steps[i]; i++)
        if (strcmp(steps[i], name) == 0)
            return i;
    return -1;
}

static int write_ppm(const bgi_canvas *c, const char *path)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    fprintf(f, "P6\n%d %d\n255\n", c->w, c->h);
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            bgi_cell v = bgi_canvas_get(c, x, y);
            uint32_t rgb = (v & BAREBGI_RGB_FLAG) ? (v & 0xffffff) : lut[v & 0xff];
            fputc((int)(rgb >> 16) & 0xff, f);
            fputc((int)(rgb >> 8) & 0xff, f);
            fputc((int)rgb & 0xff, f);
        }
    return fclose(f);
}

static void wait_ack(void)
{
    char buf[64];
    size_t n = 0;
    while (n < sizeof buf) {
        ssize_t k = read(3, buf + n, 1);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0 || buf[n] == '\n')
            break;
        n++;
    }
}

static void say(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static void say(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    fflush(stdout);
}

static void shot(const bgi_display *d, const char *name)
{
    const char *tag = getenv("BGIPROBE_TAG");
    say("@@SHOT %s%s%s %s %s %dx%d %d %d %d\n", tag ? tag : "", tag ? "-" : "", name, d->ops->name, d->format ? d->format : "-",
        d->dev_w, d->dev_h, d->scale, d->ox, d->oy);
    wait_ack();
}

static int present(bgi_display *d, bgi_canvas *c, bgi_rect r, bool whole)
{
    if (!d->ops->present)
        return 0;
    return d->ops->present(d, c, lut, r, whole);
}

static int open_display(bgi_display *d)
{
    int rc = bgi_display_open(d, NULL, W, H);
    if (rc)
        say("@@FAIL open %s\n", strerror(-rc));
    return rc;
}

static int cmd_show(void)
{
    bgi_display d;
    bgi_canvas pages[2];
    bgi_canvas_init(&pages[0], W, H);
    bgi_canvas_init(&pages[1], W, H);
    if (open_display(&d))
        return 1;
    for (int i = 0; steps[i]; i++) {
        bgi_rect r;
        bool whole;
        bgi_canvas *c = apply(pages, i, &r, &whole);
        /* the marks are learnt by the rows of 32- and 16-bit formats */
        bool learns = d.format && (strstr(d.format, "8888") || strstr(d.format, "565"));
        if (strcmp(steps[i], "again") == 0 && learns && !bgi_canvas_row_rgb(c, 320))
            say("@@FAIL again: the band's rows were presented whole and are not marked\n");
        int rc = present(&d, c, r, whole);
        if (rc)
            say("@@FAIL present %s: %s\n", steps[i], strerror(-rc));
        shot(&d, steps[i]);
    }
    bgi_display_close(&d);
    return 0;
}

static volatile sig_atomic_t got_signal;
static void on_usr(int sig) { got_signal = sig; }

static int cmd_hold(const char *how)
{
    bgi_display d;
    bgi_canvas pages[2];
    bgi_canvas_init(&pages[0], W, H);
    bgi_canvas_init(&pages[1], W, H);
    /* As a program started in the foreground: a shell's background job has
     * SIGINT ignored, and the library leaves ignored signals alone. */
    signal(SIGINT, SIG_DFL);
    alarm(60); /* never hang a test run */
    if (open_display(&d))
        return 1;
    bgi_rect r;
    bool whole;
    bgi_canvas *c = apply(pages, 0, &r, &whole);
    present(&d, c, r, whole);
    say("@@HELD %d %s\n", (int)getpid(), d.ops->name);
    /* SIGCONT: the test says "go on" (close), or "look again" (wait). */
    struct sigaction sa = { .sa_handler = on_usr };
    sigaction(SIGCONT, &sa, NULL);
    if (strcmp(how, "wait") != 0)
        while (got_signal != SIGCONT)
            pause();
    if (strcmp(how, "segv") == 0) {
        volatile int *p = NULL;
        *p = 1;
    } else if (strcmp(how, "abort") == 0) {
        abort();
    } else if (strcmp(how, "wait") == 0) {
        for (;;) {
            if (d.redraw && !d.suspended) {
                d.redraw = false;
                bgi_rect all = { 0, 0, W - 1, H - 1 };
                present(&d, c, all, true);
                say("@@REDRAWN\n");
            }
            pause();
        }
    }
    bgi_display_close(&d);
    return 0;
}

static int open_tty(const char *path)
{
    int fd = open(path ? path : "/dev/tty1", O_RDWR | O_NOCTTY);
    if (fd < 0)
        say("@@FAIL open %s: %s\n", path ? path : "/dev/tty1", strerror(errno));
    return fd;
}

static int cmd_state(const char *tty)
{
    int fd = open_tty(tty);
    if (fd < 0)
        return 1;
    int kd = -1, kb = -1;
    struct vt_mode vm = { 0 };
    struct vt_stat vs = { 0 };
    ioctl(fd, KDGETMODE, &kd);
    ioctl(fd, KDGKBMODE, &kb);
    ioctl(fd, VT_GETMODE, &vm);
    ioctl(fd, VT_GETSTATE, &vs);
    say("kd=%d kb=%d vt=%d fg=%d\n", kd, kb, vm.mode, vs.v_active);
    return 0;
}

static int cmd_kboff(const char *tty)
{
    int fd = open_tty(tty);
    if (fd < 0)
        return 1;
    return ioctl(fd, KDSKBMODE, K_OFF) == 0 ? 0 : 1;
}

#if BAREBGI_HAVE_DRM
#include <xf86drm.h>
#include <xf86drmMode.h>
/* Holds the card open (without being master) so that the kernel does not
 * restore fbcon by itself when a test program closes it: what the screen
 * shows afterwards is then what the program restored. Writes the CRTC's
 * framebuffer id to FILE every 50 ms. */
static int cmd_crtcwatch(const char *file, const char *card)
{
    int fd = open(card ? card : "/dev/dri/card0", O_RDWR | O_CLOEXEC);
    if (fd < 0)
        return 1;
    drmDropMaster(fd);
    for (;;) {
        unsigned fb = 0;
        drmModeRes *res = drmModeGetResources(fd);
        for (int i = 0; res && i < res->count_crtcs; i++) {
            drmModeCrtc *c = drmModeGetCrtc(fd, res->crtcs[i]);
            if (c && c->buffer_id && !fb)
                fb = c->buffer_id;
            drmModeFreeCrtc(c);
        }
        drmModeFreeResources(res);
        char tmp[256];
        snprintf(tmp, sizeof tmp, "%s.tmp", file);
        FILE *f = fopen(tmp, "w");
        if (f) {
            fprintf(f, "%u\n", fb);
            fclose(f);
            rename(tmp, file);
        }
        usleep(50000);
    }
}

static int fourcc_cmp(const void *a, const void *b)
{
    return strcmp((const char *)a, (const char *)b);
}

static int cmd_planes(const char *card)
{
    int fd = open(card, O_RDWR | O_CLOEXEC);
    if (fd < 0 || drmSetClientCap(fd, DRM_CLIENT_CAP_UNIVERSAL_PLANES, 1) != 0)
        return 1;
    drmModePlaneRes *pr = drmModeGetPlaneResources(fd);
    char names[64][5];
    int n = 0;
    for (uint32_t i = 0; pr && i < pr->count_planes; i++) {
        drmModePlane *p = drmModeGetPlane(fd, pr->planes[i]);
        drmModeObjectProperties *props =
            p ? drmModeObjectGetProperties(fd, p->plane_id, DRM_MODE_OBJECT_PLANE) : NULL;
        bool primary = false;
        for (uint32_t k = 0; props && k < props->count_props; k++) {
            drmModePropertyRes *pp = drmModeGetProperty(fd, props->props[k]);
            primary |= pp && strcmp(pp->name, "type") == 0 && props->prop_values[k] == DRM_PLANE_TYPE_PRIMARY;
            drmModeFreeProperty(pp);
        }
        drmModeFreeObjectProperties(props);
        for (uint32_t f = 0; primary && f < p->count_formats && n < 64; f++) {
            bool seen = false;
            for (int j = 0; j < n; j++)
                seen |= memcmp(names[j], &p->formats[f], 4) == 0;
            if (!seen) {
                memcpy(names[n], &p->formats[f], 4);
                names[n++][4] = '\0';
            }
        }
        drmModeFreePlane(p);
    }
    drmModeFreePlaneResources(pr);
    close(fd);
    qsort(names, (size_t)n, sizeof names[0], fourcc_cmp);
    printf("@@PLANES");
    for (int j = 0; j < n; j++)
        printf(" %s", names[j]);
    printf("\n");
    return n ? 0 : 1;
}
#endif

int main(int argc, char **argv)
{
    int a = 1;
    make_lut();
    if (guest_user_options(argc, argv, &a) < 0)
        return 2;
    if (a >= argc) {
        fprintf(stderr, "usage: bgiprobe [--uid N] [--gid N] expect|show|hold|which|state|kboff ...\n");
        return 2;
    }
    const char *cmd = argv[a];
    const char *arg = a + 1 < argc ? argv[a + 1] : NULL;
    if (strcmp(cmd, "expect") == 0 && a + 2 < argc) {
        int k = step_index(argv[a + 1]);
        if (k < 0)
            return 2;
        bgi_canvas pages[2];
        bgi_canvas_init(&pages[0], W, H);
        bgi_canvas_init(&pages[1], W, H);
        bgi_canvas *c = NULL;
        for (int i = 0; i <= k; i++) {
            bgi_rect r;
            bool whole;
            c = apply(pages, i, &r, &whole);
        }
        return write_ppm(c, argv[a + 2]) == 0 ? 0 : 1;
    }
    if (strcmp(cmd, "show") == 0)
        return cmd_show();
    if (strcmp(cmd, "hold") == 0)
        return cmd_hold(arg ? arg : "close");
    if (strcmp(cmd, "which") == 0) {
        bgi_display d;
        if (open_display(&d))
            return 1;
        say("@@BACKEND %s\n", d.ops->name);
        bgi_display_close(&d);
        return 0;
    }
#if BAREBGI_HAVE_DRM
    if (strcmp(cmd, "crtcwatch") == 0 && arg)
        return cmd_crtcwatch(arg, a + 2 < argc ? argv[a + 2] : NULL);
    if (strcmp(cmd, "planes") == 0 && arg)
        return cmd_planes(arg);
#endif
    if (strcmp(cmd, "cursorshape") == 0) { /* for the host's expected screens */
        for (int i = 0; i < BGI_CURSOR_H; i++)
            printf("%s|\n", bgi_cursor_shape[i]);
        return 0;
    }
    if (strcmp(cmd, "conio") == 0)
        return conio_run();
    if (strcmp(cmd, "conio-memory") == 0)
        return conio_memory();
    if (strcmp(cmd, "vcsa") == 0 && arg)
        return conio_vcsa(arg, a + 2 < argc ? argv[a + 2] : NULL);
    if (strcmp(cmd, "state") == 0)
        return cmd_state(arg);
    if (strcmp(cmd, "kboff") == 0)
        return cmd_kboff(arg);
    if (strcmp(cmd, "kbmode") == 0 && arg) {
        int fd = open_tty(NULL);
        return fd >= 0 && ioctl(fd, KDSKBMODE, atoi(arg)) == 0 ? 0 : 1;
    }
    fprintf(stderr, "bgiprobe: unknown command %s\n", cmd);
    return 2;
}
