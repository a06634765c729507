/* result.c - what compute() fills: trace, pixels, ideal shape, error text. */
#include <math.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>

#include "lab.h"

void lab_plot(struct lab_pixels *px, int x, int y, int step, int color)
{
    if (px->n == px->cap) {
        int cap = px->cap ? 2 * px->cap : 256;
        struct lab_pixel *p = realloc(px->p, (size_t)cap * sizeof *p);
        if (!p)
            return;
        px->p = p;
        px->cap = cap;
    }
    px->p[px->n++] = (struct lab_pixel){ x, y, step, color };
}

void lab_result_init(struct lab_result *r)
{
    memset(r, 0, sizeof *r);
}

void lab_result_free(struct lab_result *r)
{
    for (int i = 0; i < r->trace.n; i++)
        free(r->trace.lines[i].text);
    free(r->trace.lines);
    free(r->pixels.p);
    if (r->free_data)
        r->free_data(r->data);
    else
        free(r->data);
    lab_result_init(r);
}

int lab_fail(struct lab_result *r, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->error, sizeof r->error, fmt, ap);
    va_end(ap);
    return -1;
}

int lab_run(const struct lab_args *a, struct lab_result *r)
{
    lab_result_init(r);
    if (!a->module->compute)
        return 0;
    int rc = a->module->compute(a, r);
    if (rc < 0 && r->error[0] == '\0')
        snprintf(r->error, sizeof r->error, "%s: invalid parameters", a->module->name);
    return rc < 0 ? -1 : 0;
}

int lab_iround(double v)
{
    if (!(v == v))
        return 0;
    if (v >= (double)INT_MAX)
        return INT_MAX;
    if (v <= (double)INT_MIN)
        return INT_MIN;
    return (int)(v < 0 ? -floor(-v + 0.5) : floor(v + 0.5));
}

int lab_steps(const struct lab_module *m, const struct lab_result *r)
{
    int n = 0;
    for (int i = 0; i < r->pixels.n; i++)
        if (r->pixels.p[i].step + 1 > n)
            n = r->pixels.p[i].step + 1;
    if (n > 0 || !m->draw_step)
        return n;
    return lab_trace_steps(&r->trace);
}
