/*
 * check_spec.c - what `bgilab check` feeds each experiment's program and
 * which inputs it tries: the manual's order of the inputs, and input sets
 * that catch the classic one-octant programs (steep, upwards, right to
 * left, a single point), all on Borland's 640x480 screen.
 */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define LINE_CASES                                                         \
    { { "gentle", "x1=100 y1=100 x2=500 y2=260" },                         \
      { "steep", "x1=200 y1=50 x2=260 y2=400" },                           \
      { "upwards", "x1=100 y1=400 x2=500 y2=150" },                        \
      { "right-to-left", "x1=500 y1=300 x2=120 y2=200" },                  \
      { "steep-back", "x1=400 y1=420 x2=330 y2=60" },                      \
      { "horizontal", "x1=50 y1=240 x2=590 y2=240" },                      \
      { "vertical", "x1=320 y1=30 x2=320 y2=450" },                        \
      { "point", "x1=320 y1=240 x2=320 y2=240" } }
#define LINE_INPUT "{x1} {x2} {y1} {y2}\n"
#define LINE_OTHERS "{x1} {y1} {x2} {y2}\n"

#define CIRCLE_CASES                                                       \
    { { "manual", "xc=320 yc=240 r=100" },                                 \
      { "small", "xc=100 yc=100 r=10" },                                   \
      { "large", "xc=320 yc=240 r=200" },                                  \
      { "radius-1", "xc=50 yc=60 r=1" },                                   \
      { "radius-0", "xc=200 yc=200 r=0" },                                 \
      { "at-the-edge", "xc=600 yc=40 r=60" } }
#define CIRCLE_INPUT "{xc} {yc} {r}\n"
#define CIRCLE_OTHERS "{r} {xc} {yc}\n"

#define ELLIPSE_CASES                                                      \
    { { "wide", "xc=320 yc=240 rx=200 ry=100" },                           \
      { "tall", "xc=320 yc=240 rx=60 ry=180" },                            \
      { "small", "xc=100 yc=100 rx=13 ry=4" },                             \
      { "circle", "xc=400 yc=300 rx=50 ry=50" },                           \
      { "flat", "xc=300 yc=100 rx=40 ry=0" } }
#define ELLIPSE_INPUT "{xc} {yc} {rx} {ry}\n"
#define ELLIPSE_OTHERS "{rx} {ry} {xc} {yc}\n"

/* The circles whose pixels depend on the program's angle step. */
#define STEP_CIRCLE_CASES                                                  \
    { { "manual", "xc=320 yc=240 r=100" },                                 \
      { "small", "xc=100 yc=100 r=10" },                                   \
      { "large", "xc=320 yc=240 r=200" },                                  \
      { "radius-3", "xc=50 yc=60 r=3" },                                   \
      { "at-the-edge", "xc=600 yc=40 r=60" } }

/* Polygons on the screen (y down) with crossings at fractions of a pixel:
 * convex, concave with horizontal edges (the manual's arrow), a
 * self-crossing star (the even-odd rule), a thin sliver. */
#define SCANLINE_CASES                                                     \
    { { "concave", "points=20,20 140,50 100,140 70,80 20,120" },           \
      { "triangle", "points=30,30 187,61 61,193" },                        \
      { "arrow", "points=20,110 110,30 110,80 190,80 190,140 110,140 110,190" }, \
      { "star", "points=100,10 160,190 10,70 190,70 40,190" },             \
      { "sliver", "points=10,10 190,17 10,24" } }

/* Small regions (the screen's top left corner, as the module's grid):
 * 4-connected fills, no island. */
#define SEED_PARAMS " width=64 height=48 island=no connect=4"
#define SEED_CASES                                                         \
    { { "pentagon", "points=2,2 17,2 17,7 10,13 2,10 seedx=6 seedy=6" SEED_PARAMS },   \
      { "concave", "points=3,3 40,3 40,30 25,12 10,35 3,30 seedx=8 seedy=8" SEED_PARAMS }, \
      { "diagonal", "points=5,2 60,25 20,45 seedx=25 seedy=25" SEED_PARAMS },          \
      { "thin", "points=2,20 60,20 60,23 2,23 seedx=30 seedy=21" SEED_PARAMS } }

/* Rotating a line about a pivot, as examples/manual/exp07 is driven: menu
 * choice 3 (rotation), 1 (a line), its end points, the angle, the pivot, 0
 * (exit). Counter-clockwise as the screen shows it. */
#define ROTATION_CASES                                                     \
    { { "manual", "op=rotate-pivot points=300,200 450,260 angle=30 px=300 py=200" }, \
      { "quarter", "op=rotate-pivot points=220,240 420,240 angle=90 px=320 py=240" }, \
      { "negative", "op=rotate-pivot points=200,300 400,300 angle=-45 px=200 py=300" }, \
      { "pivot-apart", "op=rotate-pivot points=300,200 400,250 angle=20 px=200 py=150" }, \
      { "steep", "op=rotate-pivot points=320,100 340,380 angle=60 px=330 py=240" } }

static const struct check_spec specs[] = {
    { .module = "line-slope", .input = LINE_INPUT, .other_inputs = LINE_OTHERS,
      .drift_hint = "compute y = m*x + b in floating point and round it (add 0.5), for steep lines x from y",
      .flat_hint = "m = dy / dx is computed with integer division? write (float)dy / dx", .cases = LINE_CASES },
    { .module = "dda-line", .input = LINE_INPUT, .other_inputs = LINE_OTHERS,
      .drift_hint = "round each point (add 0.5 before truncating) rather than truncate it",
      .flat_hint = "the increment dy/steps (or dx/steps) is computed with integer division? write (float)dy / steps", .cases = LINE_CASES },
    { .module = "bresenham-line", .input = LINE_INPUT, .other_inputs = LINE_OTHERS,
      .drift_hint = "the decision parameter is not updated after a y step (p += 2dy - 2dx)?",
      .flat_hint = "the minor coordinate only ever steps by +1? step it by the sign of dy (or dx), -1 going up or left", .cases = LINE_CASES },
    { .module = "bresenham-circle", .input = CIRCLE_INPUT, .other_inputs = CIRCLE_OTHERS,
      .drift_hint = "check the decision parameter: d = 3 - 2r, then d += 4x + 6 or d += 4(x - y) + 10",
      .flat_hint = NULL, .cases = CIRCLE_CASES },
    { .module = "midpoint-circle", .input = CIRCLE_INPUT, .other_inputs = CIRCLE_OTHERS,
      .drift_hint = "check the decision parameter: p = 1 - r, then p += 2x + 3 or p += 2(x - y) + 5",
      .flat_hint = NULL, .cases = CIRCLE_CASES },
    { .module = "midpoint-ellipse", .input = ELLIPSE_INPUT, .other_inputs = ELLIPSE_OTHERS,
      .drift_hint = "check where region 1 ends (2 ry^2 x >= 2 rx^2 y) and the start of p2",
      .flat_hint = NULL, .cases = ELLIPSE_CASES },
    { .module = "bresenham-ellipse", .input = ELLIPSE_INPUT, .other_inputs = ELLIPSE_OTHERS,
      .drift_hint = "check the error terms' updates of each of the three moves",
      .flat_hint = NULL, .cases = ELLIPSE_CASES },
    { .module = "polar-circle", .input = CIRCLE_INPUT, .other_inputs = CIRCLE_OTHERS, .tol = 0.75,
      .graded = "by properties (the pixels depend on the angle step): every pixel within 0.75 px of "
                "the ideal circle (rounding both coordinates of a point on it), no gaps, one "
                "8-connected closed curve, symmetric about the centre",
      .drift_hint = "round x = r cos(theta) and y = r sin(theta) to the nearest pixel (floor(v + 0.5)); "
                    "(int) truncates toward zero",
      .gap_hint = "the angle step is too large for this radius (at most 1/r radian), or the angle is "
                  "in degrees where sin() and cos() take radians (multiply by M_PI / 180)",
      .hang_hint = "is the angle an int? then ang = ang + 0.1 stays 0 for ever (the manual's "
                   "listing): make it a float",
      .cases = STEP_CIRCLE_CASES },
    { .module = "dda-circle", .input = CIRCLE_INPUT, .other_inputs = CIRCLE_OTHERS, .tol = 1.0,
      .graded = "by properties (the pixels depend on the step e): every pixel within 1 px of the "
                "ideal circle (the DDA's closed curve is itself up to half a pixel off it, then "
                "rounded), no gaps, one 8-connected closed curve, symmetric about the centre",
      .drift_hint = "compute y from the new x (y = y + e*x'): with the old x the curve spirals "
                    "outwards; and round each point",
      .gap_hint = "the step e must be 2^-n with 2^(n-1) <= r < 2^n, so that one step moves less than "
                  "a pixel, and the loop must go once round (2 pi / e steps)",
      .hang_hint = "the loop waits for the point to come back exactly to its start, which rounding "
                   "never does: count 2 pi / e steps instead",
      .cases = STEP_CIRCLE_CASES },
    { .module = "scanline-fill", .input = "{points}\n", .fill = 1,
      .order_note = "the manual's listing reads no polygon: the count first, as students' "
                    "programs read it",
      .graded = "exactly the interior: every pixel centre inside the polygon filled, none outside "
                "(a centre on an edge either way; an outline drawn over the fill is not graded)",
      .leak_hint = "sort the crossings by x and fill between pairs (1st-2nd, 3rd-4th); an edge "
                   "covers ymin <= y < ymax, so a vertex is counted once",
      .hang_hint = "a horizontal edge (dy = 0) must be left out: 1/m is a division by zero there",
      .cases = SCANLINE_CASES },
    { .module = "seed-fill", .input = "{points}\n{seedx} {seedy}\n",
      .other_inputs = "{seedx} {seedy}\n{points}\n", .fill = 1, .reference = check_ref_seed_fill,
      .order_note = "the manual's listing reads no polygon: the boundary polygon (drawn with line() "
                    "or drawpoly()), then the seed",
      .graded = "exactly the region a 4-connected fill from the seed paints inside the boundary "
                "(the boundary's own colour is not graded)",
      .leak_hint = "an 8-connected fill passes between the diagonal steps of a boundary drawn with "
                   "line(): fill only the 4 neighbours (x+-1, y) and (x, y+-1)",
      .hang_hint = "a pixel is filled again and again: paint it before visiting its neighbours, and "
                   "stop at the fill colour as well as the boundary colour",
      .cases = SEED_CASES },
    { .module = "transform2d", .input = "3\n1\n{points.xy}\n{angle}\n{px} {py}\n0\n", .tol = 1.5,
      .order_note = "as examples/manual/exp07 is driven: 3 (rotation), 1 (a line), the end points, "
                    "the angle in degrees, the pivot, 0 (exit)",
      .graded = "the rotated line (counter-clockwise as the screen shows it): every pixel within "
                "1.5 px of it (end points rounded or truncated), all of it drawn; the original "
                "line may be drawn too",
      .drift_hint = "rotate each end point from the original x and y (not from an x just changed), "
                    "the angle in radians: x' = xr + (x - xr) cos a + (y - yr) sin a, "
                    "y' = yr - (x - xr) sin a + (y - yr) cos a",
      .reference = check_ref_rotation, .mistakes = check_rotation_mistakes, .cases = ROTATION_CASES },
};

const char *check_spec_order(const struct check_spec *spec)
{
    return spec->order_note ? spec->order_note : "the manual's order";
}

const struct check_spec *check_spec_find(const char *module)
{
    for (size_t i = 0; i < sizeof specs / sizeof specs[0]; i++)
        if (!strcmp(specs[i].module, module))
            return &specs[i];
    return NULL;
}

const char *check_spec_list(void)
{
    static char list[512];
    size_t w = 0;
    for (size_t i = 0; i < sizeof specs / sizeof specs[0] && w < sizeof list; i++)
        w += (size_t)snprintf(list + w, sizeof list - w, "%s%s", i ? ", " : "", specs[i].module);
    return list;
}

/* The parameter a template's {NAME} names: "points.xy" is points without
 * its count. Returns its index, or -1; *xy_only set for ".xy". */
static int template_param(const struct lab_module *m, const char *name, int *xy_only)
{
    char base[64];
    size_t n = strlen(name);
    *xy_only = n > 3 && !strcmp(name + n - 3, ".xy");
    snprintf(base, sizeof base, "%.*s", (int)(*xy_only ? n - 3 : n), name);
    for (int i = 0; i < m->nparams; i++)
        if (!strcmp(m->params[i].name, base))
            return *xy_only && m->params[i].type != LAB_POINTS ? -1 : i;
    return -1;
}

/* A list of points as a C program reads it with scanf: "n x1 y1 ... xn yn"
 * (the count first, so that it knows how many follow), or without n. */
static int points_text(const struct lab_value *v, int xy_only, char *out, size_t len)
{
    size_t w = xy_only ? 0 : (size_t)snprintf(out, len, "%d", v->npoints);
    for (int k = 0; k < v->npoints && w < len; k++)
        w += (size_t)snprintf(out + w, len - w, "%s%g %g", w ? " " : "", v->xy[2 * k], v->xy[2 * k + 1]);
    return w < len ? 0 : -1;
}

int check_input_text(const char *tmpl, const struct lab_args *a, char *out, size_t len)
{
    size_t w = 0;
    for (const char *s = tmpl; *s; s++) {
        if (*s != '{') {
            if (w + 1 >= len)
                return -1;
            out[w++] = *s;
            continue;
        }
        const char *end = strchr(s, '}');
        if (!end)
            return -1;
        /* values are read back word by word (check_args_from_input): a field
         * directly followed by more than white space could not be told from
         * it ("{points}9" reads a last y of 8 as 89) */
        if (end[1] && !isspace((unsigned char)end[1]))
            return -1;
        char name[64];
        snprintf(name, sizeof name, "%.*s", (int)(end - s - 1), s + 1);
        int xy_only, i = template_param(a->module, name, &xy_only);
        if (i < 0)
            return -1;
        char val[2048];
        if (a->module->params[i].type == LAB_POINTS) {
            if (points_text(&a->v[i], xy_only, val, sizeof val) < 0)
                return -1;
        } else
            lab_args_format(a, i, val, sizeof val);
        size_t n = strlen(val);
        if (w + n + 1 >= len)
            return -1;
        memcpy(out + w, val, n);
        w += n;
        s = end;
    }
    out[w] = '\0';
    return 0;
}

/* The next word of *t (at most len - 1 bytes) into tok; 0 if none. */
static int next_word(const char **t, char *tok, size_t len)
{
    while (isspace((unsigned char)**t))
        (*t)++;
    size_t n = strcspn(*t, " \t\n");
    if (n == 0 || n >= len)
        return 0;
    memcpy(tok, *t, n);
    tok[n] = '\0';
    *t += n;
    return 1;
}

/* Reads a list of points as points_text wrote it: n (unless xy_only, then
 * as many as the current value has) and 2n numbers, into "x,y x,y ...". */
static int read_points(const char **t, int xy_only, int have, char *out, size_t len)
{
    char tok[64], *end;
    int n = have;
    if (!xy_only) {
        if (!next_word(t, tok, sizeof tok))
            return -1;
        long v = strtol(tok, &end, 10);
        if (*end || v < 1 || v > LAB_MAX_POINTS)
            return -1;
        n = (int)v;
    }
    size_t w = 0;
    out[0] = '\0';
    for (int k = 0; k < 2 * n; k++) {
        if (!next_word(t, tok, sizeof tok) || w + strlen(tok) + 2 >= len)
            return -1;
        w += (size_t)snprintf(out + w, len - w, "%s%s", k == 0 ? "" : k % 2 ? "," : " ", tok);
    }
    return 0;
}

int check_args_from_input(const char *tmpl, const char *text, struct lab_args *a)
{
    const char *t = text;
    for (const char *s = tmpl; *s; s++) {
        if (isspace((unsigned char)*s))
            continue;
        while (isspace((unsigned char)*t))
            t++;
        if (*s != '{') {
            if (*t != *s)
                return -1;
            t++;
            continue;
        }
        const char *end = strchr(s, '}');
        if (!end)
            return -1;
        char name[64], tok[2048], err[256];
        snprintf(name, sizeof name, "%.*s", (int)(end - s - 1), s + 1);
        int xy_only, i = template_param(a->module, name, &xy_only);
        if (i < 0)
            return -1;
        if (a->module->params[i].type == LAB_POINTS) {
            if (read_points(&t, xy_only, a->v[i].npoints, tok, sizeof tok) < 0)
                return -1;
        } else if (!next_word(&t, tok, sizeof tok))
            return -1;
        if (lab_args_set(a, a->module->params[i].name, tok, err, sizeof err) < 0)
            return -1;
        s = end;
    }
    return 0;
}
