/*
 * fuzz_jhf.c - the Hershey .jhf parser, then the font's metrics and strokes.
 *
 * The last input byte picks the metrics (Hershey units, or a Borland
 * font's cap/dec as fonts.c asks for) and the scales; the rest is the file
 * (so an installed font, whose last byte is its final newline, is a seed
 * as it is).
 * A font that parses is measured and drawn at several sizes and in both
 * directions into a small canvas, clipped, so the stroking code sees every
 * glyph a corrupted file can make.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "graphics.h"
#include "text/text.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1 || size > BGI_JHF_MAX_BYTES + 1)
        return 0;
    unsigned sel = data[size - 1];
    const char *buf = (const char *)data;
    size_t len = size - 1;

    bgi_stroke_font *f = NULL;
    int cap = (sel & 1) ? 40 : 0, dec = (sel & 1) ? -7 : 0;
    int r = bgi_jhf_load(buf, len, cap, dec, &f);
    if ((r == grOk) != (f != NULL))
        abort(); /* a font exactly when the result says so */
    if (!f)
        return 0;

    bgi_canvas c;
    if (bgi_canvas_init(&c, 64, 48) != 0) {
        bgi_stroke_font_free(f);
        return 0;
    }
    unsigned char text[256];
    for (int i = 0; i < 256; i++)
        text[i] = (unsigned char)i; /* every character, the undefined ones too */
    bgi_stroke_scale scales[] = {
        bgi_stroke_scale_size(0), /* charsize 0: Borland's "user" size */
        bgi_stroke_scale_size(1 + (int)((sel >> 1) % 10)),
        bgi_stroke_scale_user(1 + (int)(sel >> 4), 1, 1, 1 + (int)((sel >> 2) & 3)),
        bgi_stroke_scale_user(32767, 1, 32767, 1),
    };
    bgi_pen pen = {.color = 15, .style = (uint16_t)(sel & 0x80 ? 0x5555 : 0xFFFF),
                   .thickness = (sel & 0x40) ? 3 : 1, .op = 0};
    bgi_rect clip = {0, 0, c.w - 1, c.h - 1};
    for (size_t s = 0; s < sizeof scales / sizeof scales[0]; s++) {
        int64_t w = bgi_stroke_text_width(f, text, sizeof text, scales[s]);
        int64_t h = bgi_stroke_text_height(f, scales[s]);
        if (w < 0 || h < 0)
            abort(); /* a size is never negative */
        for (int dir = 0; dir < 2; dir++) {
            bgi_stroke_draw(&c, clip, f, -3, -5, text + 32, 96, scales[s], dir, &pen);
            bgi_stroke_draw(&c, clip, f, -w / 2, h / 3, text, sizeof text, scales[s], dir, &pen);
        }
    }
    bgi_canvas_free(&c);
    bgi_stroke_font_free(f);
    return 0;
}
