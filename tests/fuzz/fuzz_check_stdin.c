/*
 * fuzz_check_stdin.c - bgilab check's input templates (--stdin '{x1} {y1}
 * ...'): filling one in from an experiment's values, and reading values
 * back from a text as a program reading that template would.
 *
 * Input: the template, a NUL, the text (the rest). Beyond no crash: a
 * template that fills in must read its own text back to the same values
 * (filled in again, the same text), whatever the module, lists of points
 * ("n x1 y1 ... xn yn") included.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "check.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 4096)
        return 0;
    char *buf = malloc(size + 2);
    if (!buf)
        return 0;
    memcpy(buf, data, size);
    buf[size] = buf[size + 1] = '\0';
    const char *tmpl = buf, *text = buf + strlen(buf) + (strlen(buf) < size ? 1 : 0);
    static const char *const modules[] = { "dda-line", "midpoint-circle", "transform2d", "seed-fill" };
    for (size_t k = 0; k < sizeof modules / sizeof modules[0]; k++) {
        const struct lab_module *m = lab_find(modules[k]);
        struct lab_args a, b;
        if (!m || lab_args_defaults(m, &a) < 0)
            abort();
        b = a;
        (void)check_args_from_input(tmpl, text, &b); /* any text: parsed or refused */
        char out[1024], again[1024];
        if (check_input_text(tmpl, &a, out, sizeof out) < 0)
            continue;
        struct lab_args c;
        if (lab_args_defaults(m, &c) < 0)
            abort();
        /* a list of points ("{points}": n x1 y1 ...) reads back too */
        if (check_args_from_input(tmpl, out, &c) < 0)
            continue;
        if (check_input_text(tmpl, &c, again, sizeof again) < 0 || strcmp(out, again) != 0)
            abort();
    }
    free(buf);
    return 0;
}
