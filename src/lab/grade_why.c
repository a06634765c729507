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
    if (drawn > 0) {
        double mean = sum_r / drawn - s->rx;
        if (fabs(mean) >= 0.75)
            lab_grade_reason(g, "the radius is about %.1f, not %g: does the loop start at y = r?",
                             sum_r / drawn, s->rx);
        double ox = sum_x / drawn - s->cx, oy = sum_y / drawn - s->cy;
        if (gone == 0 && hypot(ox, oy) >= 1)
            lab_grade_reason(g, "the circle is centred at about (%.0f,%.0f), not (%g,%g): the centre "
                             "is added wrongly to the symmetric points?",
                             sum_x / drawn, sum_y / drawn, s->cx, s->cy);
    }
    if (!g->connected8 && gone == 0)
        lab_grade_reason(g, "the circle has gaps: the loop stops before x reaches y, or its step is "
                         "more than one pixel");
    if (g->nreasons == 0 && g->max_off > 0.5 + EPS)
        lab_grade_reason(g, "pixels are up to %.1f px off the ideal circle (at most 0.5 is right)",
                         g->max_off);
}

void lab_grade_explain(struct lab_grade *g, const struct lab_shape *ideal, int fill)
{
    if (g->pass) {
        if (g->ties)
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
        char at[32];
        if (g->drawn == 0)
            lab_grade_reason(g, "nothing is filled where the polygon's interior is");
        if (g->missing > 0 && g->drawn > 0) {
            first_of(g, LAB_MARK_MISSING, at, sizeof at);
            lab_grade_reason(g, "%d interior pixels are not filled, the first at %s", g->missing, at);
        }
        if (g->extra > 0) {
            first_of(g, LAB_MARK_EXTRA, at, sizeof at);
            lab_grade_reason(g, "%d pixels outside the interior are filled, the first at %s: a span "
                             "runs from ceil(x left) to floor(x right)", g->extra, at);
        }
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
