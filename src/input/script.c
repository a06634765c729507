/*
 * script.c - BGI_INPUT scripts: the parser and the scripted source.
 *
 * Syntax: every character stands for itself, except
 *   \r 13  \n 10  \e 27  \t 9  \\ backslash  \{ a literal brace
 *   {bs} 8  {tab} 9  {enter} 13  {esc} 27  {space} 32
 *   {up} {down} {left} {right} {home} {end} {pgup} {pgdn} {ins} {del}
 *   {f1}..{f12}        an extended key: 0 then its scan code
 * and the mouse (X,Y in pixels of the logical screen, 0..32767):
 *   {move X,Y}                          the pointer to X,Y
 *   {ldown} {lup} {rdown} {rup} {mdown} {mup}   a button pressed / released
 *   {click} {rclick} {mclick} {dblclick}        pressed, then released
 *   each of these with an optional position first: {click 100,200}.
 * Names are matched case-insensitively. Anything else after a backslash or
 * in braces is an error that names the character where it starts (1 for
 * the first): a script is the whole of a run's keys, so one wrong key
 * would make every later one land somewhere else.
 *
 * Mouse events are steps the program must be able to see one by one, as
 * it would a hand on a real mouse, so they are paced by the program: a
 * step happens only once every key before it was taken from the queue,
 * and then at the next look at the input: a key poll (getch, kbhit) or a
 * mouse query that already saw the present state (mousex after mousex,
 * INT 33h function 3 after function 3; mousex then mousey read one
 * position; the state before the first step counts as seen, so a
 * program's first look sees the first step, while a position the
 * program set itself, by INT 33h function 4, is new to every query). Keys after a step wait for it. A click is two steps (the
 * press, then the release), so a program polling the buttons sees the
 * button held once. Double clicks are told by the script's own clock: a
 * second press 1 s after the first is not one, {dblclick} is.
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
#define MOUSE_NAMES "{move X,Y} {ldown} {lup} {rdown} {rup} {mdown} {mup} {click} {rclick} " \
                    "{mclick} {dblclick}, these with an optional X,Y"

enum { M_MOVE, M_DOWN, M_UP, M_CLICK, M_DBLCLICK };
static const struct { const char *name; int what, button; } mouse_names[] = {
    {"move", M_MOVE, 0},     {"ldown", M_DOWN, 0},   {"lup", M_UP, 0},
    {"rdown", M_DOWN, 1},    {"rup", M_UP, 1},       {"mdown", M_DOWN, 2},
    {"mup", M_UP, 2},        {"click", M_CLICK, 0},  {"rclick", M_CLICK, 1},
    {"mclick", M_CLICK, 2},  {"dblclick", M_DBLCLICK, 0},
};
#define POS_MAX 32767 /* INT 33h's registers are 16-bit signed */
#define STEP_MS 1000u /* script time between steps: never a double click */
#define DBL_MS 100u   /* between the steps of {dblclick} */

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

/* One number 0..POS_MAX of at most 5 digits at p[0..len); its length, or 0. */
static size_t number(const char *p, size_t len, int *v)
{
    size_t i = 0;
    long n = 0;
    while (i < len && i < 6 && p[i] >= '0' && p[i] <= '9')
        n = n * 10 + (p[i++] - '0');
    if (i == 0 || i > 5 || n > POS_MAX)
        return 0;
    *v = (int)n;
    return i;
}

/* " X,Y" filling all of p[0..len); false if it is anything else. */
static bool position(const char *p, size_t len, int *x, int *y)
{
    if (len < 4 || p[0] != ' ')
        return false;
    size_t a = number(p + 1, len - 1, x);
    if (!a || 1 + a >= len || p[1 + a] != ',')
        return false;
    size_t b = number(p + 2 + a, len - 2 - a, y);
    return b && 2 + a + b == len;
}

/* The mouse event {body} (len characters, at s[at]) as actions to sink.
 * Returns 1 if it is one, 0 if body names no mouse event, or -EINVAL. */
static int mouse_event(const char *body, size_t len, size_t at, const bgi_script_sink *sink, int *nmouse,
                       char *why, size_t whylen)
{
    size_t nl = 0;
    while (nl < len && body[nl] != ' ')
        nl++;
    int what = -1, button = 0;
    for (size_t i = 0; i < sizeof mouse_names / sizeof mouse_names[0]; i++)
        if (strlen(mouse_names[i].name) == nl && strncasecmp(mouse_names[i].name, body, nl) == 0) {
            what = mouse_names[i].what;
            button = mouse_names[i].button;
        }
    if (what < 0)
        return 0;
    int x = 0, y = 0;
    bool at_pos = nl < len;
    int shownlen = len > 24 ? 24 : (int)len;
    if (at_pos && !position(body + nl, len - nl, &x, &y))
        return fail(why, whylen, at, "{%.*s%s}: the position is not X,Y (two numbers 0..%d after one space, "
                    "e.g. {%.*s 100,200})", shownlen, body, len > 24 ? "..." : "", POS_MAX, (int)nl, body);
    if (what == M_MOVE && !at_pos)
        return fail(why, whylen, at, "{move} needs a position: {move X,Y}, e.g. {move 100,200}");

    bgi_script_mouse a[6];
    int n = 0;
    if (at_pos)
        a[n++] = (bgi_script_mouse){.op = BGI_SCRIPT_MOVE, .x = x, .y = y};
    static const int presses[] = {[M_DOWN] = 1, [M_UP] = 0, [M_CLICK] = 1, [M_DBLCLICK] = 2};
    if (what == M_UP) {
        a[n++] = (bgi_script_mouse){.op = BGI_SCRIPT_UP, .button = button, .joins = at_pos};
    } else if (what != M_MOVE) {
        for (int k = 0; k < presses[what]; k++) {
            bool first = k == 0;
            a[n++] = (bgi_script_mouse){.op = BGI_SCRIPT_DOWN, .button = button, .joins = first && at_pos,
                                        .dt_ms = first ? 0 : DBL_MS};
            if (what != M_DOWN)
                a[n++] = (bgi_script_mouse){.op = BGI_SCRIPT_UP, .button = button,
                                            .dt_ms = what == M_DBLCLICK ? DBL_MS : 0};
        }
    }
    for (int i = 0; i < n; i++) {
        a[i].at = at;
        if (!a[i].joins && !a[i].dt_ms)
            a[i].dt_ms = STEP_MS;
        if (sink && sink->mouse)
            sink->mouse(sink->ctx, &a[i]);
    }
    if (nmouse)
        *nmouse += n;
    return 1;
}

int bgi_script_parse(const char *script, const bgi_script_sink *sink, int *nmouse, char *why, size_t whylen)
{
    const char *s = script;
    int n = 0, nm = 0;
    char sb[8];
#define EMIT(b) do { if (sink && sink->key) sink->key(sink->ctx, (unsigned char)(b)); n++; } while (0)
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
            if (k) {
                for (int i = 0; i < k; i++)
                    EMIT(key[i]);
            } else {
                int m = mouse_event(s + 1, len, at, sink, &nm, why, whylen);
                if (m < 0)
                    return m;
                if (m == 0)
                    return fail(why, whylen, at, "unknown key {%.*s%s} (keys: " KNOWN_NAMES "; mouse: " MOUSE_NAMES ")",
                                shownlen, s + 1, len > 20 ? "..." : "");
            }
            s = end + 1;
        } else {
            EMIT(*s);
            s++;
        }
        if (n > (1 << 28) || nm > (1 << 26))
            return fail(why, whylen, at, "longer than 256M keys"); /* keeps the counts ints */
    }
#undef EMIT
    if (nmouse)
        *nmouse = nm;
    return n;
}

static void emit_keyq(void *ctx, unsigned char b) { bgi_keyq_put(ctx, b); }

int bgi_input_parse_script(const char *script, bgi_keyq *q)
{
    int nm = 0;
    int n = bgi_script_parse(script, NULL, &nm, NULL, 0);
    if (n < 0)
        return n;
    if (nm > 0)
        return -ENOTSUP; /* mouse steps need the scripted source's pacing */
    if ((unsigned)n > bgi_keyq_room(q))
        return -ENOSPC; /* all or nothing, like the syntax check */
    bgi_script_sink sink = {.key = emit_keyq, .ctx = q};
    bgi_script_parse(script, &sink, NULL, NULL, 0);
    return 0;
}

/* ---- the scripted source: the parsed bytes, fed into the queue as room allows,
 * and the mouse steps between them, paced by the program's looks ---- */

typedef struct script_act {
    size_t before; /* the bytes that come before it */
    bgi_script_mouse m;
} script_act;

typedef struct script_src {
    unsigned char *bytes;
    size_t len, pos;
    script_act *acts;
    size_t nacts, next;
    bgi_mouse *mouse; /* NULL: the steps are taken and do nothing */
    uint32_t seen;    /* which looks saw the present state (bgi_script_source_look) */
    uint64_t clock_ms;
} script_src;

static void emit_buf(void *ctx, unsigned char b)
{
    script_src *p = ctx;
    p->bytes[p->len++] = b;
}

static void emit_act(void *ctx, const bgi_script_mouse *m)
{
    script_src *p = ctx;
    p->acts[p->nacts++] = (script_act){.before = p->len, .m = *m};
}

int bgi_script_source_open(bgi_input_source *s, const char *script, char *why, size_t whylen)
{
    int nm = 0;
    int n = bgi_script_parse(script, NULL, &nm, why, whylen);
    if (n < 0)
        return n;
    script_src *p = calloc(1, sizeof *p);
    if (!p || !(p->bytes = malloc((size_t)n + 1)) || !(p->acts = calloc((size_t)nm + 1, sizeof *p->acts))) {
        if (p)
            free(p->bytes);
        free(p);
        snprintf(why, whylen, "out of memory");
        return -ENOMEM;
    }
    bgi_script_sink sink = {.key = emit_buf, .mouse = emit_act, .ctx = p};
    bgi_script_parse(script, &sink, NULL, NULL, 0);
    p->clock_ms = STEP_MS;
    p->seen = ~0u;
    s->priv = p;
    return 0;
}

bool bgi_script_source_has_mouse(const bgi_input_source *s)
{
    const script_src *p = s->priv;
    return p && p->nacts > 0;
}

void bgi_script_source_attach(bgi_input_source *s, bgi_mouse *m)
{
    script_src *p = s->priv;
    if (!p || !p->nacts)
        return;
    p->mouse = m;
    /* a script that moves the mouse is a mouse: INT 33h reset says installed */
    pthread_mutex_lock(&m->lock);
    m->present = true;
    m->serial++;
    pthread_mutex_unlock(&m->lock);
}

/* Applies the next step: its first action and those that join it. */
static void step(script_src *p)
{
    do {
        const bgi_script_mouse *a = &p->acts[p->next++].m;
        p->clock_ms += a->dt_ms;
        bgi_mouse *m = p->mouse;
        if (!m)
            continue;
        if (a->op == BGI_SCRIPT_MOVE) {
            pthread_mutex_lock(&m->lock);
            int w = m->w, h = m->h;
            pthread_mutex_unlock(&m->lock);
            if (a->x >= w || a->y >= h)
                bgi_log_info("BGI_INPUT, character %zu: %d,%d is outside the %dx%d screen; the pointer "
                             "stops at its edge", a->at + 1, a->x, a->y, w, h);
            bgi_mouse_warp(m, a->x, a->y);
        } else {
            bgi_mouse_button(m, a->button, a->op == BGI_SCRIPT_DOWN, p->clock_ms);
        }
    } while (p->next < p->nacts && p->acts[p->next].m.joins);
    p->seen = 0;
}

/* A step may happen now: every key before it was taken. */
static bool step_due(const script_src *p, const bgi_keyq *q)
{
    return p->next < p->nacts && p->pos == p->acts[p->next].before && bgi_keyq_empty(q);
}

void bgi_script_source_look(bgi_input_source *s, bgi_keyq *q, unsigned what)
{
    script_src *p = s->priv;
    uint32_t bit = 1u << (what % 32);
    if (!p)
        return;
    if ((p->seen & bit) && step_due(p, q))
        step(p);
    p->seen |= bit;
}

void bgi_script_source_changed(bgi_input_source *s)
{
    script_src *p = s->priv;
    if (p)
        p->seen = 0;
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
    if (p) {
        free(p->bytes);
        free(p->acts);
    }
    free(p);
    s->priv = NULL;
}

static int script_fd(bgi_input_source *s) { return -1; }

static int script_read(bgi_input_source *s, bgi_keyq *q)
{
    script_src *p = s->priv;
    int added = 0;
    size_t stop = p->next < p->nacts ? p->acts[p->next].before : p->len;
    while (p->pos < stop) {
        /* never split 0,scan across reads: the program could see a lone 0 */
        size_t need = p->bytes[p->pos] == 0 && p->pos + 1 < stop ? 2 : 1;
        if (bgi_keyq_room(q) < need)
            return added;
        for (size_t i = 0; i < need; i++)
            bgi_keyq_put(q, p->bytes[p->pos++]);
        added += (int)need;
    }
    if (step_due(p, q)) {
        step(p); /* one per read: the program looks before the next */
        return added;
    }
    return added > 0 || p->pos < p->len || p->next < p->nacts ? added : -1;
}

/* While steps wait, read again at once (a getch waiting on evdev would
 * otherwise sleep until a real key). */
static int script_timeout(bgi_input_source *s)
{
    const script_src *p = s->priv;
    return p && p->next < p->nacts ? 0 : -1;
}

const bgi_input_source_ops bgi_source_script = {
    .name = "script",
    .open = script_open,
    .close = script_close,
    .fd = script_fd,
    .read = script_read,
    .timeout_ms = script_timeout,
};
