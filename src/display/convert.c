#include "convert.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "graphics.h"
#include "cursor.h"

_Static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
               "convert.c writes device pixels as little-endian words");

int bgi_pixfmt_bytes(bgi_pixfmt f)
{
    switch (f) {
    case BGI_PIX_XRGB8888:
    case BGI_PIX_XBGR8888: return 4;
    case BGI_PIX_RGB888:
    case BGI_PIX_BGR888: return 3;
    case BGI_PIX_RGB565:
    case BGI_PIX_BGR565: return 2;
    default: return 0;
    }
}

const char *bgi_pixfmt_name(bgi_pixfmt f)
{
    switch (f) {
    case BGI_PIX_XRGB8888: return "XRGB8888";
    case BGI_PIX_XBGR8888: return "XBGR8888";
    case BGI_PIX_RGB888: return "RGB888";
    case BGI_PIX_BGR888: return "BGR888";
    case BGI_PIX_RGB565: return "RGB565";
    case BGI_PIX_BGR565: return "BGR565";
    default: return "none";
    }
}

/* Packing, one inline per format so that the row loops below specialise. */
static inline uint32_t swap_rb(uint32_t c)
{
    return ((c & 0xff) << 16) | (c & 0xff00) | ((c >> 16) & 0xff);
}
static inline uint32_t pack_565(uint32_t c)
{
    return ((c >> 8) & 0xf800) | ((c >> 5) & 0x07e0) | ((c >> 3) & 0x001f);
}

uint32_t bgi_pixfmt_pack(bgi_pixfmt f, uint32_t rgb)
{
    rgb &= 0xffffff;
    switch (f) {
    case BGI_PIX_XRGB8888:
    case BGI_PIX_RGB888: return rgb;
    case BGI_PIX_XBGR8888:
    case BGI_PIX_BGR888: return swap_rb(rgb);
    case BGI_PIX_RGB565: return pack_565(rgb);
    case BGI_PIX_BGR565: return pack_565(swap_rb(rgb));
    default: return 0;
    }
}

bgi_pixfmt bgi_pixfmt_from_bitfields(int bpp, int roff, int rlen, int goff, int glen, int boff,
                                     int blen)
{
    if ((bpp == 32 || bpp == 24) && rlen == 8 && glen == 8 && blen == 8 && goff == 8) {
        if (roff == 16 && boff == 0)
            return bpp == 32 ? BGI_PIX_XRGB8888 : BGI_PIX_RGB888;
        if (roff == 0 && boff == 16)
            return bpp == 32 ? BGI_PIX_XBGR8888 : BGI_PIX_BGR888;
    }
    if (bpp == 16 && rlen == 5 && glen == 6 && blen == 5 && goff == 5) {
        if (roff == 11 && boff == 0)
            return BGI_PIX_RGB565;
        if (roff == 0 && boff == 11)
            return BGI_PIX_BGR565;
    }
    return BGI_PIX_NONE;
}

int bgi_fit_scale(int lw, int lh, int dw, int dh)
{
    if (lw <= 0 || lh <= 0)
        return 1;
    int sx = dw / lw, sy = dh / lh;
    int s = sx < sy ? sx : sy;
    return s < 1 ? 1 : s;
}

/*
 * The pair table (cv->pairs): entry k holds the device bytes of cell k & 15
 * followed by those of cell k >> 4, each scale times: E = 2 * scale * bpp
 * bytes. Entries are stored and copied as pair_stride bytes, E rounded up
 * to 8-byte words where it is not one already (6, 12, 18 -> 8, 16, 24), so
 * each copy is one or two plain word or vector moves; the bytes past E land
 * where the next cell goes and are overwritten by it, or past the run in
 * the row buffer's slack.
 */
enum { PAIR_MAX_SCALE = 4, ROW_SLACK = 16 };

static size_t pair_stride(int bpp, int s)
{
    size_t e = 2 * (size_t)s * (size_t)bpp;
    return e <= 4 ? 4 : (e + 7) & ~(size_t)7;
}

int bgi_converter_init(bgi_converter *cv, const bgi_surface *dst, int lw, int lh, int scale)
{
    memset(cv, 0, sizeof *cv);
    int bpp = bgi_pixfmt_bytes(dst->fmt);
    if (!bpp || !dst->base || dst->w <= 0 || dst->h <= 0 || lw <= 0 || lh <= 0 ||
        dst->pitch < (size_t)dst->w * (size_t)bpp)
        return -EINVAL;
    int fit = bgi_fit_scale(lw, lh, dst->w, dst->h);
    if (scale <= 0 || scale > fit)
        scale = fit;
    cv->dst = *dst;
    cv->lw = lw;
    cv->lh = lh;
    cv->scale = scale;
    /* Centred; when even scale 1 does not fit, the middle is shown. */
    cv->ox = (dst->w - lw * scale) / 2;
    cv->oy = (dst->h - lh * scale) / 2;
    /* One row of the widest visible run, + ROW_SLACK bytes for the stores
     * that write a little past the pixels they mean (see pair_stride). */
    cv->row = malloc((size_t)dst->w * (size_t)bpp + ROW_SLACK);
    if (scale <= PAIR_MAX_SCALE)
        cv->pairs = malloc(256 * pair_stride(bpp, scale));
    if (!cv->row || (scale <= PAIR_MAX_SCALE && !cv->pairs)) {
        bgi_converter_free(cv);
        return -ENOMEM;
    }
    for (int i = 0; !cv->row32; i++) /* the baseline, last, is always there */
        bgi_converter_use_isa(cv, i);
    return 0;
}

void bgi_converter_free(bgi_converter *cv)
{
    free(cv->row);
    free(cv->pairs);
    cv->row = NULL;
    cv->pairs = NULL;
    cv->pairs_ok = false;
}

/* The logical columns/rows [lo, hi] that are visible on the device. */
static void visible_range(int off, int s, int n, int dn, int *lo, int *hi)
{
    *lo = off < 0 ? (-off + s - 1) / s : 0;
    int last = (dn - off) / s - 1; /* last logical index whose s pixels fit */
    *hi = last < n - 1 ? last : n - 1;
}

static bgi_rect visible_rect(const bgi_converter *cv, bgi_rect r)
{
    bgi_rect v;
    visible_range(cv->ox, cv->scale, cv->lw, cv->dst.w, &v.x0, &v.x1);
    visible_range(cv->oy, cv->scale, cv->lh, cv->dst.h, &v.y0, &v.y1);
    return bgi_rect_intersect(r, v);
}

bgi_rect bgi_convert_device_rect(const bgi_converter *cv, bgi_rect r)
{
    r = visible_rect(cv, r);
    if (bgi_rect_is_empty(r))
        return r;
    int s = cv->scale;
    bgi_rect d = { cv->ox + r.x0 * s, cv->oy + r.y0 * s, cv->ox + r.x1 * s + s - 1,
                   cv->oy + r.y1 * s + s - 1 };
    return d;
}

static void fill_black(const bgi_converter *cv, int x0, int y0, int x1, int y1)
{
    int bpp = bgi_pixfmt_bytes(cv->dst.fmt);
    if (x0 < 0) x0 = 0;
    if (y0 < 0) y0 = 0;
    if (x1 > cv->dst.w) x1 = cv->dst.w;
    if (y1 > cv->dst.h) y1 = cv->dst.h;
    if (x0 >= x1 || y0 >= y1)
        return;
    for (int y = y0; y < y1; y++)
        memset(cv->dst.base + (size_t)y * cv->dst.pitch + (size_t)x0 * (size_t)bpp, 0,
               (size_t)(x1 - x0) * (size_t)bpp);
}

void bgi_convert_clear(const bgi_converter *cv) { fill_black(cv, 0, 0, cv->dst.w, cv->dst.h); }

void bgi_convert_borders(const bgi_converter *cv)
{
    int pw = cv->lw * cv->scale, ph = cv->lh * cv->scale;
    int W = cv->dst.w, H = cv->dst.h;
    fill_black(cv, 0, 0, W, cv->oy);                       /* top */
    fill_black(cv, 0, cv->oy + ph, W, H);                  /* bottom */
    fill_black(cv, 0, cv->oy, cv->ox, cv->oy + ph);        /* left */
    fill_black(cv, cv->ox + pw, cv->oy, W, cv->oy + ph);   /* right */
}

/*
 * Row converters: n cells -> n*s device pixels. A byte cell is a palette
 * index (through dlut, already in device values); a 32-bit cell is an
 * index too, or a true colour packed here. One converter per device format
 * and cell width, so the pixel loop never tests either. The scale loop is
 * specialised for 1 and 2, the common cases.
 */
#define CELL32(c, PACK) (((c) & BAREBGI_RGB_FLAG) ? PACK((c) & 0xffffff) : dlut[(c) & 0xff])
#define CELL8(c, PACK) dlut[c]

#define DEFINE_ROW(NAME, T, IN, CELL, PACK)                                                  \
    static void NAME(T *restrict out, const IN *restrict in, int n, int s,                   \
                     const uint32_t *restrict dlut)                                          \
    {                                                                                        \
        if (s == 1) {                                                                        \
            for (int i = 0; i < n; i++)                                                      \
                out[i] = (T)CELL(in[i], PACK);                                               \
        } else if (s == 2) {                                                                 \
            for (int i = 0; i < n; i++) {                                                    \
                T v = (T)CELL(in[i], PACK);                                                  \
                out[2 * i] = v;                                                              \
                out[2 * i + 1] = v;                                                          \
            }                                                                                \
        } else {                                                                             \
            for (int i = 0; i < n; i++) {                                                    \
                T v = (T)CELL(in[i], PACK);                                                  \
                for (int k = 0; k < s; k++)                                                  \
                    *out++ = v;                                                              \
            }                                                                                \
        }                                                                                    \
    }

static inline uint32_t pack_id(uint32_t c) { return c; }
static inline uint32_t pack_bgr565(uint32_t c) { return pack_565(swap_rb(c)); }

/*
 * 32-bit cells to 32- and 16-bit pixels (convert_row32.h), a group of 32
 * cells (AVX2) or 16 at a time. A group whose cells all carry
 * BAREBGI_RGB_FLAG (a WinBGIm program's true colours) is packed with no
 * table; a group of indices below 16 (the rest of a 16-colour page that
 * holds one COLOR()) is looked up in registers; any other group cell by
 * cell. The per-cell test of the flag was a branch or a blend per pixel and
 * kept the loop scalar. Deciding per group costs a mispredicted branch only
 * where the kinds of cell change, at the edges of true-colour areas. All of
 * it is plain (GNU) C that the compiler vectorises, plus a few AVX2
 * intrinsics in that instance; each scale up to 3 is its own instance (s a
 * constant), larger ones share one.
 */
typedef uint8_t bgi_v16 __attribute__((vector_size(16)));

#if defined(__clang__)
/* clang has no variable-index __builtin_shuffle: a plain lookup. */
static inline bgi_v16 plane_lookup(bgi_v16 plane, bgi_v16 ix)
{
    bgi_v16 r;
    for (int k = 0; k < 16; k++)
        r[k] = plane[ix[k] & 15];
    return r;
}
#else
static inline bgi_v16 plane_lookup(bgi_v16 plane, bgi_v16 ix) { return __builtin_shuffle(plane, ix); }
#endif

/* The true-colour packs on vectors (of any lane count) */
#define vpack_id(x) ((x) & 0xffffff)
#define vswap_rb(x) ((((x) & 0xff) << 16) | ((x) & 0xff00) | (((x) >> 16) & 0xff))
#define vpack_565(x) ((((x) >> 8) & 0xf800) | (((x) >> 5) & 0x07e0) | (((x) >> 3) & 0x001f))
#define vpack_bgr565(x) vpack_565(vswap_rb(x))

/* rows rows of n 32-bit cells (stride cells apart) from in, each onto s
 * device rows from out (pitch apart), each cell s x s pixels. A call per
 * rectangle, not per row: at scale 1 the call, the set-up of the
 * constants and the saved registers cost a sixth of a 640-cell row. */
typedef void row32_fn(uint8_t *restrict out, size_t pitch, const uint32_t *restrict in,
                      size_t stride, int n, int rows, int s, const uint32_t *restrict dlut,
                      const bgi_v16 *restrict planes, bool all_rgb, uint8_t *restrict learn);
struct bgi_row32_set {
    const char *isa;
    row32_fn *xrgb, *xbgr, *rgb565, *bgr565;
};
typedef struct bgi_row32_set row32_set;

/*
 * One instance of convert_row32.h per instruction set, picked once per
 * converter: on x86-64 (GCC) AVX2 with 32-byte vectors, SSSE3 (the byte
 * shuffle of the small-index lookup) and the baseline; elsewhere, and with
 * -DBGI_PORTABLE, the baseline alone (16-byte vectors: SSE2, NEON), which
 * is what aarch64 runs and test-convert-portable tests.
 */
#if defined(__x86_64__) && !defined(BGI_PORTABLE) && defined(__GNUC__) && !defined(__clang__)
#define BGI_ROW32_X86 1
#pragma GCC push_options
#pragma GCC target("avx2")
#include <immintrin.h>
#define R32_MADD565 1
#define R32_ISA _avx2
#define R32_NAME "avx2"
#define R32_VB 32
#include "convert_row32.h"
#undef R32_MADD565
#undef R32_ISA
#undef R32_NAME
#undef R32_VB
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("ssse3")
#define R32_ISA _ssse3
#define R32_NAME "ssse3"
#define R32_VB 16
#include "convert_row32.h"
#undef R32_ISA
#undef R32_NAME
#undef R32_VB
#pragma GCC pop_options
#endif
#define R32_ISA _base
#define R32_NAME "baseline"
#define R32_VB 16
#include "convert_row32.h"
#undef R32_ISA
#undef R32_NAME
#undef R32_VB

/* Best first. */
static const row32_set *const row32_sets[] = {
#ifdef BGI_ROW32_X86
    &row32_set_avx2,
    &row32_set_ssse3,
#endif
    &row32_set_base,
};
enum { ROW32_SETS = sizeof row32_sets / sizeof row32_sets[0] };

static bool row32_supported(const row32_set *set)
{
#ifdef BGI_ROW32_X86
    __builtin_cpu_init();
    if (set == &row32_set_avx2)
        return __builtin_cpu_supports("avx2");
    if (set == &row32_set_ssse3)
        return __builtin_cpu_supports("ssse3");
#endif
    return set == &row32_set_base;
}

int bgi_convert_isa_count(void) { return ROW32_SETS; }

const char *bgi_converter_use_isa(bgi_converter *cv, int i)
{
    if (i < 0 || i >= ROW32_SETS || !row32_supported(row32_sets[i]))
        return NULL;
    cv->row32 = row32_sets[i];
    return row32_sets[i]->isa;
}

/* byte cells above PAIR_MAX_SCALE (up to it, row8_pairs below): the device
 * format is all in dlut already */
DEFINE_ROW(row8_32, uint32_t, uint8_t, CELL8, pack_id)
DEFINE_ROW(row8_16, uint16_t, uint8_t, CELL8, pack_id)

/* 24 bit: value v stored as bytes v, v>>8, v>>16 (the 4-byte store may spill one
 * byte past the run, which the row buffer has room for). */
#define DEFINE_ROW24(NAME, IN, CELL, PACK)                                                   \
    static void NAME(uint8_t *restrict out, const IN *restrict in, int n, int s,             \
                     const uint32_t *restrict dlut)                                          \
    {                                                                                        \
        for (int i = 0; i < n; i++) {                                                        \
            uint32_t v = CELL(in[i], PACK);                                                  \
            for (int k = 0; k < s; k++) {                                                    \
                memcpy(out, &v, 4);                                                          \
                out += 3;                                                                    \
            }                                                                                \
        }                                                                                    \
    }

DEFINE_ROW24(row_rgb888, uint32_t, CELL32, pack_id)
DEFINE_ROW24(row_bgr888, uint32_t, CELL32, swap_rb)
DEFINE_ROW24(row8_24, uint8_t, CELL8, pack_id)

/*
 * Byte cells at scales 1..PAIR_MAX_SCALE. Eight cells are loaded as one
 * word; when none has a bit above the low nibble (all of a 16-colour
 * page, where cells are masked to getmaxcolor()), w | w >> 4 holds the
 * pair keys cell0 | cell1 << 4 etc. in its even bytes, and each pair is one
 * table copy. From the first word that has a larger index (256-colour
 * modes) the rest of the row goes cell by cell as before: deciding per word
 * instead costs a mispredicted branch wherever small and large indices are
 * mixed. All in plain C so that ARM gets the same loop; bpp and s are
 * constants in each instance.
 */
#define HIGH_NIBBLES 0xf0f0f0f0f0f0f0f0ull

static inline __attribute__((always_inline)) void
row8_pairs(uint8_t *restrict out, const uint8_t *restrict in, int n,
           const uint32_t *restrict dlut, const uint8_t *restrict pairs, int bpp, int s)
{
    const size_t c = (size_t)s * (size_t)bpp, e = 2 * c, stride = pair_stride(bpp, s);
    int i = 0;
    for (; i + 8 <= n; i += 8, out += 8 * c) {
        uint64_t w;
        memcpy(&w, in + i, 8);
        if (w & HIGH_NIBBLES)
            break; /* a 256-colour row: per cell from here, not a guess per word */
        w |= w >> 4;
        memcpy(out, pairs + (w & 0xff) * stride, stride);
        memcpy(out + e, pairs + ((w >> 16) & 0xff) * stride, stride);
        memcpy(out + 2 * e, pairs + ((w >> 32) & 0xff) * stride, stride);
        memcpy(out + 3 * e, pairs + ((w >> 48) & 0xff) * stride, stride);
    }
    /* The rest, per cell; for 24 bit here, where the constant s unrolls the
     * pixel loop that row8_24 cannot. */
    if (bpp == 4) {
        row8_32((uint32_t *)(void *)out, in + i, n - i, s, dlut);
    } else if (bpp == 2) {
        row8_16((uint16_t *)(void *)out, in + i, n - i, s, dlut);
    } else {
        for (; i < n; i++, out += c)
            for (int k = 0; k < s; k++)
                memcpy(out + 3 * k, &dlut[in[i]], 4); /* spills a byte, see row8_24 */
    }
}

typedef void row8_fn(uint8_t *restrict out, const uint8_t *restrict in, int n,
                     const uint32_t *restrict dlut, const uint8_t *restrict pairs);
#define DEFINE_ROW8(BPP, S)                                                                  \
    static void row8_##BPP##_##S(uint8_t *restrict out, const uint8_t *restrict in, int n,    \
                                 const uint32_t *restrict dlut,                              \
                                 const uint8_t *restrict pairs)                              \
    {                                                                                        \
        row8_pairs(out, in, n, dlut, pairs, BPP, S);                                         \
    }
#define DEFINE_ROW8_SCALES(BPP) DEFINE_ROW8(BPP, 1) DEFINE_ROW8(BPP, 2) DEFINE_ROW8(BPP, 3) \
    DEFINE_ROW8(BPP, 4)
DEFINE_ROW8_SCALES(2)
DEFINE_ROW8_SCALES(3)
DEFINE_ROW8_SCALES(4)
_Static_assert(PAIR_MAX_SCALE == 4, "row8_fns has a column per scale");
static row8_fn *const row8_fns[3][PAIR_MAX_SCALE] = {
    { row8_2_1, row8_2_2, row8_2_3, row8_2_4 },
    { row8_3_1, row8_3_2, row8_3_3, row8_3_4 },
    { row8_4_1, row8_4_2, row8_4_3, row8_4_4 },
};

/* (Re)builds cv->pairs when the first 16 device colours changed: at most
 * 256 * 2 * scale pixels, next to a page of cells it is free. */
static void refresh_pairs(bgi_converter *cv)
{
    if (cv->pairs_ok && !memcmp(cv->pairs_from, cv->dlut, sizeof cv->pairs_from))
        return;
    memcpy(cv->pairs_from, cv->dlut, sizeof cv->pairs_from);
    const int bpp = bgi_pixfmt_bytes(cv->dst.fmt), s = cv->scale;
    const size_t stride = pair_stride(bpp, s);
    for (int k = 0; k < 256; k++) {
        uint8_t *p = cv->pairs + (size_t)k * stride;
        memset(p, 0, stride);
        for (int j = 0; j < 2 * s; j++) {
            uint32_t v = cv->dlut[j < s ? k & 15 : k >> 4];
            memcpy(p + (size_t)j * (size_t)bpp, &v, (size_t)bpp);
        }
    }
    cv->pairs_ok = true;
}

static void refresh_dlut(bgi_converter *cv, const uint32_t *lut)
{
    /* Unchanged palettes (every present but those after setpalette) cost a
     * compare: packing 256 colours took as long as presenting 10 rows. */
    if (cv->dlut_ok && !memcmp(cv->dlut_from, lut, sizeof cv->dlut_from))
        return;
    memcpy(cv->dlut_from, lut, sizeof cv->dlut_from);
    cv->dlut_ok = true;
    for (int i = 0; i < 256; i++)
        cv->dlut[i] = bgi_pixfmt_pack(cv->dst.fmt, lut[i]);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 16; i++)
            cv->planes[j][i] = (uint8_t)(cv->dlut[i] >> (8 * j));
}

/* Converts r (any rectangle) with cv->dlut as it is. */
static void convert_rect(bgi_converter *cv, const bgi_canvas *page, bgi_rect r)
{
    bgi_rect pr = { 0, 0, page->w - 1, page->h - 1 };
    r = visible_rect(cv, bgi_rect_intersect(r, pr));
    if (bgi_rect_is_empty(r) || !cv->row)
        return;

    bgi_pixfmt f = cv->dst.fmt;

    const int s = cv->scale, n = r.x1 - r.x0 + 1;
    const size_t bpp = (size_t)bgi_pixfmt_bytes(f);
    const size_t bytes = (size_t)n * (size_t)s * bpp;
    uint8_t *dst = cv->dst.base + (size_t)(cv->oy + r.y0 * s) * cv->dst.pitch +
                   (size_t)(cv->ox + r.x0 * s) * bpp;

    row8_fn *fast = NULL; /* byte pages at scales that have the pair table */
    if (!page->wide && cv->pairs) {
        fast = row8_fns[bpp - 2][s - 1];
        if (n >= 8) /* shorter runs never reach the table */
            refresh_pairs(cv);
    }
    const bgi_v16 *planes = (const bgi_v16 *)(const void *)cv->planes;
    row32_fn *row32 = NULL; /* 32-bit cells to 32- or 16-bit pixels, in place */
    if (page->wide) {
        switch (f) {
        case BGI_PIX_XRGB8888: row32 = cv->row32->xrgb; break;
        case BGI_PIX_XBGR8888: row32 = cv->row32->xbgr; break;
        case BGI_PIX_RGB565: row32 = cv->row32->rgb565; break;
        case BGI_PIX_BGR565: row32 = cv->row32->bgr565; break;
        default: break;
        }
    }
    if (row32) {
        /* Written where it goes, each of the s rows in the same
         * whole-vector stores, in order, that memcpy would make
         * (write-only still): the row buffer cost a second pass over
         * the same bytes. */
        /* By runs of rows marked all true colours (canvas.h) or not; a
         * whole row not marked that turns out to be all true colours is
         * marked as it is converted (the marks are the page's hint, not
         * its cells; every write after this drops or keeps them). */
        uint8_t *learn = r.x0 == 0 && n == page->w ? page->rgb_rows : NULL;
        for (int y = r.y0; y <= r.y1;) {
            bool rgb = bgi_canvas_row_rgb(page, y);
            int y1 = y;
            while (y1 < r.y1 && bgi_canvas_row_rgb(page, y1 + 1) == rgb)
                y1++;
            row32(dst + (size_t)(y - r.y0) * (size_t)s * cv->dst.pitch, cv->dst.pitch,
                  bgi_canvas_row32(page, y) + r.x0, (size_t)page->stride, n, y1 - y + 1, s,
                  cv->dlut, planes, rgb, rgb || !learn ? NULL : learn + y);
            y = y1 + 1;
        }
        return;
    }
    for (int y = r.y0; y <= r.y1; y++) {
        if (fast) {
            fast(cv->row, bgi_canvas_row8(page, y) + r.x0, n, cv->dlut, cv->pairs);
        } else if (!page->wide) {
            const uint8_t *in8 = bgi_canvas_row8(page, y) + r.x0;
            switch (bpp) {
            case 4: row8_32((uint32_t *)(void *)cv->row, in8, n, s, cv->dlut); break;
            case 3: row8_24(cv->row, in8, n, s, cv->dlut); break;
            case 2: row8_16((uint16_t *)(void *)cv->row, in8, n, s, cv->dlut); break;
            default: return;
            }
        } else {
            const bgi_cell *in = bgi_canvas_row32(page, y) + r.x0;
            switch (f) {
            case BGI_PIX_RGB888: row_rgb888(cv->row, in, n, s, cv->dlut); break;
            case BGI_PIX_BGR888: row_bgr888(cv->row, in, n, s, cv->dlut); break;
            default: return;
            }
        }
        for (int k = 0; k < s; k++) {
            memcpy(dst, cv->row, bytes);
            dst += cv->dst.pitch;
        }
    }
}

void bgi_convert(bgi_converter *cv, const bgi_canvas *page, const uint32_t *lut, bgi_rect r)
{
    refresh_dlut(cv, lut);
    convert_rect(cv, page, r);
}

/* ---- the mouse cursor, drawn over the converted page ---- */

bgi_rect bgi_cursor_rect(int x, int y)
{
    bgi_rect c = { x, y, x + BGI_CURSOR_W - 1, y + BGI_CURSOR_H - 1 };
    return c;
}

static void put_pixel(const bgi_converter *cv, int dx, int dy, uint32_t v, size_t bpp)
{
    uint8_t *p = cv->dst.base + (size_t)dy * cv->dst.pitch + (size_t)dx * bpp;
    memcpy(p, &v, bpp); /* little-endian: the low bpp bytes are the pixel */
}

/* The shape, each shape pixel as scale x scale device pixels, where the
 * logical pixel under it is visible and on the page. */
static void draw_cursor(const bgi_converter *cv, const bgi_canvas *page, int x, int y)
{
    bgi_rect pr = { 0, 0, page->w - 1, page->h - 1 };
    bgi_rect vis = visible_rect(cv, bgi_rect_intersect(bgi_cursor_rect(x, y), pr));
    if (bgi_rect_is_empty(vis))
        return;
    const size_t bpp = (size_t)bgi_pixfmt_bytes(cv->dst.fmt);
    const uint32_t ink[2] = { bgi_pixfmt_pack(cv->dst.fmt, 0x000000),
                              bgi_pixfmt_pack(cv->dst.fmt, 0xffffff) };
    const int s = cv->scale;
    for (int ly = vis.y0; ly <= vis.y1; ly++) {
        const char *row = bgi_cursor_shape[ly - y];
        for (int lx = vis.x0; lx <= vis.x1; lx++) {
            char c = row[lx - x];
            if (c != 'X' && c != '.')
                continue;
            uint32_t v = ink[c == '.'];
            int dx = cv->ox + lx * s, dy = cv->oy + ly * s;
            for (int j = 0; j < s; j++)
                for (int i = 0; i < s; i++)
                    put_pixel(cv, dx + i, dy + j, v, bpp);
        }
    }
}

bgi_rect bgi_convert_with_cursor(bgi_converter *cv, const bgi_canvas *page, const uint32_t *lut,
                                 bgi_rect r, bgi_cursor_drawn *cur, bool shown, int x, int y)
{
    refresh_dlut(cv, lut);
    bgi_rect touched = r;
    bgi_rect old = cur->shown ? bgi_cursor_rect(cur->x, cur->y) : bgi_rect_empty();
    bool same = shown && cur->shown && cur->x == x && cur->y == y;
    bool hit = !bgi_rect_is_empty(bgi_rect_intersect(old, r));
    if (same && !hit) {
        convert_rect(cv, page, r); /* the cursor's pixels are untouched */
        return touched;
    }
    if (!same && !bgi_rect_is_empty(old)) {
        convert_rect(cv, page, old); /* the page comes back where the cursor was */
        touched = bgi_rect_union(touched, old);
    }
    convert_rect(cv, page, r);
    if (shown) {
        draw_cursor(cv, page, x, y);
        touched = bgi_rect_union(touched, bgi_cursor_rect(x, y));
    }
    cur->shown = shown;
    cur->x = x;
    cur->y = y;
    return touched;
}
