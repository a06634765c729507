/* termesc.c - terminal key sequences to getch() values (see termesc.h). */
#include <string.h>

#include "keymap.h"
#include "keys.h"
#include "termesc.h"

static void put_ext(bgi_keyq *q, int scan) { bgi_keyq_put_key(q, BGI_KEY_EXT(scan)); }

/* ESC [ n ~ (vt220 style): the key numbered n. */
static int tilde_scan(int n)
{
    switch (n) {
    case 1: case 7: return BGI_SCAN_HOME;
    case 2: return BGI_SCAN_INS;
    case 3: return BGI_SCAN_DEL;
    case 4: case 8: return BGI_SCAN_END;
    case 5: return BGI_SCAN_PGUP;
    case 6: return BGI_SCAN_PGDN;
    case 11: case 12: case 13: case 14: case 15: return BGI_SCAN_F1 + n - 11;
    case 17: case 18: case 19: case 20: case 21: return BGI_SCAN_F1 + 5 + n - 17;
    case 23: return BGI_SCAN_F11;
    case 24: return BGI_SCAN_F12;
    }
    return -1;
}

/* ESC [ X or ESC O X (cursor keys, xterm's F1..F4 and Home/End). */
static int final_scan(unsigned char f, int mod)
{
    bool ctrl = mod >= 5 && ((mod - 1) & 4);
    switch (f) {
    case 'A': return BGI_SCAN_UP;
    case 'B': return BGI_SCAN_DOWN;
    case 'C': return ctrl ? 116 : BGI_SCAN_RIGHT;
    case 'D': return ctrl ? 115 : BGI_SCAN_LEFT;
    case 'H': return BGI_SCAN_HOME;
    case 'F': return BGI_SCAN_END;
    case 'P': case 'Q': case 'R': case 'S': return BGI_SCAN_F1 + f - 'P';
    }
    return -1;
}

/* A complete sequence in e->buf: emit its key (unknown ones are dropped). */
static void finish(bgi_termesc *e, bgi_keyq *q)
{
    const unsigned char *s = e->buf;
    int len = e->len;
    e->len = 0;
    unsigned char f = s[len - 1];
    if (s[1] == '[' && len == 4 && s[2] == '[') { /* Linux console F1..F5: ESC [ [ A..E */
        if (f >= 'A' && f <= 'E')
            put_ext(q, BGI_SCAN_F1 + f - 'A');
        return;
    }
    /* parameters: n ; mod (SGR mouse: < b ; x ; y) */
    bool sgr = s[1] == '[' && len > 3 && s[2] == '<' && (f == 'M' || f == 'm');
    int p[4] = {0, 0, 0, 0}, np = 0;
    for (int i = 2 + sgr; i < len - 1; i++) {
        if (s[i] >= '0' && s[i] <= '9') {
            if (np == 0)
                np = 1;
            if (p[np - 1] < 1000)
                p[np - 1] = p[np - 1] * 10 + (s[i] - '0');
        } else if (s[i] == ';' && np < 4) {
            np = np ? np + 1 : 2;
        } else {
            return; /* private or intermediate bytes: not a key */
        }
    }
    if (sgr) {
        if (np == 3 && e->mouse)
            e->mouse(e->mouse_ctx, p[0], p[1], p[2], f == 'M');
        return;
    }
    int scan = f == '~' ? tilde_scan(p[0]) : final_scan(f, np >= 2 ? p[1] : 0);
    if (scan >= 0)
        put_ext(q, scan);
}

/* One byte of a string sequence (APC, DCS, OSC), ended by ST (ESC \\) or BEL. */
static void string_byte(bgi_termesc *e, unsigned char b)
{
    bool st = b == 7 || (b == '\\' && e->buf[e->len - 1] == 27);
    if (st) { /* whole: a reply, dropped */
        e->len = 0;
        return;
    }
    if (e->len >= (int)sizeof e->buf) {
        /* longer than any key: its middle is forgotten, the rest still
         * absorbed up to its end (the last byte kept: it may be ST's ESC) */
        e->buf[2] = e->buf[e->len - 1];
        e->len = 3;
    }
    e->buf[e->len++] = b;
}

static void put_unicode(bgi_keyq *q, unsigned cp)
{
    unsigned char c = bgi_cp437_from_unicode(cp);
    if (c)
        bgi_keyq_put(q, c);
}

static void plain(bgi_keyq *q, unsigned char b)
{
    bgi_keyq_put(q, b == 127 ? 8 : b);
}

void bgi_termesc_feed(bgi_termesc *e, unsigned char b, bgi_keyq *q)
{
    if (e->utf8_left) {
        if ((b & 0xc0) == 0x80) {
            e->utf8 = (e->utf8 << 6) | (b & 0x3f);
            if (--e->utf8_left == 0)
                put_unicode(q, e->utf8);
            return;
        }
        e->utf8_left = 0; /* broken character: dropped, b starts afresh */
    }
    if (e->len == 0) {
        if (b == 27) {
            e->buf[e->len++] = b;
        } else if (b >= 0xc2 && b <= 0xf4) {
            e->utf8 = b & (b >= 0xf0 ? 0x07 : b >= 0xe0 ? 0x0f : 0x1f);
            e->utf8_left = b >= 0xf0 ? 3 : b >= 0xe0 ? 2 : 1;
        } else if (b < 0x80) {
            plain(q, b);
        } /* stray continuation bytes and invalid leads are dropped */
        return;
    }
    if (e->len >= 2 && (e->buf[1] == '_' || e->buf[1] == 'P' || e->buf[1] == ']')) {
        string_byte(e, b);
        return;
    }
    if (e->len == 1) {
        /* a terminal's string reply (the kitty graphics answer ESC _ G ...
         * ESC \, DCS and OSC answers) that came after the backend stopped
         * waiting: it is dropped once whole; typed (Alt+_, Alt+P, Alt+])
         * it stays unfinished and the timeout gives its keys as before */
        if (b == '_' || b == 'P' || b == ']') {
            e->buf[e->len++] = b;
            return;
        }
        if (b == '[' || b == 'O') {
            e->buf[e->len++] = b;
            return;
        }
        /* ESC then a key: Esc, then that key (Alt+key on most terminals) */
        e->len = 0;
        bgi_keyq_put(q, 27);
        bgi_termesc_feed(e, b, q);
        return;
    }
    if (e->len == 2 && e->buf[1] == 'O') {
        e->buf[e->len++] = b;
        int scan = final_scan(b, 0);
        e->len = 0;
        if (scan >= 0)
            put_ext(q, scan);
        return;
    }
    if (e->len == 2 && b == '[') { /* ESC [ [ : one more letter follows */
        e->buf[e->len++] = b;
        return;
    }
    if (e->len == 3 && e->buf[2] == '[') {
        e->buf[e->len++] = b;
        finish(e, q);
        return;
    }
    if (e->len >= (int)sizeof e->buf) { /* absurdly long: drop it */
        e->len = 0;
        return;
    }
    e->buf[e->len++] = b;
    if (b >= 0x40 && b <= 0x7e)
        finish(e, q);
    else if (b < 0x20 || b > 0x7e) /* not part of a CSI: drop what came */
        e->len = 0;
}

void bgi_termesc_flush(bgi_termesc *e, bgi_keyq *q)
{
    e->utf8_left = 0;
    int len = e->len;
    e->len = 0;
    if (len == 0)
        return;
    /* ESC alone is Esc; "ESC [" typed slowly is Esc then '[' (Alt+[) */
    for (int i = 0; i < len; i++)
        bgi_keyq_put(q, e->buf[i]);
}
