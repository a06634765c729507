/*
 * args.c - every bgilab option also as --name=value.
 *
 * The commands parse "--name value"; some parameters took "--name=value"
 * too, others not (`run X --x1=3` worked, `--out=FILE` was refused). One
 * place now splits every "--name=value" into "--name" "value" before any
 * command sees it, so both forms mean the same everywhere, "--name=" being
 * an empty value. An option that takes no value then meets its "value" as
 * an unexpected argument, and says so.
 */
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

char **split_option_values(int *argc, char **argv)
{
    int extra = 0;
    for (int i = 1; i < *argc; i++) {
        if (!strcmp(argv[i], "--"))
            break;
        if (!strncmp(argv[i], "--", 2) && argv[i][2] != '=' && strchr(argv[i] + 2, '='))
            extra++;
    }
    if (extra == 0)
        return argv;
    char **out = calloc((size_t)*argc + (size_t)extra + 1, sizeof *out);
    if (!out)
        return argv; /* the commands then see the joined form, as before */
    int n = 0;
    bool split = true;
    for (int i = 0; i < *argc; i++) {
        const char *a = argv[i];
        const char *eq = split && i > 0 && !strncmp(a, "--", 2) && a[2] != '=' ? strchr(a + 2, '=') : NULL;
        if (i > 0 && !strcmp(a, "--"))
            split = false; /* what follows "--" is not an option */
        if (!eq) {
            out[n++] = argv[i];
            continue;
        }
        size_t len = (size_t)(eq - a);
        char *name = malloc(len + 1);
        if (!name) {
            free(out);
            return argv;
        }
        memcpy(name, a, len);
        name[len] = 0;
        out[n++] = name;
        out[n++] = (char *)eq + 1;
    }
    out[n] = NULL;
    *argc = n;
    return out; /* lives as long as the program */
}
