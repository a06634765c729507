/*
 * pnm.c - netpbm PPM (P3, P6) and PGM (P2, P5) by the netpbm grammar
 * (netpbm's ppm(5)/pgm(5) pages):
 *   magic "P6" | "P3" | "P5" | "P2", whitespace, width, whitespace, height,
 *   whitespace, maxval (1..65535), ONE whitespace character, the raster.
 * Whitespace is blanks, TABs, CRs and LFs; a "#" up to the next CR or LF is
 * a comment anywhere in the header before the character that ends maxval,
 * and stands for that line end (so "255#c\n" ends the header at the
 * comment's line end; "255\n#c" starts the raster with "#"). Every token
 * must be followed by whitespace: "P64 4 255" is refused. Binary samples are
 * one byte, or two (big-endian) when maxval > 255; plain samples are
 * decimal numbers separated by whitespace. A sample above maxval, a short
 * raster, or a number out of range is an error; bytes after the raster
 * (further images) are ignored. Samples are scaled to 0..255, rounded.
 */
#include <errno.h>
#include <stdbool.h>

#include "imageio.h"

typedef struct scan {
    const unsigned char *b;
    size_t len, pos;
} scan;

static bool is_ws(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/* The next header character, a comment read as its line end; -1 at the end. */
static int header_char(scan *s)
{
    if (s->pos >= s->len)
        return -1;
    int c = s->b[s->pos++];
    if (c != '#')
        return c;
    while (s->pos < s->len && s->b[s->pos] != '\n' && s->b[s->pos] != '\r')
        s->pos++;
    return s->pos < s->len ? s->b[s->pos++] : -1;
}

/* Whitespace, then a decimal number ended by one whitespace character
 * (consumed) or the end of the data. -1 for none, a non-digit, anything
 * else right after it, or > max. */
static long number(scan *s, long max)
{
    int c;
    do
        c = header_char(s);
    while (c >= 0 && is_ws(c));
    if (c < '0' || c > '9')
        return -1;
    long v = 0;
    while (c >= '0' && c <= '9') {
        v = v * 10 + (c - '0');
        if (v > max)
            return -1;
        c = header_char(s);
    }
    return c < 0 || is_ws(c) ? v : -1;
}

int bgi_pnm_decode(const unsigned char *buf, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen)
{
    im->w = im->h = 0;
    im->rgb = NULL;
    if (len < 2 || buf[0] != 'P' || (buf[1] != '2' && buf[1] != '3' && buf[1] != '5' && buf[1] != '6'))
        return bgi_image_say(err, errlen, -EINVAL, "not a PPM or PGM file (no P2, P3, P5 or P6 signature)");
    bool binary = buf[1] >= '5', colour = buf[1] == '3' || buf[1] == '6';
    scan s = { buf, len, 2 };
    /* the magic number itself must be followed by whitespace */
    size_t at = s.pos;
    int c = header_char(&s);
    if (c < 0 || !is_ws(c))
        return bgi_image_say(err, errlen, -EINVAL, "no whitespace after the magic number P%c", buf[1]);
    s.pos = at;
    long w = number(&s, 1000000), h = w < 0 ? -1 : number(&s, 1000000);
    long maxval = h < 0 ? -1 : number(&s, 65535);
    if (w < 1 || h < 1 || maxval < 1)
        return bgi_image_say(err, errlen, -EINVAL,
                             "bad header: width, height (1 or more) and maxval (1..65535) must each be a "
                             "number followed by whitespace");
    int rc = bgi_image_alloc(im, w, h);
    if (rc)
        return bgi_image_say(err, errlen, rc, "%ldx%ld: %s", w, h, rc == -EFBIG ? "too large" : "out of memory");
    size_t n = (size_t)w * (size_t)h * (colour ? 3 : 1);
    int bytes = maxval > 255 ? 2 : 1;
    if (binary && (s.len - s.pos) / (size_t)bytes < n) {
        bgi_image_free(im);
        return bgi_image_say(err, errlen, -EINVAL, "the raster ends early (%zu of %zu samples)",
                             (s.len - s.pos) / (size_t)bytes, n);
    }
    for (size_t i = 0; i < n; i++) {
        long v;
        if (!binary) {
            v = number(&s, 65535);
        } else if (bytes == 1) {
            v = s.b[s.pos++];
        } else {
            v = s.b[s.pos] << 8 | s.b[s.pos + 1];
            s.pos += 2;
        }
        if (v < 0 || v > maxval) {
            bgi_image_free(im);
            return bgi_image_say(err, errlen, -EINVAL, "sample %zu %s", i,
                                 v < 0 ? "missing or not a number" : "above maxval");
        }
        unsigned char u = (unsigned char)((v * 255 + maxval / 2) / maxval);
        if (colour) {
            im->rgb[i] = u;
        } else {
            im->rgb[3 * i] = im->rgb[3 * i + 1] = im->rgb[3 * i + 2] = u;
        }
    }
    return 0;
}
