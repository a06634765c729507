/*
 * grade_why.c - turning a graded picture into reasons a student can act on.
 *
 * The patterns are the mistakes lab programs really make: increments
 * computed with integer division (a flat line), a loop
 * written for one octant (gaps on steep lines, the wrong direction or
 * nothing at all for others), a loop that stops one step early, missing
 * symmetric points, a wrong radius or centre. Whatever the pattern, the
 * places where pixels are missing or extra come last, as coordinates.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "grade_why.h"

#define EPS 1e-6

void lab_grade_reason(struct lab_grade *g, const char *fmt, ...)
{
    if (g->nreasons >= LAB_GRADE_REASONS)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(g->reasons[g->nreasons++], sizeof g->reasons[0], fmt, ap);
    va_end(ap);
}

static int mark_at(const struct lab_grade *g, int x, int y)
{
    if (x < 0 || y < 0 || x >= g->w || y >= g->h)
        return LAB_MARK_NONE;
    return g->map[y * g->w + x];
}

static int drawn_at(const struct lab_grade *g, int x, int y)
{
    int m = mark_at(g, x, y);
    return m == LAB_MARK_OK || m == LAB_MARK_TIE || m == LAB_MARK_EXTRA;
}

/* "x = 5..7, 12, 20..22" for the marked pixels' coordinate t (x or y). */
static void runs_of(const struct lab_grade *g, int mark, int by_x, char *out, size_t len)
{
    int n = by_x ? g->w : g->h;
    size_t w = (size_t)snprintf(out, len, "%s = ", by_x ? "x" : "y");
    int shown = 0;
    for (int t = 0; t < n && w < len; t++) {
        int hit = 0;
        for (int u = 0; u < (by_x ? g->h : g->w) && !hit; u++)
            hit = mark_at(g, by_x ? t : u, by_x ? u : t) == mark;
        if (!hit)
            continue;
        int end = t;
        for (;;) {
            int next = 0;
            for (int u = 0; u < (by_x ? g->h : g->w) && !next; u++)
                next = end + 1 < n && mark_at(g, by_x ? end + 1 : u, by_x ? u : end + 1) == mark;
            if (!next)
                break;
            end++;
        }
        if (shown == 3) {
            w += (size_t)snprintf(out + w, len - w, ", ...");
            break;
        }
        w += (size_t)(end > t ? snprintf(out + w, len - w, "%s%d..%d", shown ? ", " : "", t, end)
                              : snprintf(out + w, len - w, "%s%d", shown ? ", " : "", t));
        shown++;
        t = end;
    }
}

/* The first pixel with mark, row by row, as "(x,y)". */
static void first_of(const struct lab_grade *g, int mark, char *out, size_t len)
{
    for (int y = 0; y < g->h; y++)
        for (int x = 0; x < g->w; x++)
            if (g->map[y * g->w + x] == mark) {
                snprintf(out, len, "(%d,%d)", x, y);
                return;
            }
    snprintf(out, len, "?");
}

/* How many drawn pixels lie within half a pixel of shape s. */
static int on_shape(const struct lab_grade *g, const struct lab_shape *s)
{
    int n = 0;
    for (int y = 0; y < g->h; y++)
        for (int x = 0; x < g->w; x++)
            n += drawn_at(g, x, y) && lab_ideal_distance(s, x, y) <= 0.5 + EPS;
    return n;
}

/* The drawn pixel's minor coordinate at major coordinate t, if exactly one. */
static int minor_at(const struct lab_grade *g, int xmajor, int t, int *m)
{
    int count = 0, lim = xmajor ? g->h : g->w;
    for (int u = 0; u < lim; u++)
        if (drawn_at(g, xmajor ? t : u, xmajor ? u : t)) {
            *m = u;
            count++;
        }
    return count;
}

static void explain_line(struct lab_grade *g, const struct lab_shape *s)
{
    int x1 = (int)s->x1, y1 = (int)s->y1, x2 = (int)s->x2, y2 = (int)s->y2;
    int dx = x2 - x1, dy = y2 - y1, xmajor = abs(dx) >= abs(dy);
    if (g->drawn == 0) {
        lab_grade_reason(g, "nothing is drawn on or next to the line from (%d,%d) to (%d,%d)%s", x1, y1,
                         x2, y2, g->other ? " (what it drew is elsewhere: see the picture)" : "");
        return;
    }
    if (g->drawn <= 2 && g->ref_pixels > 4 && drawn_at(g, x1, y1)) {
        int neg = xmajor ? dx < 0 : dy < 0;
        if (neg)
            lab_grade_reason(g, "only the start point is drawn: with %s the loop never runs? step by "
                             "the sign of dx and dy instead of assuming %s",
                             xmajor ? "x2 < x1" : "y2 < y1", xmajor ? "x1 < x2" : "y1 < y2");
        else
            lab_grade_reason(g, "only the start point is drawn: the loop runs along x, which does not "
                             "change here; a steep line (|dy| > |dx|) must step along y");
        return;
    }
    /* One octant: a steep line stepped along x ends after |dx| + 1 pixels. */
    if (!xmajor && g->bbox[2] >= g->bbox[0]) {
        int ylo = g->h, yhi = -1;
        for (int y = 0; y < g->h; y++)
            for (int x = 0; x < g->w; x++)
                if (drawn_at(g, x, y)) {
                    ylo = y < ylo ? y : ylo;
                    yhi = y > yhi ? y : yhi;
                }
        if (yhi - ylo + 1 <= abs(dx) + 2 && abs(dy) > abs(dx) + 2 && g->drawn <= abs(dx) + 3) {
            lab_grade_reason(g, "the line ends after %d pixels, at y = %d instead of %d: it steps x once "
                             "per pixel although |dy| > |dx|; a steep line (|m| > 1) must step along y",
                             g->drawn, dy > 0 ? yhi : ylo, y2);
            return;
        }
    }
    int on_ideal = on_shape(g, s);
    struct lab_shape my = *s, mx = *s;
    my.y2 = 2.0 * y1 - y2;
    mx.x2 = 2.0 * x1 - x2;
    if (dy != 0 && on_shape(g, &my) > on_ideal && on_shape(g, &my) * 2 > g->drawn) {
        lab_grade_reason(g, "the line goes %s from (%d,%d) instead of %s: with y2 %s y1, y must step by %d",
                         dy < 0 ? "down" : "up", x1, y1, dy < 0 ? "up" : "down", dy < 0 ? "<" : ">",
                         dy < 0 ? -1 : 1);
        return;
    }
    if (dx != 0 && on_shape(g, &mx) > on_ideal && on_shape(g, &mx) * 2 > g->drawn) {
        lab_grade_reason(g, "the line goes %s from (%d,%d) instead of %s: with x2 %s x1, x must step by %d",
                         dx < 0 ? "right" : "left", x1, y1, dx < 0 ? "left" : "right",
                         dx < 0 ? "<" : ">", dx < 0 ? -1 : 1);
        return;
    }
    /* Integer increments: every major step moves the minor coordinate by the
     * same whole amount, although the ideal slope is not whole. */
    int t0 = xmajor ? x1 : y1, t1 = xmajor ? x2 : y2, step = t1 >= t0 ? 1 : -1;
    int major = xmajor ? dx : dy, minor = xmajor ? dy : dx;
    if (major != 0 && minor % major != 0) {
        int prev = 0, same = 1, diff = 0, seen = 0;
        for (int t = t0; t != t1 + step && same; t += step) {
            int m;
            if (minor_at(g, xmajor, t, &m) != 1)
                continue;
            if (seen >= 1) {
                int d = (m - prev) * step;
                if (seen == 1)
                    diff = d;
                same = d == diff;
            }
            prev = m;
            seen++;
        }
        if (same && seen >= 3 && diff == 0 && g->connected8) {
            const char *mn = xmajor ? "y" : "x";
            lab_grade_reason(g, "the line stays flat at %s = %d instead of reaching %s = %d", mn,
                             xmajor ? y1 : x1, mn, xmajor ? y2 : x2);
        }
    }
    if (!g->connected8) {
        if (!xmajor)
            lab_grade_reason(g, "the line has gaps: it takes one pixel per x although |dy| > |dx|; a "
                             "steep line (|m| > 1) must step along y");
        else
            lab_grade_reason(g, "the line has gaps: it breaks into separate pieces");
    }
    int mark2 = mark_at(g, x2, y2), mark1 = mark_at(g, x1, y1);
    if (g->missing == 1 && mark2 == LAB_MARK_MISSING)
        lab_grade_reason(g, "the end point (%d,%d) is not drawn: the loop stops one step early "
                         "(k <= steps, x <= x2)?", x2, y2);
    else if (g->missing == 1 && mark1 == LAB_MARK_MISSING)
        lab_grade_reason(g, "the start point (%d,%d) is not drawn: plot before the first step", x1, y1);
    int thick = 0;
    for (int t = t0; t != t1 + step; t += step) {
        int m;
        thick += minor_at(g, xmajor, t, &m) > 1;
    }
    if (thick > 0 && g->extra > 0)
        lab_grade_reason(g, "%d steps draw more than one pixel: one pixel per %s step is enough", thick,
                         xmajor ? "x" : "y");
    if (g->nreasons == 0 && g->max_off > 0.5 + EPS)
        lab_grade_reason(g, "pixels are up to %.1f px off the ideal line (at most 0.5 is right)",
                         g->max_off);
}

static void explain_circle(struct lab_grade *g, const struct lab_shape *s)
{
    if (g->drawn == 0) {
        lab_grade_reason(g, "nothing is drawn on or next to the circle of centre (%g,%g) and radius %g%s",
                         s->cx, s->cy, s->rx,
                         g->other ? " (what it drew is elsewhere: see the picture)" : "");
        return;
    }
    int ref[8] = { 0 }, miss[8] = { 0 }, mine[8] = { 0 };
    double sum_r = 0, sum_x = 0, sum_y = 0;
    int drawn = 0;
    for (int y = 0; y < g->h; y++)
        for (int x = 0; x < g->w; x++) {
            int m = g->map[y * g->w + x];
            double ex = x - s->cx, ey = s->cy - y; /* y up, as the octants are named */
            if (m == LAB_MARK_OK || m == LAB_MARK_MISSING || m == LAB_MARK_NONE) {
                if (m == LAB_MARK_NONE)
                    continue;
                double a = atan2(ey, ex);
                int o = ((int)floor(a / (M_PI / 4)) + 8) % 8;
                ref[o]++;
                miss[o] += m == LAB_MARK_MISSING;
            }
            if (drawn_at(g, x, y)) {
                double a = atan2(ey, ex);
                mine[((int)floor(a / (M_PI / 4)) + 8) % 8]++;
                sum_r += hypot(ex, ey);
                sum_x += x;
                sum_y += y;
                drawn++;
            }
        }
    char list[160] = "";
    int gone = 0;
    for (int o = 0; o < 8; o++)
        if (ref[o] > 0 && miss[o] * 10 >= ref[o] * 8 && mine[o] * 5 < ref[o]) {
            size_t w = strlen(list);
            snprintf(list + w, sizeof list - w, "%s%d-%d deg", gone ? ", " : "", o * 45, o * 45 + 45);
            gone++;
        }
    if (gone > 0)
        lab_grade_reason(g, "%d of the 8 octants are not drawn (%s, counter-clockwise from +x): plot all eight symmetric points "
                         "(xc+-x, yc+-y) and (xc+-y, yc+-x)", gone, list);
    /* The means say little of a circle the screen's edge cuts. */
    int whole = s->cx - s->rx >= 0 && s->cy - s->ry >= 0 && s->cx + s->rx < g->w && s->cy + s->ry < g->h;
    if (drawn > 0 && whole) {
        double mean = sum_r / drawn - s->rx;
        /* (graded by properties, a radius that drifts is said as pixels
         * inside or outside the circle, with the spec's hint) */
        if (fabs(mean) >= 0.75 && g->tol == 0)
            lab_grade_reason(g, "the radius is about %.1f, not %g: does the loop start at y = r?",
                             sum_r / drawn, s->rx);
        double ox = sum_x / drawn - s->cx, oy = sum_y / drawn - s->cy;
        if (gone == 0 && hypot(ox, oy) >= (g->tol > 0 ? 2 : 1))
            lab_grade_reason(g, "the circle is centred at about (%.0f,%.0f), not (%g,%g): the centre "
                             "is added wrongly to the symmetric points?",
                             sum_x / drawn, sum_y / drawn, s->cx, s->cy);
    }
    if (!g->connected8 && gone == 0 && g->tol > 0)
        lab_grade_reason(g, "the circle has gaps: consecutive points are more than one pixel apart");
    else if (!g->connected8 && gone == 0)
        lab_grade_reason(g, "the circle has gaps: the loop stops before x reaches y, or its step is "
                         "more than one pixel");
    if (g->nreasons == 0 && g->max_off > 0.5 + EPS && g->tol == 0)
        lab_grade_reason(g, "pixels are up to %.1f px off the ideal circle (at most 0.5 is right)",
                         g->max_off);
}

/* A fill: what is missing or extra, and where, as the spans a scan-line
 * program or the region a seed fill paints. */
static void explain_fill(struct lab_grade *g)
{
    char at[32], rows[120];
    if (g->drawn == 0) {
        lab_grade_reason(g, "nothing is filled where the polygon's interior is%s",
                         g->other ? " (what it drew is elsewhere: see the picture)" : "");
        return;
    }
    if (g->leaked > 0) {
        first_of(g, LAB_MARK_EXTRA, at, sizeof at);
        lab_grade_reason(g, "the fill leaks out of the polygon: %d pixels outside it are filled, the "
                         "first at %s", g->extra, at);
        return;
    }
    int wrong = g->missing + g->extra, explained = 0;
    if (wrong > 0 && g->vertex_rows == wrong) {
        lab_grade_reason(g, "every wrong pixel is on the row of a vertex: a vertex is counted twice? an "
                         "edge covers ymin <= y < ymax, so where two edges meet only one crosses");
        explained = 1;
    } else if (wrong > 0 && (g->span_left * 10 >= wrong * 9 || g->span_right * 10 >= wrong * 9)) {
        const char *side = g->span_left * 10 >= wrong * 9 ? "left" : "right";
        if (g->missing == 0)
            lab_grade_reason(g, "%d pixels just beyond the %s ends of the spans are filled: a span runs "
                             "from ceil(x left) up to the last pixel centre before x right (is a "
                             "crossing truncated with (int)?)", g->extra, side);
        else if (g->extra == 0)
            lab_grade_reason(g, "%d pixels at the %s ends of the spans are not filled: a span runs from "
                             "ceil(x left) up to the last pixel centre before x right", g->missing, side);
        else
            lab_grade_reason(g, "the spans' %s ends are wrong (%d pixels filled outside, %d inside not "
                             "filled): a span runs from ceil(x left) up to the last centre before x "
                             "right", side, g->extra, g->missing);
        explained = 1;
    }
    if (explained) {
        first_of(g, g->extra ? LAB_MARK_EXTRA : LAB_MARK_MISSING, at, sizeof at);
        runs_of(g, g->extra ? LAB_MARK_EXTRA : LAB_MARK_MISSING, 0, rows, sizeof rows);
        lab_grade_reason(g, "the first at %s (rows %s)", at, rows);
        return;
    }
    if (g->missing > 0) {
        runs_of(g, LAB_MARK_MISSING, 0, rows, sizeof rows);
        first_of(g, LAB_MARK_MISSING, at, sizeof at);
        lab_grade_reason(g, "%d interior pixels are not filled, the first at %s (rows %s)", g->missing,
                         at, rows);
    }
    if (g->extra > 0) {
        runs_of(g, LAB_MARK_EXTRA, 0, rows, sizeof rows);
        first_of(g, LAB_MARK_EXTRA, at, sizeof at);
        if (g->on_outline == g->extra)
            lab_grade_reason(g, "%d pixels on the outline, outside the interior, are filled, the first "
                             "at %s: the outline is drawn in the fill colour? draw it in another colour "
                             "(or not at all)", g->extra, at);
        else
            lab_grade_reason(g, "%d pixels outside the interior are filled, the first at %s (rows %s)",
                             g->extra, at, rows);
    }
}

/* A curve graded by properties (lab_grade_props). */
static void explain_props(struct lab_grade *g, const struct lab_shape *s)
{
    int circle = s->kind == LAB_SHAPE_ELLIPSE && s->rx == s->ry;
    const char *what = circle ? "circle" : "line";
    if (g->drawn == 0) {
        if (circle)
            lab_grade_reason(g, "nothing is drawn on or next to the circle of centre (%g,%g) and radius %g%s",
                             s->cx, s->cy, s->rx,
                             g->other ? " (what it drew is elsewhere: see the picture)" : "");
        else
            lab_grade_reason(g, "nothing is drawn on or next to the line from (%.0f,%.0f) to (%.0f,%.0f)%s",
                             s->x1, s->y1, s->x2, s->y2,
                             g->other ? " (what it drew is elsewhere: see the picture)" : "");
        return;
    }
    if (circle)
        explain_circle(g, s);
    else if (g->extra * 2 > g->drawn || g->missing * 2 > g->ref_pixels) {
        char far[80] = "";
        if (g->extra > 0)
            snprintf(far, sizeof far, ", and %d drawn pixels are farther than %.1f px from it", g->extra,
                     g->tol);
        lab_grade_reason(g, "the line is not where it belongs, from (%.0f,%.0f) to (%.0f,%.0f): %d of its "
                         "%d pixels have nothing drawn within a pixel%s", s->x1, s->y1, s->x2, s->y2,
                         g->missing, g->ref_pixels, far);
        return;
    }
    if (g->extra > 0 && (!circle || g->nreasons == 0)) {
        if (circle && g->off_in > 0 && g->off_out == 0)
            lab_grade_reason(g, "pixels are up to %.1f px inside the ideal circle (at most %.2g is right)",
                             g->max_off, g->tol);
        else if (circle && g->off_out > 0 && g->off_in == 0)
            lab_grade_reason(g, "pixels are up to %.1f px outside the ideal circle (at most %.2g is right)",
                             g->max_off, g->tol);
        else
            lab_grade_reason(g, "pixels are up to %.1f px off the ideal %s (at most %.2g is right)",
                             g->max_off, what, g->tol);
    }
    if (g->missing > 0 && g->connected8 && g->nreasons == 0) {
        /* one piece, yet a part not covered: a gap a closed curve goes round */
        char where[120];
        runs_of(g, LAB_MARK_MISSING, 1, where, sizeof where);
        if (circle)
            lab_grade_reason(g, "the circle has gaps at %s: consecutive points are more than one pixel "
                             "apart", where);
        else
            lab_grade_reason(g, "parts of the line are not drawn, at %s", where);
    }
    if (circle && g->asym > 0 && g->nreasons == 0)
        lab_grade_reason(g, "the circle is not symmetric about its centre: %d pixels have no mirror "
                         "image; plot the eight points (xc+-x, yc+-y) and (xc+-y, yc+-x)", g->asym);
}

void lab_grade_explain(struct lab_grade *g, const struct lab_shape *ideal, int fill)
{
    if (g->pass) {
        if (g->covered)
            lab_grade_reason(g, "an outline drawn over the fill covers %d interior pixels", g->covered);
        if (g->ties && fill)
            lab_grade_reason(g, "%d centres exactly on an edge (either way is right)", g->ties);
        else if (g->ties)
            lab_grade_reason(g, "%d pixel%s chosen the other way at exact ties (x.5), which is as "
                             "close to the ideal curve", g->ties, g->ties == 1 ? "" : "s");
        return;
    }
    if (g->ref_pixels == 0) {
        lab_grade_reason(g, "the reference draws nothing inside the %dx%d screen for these inputs",
                         g->w, g->h);
        return;
    }
    if (fill) {
        explain_fill(g);
        return;
    }
    if (g->tol > 0) {
        explain_props(g, ideal);
        return;
    }
    if (ideal->kind == LAB_SHAPE_LINE)
        explain_line(g, ideal);
    else if (ideal->kind == LAB_SHAPE_ELLIPSE && ideal->rx == ideal->ry)
        explain_circle(g, ideal);
    int by_x = 1;
    if (ideal->kind == LAB_SHAPE_LINE)
        by_x = fabs(ideal->x2 - ideal->x1) >= fabs(ideal->y2 - ideal->y1);
    char where[120];
    if (g->missing > 0 && g->drawn > 0) {
        runs_of(g, LAB_MARK_MISSING, by_x, where, sizeof where);
        lab_grade_reason(g, "it misses %d pixel%s at %s", g->missing, g->missing == 1 ? "" : "s", where);
    }
    if (g->extra > 0) {
        runs_of(g, LAB_MARK_EXTRA, by_x, where, sizeof where);
        lab_grade_reason(g, "it draws %d pixel%s the reference does not, at %s", g->extra,
                         g->extra == 1 ? "" : "s", where);
    }
}
