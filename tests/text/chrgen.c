/*
 * chrgen.c - writes .CHR files (see src/text/chr.c for the layout).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "chrgen.h"

static const char banner[] = "PK\b\bBGI Stroked Font V1.1 - made by barebgi's mkchr from Hershey glyphs\r\n\x1a";

static void put16(unsigned char *p, unsigned v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
}

static int units(int32_t v) { return (int)lround((double)v / BGI_STROKE_ONE); }

/* One command: op 2 move, 3 draw, 0 end. */
static void command(unsigned char *p, int op, int x, int y)
{
    p[0] = (unsigned char)((op & 2 ? 0x80 : 0) | (x & 0x7f));
    p[1] = (unsigned char)((op & 1 ? 0x80 : 0) | (y & 0x7f));
}

unsigned char *chrgen_build(const bgi_stroke_font *f, const char *name, int first, int last, size_t *len,
                            const char **err)
{
    *err = NULL;
    if (first < 0 || last > 255 || last < first || strlen(name) != 4) {
        *err = "bad character range or name";
        return NULL;
    }
    int n = last - first + 1;
    /* worst case per point: a move and a draw (lone points), plus the end */
    size_t cmds = 0;
    for (int c = first; c <= last; c++)
        cmds += 2 * (size_t)f->glyph[c].n + 1;
    size_t dmax = 2 * cmds;
    unsigned char *data = malloc(dmax ? dmax : 1);
    unsigned *offs = calloc((size_t)n, sizeof *offs);
    if (!data || !offs) {
        free(data);
        free(offs);
        *err = "out of memory";
        return NULL;
    }
    size_t d = 0;
    for (int c = first; c <= last && !*err; c++) {
        const bgi_stroke_glyph *g = &f->glyph[c];
        offs[c - first] = (unsigned)d;
        const int32_t *p = f->pts + 2 * (size_t)g->first;
        bool down = false;
        for (uint32_t j = 0; j < g->n; j++, p += 2) {
            if (p[0] == BGI_STROKE_PEN_UP) {
                down = false;
                continue;
            }
            int x = units(p[0]), y = units(p[1]);
            if (x < -64 || x > 63 || y < -64 || y > 63) {
                *err = "a coordinate outside -64..63 CHR units (choose a smaller --cap)";
                break;
            }
            if (!down) {
                command(data + d, 2, x, y);
                d += 2;
                if (j + 1 >= g->n || p[2] == BGI_STROKE_PEN_UP) { /* a dot */
                    command(data + d, 3, x, y);
                    d += 2;
                }
            } else {
                command(data + d, 3, x, y);
                d += 2;
            }
            down = true;
        }
        command(data + d, 0, 0, 0);
        d += 2;
        if (g->advance < 0 || units(g->advance) > 255)
            *err = "a width over 255 CHR units";
    }
    size_t strokes = 16 + 3 * (size_t)n, fsize = strokes + d;
    if (!*err && (d > 0xffff || fsize > 0xffff))
        *err = "more than 64 KiB of strokes";
    if (*err) {
        free(data);
        free(offs);
        return NULL;
    }
    size_t total = CHRGEN_HEADER + fsize;
    unsigned char *b = calloc(1, total);
    if (!b) {
        free(data);
        free(offs);
        *err = "out of memory";
        return NULL;
    }
    size_t pre = sizeof banner - 1; /* through the 0x1A */
    memcpy(b, banner, pre);
    put16(b + pre, CHRGEN_HEADER);
    memcpy(b + pre + 2, name, 4);
    put16(b + pre + 6, (unsigned)fsize);
    b[pre + 8] = 1; /* font version 1.0, BGI revision 1.0 */
    b[pre + 10] = 1;
    unsigned char *h = b + CHRGEN_HEADER;
    h[0] = '+';
    put16(h + 1, (unsigned)n);
    h[4] = (unsigned char)first;
    put16(h + 5, (unsigned)strokes);
    h[8] = (unsigned char)(int8_t)f->cap;
    h[9] = 0;
    h[10] = (unsigned char)(int8_t)f->dec;
    for (int i = 0; i < n; i++) {
        put16(h + 16 + 2 * i, offs[i]);
        h[16 + 2 * n + i] = (unsigned char)units(f->glyph[first + i].advance);
    }
    memcpy(h + strokes, data, d);
    free(data);
    free(offs);
    *len = total;
    return b;
}
