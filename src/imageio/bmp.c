/*
 * bmp.c - Windows BMP, written from the published layout:
 *   BITMAPFILEHEADER (14 bytes): "BM", u32 file size, 4 reserved,
 *     u32 offset of the pixels;
 *   BITMAPINFOHEADER (40 bytes; the V4 108 and V5 124 extend it):
 *     u32 size, s32 width, s32 height (negative: rows top first), u16
 *     planes (1), u16 bits per pixel, u32 compression (0 = BI_RGB),
 *     u32 image size, 2 x s32 resolution, u32 colours used, u32 important;
 *   for 1, 4 and 8 bits a palette of B G R x quads after the info header;
 *   rows of B G R (24), B G R x (32) or indices (1, 4, 8 bits, the first
 *   pixel in the high bits), each padded to 4 bytes, bottom row first
 *   unless the height is negative.
 * Read: 1, 4, 8, 24 and 32 bits, BI_RGB (and BI_BITFIELDS with the
 * standard masks for 32); everything is checked against the file's length
 * first.
 * Written: 24-bit bottom-up BI_RGB, as WinBGIm's writeimagefile does.
 */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imageio.h"

static uint32_t u32(const unsigned char *p) { return p[0] | p[1] << 8 | p[2] << 16 | (uint32_t)p[3] << 24; }
static unsigned u16(const unsigned char *p) { return p[0] | p[1] << 8; }

int bgi_bmp_decode(const unsigned char *b, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen)
{
    im->w = im->h = 0;
    im->rgb = NULL;
    if (len < 14 + 40 || b[0] != 'B' || b[1] != 'M')
        return bgi_image_say(err, errlen, -EINVAL, "not a BMP file (no BM header)");
    uint32_t off = u32(b + 10), hsize = u32(b + 14);
    if (hsize != 40 && hsize != 52 && hsize != 56 && hsize != 108 && hsize != 124)
        return bgi_image_say(err, errlen, -EINVAL, "BMP info header of %u bytes: only Windows BMP 3..5 is read",
                             hsize);
    if (len < 14 + (size_t)hsize)
        return bgi_image_say(err, errlen, -EINVAL, "BMP header cut short");
    int32_t w = (int32_t)u32(b + 18), h = (int32_t)u32(b + 22);
    unsigned planes = u16(b + 26), bpp = u16(b + 28);
    uint32_t comp = u32(b + 30), used = u32(b + 46);
    if (planes != 1 || (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 24 && bpp != 32))
        return bgi_image_say(err, errlen, -EINVAL, "BMP with %u bits per pixel: 1, 4, 8, 24 and 32 are read", bpp);
    bool fields = comp == 3 && bpp == 32;
    if (comp != 0 && !fields)
        return bgi_image_say(err, errlen, -EINVAL, "compressed BMP (method %u): only uncompressed is read", comp);
    if (fields) {
        /* the masks follow a 40-byte header, or are in the V4/V5 header */
        if (len < 14 + 40 + 12 || u32(b + 54) != 0xff0000u || u32(b + 58) != 0xff00u || u32(b + 62) != 0xffu)
            return bgi_image_say(err, errlen, -EINVAL, "32-bit BMP with colour masks other than 8:8:8");
    }
    bool top_down = h < 0;
    int64_t hh = h < 0 ? -(int64_t)h : h;
    if (w < 1 || hh < 1)
        return bgi_image_say(err, errlen, -EINVAL, "BMP of %dx%lld pixels", (int)w, (long long)hh);
    if (w > BGI_IMAGE_MAX || hh > BGI_IMAGE_MAX)
        return bgi_image_say(err, errlen, -EFBIG, "%dx%lld BMP: larger than %d pixels a side", (int)w,
                             (long long)hh, BGI_IMAGE_MAX);
    size_t stride = (((size_t)w * bpp + 31) / 32) * 4;
    const unsigned char *pal = NULL;
    size_t ncolors = 0;
    if (bpp <= 8) {
        ncolors = used ? used : (size_t)1 << bpp;
        size_t pstart = 14 + (size_t)hsize;
        if (ncolors > ((size_t)1 << bpp) || pstart + 4 * ncolors > len || pstart + 4 * ncolors > off)
            return bgi_image_say(err, errlen, -EINVAL, "BMP palette of %zu colours does not fit", ncolors);
        pal = b + pstart;
    }
    if (off < 14 + (size_t)hsize || off > len || (len - off) / stride < (size_t)hh)
        return bgi_image_say(err, errlen, -EINVAL, "BMP pixels cut short or outside the file");
    int rc = bgi_image_alloc(im, w, (long)hh);
    if (rc)
        return bgi_image_say(err, errlen, rc, "out of memory");
    for (int64_t y = 0; y < hh; y++) {
        const unsigned char *row = b + off + (size_t)(top_down ? y : hh - 1 - y) * stride;
        unsigned char *o = im->rgb + (size_t)y * (size_t)w * 3;
        for (int32_t x = 0; x < w; x++, o += 3) {
            const unsigned char *p;
            if (bpp <= 8) {
                unsigned bit = (unsigned)x * bpp, idx = (row[bit / 8] >> (8 - bpp - bit % 8)) & ((1u << bpp) - 1);
                if (idx >= ncolors) {
                    bgi_image_free(im);
                    return bgi_image_say(err, errlen, -EINVAL, "BMP pixel index %u outside the %zu-colour palette",
                                         idx, ncolors);
                }
                p = pal + 4 * idx;
            } else {
                p = row + (size_t)x * (bpp / 8);
            }
            o[0] = p[2];
            o[1] = p[1];
            o[2] = p[0];
        }
    }
    return 0;
}

static void put32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

int bgi_bmp_write(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen)
{
    size_t stride = ((size_t)im->w * 3 + 3) & ~(size_t)3;
    size_t size = 54 + stride * (size_t)im->h;
    unsigned char hd[54] = { 'B', 'M' };
    put32(hd + 2, (uint32_t)size);
    put32(hd + 10, 54);
    put32(hd + 14, 40);
    put32(hd + 18, (uint32_t)im->w);
    put32(hd + 22, (uint32_t)im->h);
    hd[26] = 1;
    hd[28] = 24;
    put32(hd + 34, (uint32_t)(stride * (size_t)im->h));
    put32(hd + 38, 2835); /* 72 dots per inch */
    put32(hd + 42, 2835);
    FILE *f = fopen(path, "wb");
    if (!f)
        return bgi_image_say(err, errlen, -errno, "%s: %s", path, strerror(errno));
    unsigned char *row = malloc(stride);
    bool ok = row && fwrite(hd, 1, sizeof hd, f) == sizeof hd;
    for (int y = im->h - 1; ok && y >= 0; y--) {
        const unsigned char *s = im->rgb + (size_t)y * (size_t)im->w * 3;
        memset(row, 0, stride);
        for (int x = 0; x < im->w; x++) {
            row[3 * x] = s[3 * x + 2];
            row[3 * x + 1] = s[3 * x + 1];
            row[3 * x + 2] = s[3 * x];
        }
        ok = fwrite(row, 1, stride, f) == stride;
    }
    free(row);
    int e = ok ? 0 : (errno ? errno : EIO);
    if (fclose(f) != 0 && ok)
        e = errno ? errno : EIO;
    return e ? bgi_image_say(err, errlen, -e, "%s: %s", path, strerror(e)) : 0;
}
