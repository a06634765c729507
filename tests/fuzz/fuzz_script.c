/*
 * fuzz_script.c - BGI_INPUT scripts: the parser, the key queue and the
 * scripted source.
 *
 * The input (up to its first NUL) is the script. The parser's count, the
 * bytes it emits, what bgi_input_parse_script queues and what the scripted
 * source feeds through a queue read a few bytes at a time must all agree,
 * and an extended key's 0 is never separated from its scan code. Mouse
 * events: the source, read and looked at in a pattern taken from the
 * input, ends within a bounded number of reads (a stuck script would hang
 * the program), and leaves the mouse where the script's last move put it
 * (inside the screen) with the buttons its presses and releases leave.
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
    int nmouse, x, y;
    unsigned buttons;
} sink;

static void emit(void *ctx, unsigned char c)
{
    sink *s = ctx;
    if (s->n >= s->cap)
        abort(); /* more bytes than the counting pass said */
    s->b[s->n++] = c;
}

static void emit_mouse(void *ctx, const bgi_script_mouse *m)
{
    sink *s = ctx;
    s->nmouse++;
    if (m->button < 0 || m->button > 2)
        abort();
    if (m->op == BGI_SCRIPT_MOVE) {
        if (m->x < 0 || m->y < 0 || m->x > 32767 || m->y > 32767)
            abort();
        s->x = m->x > 639 ? 639 : m->x;
        s->y = m->y > 479 ? 479 : m->y;
    } else if (m->op == BGI_SCRIPT_DOWN) {
        s->buttons |= 1u << m->button;
    } else {
        s->buttons &= ~(1u << m->button);
    }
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
    int nm = -1;
    int n = bgi_script_parse(script, NULL, &nm, why, sizeof why);
    static bgi_keyq q;
    memset(&q, 0, sizeof q);
    int r = bgi_input_parse_script(script, &q);
    if (n < 0) {
        if (r != n || !bgi_keyq_empty(&q) || strncmp(why, "BGI_INPUT, character ", 21) != 0)
            abort(); /* an error queues nothing and says where it is */
        free(script);
        return 0;
    }
    sink s = {malloc((size_t)n + 1), 0, (size_t)n, 0, 320, 240, 0};
    if (!s.b) {
        free(script);
        return 0;
    }
    bgi_script_sink to = {.key = emit, .mouse = emit_mouse, .ctx = &s};
    if (bgi_script_parse(script, &to, NULL, NULL, 0) != n || s.n != (size_t)n || s.nmouse != nm)
        abort();
    if (nm > 0) {
        if (r != -ENOTSUP || !bgi_keyq_empty(&q))
            abort(); /* mouse events are the scripted source's only */
    } else if ((unsigned)n > BGI_KEYQ_SIZE - 1) {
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
        static bgi_mouse mouse;
        bgi_mouse_init(&mouse);
        if (bgi_script_source_open(&src, script, why, sizeof why) == 0) {
            if (bgi_script_source_has_mouse(&src) != (nm > 0))
                abort();
            bgi_script_source_attach(&src, &mouse);
            memset(&q, 0, sizeof q);
            size_t got = 0, reads = 0;
            unsigned pattern = (unsigned)size * 2654435761u;
            for (;;) {
                /* a look or two at the mouse, as a polling program does */
                for (unsigned k = 0; k < (pattern & 3); k++)
                    bgi_script_source_look(&src, &q, (pattern >> (2 + k)) % 23);
                pattern = pattern * 1103515245u + 12345u;
                if (++reads > s.n + 2 * (size_t)nm + 8)
                    abort(); /* every read moves the script on, or it ends */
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
            unsigned b;
            pthread_mutex_lock(&mouse.lock);
            b = mouse.buttons;
            pthread_mutex_unlock(&mouse.lock);
            if (bgi_mouse_getx(&mouse) != s.x || bgi_mouse_gety(&mouse) != s.y || b != s.buttons)
                abort(); /* every mouse action happened, once, in order */
            src.ops->close(&src);
        } else {
            abort(); /* a script the parser takes must open */
        }
        bgi_mouse_fini(&mouse);
    }
    free(s.b);
    free(script);
    return 0;
}
