/*
 * convert.h - the present path every real backend shares: cells of a page,
 * through the palette, into a device framebuffer of some pixel format,
 * integer-scaled, centred and letterboxed in black.
 *
 * Written for write-only destinations (fbdev mappings are uncached on ARM):
 * each logical row is converted once into a row buffer in system memory and
 * then memcpy'd `scale` times into the destination; the destination is never
 * read.
 */
#ifndef BAREBGI_CONVERT_H
#define BAREBGI_CONVERT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "../canvas/canvas.h"

/* Pixel formats by their meaning on a little-endian CPU (all our targets). */
typedef enum bgi_pixfmt {
    BGI_PIX_NONE = 0,
    BGI_PIX_XRGB8888, /* 32 bit value 0x00RRGGBB (DRM_FORMAT_XRGB8888) */
    BGI_PIX_XBGR8888, /* 32 bit value 0x00BBGGRR (DRM_FORMAT_XBGR8888) */
    BGI_PIX_RGB888,   /* 24 bit value 0xRRGGBB: bytes B,G,R (DRM_FORMAT_RGB888) */
    BGI_PIX_BGR888,   /* 24 bit value 0xBBGGRR: bytes R,G,B (DRM_FORMAT_BGR888) */
    BGI_PIX_RGB565,   /* 16 bit rrrrrggggggbbbbb (DRM_FORMAT_RGB565) */
    BGI_PIX_BGR565,   /* 16 bit bbbbbggggggrrrrr (DRM_FORMAT_BGR565) */
} bgi_pixfmt;

/* Bytes per pixel (0 for BGI_PIX_NONE) and a name for messages. */
int bgi_pixfmt_bytes(bgi_pixfmt f);
const char *bgi_pixfmt_name(bgi_pixfmt f);
/* The device value of colour 0xRRGGBB (low bytes used for 16/24 bit). */
uint32_t bgi_pixfmt_pack(bgi_pixfmt f, uint32_t rgb);
/* The format described by fbdev bitfields (offset/length of red, green,
 * blue; bits per pixel), or BGI_PIX_NONE when it is none of ours. */
bgi_pixfmt bgi_pixfmt_from_bitfields(int bpp, int roff, int rlen, int goff, int glen, int boff,
                                     int blen);

/* A destination framebuffer. */
typedef struct bgi_surface {
    uint8_t *base; /* first byte of row 0 */
    size_t pitch;  /* bytes from one row to the next */
    int w, h;      /* device pixels */
    bgi_pixfmt fmt;
} bgi_surface;

typedef struct bgi_converter {
    bgi_surface dst;
    int lw, lh;       /* logical size */
    int scale;        /* device pixels per logical pixel, >= 1 */
    int ox, oy;       /* device position of logical (0,0); negative when cropped */
    uint8_t *row;     /* one converted device row, system memory */
    uint32_t dlut[256]; /* lut in device values, refreshed when lut changes */
    uint32_t dlut_from[256]; /* the lut dlut was made from */
    bool dlut_ok;
    /* Byte pages of 16-colour modes: two cells < 16 make an 8-bit key into
     * 256 ready pixel pairs (already scaled), one lookup per two cells.
     * NULL for scales above 4 (those rows are mostly memcpy anyway). Built
     * from dlut[0..15] when those differ from pairs_from. */
    uint8_t *pairs;
    uint32_t pairs_from[16];
    bool pairs_ok;
    /* Pages of 32-bit cells: byte j of dlut[i] for i < 16, as 16-byte
     * vectors, to look up sixteen indices with one shuffle per byte. */
    _Alignas(16) uint8_t planes[4][16];
    /* The row converters of 32-bit cells for this CPU's instruction set. */
    const struct bgi_row32_set *row32;
} bgi_converter;

/* The largest integer scale showing lw x lh on dw x dh (at least 1). */
int bgi_fit_scale(int lw, int lh, int dw, int dh);

/* Prepares conversion of an lw x lh page onto dst. scale 0 picks
 * bgi_fit_scale; a larger scale than fits is reduced. Returns 0, -EINVAL or
 * -ENOMEM. */
int bgi_converter_init(bgi_converter *cv, const bgi_surface *dst, int lw, int lh, int scale);
void bgi_converter_free(bgi_converter *cv);
/* The instruction sets the 32-bit-cell rows are built for (best first;
 * init picks the best this CPU has), and a choice of one for tests: its
 * name, or NULL when i is out of range or the CPU lacks it. */
int bgi_convert_isa_count(void);
const char *bgi_converter_use_isa(bgi_converter *cv, int i);
/* Fills everything outside the picture with black (call once per buffer). */
void bgi_convert_borders(const bgi_converter *cv);
/* Fills the whole destination with black (once, when a buffer is new). */
void bgi_convert_clear(const bgi_converter *cv);
/* Converts rectangle r of page (clipped to page and screen) into cv->dst. */
void bgi_convert(bgi_converter *cv, const bgi_canvas *page, const uint32_t *lut, bgi_rect r);
/* Where a buffer shows the mouse cursor (hot spot, logical coordinates). */
typedef struct bgi_cursor_drawn {
    bool shown;
    int x, y;
} bgi_cursor_drawn;
/* The logical rectangle of the cursor shape with its hot spot at (x, y). */
bgi_rect bgi_cursor_rect(int x, int y);
/*
 * bgi_convert plus the cursor overlay (cursor.h's bgi_cursor_shape, each
 * shape pixel scale x scale device pixels, black 'X', white '.'): converts
 * r, re-converts from the page where *cur says the cursor was when it moved
 * or hid, and draws it at (x, y) when shown and r or the move touched it.
 * The page is never written; the cost beyond r is O(cursor size). Updates
 * *cur; returns the logical rectangle changed on the device (for DirtyFB).
 * After bgi_convert_clear the caller resets *cur (nothing is drawn).
 */
bgi_rect bgi_convert_with_cursor(bgi_converter *cv, const bgi_canvas *page, const uint32_t *lut,
                                 bgi_rect r, bgi_cursor_drawn *cur, bool shown, int x, int y);
/* The device rectangle that logical rectangle r covers (clipped to the device);
 * for drmModeDirtyFB. Empty when nothing is visible. */
bgi_rect bgi_convert_device_rect(const bgi_converter *cv, bgi_rect r);

#endif
