/*
 * test_font8x8.c - the generated DEFAULT_FONT table against the console
 * fonts it was built from (paths on the command line: --rom CP865FONT if
 * the build used one, then the Unicode fonts, primary first).
 */
#include <string.h>

#include "tctx.h"
#include "text/cp437.h"
#include "text/font8x8.h"
#include "text/psf.h"

static int rom_byte(int c) { return c != 0 && c != 0x9B && c != 0x9D && c != 0xAF; }

int main(int argc, char **argv)
{
    bgi_psf psf[8], rom;
    uint8_t *bufs[8], *rombuf = NULL;
    int n = 0, first = 1;
    if (argc > 2 && strcmp(argv[1], "--rom") == 0) {
        const char *err;
        size_t len;
        rombuf = bgi_psf_read_gz(argv[2], 16u << 20, &len, &err);
        CHECK(rombuf != NULL);
        if (rombuf)
            CHECK_EQ(bgi_psf_parse(&rom, rombuf, len, &err), 0);
        first = 3;
    }
    for (int i = first; i < argc && n < 8; i++) {
        const char *err;
        size_t len;
        bufs[n] = bgi_psf_read_gz(argv[i], 16u << 20, &len, &err);
        CHECK(bufs[n] != NULL);
        if (!bufs[n])
            continue;
        CHECK_EQ(bgi_psf_parse(&psf[n], bufs[n], len, &err), 0);
        n++;
    }
    CHECK(n >= 1);

    /* Known glyphs, exactly as the VGA fonts draw them. */
    static const uint8_t full[8] = { 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF };
    CHECK(memcmp(bgi_font8x8[0xDB], full, 8) == 0);            /* full block */
    static const uint8_t lower_half[8] = { 0, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF };
    CHECK(memcmp(bgi_font8x8[0xDC], lower_half, 8) == 0);      /* lower half block */
    static const uint8_t nul[8] = { 0 };
    CHECK(memcmp(bgi_font8x8[0x00], nul, 8) == 0);              /* NUL is blank */
    CHECK(memcmp(bgi_font8x8[0x20], nul, 8) == 0);              /* space */
    static const uint8_t A[8] = { 0x38, 0x6C, 0xC6, 0xFE, 0xC6, 0xC6, 0xC6, 0x00 };
    CHECK(memcmp(bgi_font8x8['A'], A, 8) == 0);
    /* 0xC9 is the double-line corner: two strokes going right and down */
    static const uint8_t dbl_corner[8] = { 0x00, 0x00, 0x3F, 0x30, 0x37, 0x36, 0x36, 0x36 };
    CHECK(memcmp(bgi_font8x8[0xC9], dbl_corner, 8) == 0);
    CHECK(memcmp(bgi_font8x8[0xC9], bgi_font8x8[0xDA], 8) != 0); /* not the single-line corner */
    CHECK(memcmp(bgi_font8x8[0xCD], bgi_font8x8[0xC4], 8) != 0); /* ═ differs from ─ */
    CHECK(memcmp(bgi_font8x8[0x10], bgi_font8x8[0x1A], 8) != 0); /* ► differs from → */

    /* The ROM font by position: every byte where code page 865 is 437. */
    int nrom = 0;
    if (rombuf) {
        for (int c = 1; c < 256; c++) {
            if (!rom_byte(c)) {
                CHECK(bgi_font8x8_source[c] != BGI_FONT8X8_ROM);
                continue;
            }
            CHECK_EQ(bgi_font8x8_source[c], BGI_FONT8X8_ROM);
            for (int r = 0; r < 8; r++)
                if (bgi_psf_row8(&rom, (unsigned)c, (unsigned)r) != bgi_font8x8[c][r]) {
                    fprintf(stderr, "glyph 0x%02X row %d differs from the ROM font %s\n", c, r, argv[2]);
                    tctx_failures++;
                    break;
                }
            nrom++;
        }
        CHECK_EQ(nrom, 252);
        /* The characters the console-setup VGA8 fonts draw wrong, as the VGA
         * ROM draws them: Gamma (a bar with a stem on the left, not a box
         * piece), pi, Omega, infinity (no hollow box). */
        static const uint8_t Gamma[8] = { 0xFE, 0xC6, 0xC0, 0xC0, 0xC0, 0xC0, 0xC0, 0x00 };
        CHECK(memcmp(bgi_font8x8[0xE2], Gamma, 8) == 0);
        static const uint8_t pi[8] = { 0x00, 0x00, 0xFE, 0x6C, 0x6C, 0x6C, 0x6C, 0x00 };
        CHECK(memcmp(bgi_font8x8[0xE3], pi, 8) == 0);
        static const uint8_t Omega[8] = { 0x38, 0x6C, 0xC6, 0xC6, 0x6C, 0x6C, 0xEE, 0x00 };
        CHECK(memcmp(bgi_font8x8[0xEA], Omega, 8) == 0);
        static const uint8_t infinity[8] = { 0x00, 0x00, 0x7E, 0xDB, 0xDB, 0x7E, 0x00, 0x00 };
        CHECK(memcmp(bgi_font8x8[0xEC], infinity, 8) == 0);
        /* no two CP437 characters from 0x80 up share a glyph, except the
         * few the code page itself draws alike (none in the ROM font) */
        for (int a = 0x80; a < 256; a++)
            for (int b = a + 1; b < 256; b++)
                if (memcmp(bgi_font8x8[a], bgi_font8x8[b], 8) == 0) {
                    fprintf(stderr, "0x%02X and 0x%02X have the same glyph\n", a, b);
                    tctx_failures++;
                }
    }

    /* Every other glyph a Unicode font's own: equal to that character's own
     * glyph in one of the console fonts, the primary winning where it has one. */
    int exact = 0, alt = 0, fall = 0;
    for (int c = 1; c < 256; c++) {
        int src = bgi_font8x8_source[c];
        CHECK(src >= 0 && src <= 3);
        if (src == BGI_FONT8X8_ROM)
            continue;
        if (src == BGI_FONT8X8_FALLBACK) {
            fall++;
            for (int i = 0; i < n; i++)
                CHECK(bgi_psf_lookup(&psf[i], bgi_cp437_unicode[c]) < 0);
            continue;
        }
        if (src == BGI_FONT8X8_ALTERNATE) {
            alt++;
            continue;
        }
        exact++;
        int found = 0;
        for (int i = 0; i < n && !found; i++) {
            int gi = bgi_psf_lookup_own(&psf[i], bgi_cp437_unicode[c]);
            if (gi < 0)
                continue;
            found = 1;
            for (int r = 0; r < 8; r++)
                if (bgi_psf_row8(&psf[i], (unsigned)gi, (unsigned)r) != bgi_font8x8[c][r]) {
                    fprintf(stderr, "glyph 0x%02X row %d differs from %s\n", c, r, argv[first + i]);
                    tctx_failures++;
                    break;
                }
        }
        CHECK(found);
    }
    printf("CP437: %d from the ROM font, %d own glyphs, %d second choices, %d fallbacks\n", nrom, exact, alt,
           fall);
    if (rombuf) {
        CHECK_EQ(exact, 3); /* cent, yen, guillemet: from Uni2-VGA8 */
        CHECK_EQ(fall, 0);
    } else {
        CHECK(exact >= 240); /* Uni2-VGA8 + FullGreek-VGA8 give 246 */
        CHECK(fall <= 8);
    }
    free(rombuf);
    for (int i = 0; i < n; i++)
        free(bufs[i]);
    return tctx_done("font8x8");
}
