/*
 * font8x8.h - DEFAULT_FONT: the 8x8 code page 437 bitmap font.
 *
 * The table is generated at build time by fontgen from Debian console fonts
 * (meson options `romfont` and `consolefont`, see src/text/README.md). Row r of character c is
 * bgi_font8x8[c][r], bit 7 the leftmost pixel.
 */
#ifndef BAREBGI_FONT8X8_H
#define BAREBGI_FONT8X8_H

#include <stdint.h>

extern const uint8_t bgi_font8x8[256][8];

/* Where each glyph came from: 0 a Unicode console font's own glyph for the
 * CP437 character, 1 a second-choice code point (see cp437.h), 2 the
 * fallback box, 3 the VGA ROM font (meson option romfont) at that byte. */
enum { BGI_FONT8X8_EXACT = 0, BGI_FONT8X8_ALTERNATE = 1, BGI_FONT8X8_FALLBACK = 2, BGI_FONT8X8_ROM = 3 };
extern const uint8_t bgi_font8x8_source[256];

#endif
