/* span.c - pixels, horizontal spans and bars: the inner loop of every fill. */
#include <string.h>

#include "rast_int.h"

/*
 * The span loop. A pattern row repeats every 8 cells, so a span is stores
 * of one 32-byte vector holding whole periods, and the last, partial
 * vector is stored overlapping the one before (ending exactly at x1) with
 * the pattern's phase there: no cell-by-cell tail. Byte cells keep a
 * period in one uint64_t, whose phase shift is a rotation; 32-bit cells
 * load the vector from a doubled period at the phase's offset. GCC's
 * vector extension needs no intrinsics; target_clones builds an AVX2 copy
 * (one 32-byte store per vector) beside the baseline (two 16-byte stores)
 * and picks at load time. memcpy of constant size keeps it free of
 * aliasing questions.
 */
typedef uint64_t bgi_v4q __attribute__((vector_size(32)));

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define BGI_SPAN_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define BGI_SPAN_CLONES
#endif

#if BGI_CELL_BITS == 8 && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
/* v's bytes shifted so that byte 0 is byte k % 8 of v (column phase k). */
static inline uint64_t phase(uint64_t v, unsigned k)
{
    k = (k & 7u) * 8u;
    return k ? (v >> k) | (v << (64u - k)) : v;
}

BGI_SPAN_CLONES
void bgi__span(bgi_canvas *c, int x0, int x1, int y, const bgi_paint *p)
{
    uint8_t *d = bgi__row(c, y) + x0;
    size_t n = (size_t)(x1 - x0) + 1;
    unsigned bits = p->pattern ? p->pattern[y & 7] : 0xFFu;
    if (bits == 0xFFu || bits == 0u) {
        memset(d, (int)(uint8_t)(bits ? p->color : p->bkcolor), n);
        return;
    }
    const uint64_t ones = 0x0101010101010101ull, m = bgi__pattern_bytes[bits];
    const uint64_t v0 = (m & ((uint8_t)p->color * ones)) | (~m & ((uint8_t)p->bkcolor * ones));
    uint64_t v = phase(v0, (unsigned)x0);
    if (n >= 32) {
        bgi_v4q P = { v, v, v, v };
        uint8_t *e = d + n - 32;
        uint64_t t = phase(v0, (unsigned)x1 + 1u - 32u);
        bgi_v4q T = { t, t, t, t };
        for (; d + 128 <= e; d += 128) {
            memcpy(d, &P, 32);
            memcpy(d + 32, &P, 32);
            memcpy(d + 64, &P, 32);
            memcpy(d + 96, &P, 32);
        }
        for (; d < e; d += 32)
            memcpy(d, &P, 32);
        memcpy(e, &T, 32);
    } else if (n >= 8) {
        uint8_t *e = d + n - 8;
        uint64_t t = phase(v0, (unsigned)x1 + 1u - 8u);
        for (; d < e; d += 8)
            memcpy(d, &v, 8);
        memcpy(e, &t, 8);
    } else {
        for (size_t i = 0; i < n; i++, v >>= 8)
            d[i] = (uint8_t)v;
    }
}
#else
BGI_SPAN_CLONES
void bgi__span(bgi_canvas *c, int x0, int x1, int y, const bgi_paint *p)
{
    bgi_pix *d = bgi__row(c, y) + x0;
    size_t n = (size_t)(x1 - x0) + 1;
    unsigned bits = p->pattern ? p->pattern[y & 7] : 0xFFu;
    /* cells of columns 0..7, twice: a vector at column x starts at x % 8 */
    bgi_pix per[16 + 32 / sizeof(bgi_pix)];
    for (unsigned i = 0; i < 8; i++)
        per[i] = per[i + 8] = (bgi_pix)(((bits >> (7u - i)) & 1u) ? p->color : p->bkcolor);
    const size_t vn = 32 / sizeof(bgi_pix); /* cells per vector: a multiple of 8 */
    for (size_t i = 16; i < sizeof per / sizeof *per; i++)
        per[i] = per[i - 8];
    if (n >= vn) {
        bgi_v4q P, T;
        memcpy(&P, per + ((unsigned)x0 & 7u), 32);
        bgi_pix *e = d + n - vn;
        memcpy(&T, per + (((unsigned)x1 + 1u - (unsigned)vn) & 7u), 32);
        for (; d + 4 * vn <= e; d += 4 * vn) {
            memcpy(d, &P, 32);
            memcpy(d + vn, &P, 32);
            memcpy(d + 2 * vn, &P, 32);
            memcpy(d + 3 * vn, &P, 32);
        }
        for (; d < e; d += vn)
            memcpy(d, &P, 32);
        memcpy(e, &T, 32);
    } else {
        for (size_t i = 0; i < n; i++)
            d[i] = per[((unsigned)x0 + i) & 7u];
    }
}
#endif

void BGI_RFN(bgi_raster_pixel)(bgi_canvas *c, bgi_rect clip, int64_t x, int64_t y, bgi_cell color, int op)
{
    clip = bgi__safe_clip(c, clip);
    if (x < clip.x0 || x > clip.x1 || y < clip.y0 || y > clip.y1)
        return;
    bgi__put(bgi__row(c, (int)y) + x, color, op);
    bgi_canvas_damage(c, (int)x, (int)y, (int)x, (int)y);
}

void BGI_RFN(bgi_raster_bar)(bgi_canvas *c, bgi_rect clip, int64_t x0, int64_t y0, int64_t x1, int64_t y1,
                             const bgi_paint *p)
{
    clip = bgi__safe_clip(c, clip);
    if (x0 > x1) {
        int64_t t = x0; x0 = x1; x1 = t;
    }
    if (y0 > y1) {
        int64_t t = y0; y0 = y1; y1 = t;
    }
    /* Clip once; afterwards everything is an int inside the canvas. */
    if (bgi_rect_is_empty(clip) || x1 < clip.x0 || x0 > clip.x1 || y1 < clip.y0 || y0 > clip.y1)
        return;
    int bx0 = (int)bgi__max64(x0, clip.x0), bx1 = (int)bgi__min64(x1, clip.x1);
    int by0 = (int)bgi__max64(y0, clip.y0), by1 = (int)bgi__min64(y1, clip.y1);
    for (int y = by0; y <= by1; y++)
        bgi__span(c, bx0, bx1, y, p);
    bgi_canvas_damage(c, bx0, by0, bx1, by1);
}
