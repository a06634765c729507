/*
 * chrgen.h - builds Borland .CHR stroked font files from a stroked font
 * (Hershey glyphs read by bgi_jhf_load), for the tests, the fuzz corpus
 * and fixtures: Borland's own files cannot be copied into the repository.
 */
#ifndef TEXT_TESTS_CHRGEN_H
#define TEXT_TESTS_CHRGEN_H

#include <stddef.h>

#include "text/text.h"

/* The .CHR bytes of characters first..last of f under the 4-letter name, in
 * CHR units (f's 1/256 units rounded): a malloc'ed buffer and its length in
 * *len, or NULL with a reason in err (a coordinate outside -64..63, a width
 * over 255, more than 64 KiB of strokes). A lone point becomes a move and a
 * draw to the same place. */
unsigned char *chrgen_build(const bgi_stroke_font *f, const char *name, int first, int last, size_t *len,
                            const char **err);

/* Offsets of the fields tests corrupt, for a file chrgen_build made. */
#define CHRGEN_HEADER 0x80 /* where chrgen_build puts the font header ('+') */

#endif
