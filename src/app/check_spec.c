/*
 * check_spec.c - what `bgilab check` feeds each experiment's program and
 * which inputs it tries: the manual's order of the inputs, and input sets
 * that catch the classic one-octant programs (steep, upwards, right to
 * left, a single point), all on Borland's 640x480 screen.
 */
#include <ctype.h>
#include <stdio.h>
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

static const struct check_spec specs[] = {
    { "line-slope", LINE_INPUT, LINE_OTHERS, 0,
      "compute y = m*x + b in floating point and round it (add 0.5), for steep lines x from y",
      "m = dy / dx is computed with integer division? write (float)dy / dx", LINE_CASES },
    { "dda-line", LINE_INPUT, LINE_OTHERS, 0,
      "round each point (add 0.5 before truncating) rather than truncate it",
      "the increment dy/steps (or dx/steps) is computed with integer division? write (float)dy / steps",
      LINE_CASES },
    { "bresenham-line", LINE_INPUT, LINE_OTHERS, 0,
      "the decision parameter is not updated after a y step (p += 2dy - 2dx)?",
      "the minor coordinate only ever steps by +1? step it by the sign of dy (or dx), -1 going up or left",
      LINE_CASES },
    { "bresenham-circle", CIRCLE_INPUT, CIRCLE_OTHERS, 0,
      "check the decision parameter: d = 3 - 2r, then d += 4x + 6 or d += 4(x - y) + 10", NULL, CIRCLE_CASES },
    { "midpoint-circle", CIRCLE_INPUT, CIRCLE_OTHERS, 0,
      "check the decision parameter: p = 1 - r, then p += 2x + 3 or p += 2(x - y) + 5", NULL, CIRCLE_CASES },
    { "midpoint-ellipse", ELLIPSE_INPUT, ELLIPSE_OTHERS, 0,
      "check where region 1 ends (2 ry^2 x >= 2 rx^2 y) and the start of p2", NULL, ELLIPSE_CASES },
    { "bresenham-ellipse", ELLIPSE_INPUT, ELLIPSE_OTHERS, 0,
      "check the error terms' updates of each of the three moves", NULL, ELLIPSE_CASES },
};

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
        char name[64];
        snprintf(name, sizeof name, "%.*s", (int)(end - s - 1), s + 1);
        int i = 0;
        while (i < a->module->nparams && strcmp(a->module->params[i].name, name))
            i++;
        if (i == a->module->nparams)
            return -1;
        char val[256];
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
        char name[64], tok[64], err[256];
        snprintf(name, sizeof name, "%.*s", (int)(end - s - 1), s + 1);
        size_t n = strcspn(t, " \t\n");
        if (n == 0 || n >= sizeof tok)
            return -1;
        memcpy(tok, t, n);
        tok[n] = '\0';
        t += n;
        if (lab_args_set(a, name, tok, err, sizeof err) < 0)
            return -1;
        s = end;
    }
    return 0;
}
