/*
 * fontgen.c - build-time generator of the CP437 DEFAULT_FONT table.
 *
 *   fontgen [--rom CP865.psf[.gz]] OUT.c FONT.psf[.gz] [SUPPLEMENT.psf[.gz]...]
 *
 * With --rom, a font in IBM code page 865 order (console-data's
 * cp865-8x8: the VGA ROM design, as DOS and Borland's DEFAULT_FONT drew
 * it) gives every byte where CP865 is CP437, by position; that is all but
 * 0x9B, 0x9D and 0xAF (CP865 has o-slash, O-slash and the currency sign
 * there), which come from the Unicode fonts. The console-setup VGA8 fonts
 * alone draw about a dozen CP437 characters wrong: their Greek and maths
 * glyphs (alpha, Gamma, pi, Sigma, Theta, Omega, ...) are box-drawing
 * pieces, and they have no infinity, intersection or identical-to.
 *
 * Reads 8x8 Linux console fonts (PSF1/PSF2 with a Unicode table, such as
 * Debian's console-setup Uni2-VGA8) and writes, for each of the 256 CP437
 * bytes, the glyph its Unicode character has (cp437.h gives the mapping).
 * FONT comes first; supplements of the same design (checked on ASCII) fill
 * its gaps: Uni2-VGA8, for one, draws the double-line box characters with
 * its single-line glyphs, which FullGreek-VGA8 has drawn properly.
 * Characters no font has get a second-choice code point, and failing that a
 * hollow box; both are listed on stderr so the build log says which glyphs
 * are not a font's own drawing.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cp437.h"
#include "psf.h"

enum { EXACT = 0, ALTERNATE = 1, FALLBACK = 2, ROM = 3 };

/* The bytes where IBM code page 865 differs from 437. */
static int cp865_differs(int c) { return c == 0x9B || c == 0x9D || c == 0xAF; }

/* A hollow box: visibly "no glyph here", never mistaken for a letter. */
static const uint8_t fallback_glyph[8] = { 0x00, 0x7E, 0x42, 0x42, 0x42, 0x42, 0x7E, 0x00 };

static uint8_t mirror8(uint8_t b)
{
    uint8_t r = 0;
    for (int i = 0; i < 8; i++)
        if (b & (1u << i))
            r |= (uint8_t)(0x80u >> i);
    return r;
}

#define MAX_FONTS 8

typedef struct font {
    const char *path;
    uint8_t *buf;
    bgi_psf psf;
} font;

/* A glyph in fonts[0..n): with own_only, only a glyph whose first Unicode
 * entry is cp (the font's own drawing of cp, not a glyph it merely lends to
 * cp as an approximation, like Uni2-VGA8 showing double-line box corners
 * with its single-line ones). Returns the font index and sets *g, or -1. */
static int find(const font *fonts, int n, uint32_t cp, int own_only, int *g)
{
    for (int i = 0; i < n; i++) {
        *g = own_only ? bgi_psf_lookup_own(&fonts[i].psf, cp) : bgi_psf_lookup(&fonts[i].psf, cp);
        if (*g >= 0)
            return i;
    }
    return -1;
}

/* Same design as the primary font? (Supplements only fill gaps, so they must
 * draw ASCII letters and digits identically.) other's glyph for c is its own
 * glyph for c, or with by_position glyph number c (a font in code page order). */
static int same_design(const bgi_psf *primary, const bgi_psf *other, int by_position)
{
    for (uint32_t c = '0'; c <= 'z'; c++) {
        int gp = bgi_psf_lookup_own(primary, c), go = by_position ? (int)c : bgi_psf_lookup_own(other, c);
        if (gp < 0 || go < 0)
            continue;
        for (unsigned r = 0; r < 8; r++)
            if (bgi_psf_row8(primary, (unsigned)gp, r) != bgi_psf_row8(other, (unsigned)go, r))
                return 0;
    }
    return 1;
}

/* The ROM font: 8x8, at least 256 glyphs in code page order, and drawing
 * ASCII as the primary Unicode font does (the same VGA design). */
static const char *rom_check(const bgi_psf *rom, const bgi_psf *primary)
{
    if (rom->width != 8 || rom->height != 8 || rom->nglyphs < 256)
        return "not an 8x8 font of 256 glyphs";
    if (!same_design(primary, rom, 1))
        return "draws ASCII differently from the primary font (not in code page order?)";
    return NULL;
}

int main(int argc, char **argv)
{
    const char *rom_path = NULL;
    if (argc > 2 && strcmp(argv[1], "--rom") == 0) {
        rom_path = argv[2];
        argv += 2;
        argc -= 2;
    }
    if (argc < 3) {
        fprintf(stderr, "usage: fontgen [--rom CP865.psf[.gz]] OUT.c FONT.psf[.gz] [SUPPLEMENT.psf[.gz]...]\n");
        return 2;
    }
    font fonts[MAX_FONTS];
    int nfonts = 0;
    for (int a = 2; a < argc && nfonts < MAX_FONTS; a++) {
        const char *err = NULL;
        size_t len = 0;
        font *f = &fonts[nfonts];
        f->path = argv[a];
        f->buf = bgi_psf_read_gz(argv[a], 16u << 20, &len, &err);
        if (f->buf && bgi_psf_parse(&f->psf, f->buf, len, &err) < 0) {
            free(f->buf);
            f->buf = NULL;
        }
        if (f->buf && (f->psf.width != 8 || f->psf.height != 8))
            err = "not an 8x8 font";
        else if (f->buf && !f->psf.unicode)
            err = "has no Unicode table, cannot map CP437";
        else if (f->buf && nfonts > 0 && !same_design(&fonts[0].psf, &f->psf, 0))
            err = "draws ASCII differently from the primary font";
        else if (f->buf)
            err = NULL;
        if (err) {
            free(f->buf);
            if (a == 2) {
                fprintf(stderr, "fontgen: %s: %s (meson option consolefont)\n", argv[a], err);
                return 1;
            }
            fprintf(stderr, "fontgen: supplement %s not used: %s\n", argv[a], err);
            continue;
        }
        nfonts++;
    }

    font rom = { rom_path, NULL, { 0 } };
    if (rom_path) {
        const char *err = NULL;
        size_t len = 0;
        rom.buf = bgi_psf_read_gz(rom_path, 16u << 20, &len, &err);
        if (rom.buf && bgi_psf_parse(&rom.psf, rom.buf, len, &err) == 0)
            err = rom_check(&rom.psf, &fonts[0].psf);
        if (err || !rom.buf) {
            fprintf(stderr, "fontgen: %s: %s (meson option romfont)\n", rom_path, err ? err : "unreadable");
            return 1;
        }
    }

    uint8_t out[256][8];
    int status[256];
    uint32_t used[256];
    int nalt = 0, nfall = 0, nrom = 0;
    const size_t nalts = sizeof bgi_cp437_alternates / sizeof bgi_cp437_alternates[0];
    for (int c = 0; c < 256; c++) {
        uint32_t cp = bgi_cp437_unicode[c];
        status[c] = EXACT;
        used[c] = cp;
        if (c == 0) { /* NUL: an empty cell on the PC */
            memset(out[c], 0, 8);
            continue;
        }
        if (rom.buf && !cp865_differs(c)) {
            for (int r = 0; r < 8; r++)
                out[c][r] = bgi_psf_row8(&rom.psf, (unsigned)c, (unsigned)r);
            status[c] = ROM;
            nrom++;
            continue;
        }
        int g = -1, fi = -1, mirror = 0;
        /* The font's own glyph for cp, then for a second-choice code point,
         * then any glyph the font lends to cp, then to a second choice. */
        for (int own = 1; own >= 0 && fi < 0; own--) {
            fi = find(fonts, nfonts, cp, own, &g);
            for (size_t i = 0; fi < 0 && i < nalts; i++) {
                if (bgi_cp437_alternates[i].byte != c)
                    continue;
                uint32_t alt = bgi_cp437_alternates[i].alt;
                fi = find(fonts, nfonts, alt & ~BGI_CP437_MIRROR, own, &g);
                if (fi >= 0) {
                    mirror = (alt & BGI_CP437_MIRROR) != 0;
                    used[c] = alt & ~BGI_CP437_MIRROR;
                    status[c] = ALTERNATE;
                }
            }
            if (fi >= 0 && !own)
                status[c] = ALTERNATE;
        }
        if (fi < 0) {
            memcpy(out[c], fallback_glyph, 8);
            status[c] = FALLBACK;
            nfall++;
            fprintf(stderr, "fontgen: CP437 0x%02X (U+%04X) is in none of the fonts: drawn as a hollow box\n",
                    c, (unsigned)cp);
            continue;
        }
        if (status[c] == ALTERNATE) {
            nalt++;
            fprintf(stderr, "fontgen: CP437 0x%02X (U+%04X): no glyph of its own, using %s's glyph for U+%04X%s\n",
                    c, (unsigned)cp, fonts[fi].path, (unsigned)used[c], mirror ? " mirrored" : "");
        }
        for (int r = 0; r < 8; r++) {
            uint8_t b = bgi_psf_row8(&fonts[fi].psf, (unsigned)g, (unsigned)r);
            out[c][r] = mirror ? mirror8(b) : b;
        }
    }

    FILE *o = fopen(argv[1], "w");
    if (!o) {
        perror(argv[1]);
        return 1;
    }
    fprintf(o, "/* Generated by fontgen from %s%s%s and %d supplements: do not edit.\n"
               " * %d glyphs from the ROM font by position, %d from second-choice code points,\n"
               " * %d hollow-box fallbacks. */\n"
               "#include <stdint.h>\n\n"
               "/* as declared in src/text/font8x8.h */\n"
               "extern const uint8_t bgi_font8x8[256][8];\n"
               "extern const uint8_t bgi_font8x8_source[256];\n\n"
               "const uint8_t bgi_font8x8[256][8] = {\n", rom_path ? rom_path : "", rom_path ? ", " : "",
               fonts[0].path, nfonts - 1, nrom, nalt, nfall);
    for (int c = 0; c < 256; c++) {
        fprintf(o, "    {");
        for (int r = 0; r < 8; r++)
            fprintf(o, "0x%02X%s", out[c][r], r < 7 ? ", " : "");
        fprintf(o, "}, /* 0x%02X U+%04X%s */\n", c, (unsigned)used[c],
                status[c] == ALTERNATE ? " (alternate)" : status[c] == FALLBACK ? " (missing)"
                : status[c] == ROM ? " (ROM font)" : "");
    }
    fprintf(o, "};\n\nconst uint8_t bgi_font8x8_source[256] = {");
    for (int c = 0; c < 256; c++)
        fprintf(o, "%s%d,", c % 32 ? " " : "\n    ", status[c]);
    fprintf(o, "\n};\n");
    for (int i = 0; i < nfonts; i++)
        free(fonts[i].buf);
    free(rom.buf);
    if (fclose(o) != 0) {
        perror(argv[1]);
        return 1;
    }
    return 0;
}
