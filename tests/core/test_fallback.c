/* test_fallback.c - when auto mode finds no display and falls back to the
 * memory backend, the user is told where the drawing went (and how to keep
 * it); a program that asked for memory, or named a snapshot, is not. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "../logcapture.h"

/* initgraph/closegraph once in the environment given; the log they wrote. */
static const char *run(const char *backend, const char *snapshot)
{
    reset_log();
    if (backend)
        setenv("BGI_BACKEND", backend, 1);
    else
        unsetenv("BGI_BACKEND");
    if (snapshot)
        setenv("BGI_SNAPSHOT", snapshot, 1);
    else
        unsetenv("BGI_SNAPSHOT");
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(getmaxx(), 639);
    closegraph();
    return logbuf;
}

int main(void)
{
    bgi_set_log_handler(capture);
    /* No real display anywhere, even on a developer's machine. */
    setenv("BGI_DRM_DEVICE", "/nonexistent/dri/card0", 1);
    setenv("BGI_FBDEV", "/nonexistent/fb0", 1);
    setenv("TERM", "dumb", 1);
    const char *said = "no display: drawing into memory only; BGI_SNAPSHOT=FILE.png";

    const char *log = run(NULL, NULL);
    CHECK(strstr(log, said) != NULL);
    CHECK(strstr(log, "fbdev: /nonexistent/fb0") != NULL); /* the reasons come first */
    CHECK(strstr(log, "fbdev: /nonexistent/fb0") < strstr(log, said));

    log = run("auto", NULL);
    CHECK(strstr(log, said) != NULL);

    char snap[] = "/tmp/barebgi-fallback-XXXXXX.png";
    int fd = mkstemps(snap, 4);
    CHECK(fd >= 0);
    log = run(NULL, snap);
    CHECK(strstr(log, said) == NULL);
    remove(snap);

    log = run("memory", NULL);
    CHECK(strstr(log, said) == NULL);
    CHECK(log[0] == 0);
    if (check_failures)
        fprintf(stderr, "log was:\n%s", logbuf);
    return check_failures ? 1 : 0;
}
