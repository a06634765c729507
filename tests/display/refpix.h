/* refpix.h - what the display tests compare with: each pixel format's bytes
 * written out by hand, the value a cell shows, and a page of mixed cells. */
#ifndef BAREBGI_TEST_REFPIX_H
#define BAREBGI_TEST_REFPIX_H

#include <stdint.h>

#include "graphics.h"
#include "display/convert.h"

static const bgi_pixfmt all_formats[] = { BGI_PIX_XRGB8888, BGI_PIX_XBGR8888, BGI_PIX_RGB888,
                                          BGI_PIX_BGR888, BGI_PIX_RGB565, BGI_PIX_BGR565 };

/* The reference: the bytes a device pixel of colour rgb has, written out by
 * hand from each format's definition (not through bgi_pixfmt_pack). */
static inline int ref_bytes(bgi_pixfmt f, uint32_t rgb, uint8_t out[4])
{
    uint8_t r = rgb >> 16, g = rgb >> 8, b = rgb;
    uint16_t v;
    switch (f) {
    case BGI_PIX_XRGB8888: out[0] = b; out[1] = g; out[2] = r; out[3] = 0; return 4;
    case BGI_PIX_XBGR8888: out[0] = r; out[1] = g; out[2] = b; out[3] = 0; return 4;
    case BGI_PIX_RGB888: out[0] = b; out[1] = g; out[2] = r; return 3;
    case BGI_PIX_BGR888: out[0] = r; out[1] = g; out[2] = b; return 3;
    case BGI_PIX_RGB565:
        v = (uint16_t)(((r >> 3) << 11) | ((g >> 2) << 5) | (b >> 3));
        out[0] = v & 0xff; out[1] = v >> 8; return 2;
    case BGI_PIX_BGR565:
        v = (uint16_t)(((b >> 3) << 11) | ((g >> 2) << 5) | (r >> 3));
        out[0] = v & 0xff; out[1] = v >> 8; return 2;
    default: return 0;
    }
}

/* The colour a cell shows: its true colour, or its palette entry. */
static inline uint32_t cell_rgb(bgi_cell c, const uint32_t *lut)
{
    return (c & BAREBGI_RGB_FLAG) ? (c & 0xffffff) : lut[c & 0xff];
}

/* A page of mixed cells: mostly indices, every fifth diagonal a true colour. */
static inline void fill_page(bgi_canvas *c, uint32_t seed)
{
    for (int y = 0; y < c->h; y++)
        for (int x = 0; x < c->w; x++) {
            uint32_t v = (uint32_t)(x * 7 + y * 13) + seed;
            bgi_canvas_store(c, x, y, (x + y) % 5 == 0
                                          ? (bgi_cell)(BAREBGI_RGB_FLAG | ((v * 2654435761u) & 0xffffff))
                                          : (bgi_cell)(v & 0xff));
        }
}

#endif
