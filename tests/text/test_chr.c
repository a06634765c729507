/*
 * test_chr.c - the Borland .CHR parser (src/text/chr.c).
 *
 * argv[1] is a TRIP.CHR that mkchr made at build time from Hershey's Roman
 * triplex at Borland's TRIP.CHR metrics (cap 24, dec -6): at that scale the
 * Hershey units are CHR units, so the .CHR must draw exactly the pixels of
 * the Hershey stand-in at every size. Then files chrgen_build makes in
 * memory, cut short at every length and corrupted field by field and byte
 * by byte: grInvalidFont each time, never a read past the end (the copies
 * are exactly as long as the file, for ASan).
 */
#include <string.h>

#include "chrgen.h"
#include "config.h"
#include "tctx.h"

#define W 640
#define H 200

static unsigned char *read_all(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    static unsigned char buf[BGI_JHF_MAX_BYTES];
    *len = fread(buf, 1, sizeof buf, f);
    fclose(f);
    unsigned char *b = malloc(*len);
    memcpy(b, buf, *len);
    return b;
}

static bgi_stroke_font *hershey(const char *file, int cap, int dec)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", BAREBGI_HERSHEY_DIR, file);
    size_t n = 0;
    unsigned char *b = read_all(path, &n);
    bgi_stroke_font *f = NULL;
    CHECK(b && bgi_jhf_load((const char *)b, n, cap, dec, &f) == grOk);
    free(b);
    return f;
}

/* Parses an exact-size copy of b[0..len). */
static int parse(const unsigned char *b, size_t len, bgi_stroke_font **out)
{
    unsigned char *c = malloc(len ? len : 1);
    memcpy(c, b, len);
    bgi_stroke_font *f = NULL;
    int r = bgi_chr_load(c, len, &f, NULL);
    free(c);
    if (out)
        *out = f;
    else
        bgi_stroke_font_free(f);
    return r;
}

static uint32_t draw(struct bgi *g, const bgi_stroke_font *f, const char *s, int charsize, int dir)
{
    tctx_clear(g);
    bgi_pen pen = bgi_current_pen(g);
    pen.style = 0xFFFF;
    pen.op = BGI_OP_COPY;
    bgi_rect clip = { 0, 0, W - 1, H - 1 };
    bgi_stroke_draw(&g->pages[0], clip, f, 5, 5, (const unsigned char *)s, strlen(s), bgi_stroke_scale_size(charsize),
                    dir, &pen);
    return tctx_checksum(g);
}

static void test_fixture(struct bgi *g, const char *path)
{
    size_t len = 0;
    unsigned char *b = read_all(path, &len);
    CHECK(b != NULL);
    if (!b)
        return;
    bgi_stroke_font *chr = NULL;
    char name[5];
    CHECK_EQ(bgi_chr_load(b, len, &chr, name), grOk);
    free(b);
    if (!chr)
        return;
    CHECK(strcmp(name, "TRIP") == 0);
    CHECK_EQ(chr->cap, 24);
    CHECK_EQ(chr->dec, -6);
    CHECK_EQ(bgi_stroke_text_height(chr, bgi_stroke_scale_size(4)), 30);
    bgi_stroke_font *her = hershey("rowmant.jhf", 24, -6);
    const char *text = "Hello, BGI! {[gjpqy]} 0123456789 ~%&@";
    for (int c = 32; c < 127; c++) {
        CHECK_EQ(chr->glyph[c].advance, her->glyph[c].advance);
        CHECK_EQ(chr->glyph[c].xmin, her->glyph[c].xmin);
        CHECK_EQ(chr->glyph[c].xmax, her->glyph[c].xmax);
    }
    CHECK_EQ(chr->glyph[31].advance, 0); /* outside first..first+n: no width */
    CHECK_EQ(chr->glyph[200].n, 0);
    for (int size = 1; size <= 10; size++) {
        uint32_t a = draw(g, chr, text, size, 0), h = draw(g, her, text, size, 0);
        if (a != h)
            fprintf(stderr, "size %d: .CHR 0x%08x, Hershey 0x%08x\n", size, a, h);
        CHECK_EQ(a, h);
        CHECK_EQ(bgi_stroke_text_width(chr, (const unsigned char *)text, strlen(text), bgi_stroke_scale_size(size)),
                 bgi_stroke_text_width(her, (const unsigned char *)text, strlen(text), bgi_stroke_scale_size(size)));
    }
    CHECK_EQ(draw(g, chr, "Vertical", 4, 1), draw(g, her, "Vertical", 4, 1));
    draw(g, chr, text, 4, 0);
    CHECK(tctx_count(g, NULL) > 500);
    tctx_png(g, "chr_fixture");
    bgi_stroke_font_free(chr);
    bgi_stroke_font_free(her);
}

/* A file by hand: glyph 'A' = move(1,2) move(3,4) draw(5,6), end; 'B' =
 * draw(2,0) from the origin, scan, end. */
static size_t handmade(unsigned char *b, unsigned char scan_op_x)
{
    memset(b, 0, 0x100);
    memcpy(b, "PK\b\bhand\x1a", 9);
    size_t pre = 9;
    b[pre] = 0x20; /* header at 0x20 */
    memcpy(b + pre + 2, "HAND", 4);
    unsigned char *h = b + 0x20;
    const unsigned char strokes[] = { 0x81, 0x02, 0x83, 0x04, 0x85, 0x86, 0, 0, /* A at 0 */
                                      0x82, 0x80, scan_op_x, 0x81, 0, 0 };   /* B at 8 */
    size_t fsize = 16 + 3 * 2 + sizeof strokes;
    b[pre + 6] = (unsigned char)fsize;
    h[0] = '+';
    h[1] = 2;
    h[4] = 'A';
    h[5] = 16 + 6;
    h[8] = 10;              /* cap */
    h[10] = (unsigned char)-3; /* dec */
    h[16] = 0;
    h[18] = 8;
    h[20] = 7; /* widths */
    h[21] = 4;
    memcpy(h + 22, strokes, sizeof strokes);
    return 0x20 + fsize;
}

static void test_commands(void)
{
    unsigned char b[0x100];
    size_t len = handmade(b, 0x01);
    bgi_stroke_font *f = NULL;
    CHECK_EQ(parse(b, len, &f), grOk);
    if (!f)
        return;
    CHECK_EQ(f->cap, 10);
    CHECK_EQ(f->dec, -3);
    const bgi_stroke_glyph *a = &f->glyph['A'], *bb = &f->glyph['B'];
    CHECK_EQ(a->advance, 7 * BGI_STROKE_ONE);
    /* the first move is dropped (another move follows): (3,4) -> (5,6) */
    CHECK_EQ(a->n, 2);
    CHECK_EQ(f->pts[2 * a->first], 3 * BGI_STROKE_ONE);
    CHECK_EQ(f->pts[2 * a->first + 1], 4 * BGI_STROKE_ONE);
    CHECK_EQ(f->pts[2 * a->first + 2], 5 * BGI_STROKE_ONE);
    CHECK_EQ(f->pts[2 * a->first + 3], 6 * BGI_STROKE_ONE);
    CHECK_EQ(a->xmin, 3 * BGI_STROKE_ONE);
    CHECK_EQ(a->xmax, 5 * BGI_STROKE_ONE);
    /* a draw before any move starts at the origin; the scan is skipped */
    CHECK_EQ(bb->n, 2);
    CHECK_EQ(f->pts[2 * bb->first], 0);
    CHECK_EQ(f->pts[2 * bb->first + 2], 2 * BGI_STROKE_ONE);
    CHECK_EQ(f->glyph['C'].advance, 0);
    bgi_stroke_font_free(f);
    /* 7-bit negative coordinates */
    b[0x20 + 22 + 2] = 0x80 | 0x7f; /* x of the second move: -1 */
    b[0x20 + 22 + 3] = 0x40;        /* y: -64 */
    CHECK_EQ(parse(b, len, &f), grOk);
    CHECK_EQ(f->pts[2 * f->glyph['A'].first], -1 * BGI_STROKE_ONE);
    CHECK_EQ(f->pts[2 * f->glyph['A'].first + 1], -64 * BGI_STROKE_ONE);
    bgi_stroke_font_free(f);
}

static void test_corrupt(struct bgi *g)
{
    bgi_stroke_font *src = hershey("futural.jhf", 14, -4);
    size_t len = 0;
    const char *err = NULL;
    unsigned char *good = chrgen_build(src, "LITT", 32, 126, &len, &err);
    bgi_stroke_font_free(src);
    CHECK(good != NULL);
    if (!good)
        return;
    CHECK_EQ(parse(good, len, NULL), grOk);
    /* cut short anywhere: refused */
    int bad = 0;
    for (size_t n = 0; n < len; n++)
        bad += parse(good, n, NULL) != grInvalidFont;
    CHECK_EQ(bad, 0);
    /* bytes after the font are fine (Borland's files are padded sometimes) */
    unsigned char *longer = calloc(1, len + 100);
    memcpy(longer, good, len);
    CHECK_EQ(parse(longer, len + 100, NULL), grOk);
    free(longer);

    unsigned char *b = malloc(len);
    size_t pre = (size_t)((unsigned char *)memchr(good, 0x1a, len) - good) + 1;
    unsigned char *h = b + CHRGEN_HEADER;
    unsigned nchars = good[CHRGEN_HEADER + 1];
#define CORRUPT(what)                                                        \
    do {                                                                     \
        memcpy(b, good, len);                                                \
        what;                                                                \
        int r_ = parse(b, len, NULL);                                        \
        if (r_ != grInvalidFont)                                             \
            fprintf(stderr, "%d: %s gave %d, not grInvalidFont\n", __LINE__, #what, r_); \
        CHECK_EQ(r_, grInvalidFont);                                         \
    } while (0)
    CORRUPT(b[2] = 'x');                                  /* signature */
    CORRUPT(memset(b + 4, 'x', pre - 4));                 /* no 0x1A */
    CORRUPT(b[pre] = 0; b[pre + 1] = 0);                  /* header size inside the prefix */
    CORRUPT(b[pre] = 0xff; b[pre + 1] = 0xff);            /* header size past the end */
    CORRUPT(b[pre + 6] = 0xff; b[pre + 7] = 0xff);        /* font size past the end */
    CORRUPT(b[pre + 6] = 4; b[pre + 7] = 0);              /* font size smaller than its header */
    CORRUPT(h[0] = '-');                                  /* font signature */
    CORRUPT(h[1] = 0; h[2] = 0);                          /* no characters */
    CORRUPT(h[4] = 200);                                  /* first + n > 256 */
    CORRUPT(h[5] = 3; h[6] = 0);                          /* strokes inside the tables */
    CORRUPT(h[5] = 0xff; h[6] = 0xff);                    /* strokes past the end */
    CORRUPT(h[8] = 0);                                    /* org_to_cap 0 */
    CORRUPT(h[10] = 5);                                   /* org_to_dec above the baseline */
    CORRUPT(h[16] = 0xff; h[17] = 0xff);                  /* a glyph offset past the end */
    CORRUPT(b[len - 2] = 0x80; b[len - 1] = 0x80);        /* the last glyph without its end */
    /* the last glyph starting on the very last byte of the data: half a command */
    size_t dlen = len - CHRGEN_HEADER - (good[CHRGEN_HEADER + 5] | good[CHRGEN_HEADER + 6] << 8);
    CORRUPT(h[16 + 2 * (nchars - 1)] = (unsigned char)(dlen - 1); h[17 + 2 * (nchars - 1)] = (unsigned char)((dlen - 1) >> 8));
    /* random damage: any answer but a crash; what loads can be drawn */
    uint32_t seed = 12345;
    int loaded = 0;
    for (int i = 0; i < 3000; i++) {
        memcpy(b, good, len);
        for (int k = 0; k < 1 + i % 4; k++) {
            seed = seed * 1103515245u + 12345u;
            size_t at = (seed >> 8) % len;
            seed = seed * 1103515245u + 12345u;
            b[at] = (unsigned char)(seed >> 16);
        }
        bgi_stroke_font *f = NULL;
        int r = parse(b, len, &f);
        CHECK(r == grOk || r == grInvalidFont);
        if (f) {
            loaded++;
            draw(g, f, "The quick brown fox", 1 + i % 10, i % 2);
            bgi_stroke_font_free(f);
        }
    }
    CHECK(loaded > 100); /* most damage is in the strokes and still parses */
    free(b);
    free(good);
    /* NULL and tiny */
    CHECK_EQ(bgi_chr_load(NULL, 0, &src, NULL), grInvalidFont);
    CHECK(src == NULL);
    CHECK_EQ(parse((const unsigned char *)"PK\b\b", 4, NULL), grInvalidFont);
}

int main(int argc, char **argv)
{
    struct bgi *g = tctx_new(W, H);
    if (argc > 1)
        test_fixture(g, argv[1]);
    else
        CHECK(!"no fixture given");
    test_commands();
    test_corrupt(g);
    tctx_free(g);
    return tctx_done("chr");
}
