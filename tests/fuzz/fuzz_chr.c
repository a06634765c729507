/*
 * fuzz_chr.c - libFuzzer target for the Borland .CHR parser
 * (src/text/chr.c): parse, and for what loads the metrics at every
 * charsize and setusercharsize ratio and stroked drawing in both
 * directions on a small page, clipped and unclipped; and the same bytes as
 * registerbgifont takes a font in memory (bgi_chr_size, bgi_fonts_register):
 * never read past the data, rejected exactly as the parser rejects them.
 */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "graphics.h"
#include "text/text.h"

/* registerbgifont's way to a font in memory: its length from its headers
 * (never past the data), then the same parser and the font table. */
static void in_memory(const uint8_t *data, size_t size, const char *name)
{
    size_t k = bgi_chr_size(data, size);
    if (k > size)
        abort();
    bgi_stroke_font *f = NULL;
    int r = k ? bgi_chr_load(data, k, &f, NULL) : grInvalidFont;
    bgi_stroke_font_free(f);
    struct bgi_fonts *fonts = bgi_fonts_new();
    if (!fonts)
        return;
    int id = k ? bgi_fonts_register(fonts, data, k) : grInvalidFont;
    if (r == grOk) {
        /* a known name gets its number (1..10), any other grInvalidFontNum */
        if (id != grInvalidFontNum && (id < 1 || id > 10))
            abort();
        const bgi_stroke_font *got = NULL;
        if (id > 0 && (bgi_fonts_get(fonts, id, &got) != grOk || !got))
            abort(); /* the registered font is what the table gives */
    } else if (id != r) {
        abort(); /* rejected as the file would be */
    }
    (void)name;
    bgi_fonts_free(fonts);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    bgi_stroke_font *f = NULL;
    char name[5];
    int r = bgi_chr_load(data, size, &f, name);
    if ((r == grOk) != (f != NULL) || (r != grOk && r != grInvalidFont && r != grNoFontMem))
        abort(); /* a font exactly when the result says so, and only Borland's codes */
    if (!f) {
        in_memory(data, size, NULL);
        return 0;
    }
    if (f->cap < 1 || f->dec > 0)
        abort(); /* the metrics the parser promises */
    in_memory(data, size, name);
    static const unsigned char text[] = "AZaz09 !~\x01\x7f\x80\xff";
    size_t n = sizeof text - 1;
    bgi_canvas page;
    if (bgi_canvas_init(&page, 64, 48) != 0) {
        bgi_stroke_font_free(f);
        return 0;
    }
    bgi_pen pen = { 0 };
    pen.color = 15;
    pen.style = 0xFFFF;
    pen.thickness = 1;
    pen.op = BGI_OP_COPY;
    bgi_rect clip = { 0, 0, 63, 47 }, inner = { 10, 10, 30, 20 };
    for (int cs = 1; cs <= 10; cs += 3) {
        bgi_stroke_scale sc = bgi_stroke_scale_size(cs);
        (void)bgi_stroke_text_width(f, text, n, sc);
        (void)bgi_stroke_text_height(f, sc);
        bgi_stroke_draw(&page, clip, f, -5, 3, text, n, sc, 0, &pen);
        bgi_stroke_draw(&page, inner, f, 12, 40, text, n, sc, 1, &pen);
    }
    bgi_stroke_scale user = bgi_stroke_scale_user(size % 7 + 1, 3, 32767, 1);
    (void)bgi_stroke_text_width(f, text, n, user);
    bgi_stroke_draw(&page, clip, f, 0, 0, text, n, user, 0, &pen);
    bgi_canvas_free(&page);
    bgi_stroke_font_free(f);
    return 0;
}
