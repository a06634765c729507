/*
 * params.c - parsing and validating module parameters.
 *
 * Every value a user types goes through lab_args_set(), so a module's
 * compute() only ever sees values inside the declared ranges.
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../filekind.h"
#include "lab.h"

int lab_param_index(const struct lab_module *m, const char *name)
{
    for (int i = 0; i < m->nparams; i++)
        if (strcmp(m->params[i].name, name) == 0)
            return i;
    return -1;
}

static const struct lab_value *value_of(const struct lab_args *a, const char *name)
{
    int i = lab_param_index(a->module, name);
    if (i < 0) {
        fprintf(stderr, "bgilab: BUG: module %s has no parameter '%s'\n", a->module->name, name);
        return NULL;
    }
    return &a->v[i];
}

int lab_int(const struct lab_args *a, const char *name)
{
    const struct lab_value *v = value_of(a, name);
    return v ? (int)v->num : 0;
}

double lab_real(const struct lab_args *a, const char *name)
{
    const struct lab_value *v = value_of(a, name);
    return v ? v->num : 0.0;
}

int lab_choice(const struct lab_args *a, const char *name)
{
    const struct lab_value *v = value_of(a, name);
    return v ? v->choice : 0;
}

/* The k-th word of "a|b|c" into buf. Returns its length, or -1 if none. */
static int choice_word(const char *choices, int k, char *buf, size_t len)
{
    const char *s = choices;
    for (int i = 0; i < k; i++) {
        s = strchr(s, '|');
        if (!s)
            return -1;
        s++;
    }
    size_t n = strcspn(s, "|");
    if (n + 1 > len)
        n = len - 1;
    memcpy(buf, s, n);
    buf[n] = '\0';
    return (int)n;
}

const char *lab_choice_word(const struct lab_args *a, const char *name)
{
    static char word[64];
    int i = lab_param_index(a->module, name);
    if (i < 0 || a->module->params[i].type != LAB_CHOICE)
        return "";
    if (choice_word(a->module->params[i].choices, a->v[i].choice, word, sizeof word) < 0)
        return "";
    return word;
}

int lab_points(const struct lab_args *a, const char *name, const double **xy)
{
    const struct lab_value *v = value_of(a, name);
    if (!v) {
        *xy = NULL;
        return 0;
    }
    *xy = v->xy;
    return v->npoints;
}

const char *lab_text(const struct lab_args *a, const char *name)
{
    const struct lab_value *v = value_of(a, name);
    return v ? v->text : "";
}

int lab_args_defaults(const struct lab_module *m, struct lab_args *a)
{
    char err[256];
    memset(a, 0, sizeof *a);
    a->module = m;
    if (m->nparams > LAB_MAX_PARAMS)
        return -1;
    for (int i = 0; i < m->nparams; i++)
        if (lab_args_set(a, m->params[i].name, m->params[i].def, err, sizeof err) < 0) {
            fprintf(stderr, "bgilab: BUG: %s: default of %s\n", m->name, err);
            return -1;
        }
    a->given = 0;
    return 0;
}

int lab_given(const struct lab_args *a, const char *name)
{
    int i = lab_param_index(a->module, name);
    return i >= 0 && (a->given >> i & 1u);
}

static void range_text(const struct lab_param *p, char *buf, size_t len)
{
    snprintf(buf, len, "%g..%g", p->min, p->max);
}

/* A number, the whole of s (leading/trailing blanks allowed). */
static int parse_number(const char *s, double *out)
{
    char *end;
    while (isspace((unsigned char)*s))
        s++;
    if (*s == '\0')
        return -1;
    errno = 0;
    double v = strtod(s, &end);
    while (isspace((unsigned char)*end))
        end++;
    if (*end != '\0' || errno == ERANGE || !isfinite(v))
        return -1;
    *out = v;
    return 0;
}

static int set_points(const struct lab_param *p, struct lab_value *v, const char *text,
                      char *err, size_t errlen)
{
    int lo = p->min_points > 0 ? p->min_points : 1;
    int hi = p->max_points > 0 ? p->max_points : LAB_MAX_POINTS;
    if (hi > LAB_MAX_POINTS)
        hi = LAB_MAX_POINTS;
    double xy[2 * LAB_MAX_POINTS + 1];
    int n = 0;
    const char *s = text;
    for (;;) {
        while (*s == ',' || *s == ';' || isspace((unsigned char)*s))
            s++;
        if (*s == '\0')
            break;
        char tok[64];
        size_t len = strcspn(s, ",; \t\n");
        if (len >= sizeof tok || n >= 2 * hi + 1) {
            snprintf(err, errlen, "--%s: too many or too long coordinates (at most %d points)",
                     p->name, hi);
            return -1;
        }
        memcpy(tok, s, len);
        tok[len] = '\0';
        s += len;
        double d;
        if (parse_number(tok, &d) < 0) {
            snprintf(err, errlen, "--%s: '%s' is not a number (expected points \"x,y x,y ...\")",
                     p->name, tok);
            return -1;
        }
        if (d < p->min || d > p->max) {
            char r[64];
            range_text(p, r, sizeof r);
            snprintf(err, errlen, "--%s: coordinate %g is out of range (expected %s)", p->name, d, r);
            return -1;
        }
        xy[n++] = d;
    }
    if (n % 2 != 0) {
        snprintf(err, errlen, "--%s: odd number of coordinates (%d): give x,y pairs", p->name, n);
        return -1;
    }
    if (n / 2 < lo || n / 2 > hi) {
        snprintf(err, errlen, "--%s: %d points given (expected %d..%d points \"x,y x,y ...\")",
                 p->name, n / 2, lo, hi);
        return -1;
    }
    v->npoints = n / 2;
    memcpy(v->xy, xy, (size_t)n * sizeof xy[0]);
    return 0;
}

/* A path that names a regular file we can open for reading now (compute()
 * reads it later, and says so if that fails), or "" for none. */
static int set_file(const struct lab_param *p, struct lab_value *v, const char *text,
                    char *err, size_t errlen)
{
    size_t n = strlen(text);
    if (n >= sizeof v->text) {
        snprintf(err, errlen, "--%s: the path is too long (at most %zu bytes)", p->name,
                 sizeof v->text - 1);
        return -1;
    }
    if (n > 0) {
        /* non-blocking: opening a FIFO nobody writes to must not hang */
        int fd = open(text, O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
        struct stat st;
        if (fd < 0 || fstat(fd, &st) < 0) {
            snprintf(err, errlen, "--%s: cannot read '%.200s': %s", p->name, text, strerror(errno));
            if (fd >= 0)
                close(fd);
            return -1;
        }
        close(fd);
        if (!S_ISREG(st.st_mode)) {
            snprintf(err, errlen, "--%s: '%.200s' is %s, not a file to read", p->name, text,
                     bgi_file_kind(st.st_mode));
            return -1;
        }
    }
    memcpy(v->text, text, n + 1);
    return 0;
}

static int set_value(struct lab_args *a, const char *name, const char *text, char *err, size_t errlen)
{
    const struct lab_module *m = a->module;
    int i = lab_param_index(m, name);
    if (i < 0) {
        int w = snprintf(err, errlen, "%s has no parameter --%s (it has:", m->name, name);
        for (int k = 0; k < m->nparams && w > 0 && (size_t)w < errlen; k++)
            w += snprintf(err + w, errlen - (size_t)w, " --%s", m->params[k].name);
        if (w > 0 && (size_t)w < errlen)
            snprintf(err + w, errlen - (size_t)w, "%s", m->nparams ? ")" : " none)");
        return -1;
    }
    const struct lab_param *p = &m->params[i];
    struct lab_value *v = &a->v[i];
    char r[64];
    range_text(p, r, sizeof r);
    if (!text)
        text = "";
    switch (p->type) {
    case LAB_INT: {
        double d;
        if (parse_number(text, &d) < 0 || d != floor(d)) {
            snprintf(err, errlen, "--%s: '%s' is not an integer (expected %s)", name, text, r);
            return -1;
        }
        if (d < p->min || d > p->max) {
            snprintf(err, errlen, "--%s: %s is out of range (expected %s)", name, text, r);
            return -1;
        }
        v->num = d;
        return 0;
    }
    case LAB_REAL: {
        double d;
        if (parse_number(text, &d) < 0) {
            snprintf(err, errlen, "--%s: '%s' is not a number (expected %s)", name, text, r);
            return -1;
        }
        if (d < p->min || d > p->max) {
            snprintf(err, errlen, "--%s: %s is out of range (expected %s)", name, text, r);
            return -1;
        }
        v->num = d;
        return 0;
    }
    case LAB_CHOICE: {
        char word[64];
        for (int k = 0; choice_word(p->choices, k, word, sizeof word) >= 0; k++)
            if (strcmp(word, text) == 0) {
                v->choice = k;
                return 0;
            }
        snprintf(err, errlen, "--%s: '%s' is not one of %s", name, text, p->choices);
        for (char *c = err; *c; c++)
            if (*c == '|')
                *c = ',';
        return -1;
    }
    case LAB_POINTS:
        return set_points(p, v, text, err, errlen);
    case LAB_FILE:
        return set_file(p, v, text, err, errlen);
    }
    snprintf(err, errlen, "--%s: unknown parameter type", name);
    return -1;
}

void lab_args_format(const struct lab_args *a, int i, char *buf, size_t len)
{
    const struct lab_param *p = &a->module->params[i];
    const struct lab_value *v = &a->v[i];
    if (len == 0)
        return;
    buf[0] = '\0';
    switch (p->type) {
    case LAB_INT:
        snprintf(buf, len, "%d", (int)v->num);
        break;
    case LAB_REAL:
        snprintf(buf, len, "%g", v->num);
        break;
    case LAB_CHOICE:
        choice_word(p->choices, v->choice, buf, len);
        break;
    case LAB_FILE:
        snprintf(buf, len, "%s", v->text);
        break;
    case LAB_POINTS: {
        size_t w = 0;
        for (int k = 0; k < v->npoints && w < len; k++) {
            int n = snprintf(buf + w, len - w, "%s%g,%g", k ? " " : "", v->xy[2 * k], v->xy[2 * k + 1]);
            if (n < 0)
                break;
            w += (size_t)n;
        }
        break;
    }
    }
}

int lab_args_set(struct lab_args *a, const char *name, const char *text, char *err, size_t errlen)
{
    int r = set_value(a, name, text, err, errlen);
    int i = r == 0 ? lab_param_index(a->module, name) : -1;
    if (i >= 0)
        a->given |= 1u << i;
    return r;
}
