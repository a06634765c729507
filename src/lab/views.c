/*
 * views.c - the pixel grid view: what a student draws on squared paper.
 * Each cell is one pixel of the algorithm's coordinates, the ideal curve is
 * drawn through the cell centres, chosen pixels are filled; beside the grid
 * the trace table up to the current step.
 *
 * The layout is computed first (lab_view_layout, a function of the canvas
 * size and text scale only) and then drawn, so tests can check it: the
 * panel is as wide as the text it must hold (columns sized to their widest
 * cell, notes wrapped at word boundaries, a row too wide for the panel
 * broken between cells, never inside one), the grid takes the rest of the
 * width, zooming out below one screen pixel per pixel when the shape is
 * large, and a long table scrolls so the current row stays above the footer.
 */
#include <graphics.h>
#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "views.h"

#define MAX_COLS 16
#define CELL_MAX 40 /* screen pixels per lab pixel at text scale 1 */

static int text_scale_override;

void lab_set_text_scale(int scale)
{
    text_scale_override = scale > 0 ? scale : 0;
}

int lab_text_scale(int w, int h)
{
    if (text_scale_override)
        return text_scale_override;
    int s = w / 640 < h / 400 ? w / 640 : h / 400;
    return s < 1 ? 1 : s > 4 ? 4 : s;
}

void lab_frame_of(struct lab_frame *f, int w, int h, int scale)
{
    if (scale < 1)
        scale = 1;
    f->w = w;
    f->h = h;
    f->scale = scale;
    f->cw = 8 * scale;
    f->lh = 10 * scale;
    f->top = 18 * scale + 2; /* lab_caption's bar ends at 18 * scale */
    f->footer_h = 12 * scale;
    f->bottom = h - f->footer_h;
}

void lab_frame_current(struct lab_frame *f)
{
    int w = getmaxx() + 1, h = getmaxy() + 1;
    lab_frame_of(f, w, h, lab_text_scale(w, h));
}

/* ---- pixel sets ---- */

int lab_grid_steps(const struct lab_result *r)
{
    int n = 0;
    for (int i = 0; i < r->pixels.n; i++)
        if (r->pixels.p[i].step + 1 > n)
            n = r->pixels.p[i].step + 1;
    return n;
}

static int has_pixel(const struct lab_result *r, int x, int y)
{
    for (int i = 0; i < r->pixels.n; i++)
        if (r->pixels.p[i].x == x && r->pixels.p[i].y == y)
            return 1;
    return 0;
}

/* Pixel i of r is the first plot of its position. */
static int first_plot(const struct lab_result *r, int i)
{
    for (int j = 0; j < i; j++)
        if (r->pixels.p[j].x == r->pixels.p[i].x && r->pixels.p[j].y == r->pixels.p[i].y)
            return 0;
    return 1;
}

int lab_distinct_pixels(const struct lab_result *r)
{
    int n = 0;
    for (int i = 0; i < r->pixels.n; i++)
        n += first_plot(r, i);
    return n;
}

int lab_compare_count(const struct lab_result *a, const struct lab_result *b)
{
    int n = 0;
    for (int i = 0; i < a->pixels.n; i++)
        if (first_plot(a, i) && !has_pixel(b, a->pixels.p[i].x, a->pixels.p[i].y))
            n++;
    for (int i = 0; i < b->pixels.n; i++)
        if (first_plot(b, i) && !has_pixel(a, b->pixels.p[i].x, b->pixels.p[i].y))
            n++;
    return n;
}

/* ---- the panel's text ---- */

/* One line of text before it is placed. */
struct text_line {
    char text[LAB_PANEL_TEXT];
    int color;
    int src;    /* trace line it comes from, -1 for none */
    int header; /* a table header (kept on top when the table scrolls) */
};

struct text_list {
    int n, cap;
    struct text_line *l;
};

static struct text_line *text_add(struct text_list *t, const char *s, size_t len, int color, int src)
{
    if (t->n == t->cap) {
        int cap = t->cap ? 2 * t->cap : 64;
        struct text_line *l = realloc(t->l, (size_t)cap * sizeof *l);
        if (!l)
            return NULL;
        t->l = l;
        t->cap = cap;
    }
    struct text_line *l = &t->l[t->n++];
    if (len >= sizeof l->text)
        len = sizeof l->text - 1;
    memcpy(l->text, s, len);
    l->text[len] = '\0';
    l->color = color;
    l->src = src;
    l->header = 0;
    return l;
}

/* Adds text wrapped at word boundaries into lines of at most cols characters
 * (lab_wrap_cut: never inside a formula; a word longer than that is broken,
 * the only way it can fit). */
static void text_wrap(struct text_list *t, const char *s, int cols, int color, int src)
{
    if (!*s) {
        text_add(t, "", 0, color, src);
        return;
    }
    while (*s) {
        int next, n = lab_wrap_cut(s, cols, &next);
        text_add(t, s, (size_t)n, color, src);
        s += next;
    }
}

struct table {
    int ncols;
    int width[MAX_COLS];
    int left[MAX_COLS]; /* words: aligned left */
};

#define SEP 2 /* blanks between cells (cells may hold blanks themselves) */

static int count_cells(const char *text)
{
    int n = 1;
    for (const char *s = text; *s; s++)
        n += *s == '|';
    return n > MAX_COLS ? MAX_COLS : n;
}

static void table_measure(const struct lab_trace *t, int header, struct table *tb)
{
    memset(tb, 0, sizeof *tb);
    char cell[LAB_PANEL_TEXT];
    for (int i = header; i < t->n && (i == header || t->lines[i].kind == LAB_ROW); i++) {
        int n = count_cells(t->lines[i].text);
        if (n > tb->ncols)
            tb->ncols = n;
        for (int c = 0; c < n; c++) {
            lab_trace_cell_of(t->lines[i].text, c, cell, sizeof cell);
            if ((int)strlen(cell) > tb->width[c])
                tb->width[c] = (int)strlen(cell);
        }
    }
    for (int c = 0; c < tb->ncols; c++)
        tb->left[c] = lab_trace_text_column(t, header, c);
}

static int table_width(const struct table *tb)
{
    int w = 0;
    for (int c = 0; c < tb->ncols; c++)
        w += tb->width[c] + (c ? SEP : 0);
    return w;
}

/* A row with its cells aligned; broken between cells into lines of at most
 * cols characters (continuation lines indented by SEP). */
static void table_row(struct text_list *out, const struct table *tb, const char *text, int cols,
                      int color, int src)
{
    char line[LAB_PANEL_TEXT], cell[LAB_PANEL_TEXT];
    int w = 0, n = count_cells(text);
    for (int c = 0; c < n; c++) {
        lab_trace_cell_of(text, c, cell, sizeof cell);
        int cwid = tb->width[c];
        if (w > 0 && w + SEP + cwid > cols) {
            text_add(out, line, (size_t)w, color, src);
            w = snprintf(line, sizeof line, "%*s", SEP, "");
        } else if (w > 0)
            w += snprintf(line + w, sizeof line - (size_t)w, "%*s", SEP, "");
        if (w >= (int)sizeof line - 1)
            break;
        w += snprintf(line + w, sizeof line - (size_t)w, "%*s", tb->left[c] ? -cwid : cwid, cell);
        if (w >= (int)sizeof line)
            w = (int)sizeof line - 1;
    }
    while (w > 0 && line[w - 1] == ' ')
        w--;
    text_add(out, line, (size_t)w, color, src);
}

/* The widest table row and the longest note of the whole trace (all steps, so
 * the layout does not jump while stepping). */
static void trace_measure(const struct lab_trace *t, int *table_w, int *note_w)
{
    *table_w = *note_w = 0;
    for (int i = 0; i < t->n; i++)
        if (t->lines[i].kind == LAB_HEADER) {
            struct table tb;
            table_measure(t, i, &tb);
            if (table_width(&tb) > *table_w)
                *table_w = table_width(&tb);
        } else if (t->lines[i].kind == LAB_NOTE && (int)strlen(t->lines[i].text) > *note_w)
            *note_w = (int)strlen(t->lines[i].text);
}

/* The last line of the trace shown at step upto (all of it at the last step). */
static int trace_limit(const struct lab_result *r, int upto, int *cur)
{
    const struct lab_trace *t = &r->trace;
    int steps = lab_trace_steps(t), gs = lab_grid_steps(r);
    if (gs > steps)
        steps = gs;
    *cur = -1;
    for (int i = 0; i < t->n; i++)
        if (t->lines[i].step == upto)
            *cur = i;
    if (upto >= steps - 1)
        return t->n - 1;
    if (*cur >= 0)
        return *cur;
    int i = 0;
    while (i < t->n && t->lines[i].step <= upto)
        i++;
    return i - 1;
}

static void panel_text(struct text_list *out, const struct lab_result *r, int upto, int cols)
{
    const struct lab_trace *t = &r->trace;
    int cur, limit = trace_limit(r, upto, &cur);
    struct table tb = { 0 };
    for (int i = 0; i <= limit; i++) {
        const struct lab_line *l = &t->lines[i];
        int now = l->step == upto && l->step >= 0;
        if (l->kind == LAB_NOTE)
            text_wrap(out, l->text, cols, now ? YELLOW : LIGHTGRAY, i);
        else if (l->kind == LAB_HEADER) {
            table_measure(t, i, &tb);
            int first = out->n;
            table_row(out, &tb, l->text, cols, WHITE, i);
            for (int k = first; k < out->n; k++)
                out->l[k].header = 1;
        } else
            table_row(out, &tb, l->text, cols, now ? YELLOW : LIGHTGRAY, i);
    }
}

static void compare_text(struct text_list *out, const struct lab_module *m, const struct lab_result *r,
                         const struct lab_module *om, const struct lab_result *other, int cols)
{
    char buf[LAB_PANEL_TEXT];
    snprintf(buf, sizeof buf, "only %s", m->name);
    text_wrap(out, buf, cols, LIGHTBLUE, -1);
    snprintf(buf, sizeof buf, "only %s", om ? om->name : "other");
    text_wrap(out, buf, cols, LIGHTRED, -1);
    text_wrap(out, "both", cols, GREEN, -1);
    text_add(out, "", 0, WHITE, -1);
    snprintf(buf, sizeof buf, "%s: %d pixels", m->name, lab_distinct_pixels(r));
    text_wrap(out, buf, cols, WHITE, -1);
    snprintf(buf, sizeof buf, "%s: %d pixels", om ? om->name : "other", lab_distinct_pixels(other));
    text_wrap(out, buf, cols, WHITE, -1);
    snprintf(buf, sizeof buf, "%d pixels differ", lab_compare_count(r, other));
    text_wrap(out, buf, cols, WHITE, -1);
}

/* ---- layout ---- */

static void bounds(struct lab_view *v, const struct lab_result *r, const struct lab_result *o)
{
    v->minx = v->miny = INT_MAX;
    v->maxx = v->maxy = INT_MIN;
    for (int k = 0; k < 2; k++) {
        const struct lab_result *s = k ? o : r;
        for (int i = 0; s && i < s->pixels.n; i++) {
            const struct lab_pixel *p = &s->pixels.p[i];
            if (p->x < v->minx) v->minx = p->x;
            if (p->x > v->maxx) v->maxx = p->x;
            if (p->y < v->miny) v->miny = p->y;
            if (p->y > v->maxy) v->maxy = p->y;
        }
    }
    if (r->extent_set) {
        if (r->extent_x0 < v->minx) v->minx = r->extent_x0;
        if (r->extent_x1 > v->maxx) v->maxx = r->extent_x1;
        if (r->extent_y0 < v->miny) v->miny = r->extent_y0;
        if (r->extent_y1 > v->maxy) v->maxy = r->extent_y1;
    }
    if (v->minx > v->maxx)
        v->minx = v->miny = v->maxx = v->maxy = 0;
}

static int digits(long long v)
{
    char buf[32];
    return snprintf(buf, sizeof buf, "%lld", v);
}

/* The first of 1, 2, 5, 10, 20, 50, ... at least need/cell cells apart. */
static int label_step(double cell, int need)
{
    for (long long e = 1; e < 100000000; e *= 10)
        for (int m = 1; m <= 5; m += m == 2 ? 3 : 1) {
            long long s = e * m;
            if (s * cell >= need)
                return (int)s;
        }
    return 100000000;
}

/* A panel width: want, at most most (but at least least), and no wider than a line. */
static int panel_chars(int want, int least, int most)
{
    if (want > most)
        want = most;
    if (want < least)
        want = least;
    return want < LAB_PANEL_TEXT - 1 ? want : LAB_PANEL_TEXT - 1;
}

/* Places the lines of tl in v's panel rectangle; when they do not fit, the
 * current (last yellow) line stays in view, about two thirds down, with its
 * table's header on top. */
static void panel_place(struct lab_view *v, const struct text_list *t)
{
    const struct lab_frame *f = &v->f;
    const struct text_list tl = *t;
    int cur = -1;
    for (int i = 0; i < tl.n; i++)
        if (tl.l[i].color == YELLOW)
            cur = i;
    int room = (v->panel_b - v->panel_t) / f->lh;
    if (room > LAB_PANEL_LINES)
        room = LAB_PANEL_LINES;
    if (room < 1)
        return;
    int s = 0, e = tl.n, sticky = -1;
    if (tl.n > room) {
        int c = cur >= 0 ? cur : tl.n - 1;
        e = c + 1 + (room - 1) / 3;
        if (e > tl.n)
            e = tl.n;
        s = e - room > 0 ? e - room : 0;
        int h = -1;
        for (int i = c; i >= 0 && h < 0; i--)
            if (tl.l[i].header)
                h = i;
        if (h >= 0 && h < s && room > 1) {
            sticky = h;
            s++;
        }
        if (e > s + room - (sticky >= 0))
            e = s + room - (sticky >= 0);
    }
    int y = v->panel_t;
    v->hidden_above = 0;
    for (int i = 0; i < s; i++)
        v->hidden_above += i != sticky;
    for (int pass = 0; pass < 2; pass++)
        for (int i = pass ? s : sticky; i >= 0 && i < (pass ? e : sticky + 1); i++) {
            if (v->n >= LAB_PANEL_LINES)
                break;
            struct lab_panel_line *pl = &v->line[v->n];
            pl->x = v->panel_l;
            pl->y = y;
            pl->color = tl.l[i].color;
            snprintf(pl->text, sizeof pl->text, "%s", tl.l[i].text);
            if (i == cur)
                v->current = v->n;
            v->n++;
            y += f->lh;
            if (pass == 0)
                break;
        }
}

void lab_view_layout(struct lab_view *v, const struct lab_frame *f, const struct lab_module *m,
                     const struct lab_result *r, int upto, const struct lab_module *om,
                     const struct lab_result *other)
{
    memset(v, 0, sizeof *v);
    v->f = *f;
    v->current = -1;
    const int margin = 8 * f->scale;
    /* Panel width: the widest table row; notes wrap, but up to 45% of the
     * width they may make it wider; the grid keeps at least a third. */
    int table_w = 24, note_w = 0;
    if (!other)
        trace_measure(&r->trace, &table_w, &note_w);
    else { /* the legend: "NAME: 1234 pixels" */
        int a = (int)strlen(m->name), b = om ? (int)strlen(om->name) : 5;
        table_w = (a > b ? a : b) + 14;
    }
    int soft = f->w * 45 / 100 / f->cw, hard = (f->w - f->w / 3 - 2 * margin) / f->cw;
    int chars = table_w;
    if (note_w > chars)
        chars = note_w < soft ? note_w : (soft > chars ? soft : chars);
    v->chars = chars = panel_chars(chars, 16, hard);
    v->panel_r = f->w - margin;
    v->panel_l = v->panel_r - chars * f->cw;
    v->panel_t = f->top + 4 * f->scale;
    v->panel_b = f->bottom - 2 * f->scale;

    /* The grid: the pixels' extent and one margin cell around it, as large
     * as fits left of the panel, with room for the labels. */
    bounds(v, r, other);
    long long wc = (long long)v->maxx - v->minx + 3, hc = (long long)v->maxy - v->miny + 3;
    int ylab = digits(v->miny - 1) > digits((long long)v->maxy + 1) ? digits(v->miny - 1)
                                                                      : digits((long long)v->maxy + 1);
    int gl = margin + (ylab + 1) * f->cw, gr = v->panel_l - 2 * f->cw;
    int gt = v->panel_t + f->lh + f->lh / 2, gb = f->bottom - f->lh - 4 * f->scale;
    if (gr < gl + 1)
        gr = gl + 1;
    double aw = gr - gl, ah = gb - gt;
    double cell = aw / (double)wc < ah / (double)hc ? aw / (double)wc : ah / (double)hc;
    if (cell >= 1)
        cell = floor(cell);
    if (cell > CELL_MAX * f->scale)
        cell = CELL_MAX * f->scale;
    v->cell = cell;
    int gw = (int)floor(wc * cell), gh = (int)floor(hc * cell);
    v->grid_l = gl + (int)((aw - gw) / 2);
    v->grid_t = gt + (int)((ah - gh) / 2);
    v->grid_r = v->grid_l + gw;
    v->grid_b = v->grid_t + gh;
    v->ox = v->grid_l + (int)floor(cell);
    v->oy = v->grid_t + (int)floor(cell);
    if (cell < 1) { /* the margin cell is less than a screen pixel */
        v->ox = v->grid_l + 1;
        v->oy = v->grid_t + 1;
    }
    int xlab = digits(v->minx - 1) > digits((long long)v->maxx + 1) ? digits(v->minx - 1)
                                                                      : digits((long long)v->maxx + 1);
    v->label_every = label_step(cell, xlab * f->cw + 4 * f->scale);
    v->label_every_y = label_step(cell, f->lh);

    /* The panel's lines. */
    struct text_list tl = { 0 };
    if (other)
        compare_text(&tl, m, r, om, other, chars);
    else
        panel_text(&tl, r, upto, chars);
    panel_place(v, &tl);
    free(tl.l);
}

void lab_panel_layout(struct lab_view *v, const struct lab_frame *f, const struct lab_result *r, int upto,
                      int l, int t, int rt, int b)
{
    memset(v, 0, sizeof *v);
    v->f = *f;
    v->current = -1;
    int table_w, note_w, room = (rt - l) / f->cw;
    trace_measure(&r->trace, &table_w, &note_w);
    int chars = v->chars = panel_chars(table_w > note_w ? table_w : note_w, 1, room);
    v->panel_l = l;
    v->panel_r = l + chars * f->cw;
    v->panel_t = t;
    v->panel_b = b;
    struct text_list tl = { 0 };
    panel_text(&tl, r, upto, chars);
    panel_place(v, &tl);
    free(tl.l);
}

/* ---- drawing ---- */

static int sx(const struct lab_view *v, long long x) { return v->ox + (int)floor((x - v->minx) * v->cell); }
static int sy(const struct lab_view *v, long long y) { return v->oy + (int)floor((v->maxy - y) * v->cell); }
/* Screen position of a real point (pixel centres at integers). */
static int fx(const struct lab_view *v, double x) { return v->ox + lab_iround((x - v->minx + 0.5) * v->cell); }
static int fy(const struct lab_view *v, double y) { return v->oy + lab_iround((v->maxy - y + 0.5) * v->cell); }
static int cellpx(const struct lab_view *v) { return v->cell >= 1 ? (int)v->cell : 1; }

static void fill_cell(const struct lab_view *v, int x, int y, int color)
{
    int l = sx(v, x), t = sy(v, y), c = cellpx(v);
    setfillstyle(SOLID_FILL, color);
    if (c >= 4)
        bar(l + 1, t + 1, l + c - 1, t + c - 1);
    else
        bar(l, t, l + c - 1, t + c - 1);
}

static void outline_cell(const struct lab_view *v, int x, int y, int color)
{
    int l = sx(v, x), t = sy(v, y), c = cellpx(v);
    setcolor(color);
    if (c >= 6)
        rectangle(l + 2, t + 2, l + c - 2, t + c - 2);
    else /* too small to outline: a ring around it shows where it is */
        rectangle(l - 2, t - 2, l + c + 1, t + c + 1);
}

static long long floor_mul(long long v, int every)
{
    long long q = v / every;
    if (v % every && v < 0)
        q--;
    return q * every;
}

static void draw_lines(const struct lab_view *v)
{
    const struct lab_frame *f = &v->f;
    long long x_lo = (long long)v->minx - 1, x_hi = (long long)v->maxx + 1;
    long long y_lo = (long long)v->miny - 1, y_hi = (long long)v->maxy + 1;
    setcolor(DARKGRAY);
    if (v->cell >= 5) {
        for (long long x = x_lo; x <= x_hi + 1; x++)
            line(sx(v, x), v->grid_t, sx(v, x), v->grid_b);
        for (long long y = y_lo - 1; y <= y_hi; y++)
            line(v->grid_l, sy(v, y), v->grid_r, sy(v, y));
    } else
        rectangle(v->grid_l, v->grid_t, v->grid_r, v->grid_b);
    /* Coordinates along the bottom and left, every label_every cells,
     * margin cells included; ticks when the cells are too small to see. */
    char buf[32];
    int e = v->label_every, ey = v->label_every_y, half = cellpx(v) / 2;
    setcolor(LIGHTGRAY);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f->scale);
    settextjustify(CENTER_TEXT, TOP_TEXT);
    for (long long x = floor_mul(x_hi, e); x >= x_lo; x -= e) {
        snprintf(buf, sizeof buf, "%lld", x);
        int px = sx(v, x) + half;
        outtextxy(px, v->grid_b + 3 * f->scale, buf);
        if (v->cell < 5)
            line(px, v->grid_b, px, v->grid_b + 2 * f->scale);
    }
    settextjustify(RIGHT_TEXT, CENTER_TEXT);
    for (long long y = floor_mul(y_hi, ey); y >= y_lo; y -= ey) {
        snprintf(buf, sizeof buf, "%lld", y);
        int py = sy(v, y) + half;
        outtextxy(v->grid_l - 3 * f->scale, py, buf);
        if (v->cell < 5)
            line(v->grid_l - 2 * f->scale, py, v->grid_l, py);
    }
    settextjustify(LEFT_TEXT, TOP_TEXT);
}

static void draw_ideal(const struct lab_view *v, const struct lab_shape *s)
{
    setcolor(LIGHTCYAN);
    if (s->kind == LAB_SHAPE_LINE) {
        line(fx(v, s->x1), fy(v, s->y1), fx(v, s->x2), fy(v, s->y2));
    } else if (s->kind == LAB_SHAPE_POLYGON) {
        for (int i = 0; i < s->n; i++) {
            int j = (i + 1) % s->n;
            line(fx(v, s->xy[2 * i]), fy(v, s->xy[2 * i + 1]), fx(v, s->xy[2 * j]), fy(v, s->xy[2 * j + 1]));
        }
    } else if (s->kind == LAB_SHAPE_ELLIPSE) {
        int n = 360;
        int px = fx(v, s->cx + s->rx), py = fy(v, s->cy);
        for (int i = 1; i <= n; i++) {
            double t = 2 * M_PI * i / n;
            int qx = fx(v, s->cx + s->rx * cos(t)), qy = fy(v, s->cy + s->ry * sin(t));
            line(px, py, qx, qy);
            px = qx;
            py = qy;
        }
    }
}

static void draw_panel(const struct lab_view *v)
{
    settextstyle(DEFAULT_FONT, HORIZ_DIR, v->f.scale);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    for (int i = 0; i < v->n; i++)
        lab_label(v->line[i].x, v->line[i].y, v->line[i].color, "%s", v->line[i].text);
    if (v->hidden_above > 0) { /* an arrow: there is more above */
        int x = v->panel_l - v->f.cw, y = v->panel_t;
        setcolor(DARKGRAY);
        line(x, y, x, y + v->f.lh);
        line(x - 2 * v->f.scale, y + 2 * v->f.scale, x, y);
        line(x + 2 * v->f.scale, y + 2 * v->f.scale, x, y);
    }
}

void lab_grid_draw(const struct lab_module *m, const struct lab_result *r, int upto,
                   const struct lab_module *om, const struct lab_result *other)
{
    struct lab_frame f;
    lab_frame_current(&f);
    struct lab_view *v = malloc(sizeof *v);
    if (!v)
        return;
    lab_view_layout(v, &f, m, r, upto, om, other);
    lab_caption(m);
    draw_lines(v);
    if (other) {
        for (int i = 0; i < other->pixels.n; i++) {
            const struct lab_pixel *p = &other->pixels.p[i];
            if (!has_pixel(r, p->x, p->y))
                fill_cell(v, p->x, p->y, LIGHTRED);
        }
        for (int i = 0; i < r->pixels.n; i++) {
            const struct lab_pixel *p = &r->pixels.p[i];
            fill_cell(v, p->x, p->y, has_pixel(other, p->x, p->y) ? GREEN : LIGHTBLUE);
        }
        draw_ideal(v, &r->ideal);
    } else {
        for (int i = 0; i < r->pixels.n; i++) {
            const struct lab_pixel *p = &r->pixels.p[i];
            if (p->step < upto)
                fill_cell(v, p->x, p->y, p->color);
        }
        for (int i = 0; i < r->pixels.n; i++) {
            const struct lab_pixel *p = &r->pixels.p[i];
            if (p->step == upto)
                fill_cell(v, p->x, p->y, LIGHTRED);
        }
        draw_ideal(v, &r->ideal);
        for (int i = 0; i < r->pixels.n; i++)
            if (r->pixels.p[i].step == upto)
                outline_cell(v, r->pixels.p[i].x, r->pixels.p[i].y, WHITE);
    }
    if (v->cell < 1) { /* say that one screen pixel shows several of the shape's */
        settextstyle(DEFAULT_FONT, HORIZ_DIR, f.scale);
        lab_label(v->grid_l, v->grid_t - f.lh, LIGHTGRAY, "zoomed out 1:%.2f", 1 / v->cell);
    }
    draw_panel(v);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    free(v);
}

void lab_draw_raster(const struct lab_args *a, const struct lab_result *r)
{
    int n = lab_grid_steps(r);
    lab_grid_draw(a->module, r, n > 0 ? n - 1 : 0, NULL, NULL);
}

/* Step k's trace lines as text: a row as "header value" pairs (so p, q, u1,
 * u2 or the outcodes of that step are named), a note as it is. */
static void step_text(const struct lab_trace *t, int k, struct text_list *out, int cols)
{
    int header = -1, rows = 0;
    for (int i = 0; i < t->n; i++)
        rows += t->lines[i].kind == LAB_ROW && t->lines[i].step == k;
    struct table tb = { 0 };
    for (int i = 0; i < t->n; i++) {
        const struct lab_line *l = &t->lines[i];
        if (l->kind == LAB_HEADER) {
            header = i;
            table_measure(t, i, &tb);
        }
        if (l->step != k)
            continue;
        if (l->kind == LAB_NOTE) {
            text_wrap(out, l->text, cols, YELLOW, i);
            continue;
        }
        if (l->kind == LAB_HEADER && rows > 1) /* several rows: a table */
            table_row(out, &tb, l->text, cols, WHITE, i);
        if (l->kind != LAB_ROW)
            continue;
        if (rows > 1) {
            table_row(out, &tb, l->text, cols, YELLOW, i);
            continue;
        }
        char buf[1024], name[LAB_PANEL_TEXT], cell[LAB_PANEL_TEXT];
        size_t w = 0;
        int n = count_cells(l->text);
        buf[0] = '\0';
        for (int c = 0; c < n && w < sizeof buf; c++) {
            lab_trace_cell_of(l->text, c, cell, sizeof cell);
            if (header < 0 || !lab_trace_cell_of(t->lines[header].text, c, name, sizeof name))
                name[0] = '\0';
            /* name and value joined by CP437's no-break space (drawn blank), so a
             * wrap never parts them */
            int m = snprintf(buf + w, sizeof buf - w, "%s%s%s%s", c ? "   " : "", name, name[0] ? "\xff" : "", cell);
            if (m > 0)
                w += (size_t)m;
        }
        /* Wrapped between pairs: a pair is never split unless it alone is too wide. */
        text_wrap(out, buf, cols, YELLOW, i);
    }
}

struct step_geometry {
    struct lab_frame f;
    struct text_list band; /* legend and step lines */
    int band_t;            /* top of the band */
    int panel_l;           /* left of the trace panel, f.w if none */
};

static void step_geometry(struct step_geometry *g, const struct lab_result *r, int k, const char *legend)
{
    lab_frame_current(&g->f);
    const struct lab_frame *f = &g->f;
    memset(&g->band, 0, sizeof g->band);
    /* A panel when the canvas is wide for its text scale (1920x1080 at 2). */
    g->panel_l = f->w;
    int table_w, note_w;
    trace_measure(&r->trace, &table_w, &note_w);
    if (f->w / f->scale >= 900) {
        int chars = table_w > note_w ? table_w : note_w, most = f->w * 40 / 100 / f->cw;
        g->panel_l = f->w - 8 * f->scale - (chars < most ? chars : most) * f->cw;
    }
    int cols = (g->panel_l - 16 * f->scale) / f->cw;
    if (legend && *legend)
        text_wrap(&g->band, legend, cols, LIGHTGRAY, -1);
    step_text(&r->trace, k, &g->band, cols);
    g->band_t = f->bottom - g->band.n * f->lh - 2 * f->scale;
    if (g->band_t < f->top + (f->bottom - f->top) / 3) /* the scene keeps two thirds */
        g->band_t = f->top + (f->bottom - f->top) / 3;
}

void lab_step_area(const struct lab_result *r, int k, const char *legend, int *l, int *t, int *rt, int *b)
{
    struct step_geometry g;
    step_geometry(&g, r, k, legend);
    *l = 8 * g.f.scale;
    *t = g.f.top + 2 * g.f.lh; /* room for labels above the top vertex */
    *rt = g.panel_l - 8 * g.f.scale;
    *b = g.band_t - 2 * g.f.lh;
    free(g.band.l);
}

void lab_step_screen(const struct lab_result *r, int k, const char *legend, double x0, double y0, double x1,
                     double y1, struct lab_screen_map *m)
{
    int l, t, rt, b;
    lab_step_area(r, k, legend, &l, &t, &rt, &b);
    struct lab_frame f;
    lab_frame_current(&f);
    /* No labels above these scenes: the area's room for them is theirs. */
    lab_screen_fit(m, x0, y0, x1, y1, l, t - f.lh, rt, b + f.lh, f.scale);
    lab_scene_zoomed(m->zoom, l, t - 2 * f.lh);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f.scale);
}

double lab_scene_zoom640(void)
{
    struct lab_frame f;
    lab_frame_current(&f);
    double zx = f.w / 640.0, zy = f.bottom / 468.0;
    double z = zx < zy ? zx : zy;
    return z > 1 ? z : 1;
}

void lab_scene_zoomed(double zoom, int l, int t)
{
    if (zoom >= 1)
        return;
    struct lab_frame f;
    lab_frame_current(&f);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f.scale);
    lab_label(l, t, LIGHTGRAY, "zoomed out 1:%.2f to show it all", 1 / zoom);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}

void lab_step_view(const struct lab_result *r, int k, const char *legend)
{
    struct step_geometry g;
    step_geometry(&g, r, k, legend);
    const struct lab_frame *f = &g.f;
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f->scale);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    setfillstyle(SOLID_FILL, BLACK);
    bar(0, g.band_t - f->scale, g.panel_l - 1, f->bottom - 1);
    for (int i = 0; i < g.band.n && g.band_t + (i + 1) * f->lh <= f->bottom; i++)
        lab_label(8 * f->scale, g.band_t + i * f->lh, g.band.l[i].color, "%s", g.band.l[i].text);
    free(g.band.l);
    if (g.panel_l < f->w) {
        struct lab_view *v = malloc(sizeof *v);
        if (v) {
            setfillstyle(SOLID_FILL, BLACK);
            bar(g.panel_l - 4 * f->scale, f->top, f->w - 1, f->bottom - 1);
            lab_panel_layout(v, f, r, k, g.panel_l, f->top + 4 * f->scale, f->w - 8 * f->scale,
                             f->bottom - 2 * f->scale);
            draw_panel(v);
            free(v);
        }
    }
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}
