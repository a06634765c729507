/*
 * grade.c - which pixels of a student's picture are the shape, and how they
 * differ from the reference (see grade.h). The reasons are in grade_why.c.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grade.h"
#include "grade_why.h"

#define TIE_EPS 1e-6

static unsigned rgb_at(const struct lab_image *im, int x, int y)
{
    const unsigned char *p = lab_px(im, x, y);
    return (unsigned)p[0] << 16 | (unsigned)p[1] << 8 | p[2];
}

/* The commonest value of vals[0..n) (n small: a 16-colour screen). */
struct tally {
    int n;
    unsigned val[64];
    long count[64];
};

static void tally_add(struct tally *t, unsigned v)
{
    for (int i = 0; i < t->n; i++)
        if (t->val[i] == v) {
            t->count[i]++;
            return;
        }
    if (t->n < 64) {
        t->val[t->n] = v;
        t->count[t->n++] = 1;
    }
}

static int tally_top(const struct tally *t, unsigned *v)
{
    int best = -1;
    for (int i = 0; i < t->n; i++)
        if (best < 0 || t->count[i] > t->count[best])
            best = i;
    if (best < 0)
        return 0;
    *v = t->val[best];
    return 1;
}

double lab_ideal_distance(const struct lab_shape *s, int x, int y)
{
    switch (s->kind) {
    case LAB_SHAPE_LINE: {
        double dx = s->x2 - s->x1, dy = s->y2 - s->y1;
        int xmajor = fabs(dx) >= fabs(dy);
        double t0 = xmajor ? s->x1 : s->y1, t1 = xmajor ? s->x2 : s->y2;
        double t = xmajor ? x : y, m = xmajor ? y : x;
        double lo = t0 < t1 ? t0 : t1, hi = t0 < t1 ? t1 : t0;
        if (t < lo - TIE_EPS || t > hi + TIE_EPS || t0 == t1) {
            double d1 = hypot(x - s->x1, y - s->y1), d2 = hypot(x - s->x2, y - s->y2);
            return d1 < d2 ? d1 : d2;
        }
        double ideal = xmajor ? s->y1 + (t - t0) * dy / dx : s->x1 + (t - t0) * dx / dy;
        return fabs(m - ideal);
    }
    case LAB_SHAPE_ELLIPSE: {
        double ex = x - s->cx, ey = y - s->cy;
        if (s->rx <= 0 || s->ry <= 0)
            return hypot(ex, ey);
        if (s->rx == s->ry)
            return fabs(hypot(ex, ey) - s->rx);
        /* Along the normalised radius: exact on the axes, close elsewhere. */
        double k = hypot(ex / s->rx, ey / s->ry);
        return k > 0 ? fabs(1 - 1 / k) * hypot(ex, ey) : s->rx < s->ry ? s->rx : s->ry;
    }
    case LAB_SHAPE_POLYGON: {
        double best = -1;
        for (int i = 0; i < s->n; i++) {
            int j = (i + 1) % s->n;
            double ax = s->xy[2 * i], ay = s->xy[2 * i + 1], bx = s->xy[2 * j], by = s->xy[2 * j + 1];
            double ex = bx - ax, ey = by - ay, l2 = ex * ex + ey * ey;
            double t = l2 > 0 ? ((x - ax) * ex + (y - ay) * ey) / l2 : 0;
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            double d = hypot(x - (ax + t * ex), y - (ay + t * ey));
            if (best < 0 || d < best)
                best = d;
        }
        return best < 0 ? 0 : best;
    }
    case LAB_SHAPE_NONE:
        break;
    }
    return 0;
}

/* Is the centre of pixel (x, y) inside polygon s (even-odd)? */
static int inside_polygon(const struct lab_shape *s, double x, double y)
{
    int in = 0;
    for (int i = 0, j = s->n - 1; i < s->n; j = i++) {
        double xi = s->xy[2 * i], yi = s->xy[2 * i + 1], xj = s->xy[2 * j], yj = s->xy[2 * j + 1];
        if ((yi > y) != (yj > y) && x < xi + (y - yi) * (xj - xi) / (yj - yi))
            in = !in;
    }
    return in;
}

/* Connected pieces of mask (value 1) with 4 or 8 neighbours; label[] gets
 * 1..count, 0 outside. Returns the count, or -1 out of memory. */
static int components(const unsigned char *mask, int w, int h, int eight, int *label)
{
    size_t n = (size_t)w * h;
    int *stack = malloc(sizeof *stack * n);
    if (!stack)
        return -1;
    memset(label, 0, sizeof *label * n);
    int count = 0;
    for (size_t i = 0; i < n; i++) {
        if (!mask[i] || label[i])
            continue;
        label[i] = ++count;
        size_t top = 0;
        stack[top++] = (int)i;
        while (top) {
            int p = stack[--top], px = p % w, py = p / w;
            for (int dy = -1; dy <= 1; dy++)
                for (int dx = -1; dx <= 1; dx++) {
                    if ((!dx && !dy) || (!eight && dx && dy))
                        continue;
                    int qx = px + dx, qy = py + dy;
                    if (qx < 0 || qy < 0 || qx >= w || qy >= h)
                        continue;
                    int q = qy * w + qx;
                    if (mask[q] && !label[q]) {
                        label[q] = count;
                        stack[top++] = q;
                    }
                }
        }
    }
    free(stack);
    return count;
}

static int near_mask(const unsigned char *m, int w, int h, int x, int y)
{
    for (int dy = -1; dy <= 1; dy++)
        for (int dx = -1; dx <= 1; dx++) {
            int qx = x + dx, qy = y + dy;
            if (qx >= 0 && qy >= 0 && qx < w && qy < h && m[qy * w + qx])
                return 1;
        }
    return 0;
}

static void bbox_add(struct lab_grade *g, int x, int y)
{
    if (g->bbox[2] < g->bbox[0]) {
        g->bbox[0] = g->bbox[2] = x;
        g->bbox[1] = g->bbox[3] = y;
        return;
    }
    if (x < g->bbox[0]) g->bbox[0] = x;
    if (y < g->bbox[1]) g->bbox[1] = y;
    if (x > g->bbox[2]) g->bbox[2] = x;
    if (y > g->bbox[3]) g->bbox[3] = y;
}

/* Pairs each missing pixel with a neighbouring extra one when both are
 * within half a pixel of the ideal curve (an exact tie either way). */
static void match_ties(struct lab_grade *g, const struct lab_shape *ideal)
{
    int w = g->w, h = g->h;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            if (g->map[y * w + x] != LAB_MARK_MISSING ||
                lab_ideal_distance(ideal, x, y) > 0.5 + TIE_EPS)
                continue;
            for (int k = 0; k < 9; k++) {
                int qx = x + k % 3 - 1, qy = y + k / 3 - 1;
                if (qx < 0 || qy < 0 || qx >= w || qy >= h || g->map[qy * w + qx] != LAB_MARK_EXTRA ||
                    lab_ideal_distance(ideal, qx, qy) > 0.5 + TIE_EPS)
                    continue;
                g->map[y * w + x] = LAB_MARK_NONE; /* the reference's choice, not drawn */
                g->map[qy * w + qx] = LAB_MARK_TIE;
                g->missing--;
                g->extra--;
                g->ties++;
                break;
            }
        }
}

/* How lab_grade_run and lab_grade_props grade. */
struct how {
    int fill;
    double tol;                 /* > 0: by properties */
    const struct lab_shape *also;
};

/* Fill grading's allowances and counts (see grade.h): a centre on an edge
 * is a tie, an interior pixel under another colour's outline is covered;
 * wrong pixels are sorted into those at the spans' ends, on the outline,
 * and far outside (a leak). */
static void fill_marks(struct lab_grade *g, const struct lab_image *shot, const struct lab_shape *poly,
                       unsigned bg)
{
    int w = g->w, h = g->h;
    if (poly->kind != LAB_SHAPE_POLYGON || poly->n < 3)
        return;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned char *m = &g->map[y * w + x];
            if (*m != LAB_MARK_MISSING && *m != LAB_MARK_EXTRA)
                continue;
            double d = lab_ideal_distance(poly, x, y);
            if (d <= TIE_EPS) { /* on an edge: either way is right */
                if (*m == LAB_MARK_MISSING)
                    g->missing--;
                else
                    g->extra--;
                *m = *m == LAB_MARK_MISSING ? LAB_MARK_NONE : LAB_MARK_TIE;
                g->ties++;
                continue;
            }
            if (*m == LAB_MARK_MISSING && d <= 0.5 + TIE_EPS && rgb_at(shot, x, y) != bg) {
                *m = LAB_MARK_NONE; /* the outline, drawn over the fill */
                g->missing--;
                g->covered++;
                continue;
            }
            if (*m == LAB_MARK_EXTRA && !inside_polygon(poly, x, y)) {
                g->on_outline += d <= 0.5 + TIE_EPS;
                g->leaked += d > 1.5;
            }
        }
    /* A wrong pixel whose row neighbour is on the other side of the outline
     * is at a span's left or right end; one on a vertex's row is where a
     * vertex may be counted twice. */
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            int m = g->map[y * w + x];
            if (m != LAB_MARK_MISSING && m != LAB_MARK_EXTRA)
                continue;
            int in = inside_polygon(poly, x, y);
            /* (a neighbour on an edge counts as inside: it may be filled) */
            int lin = inside_polygon(poly, x - 1, y) || lab_ideal_distance(poly, x - 1, y) <= TIE_EPS;
            int rin = inside_polygon(poly, x + 1, y) || lab_ideal_distance(poly, x + 1, y) <= TIE_EPS;
            g->span_left += in ? !lin : rin;
            g->span_right += in ? !rin : lin;
            for (int i = 0; i < poly->n; i++)
                if (lab_iround(poly->xy[2 * i + 1]) == y) {
                    g->vertex_rows++;
                    break;
                }
        }
}

/* Property grading (lab_grade_props): marks from distances, not identity. */
static void props_marks(struct lab_grade *g, const unsigned char *R, const unsigned char *G,
                        const struct lab_shape *ideal, const struct how *how)
{
    int w = g->w, h = g->h;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * w + x;
            if (!G[i])
                continue;
            double d = lab_ideal_distance(ideal, x, y);
            if (d <= how->tol + TIE_EPS) {
                g->map[i] = LAB_MARK_OK;
                continue;
            }
            if (how->also && lab_ideal_distance(how->also, x, y) <= how->tol + TIE_EPS) {
                g->map[i] = LAB_MARK_OTHER; /* the object before the transformation */
                g->drawn--;
                g->other++;
                continue;
            }
            if (d > g->max_off)
                g->max_off = d;
            g->map[i] = LAB_MARK_EXTRA;
            g->extra++;
            if (ideal->kind == LAB_SHAPE_ELLIPSE) {
                int in = hypot(x - ideal->cx, y - ideal->cy) < ideal->rx;
                g->off_in += in;
                g->off_out += !in;
            }
        }
    /* Every reference pixel has a graded one within one pixel: no gaps. */
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            if (!R[y * w + x] || G[y * w + x])
                continue;
            int near = 0;
            for (int k = 0; k < 9 && !near; k++) {
                int qx = x + k % 3 - 1, qy = y + k / 3 - 1;
                near = qx >= 0 && qy >= 0 && qx < w && qy < h && G[qy * w + qx] &&
                       g->map[qy * w + qx] == LAB_MARK_OK;
            }
            if (!near) {
                g->map[y * w + x] = LAB_MARK_MISSING;
                g->missing++;
            }
        }
    /* A circle's eight mirror images about its (whole-pixel) centre. */
    if (ideal->kind == LAB_SHAPE_ELLIPSE && ideal->rx == ideal->ry) {
        int cx = (int)ideal->cx, cy = (int)ideal->cy;
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) {
                if (g->map[y * w + x] != LAB_MARK_OK)
                    continue;
                int ex = x - cx, ey = y - cy, bad = 0;
                for (int s = 1; s < 8 && !bad; s++) {
                    int mx = s & 4 ? ey : ex, my = s & 4 ? ex : ey;
                    mx = s & 1 ? -mx : mx;
                    my = s & 2 ? -my : my;
                    int found = 0;
                    for (int k = 0; k < 9 && !found; k++) {
                        int qx = cx + mx + k % 3 - 1, qy = cy + my + k / 3 - 1;
                        found = qx < 0 || qy < 0 || qx >= w || qy >= h || G[qy * w + qx];
                    }
                    bad = !found;
                }
                g->asym += bad;
            }
    }
}

static int grade(const struct lab_image *shot, const struct lab_result *ref, const struct how *how,
                 struct lab_grade *g)
{
    int fill = how->fill;
    memset(g, 0, sizeof *g);
    int w = shot->w, h = shot->h;
    size_t n = (size_t)w * h;
    g->w = w;
    g->h = h;
    g->tol = how->tol;
    g->bbox[0] = g->bbox[1] = 1;
    g->bbox[2] = g->bbox[3] = 0; /* empty */
    unsigned char *R = calloc(n, 1), *G = calloc(n, 1);
    int *label = malloc(sizeof *label * n);
    g->map = calloc(n, 1);
    int rc = -1;
    if (!R || !G || !label || !g->map)
        goto out;
    for (int i = 0; i < ref->pixels.n; i++) {
        int x = ref->pixels.p[i].x, y = ref->pixels.p[i].y;
        if (x >= 0 && y >= 0 && x < w && y < h && !R[y * w + x]) {
            R[y * w + x] = 1;
            g->ref_pixels++;
            bbox_add(g, x, y);
        }
    }
    /* Background: the commonest colour; the shape: the commonest other one
     * on or next to the reference pixels. */
    struct tally all = { 0 }, on = { 0 };
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            tally_add(&all, rgb_at(shot, x, y));
    unsigned bg = 0;
    tally_top(&all, &bg);
    /* The screen starts black: a fill that leaked over most of it is still
     * the shape, on the black that is left. */
    for (int i = 0; fill && i < all.n; i++)
        if (all.val[i] == 0 && all.count[i] * 100 >= (long)n)
            bg = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            unsigned c = rgb_at(shot, x, y);
            /* a fill's colour is the one on its pixels (an outline next to
             * a thin interior may outnumber it) */
            if (c != bg && (fill ? R[y * w + x] : near_mask(R, w, h, x, y)))
                tally_add(&on, c);
        }
    int have = tally_top(&on, &g->color);
    if (fill && !have && bg != 0) { /* filled all over: the fill is the commonest colour */
        g->color = bg;
        have = 1;
        bg = 0;
    }
    long nonbg = 0;
    for (size_t i = 0; i < n; i++) {
        unsigned c = rgb_at(shot, (int)(i % w), (int)(i / w));
        nonbg += c != bg;
        G[i] = have && c == g->color;
    }
    /* Only the pieces of that colour that touch the reference are the shape. */
    int pieces = components(G, w, h, 1, label);
    if (pieces < 0)
        goto out;
    unsigned char *keep = calloc((size_t)pieces + 1, 1);
    if (!keep)
        goto out;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            if (G[y * w + x] && near_mask(R, w, h, x, y))
                keep[label[y * w + x]] = 1;
    int kept = 0;
    for (int i = 1; i <= pieces; i++)
        kept += keep[i];
    for (size_t i = 0; i < n; i++) {
        G[i] = G[i] && keep[label[i]];
        g->drawn += G[i];
    }
    free(keep);
    g->other = (int)(nonbg - g->drawn);
    g->connected8 = kept == 1;
    int p4 = components(G, w, h, 0, label);
    if (p4 < 0)
        goto out;
    g->connected4 = p4 == 1;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            size_t i = (size_t)y * w + x;
            if (G[i])
                bbox_add(g, x, y);
            if (how->tol > 0) {
                if (!G[i] && rgb_at(shot, x, y) != bg)
                    g->map[i] = LAB_MARK_OTHER;
                continue;
            }
            if (G[i] && !fill) {
                double d = lab_ideal_distance(&ref->ideal, x, y);
                if (d > g->max_off)
                    g->max_off = d;
            }
            if (R[i] && G[i])
                g->map[i] = LAB_MARK_OK;
            else if (R[i]) {
                g->map[i] = LAB_MARK_MISSING;
                g->missing++;
            } else if (G[i]) {
                g->map[i] = LAB_MARK_EXTRA;
                g->extra++;
            } else if (rgb_at(shot, x, y) != bg)
                g->map[i] = LAB_MARK_OTHER;
        }
    if (how->tol > 0)
        props_marks(g, R, G, &ref->ideal, how);
    else if (fill)
        fill_marks(g, shot, &ref->ideal, bg);
    else
        match_ties(g, &ref->ideal);
    g->pass = g->missing == 0 && g->extra == 0 && g->ref_pixels > 0;
    if (how->tol > 0)
        g->pass = g->pass && g->connected8 && g->asym == 0;
    lab_grade_explain(g, &ref->ideal, fill);
    rc = 0;
out:
    free(R);
    free(G);
    free(label);
    if (rc < 0) {
        free(g->map);
        g->map = NULL;
    }
    return rc;
}

int lab_grade_run(const struct lab_image *shot, const struct lab_result *ref, int fill,
                  struct lab_grade *g)
{
    struct how how = { fill, 0, NULL };
    return grade(shot, ref, &how, g);
}

int lab_grade_props(const struct lab_image *shot, const struct lab_result *ref, double tol,
                    const struct lab_shape *also, struct lab_grade *g)
{
    struct how how = { 0, tol > 0 ? tol : 0.5, also };
    return grade(shot, ref, &how, g);
}

void lab_grade_free(struct lab_grade *g)
{
    free(g->map);
    g->map = NULL;
}
