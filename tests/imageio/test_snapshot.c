/*
 * test_snapshot.c - BGI_SNAPSHOT / bgi_snapshot write through the image
 * room's writers (src/imageio), one writer for snapshots and
 * writeimagefile:
 *  - the PPM is exactly P6 + the visible page as the screen shows it
 *    (palette colours and COLOR() cells), byte for byte;
 *  - the PNG decodes to the same pixels, has no chunk but IHDR, IDAT and
 *    IEND (the bytes snapshots have always had), and is byte for byte
 *    what writeimagefile writes of the same screen;
 *  - the visible page, not the active one, is written;
 *  - failures: before initgraph -ENODEV, no name or another extension
 *    -EINVAL, a directory -EISDIR, a missing directory -ENOENT, a full
 *    device -ENOSPC (the reason, not just "I/O error").
 * Runs in its build directory (files s-*).
 */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "barebgi.h"
#include "check.h" /* tests/lab-extras: CHECK(cond, fmt, ...), done() */
#include "graphics.h"

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    rewind(f);
    unsigned char *b = malloc(len > 0 ? (size_t)len : 1);
    *n = b ? fread(b, 1, (size_t)len, f) : 0;
    fclose(f);
    return b;
}

int main(void)
{
    CHECK(bgi_snapshot("s-early.png") == -ENODEV, "a snapshot before initgraph");
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    CHECK(graphresult() == grOk, "initgraph");
    setcolor(YELLOW);
    circle(320, 240, 100);
    setfillstyle(HATCH_FILL, RED);
    bar(10, 10, 200, 100);
    setcolor(COLOR(10, 200, 30)); /* a 32-bit page from here on */
    line(0, 479, 639, 0);
    outtextxy(300, 400, "snapshot");
    setpalette(1, 0x3f); /* palette index 1 (BLUE) shown as white */
    setcolor(BLUE);
    rectangle(400, 20, 600, 120);
    /* something on page 1 that must not be in the snapshot of page 0 */
    setactivepage(1);
    setfillstyle(SOLID_FILL, GREEN);
    bar(0, 0, 639, 479);
    setactivepage(0);

    static unsigned px[640 * 480];
    int w = 0, h = 0;
    CHECK(bgi_visual_rgb(px, &w, &h) == 0 && w == 640 && h == 480, "bgi_visual_rgb");

    /* PPM: header + the visible page, exactly */
    CHECK(bgi_snapshot("s-shot.ppm") == 0, "PPM snapshot");
    size_t n = 0;
    unsigned char *ppm = slurp("s-shot.ppm", &n);
    static const char head[] = "P6\n640 480\n255\n";
    size_t hl = sizeof head - 1;
    CHECK(ppm && n == hl + 640 * 480 * 3 && memcmp(ppm, head, hl) == 0, "PPM header or size (%zu bytes)", n);
    int wrong = 0;
    for (int i = 0; ppm && n == hl + 640 * 480 * 3 && i < 640 * 480; i++) {
        const unsigned char *p = ppm + hl + 3 * (size_t)i;
        if (p[0] != (px[i] >> 16 & 0xff) || p[1] != (px[i] >> 8 & 0xff) || p[2] != (px[i] & 0xff))
            wrong++;
    }
    CHECK(wrong == 0, "%d PPM pixels differ from the screen", wrong);
    /* spot checks of the scene itself: the recoloured BLUE, the true-colour line, page 0 not page 1 */
    CHECK((px[20 * 640 + 400] & 0xffffff) == 0xffffff, "setpalette(1, white): 0x%06x", px[20 * 640 + 400]);
    CHECK((px[479 * 640] & 0xffffff) == 0x0ac81e, "COLOR(10,200,30) at (0,479): 0x%06x", px[479 * 640]);
    CHECK((px[300 * 640 + 5] & 0xffffff) == 0, "page 1's green in the snapshot: 0x%06x", px[300 * 640 + 5]);

    /* PNG: the same pixels, IHDR IDAT... IEND only, the bytes of writeimagefile's PNG */
    CHECK(bgi_snapshot("s-shot.png") == 0, "PNG snapshot");
    struct bgi_rgb_image im = { 0, 0, NULL };
    char err[256] = "";
    CHECK(bgi_image_load("s-shot.png", &im, err, sizeof err) == 0 && im.w == 640 && im.h == 480, "%s", err);
    CHECK(im.rgb && ppm && memcmp(im.rgb, ppm + hl, 640 * 480 * 3) == 0, "the PNG's pixels are not the PPM's");
    bgi_image_free(&im);
    size_t pn = 0;
    unsigned char *png = slurp("s-shot.png", &pn);
    CHECK(png && pn > 45 && memcmp(png + 12, "IHDR", 4) == 0 && memcmp(png + 37, "IDAT", 4) == 0,
          "the chunk after IHDR is not IDAT (a colour-space chunk the snapshot never had?)");
    writeimagefile("s-write.png", 0, 0, INT_MAX, INT_MAX, 0, NULL);
    size_t wn = 0;
    unsigned char *wpng = slurp("s-write.png", &wn);
    CHECK(png && wpng && wn == pn && memcmp(png, wpng, pn) == 0, "writeimagefile's PNG (%zu bytes) is not the snapshot's (%zu)", wn, pn);
    free(wpng);
    free(png);
    free(ppm);

    /* failures, each with its reason */
    CHECK(bgi_snapshot("") == -EINVAL && bgi_snapshot(NULL) == -EINVAL, "no name");
    CHECK(bgi_snapshot("s-shot.jpg") == -EINVAL && access("s-shot.jpg", F_OK) != 0, ".jpg written");
    mkdir("s-dir.png", 0755);
    CHECK(bgi_snapshot("s-dir.png") == -EISDIR, "a directory");
    rmdir("s-dir.png");
    CHECK(bgi_snapshot("s-no/such.ppm") == -ENOENT, "a missing directory");
    unlink("s-full.png");
    unlink("s-full.ppm");
    if (symlink("/dev/full", "s-full.png") == 0 && symlink("/dev/full", "s-full.ppm") == 0) {
        int r = bgi_snapshot("s-full.png");
        CHECK(r == -ENOSPC, "PNG to /dev/full: %d (%s)", r, strerror(-r));
        r = bgi_snapshot("s-full.ppm");
        CHECK(r == -ENOSPC, "PPM to /dev/full: %d (%s)", r, strerror(-r));
    }
    unlink("s-full.png");
    unlink("s-full.ppm");
    closegraph();
    return done("test_snapshot");
}
