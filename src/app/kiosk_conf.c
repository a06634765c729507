/*
 * kiosk_conf.c - the parser of /etc/bgilab/kiosk.conf (format: bgilab(1)).
 *
 * "key = value" lines, '#' comments, blank lines. Everything an admin can
 * get wrong is said once, with the file and line, and the setting keeps its
 * default: a lab kiosk that refuses to start over a typo is worse than one
 * that starts with the defaults and says why on its screen.
 */
#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "kiosk_conf.h"

enum { LINE_MAX_LEN = 4096, IDLE_MAX = 86400, MODE_MAX = 16384 };

void kiosk_conf_defaults(struct kiosk_conf *c)
{
    memset(c, 0, sizeof *c);
    c->report = stderr;
    c->idle_s = 300;
    /* Not the library's Ctrl+Alt+Backspace, which students know from their
     * own programs: leaving the kiosk is the instructor's business. */
    snprintf(c->exit_chord, sizeof c->exit_chord, "ctrl+alt+shift+f12");
    snprintf(c->keymap, sizeof c->keymap, "console");
}

static void problem(struct kiosk_conf *c, const char *origin, int line, const char *fmt, ...)
{
    char msg[320];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (c->report && line > 0)
        fprintf(c->report, "bgilab kiosk: %s:%d: %s\n", origin, line, msg);
    else if (c->report)
        fprintf(c->report, "bgilab kiosk: %s: %s\n", origin, msg);
    if (c->nproblems++ == 0) {
        if (line > 0)
            snprintf(c->problems, sizeof c->problems, "%s:%d: %s", origin, line, msg);
        else
            snprintf(c->problems, sizeof c->problems, "%s: %s", origin, msg);
    }
}

/* Printable form of a value for messages (the file may hold any byte). */
static const char *shown(const char *v, char *buf, size_t len)
{
    size_t o = 0;
    for (const char *p = v; *p; p++) {
        unsigned char ch = (unsigned char)*p;
        if (o + 8 >= len) {
            memcpy(buf + o, "...", 4);
            return buf;
        }
        o += (size_t)snprintf(buf + o, len - o, ch >= 32 && ch < 127 ? "%c" : "\\x%02x", ch);
    }
    buf[o] = '\0';
    return buf;
}

static int parse_uint(const char *v, unsigned max, unsigned *out)
{
    if (!isdigit((unsigned char)*v))
        return -1;
    errno = 0;
    char *end;
    unsigned long n = strtoul(v, &end, 10);
    if (errno || *end || n > max)
        return -1;
    *out = (unsigned)n;
    return 0;
}

/* The chord grammar BGI_QUIT_CHORD takes (src/input/kbd.c): modifiers
 * shift, ctrl, alt and one key: a letter, f1..f12 or a named key. */
/* WIDTHxHEIGHT, each 1..MODE_MAX. */
static int parse_mode(const char *v, unsigned *w, unsigned *h)
{
    char num[16];
    size_t a = strcspn(v, "x");
    if (a == 0 || a >= sizeof num || v[a] != 'x')
        return -1;
    memcpy(num, v, a);
    num[a] = '\0';
    if (parse_uint(num, MODE_MAX, w) < 0 || parse_uint(v + a + 1, MODE_MAX, h) < 0)
        return -1;
    return *w > 0 && *h > 0 ? 0 : -1;
}

static int chord_ok(const char *v)
{
    static const char *const named[] = {"backspace", "delete", "del", "esc", "escape",
                                        "pause", "end", "home"};
    if (!strcasecmp(v, "none"))
        return 1;
    int keys = 0;
    const char *p = v;
    for (;;) {
        size_t n = strcspn(p, "+");
        char w[16];
        if (n == 0 || n >= sizeof w)
            return 0;
        memcpy(w, p, n);
        w[n] = '\0';
        int key = 0;
        if (!strcasecmp(w, "shift") || !strcasecmp(w, "ctrl") || !strcasecmp(w, "alt"))
            ;
        else if (n == 1 && isalpha((unsigned char)w[0]))
            key = 1;
        else if ((w[0] == 'f' || w[0] == 'F') && n <= 3 && atoi(w + 1) >= 1 && atoi(w + 1) <= 12 &&
                 strspn(w + 1, "0123456789") == n - 1 && w[1] != '0')
            key = 1;
        else {
            for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
                key |= !strcasecmp(w, named[i]);
            if (!key)
                return 0;
        }
        keys += key;
        p += n;
        if (*p == '\0')
            break;
        p++;
    }
    return keys == 1;
}

static void set_menu(struct kiosk_conf *c, const char *v, const char *origin, int line)
{
    struct kiosk_conf tmp;
    int n = 0;
    char word[128], buf[160];
    const char *p = v;
    while (*p) {
        p += strspn(p, ", \t");
        size_t w = strcspn(p, ", \t");
        if (w == 0)
            break;
        if (w >= sizeof word) {
            memcpy(word, p, sizeof word - 1);
            word[sizeof word - 1] = '\0';
            problem(c, origin, line, "experiments: '%s...' is too long for a name; left out",
                    shown(word, buf, 40));
            p += w;
            continue;
        }
        memcpy(word, p, w);
        word[w] = '\0';
        p += w;
        const struct lab_module *m = lab_find(word);
        if (!m) {
            problem(c, origin, line, "experiments: no experiment '%s' (see bgilab list); left out",
                    shown(word, buf, sizeof buf));
            continue;
        }
        int dup = 0;
        for (int i = 0; i < n; i++)
            dup |= tmp.menu[i] == m;
        if (dup) {
            problem(c, origin, line, "experiments: '%s' is listed twice; shown once", m->name);
            continue;
        }
        if (n == KIOSK_CONF_MAX_MENU) {
            problem(c, origin, line, "experiments: more than %d; the rest left out",
                    KIOSK_CONF_MAX_MENU);
            break;
        }
        tmp.menu[n++] = m;
    }
    if (n == 0) {
        problem(c, origin, line, "experiments: none usable; showing all of them");
        c->nmenu = 0;
        return;
    }
    memcpy(c->menu, tmp.menu, (size_t)n * sizeof tmp.menu[0]);
    c->nmenu = n;
}

static void set_key(struct kiosk_conf *c, const char *key, const char *v, const char *origin, int line)
{
    char buf[160];
    if (!strcmp(key, "experiments")) {
        set_menu(c, v, origin, line);
    } else if (!strcmp(key, "idle")) {
        if (parse_uint(v, IDLE_MAX, &c->idle_s) < 0)
            problem(c, origin, line, "idle: '%s' is not a number of seconds (0..%d); using %u",
                    shown(v, buf, sizeof buf), IDLE_MAX, c->idle_s);
    } else if (!strcmp(key, "exit-chord")) {
        if (strlen(v) < sizeof c->exit_chord && chord_ok(v))
            snprintf(c->exit_chord, sizeof c->exit_chord, "%s", v);
        else
            problem(c, origin, line, "exit-chord: '%s' is not a chord (e.g. ctrl+alt+shift+f12, "
                    "none); using %s", shown(v, buf, sizeof buf), c->exit_chord);
    } else if (!strcmp(key, "keymap")) {
        if (!strcmp(v, "console") || !strcmp(v, "us"))
            snprintf(c->keymap, sizeof c->keymap, "%s", v);
        else
            problem(c, origin, line, "keymap: '%s' is neither console nor us; using %s",
                    shown(v, buf, sizeof buf), c->keymap);
    } else if (!strcmp(key, "mode")) {
        unsigned w, h;
        if (!strcmp(v, "auto"))
            c->mode_w = c->mode_h = 0;
        else if (parse_mode(v, &w, &h) == 0)
            c->mode_w = w, c->mode_h = h;
        else
            problem(c, origin, line, "mode: '%s' is not auto or WIDTHxHEIGHT (e.g. 1024x768); "
                    "using %s", shown(v, buf, sizeof buf), c->mode_w ? "the one before" : "auto");
    } else {
        problem(c, origin, line, "unknown setting '%s' (experiments, idle, exit-chord, keymap, "
                "mode); ignored", shown(key, buf, 40));
    }
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
        s[--n] = '\0';
    return s;
}

int kiosk_conf_parse(struct kiosk_conf *c, const char *text, size_t len, const char *origin)
{
    int before = c->nproblems;
    char line[LINE_MAX_LEN + 1];
    size_t pos = 0;
    for (int no = 1; pos < len; no++) {
        const char *nl = memchr(text + pos, '\n', len - pos);
        size_t n = nl ? (size_t)(nl - (text + pos)) : len - pos;
        const char *src = text + pos;
        pos += n + (nl != NULL);
        if (n > LINE_MAX_LEN) {
            problem(c, origin, no, "line longer than %d bytes; ignored", LINE_MAX_LEN);
            continue;
        }
        if (memchr(src, '\0', n)) {
            problem(c, origin, no, "a NUL byte (not a text file?); line ignored");
            continue;
        }
        memcpy(line, src, n);
        line[n] = '\0';
        char *hash = strchr(line, '#');
        if (hash)
            *hash = '\0';
        char *s = trim(line);
        if (!*s)
            continue;
        char *eq = strchr(s, '=');
        char buf[160];
        if (!eq) {
            problem(c, origin, no, "'%s' is not 'key = value'; ignored", shown(s, buf, 60));
            continue;
        }
        *eq = '\0';
        char *key = trim(s), *val = trim(eq + 1);
        if (!*key) {
            problem(c, origin, no, "a value without a key; ignored");
            continue;
        }
        set_key(c, key, val, origin, no);
    }
    return c->nproblems - before;
}

int kiosk_conf_load(struct kiosk_conf *c, const char *path, int required)
{
    kiosk_conf_defaults(c);
    FILE *f = fopen(path, "rb");
    if (!f) {
        if (errno != ENOENT || required)
            problem(c, path, 0, "%s; using the defaults", strerror(errno));
        return c->nproblems;
    }
    /* A configuration is small; a huge file is a mistake (or /dev/zero). */
    enum { MAX = 1 << 20 };
    char *buf = malloc(MAX);
    size_t n = buf ? fread(buf, 1, MAX, f) : 0;
    int toolong = buf && n == MAX && fgetc(f) != EOF, err = ferror(f);
    fclose(f);
    if (!buf || err) {
        problem(c, path, 0, "%s; using the defaults", buf ? "read error" : strerror(ENOMEM));
        free(buf);
        return c->nproblems;
    }
    kiosk_conf_parse(c, buf, n, path);
    if (toolong)
        problem(c, path, 0, "longer than 1 MiB; the rest ignored");
    free(buf);
    return c->nproblems;
}

void kiosk_conf_apply(const struct kiosk_conf *c)
{
    setenv("BGI_QUIT_CHORD", c->exit_chord, 1);
    if (!strcmp(c->keymap, "us"))
        setenv("BGI_KEYMAP", "us", 1);
    if (c->mode_w) {
        char m[32];
        snprintf(m, sizeof m, "%ux%u", c->mode_w, c->mode_h);
        setenv("BGI_MODE", m, 1);
    }
}
