/*
 * test_fifo.c - a font path that is not a regular file (a FIFO nobody
 * writes to, a directory, a device) never blocks: settextstyle gives
 * grFontNotFound at once and the message says what the file is. Before,
 * opening the FIFO blocked for ever (meson's timeout fails the test then).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "barebgi.h"
#include "graphics.h"

static char said[4096];
static int failures;

static void capture(enum bgi_log_priority pr, const char *fmt, va_list ap)
{
    (void)pr;
    size_t n = strlen(said);
    vsnprintf(said + n, sizeof said - n, fmt, ap);
    n = strlen(said);
    if (n + 1 < sizeof said)
        strcat(said, "\n");
}

static void expect(const char *path, const char *kind)
{
    said[0] = 0;
    int id = installuserfont(path);
    if (id < 11) {
        fprintf(stderr, "installuserfont(%s) = %d\n", path, id);
        failures++;
        return;
    }
    settextstyle(id, HORIZ_DIR, 4);
    int r = graphresult();
    char want[600];
    snprintf(want, sizeof want, "stroked font %s: is %s, not a font file", path, kind);
    if (r != grFontNotFound || !strstr(said, want)) {
        fprintf(stderr, "%s: graphresult %d (want %d), said \"%s\", want \"%s\"\n", path, r, grFontNotFound,
                said, want);
        failures++;
    }
}

int main(void)
{
    char dir[] = "/tmp/barebgi-fifo-XXXXXX";
    if (!mkdtemp(dir))
        return 1;
    char fifo[64], sub[64];
    snprintf(fifo, sizeof fifo, "%s/font.jhf", dir);
    snprintf(sub, sizeof sub, "%s/dir.chr", dir);
    if (mkfifo(fifo, 0600) < 0 || mkdir(sub, 0700) < 0)
        return 1;
    bgi_set_log_handler(capture);
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    expect(fifo, "a FIFO (named pipe)");
    expect(sub, "a directory");
    expect("/dev/null", "a character device");
    closegraph();
    unlink(fifo);
    rmdir(sub);
    rmdir(dir);
    if (failures)
        fprintf(stderr, "%d failures\n", failures);
    return failures != 0;
}
