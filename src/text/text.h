/*
 * text.h - the text room's interface.
 *
 * The BGI layer calls only bgi_fonts_new/bgi_fonts_free (one font table per
 * context, ctx->fonts) and the BGI text calls of src/bgi/text_calls.c. The
 * rest is shared between text_calls.c and the renderers of src/text/.
 */
#ifndef BAREBGI_TEXT_H
#define BAREBGI_TEXT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "../canvas/canvas.h"
#include "../raster/raster.h"

struct bgi_fonts;

/* A context's font table: the ten Borland stroked fonts (loaded lazily from
 * the Hershey directory on first use) and up to BGI_MAX_USER_FONTS fonts of
 * installuserfont. NULL when out of memory. */
struct bgi_fonts *bgi_fonts_new(void);
void bgi_fonts_free(struct bgi_fonts *fonts);

#define BGI_FIRST_USER_FONT 11
#define BGI_MAX_USER_FONTS 20

/* ---- DEFAULT_FONT: the 8x8 bitmap font (bitmap.c) ---- */

/* Draws n characters of s in the 8x8 font magnified by size (1..10), in
 * direction dir (0 horizontal, 1 vertical: rotated 90 degrees
 * counter-clockwise, reading bottom to top), into the box whose top-left
 * corner is (x, y) in canvas coordinates: 8*size*n wide and 8*size high, or
 * for vertical text 8*size wide and 8*size*n high.
 * whole_chars: a character whose cell is not entirely inside clip is not
 * drawn at all (Borland's rule for the default font in a clipping
 * viewport); otherwise characters are clipped per pixel.
 * Set pixels get color (COPY); the others are left alone. Adds the damage
 * once. Returns true if anything was drawn. */
bool bgi_text_bitmap_draw(bgi_canvas *c, bgi_rect clip, bool whole_chars, int64_t x, int64_t y,
                          const unsigned char *s, size_t n, int size, int dir, bgi_cell color);

/* ---- stroked fonts (stroke.c, jhf.c, fonts.c) ---- */

/* A stroked font in Borland's CHR units: y up from the baseline, capitals
 * reach about 7/8 of `cap`, descenders go down to `dec` (negative), as the
 * org_to_cap / org_to_dec of Borland's .CHR headers. Points are stored in
 * 1/256 units (BGI_STROKE_ONE). */
#define BGI_STROKE_ONE 256
#define BGI_STROKE_PEN_UP INT32_MIN
typedef struct bgi_stroke_glyph {
    int32_t advance;     /* 1/256 units */
    int32_t xmin, xmax;  /* extent of the points, 1/256 units (xmin > xmax: no strokes) */
    uint32_t first, n;   /* points pts[first .. first+n), x,y pairs; x == PEN_UP lifts the pen */
} bgi_stroke_glyph;
typedef struct bgi_stroke_font {
    int cap, dec;
    bgi_stroke_glyph glyph[256];
    int32_t *pts;
    size_t npts;
} bgi_stroke_font;

/* Parses a Hershey .jhf font (James Hurt's format: per glyph a 5-column
 * number, 3-column vertex count, then coordinate pairs as characters offset
 * from 'R', " R" lifting the pen; the first pair is the left and right
 * bearing). Glyph i is character 32 + i.
 * chr_cap > 0: scale so that the capitals ('H') are 7/8 of chr_cap tall and
 * report cap = chr_cap, dec = chr_dec (a Borland font's metrics);
 * chr_cap == 0: keep Hershey units and derive cap and dec from 'H' and the
 * descenders. Returns grOk, grInvalidFont (malformed, truncated, absurd
 * coordinates, too large) or grNoFontMem. */
#define BGI_JHF_MAX_BYTES (1u << 20)
int bgi_jhf_load(const char *buf, size_t len, int chr_cap, int chr_dec, bgi_stroke_font **out);
void bgi_stroke_font_free(bgi_stroke_font *f);
/* An empty font with room for npts points (f->pts) and these metrics;
 * NULL when out of memory. */
bgi_stroke_font *bgi_stroke_font_new(size_t npts, int cap, int dec);

/* Parses a Borland .CHR stroked font (chr.c describes the format) into the
 * same form, in the file's own units (org_to_cap, org_to_dec and the width
 * table as they are: one unit per pixel at charsize 4). name (5 bytes, may
 * be NULL) gets the 4-letter font name of the file. Returns grOk,
 * grInvalidFont (not a .CHR, truncated, an offset or count outside the
 * file, a glyph without its end) or grNoFontMem. */
#define BGI_CHR_MAX_BYTES (1u << 17)
int bgi_chr_load(const void *buf, size_t len, bgi_stroke_font **out, char name[5]);
/* The length of the .CHR that buf starts with, as its headers give it
 * (header_size + font_size), reading no byte that the bytes before it do not
 * promise and none at or past avail (SIZE_MAX: a font in memory of unknown
 * size, registerbgifont's); 0 if it is no .CHR, its prefix text is longer
 * than BGI_CHR_PREFIX_MAX, or it would be longer than avail or
 * BGI_CHR_MAX_BYTES. bgi_chr_load then checks the rest. */
#define BGI_CHR_PREFIX_MAX 512
size_t bgi_chr_size(const void *buf, size_t avail);
/* Does buf start with the .CHR signature "PK\b\b"? */
bool bgi_chr_is_chr(const void *buf, size_t len);

/* Scale: x by mx/dx, y by my/dy. */
typedef struct bgi_stroke_scale {
    int mx, dx, my, dy;
} bgi_stroke_scale;
/* charsize 1..10 (Borland's table; 4 is the font's own size). */
bgi_stroke_scale bgi_stroke_scale_size(int charsize);
/* setusercharsize ratios (kept within 1..32767 as Borland's 16-bit ints). */
bgi_stroke_scale bgi_stroke_scale_user(int multx, int divx, int multy, int divy);

/* textwidth / textheight in pixels. */
int64_t bgi_stroke_text_width(const bgi_stroke_font *f, const unsigned char *s, size_t n, bgi_stroke_scale sc);
int64_t bgi_stroke_text_height(const bgi_stroke_font *f, bgi_stroke_scale sc);

/* Draws the text into the box whose top-left corner is (x, y) in canvas
 * coordinates (textwidth x textheight, or rotated 90 degrees
 * counter-clockwise for dir 1: textheight wide, textwidth tall; the top of
 * the box is `cap` above the baseline) with bgi_raster_line and pen,
 * clipped per pixel. Returns true if the text's box touches clip. */
bool bgi_stroke_draw(bgi_canvas *c, bgi_rect clip, const bgi_stroke_font *f, int64_t x, int64_t y,
                     const unsigned char *s, size_t n, bgi_stroke_scale sc, int dir, const bgi_pen *pen);

/* ---- the font table (fonts.c) ---- */
/* Is `font` a font number settextstyle accepts (1..10 or installed)? */
bool bgi_fonts_valid(const struct bgi_fonts *fonts, int font);
/* The stroked font `font` (1..10 or installed), loading it on first use.
 * Returns grOk, or grFontNotFound / grInvalidFont / grNoFontMem /
 * grInvalidFontNum (and *out NULL). */
int bgi_fonts_get(struct bgi_fonts *fonts, int font, const bgi_stroke_font **out);
/* installuserfont: registers a .CHR or .jhf path (loaded on first use, the
 * kind told by its first bytes); returns the new font number, the existing
 * one for a path already installed, or grError when the table is full / the
 * path is NULL or empty. */
int bgi_fonts_install(struct bgi_fonts *fonts, const char *path);
/* registerbgifont of a .CHR in memory (len bytes): parsed now, kept for
 * the font its name says (TRIP TRIPLEX_FONT ... BOLD BOLD_FONT) across
 * initgraphs, and used before any file. Returns the font number,
 * grInvalidFont (malformed), grInvalidFontNum (a name that is none of the
 * ten) or grNoFontMem. */
int bgi_fonts_register(struct bgi_fonts *fonts, const void *chr, size_t len);
/* The directory initgraph was given, searched first for Borland's .CHR
 * files (and for installuserfont's bare names). Taken only when it is a
 * directory on this machine ("" is the current directory, as in Turbo C);
 * a DOS path such as "C:\\TC\\BGI" is not, and is reported. NULL
 * forgets it. Drops the fonts already loaded (each initgraph looks again). */
void bgi_fonts_set_driver_dir(struct bgi_fonts *fonts, const char *path);
/* Which Hershey file stands in for Borland font 1..10 (NULL otherwise). */
const char *bgi_fonts_hershey_file(int font);
/* Borland's file name of font 1..10 ("TRIP.CHR", ...; NULL otherwise). */
const char *bgi_fonts_chr_file(int font);

#endif
