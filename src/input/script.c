/*
 * script.c - BGI_INPUT scripts: the parser and the scripted source.
 *
 * Syntax: every character stands for itself, except
 *   \r 13  \n 10  \e 27  \t 9  \\ backslash  \{ a literal brace
 *   {bs} 8  {tab} 9  {enter} 13  {esc} 27  {space} 32
 *   {up} {down} {left} {right} {home} {end} {pgup} {pgdn} {ins} {del}
 *   {f1}..{f12}        an extended key: 0 then its scan code.
 * Names are matched case-insensitively. Anything else after a backslash or
 * in braces is an error that names the character where it starts (1 for
 * the first): a script is the whole of a run's keys, so one wrong key
 * would make every later one land somewhere else.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "../base/log.h"
#include "input_int.h"

/* scan == 0: the plain byte `byte`; otherwise the extended key 0, scan. */
static const struct { const char *name; unsigned char byte, scan; } names[] = {
    {"up", 0, BGI_SCAN_UP},       {"down", 0, BGI_SCAN_DOWN}, {"left", 0, BGI_SCAN_LEFT},
    {"right", 0, BGI_SCAN_RIGHT}, {"home", 0, BGI_SCAN_HOME}, {"end", 0, BGI_SCAN_END},
    {"pgup", 0, BGI_SCAN_PGUP},   {"pgdn", 0, BGI_SCAN_PGDN}, {"ins", 0, BGI_SCAN_INS},
    {"del", 0, BGI_SCAN_DEL},     {"bs", 8, 0},               {"tab", 9, 0},
    {"enter", 13, 0},             {"esc", 27, 0},             {"space", ' ', 0},
};
#define KNOWN_NAMES "{up} {down} {left} {right} {home} {end} {pgup} {pgdn} {ins} {del} " \
                    "{f1}..{f12} {bs} {tab} {enter} {esc} {space}"

/* {name} (len characters) as getch() bytes into out[0..2); returns how
 * many (1 or 2), or 0 for an unknown name. */
static int key_of(const char *name, size_t len, unsigned char out[2])
{
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        if (strlen(names[i].name) == len && strncasecmp(names[i].name, name, len) == 0) {
            if (!names[i].scan) {
                out[0] = names[i].byte;
                return 1;
            }
            out[0] = 0;
            out[1] = names[i].scan;
            return 2;
        }
    }
    /* f1..f12, no leading zero */
    if ((len == 2 || len == 3) && (name[0] == 'f' || name[0] == 'F') && name[1] != '0') {
        int n = 0;
        for (size_t i = 1; i < len; i++) {
            if (name[i] < '0' || name[i] > '9')
                return 0;
            n = n * 10 + (name[i] - '0');
        }
        if (n >= 1 && n <= 12) {
            out[0] = 0;
            out[1] = (unsigned char)(n <= 10 ? BGI_SCAN_F1 + n - 1 : BGI_SCAN_F11 + n - 11);
            return 2;
        }
    }
    return 0;
}

/* The error at s[at] (1-based in the message). Returns -EINVAL. */
static int fail(char *why, size_t whylen, size_t at, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int fail(char *why, size_t whylen, size_t at, const char *fmt, ...)
{
    if (why && whylen) {
        int k = snprintf(why, whylen, "BGI_INPUT, character %zu: ", at + 1);
        if (k > 0 && (size_t)k < whylen) {
            va_list ap;
            va_start(ap, fmt);
            vsnprintf(why + k, whylen - (size_t)k, fmt, ap);
            va_end(ap);
        }
    }
    return -EINVAL;
}

/* A byte as the message shows it: itself if printable, else \xHH. */
static const char *shown(unsigned char c, char buf[8])
{
    if (c >= 0x20 && c < 0x7f)
        snprintf(buf, 8, "%c", c);
    else
        snprintf(buf, 8, "\\x%02x", c);
    return buf;
}

int bgi_script_parse(const char *script, void (*emit)(void *ctx, unsigned char b), void *ctx,
                     char *why, size_t whylen)
{
    const char *s = script;
    int n = 0;
    char sb[8];
#define EMIT(b) do { if (emit) emit(ctx, (unsigned char)(b)); n++; } while (0)
    while (*s) {
        size_t at = (size_t)(s - script);
        if (*s == '\\') {
            int c;
            switch (s[1]) {
            case 'r': c = 13; break;
            case 'n': c = 10; break;
            case 'e': c = 27; break;
            case 't': c = 9; break;
            case '\\': c = '\\'; break;
            case '{': c = '{'; break;
            case 0:
                return fail(why, whylen, at, "the script ends in a lone \\ (a backslash is \\\\)");
            default:
                return fail(why, whylen, at, "unknown escape \\%s (escapes: \\r \\n \\e \\t \\\\ \\{; "
                            "Backspace is {bs})", shown((unsigned char)s[1], sb));
            }
            EMIT(c);
            s += 2;
        } else if (*s == '{') {
            const char *end = strchr(s, '}');
            size_t len = end ? (size_t)(end - s - 1) : strlen(s + 1);
            int shownlen = len > 20 ? 20 : (int)len;
            if (!end)
                return fail(why, whylen, at, "\"{%.*s%s\" has no closing } (a literal brace is \\{)",
                            shownlen, s + 1, len > 20 ? "..." : "");
            unsigned char key[2];
            int k = key_of(s + 1, len, key);
            if (!k)
                return fail(why, whylen, at, "unknown key {%.*s%s} (keys: " KNOWN_NAMES ")", shownlen, s + 1,
                            len > 20 ? "..." : "");
            for (int i = 0; i < k; i++)
                EMIT(key[i]);
            s = end + 1;
        } else {
            EMIT(*s);
            s++;
        }
        if (n > (1 << 28))
            return fail(why, whylen, at, "longer than 256M keys"); /* keeps the count an int */
    }
#undef EMIT
    return n;
}

static void emit_keyq(void *ctx, unsigned char b) { bgi_keyq_put(ctx, b); }

int bgi_input_parse_script(const char *script, bgi_keyq *q)
{
    int n = bgi_script_parse(script, NULL, NULL, NULL, 0);
    if (n < 0)
        return n;
    if ((unsigned)n > bgi_keyq_room(q))
        return -ENOSPC; /* all or nothing, like the syntax check */
    bgi_script_parse(script, emit_keyq, q, NULL, 0);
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
    int n = bgi_script_parse(script, NULL, NULL, why, whylen);
    if (n < 0)
        return n;
    script_src *p = calloc(1, sizeof *p);
    if (!p || !(p->bytes = malloc((size_t)n + 1))) {
        free(p);
        snprintf(why, whylen, "out of memory");
        return -ENOMEM;
    }
    bgi_script_parse(script, emit_buf, p, NULL, 0);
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

int bgi_input_check_script_env(char *why, size_t whylen)
{
    const char *env = getenv("BGI_INPUT");
    if (!env || !*env)
        return 0;
    int n = bgi_script_parse(env, NULL, NULL, why, whylen);
    return n < 0 ? n : 0;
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
