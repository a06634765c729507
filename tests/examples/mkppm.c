/*
 * mkppm - writes the synthetic snapshots that test ppmcheck itself: one
 * correct drawing of a line and a circle, and the mistakes the lab
 * manual's listings make, each of which ppmcheck must reject.
 *
 *   mkppm OUTDIR
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 48

static unsigned char img[H][W];

static void put(int x, int y)
{
    if (x >= 0 && y >= 0 && x < W && y < H)
        img[y][x] = 1;
}

static int save(const char *dir, const char *name)
{
    char path[4096];
    FILE *f;
    int x, y;

    snprintf(path, sizeof path, "%s/%s.ppm", dir, name);
    f = fopen(path, "wb");
    if (!f) {
        perror(path);
        return -1;
    }
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (y = 0; y < H; y++)
        for (x = 0; x < W; x++) {
            /* magenta (colour 5) on black, as the manual's programs plot */
            fputc(img[y][x] ? 0xaa : 0, f);
            fputc(0, f);
            fputc(img[y][x] ? 0xaa : 0, f);
        }
    memset(img, 0, sizeof img);
    return fclose(f);
}

/* a correct line, any octant */
static void good_line(int x1, int y1, int x2, int y2)
{
    int dx = abs(x2 - x1), dy = abs(y2 - y1), sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
    int n = dx > dy ? dx : dy, i;

    for (i = 0; i <= n; i++)
        put(x1 + (int)lround((double)i * (x2 - x1) / (n ? n : 1)),
            y1 + (int)lround((double)i * (y2 - y1) / (n ? n : 1)));
    (void)sx;
    (void)sy;
}

static void plot8(int h, int k, int x, int y)
{
    put(h + x, k + y); put(h + y, k + x); put(h - y, k + x); put(h - x, k + y);
    put(h - x, k - y); put(h - y, k - x); put(h + y, k - x); put(h + x, k - y);
}

/* The midpoint circle, correct. */
static void good_circle(int h, int k, int r)
{
    int x = 0, y = r, d = 1 - r;
    while (x <= y) {
        plot8(h, k, x, y);
        if (d < 0) {
            d += 2 * x + 3;
        } else {
            d += 2 * (x - y) + 5;
            y--;
        }
        x++;
    }
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : ".";
    int x, y, d, m, b;
    double t;

    /* correct: line (5,40)-(60,10) and midpoint circle (32,24) r 15 */
    good_line(5, 40, 60, 10);
    if (save(dir, "good-line"))
        return 1;
    good_circle(32, 24, 15);
    if (save(dir, "good-circle"))
        return 1;

    /* integer slope: m = dy/dx truncates 30/55 to 0, the line comes out flat */
    m = (10 - 40) / (60 - 5);
    b = 40 - m * 5;
    for (x = 5; x <= 60; x++)
        put(x, m * x + b);
    if (save(dir, "bad-int-slope"))
        return 1;

    /* one octant only: y always steps down the screen, even when the line goes up */
    {
        int dx = 55, dy = -30;
        d = 2 * dy - dx;
        y = 40;
        for (x = 5; x <= 60; x++) {
            put(x, y);
            if (d < 0) {
                d += 2 * dy;
            } else {
                d += 2 * (dy - dx);
                y++;
            }
        }
    }
    if (save(dir, "bad-octant"))
        return 1;

    /* the end point left out (while (x < xend)) */
    good_line(5, 40, 60, 10);
    img[10][60] = 0;
    if (save(dir, "bad-no-end"))
        return 1;

    /* a doubled (two pixels thick) line */
    good_line(5, 40, 60, 10);
    good_line(5, 41, 60, 11);
    if (save(dir, "bad-thick"))
        return 1;

    /* Bresenham circle plotting only after the first step: (0, r) is lost */
    x = 0, y = 15, d = 3 - 30;
    while (x < y) {
        if (d < 0) {
            d += 4 * x + 6;
        } else {
            d += 4 * (x - y) + 10;
            y--;
        }
        x++;
        plot8(32, 24, x, y);
    }
    if (save(dir, "bad-circle-first"))
        return 1;

    /* polar circle with a fixed 0.2 radian step: gaps */
    for (t = 0; t <= M_PI / 4; t += 0.2)
        plot8(32, 24, (int)lround(15 * cos(t)), (int)lround(15 * sin(t)));
    if (save(dir, "bad-circle-gaps"))
        return 1;

    /* a circle drawn with the radius off by one */
    good_circle(32, 24, 14);
    return save(dir, "bad-circle-radius") ? 1 : 0;
}
