/*
 * term-reply.c - the terminal's answers to the backend's queries (term.h).
 *
 * Replies are control sequences: CSI ... final (DA1 "ESC [ ? 62 ; 4 c",
 * XTWINOPS "ESC [ 4 ; h ; w t", DECRQM "ESC [ ? 1016 ; 2 $ y") and the
 * kitty graphics reply, an APC "ESC _ G i=31 ; OK ESC \". Anything else
 * (keys typed meanwhile, replies we did not ask for) is skipped.
 */
#include <errno.h>
#include <string.h>

#include "term.h"

const char bgi_term_queries[] =
    "\033_Gi=31,s=1,v=1,a=q,t=d,f=24;AAAA\033\\" /* kitty graphics: answers OK if it can */
    "\033[14t"                                  /* text area in pixels */
    "\033[16t"                                  /* cell size in pixels */
    "\033[18t"                                  /* text area in cells */
    "\033[?1016$p"                              /* is the SGR pixel mouse mode known? */
    "\033[?1;3;256S"  /* XTSMGRAPHICS: 256 sixel colour registers (a VT340 has 16); the
                          reply must come now, while echo is off, not on the screen */
    "\033[c";                                   /* DA1: the fence */

static const char *const names[] = { "symbols", "sixel", "kitty", "iterm" };

const char *bgi_term_mode_name(bgi_term_mode m)
{
    return (unsigned)m < sizeof names / sizeof names[0] ? names[m] : "?";
}

int bgi_term_mode_parse(const char *s, bgi_term_mode *m)
{
    for (unsigned i = 0; s && i < sizeof names / sizeof names[0]; i++)
        if (strcmp(s, names[i]) == 0) {
            *m = (bgi_term_mode)i;
            return 0;
        }
    if (s && strcmp(s, "sixels") == 0) {
        *m = BGI_TERM_SIXEL;
        return 0;
    }
    return -EINVAL;
}

enum { GROUND, ESC, CSI, APC, APC_ESC };

void bgi_term_parser_init(bgi_term_parser *p)
{
    memset(p, 0, sizeof *p);
    p->r.pixel_mouse = -1;
}

/* Up to 8 numeric parameters of a CSI body (after an optional '?'). */
static int params(const unsigned char *s, int n, int *v, int max)
{
    int np = 0;
    bool in = false;
    for (int i = 0; i < n; i++) {
        if (s[i] >= '0' && s[i] <= '9') {
            if (!in) {
                if (np == max)
                    return np;
                v[np++] = 0;
                in = true;
            }
            if (v[np - 1] < 100000)
                v[np - 1] = v[np - 1] * 10 + (s[i] - '0');
        } else if (s[i] == ';') {
            if (!in) {
                if (np == max)
                    return np;
                v[np++] = 0;
            }
            in = false;
        } else {
            break;
        }
    }
    return np;
}

static void csi_done(bgi_term_parser *p, unsigned char final)
{
    const unsigned char *s = p->buf;
    int n = p->len;
    int v[8] = { 0 };
    bool priv = n > 0 && s[0] == '?';
    int np = params(s + priv, n - priv, v, 8);
    bgi_term_reply *r = &p->r;
    if (final == 'c' && priv) {
        r->da1 = true;
        for (int i = 1; i < np; i++)
            if (v[i] == 4)
                r->sixel = true;
    } else if (final == 't' && !priv && np == 3 && v[1] > 0 && v[2] > 0 && v[1] <= 65535 &&
               v[2] <= 65535) {
        if (v[0] == 4) {
            r->win_h = v[1];
            r->win_w = v[2];
        } else if (v[0] == 6) {
            r->cell_h = v[1];
            r->cell_w = v[2];
        } else if (v[0] == 8) {
            r->rows = v[1];
            r->cols = v[2];
        }
    } else if (final == 'y' && priv && n >= 2 && s[n - 1] == '$' && np == 2 && v[0] == 1016) {
        r->pixel_mouse = v[1] >= 1 && v[1] <= 3;
    }
}

static void apc_done(bgi_term_parser *p)
{
    /* "Gi=31;OK": our query's id, then the status */
    const unsigned char *s = p->buf;
    int n = p->len;
    if (n < 2 || s[0] != 'G')
        return;
    const unsigned char *semi = memchr(s, ';', (size_t)n);
    if (!semi)
        return;
    size_t rest = (size_t)(s + n - (semi + 1));
    if (rest >= 2 && memcmp(semi + 1, "OK", 2) == 0)
        p->r.kitty = true;
}

void bgi_term_parser_feed(bgi_term_parser *p, const unsigned char *b, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        unsigned char c = b[i];
        switch (p->state) {
        case GROUND:
            if (c == 27)
                p->state = ESC;
            break;
        case ESC:
            p->len = 0;
            p->state = c == '[' ? CSI : c == '_' ? APC : c == 27 ? ESC : GROUND;
            break;
        case CSI:
            if (c >= 0x40 && c <= 0x7e) {
                csi_done(p, c);
                p->state = GROUND;
            } else if (c == 27) {
                p->state = ESC;
            } else if (c < 0x20 || p->len == (int)sizeof p->buf) {
                p->state = GROUND; /* not a reply of ours */
            } else {
                p->buf[p->len++] = c;
            }
            break;
        case APC:
            if (c == 27)
                p->state = APC_ESC;
            else if (c == 7) {
                apc_done(p);
                p->state = GROUND;
            } else if (p->len < (int)sizeof p->buf)
                p->buf[p->len++] = c; /* a long one is judged by its start */
            break;
        case APC_ESC:
            if (c == '\\') {
                apc_done(p);
                p->state = GROUND;
            } else {
                p->state = c == 27 ? ESC : GROUND;
                p->len = 0;
                if (c == '[')
                    p->state = CSI;
            }
            break;
        }
    }
}
