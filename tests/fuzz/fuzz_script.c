/*
 * fuzz_script.c - BGI_INPUT scripts: the parser, the key queue and the
 * scripted source.
 *
 * The input (up to its first NUL) is the script. The parser's count, the
 * bytes it emits, what bgi_input_parse_script queues and what the scripted
 * source feeds through a queue read a few bytes at a time must all agree,
 * and an extended key's 0 is never separated from its scan code.
 */
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "input/input_int.h"

typedef struct sink {
    unsigned char *b;
    size_t n, cap;
} sink;

static void emit(void *ctx, unsigned char c)
{
    sink *s = ctx;
    if (s->n >= s->cap)
        abort(); /* more bytes than the counting pass said */
    s->b[s->n++] = c;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 64 * 1024)
        return 0;
    char *script = malloc(size + 1);
    if (!script)
        return 0;
    memcpy(script, data, size);
    script[size] = 0;

    char why[256] = "";
    int n = bgi_script_parse(script, NULL, NULL, why, sizeof why);
    static bgi_keyq q;
    memset(&q, 0, sizeof q);
    int r = bgi_input_parse_script(script, &q);
    if (n < 0) {
        if (r != n || !bgi_keyq_empty(&q) || strncmp(why, "BGI_INPUT, character ", 21) != 0)
            abort(); /* an error queues nothing and says where it is */
        free(script);
        return 0;
    }
    sink s = {malloc((size_t)n + 1), 0, (size_t)n};
    if (!s.b) {
        free(script);
        return 0;
    }
    if (bgi_script_parse(script, emit, &s, NULL, 0) != n || s.n != (size_t)n)
        abort();
    if ((unsigned)n > BGI_KEYQ_SIZE - 1) {
        if (r != -ENOSPC)
            abort();
    } else {
        if (r != 0)
            abort();
        for (int i = 0; i < n; i++)
            if (bgi_keyq_get(&q) != s.b[i])
                abort();
        if (!bgi_keyq_empty(&q))
            abort();
    }

    /* The scripted source, as a program reads it: a few keys, then room again. */
    {
        bgi_input_source src = {.ops = &bgi_source_script};
        if (bgi_script_source_open(&src, script, why, sizeof why) == 0) {
            memset(&q, 0, sizeof q);
            size_t got = 0;
            for (;;) {
                int added = src.ops->read(&src, &q);
                /* take at most 3 bytes, leaving the rest queued */
                for (int k = 0; k < 3 && !bgi_keyq_empty(&q); k++) {
                    int b = bgi_keyq_get(&q);
                    if (got >= s.n || b != s.b[got])
                        abort();
                    got++;
                }
                if (added < 0)
                    break;
            }
            while (!bgi_keyq_empty(&q)) {
                int b = bgi_keyq_get(&q);
                if (got >= s.n || b != s.b[got])
                    abort();
                got++;
            }
            if (got != s.n)
                abort(); /* every byte arrives, once */
            src.ops->close(&src);
        } else {
            abort(); /* a script the parser takes must open */
        }
    }
    free(s.b);
    free(script);
    return 0;
}
