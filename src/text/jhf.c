/*
 * jhf.c - a defensive parser of Hershey fonts in James Hurt's .jhf format.
 *
 * Each glyph: columns 1-5 the Hershey number (ignored), 6-8 the number of
 * coordinate pairs (the bearing pair included), then the pairs, each
 * coordinate a character whose offset from 'R' is the value; " R" lifts the
 * pen. The y axis points down. The original distribution wraps long glyphs
 * at 72 columns; hershey-fonts-data writes one glyph per line; both parse.
 * Glyph i of the file is character 32 + i (the files hold ASCII in order).
 *
 * Anything unexpected (a short count, a line ending early, a character
 * outside '!'..'~' as coordinate, left bearing beyond right, no glyphs, a
 * file over BGI_JHF_MAX_BYTES) is grInvalidFont; nothing is trusted before
 * it is checked, so truncated or corrupted files never crash.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "graphics.h"
#include "text.h"

#define WRAP_COLUMNS 72
#define MAX_GLYPHS (256 - 32)

typedef struct raw_glyph {
    int left, right;
    size_t first, n; /* into the raw point list (pairs; pen up as x = 127) */
} raw_glyph;

typedef struct parser {
    const char *buf;
    size_t len, pos, line_start;
} parser;

static bool at_eol(const parser *p) { return p->pos >= p->len || p->buf[p->pos] == '\n' || p->buf[p->pos] == '\r'; }

/* Skips one line ending ("\n", "\r\n" or "\r"). */
static void skip_eol(parser *p)
{
    if (p->pos < p->len && p->buf[p->pos] == '\r')
        p->pos++;
    if (p->pos < p->len && p->buf[p->pos] == '\n')
        p->pos++;
    p->line_start = p->pos;
}

/* Next coordinate character of a glyph, following a 72-column wrap. */
static int next_char(parser *p)
{
    if (at_eol(p)) {
        if (p->pos >= p->len || p->pos - p->line_start != WRAP_COLUMNS)
            return -1; /* the glyph ends before its count says */
        skip_eol(p);
        if (at_eol(p))
            return -1;
    }
    return (unsigned char)p->buf[p->pos++];
}

static bool coord_char(int c) { return c >= '!' && c <= '~'; }

/* Parses the whole file into glyphs g[0..*ng) and points pts (x,y pairs).
 * Returns grOk / grInvalidFont / grNoFontMem. */
static int parse(parser *p, raw_glyph *g, int *ng, signed char **pts_out, size_t *npts_out)
{
    size_t cap = 4096, npts = 0;
    signed char *pts = malloc(cap * 2);
    if (!pts)
        return grNoFontMem;
    int n = 0, err = grOk;
    while (p->pos < p->len && n < MAX_GLYPHS) {
        /* blank lines (and trailing blanks at the end of a file) are fine */
        size_t q = p->pos;
        while (q < p->len && p->buf[q] == ' ')
            q++;
        if (q >= p->len)
            break;
        if (p->buf[q] == '\n' || p->buf[q] == '\r') {
            p->pos = q;
            skip_eol(p);
            continue;
        }
        if (p->len - p->pos < 8) {
            err = grInvalidFont;
            break;
        }
        const char *h = p->buf + p->pos;
        int count = 0;
        bool ok = true, digits = false;
        for (int i = 0; i < 8 && ok; i++) {
            char ch = h[i];
            if (ch >= '0' && ch <= '9') {
                if (i >= 5) {
                    count = count * 10 + (ch - '0');
                    digits = true;
                }
            } else if (ch != ' ' || (i >= 5 && digits)) {
                ok = false; /* only digits and leading spaces in the number fields */
            }
        }
        if (!ok || count < 1) {
            err = grInvalidFont;
            break;
        }
        p->pos += 8;
        int c0 = next_char(p), c1 = c0 < 0 ? -1 : next_char(p);
        if (!coord_char(c0) || !coord_char(c1) || c0 > c1) {
            err = grInvalidFont;
            break;
        }
        g[n].left = c0 - 'R';
        g[n].right = c1 - 'R';
        g[n].first = npts;
        for (int i = 1; i < count && ok; i++) {
            int a = next_char(p), b = a < 0 ? -1 : next_char(p);
            if (a == ' ' && b == 'R') {
                a = 127; /* pen up */
            } else if (coord_char(a) && coord_char(b)) {
                a -= 'R';
                b -= 'R';
            } else {
                ok = false;
                break;
            }
            if (npts == cap) {
                signed char *np = realloc(pts, cap * 4);
                if (!np) {
                    free(pts);
                    return grNoFontMem;
                }
                pts = np;
                cap *= 2;
            }
            pts[2 * npts] = (signed char)a;
            pts[2 * npts + 1] = (signed char)(a == 127 ? 0 : b);
            npts++;
        }
        if (!ok) {
            err = grInvalidFont;
            break;
        }
        g[n].n = npts - g[n].first;
        /* the rest of the line may only be blank */
        while (p->pos < p->len && p->buf[p->pos] == ' ')
            p->pos++;
        if (!at_eol(p)) {
            err = grInvalidFont;
            break;
        }
        skip_eol(p);
        n++;
    }
    if (err == grOk && n == 0)
        err = grInvalidFont;
    if (err != grOk) {
        free(pts);
        return err;
    }
    *ng = n;
    *pts_out = pts;
    *npts_out = npts;
    return grOk;
}

static int32_t fix(double v) { return (int32_t)lround(v * BGI_STROKE_ONE); }

void bgi_stroke_font_free(bgi_stroke_font *f)
{
    if (!f)
        return;
    free(f->pts);
    free(f);
}

bgi_stroke_font *bgi_stroke_font_new(size_t npts, int cap, int dec)
{
    bgi_stroke_font *f = calloc(1, sizeof *f);
    int32_t *pts = npts ? malloc(npts * 2 * sizeof *pts) : NULL;
    if (!f || (npts && !pts)) {
        free(f);
        free(pts);
        return NULL;
    }
    f->cap = cap;
    f->dec = dec;
    f->pts = pts;
    return f;
}

/* Vertical extent (y down) of glyph g's points; false if it has none. */
static bool glyph_yrange(const raw_glyph *g, const signed char *pts, int *ymin, int *ymax)
{
    bool any = false;
    for (size_t i = g->first; i < g->first + g->n; i++) {
        if (pts[2 * i] == 127)
            continue;
        int y = pts[2 * i + 1];
        if (!any || y < *ymin)
            *ymin = y;
        if (!any || y > *ymax)
            *ymax = y;
        any = true;
    }
    return any;
}

int bgi_jhf_load(const char *buf, size_t len, int chr_cap, int chr_dec, bgi_stroke_font **out)
{
    *out = NULL;
    if (!buf || len == 0 || len > BGI_JHF_MAX_BYTES || chr_cap < 0 || chr_cap > 127 || chr_dec > 0 ||
        chr_dec < -127)
        return grInvalidFont;
    if (memchr(buf, '\0', len))
        return grInvalidFont; /* not a text file */
    raw_glyph *g = calloc(MAX_GLYPHS, sizeof *g);
    if (!g)
        return grNoFontMem;
    parser p = { buf, len, 0, 0 };
    int ng = 0;
    signed char *pts = NULL;
    size_t npts = 0;
    int err = parse(&p, g, &ng, &pts, &npts);
    if (err != grOk) {
        free(g);
        return err;
    }

    /* The capitals' height and the baseline from 'H' (index 'H' - 32), or
     * Hershey's usual 21 units above a baseline at +9 when there is none. */
    int htop = -12, hbase = 9;
    if ('H' - 32 < ng) {
        int a, b;
        if (glyph_yrange(&g['H' - 32], pts, &a, &b) && b > a) {
            htop = a;
            hbase = b;
        }
    }
    int cap_h = hbase - htop;
    double k = 1.0;
    int cap, dec;
    if (chr_cap > 0) {
        k = chr_cap * 7.0 / 8.0 / cap_h;
        cap = chr_cap;
        dec = chr_dec;
    } else {
        int descent = (cap_h + 1) / 3;
        const char *desc = "gjpqy";
        for (const char *d = desc; *d; d++) {
            int a, b;
            if (*d - 32 < ng && glyph_yrange(&g[*d - 32], pts, &a, &b) && b > hbase && b - hbase > descent)
                descent = b - hbase;
        }
        cap = (cap_h * 8 + 6) / 7;
        dec = -descent;
    }

    bgi_stroke_font *f = bgi_stroke_font_new(npts, cap, dec);
    if (!f) {
        free(pts);
        free(g);
        return grNoFontMem;
    }
    int32_t *fp = f->pts;
    f->npts = npts;
    for (int i = 0; i < ng; i++) {
        bgi_stroke_glyph *o = &f->glyph[32 + i];
        o->advance = fix((g[i].right - g[i].left) * k);
        o->first = (uint32_t)g[i].first;
        o->n = (uint32_t)g[i].n;
        o->xmin = INT32_MAX;
        o->xmax = INT32_MIN;
        for (size_t j = g[i].first; j < g[i].first + g[i].n; j++) {
            if (pts[2 * j] == 127) {
                fp[2 * j] = BGI_STROKE_PEN_UP;
                fp[2 * j + 1] = 0;
                continue;
            }
            int32_t x = fix((pts[2 * j] - g[i].left) * k);
            fp[2 * j] = x;
            fp[2 * j + 1] = fix((hbase - pts[2 * j + 1]) * k);
            if (x < o->xmin)
                o->xmin = x;
            if (x > o->xmax)
                o->xmax = x;
        }
    }
    free(pts);
    free(g);
    *out = f;
    return grOk;
}
