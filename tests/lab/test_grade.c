/*
 * test_grade.c - lab_grade_run on pictures made here: the reference's own
 * pixels pass; a missing end point, a moved pixel, half a circle and an
 * unfilled interior fail with the exact count, place and reason; a tie
 * (x.5 rounded the other way), text away from the shape and axes in
 * another colour do not make a right picture wrong.
 */
#include "check.h"
#include "grade.h"

static void put(struct lab_image *im, int x, int y, unsigned rgb)
{
    unsigned char *p = lab_px(im, x, y);
    p[0] = (unsigned char)(rgb >> 16);
    p[1] = (unsigned char)(rgb >> 8);
    p[2] = (unsigned char)rgb;
}

static void draw_ref(struct lab_image *im, const struct lab_result *r, unsigned rgb)
{
    for (int i = 0; i < r->pixels.n; i++)
        put(im, r->pixels.p[i].x, r->pixels.p[i].y, rgb);
}

static void compute(const char *module, const char *const *kv, struct lab_result *r)
{
    struct lab_args a;
    char err[256];
    const struct lab_module *m = lab_find(module);
    CHECK(m && lab_args_defaults(m, &a) == 0);
    for (int i = 0; kv[i]; i += 2)
        CHECK_MSG(lab_args_set(&a, kv[i], kv[i + 1], err, sizeof err) == 0, "%s", err);
    CHECK(lab_run(&a, r) == 0);
}

static int any_reason(const struct lab_grade *g, const char *text)
{
    for (int i = 0; i < g->nreasons; i++)
        if (strstr(g->reasons[i], text))
            return 1;
    return 0;
}

static int has_reason(const struct lab_grade *g, const char *text)
{
    for (int i = 0; i < g->nreasons; i++)
        if (strstr(g->reasons[i], text))
            return 1;
    fprintf(stderr, "no reason with '%s' among %d:\n", text, g->nreasons);
    for (int i = 0; i < g->nreasons; i++)
        fprintf(stderr, "  %s\n", g->reasons[i]);
    return 0;
}

static void test_line(void)
{
    static const char *const kv[] = { "x1", "2", "y1", "3", "x2", "40", "y2", "20", NULL };
    struct lab_result r;
    struct lab_image im;
    struct lab_grade g;
    compute("dda-line", kv, &r);
    CHECK(lab_image_new(&im, 64, 48) == 0);
    draw_ref(&im, &r, 0xffffff);
    CHECK(lab_grade_run(&im, &r, 0, &g) == 0);
    CHECK(g.pass && g.missing == 0 && g.extra == 0 && g.drawn == 39 && g.ref_pixels == 39);
    CHECK(g.connected8 && !g.connected4 && g.max_off <= 0.5 && g.color == 0xffffff);
    lab_grade_free(&g);

    /* Text far from the line and an axis in another colour: not graded. */
    for (int x = 50; x < 60; x++)
        put(&im, x, 40, 0xffffff);
    for (int y = 0; y < 48; y++)
        put(&im, 20, y, 0x0000aa); /* drawn first, as programs draw axes */
    draw_ref(&im, &r, 0xffffff);
    CHECK(lab_grade_run(&im, &r, 0, &g) == 0);
    CHECK(g.pass && g.other == 10 + 47 && g.drawn == 39 && g.connected8);
    CHECK(g.map[40 * 64 + 55] == LAB_MARK_OTHER);
    lab_grade_free(&g);
    for (int y = 0; y < 48; y++)
        put(&im, 20, y, 0);
    draw_ref(&im, &r, 0xffffff);

    /* The end point left out. */
    put(&im, 40, 20, 0);
    CHECK(lab_grade_run(&im, &r, 0, &g) == 0);
    CHECK(!g.pass && g.missing == 1 && g.extra == 0);
    CHECK(g.map[20 * 64 + 40] == LAB_MARK_MISSING);
    CHECK(has_reason(&g, "the end point (40,20) is not drawn"));
    CHECK(has_reason(&g, "it misses 1 pixel at x = 40"));
    lab_grade_free(&g);
    put(&im, 40, 20, 0xffffff);

    /* A pixel one row off where there is no tie. */
    put(&im, 10, 7, 0);
    put(&im, 10, 8, 0xffffff);
    CHECK(lab_grade_run(&im, &r, 0, &g) == 0);
    CHECK(!g.pass && g.missing == 1 && g.extra == 1 && g.ties == 0);
    CHECK(g.map[7 * 64 + 10] == LAB_MARK_MISSING && g.map[8 * 64 + 10] == LAB_MARK_EXTRA);
    CHECK(g.max_off > 0.5);
    lab_grade_free(&g);
    lab_image_free(&im);
    lab_result_free(&r);
}

static void test_tie(void)
{
    /* (0,0)-(2,1): at x = 1 the line is at y = 0.5, both rows are right. */
    static const char *const kv[] = { "x1", "0", "y1", "0", "x2", "2", "y2", "1", NULL };
    struct lab_result r;
    struct lab_image im;
    struct lab_grade g;
    compute("dda-line", kv, &r);
    CHECK(lab_image_new(&im, 16, 16) == 0);
    put(&im, 0, 0, 0xffffff);
    put(&im, 1, 0, 0xffffff); /* the reference rounds 0.5 up, to (1,1) */
    put(&im, 2, 1, 0xffffff);
    CHECK(lab_grade_run(&im, &r, 0, &g) == 0);
    CHECK(g.pass && g.ties == 1 && g.map[0 * 16 + 1] == LAB_MARK_TIE);
    CHECK(has_reason(&g, "exact ties"));
    lab_grade_free(&g);
    lab_image_free(&im);
    lab_result_free(&r);
}

static void test_circle(void)
{
    static const char *const kv[] = { "xc", "20", "yc", "20", "r", "8", NULL };
    struct lab_result r;
    struct lab_image im;
    struct lab_grade g;
    compute("midpoint-circle", kv, &r);
    CHECK(lab_image_new(&im, 48, 48) == 0);
    for (int i = 0; i < r.pixels.n; i++)
        if (r.pixels.p[i].y >= 20)
            put(&im, r.pixels.p[i].x, r.pixels.p[i].y, 0xaaaaaa);
    CHECK(lab_grade_run(&im, &r, 0, &g) == 0);
    CHECK(!g.pass && g.extra == 0 && g.missing > 0);
    CHECK(has_reason(&g, "4 of the 8 octants are not drawn (0-45 deg, 45-90 deg, 90-135 deg, 135-180 deg"));
    lab_grade_free(&g);
    /* The radius one too large. */
    static const char *const kv9[] = { "xc", "20", "yc", "20", "r", "9", NULL };
    struct lab_result r9;
    compute("midpoint-circle", kv9, &r9);
    memset(im.rgb, 0, 48 * 48 * 3);
    draw_ref(&im, &r9, 0xaaaaaa);
    CHECK(lab_grade_run(&im, &r, 0, &g) == 0);
    CHECK(!g.pass && has_reason(&g, "the radius is about 8.9, not 8"));
    CHECK(!any_reason(&g, "octants are not drawn")); /* all eight are there, larger */
    lab_grade_free(&g);
    lab_result_free(&r9);
    lab_image_free(&im);
    lab_result_free(&r);
}

static void test_fill(void)
{
    /* A 3x2 interior as reference pixels; one left unfilled, one outside filled. */
    struct lab_result r;
    lab_result_init(&r);
    for (int y = 4; y <= 5; y++)
        for (int x = 4; x <= 6; x++)
            lab_plot(&r.pixels, x, y, 0, 14);
    struct lab_image im;
    struct lab_grade g;
    CHECK(lab_image_new(&im, 16, 16) == 0);
    for (int y = 4; y <= 5; y++)
        for (int x = 4; x <= 6; x++)
            put(&im, x, y, 0xffff55);
    put(&im, 5, 5, 0);
    put(&im, 7, 4, 0xffff55);
    CHECK(lab_grade_run(&im, &r, 1, &g) == 0);
    CHECK(!g.pass && g.missing == 1 && g.extra == 1);
    CHECK(has_reason(&g, "1 interior pixels are not filled, the first at (5,5)"));
    CHECK(has_reason(&g, "1 pixels outside the interior are filled, the first at (7,4)"));
    lab_grade_free(&g);
    lab_image_free(&im);
    lab_result_free(&r);
}

/* The scan-line module's fill of a polygon: centres on an edge either way,
 * an outline of another colour over the fill not missing, truncated span
 * starts and a leak said as such. */
static void test_polygon_fill(void)
{
    static const char *const kv[] = { "points", "2,2 30,2 30,20 2,20", NULL };
    static const char *const tri[] = { "points", "2,2 30,9 9,30", NULL };
    struct lab_result r;
    struct lab_image im;
    struct lab_grade g;
    compute("scanline-fill", kv, &r);
    CHECK(lab_image_new(&im, 40, 40) == 0);
    draw_ref(&im, &r, 0xffff55); /* 2 <= x < 30, 2 <= y < 20 */
    CHECK(lab_grade_run(&im, &r, 1, &g) == 0);
    CHECK(g.pass && g.ties == 0 && g.missing == 0);
    lab_grade_free(&g);
    /* the right and bottom edges' centres filled too (x <= xb): ties */
    for (int y = 2; y <= 20; y++)
        put(&im, 30, y, 0xffff55);
    for (int x = 2; x <= 30; x++)
        put(&im, x, 20, 0xffff55);
    CHECK(lab_grade_run(&im, &r, 1, &g) == 0);
    CHECK_MSG(g.pass && g.ties == 19 + 28 && g.extra == 0, "ties %d extra %d", g.ties, g.extra);
    CHECK(has_reason(&g, "47 centres exactly on an edge (either way is right)"));
    lab_grade_free(&g);
    /* one column past the edge: no longer on it */
    for (int y = 2; y <= 20; y++)
        put(&im, 31, y, 0xffff55);
    CHECK(lab_grade_run(&im, &r, 1, &g) == 0);
    CHECK(!g.pass && g.extra == 19);
    CHECK(has_reason(&g, "19 pixels just beyond the right ends of the spans are filled"));
    lab_grade_free(&g);
    lab_image_free(&im);
    lab_result_free(&r);

    /* A triangle: an outline in white over the fill covers interior pixels
     * (not missing); the fill leaking over the screen is a leak. */
    compute("scanline-fill", tri, &r);
    CHECK(lab_image_new(&im, 40, 40) == 0);
    draw_ref(&im, &r, 0xffff55);
    put(&im, 10, 5, 0xffffff); /* centre 0.98 px inside the edge: not an outline pixel */
    CHECK(lab_grade_run(&im, &r, 1, &g) == 0);
    CHECK(!g.pass && g.missing == 1 && g.covered == 0);
    lab_grade_free(&g);
    put(&im, 10, 5, 0xffff55);
    put(&im, 9, 4, 0xffffff); /* 0.24 px inside the edge (2,2)-(30,9): under the outline */
    CHECK(lab_grade_run(&im, &r, 1, &g) == 0);
    CHECK_MSG(g.pass && g.covered == 1, "pass %d covered %d missing %d", g.pass, g.covered, g.missing);
    lab_grade_free(&g);
    for (int y = 1; y < 40; y++) /* all but the top row, still black */
        for (int x = 0; x < 40; x++)
            put(&im, x, y, 0xffff55);
    CHECK(lab_grade_run(&im, &r, 1, &g) == 0);
    CHECK(!g.pass && g.leaked > 0 && has_reason(&g, "the fill leaks out of the polygon"));
    lab_grade_free(&g);
    lab_image_free(&im);
    lab_result_free(&r);
}

/* Graded by properties: a circle drawn by another method (the midpoint's
 * pixels against the DDA reference) passes within the tolerance; pushed
 * out by one pixel, with a gap, or without its mirror half, it fails. */
static void test_props(void)
{
    static const char *const kv[] = { "xc", "30", "yc", "30", "r", "20", NULL };
    struct lab_result dda, mid;
    struct lab_image im;
    struct lab_grade g;
    compute("dda-circle", kv, &dda);
    compute("midpoint-circle", kv, &mid);
    CHECK(lab_image_new(&im, 64, 64) == 0);
    draw_ref(&im, &mid, 0x55ffff);
    CHECK(lab_grade_props(&im, &dda, 0.75, NULL, &g) == 0);
    CHECK_MSG(g.pass && g.missing == 0 && g.extra == 0 && g.asym == 0, "missing %d extra %d asym %d",
              g.missing, g.extra, g.asym);
    lab_grade_free(&g);
    /* exact grading would not accept it: the pixels differ */
    CHECK(lab_grade_run(&im, &dda, 0, &g) == 0);
    CHECK(!g.pass);
    lab_grade_free(&g);
    /* a gap of three pixels at the top */
    put(&im, 29, 10, 0);
    put(&im, 30, 10, 0);
    put(&im, 31, 10, 0);
    CHECK(lab_grade_props(&im, &dda, 0.75, NULL, &g) == 0);
    CHECK(!g.pass && g.connected8 && g.missing == 1); /* one piece still: the rest goes round */
    CHECK(has_reason(&g, "the circle has gaps at x = 30: consecutive points are more than one pixel apart"));
    lab_grade_free(&g);
    /* one pixel further out everywhere */
    static const char *const kv21[] = { "xc", "30", "yc", "30", "r", "21", NULL };
    struct lab_result big;
    compute("midpoint-circle", kv21, &big);
    memset(im.rgb, 0, 64 * 64 * 3);
    draw_ref(&im, &big, 0x55ffff);
    CHECK(lab_grade_props(&im, &dda, 0.75, NULL, &g) == 0);
    CHECK(!g.pass && g.off_out > 0 && g.off_in == 0);
    CHECK(has_reason(&g, "px outside the ideal circle (at most 0.75 is right)"));
    lab_grade_free(&g);
    /* only the lower half: octants missing, no mirror images */
    memset(im.rgb, 0, 64 * 64 * 3);
    for (int i = 0; i < mid.pixels.n; i++)
        if (mid.pixels.p[i].y >= 30)
            put(&im, mid.pixels.p[i].x, mid.pixels.p[i].y, 0x55ffff);
    CHECK(lab_grade_props(&im, &dda, 0.75, NULL, &g) == 0);
    CHECK(!g.pass && g.asym > 0 && has_reason(&g, "of the 8 octants are not drawn"));
    lab_grade_free(&g);
    lab_result_free(&big);
    lab_image_free(&im);
    lab_result_free(&dda);
    lab_result_free(&mid);
}

int main(void)
{
    test_line();
    test_tie();
    test_circle();
    test_fill();
    test_polygon_fill();
    test_props();
    return check_done("test_grade");
}
