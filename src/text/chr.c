/*
 * chr.c - a defensive parser of Borland's stroked fonts (.CHR, "BGI Stroked
 * Font V1.1"), written from the published description of the format:
 *
 *   "PK\b\b", a text for people that ends with 0x1A, then
 *     u16 header_size   offset of the font header from the start of the file
 *     char name[4]      "TRIP", "LITT", ...
 *     u16 font_size     bytes of the font from header_size on
 *     u8 major, minor   font version; u8 min_major, min_minor  BGI revision
 *   at header_size the font header (16 bytes):
 *     '+'  u16 nchars  u8 -  u8 first_char  u16 strokes (offset from the
 *     font header)  u8 scan_flag  s8 org_to_cap  s8 org_to_base
 *     s8 org_to_dec  5 bytes -
 *   then u16 offsets[nchars] (into the stroke data), u8 widths[nchars], and
 *   the stroke data: per command two bytes, the op code in the top bits of
 *   the x and the y byte (0 0 end of character, 0 1 scan, 1 0 move,
 *   1 1 draw) and the coordinates as 7-bit two's complement, y up from the
 *   origin. All numbers little-endian.
 *
 * Every offset and count is checked against the bytes that are there
 * before it is used, so a truncated or corrupted file is grInvalidFont and
 * never read past its end. The font is kept in the stroke.c form: 1/256
 * units, one CHR unit per pixel at charsize 4 (Borland's scale).
 */
#include <stdlib.h>
#include <string.h>

#include "graphics.h"
#include "text.h"
#include "../base/log.h"

#define FONT_HEADER 16

static unsigned u16(const unsigned char *p) { return p[0] | (unsigned)p[1] << 8; }
static int s7(unsigned char b) { return (b & 0x40) ? (int)(b & 0x7f) - 128 : b & 0x7f; }
static int s8(unsigned char b) { return b < 128 ? b : (int)b - 256; }

bool bgi_chr_is_chr(const void *buf, size_t len)
{
    return len >= 4 && memcmp(buf, "PK\b\b", 4) == 0;
}

size_t bgi_chr_size(const void *buf, size_t avail)
{
    const unsigned char *b = buf;
    /* byte by byte, each looked at only when the ones before say there is
     * more: a pointer to a font in memory has no length of its own */
    if (!b || avail < 4 || !bgi_chr_is_chr(b, 4))
        return 0;
    size_t pre = 4;
    while (pre < avail && pre < BGI_CHR_PREFIX_MAX && b[pre] != 0x1a)
        pre++;
    if (pre >= avail || b[pre] != 0x1a || avail - pre - 1 < 12)
        return 0;
    pre++;
    size_t hs = u16(b + pre), fsize = u16(b + pre + 6);
    if (hs < pre + 12 || hs + fsize > BGI_CHR_MAX_BYTES || hs + fsize > avail)
        return 0;
    return hs + fsize;
}

/* Number of commands of the glyph at data[off..len) up to and including
 * its end command; 0 if it runs off the end of the data. */
static size_t glyph_commands(const unsigned char *data, size_t len, size_t off)
{
    for (size_t p = off; p + 1 < len; p += 2)
        if (!(data[p] & 0x80) && !(data[p + 1] & 0x80))
            return (p - off) / 2 + 1;
    return 0;
}

/* Appends the point (x, y) in CHR units to the glyph g. */
static void add_point(bgi_stroke_glyph *g, int32_t *pts, size_t *k, int x, int y)
{
    int32_t fx = x * BGI_STROKE_ONE;
    pts[2 * *k] = fx;
    pts[2 * *k + 1] = y * BGI_STROKE_ONE;
    ++*k;
    if (fx < g->xmin)
        g->xmin = fx;
    if (fx > g->xmax)
        g->xmax = fx;
}

int bgi_chr_load(const void *file, size_t len, bgi_stroke_font **out, char name[5])
{
    const unsigned char *b = file;
    *out = NULL;
    if (name)
        name[0] = '\0';
    if (!b || !bgi_chr_is_chr(b, len) || len > BGI_CHR_MAX_BYTES)
        return grInvalidFont;
    const unsigned char *eof = memchr(b + 4, 0x1a, len - 4);
    if (!eof)
        return grInvalidFont;
    size_t pre = (size_t)(eof - b) + 1; /* the prefix header */
    if (len - pre < 12)
        return grInvalidFont;
    size_t hs = u16(b + pre), fsize = u16(b + pre + 6);
    if (hs < pre + 12 || fsize < FONT_HEADER || hs > len || fsize > len - hs)
        return grInvalidFont;
    if (name) {
        memcpy(name, b + pre + 2, 4);
        name[4] = '\0';
    }
    const unsigned char *h = b + hs; /* the font: h[0 .. fsize) */
    unsigned nchars = u16(h + 1), first = h[4], strokes = u16(h + 5);
    int cap = s8(h[8]), base = s8(h[9]), dec = s8(h[10]);
    if (h[0] != '+' || nchars < 1 || first + nchars > 256)
        return grInvalidFont;
    if (strokes < FONT_HEADER + 3 * nchars || strokes >= fsize)
        return grInvalidFont;
    /* the metrics relative to the baseline; y of the strokes is up from the
     * origin, which is org_to_base below the baseline (0 in Borland's files) */
    cap -= base;
    dec -= base;
    if (cap < 1 || dec > 0)
        return grInvalidFont;
    const unsigned char *offs = h + FONT_HEADER, *widths = offs + 2 * nchars;
    const unsigned char *data = h + strokes;
    size_t dlen = fsize - strokes;

    /* First pass: every glyph ends inside the data; count the points
     * (a move and a draw each at most two entries: pen up and the point). */
    size_t npts = 0;
    for (unsigned i = 0; i < nchars; i++) {
        size_t off = u16(offs + 2 * i);
        if (off >= dlen)
            return grInvalidFont;
        size_t n = glyph_commands(data, dlen, off);
        if (n == 0)
            return grInvalidFont;
        npts += 2 * (n - 1) + 1;
    }
    bgi_stroke_font *f = bgi_stroke_font_new(npts, cap, dec);
    if (!f)
        return grNoFontMem;
    int32_t *pts = f->pts;
    size_t k = 0, scans = 0;
    for (unsigned i = 0; i < nchars; i++) {
        bgi_stroke_glyph *g = &f->glyph[first + i];
        g->advance = widths[i] * BGI_STROKE_ONE;
        g->first = (uint32_t)k;
        g->xmin = INT32_MAX;
        g->xmax = INT32_MIN;
        /* The pen starts at the origin; a move is kept only when a draw
         * follows it (two moves in a row draw nothing in Borland's BGI,
         * while stroke.c draws a lone point as a dot). */
        int mx = 0, my = -base;
        bool pending = true, any = false;
        for (size_t p = u16(offs + 2 * i);; p += 2) {
            unsigned char bx = data[p], by = data[p + 1];
            int op = (bx >> 7) << 1 | by >> 7;
            if (op == 0)
                break;
            int x = s7(bx), y = s7(by) - base;
            if (op == 1) {
                scans++; /* "scan": a fill hint; Borland's BGI draws only the strokes */
                continue;
            }
            if (op == 2) {
                mx = x;
                my = y;
                pending = true;
                continue;
            }
            if (pending) {
                if (any) {
                    pts[2 * k] = BGI_STROKE_PEN_UP;
                    pts[2 * k + 1] = 0;
                    k++;
                }
                add_point(g, pts, &k, mx, my);
                pending = false;
            }
            add_point(g, pts, &k, x, y);
            mx = x;
            my = y;
            any = true;
        }
        g->n = (uint32_t)(k - g->first);
    }
    f->npts = k;
    if (scans)
        bgi_log_debug("stroked font %.4s: %zu scan commands ignored (only strokes are drawn)", b + pre + 2, scans);
    *out = f;
    return grOk;
}
