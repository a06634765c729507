/*
 * test_raster.c - the line, circle and ellipse algorithms against their
 * mathematics and against the worked examples of the manual and textbook.
 */
#include <math.h>

#include "check.h"
#include "views.h"

static char buf[8][32];
static const char *kv(int i, const char *k, long v)
{
    snprintf(buf[i], sizeof buf[i], "%s=%ld", k, v);
    return buf[i];
}

/* ---- lines ---- */

static void worked_examples(void)
{
    struct lab_result r;
    /* The manual's DDA question: (0,0) to (6,6). */
    CHECK(run_module(&r, "dda-line", NULL) == 0);
    CHECK(lab_trace_rows(&r.trace) == 7);
    CHECK(r.pixels.n == 7);
    for (int k = 0; k < 7 && k < r.pixels.n; k++) {
        char want[8];
        snprintf(want, sizeof want, "%d", k);
        CHECK_CELL(&r, k, 0, want);
        CHECK_CELL(&r, k, 3, want);
        CHECK_CELL(&r, k, 4, want);
        CHECK(r.pixels.p[k].x == k && r.pixels.p[k].y == k);
    }
    lab_result_free(&r);

    /* The manual's Bresenham question: (0,0) to (3,4). */
    CHECK(run_module(&r, "bresenham-line", NULL) == 0);
    static const int want[5][3] = { { 0, 0, 2 }, { 1, 1, 0 }, { 2, 2, -2 }, { 2, 3, 4 }, { 3, 4, 0 } };
    CHECK(lab_trace_rows(&r.trace) == 5);
    for (int k = 0; k < 5; k++) {
        char s[16];
        snprintf(s, sizeof s, "%d", want[k][0]);
        CHECK_CELL(&r, k, 1, s);
        snprintf(s, sizeof s, "%d", want[k][1]);
        CHECK_CELL(&r, k, 2, s);
        if (k < 4) {
            snprintf(s, sizeof s, "%d", want[k][2]);
            CHECK_CELL(&r, k, 3, s);
        }
    }
    CHECK_CELL(&r, 4, 4, "end");
    lab_result_free(&r);

    /* The manual's y = 2x + 3 (slope 2: steep, steps along y). */
    CHECK(run_module(&r, "line-slope", NULL) == 0);
    CHECK(r.pixels.n == 9);
    for (int i = 0; i < r.pixels.n; i++) {
        CHECK(r.pixels.p[i].y == 3 + i);
        CHECK(fabs(r.pixels.p[i].x - (r.pixels.p[i].y - 3) / 2.0) <= 0.5);
    }
    lab_result_free(&r);

    /* Vertical and single-point lines: no division by zero. */
    CHECK(run_module(&r, "line-slope", "x1=5", "y1=9", "x2=5", "y2=2", NULL) == 0);
    CHECK(r.pixels.n == 8);
    for (int i = 0; i < r.pixels.n; i++)
        CHECK(r.pixels.p[i].x == 5 && r.pixels.p[i].y == 9 - i);
    lab_result_free(&r);
    const char *names[3] = { "line-slope", "dda-line", "bresenham-line" };
    for (int n = 0; n < 3; n++) {
        CHECK(run_module(&r, names[n], "x1=4", "y1=4", "x2=4", "y2=4", NULL) == 0);
        CHECK(r.pixels.n == 1 && r.pixels.p[0].x == 4 && r.pixels.p[0].y == 4);
        lab_result_free(&r);
    }
}

/* Every line algorithm, every octant: starts and ends on the end points,
 * one pixel per step of the major axis, 8-connected, each pixel within half
 * a pixel of the ideal line measured along the minor axis. */
static void check_line(const char *name, long x1, long y1, long x2, long y2)
{
    struct lab_result r;
    CHECK(run_module(&r, name, kv(0, "x1", x1), kv(1, "y1", y1), kv(2, "x2", x2), kv(3, "y2", y2), NULL) == 0);
    long dx = x2 - x1, dy = y2 - y1;
    long major = labs(dx) > labs(dy) ? labs(dx) : labs(dy);
    CHECK_MSG(r.pixels.n == major + 1, "%s (%ld,%ld)-(%ld,%ld): %d pixels", name, x1, y1, x2, y2, r.pixels.n);
    if (r.pixels.n < 1) {
        lab_result_free(&r);
        return;
    }
    CHECK(r.pixels.p[0].x == x1 && r.pixels.p[0].y == y1);
    CHECK(r.pixels.p[r.pixels.n - 1].x == x2 && r.pixels.p[r.pixels.n - 1].y == y2);
    int bad = 0;
    for (int i = 0; i < r.pixels.n; i++) {
        const struct lab_pixel *p = &r.pixels.p[i];
        if (i > 0) {
            long sx = labs(p->x - r.pixels.p[i - 1].x), sy = labs(p->y - r.pixels.p[i - 1].y);
            if (sx > 1 || sy > 1 || (labs(dx) >= labs(dy) ? sx != 1 : sy != 1))
                bad++;
        }
        double err;
        if (labs(dx) >= labs(dy))
            err = fabs(p->y - (y1 + (double)dy * (p->x - x1) / dx));
        else
            err = fabs(p->x - (x1 + (double)dx * (p->y - y1) / dy));
        if (err > 0.5 + 1e-9)
            bad++;
    }
    CHECK_MSG(bad == 0, "%s (%ld,%ld)-(%ld,%ld): %d bad pixels", name, x1, y1, x2, y2, bad);
    lab_result_free(&r);
}

static void line_properties(void)
{
    const char *names[3] = { "line-slope", "dda-line", "bresenham-line" };
    static const int ends[][2] = { { 7, 3 }, { 3, 7 }, { -3, 7 }, { -7, 3 }, { -7, -3 }, { -3, -7 },
                                   { 3, -7 }, { 7, -3 }, { 5, 5 }, { -5, 5 }, { 9, 0 }, { 0, -9 },
                                   { 1, 13 }, { 13, 1 }, { 100, 37 }, { -37, 100 } };
    for (int n = 0; n < 3; n++) {
        for (size_t e = 0; e < sizeof ends / sizeof ends[0]; e++) {
            check_line(names[n], 10, 20, 10 + ends[e][0], 20 + ends[e][1]);
            check_line(names[n], -4, 6, -4 - ends[e][1], 6 + ends[e][0]);
        }
        /* Pseudo-random lines, fixed seed. */
        unsigned s = 12345;
        for (int i = 0; i < 60; i++) {
            long c[4];
            for (int j = 0; j < 4; j++) {
                s = s * 1103515245u + 12345u;
                c[j] = (long)((s >> 8) % 401) - 200;
            }
            check_line(names[n], c[0], c[1], c[2], c[3]);
        }
        /* The extremes of the parameter range: no overflow (UBSan). */
        check_line(names[n], -10000, -10000, 10000, 9999);
    }
}

/* ---- circles ---- */

static int has(const struct lab_result *r, int x, int y)
{
    for (int i = 0; i < r->pixels.n; i++)
        if (r->pixels.p[i].x == x && r->pixels.p[i].y == y)
            return 1;
    return 0;
}

static void circle_examples(void)
{
    struct lab_result r;
    /* Hearn & Baker's midpoint example, r = 10: p = -9 -6 -1 6 -3 8 5, ending at (7,7). */
    CHECK(run_module(&r, "midpoint-circle", NULL) == 0);
    static const int mp[8][3] = { { 0, 10, -9 }, { 1, 10, -6 }, { 2, 10, -1 }, { 3, 10, 6 },
                                  { 4, 9, -3 }, { 5, 9, 8 }, { 6, 8, 5 }, { 7, 7, 6 } };
    CHECK(lab_trace_rows(&r.trace) == 8);
    for (int k = 0; k < 8; k++) {
        char s[16];
        snprintf(s, sizeof s, "%d", mp[k][0]);
        CHECK_CELL(&r, k, 1, s);
        snprintf(s, sizeof s, "%d", mp[k][1]);
        CHECK_CELL(&r, k, 2, s);
        snprintf(s, sizeof s, "%d", mp[k][2]);
        if (k < 7)
            CHECK_CELL(&r, k, 3, s);
    }
    lab_result_free(&r);
    /* Bresenham's circle, r = 10: d0 = 3 - 2r = -17, then d += 4x+6 / 4(x-y)+10. */
    CHECK(run_module(&r, "bresenham-circle", NULL) == 0);
    CHECK_CELL(&r, 0, 3, "-17");
    CHECK_CELL(&r, 1, 3, "-11");
    CHECK_CELL(&r, 2, 3, "-1");
    CHECK_CELL(&r, 3, 3, "13");
    CHECK_CELL(&r, 3, 4, "y-1");
    lab_result_free(&r);
    /* r = 0 is one point, not a division by zero. */
    const char *names[4] = { "polar-circle", "bresenham-circle", "midpoint-circle", "dda-circle" };
    for (int n = 0; n < 4; n++) {
        CHECK(run_module(&r, names[n], "xc=3", "yc=4", "r=0", NULL) == 0);
        CHECK(r.pixels.n > 0);
        for (int i = 0; i < r.pixels.n; i++)
            CHECK(r.pixels.p[i].x == 3 && r.pixels.p[i].y == 4);
        lab_result_free(&r);
    }
}

/* Bresenham's circle may choose y-1 when the circle is up to this far above
 * it: y* <= sqrt((y-1/2)^2 + 1/4) (see bresenham_circle.c). */
static double bresenham_tolerance(int a)
{
    return sqrt((a + 0.5) * (a + 0.5) + 0.25) - a;
}

static void circle_properties(void)
{
    const char *names[4] = { "polar-circle", "bresenham-circle", "midpoint-circle", "dda-circle" };
    for (int n = 0; n < 4; n++)
        for (int rad = 1; rad <= 120; rad += (rad < 30 ? 1 : 7)) {
            struct lab_result r;
            int xc = 17, yc = -5;
            CHECK(run_module(&r, names[n], kv(0, "xc", xc), kv(1, "yc", yc), kv(2, "r", rad), NULL) == 0);
            int bad = 0, asym = 0, gaps = 0;
            for (int i = 0; i < r.pixels.n; i++) {
                int x = r.pixels.p[i].x - xc, y = r.pixels.p[i].y - yc;
                int a = abs(x) > abs(y) ? abs(x) : abs(y), b = abs(x) > abs(y) ? abs(y) : abs(x);
                double radial = fabs(sqrt((double)x * x + (double)y * y) - rad);
                double axial = fabs(a - sqrt((double)rad * rad - (double)b * b));
                switch (n) {
                case 0: /* polar: a rounded point of the circle */
                    bad += radial > sqrt(0.5) + 1e-9;
                    break;
                case 1:
                    bad += axial > bresenham_tolerance(a) + 1e-9;
                    break;
                case 2: /* midpoint: within half a pixel along the stepping axis */
                    bad += axial > 0.5 + 1e-9;
                    break;
                case 3: /* DDA circle: the method's own small error */
                    bad += radial > 1.0;
                    break;
                }
                if (n < 3)
                    asym += !has(&r, xc + y, yc + x) || !has(&r, xc - x, yc + y) || !has(&r, xc + x, yc - y);
                if (i > 0) {
                    /* Consecutive pixels of one symmetric copy (8 apart, or
                     * 1 apart for the DDA circle) are neighbours. */
                    int stride = n < 3 ? 8 : 1;
                    if (i >= stride) {
                        int ddx = abs(r.pixels.p[i].x - r.pixels.p[i - stride].x);
                        int ddy = abs(r.pixels.p[i].y - r.pixels.p[i - stride].y);
                        gaps += ddx > 1 || ddy > 1;
                    }
                }
            }
            CHECK_MSG(bad == 0, "%s r=%d: %d pixels too far from the circle", names[n], rad, bad);
            CHECK_MSG(asym == 0, "%s r=%d: not 8-fold symmetric (%d)", names[n], rad, asym);
            CHECK_MSG(gaps == 0, "%s r=%d: %d gaps", names[n], rad, gaps);
            /* The four cardinal points are on every circle. */
            CHECK(has(&r, xc + rad, yc) && has(&r, xc - rad, yc) && has(&r, xc, yc + rad) &&
                  has(&r, xc, yc - rad));
            lab_result_free(&r);
        }
}

/* ---- ellipses ---- */

static void ellipse_examples(void)
{
    struct lab_result r;
    /* Hearn & Baker's midpoint ellipse example, rx = 8, ry = 6. */
    CHECK(run_module(&r, "midpoint-ellipse", NULL) == 0);
    static const char *want[][3] = {
        { "0", "6", "-332" }, { "1", "6", "-224" }, { "2", "6", "-44" }, { "3", "6", "208" },
        { "4", "5", "-108" }, { "5", "5", "288" }, { "6", "4", "244" },
        { "7", "3", "-23" }, { "8", "2", "361" }, { "8", "1", "297" }, { "8", "0", "-" },
    };
    CHECK(lab_trace_rows(&r.trace) == 11);
    for (int k = 0; k < 11; k++) {
        CHECK_CELL(&r, k, 1, want[k][0]);
        CHECK_CELL(&r, k, 2, want[k][1]);
        CHECK_CELL(&r, k, 3, want[k][2]);
    }
    lab_result_free(&r);
}

static void ellipse_properties(void)
{
    const char *names[2] = { "midpoint-ellipse", "bresenham-ellipse" };
    static const int radii[][2] = { { 8, 6 }, { 6, 8 }, { 1, 1 }, { 20, 3 }, { 3, 20 }, { 50, 50 },
                                    { 100, 40 }, { 17, 91 }, { 0, 5 }, { 5, 0 }, { 2000, 1500 } };
    for (int n = 0; n < 2; n++)
        for (size_t i = 0; i < sizeof radii / sizeof radii[0]; i++) {
            int rx = radii[i][0], ry = radii[i][1];
            struct lab_result r;
            CHECK(run_module(&r, names[n], kv(0, "xc", 4), kv(1, "yc", 7), kv(2, "rx", rx), kv(3, "ry", ry),
                             NULL) == 0);
            int bad = 0, asym = 0, gaps = 0;
            for (int k = 0; k < r.pixels.n; k++) {
                int x = abs(r.pixels.p[k].x - 4), y = abs(r.pixels.p[k].y - 7);
                /* Distance to the curve along either axis. */
                double ex = rx ? fabs(x - rx * sqrt(fmax(0, 1 - (double)y * y / ((double)ry * ry + 1e-300)))) : x;
                double ey = ry ? fabs(y - ry * sqrt(fmax(0, 1 - (double)x * x / ((double)rx * rx + 1e-300)))) : y;
                if (ry == 0)
                    ex = 0; /* a segment: every x is on it */
                if (rx == 0)
                    ey = 0;
                /* Midpoint: half a pixel along the stepping axis; Bresenham's
                 * (smaller |f|) the same slack as its circle. */
                double tx = n == 0 ? 0.5 : bresenham_tolerance(x);
                double ty = n == 0 ? 0.5 : bresenham_tolerance(y);
                bad += ex > tx + 1e-9 && ey > ty + 1e-9;
                if (k >= 4) {
                    gaps += abs(r.pixels.p[k].x - r.pixels.p[k - 4].x) > 1 ||
                            abs(r.pixels.p[k].y - r.pixels.p[k - 4].y) > 1;
                }
                int px = r.pixels.p[k].x - 4, py = r.pixels.p[k].y - 7;
                asym += !has(&r, 4 - px, 7 + py) || !has(&r, 4 + px, 7 - py);
                if (rx > 200)
                    k += 3; /* the big one: sample, the symmetry test is quadratic */
            }
            CHECK_MSG(bad == 0, "%s %dx%d: %d pixels off the ellipse", names[n], rx, ry, bad);
            CHECK_MSG(gaps == 0, "%s %dx%d: %d gaps", names[n], rx, ry, gaps);
            CHECK_MSG(asym == 0, "%s %dx%d: asymmetric", names[n], rx, ry);
            CHECK_MSG(has(&r, 4 + rx, 7) && has(&r, 4, 7 + ry), "%s %dx%d: misses an axis end", names[n], rx, ry);
            lab_result_free(&r);
        }
}

/* What the help text says about the two circle and the two ellipse
 * algorithms (experiments 5/6 and S2), checked. */
static void help_claims(void)
{
    struct lab_result a, b;
    for (int r = 0; r <= 150; r++) {
        char rv[16];
        snprintf(rv, sizeof rv, "r=%d", r);
        CHECK(run_module(&a, "bresenham-circle", rv, NULL) == 0);
        CHECK(run_module(&b, "midpoint-circle", rv, NULL) == 0);
        CHECK_MSG(lab_compare_count(&a, &b) == 0, "r %d: %d pixels differ", r, lab_compare_count(&a, &b));
        /* d = 2p + 1 on every row */
        for (int k = 0; k < lab_trace_rows(&a.trace); k++) {
            char d[32], p[32];
            lab_trace_cell(&a.trace, k, 3, d, sizeof d);
            lab_trace_cell(&b.trace, k, 3, p, sizeof p);
            CHECK_MSG(atol(d) == 2 * atol(p) + 1, "r %d row %d: d %s, p %s", r, k, d, p);
        }
        lab_result_free(&a);
        lab_result_free(&b);
    }
    int differ = 0;
    for (int rx = 1; rx <= 20; rx++)
        for (int ry = 1; ry <= 20; ry++) {
            char x[16], y[16];
            snprintf(x, sizeof x, "rx=%d", rx);
            snprintf(y, sizeof y, "ry=%d", ry);
            CHECK(run_module(&a, "bresenham-ellipse", x, y, NULL) == 0);
            CHECK(run_module(&b, "midpoint-ellipse", x, y, NULL) == 0);
            int n = lab_compare_count(&a, &b);
            differ += n > 0;
            if (rx == 13 && ry == 4)
                CHECK_MSG(n == 12, "rx 13 ry 4: %d differ", n);
            lab_result_free(&a);
            lab_result_free(&b);
        }
    CHECK_MSG(differ == 82, "%d of 400 ellipses differ", differ);
}

int main(void)
{
    help_claims();
    worked_examples();
    line_properties();
    circle_examples();
    circle_properties();
    ellipse_examples();
    ellipse_properties();
    return check_done("test_raster");
}
