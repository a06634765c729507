/*
 * flood.c - span (scanline) seed fill, 4-connected, with an explicit stack.
 *
 * The region is decided on the canvas as it was: a pixel belongs when it is
 * not `border`, lies in the clip, and is 4-connected to the seed through such
 * pixels. Painting as we go would let a pattern that writes the border (or
 * the seed) colour change the answer or loop forever, so a bitmap the size of
 * the clip records the pixels already filled: a pixel is examined as
 * "fillable" only while its bit is clear, i.e. while it still has its
 * original colour. Every pixel is painted at most once, so the fill always
 * terminates and XOR-like patterns cannot double up.
 *
 * Memory: clip width * height bits (2 MiB for 4096 x 4096) plus a seed stack
 * that grows on the heap; either failing returns -ENOMEM (pixels painted up
 * to then stay painted and are reported as damage).
 */
#include <errno.h>
#include <stdlib.h>

#include "rast_int.h"

typedef struct seed {
    int x, y;
} seed;

typedef struct flood {
    bgi_canvas *c;
    bgi_rect clip;
    bgi_cell border;
    uint64_t *seen;
    size_t w;          /* clip width: bits per bitmap row */
    seed *stack;
    size_t n, cap;
} flood;

BGI_INLINE size_t bit_of(const flood *f, int x, int y)
{
    return (size_t)(y - f->clip.y0) * f->w + (size_t)(x - f->clip.x0);
}
BGI_INLINE bool seen(const flood *f, size_t b) { return (f->seen[b >> 6] >> (b & 63)) & 1u; }

/* Marks bits [b0, b1] in whole words where possible. */
static void mark(flood *f, size_t b0, size_t b1)
{
    size_t w0 = b0 >> 6, w1 = b1 >> 6;
    uint64_t m0 = ~(uint64_t)0 << (b0 & 63), m1 = ~(uint64_t)0 >> (63 - (b1 & 63));
    if (w0 == w1) {
        f->seen[w0] |= m0 & m1;
        return;
    }
    f->seen[w0] |= m0;
    for (size_t i = w0 + 1; i < w1; i++)
        f->seen[i] = ~(uint64_t)0;
    f->seen[w1] |= m1;
}

static bool push(flood *f, int x, int y)
{
    if (f->n == f->cap) {
        size_t ncap = f->cap ? f->cap * 2 : 256;
        seed *ns = realloc(f->stack, ncap * sizeof *ns);
        if (!ns)
            return false;
        f->stack = ns;
        f->cap = ncap;
    }
    f->stack[f->n].x = x;
    f->stack[f->n].y = y;
    f->n++;
    return true;
}

/* Pushes one seed per run of fillable pixels of row y within [xl, xr].
 * The visited bits are read a 64-bit word at a time: the row a span came
 * from is usually all visited (whole words skipped at once) and the row it
 * goes to usually none (only the border compare per pixel). */
static bool scan_row(flood *f, int xl, int xr, int y)
{
    const bgi_pix *row = bgi__row(f->c, y);
    const bgi_cell border = f->border;
    size_t b = bit_of(f, xl, y);
    bool in_run = false;
    int x = xl;
    while (x <= xr) {
        uint64_t w = f->seen[b >> 6] >> (b & 63);
        int chunk = 64 - (int)(b & 63); /* pixels covered by this word */
        if (chunk > xr - x + 1)
            chunk = xr - x + 1;
        if (w == (~(uint64_t)0 >> (b & 63)) && chunk == 64 - (int)(b & 63)) {
            in_run = false; /* all visited up to the word's end */
        } else {
            for (int i = 0; i < chunk; i++, w >>= 1) {
                bool ok = row[x + i] != border && !(w & 1u);
                if (ok && !in_run && !push(f, x + i, y))
                    return false;
                in_run = ok;
            }
        }
        x += chunk;
        b += (size_t)chunk;
    }
    return true;
}

int BGI_RFN(bgi_raster_flood)(bgi_canvas *c, bgi_rect clip, int64_t x, int64_t y, bgi_cell border, const bgi_paint *p)
{
    clip = bgi__safe_clip(c, clip);
    if (bgi_rect_is_empty(clip) || x < clip.x0 || x > clip.x1 || y < clip.y0 || y > clip.y1)
        return 0;
    if (bgi__row(c, (int)y)[x] == border)
        return 0;
    flood f = { c, clip, border, NULL, (size_t)(clip.x1 - clip.x0) + 1, NULL, 0, 0 };
    size_t bits = f.w * ((size_t)(clip.y1 - clip.y0) + 1);
    f.seen = calloc((bits + 63) / 64, sizeof *f.seen);
    int rc = 0;
    bgi_rect bb = bgi_rect_empty();
    if (!f.seen || !push(&f, (int)x, (int)y)) {
        rc = -ENOMEM;
        goto out;
    }
    while (f.n > 0) {
        seed s = f.stack[--f.n];
        bgi_pix *row = bgi__row(c, s.y);
        size_t b = bit_of(&f, s.x, s.y);
        if (seen(&f, b) || row[s.x] == border)
            continue;
        /* widen to the whole run of fillable pixels on this row */
        int xl = s.x, xr = s.x;
        size_t bl = b, br = b;
        while (xl > clip.x0 && row[xl - 1] != border && !seen(&f, bl - 1)) {
            xl--;
            bl--;
        }
        while (xr < clip.x1 && row[xr + 1] != border && !seen(&f, br + 1)) {
            xr++;
            br++;
        }
        mark(&f, bl, br);
        bgi__span(c, xl, xr, s.y, p);
        bgi__bbox_add(&bb, xl, s.y, xr, s.y);
        /* rows above and below, over the same columns (4-connected) */
        if ((s.y > clip.y0 && !scan_row(&f, xl, xr, s.y - 1)) || (s.y < clip.y1 && !scan_row(&f, xl, xr, s.y + 1))) {
            rc = -ENOMEM;
            break;
        }
    }
out:
    free(f.seen);
    free(f.stack);
    bgi__damage(c, bb);
    return rc;
}
