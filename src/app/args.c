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

/* The split vector and its names are the program's argv from here on,
 * freed at exit (the commands may rearrange argv, so main cannot: it was a
 * leak LeakSanitizer reported). */
static char **split_argv;
static char *split_names;
static void free_split(void)
{
    free(split_argv);
    free(split_names);
}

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
    size_t total = 0;
    for (int i = 1; i < *argc; i++)
        total += strlen(argv[i]) + 1;
    char **out = calloc((size_t)*argc + (size_t)extra + 1, sizeof *out);
    char *names = malloc(total + 1), *next = names;
    if (!out || !names) {
        free(out);
        free(names);
        return argv; /* the commands then see the joined form, as before */
    }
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
        memcpy(next, a, len);
        next[len] = 0;
        out[n++] = next;
        next += len + 1;
        out[n++] = (char *)eq + 1;
    }
    out[n] = NULL;
    *argc = n;
    split_argv = out;
    split_names = names;
    atexit(free_split);
    return out; /* lives as long as the program */
}
