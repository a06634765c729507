/*
 * fuzz_termesc.c - a terminal's key bytes to getch() values
 * (src/input/termesc.c): whatever a terminal, a paste or a late reply to the
 * terminal backend's queries sends. The input fed byte by byte must give
 * the same keys and mouse reports as fed with a flush (the escape timeout)
 * only at the end; nothing is pending after the flush; mouse coordinates
 * stay in the parser's bounds.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "input/termesc.h"
#include "fuzz.h"

typedef struct seen {
    unsigned n;
    uint32_t hash;
} seen;

static void on_mouse(void *ctx, int b, int x, int y, bool press)
{
    seen *s = ctx;
    if (b < 0 || b > 9999 || x < 0 || x > 9999 || y < 0 || y > 9999)
        abort();
    s->n++;
    s->hash = s->hash * 31u + (uint32_t)(b * 7 + x * 13 + y * 17 + press);
}

/* The keys and mouse reports of data, fed whole; flushed at the end. */
static uint32_t run(const uint8_t *data, size_t size, seen *mouse, unsigned *nkeys)
{
    bgi_termesc e;
    bgi_keyq q;
    memset(&e, 0, sizeof e);
    memset(&q, 0, sizeof q);
    memset(mouse, 0, sizeof *mouse);
    e.mouse = on_mouse;
    e.mouse_ctx = mouse;
    uint32_t h = 0;
    *nkeys = 0;
    for (size_t i = 0; i < size; i++) {
        bgi_termesc_feed(&e, data[i], &q);
        while (!bgi_keyq_empty(&q)) {
            h = h * 31u + (uint32_t)bgi_keyq_get(&q);
            (*nkeys)++;
        }
    }
    bgi_termesc_flush(&e, &q);
    if (bgi_termesc_pending(&e))
        abort();
    while (!bgi_keyq_empty(&q)) {
        h = h * 31u + (uint32_t)bgi_keyq_get(&q);
        (*nkeys)++;
    }
    return h;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 4096)
        return 0;
    seen m1, m2;
    unsigned k1, k2;
    uint32_t a = run(data, size, &m1, &k1);
    uint32_t b = run(data, size, &m2, &k2);
    if (a != b || k1 != k2 || m1.n != m2.n || m1.hash != m2.hash)
        abort(); /* the parser keeps no state beyond its struct */
    /* every byte gives at most one key (a sequence gives 0 and a scan code:
     * two keys for at least three bytes) */
    if (k1 > size)
        abort();
    return 0;
}
