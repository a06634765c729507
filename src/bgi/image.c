/*
 * image.c - getimage/putimage. The buffer holds a small header and the
 * cells themselves, so putimage's operations act on colour values exactly
 * as Borland's did on plane bits.
 */
#include <limits.h>
#include <string.h>

#include "internal.h"

#define IMAGE_MAGIC 0x42474931u /* "BGI1" */

/* Borland's first two words are the width and height minus one (programs
 * read them back); ours follow with a magic number and the full size. */
typedef struct image_header {
    uint16_t wm1, hm1; /* width - 1, height - 1 (low 16 bits) */
    uint32_t magic;
    int32_t w, h;
} image_header;

static bool image_dims(int left, int top, int right, int bottom, int64_t *w, int64_t *h)
{
    *w = (int64_t)right - left;
    *h = (int64_t)bottom - top;
    if (*w < 0)
        *w = -*w;
    if (*h < 0)
        *h = -*h;
    *w += 1;
    *h += 1;
    uint64_t max_cells = (UINT_MAX - sizeof(image_header)) / sizeof(bgi_cell);
    return (uint64_t)*w <= max_cells && (uint64_t)*h <= max_cells / (uint64_t)*w;
}

BGI_EXPORT unsigned bgi_imagesize(struct bgi *g, int left, int top, int right, int bottom)
{
    (void)g;
    int64_t w, h;
    if (!image_dims(left, top, right, bottom, &w, &h))
        return 0; /* too large for an unsigned size: nothing can hold it */
    return (unsigned)((uint64_t)w * (uint64_t)h * sizeof(bgi_cell) + sizeof(image_header));
}

BGI_EXPORT void bgi_getimage(struct bgi *g, int left, int top, int right, int bottom, void *bitmap)
{
    if (!bgi_ready(g))
        return;
    int64_t w, h;
    if (!bitmap || !image_dims(left, top, right, bottom, &w, &h)) {
        bgi_seterr(g, grError);
        return;
    }
    int64_t x0 = bgi_cx(g, left < right ? left : right), y0 = bgi_cy(g, top < bottom ? top : bottom);
    image_header hd = { (uint16_t)(w - 1), (uint16_t)(h - 1), IMAGE_MAGIC, (int32_t)w, (int32_t)h };
    memcpy(bitmap, &hd, sizeof hd);
    bgi_cell *dst = (bgi_cell *)((unsigned char *)bitmap + sizeof hd);
    const bgi_canvas *c = bgi_active(g);
    for (int64_t y = 0; y < h; y++) {
        bgi_cell *row = dst + y * w;
        int64_t sy = y0 + y;
        if (sy < 0 || sy >= c->h) {
            memset(row, 0, (size_t)w * sizeof(bgi_cell));
            continue;
        }
        /* columns [a, b) of the image are on the canvas, the rest is 0 */
        int64_t a = x0 < 0 ? -x0 : 0, b = c->w - x0 < w ? c->w - x0 : w;
        if (a >= b) {
            memset(row, 0, (size_t)w * sizeof(bgi_cell));
            continue;
        }
        memset(row, 0, (size_t)a * sizeof(bgi_cell));
        bgi_canvas_read_row(c, (int)sy, (int)(x0 + a), (int)(b - a), row + a);
        memset(row + b, 0, (size_t)(w - b) * sizeof(bgi_cell));
    }
}

/* Whether the n cells at s are all true colours. */
static bool all_rgb(const bgi_cell *s, size_t n)
{
    bgi_cell all = BAREBGI_RGB_FLAG;
    for (size_t i = 0; i < n; i++)
        all &= s[i];
    return all != 0;
}

/* A true colour on either side gives a true colour, whatever the op: the
 * rows' marks that bgi_put_cells keeps depend on it (canvas.h). */
static inline bgi_cell combine(bgi_cell dst, bgi_cell src, int op, bgi_cell mask)
{
    bgi_cell r;
    switch (op) {
    case XOR_PUT: r = dst ^ src; break;
    case OR_PUT: r = dst | src; break;
    case AND_PUT: r = dst & src; break;
    case NOT_PUT: r = ~src; break;
    default: r = src; break;
    }
    if ((src | dst) & BAREBGI_RGB_FLAG)
        return BAREBGI_RGB_FLAG | (r & 0xffffffu);
    return r & mask;
}

BGI_EXPORT void bgi_putimage(struct bgi *g, int left, int top, const void *bitmap, int op)
{
    if (!bgi_ready(g))
        return;
    image_header hd;
    if (!bitmap || op < COPY_PUT || op > NOT_PUT) {
        bgi_seterr(g, grError);
        return;
    }
    memcpy(&hd, bitmap, sizeof hd);
    if (hd.magic != IMAGE_MAGIC || hd.w <= 0 || hd.h <= 0) {
        bgi_seterr(g, grError);
        return;
    }
    const bgi_cell *src = (const bgi_cell *)((const unsigned char *)bitmap + sizeof hd);
    bgi_put_cells(g, bgi_cx(g, left), bgi_cy(g, top), hd.w, hd.h, src, op);
}

void bgi_put_cells(struct bgi *g, int64_t x0, int64_t y0, int64_t w, int64_t h, const bgi_cell *src, int op)
{
    bgi_rect clip = bgi_clip(g);
    int64_t cx0 = x0 < clip.x0 ? clip.x0 : x0, cy0 = y0 < clip.y0 ? clip.y0 : y0;
    int64_t cx1 = x0 + w - 1 > clip.x1 ? clip.x1 : x0 + w - 1;
    int64_t cy1 = y0 + h - 1 > clip.y1 ? clip.y1 : y0 + h - 1;
    if (cx0 > cx1 || cy0 > cy1)
        return;
    bgi_canvas *c = bgi_active(g);
    bgi_cell mask = (bgi_cell)g->maxcolor;
    /* A byte page takes the image as it is unless it brings values that
     * need 32-bit cells (true colours): then the page is widened first. */
    bool wide = c->wide;
    for (int64_t y = cy0; !wide && y <= cy1; y++) {
        const bgi_cell *s = src + (y - y0) * w;
        for (int64_t x = cx0; x <= cx1; x++)
            if (!bgi_cell_narrow(s[x - x0])) {
                if (bgi_canvas_widen(c) < 0) {
                    bgi_seterr(g, grNoLoadMem);
                    return;
                }
                wide = true;
                break;
            }
    }
    for (int64_t y = cy0; y <= cy1; y++) {
        const bgi_cell *s = src + (y - y0) * w;
        if (wide) {
            bgi_cell *d = bgi_canvas_row32(c, (int)y);
            if (op == COPY_PUT) {
                size_t n = (size_t)(cx1 - cx0 + 1);
                memcpy(d + cx0, s + (cx0 - x0), n * sizeof(bgi_cell));
                if (bgi_canvas_row_rgb(c, (int)y) && !all_rgb(s + (cx0 - x0), n))
                    bgi_canvas_mark_rgb_rows(c, (int)y, (int)y, false);
                continue;
            }
            for (int64_t x = cx0; x <= cx1; x++)
                d[x] = combine(d[x], s[x - x0], op, mask);
        } else {
            uint8_t *d = bgi_canvas_row8(c, (int)y);
            for (int64_t x = cx0; x <= cx1; x++)
                d[x] = (uint8_t)(op == COPY_PUT ? s[x - x0] : combine(d[x], s[x - x0], op, mask));
        }
    }
    /* The rows' true-colour marks (canvas.h) are kept: a copy that brought
     * an index dropped its row's above, and every other op on a true
     * colour gives one (combine). */
    c->keep_rgb_rows = wide;
    bgi_canvas_damage(c, (int)cx0, (int)cy0, (int)cx1, (int)cy1);
    c->keep_rgb_rows = false;
    bgi_drawn(g);
}
