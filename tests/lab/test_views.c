/*
 * test_views.c - the grid view's layout at 640x480, 1280x800 and 1920x1080:
 * nothing in the trace panel is cut (every cell and every word of what is
 * shown appears whole, every line fits the panel and the canvas), the panel
 * and the grid do not overlap, the current row is above the footer, the
 * right row is highlighted, the two regions of an ellipse carry their own
 * notes, large shapes fit, axis labels never run together; and the same
 * views rendered on the memory backend. These look at the layout's own
 * record (struct lab_view); test_views_shown.c asserts the named defects
 * on the rendered screen through interfaces older than the layout.
 */
#include <barebgi.h>
#include <graphics.h>
#include <math.h>

#include "canvas.h"
#include "check.h"
#include "views.h"

static const int sizes[3][3] = { { 640, 480, 1 }, { 1280, 800, 2 }, { 1920, 1080, 2 } };

/* Does some panel line of v hold word whole (not as part of a longer token)? */
static int panel_has(const struct lab_view *v, const char *word, int only_current)
{
    size_t n = strlen(word);
    for (int i = 0; i < v->n; i++) {
        if (only_current && v->line[i].color != YELLOW)
            continue;
        for (const char *s = v->line[i].text; (s = strstr(s, word)) != NULL; s++) {
            int before = s == v->line[i].text || s[-1] == ' ';
            int after = s[n] == '\0' || s[n] == ' ';
            if (before && after)
                return 1;
        }
    }
    return 0;
}

/* Every cell of a table line (cells hold blanks: each is looked for as a
 * whole), or every blank-separated word of a note, appears whole in the panel. */
static int words_shown(const struct lab_view *v, const struct lab_line *l, int only_current, char *missing,
                       size_t len)
{
    char buf[1024];
    const char *text = l->text, *seps = l->kind == LAB_NOTE ? " " : "|";
    snprintf(buf, sizeof buf, "%s", text);
    for (char *w = strtok(buf, seps); w; w = strtok(NULL, seps)) {
        while (*w == ' ')
            w++;
        for (size_t e = strlen(w); e > 0 && w[e - 1] == ' '; e--)
            w[e - 1] = '\0';
        if (!*w)
            continue;
        if (!panel_has(v, w, only_current)) {
            snprintf(missing, len, "%s", w);
            return 0;
        }
    }
    return 1;
}

static void check_layout(const char *what, const struct lab_view *v, const struct lab_result *r, int step)
{
    const struct lab_frame *f = &v->f;
    /* Lines fit the panel, the panel fits the canvas, nothing under the footer. */
    CHECK_MSG(v->panel_l >= 0 && v->panel_r <= f->w, "%s: panel %d..%d on a %d wide canvas", what,
              v->panel_l, v->panel_r, f->w);
    CHECK_MSG(v->grid_r < v->panel_l, "%s: grid right %d, panel left %d", what, v->grid_r, v->panel_l);
    CHECK_MSG(v->grid_l > 0 && v->grid_t >= f->top && v->grid_b + f->lh <= f->bottom,
              "%s: grid %d,%d..%d,%d outside the frame", what, v->grid_l, v->grid_t, v->grid_r, v->grid_b);
    for (int i = 0; i < v->n; i++) {
        int len = (int)strlen(v->line[i].text);
        CHECK_MSG(len <= v->chars && v->line[i].x + len * f->cw <= f->w,
                  "%s: line '%s' (%d chars) wider than the panel (%d)", what, v->line[i].text, len, v->chars);
        CHECK_MSG(v->line[i].y >= v->panel_t && v->line[i].y + f->lh <= f->bottom,
                  "%s: line '%s' at y %d outside %d..%d", what, v->line[i].text, v->line[i].y, v->panel_t,
                  f->bottom);
    }
    /* The current step's row is shown (yellow), whole. */
    int cur = -1;
    for (int i = 0; i < r->trace.n; i++)
        if (r->trace.lines[i].step == step)
            cur = i;
    char miss[256];
    if (cur >= 0) {
        CHECK_MSG(v->current >= 0, "%s: step %d has no current line", what, step);
        CHECK_MSG(words_shown(v, &r->trace.lines[cur], 1, miss, sizeof miss),
                  "%s: step %d: '%s' of '%s' is not shown whole", what, step, miss, r->trace.lines[cur].text);
    }
    /* Nothing scrolled away: every line up to the current one is shown whole. */
    if (v->hidden_above == 0)
        for (int i = 0; i <= cur; i++)
            CHECK_MSG(words_shown(v, &r->trace.lines[i], 0, miss, sizeof miss),
                      "%s: step %d: '%s' of '%s' is cut", what, step, miss, r->trace.lines[i].text);
}

static struct lab_view view;

static void layout(const char *name, const struct lab_result *r, int wi, int step)
{
    struct lab_frame f;
    lab_frame_of(&f, sizes[wi][0], sizes[wi][1], sizes[wi][2]);
    lab_view_layout(&view, &f, lab_find(name), r, step, NULL, NULL);
}

static void every_step(const char *name, const char *p1, const char *p2)
{
    struct lab_result r;
    CHECK(run_module(&r, name, p1, p2, NULL) == 0);
    int n = lab_grid_steps(&r);
    for (int wi = 0; wi < 3; wi++)
        for (int k = 0; k < n; k++) {
            char what[128];
            snprintf(what, sizeof what, "%s %s %s at %dx%d", name, p1 ? p1 : "", p2 ? p2 : "",
                     sizes[wi][0], sizes[wi][1]);
            layout(name, &r, wi, k);
            check_layout(what, &view, &r, k);
        }
    lab_result_free(&r);
}

static void nothing_cut(void)
{
    every_step("dda-line", NULL, NULL);
    every_step("dda-line", "x2=-13", "y2=5");
    every_step("bresenham-line", NULL, NULL);
    every_step("bresenham-line", "x2=40", "y2=-7");
    every_step("line-slope", NULL, NULL);
    every_step("midpoint-circle", NULL, NULL);
    every_step("bresenham-circle", NULL, NULL);
    every_step("polar-circle", NULL, NULL);
    every_step("dda-circle", NULL, NULL);
    every_step("midpoint-ellipse", NULL, NULL);
    every_step("bresenham-ellipse", "rx=13", "ry=4");
    every_step("scanline-fill", NULL, NULL);
    every_step("seed-fill", NULL, NULL);
    every_step("midpoint-circle", "r=60", NULL);
}

/* The defects the issue names, one by one. */
static void named_defects(void)
{
    struct lab_result r;
    /* Scan-line fill at step 3 fills y = 5: its row is the current one (not
     * the edge table's DE), and 1/m is shown whole. */
    CHECK(run_module(&r, "scanline-fill", NULL) == 0);
    layout("scanline-fill", &r, 0, 3);
    CHECK(view.current >= 0 && strncmp(view.line[view.current].text, " 5  ", 4) == 0);
    CHECK(panel_has(&view, "-0.4444", 0) && panel_has(&view, "-1.2500", 0) && panel_has(&view, "0.5000", 0));
    CHECK(!panel_has(&view, "-0", 0) && !panel_has(&view, "-1", 0));
    for (int i = 0; i < view.n; i++)
        CHECK_MSG(view.line[i].color != YELLOW || i == view.current, "yellow: %s", view.line[i].text);
    /* At the last step the table ends at the last scan line, y = 13. */
    layout("scanline-fill", &r, 0, lab_grid_steps(&r) - 1);
    CHECK(view.current >= 0 && strncmp(view.line[view.current].text, "13  ", 4) == 0);
    lab_result_free(&r);

    /* Ellipse: region 2's rows come under the "Region 2 from" note. */
    const char *ell[2] = { "midpoint-ellipse", "bresenham-ellipse" };
    for (int e = 0; e < 2; e++) {
        CHECK(run_module(&r, ell[e], NULL) == 0);
        layout(ell[e], &r, 0, 3);
        int r2_early = 0;
        for (int i = 0; i < view.n; i++)
            r2_early |= strstr(view.line[i].text, "Region 2") != NULL;
        CHECK(!r2_early && !strncmp(view.line[0].text, "Region 1", 8));
        layout(ell[e], &r, 0, 8);
        int r1 = -1, r2 = -1;
        for (int i = 0; i < view.n; i++) {
            if (!strncmp(view.line[i].text, "Region 1", 8))
                r1 = i;
            if (!strncmp(view.line[i].text, "Region 2 from (7,3)", 19))
                r2 = i;
        }
        CHECK_MSG(r1 >= 0 && r2 > r1 && view.current > r2, "%s: region 1 at %d, 2 at %d, current %d",
                  ell[e], r1, r2, view.current);
        lab_result_free(&r);
    }

    /* DDA circle's last step (101 of 101) sits above the footer, at every size. */
    CHECK(run_module(&r, "dda-circle", NULL) == 0);
    for (int wi = 0; wi < 3; wi++) {
        layout("dda-circle", &r, wi, lab_grid_steps(&r) - 1);
        CHECK(view.current >= 0 && view.line[view.current].y + view.f.lh <= view.f.bottom);
        CHECK(panel_has(&view, "plot", 0) && panel_has(&view, "y", 0));
    }
    lab_result_free(&r);

    /* Bresenham's increment rules are shown whole. */
    CHECK(run_module(&r, "bresenham-line", NULL) == 0);
    layout("bresenham-line", &r, 0, 0);
    CHECK(panel_has(&view, "add", 0) && panel_has(&view, "-2", 0) && panel_has(&view, "6;", 0));
    char miss[64];
    struct lab_line rule = { LAB_NOTE, "p < 0: add 6; p >= 0: add -2 and step x", -1 };
    CHECK(words_shown(&view, &rule, 0, miss, sizeof miss));
    CHECK(panel_has(&view, "(1,1)", 1)); /* the pixel chosen next */
    lab_result_free(&r);

    /* A circle much larger than the grid: zoomed out, inside the grid, clear of the panel. */
    CHECK(run_module(&r, "bresenham-circle", "r=200", "xc=5", "yc=-3", NULL) == 0);
    for (int wi = 0; wi < 3; wi++) {
        layout("bresenham-circle", &r, wi, lab_grid_steps(&r) - 1);
        check_layout("bresenham-circle r 200", &view, &r, lab_grid_steps(&r) - 1);
        int x0 = view.ox + (int)floor((205 - view.minx) * view.cell);
        int x1 = view.ox + (int)floor((-195 - view.minx) * view.cell);
        int y0 = view.oy + (int)floor((view.maxy - 197) * view.cell);
        int y1 = view.oy + (int)floor((view.maxy + 203) * view.cell);
        CHECK_MSG(x1 >= view.grid_l && x0 < view.grid_r && y0 >= view.grid_t && y1 < view.grid_b,
                  "circle x %d..%d y %d..%d, grid %d,%d..%d,%d", x1, x0, y0, y1, view.grid_l, view.grid_t,
                  view.grid_r, view.grid_b);
    }
    lab_result_free(&r);

    /* A long line: labels far enough apart not to run together. */
    CHECK(run_module(&r, "bresenham-line", "x2=3000", "y2=1000", NULL) == 0);
    for (int wi = 0; wi < 3; wi++) {
        layout("bresenham-line", &r, wi, 5);
        CHECK(view.cell < 1);
        CHECK_MSG(view.label_every * view.cell >= 5 * view.f.cw, "labels every %d at %g", view.label_every,
                  view.cell);
        CHECK(view.label_every_y * view.cell >= view.f.lh);
    }
    lab_result_free(&r);
}

/* Opens the memory backend at sizes[wi] ("WxH" into size). */
static void open_canvas(int wi, char *size, size_t len)
{
    open_canvas_at(sizes[wi][0], sizes[wi][1], size, len);
}

/* Rendered on the memory backend: labels under the margin columns, the
 * current row drawn in yellow above the footer. */
static void rendered(void)
{
    for (int wi = 0; wi < 3; wi++) {
        char size[32];
        open_canvas(wi, size, sizeof size);
        struct lab_result r;
        CHECK(run_module(&r, "bresenham-line", NULL) == 0);
        cleardevice();
        lab_grid_draw(lab_find("bresenham-line"), &r, 4, NULL, NULL);
        struct lab_frame f;
        lab_frame_current(&f);
        layout("bresenham-line", &r, wi, 4);
        CHECK(f.scale == sizes[wi][2] && view.label_every == 1);
        /* Something is written under the margin columns x = -1 and x = 4, and
         * left of the margin rows y = -1 and y = 5. */
        for (int x = -1; x <= 4; x += 5) {
            int cx = view.ox + (int)((x - view.minx) * view.cell), lit = 0;
            for (int px = cx; px < cx + (int)view.cell; px++)
                for (int py = view.grid_b + 1; py < view.grid_b + f.lh + 4 * f.scale; py++)
                    lit += getpixel(px, py) == LIGHTGRAY;
            CHECK_MSG(lit > 0, "%s: no label under column %d", size, x);
        }
        for (int y = -1; y <= 5; y += 6) {
            int cy = view.oy + (int)((view.maxy - y) * view.cell), lit = 0;
            for (int py = cy; py < cy + (int)view.cell; py++)
                for (int px = 0; px < view.grid_l; px++)
                    lit += getpixel(px, py) == LIGHTGRAY;
            CHECK_MSG(lit > 0, "%s: no label left of row %d", size, y);
        }
        /* The current row is yellow text, inside the panel, above the footer. */
        int yellow = 0, below = 0;
        for (int py = f.top; py < f.h; py++)
            for (int px = view.panel_l; px < f.w; px++)
                if (getpixel(px, py) == YELLOW)
                    *(py < f.bottom ? &yellow : &below) += 1;
        CHECK(yellow > 0 && below == 0);
        lab_result_free(&r);
        closegraph();
    }
    unsetenv("BGI_SIZE");
}

/* Every experiment steps, or has nothing to step (and so refuses --step);
 * a step view names that step's values in yellow above the footer. */
static void every_experiment_steps(void)
{
    static const char *const still[] = { "fill-styles", "color-models", "animation", "image-ops", NULL };
    for (int wi = 0; wi < 3; wi += 2) {
        char size[32];
        open_canvas(wi, size, sizeof size);
        struct lab_frame f;
        lab_frame_current(&f);
        for (int i = 0; i < lab_module_count(); i++) {
            const struct lab_module *m = lab_module_at(i);
            struct lab_result r;
            CHECK(run_module(&r, m->name, NULL) == 0);
            int n = lab_steps(m, &r), is_still = 0;
            for (int j = 0; still[j]; j++)
                is_still |= !strcmp(still[j], m->name);
            CHECK_MSG(is_still ? n == 0 : n > 1 || (n == 1 && m->draw_step), "%s: %d steps", m->name, n);
            for (int k = 0; k < n && m->draw_step; k++) {
                struct lab_args a;
                lab_args_defaults(m, &a);
                graphdefaults();
                cleardevice();
                m->draw_step(&a, &r, k);
                int yellow = 0;
                for (int y = f.bottom - 3 * f.lh; y < f.bottom; y++)
                    for (int x = 0; x < f.w; x++)
                        yellow += getpixel(x, y) == YELLOW;
                CHECK_MSG(yellow > 0, "%s at %s: step %d names nothing above the footer", m->name, size, k);
            }
            lab_result_free(&r);
        }
        closegraph();
    }
    unsetenv("BGI_SIZE");
    struct lab_result r;
    /* Cohen-Sutherland's first iteration is P1 0101 moved to the bottom edge;
     * Liang-Barsky's second step is the right edge, u2 = 0.8125. */
    CHECK(run_module(&r, "cohen-sutherland", NULL) == 0);
    CHECK(lab_steps(lab_find("cohen-sutherland"), &r) == 4);
    for (int i = 0; i < r.trace.n; i++)
        if (r.trace.lines[i].kind == LAB_ROW && r.trace.lines[i].step == 0)
            CHECK(strstr(r.trace.lines[i].text, "|0101|") && strstr(r.trace.lines[i].text, "meets bottom"));
    lab_result_free(&r);
    CHECK(run_module(&r, "liang-barsky", NULL) == 0);
    for (int i = 0; i < r.trace.n; i++)
        if (r.trace.lines[i].kind == LAB_ROW && r.trace.lines[i].step == 1)
            CHECK(strstr(r.trace.lines[i].text, "right") && strstr(r.trace.lines[i].text, "0.8125"));
    lab_result_free(&r);
    /* transform2d's rotation about a pivot: T(-p), R, T(p), then M. */
    CHECK(run_module(&r, "transform2d", NULL) == 0);
    CHECK(lab_steps(lab_find("transform2d"), &r) == 4);
    lab_result_free(&r);
    CHECK(run_module(&r, "transform3d", NULL) == 0);
    CHECK(lab_steps(lab_find("transform3d"), &r) == 7); /* S Rx Ry Rz T, M, projection */
    lab_result_free(&r);
}

/* Seed fill: no grey cells beside the picture, the island not in the step marker's red. */
static void seed_fill_colours(void)
{
    struct lab_result r;
    CHECK(run_module(&r, "seed-fill", NULL) == 0);
    int island = 0;
    for (int i = 0; i < r.pixels.n; i++) {
        CHECK_MSG(r.pixels.p[i].color != DARKGRAY && r.pixels.p[i].color != LIGHTRED, "pixel (%d,%d) colour %d",
                  r.pixels.p[i].x, r.pixels.p[i].y, r.pixels.p[i].color);
        island += r.pixels.p[i].color == LIGHTMAGENTA;
    }
    CHECK(island == 4);
    CHECK(r.extent_set && r.extent_x1 == 21 && r.extent_y1 == 15);
    lab_result_free(&r);
}

int main(void)
{
    setenv("BGI_BACKEND", "memory", 1);
    nothing_cut();
    named_defects();
    rendered();
    every_experiment_steps();
    seed_fill_colours();
    return check_done("test_views");
}
