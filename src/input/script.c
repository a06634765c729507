/*
 * script.c - BGI_INPUT scripts: the parser and the scripted source.
 *
 * Syntax: every character stands for itself, except
 *   \r 13  \n 10  \e 27  \t 9  \\ backslash  \{ a literal brace
 *   {up} {down} {left} {right} {home} {end} {pgup} {pgdn} {ins} {del}
 *   {f1}..{f10}        an extended key: 0 then its scan code.
 * Names are matched case-insensitively; anything else in braces is an error.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../bgi/log.h"
#include "input_int.h"

static const struct { const char *name; unsigned char scan; } names[] = {
    {"up", BGI_SCAN_UP},       {"down", BGI_SCAN_DOWN}, {"left", BGI_SCAN_LEFT},
    {"right", BGI_SCAN_RIGHT}, {"home", BGI_SCAN_HOME}, {"end", BGI_SCAN_END},
    {"pgup", BGI_SCAN_PGUP},   {"pgdn", BGI_SCAN_PGDN}, {"ins", BGI_SCAN_INS},
    {"del", BGI_SCAN_DEL},
};

/* The scan code of {name} (len characters), or -1. */
static int scan_of(const char *name, size_t len)
{
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (strlen(names[i].name) == len && strncasecmp(names[i].name, name, len) == 0)
            return names[i].scan;
    if ((len == 2 || len == 3) && (name[0] == 'f' || name[0] == 'F')) {
        int n = 0;
        for (size_t i = 1; i < len; i++) {
            if (name[i] < '0' || name[i] > '9')
                return -1;
            n = n * 10 + (name[i] - '0');
        }
        if (n >= 1 && n <= 10 && name[1] != '0')
            return BGI_SCAN_F1 + n - 1;
    }
    return -1;
}

int bgi_script_parse(const char *s, void (*emit)(void *ctx, unsigned char b), void *ctx)
{
    int n = 0;
#define EMIT(b) do { if (emit) emit(ctx, (unsigned char)(b)); n++; } while (0)
    while (*s) {
        if (*s == '\\') {
            int c;
            switch (s[1]) {
            case 'r': c = 13; break;
            case 'n': c = 10; break;
            case 'e': c = 27; break;
            case 't': c = 9; break;
            case '\\': c = '\\'; break;
            case '{': c = '{'; break;
            default: return -EINVAL; /* unknown escape, or a lone trailing backslash */
            }
            EMIT(c);
            s += 2;
        } else if (*s == '{') {
            const char *end = strchr(s, '}');
            if (!end)
                return -EINVAL;
            int scan = scan_of(s + 1, (size_t)(end - s - 1));
            if (scan < 0)
                return -EINVAL;
            EMIT(0);
            EMIT(scan);
            s = end + 1;
        } else {
            EMIT(*s);
            s++;
        }
        if (n > (1 << 28))
            return -EINVAL; /* absurd; keeps the count an int */
    }
#undef EMIT
    return n;
}

static void emit_keyq(void *ctx, unsigned char b) { bgi_keyq_put(ctx, b); }

int bgi_input_parse_script(const char *script, bgi_keyq *q)
{
    int n = bgi_script_parse(script, NULL, NULL);
    if (n < 0)
        return n;
    if ((unsigned)n > bgi_keyq_room(q))
        return -ENOSPC; /* all or nothing, like the syntax check */
    bgi_script_parse(script, emit_keyq, q);
    return 0;
}

/* ---- the scripted source: the parsed bytes, fed into the queue as room allows ---- */

typedef struct script_src {
    unsigned char *bytes;
    size_t len, pos;
} script_src;

static void emit_buf(void *ctx, unsigned char b)
{
    script_src *p = ctx;
    p->bytes[p->len++] = b;
}

int bgi_script_source_open(bgi_input_source *s, const char *script, char *why, size_t whylen)
{
    int n = bgi_script_parse(script, NULL, NULL);
    if (n < 0) {
        snprintf(why, whylen, "BGI_INPUT: unknown {name} or \\ escape (see README)");
        return n;
    }
    script_src *p = calloc(1, sizeof *p);
    if (!p || !(p->bytes = malloc((size_t)n + 1))) {
        free(p);
        snprintf(why, whylen, "out of memory");
        return -ENOMEM;
    }
    bgi_script_parse(script, emit_buf, p);
    s->priv = p;
    return 0;
}

static int script_open(bgi_input_source *s, char *why, size_t whylen)
{
    const char *env = getenv("BGI_INPUT");
    if (!env || !*env) {
        snprintf(why, whylen, "BGI_INPUT is not set");
        return -ENOENT;
    }
    return bgi_script_source_open(s, env, why, whylen);
}

static void script_close(bgi_input_source *s)
{
    script_src *p = s->priv;
    if (p)
        free(p->bytes);
    free(p);
    s->priv = NULL;
}

static int script_fd(bgi_input_source *s) { return -1; }

static int script_read(bgi_input_source *s, bgi_keyq *q)
{
    script_src *p = s->priv;
    int added = 0;
    while (p->pos < p->len) {
        /* never split 0,scan across reads: the program could see a lone 0 */
        size_t need = p->bytes[p->pos] == 0 && p->pos + 1 < p->len ? 2 : 1;
        if (bgi_keyq_room(q) < need)
            return added;
        for (size_t i = 0; i < need; i++)
            bgi_keyq_put(q, p->bytes[p->pos++]);
        added += (int)need;
    }
    return added > 0 ? added : -1;
}

const bgi_input_source_ops bgi_source_script = {
    .name = "script",
    .open = script_open,
    .close = script_close,
    .fd = script_fd,
    .read = script_read,
};
