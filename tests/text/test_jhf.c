/*
 * test_jhf.c - the Hershey parser: every installed .jhf parses; small
 * hand-written fonts give the expected glyphs; malformed, truncated,
 * corrupted, absurd and huge inputs give grInvalidFont and never crash
 * (run it under ASan+UBSan too).
 */
#include <dirent.h>
#include <string.h>

#include "config.h"
#include "tctx.h"

static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    *len = (size_t)n;
    return b;
}

static int load(const char *s, size_t n, bgi_stroke_font **f)
{
    return bgi_jhf_load(s, n, 0, 0, f);
}

static int load_str(const char *s)
{
    bgi_stroke_font *f = NULL;
    int r = load(s, strlen(s), &f);
    CHECK((r == grOk) == (f != NULL));
    bgi_stroke_font_free(f);
    return r;
}

/* Draws with a font that loaded, to make sure its data is usable. */
static void exercise(const bgi_stroke_font *f)
{
    static bgi_canvas c;
    if (!c.px8)
        bgi_canvas_init(&c, 64, 48);
    unsigned char all[256];
    for (int i = 0; i < 255; i++)
        all[i] = (unsigned char)(i + 1);
    bgi_rect clip = { 0, 0, 63, 47 };
    bgi_pen pen = { 15, 0xFFFF, 1, BGI_OP_COPY };
    bgi_stroke_draw(&c, clip, f, -3, -5, all, 255, bgi_stroke_scale_size(7), 0, &pen);
    bgi_stroke_draw(&c, clip, f, 10, -200, all, 255, bgi_stroke_scale_user(32767, 1, 1, 32767), 1, &pen);
    CHECK(bgi_stroke_text_width(f, all, 255, bgi_stroke_scale_size(1)) >= 0);
}

static void test_installed(void)
{
    DIR *d = opendir(BAREBGI_HERSHEY_DIR);
    CHECK(d != NULL);
    if (!d)
        return;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (l < 5 || strcmp(e->d_name + l - 4, ".jhf") != 0)
            continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", BAREBGI_HERSHEY_DIR, e->d_name);
        size_t len;
        char *buf = slurp(path, &len);
        CHECK(buf != NULL);
        if (!buf)
            continue;
        bgi_stroke_font *f = NULL;
        int r = load(buf, len, &f);
        if (r != grOk)
            fprintf(stderr, "%s: %d\n", e->d_name, r);
        CHECK_EQ(r, grOk);
        if (f) {
            CHECK(f->cap > 0 && f->dec < 0);
            CHECK(f->glyph['A'].n > 0 || f->glyph['!'].n > 0);
            exercise(f);
        }
        bgi_stroke_font_free(f);
        free(buf);
        n++;
    }
    closedir(d);
    CHECK(n >= 30);
}

static void test_small_fonts(void)
{
    /* space (no strokes, 16 wide), '!' a vertical line and a dot */
    const char *two = "  699  1JZ\n 2714  9MWRFRT RRYQZR[SZRY\n";
    bgi_stroke_font *f = NULL;
    CHECK_EQ(load(two, strlen(two), &f), grOk);
    if (f) {
        CHECK_EQ(f->glyph[' '].advance, 16 * BGI_STROKE_ONE);
        CHECK_EQ(f->glyph[' '].n, 0);
        CHECK_EQ(f->glyph['!'].advance, 10 * BGI_STROKE_ONE);
        CHECK_EQ(f->glyph['!'].n, 8); /* 2 + pen up + 5 */
        /* no 'H': capitals 21 units over a baseline at +9, Hershey's convention */
        CHECK_EQ(f->cap, 24);
        /* 'R','F' is x 0, y -12: 5 units right of the left bearing (-5), 21 above the baseline (+9) */
        CHECK_EQ(f->pts[f->glyph['!'].first * 2], 5 * BGI_STROKE_ONE);
        CHECK_EQ(f->pts[f->glyph['!'].first * 2 + 1], 21 * BGI_STROKE_ONE);
        CHECK_EQ(f->pts[(f->glyph['!'].first + 2) * 2], BGI_STROKE_PEN_UP);
        CHECK_EQ(f->glyph['"'].advance, 0); /* not in the file */
    }
    bgi_stroke_font_free(f);
    /* the same with CRLF line ends, blank lines and trailing blanks */
    CHECK_EQ(load_str("  699  1JZ  \r\n\r\n 2714  9MWRFRT RRYQZR[SZRY\r\n\n  \n"), grOk);
    /* the original 72-column wrapping */
    char wrapped[512], flat[512];
    int npairs = 40;
    char pairs[200] = "";
    strcat(pairs, "MW");
    for (int i = 1; i < npairs; i++)
        strcat(pairs, i % 2 ? "RF" : "RT");
    snprintf(flat, sizeof flat, "  699%3d%s\n", npairs, pairs);
    snprintf(wrapped, sizeof wrapped, "  699%3d%.64s\n%s\n", npairs, pairs, pairs + 64);
    bgi_stroke_font *a = NULL, *b = NULL;
    CHECK_EQ(load(flat, strlen(flat), &a), grOk);
    CHECK_EQ(load(wrapped, strlen(wrapped), &b), grOk);
    if (a && b) {
        CHECK_EQ(a->glyph[' '].n, b->glyph[' '].n);
        CHECK(memcmp(a->pts, b->pts, a->npts * 2 * sizeof(int32_t)) == 0);
    }
    bgi_stroke_font_free(a);
    bgi_stroke_font_free(b);
    /* a short line is not a wrap */
    snprintf(wrapped, sizeof wrapped, "  699%3d%.40s\n%s\n", npairs, pairs, pairs + 40);
    CHECK_EQ(load_str(wrapped), grInvalidFont);
}

static void test_malformed(void)
{
    CHECK_EQ(load_str(""), grInvalidFont);
    CHECK_EQ(load_str("\n\n   \n"), grInvalidFont);          /* no glyphs */
    CHECK_EQ(load_str("  699  1J"), grInvalidFont);          /* truncated bearings */
    CHECK_EQ(load_str("  699  0\n"), grInvalidFont);         /* count 0 */
    CHECK_EQ(load_str("  699  2JZ\n"), grInvalidFont);       /* count larger than the line */
    CHECK_EQ(load_str("  699999JZ\n"), grInvalidFont);
    CHECK_EQ(load_str("  699 x1JZ\n"), grInvalidFont);       /* not a number */
    CHECK_EQ(load_str("  6a9  1JZ\n"), grInvalidFont);
    CHECK_EQ(load_str("  699 1 JZ\n"), grInvalidFont);       /* blank after digits */
    CHECK_EQ(load_str("  699  1ZJ\n"), grInvalidFont);       /* left bearing right of the right one */
    CHECK_EQ(load_str("  699  1JZRR\n"), grInvalidFont);     /* more than counted */
    CHECK_EQ(load_str("  699  2JZ\x7f" "A\n"), grInvalidFont); /* absurd coordinates */
    CHECK_EQ(load_str("  699  2JZ\x01" "A\n"), grInvalidFont);
    CHECK_EQ(load_str("  699  2JZ\xff\xfe\n"), grInvalidFont);
    CHECK_EQ(load_str("  699  2JZ A\n"), grInvalidFont);     /* a blank that is not a pen up */
    CHECK_EQ(load_str("  699  2\x80Z RR\n"), grInvalidFont);
    CHECK_EQ(load("  699  1JZ\n\0\0", 13, &(bgi_stroke_font *){ NULL }), grInvalidFont); /* binary */
    CHECK_EQ(load_str("  699  2JZ R\n"), grOk);               /* a lone pen up is harmless */
    CHECK_EQ(bgi_jhf_load(NULL, 10, 0, 0, &(bgi_stroke_font *){ NULL }), grInvalidFont);
    /* huge: refused before parsing */
    size_t big = BGI_JHF_MAX_BYTES + 1;
    char *b = malloc(big);
    for (size_t i = 0; i < big; i++)
        b[i] = (i % 11 == 10) ? '\n' : "  699  1JZ"[i % 11];
    bgi_stroke_font *f = NULL;
    CHECK_EQ(load(b, big, &f), grInvalidFont);
    CHECK(f == NULL);
    CHECK_EQ(load(b, BGI_JHF_MAX_BYTES - (BGI_JHF_MAX_BYTES % 11), &f), grOk); /* many glyphs: extra ignored */
    bgi_stroke_font_free(f);
    free(b);
}

/* Every truncation of a real font, and random corruption of it. */
static void test_fuzz(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", BAREBGI_HERSHEY_DIR, "scripts.jhf");
    size_t len;
    char *orig = slurp(path, &len);
    CHECK(orig != NULL);
    if (!orig)
        return;
    int ok = 0, bad = 0;
    for (size_t cut = 0; cut <= len; cut++) {
        char *t = malloc(cut ? cut : 1); /* exact size: ASan catches any overread */
        memcpy(t, orig, cut);
        bgi_stroke_font *f = NULL;
        int r = load(t, cut, &f);
        CHECK(r == grOk || r == grInvalidFont);
        if (f) {
            exercise(f);
            ok++;
        } else {
            bad++;
        }
        bgi_stroke_font_free(f);
        free(t);
    }
    CHECK(ok > 50 && bad > 1000); /* cuts at line ends parse, cuts inside lines do not */
    uint32_t seed = 12345;
    for (int iter = 0; iter < 3000; iter++) {
        char *t = malloc(len);
        memcpy(t, orig, len);
        int nmut = 1 + iter % 8;
        for (int m = 0; m < nmut; m++) {
            seed = seed * 1103515245u + 12345u;
            size_t at = (seed >> 8) % len;
            seed = seed * 1103515245u + 12345u;
            unsigned v = (seed >> 16) & 0xFF;
            switch (iter % 4) {
            case 0: t[at] = (char)v; break;                               /* any byte */
            case 1: t[at] = (char)(' ' + v % 95); break;                  /* printable */
            case 2: t[at] = "\n R0123456789"[v % 13]; break;              /* structure */
            default: t[at] = (char)(v % 2 ? '~' : '!'); break;            /* extreme coordinates */
            }
        }
        size_t n = len;
        if (iter % 5 == 0) {
            seed = seed * 1103515245u + 12345u;
            n = (seed >> 8) % (len + 1);
        }
        bgi_stroke_font *f = NULL;
        int r = load(t, n, &f);
        CHECK(r == grOk || r == grInvalidFont);
        if (f)
            exercise(f);
        bgi_stroke_font_free(f);
        free(t);
    }
    free(orig);
}

int main(void)
{
    test_installed();
    test_small_fonts();
    test_malformed();
    test_fuzz();
    return tctx_done("jhf");
}
