/*
 * test-open.c - choosing a backend: by name, by BGI_BACKEND, unknown names,
 * and `auto` falling back past missing devices with one line each.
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
    return check_result("test-open");
}
