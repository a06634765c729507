/*
 * fuzz_termreply.c - the terminal's answers to the term backend's queries
 * (src/display/term-reply.c): whatever a terminal (or a key typed at the
 * wrong moment) sends. The input fed whole, byte by byte and in chunks cut
 * where its first byte says must give the same reply, and every size taken
 * must be a sane one.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "display/term.h"
#include "fuzz.h"

static bgi_term_reply feed(const uint8_t *data, size_t size, size_t chunk)
{
    bgi_term_parser p;
    bgi_term_parser_init(&p);
    for (size_t i = 0; i < size; i += chunk)
        bgi_term_parser_feed(&p, data + i, size - i < chunk ? size - i : chunk);
    return p.r;
}

static void sane(int v)
{
    if (v < 0 || v > 65535)
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 64 * 1024)
        return 0;
    bgi_term_reply whole = feed(data, size, size ? size : 1);
    bgi_term_reply bytes = feed(data, size, 1);
    bgi_term_reply cut = feed(data, size, size ? 1 + data[0] % 7 : 1);
    if (memcmp(&whole, &bytes, sizeof whole) != 0 || memcmp(&whole, &cut, sizeof whole) != 0)
        abort(); /* how the bytes arrive must not matter */
    sane(whole.win_w);
    sane(whole.win_h);
    sane(whole.cell_w);
    sane(whole.cell_h);
    sane(whole.rows);
    sane(whole.cols);
    if (whole.sixel && !whole.da1)
        abort();
    if (whole.pixel_mouse < -1 || whole.pixel_mouse > 1)
        abort();
    return 0;
}
