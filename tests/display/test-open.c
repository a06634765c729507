/*
 * test-open.c - choosing a backend: by name, by BGI_BACKEND, unknown names,
 * `auto` falling back past missing devices with one line each, and (with
 * stand-in backends) a setting the user gave that a backend refused said
 * as a notice naming what drew instead.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "barebgi.h"
#include "config.h"
#include "display/display.h"
#include "check.h"
#include "../logcapture.h"

/* ---- stand-ins for auto's choice: a "drm" that refuses a setting or
 * fails plainly, an "fbdev" that opens ---- */

static int refuse_open(bgi_display *d, int w, int h, char *why, size_t whylen)
{
    (void)w, (void)h;
    snprintf(why, whylen, "/dev/dri/card0: BGI_MODE=1234x567: the display has no such mode "
             "(it has: 1280x960 640x480)");
    d->refused_setting = true;
    return -EINVAL;
}

static int missing_open(bgi_display *d, int w, int h, char *why, size_t whylen)
{
    (void)d, (void)w, (void)h;
    snprintf(why, whylen, "/dev/dri/card*: no DRM device");
    return -ENOENT;
}

static int busy_open(bgi_display *d, int w, int h, char *why, size_t whylen)
{
    (void)d, (void)w, (void)h;
    snprintf(why, whylen, "/dev/fb0: another graphics program is running on this console");
    return -EBUSY;
}

static int fb_open(bgi_display *d, int w, int h, char *why, size_t whylen)
{
    (void)w, (void)h, (void)why, (void)whylen;
    d->dev_w = 1024;
    d->dev_h = 768;
    d->format = "RGB565";
    return 0;
}

static void no_close(bgi_display *d) { (void)d; }

static const bgi_backend_ops refusing = { .name = "drm", .open = refuse_open, .close = no_close };
static const bgi_backend_ops missing = { .name = "drm", .open = missing_open, .close = no_close };
static const bgi_backend_ops busy = { .name = "fbdev", .open = busy_open, .close = no_close };
static const bgi_backend_ops opening = { .name = "fbdev", .open = fb_open, .close = no_close };

/* every line with its priority, debug ones too */
static char plog[4096];

static void capture_prio(enum bgi_log_priority prio, const char *fmt, va_list ap)
{
    size_t n = strlen(plog);
    const char *tag = prio <= BGI_LOG_ERROR ? "E " : prio <= BGI_LOG_INFO ? "I " : "D ";
    snprintf(plog + n, sizeof plog - n, "%s", tag);
    n = strlen(plog);
    vsnprintf(plog + n, sizeof plog - n, fmt, ap);
    n = strlen(plog);
    if (n + 1 < sizeof plog)
        strcpy(plog + n, "\n");
}

static void check_refused_notice(void)
{
    bgi_display d;
    bgi_set_log_handler(capture_prio);
    static const char refused_line[] =
        "drm: /dev/dri/card0: BGI_MODE=1234x567: the display has no such mode (it has: 1280x960 "
        "640x480); drawing with fbdev instead (1024x768, RGB565)";

    /* refused, then fbdev opens: one notice at info level, no debug line */
    plog[0] = 0;
    const bgi_backend_ops *const l1[] = { &refusing, &opening, &bgi_backend_memory, NULL };
    CHECK(bgi_display_open_auto(&d, l1, 640, 480) == 0 && d.ops == &opening, "fbdev after a refusal");
    char want[512];
    snprintf(want, sizeof want, "I %s\n", refused_line);
    CHECK(strcmp(plog, want) == 0, "the notice, alone: %s", plog);
    CHECK(!d.refused_setting, "the open backend carries no refusal");

    /* a plain failure stays a debug line */
    plog[0] = 0;
    const bgi_backend_ops *const l2[] = { &missing, &opening, &bgi_backend_memory, NULL };
    CHECK(bgi_display_open_auto(&d, l2, 640, 480) == 0 && d.ops == &opening, "fbdev after no drm");
    CHECK(strcmp(plog, "D drm: /dev/dri/card*: no DRM device (trying the next backend)\n") == 0,
          "only debug: %s", plog);

    /* nothing else opens: the refusal is an error with the others, before memory */
    plog[0] = 0;
    const bgi_backend_ops *const l3[] = { &refusing, &bgi_backend_memory, NULL };
    CHECK(bgi_display_open_auto(&d, l3, 640, 480) == 0 && d.ops == &bgi_backend_memory, "memory");
    CHECK(strncmp(plog, "E drm: /dev/dri/card0: BGI_MODE=1234x567: the display has no such mode", 70) == 0 &&
              !strstr(plog, "instead") && !strstr(plog, "I "),
          "an error, no notice: %s", plog);
    bgi_display_close(&d);

    /* a busy fbdev after the refusal: both said, as errors */
    plog[0] = 0;
    const bgi_backend_ops *const l4[] = { &refusing, &busy, &bgi_backend_memory, NULL };
    CHECK(bgi_display_open_auto(&d, l4, 640, 480) == -EBUSY, "busy ends auto");
    CHECK(strstr(plog, "E drm: /dev/dri/card0: BGI_MODE=1234x567") &&
              strstr(plog, "E fbdev: /dev/fb0: another graphics program"),
          "both errors: %s", plog);
    bgi_set_log_handler(capture);
}

/* BGI_MODE or BGI_DRM_FORMAT set while another backend draws: said unless
 * DRM refused it (which says so already) */
static void check_unused_notice(void)
{
    bgi_display d;
    bgi_set_log_handler(capture_prio);
    setenv("BGI_MODE", "800x600", 1);

    plog[0] = 0;
    const bgi_backend_ops *const l2[] = { &missing, &opening, &bgi_backend_memory, NULL };
    CHECK(bgi_display_open_auto(&d, l2, 640, 480) == 0 && d.ops == &opening, "fbdev after no drm");
    CHECK(strcmp(plog, "D drm: /dev/dri/card*: no DRM device (trying the next backend)\n"
                       "I BGI_MODE=800x600 is not used: it is for the DRM backend, which did not open "
                       "(/dev/dri/card*: no DRM device); fbdev draws\n") == 0,
          "BGI_MODE not used, said: %s", plog);

    plog[0] = 0;
    const bgi_backend_ops *const l1[] = { &refusing, &opening, &bgi_backend_memory, NULL };
    CHECK(bgi_display_open_auto(&d, l1, 640, 480) == 0 && d.ops == &opening, "fbdev after a refusal");
    CHECK(!strstr(plog, "is not used") && strstr(plog, "drawing with fbdev instead"),
          "a refused BGI_MODE is said once, as refused: %s", plog);
    unsetenv("BGI_MODE");

    setenv("BGI_DRM_FORMAT", "RGB565", 1);
    plog[0] = 0;
    CHECK(bgi_display_open(&d, "memory", 640, 480) == 0, "memory by name");
    CHECK(strcmp(plog, "I BGI_DRM_FORMAT=RGB565 is not used: it is for the DRM backend, and "
                       "BGI_BACKEND chose memory\n") == 0, "BGI_DRM_FORMAT not used, said: %s", plog);
    bgi_display_close(&d);
    unsetenv("BGI_DRM_FORMAT");
    plog[0] = 0;
    CHECK(bgi_display_open(&d, "memory", 640, 480) == 0 && plog[0] == 0, "neither set: silent: %s", plog);
    bgi_display_close(&d);
    bgi_set_log_handler(capture);
}

int main(void)
{
    bgi_display d;
    bgi_set_log_handler(capture);
    /* Point the real backends at devices that do not exist. */
    setenv("BGI_DRM_DEVICE", "/nonexistent/dri/card0", 1);
    setenv("BGI_FBDEV", "/nonexistent/fb0", 1);

    reset_log();
    CHECK(bgi_display_open(&d, "memory", 640, 480) == 0, "memory by name");
    CHECK(d.ops == &bgi_backend_memory && d.w == 640 && d.h == 480 && !d.suspended,
          "memory state");
    CHECK(d.ops->present == NULL && d.ops->refresh_ms == 0, "memory presents nothing");
    CHECK(loglines == 0, "memory logs nothing: %s", logbuf);
    bgi_display_close(&d);
    bgi_display_close(&d); /* twice is harmless */

    setenv("BGI_BACKEND", "memory", 1);
    CHECK(bgi_display_open(&d, NULL, 320, 200) == 0 && d.ops == &bgi_backend_memory, "env");
    bgi_display_close(&d);

    reset_log();
    setenv("BGI_BACKEND", "vga", 1);
    CHECK(bgi_display_open(&d, NULL, 320, 200) == -EINVAL, "unknown name refused");
    CHECK(loglines == 1 && strstr(logbuf, "BGI_BACKEND=vga"), "one line: %s", logbuf);

    reset_log();
    setenv("BGI_BACKEND", "auto", 1);
    setenv("TERM", "dumb", 1); /* run from a terminal, the term backend would draw in it */
    CHECK(bgi_display_open(&d, NULL, 640, 480) == 0 && d.ops == &bgi_backend_memory,
          "auto falls back to memory");
    int real = 0;
    for (int i = 0; bgi_backends[i]; i++)
        real += bgi_backends[i] != &bgi_backend_memory;
    CHECK(loglines == real, "one line per failed backend (%d): %s", real, logbuf);
#if BAREBGI_HAVE_DRM
    CHECK(strstr(logbuf, "drm: /nonexistent/dri/card0: No such file or directory"),
          "drm reason: %s", logbuf);
#endif
    if (real > (BAREBGI_HAVE_DRM ? 1 : 0))
        CHECK(strstr(logbuf, "fbdev: /nonexistent/fb0: No such file or directory"),
              "fbdev reason: %s", logbuf);
#if BAREBGI_HAVE_TERM
    CHECK(strstr(logbuf, "term: standard output is not a terminal") ||
              strstr(logbuf, "term: TERM=dumb: this terminal cannot place"),
          "term reason: %s", logbuf);
#endif
    bgi_display_close(&d);

    /* Forced real backends fail with their reason and no fallback. */
    reset_log();
    CHECK(bgi_display_open(&d, "fbdev", 640, 480) < 0 && d.ops == NULL, "fbdev forced fails");
    CHECK(loglines == 1, "one line: %s", logbuf);

    /* Devices that are not what they claim: clean errors, never a crash. */
    reset_log();
    setenv("BGI_FBDEV", "/dev/null", 1);
    CHECK(bgi_display_open(&d, "fbdev", 640, 480) < 0, "/dev/null is no framebuffer");
    CHECK(strstr(logbuf, "fbdev: /dev/null: not a framebuffer device"), "%s", logbuf);
#if BAREBGI_HAVE_DRM
    reset_log();
    setenv("BGI_DRM_DEVICE", "/dev/null", 1);
    CHECK(bgi_display_open(&d, "drm", 640, 480) < 0, "/dev/null is no DRM card");
    CHECK(strstr(logbuf, "drm: /dev/null: no dumb buffers"), "%s", logbuf);
#endif

    /* The order auto tries: drm (when built), fbdev, term (when built), memory, then NULL. */
    int i = 0;
#if BAREBGI_HAVE_DRM
    CHECK(strcmp(bgi_backends[i++]->name, "drm") == 0, "drm first");
#endif
    CHECK(bgi_backends[i] && strcmp(bgi_backends[i++]->name, "fbdev") == 0, "then fbdev");
#if BAREBGI_HAVE_TERM
    CHECK(bgi_backends[i] && strcmp(bgi_backends[i++]->name, "term") == 0, "then term");
#endif
    CHECK(bgi_backends[i] == &bgi_backend_memory && bgi_backends[i + 1] == NULL, "memory last");
    check_refused_notice();
    check_unused_notice();
    return check_result("test-open");
}
