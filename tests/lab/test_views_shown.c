/*
 * test_views_shown.c - the views' named defects (issue 10) asserted on what
 * the screen shows, through interfaces older than the views' layout code
 * (graphics.h on the memory backend, lab_grid_draw, a module's draw()), so
 * that each assertion fails on the old code rather than not compiling:
 * numbers shown whole, the highlighted row, the ellipses' region notes, the
 * last row above the footer, the increment rules and formulas never parted,
 * every scene on a large canvas, a scaled object on the screen, the fish's
 * fin on its body. Text is found in the pixels: the words are drawn the way
 * the views draw them (the 8x8 font at the canvas's text scale) and looked
 * for in the screen, whole.
 */
#include <barebgi.h>
#include <graphics.h>
#include <math.h>

#include "canvas.h"
#include "check.h"
#include "views.h"

/* Canvas sizes and the text scale the views use there (16-pixel text from
 * 800 lines on); the caption bar is 18 * scale + 2 rows, the footer bar
 * 12 * scale (what the views promise, measured here on the pixels). */
static const int sizes[3][3] = { { 640, 480, 1 }, { 1280, 800, 2 }, { 1920, 1080, 2 } };

/* Opens the memory backend at sizes[wi] ("WxH" into size). */
static void open_canvas(int wi, char *size, size_t len)
{
    open_canvas_at(sizes[wi][0], sizes[wi][1], size, len);
}

/* The screen read back with getpixel; text is looked for in it with a blank
 * character cell before and after, so that "-0" does not match inside
 * "-0.4444". */
struct screen {
    int w, h;
    unsigned char *c;
};

static void grab(struct screen *sc)
{
    sc->w = getmaxx() + 1;
    sc->h = getmaxy() + 1;
    sc->c = malloc((size_t)sc->w * sc->h);
    CHECK(sc->c != NULL);
    for (int y = 0; y < sc->h; y++)
        for (int x = 0; x < sc->w; x++)
            sc->c[y * sc->w + x] = (unsigned char)getpixel(x, y);
}

/* Where text is shown whole in colour (-1: any colour but black) at text
 * scale: its top y, or -1. The screen must be grabbed (the template is
 * drawn over it). *atx gets its x when not NULL. */
static int shown_at(const struct screen *sc, const char *text, int color, int scale, int *atx)
{
    settextstyle(DEFAULT_FONT, HORIZ_DIR, scale);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    int tw = textwidth((char *)text), th = 8 * scale, cw = 8 * scale;
    cleardevice();
    setcolor(WHITE);
    outtextxy(0, 0, (char *)text);
    unsigned char *lit = calloc((size_t)tw * th, 1);
    CHECK(lit != NULL);
    int first = -1;
    for (int y = 0; y < th; y++)
        for (int x = 0; x < tw; x++)
            if (getpixel(x, y) == WHITE) {
                lit[y * tw + x] = 1;
                if (first < 0)
                    first = y * tw + x;
            }
    int found = -1;
    for (int py = 0; py + th <= sc->h && found < 0 && first >= 0; py++)
        for (int px = 0; px + tw <= sc->w && found < 0; px++) {
            int c0 = sc->c[(py + first / tw) * sc->w + px + first % tw];
            if (c0 == BLACK || (color >= 0 && c0 != color))
                continue;
            int ok = 1;
            for (int y = 0; y < th && ok; y++)
                for (int x = -cw; x < tw + cw && ok; x++) {
                    int sx = px + x;
                    if (sx < 0 || sx >= sc->w)
                        continue;
                    int on = sc->c[(py + y) * sc->w + sx] == c0;
                    int want = x >= 0 && x < tw && lit[y * tw + x];
                    ok = on == want;
                }
            if (ok) {
                found = py;
                if (atx)
                    *atx = px;
            }
        }
    free(lit);
    return found;
}

static int shown(const struct screen *sc, const char *text, int color, int scale)
{
    return shown_at(sc, text, color, scale, NULL);
}

/* The grid view of module name (parameters "k=v" ...) at step k on a
 * canvas of sizes[wi], grabbed. */
static void render_step(struct screen *sc, int wi, const char *name, int step, const char *p1,
                        const char *p2)
{
    char size[32];
    open_canvas(wi, size, sizeof size);
    struct lab_result r;
    CHECK(run_module(&r, name, p1, p2, NULL) == 0);
    if (step < 0)
        step = lab_grid_steps(&r) - 1;
    cleardevice();
    lab_grid_draw(lab_find(name), &r, step, NULL, NULL);
    grab(sc);
    lab_result_free(&r);
}

static void done_screen(struct screen *sc)
{
    free(sc->c);
    closegraph();
    unsetenv("BGI_SIZE");
}

static void named_defects_shown(void)
{
    struct screen sc;
    for (int wi = 0; wi < 3; wi++) {
        int u = sizes[wi][2];
        /* Scan-line fill at step 3 (y = 5): 1/m whole, never cut to "-0"; the
         * highlighted row is y = 5's, not the edge table's DE. */
        render_step(&sc, wi, "scanline-fill", 3, NULL, NULL);
        CHECK_MSG(shown(&sc, "-0.4444", -1, u) >= 0 && shown(&sc, "-1.2500", -1, u) >= 0 &&
                  shown(&sc, "0.5000", -1, u) >= 0, "scan-line 1/m cut at %dx%d", sizes[wi][0], sizes[wi][1]);
        CHECK(shown(&sc, "-0", -1, u) < 0 && shown(&sc, "-1", -1, u) < 0);
        int cx = 0, cy = shown_at(&sc, "5", YELLOW, u, &cx);
        CHECK_MSG(cy >= 0 && shown(&sc, "DE", YELLOW, u) < 0, "scan-line: the current row is not y = 5's");
        done_screen(&sc);
        /* ... and at the last step the table ends at the last scan line, y = 13. */
        render_step(&sc, wi, "scanline-fill", -1, NULL, NULL);
        CHECK(shown(&sc, "13", YELLOW, u) >= 0);
        done_screen(&sc);

        /* Ellipses: region 2's note comes when region 2 does, above its rows. */
        static const char *const ell[2] = { "midpoint-ellipse", "bresenham-ellipse" };
        for (int e = 0; e < 2; e++) {
            render_step(&sc, wi, ell[e], 3, NULL, NULL);
            CHECK_MSG(shown(&sc, "Region", -1, u) >= 0 && shown(&sc, "2 from", -1, u) < 0,
                      "%s: region 2's note early", ell[e]);
            done_screen(&sc);
            render_step(&sc, wi, ell[e], 8, NULL, NULL);
            int r2 = shown(&sc, "Region 2 from (7,3):", -1, u), yx = 0, cur = shown_at(&sc, "8", YELLOW, u, &yx);
            CHECK_MSG(r2 >= 0 && cur > r2, "%s: region 2's note at y %d, the current row at %d", ell[e], r2, cur);
            done_screen(&sc);
        }

        /* DDA circle, last step (101 of 101): its row shown whole above the
         * footer bar (12 pixels at scale 1), the plot columns named. */
        render_step(&sc, wi, "dda-circle", -1, NULL, NULL);
        int y101 = shown(&sc, "101", YELLOW, u);
        CHECK_MSG(y101 >= 0 && y101 + 10 * u <= sc.h - 12 * u, "DDA circle's last row at y %d of %d", y101,
                  sc.h);
        CHECK(shown(&sc, "plot", -1, u) >= 0);
        done_screen(&sc);

        /* Bresenham's increment rules whole, "p >= 0:" never parted; the
         * pixel chosen next is in the current row. */
        render_step(&sc, wi, "bresenham-line", 0, NULL, NULL);
        CHECK_MSG(shown(&sc, "p < 0: add 6;", -1, u) >= 0 && shown(&sc, "p >= 0:", -1, u) >= 0,
                  "Bresenham's rules cut or parted at %dx%d", sizes[wi][0], sizes[wi][1]);
        CHECK(shown(&sc, "(1,1)", YELLOW, u) >= 0);
        done_screen(&sc);

        /* Midpoint circle's note: "(5/4 - r" whole, not "(5/4 - r ro". */
        render_step(&sc, wi, "midpoint-circle", 0, NULL, NULL);
        CHECK(shown(&sc, "(5/4 - r", -1, u) >= 0);
        done_screen(&sc);
    }
}

/* At 1280x800 every scene uses the canvas, not only its 640x480 corner. */
static void scenes_use_the_canvas(void)
{
    char size[32];
    open_canvas(1, size, sizeof size);
    for (int i = 0; i < lab_module_count(); i++) {
        const struct lab_module *m = lab_module_at(i);
        struct lab_result r;
        struct lab_args a;
        CHECK(lab_args_defaults(m, &a) == 0 && lab_run(&a, &r) == 0);
        graphdefaults();
        cleardevice();
        m->draw(&a, &r);
        /* Right of x = 700 (the animation's first frame: its road, below y = 500). */
        int anim = !strcmp(m->name, "animation"), lit = 0;
        for (int y = anim ? 500 : 40; y < (anim ? 780 : 560); y++)
            for (int x = 700; x < 1280; x++)
                lit += getpixel(x, y) != BLACK;
        CHECK_MSG(lit > 100, "%s at %s: only %d pixels right of x = 700", m->name, size, lit);
        lab_result_free(&r);
    }
    closegraph();
    unsetenv("BGI_SIZE");
}

/* transform2d --op scale --sx 3 --sy 3: the scaled object stays on the
 * canvas, clear of the band and the caption, and the view says it zoomed out. */
static void scaled_object_fits(void)
{
    char size[32], err[128];
    open_canvas(0, size, sizeof size);
    const struct lab_module *m = lab_find("transform2d");
    struct lab_args a;
    struct lab_result r;
    CHECK(lab_args_defaults(m, &a) == 0 && lab_args_set(&a, "op", "scale", err, sizeof err) == 0 &&
          lab_args_set(&a, "sx", "3", err, sizeof err) == 0 && lab_args_set(&a, "sy", "3", err, sizeof err) == 0);
    CHECK(lab_run(&a, &r) == 0);
    cleardevice();
    m->draw(&a, &r);
    int u = sizes[0][2], fw = getmaxx() + 1, fh = getmaxy() + 1, top = 18 * u + 2, lh = 10 * u;
    int bottom = fh - 12 * u, band = bottom;
    for (int y = bottom - 1; y > top; y--) /* the band starts at the first all-black row above it */
        for (int x = 0; x < fw; x++)
            if (getpixel(x, y) == YELLOW)
                band = y;
    int x0 = fw, x1 = -1, y0 = fh, y1 = -1, grey_top = 0;
    for (int y = 0; y < fh; y++)
        for (int x = 0; x < fw; x++) {
            if (y < top + 2 * lh && getpixel(x, y) == LIGHTGRAY)
                grey_top++;
            if (getpixel(x, y) == YELLOW && y < band - 2 * lh) {
                if (x < x0) x0 = x;
                if (x > x1) x1 = x;
                if (y < y0) y0 = y;
                if (y > y1) y1 = y;
            }
        }
    CHECK_MSG(x0 > 0 && x1 < fw - 1 && y0 > top, "scaled object at %d,%d..%d,%d", x0, y0, x1, y1);
    CHECK_MSG(grey_top > 20, "no 'zoomed out' under the caption");
    lab_result_free(&r);
    closegraph();
    unsetenv("BGI_SIZE");
}

/* The fish's dorsal fin (light blue) touches its body (light cyan). */
static void fish_fin(void)
{
    char size[32];
    open_canvas(0, size, sizeof size);
    struct lab_result r;
    struct lab_args a;
    char err[128];
    const struct lab_module *m = lab_find("figures");
    CHECK(lab_args_defaults(m, &a) == 0 && lab_args_set(&a, "figure", "fish", err, sizeof err) == 0);
    CHECK(lab_run(&a, &r) == 0);
    cleardevice();
    m->draw(&a, &r);
    int touching = 0;
    for (int y = 1; y < getmaxy(); y++)
        for (int x = 1; x < getmaxx(); x++)
            if (getpixel(x, y) == LIGHTBLUE)
                for (int dy = -1; dy <= 1; dy++)
                    for (int dx = -1; dx <= 1; dx++)
                        touching += getpixel(x + dx, y + dy) == LIGHTCYAN;
    CHECK_MSG(touching > 0, "the fin floats above the body");
    lab_result_free(&r);
    closegraph();
    unsetenv("BGI_SIZE");
}

int main(void)
{
    setenv("BGI_BACKEND", "memory", 1);
    named_defects_shown();
    fish_fin();
    scenes_use_the_canvas();
    scaled_object_fits();
    return check_done("test_views_shown");
}
