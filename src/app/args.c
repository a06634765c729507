/*
 * args.c - every bgilab option also as --name=value.
 *
 * The commands parse "--name value"; some parameters took "--name=value"
 * too, others not (`run X --x1=3` worked, `--out=FILE` was refused). One
 * place now splits every "--name=value" into "--name" "value" before any
 * command sees it, so both forms mean the same everywhere, "--name=" being
 * an empty value. An option that takes no value then meets its "value" as
 * an argument of its own; value_of_option() tells which option it was
 * split from, so the error names that option ("--no-quit takes no value"),
 * not a lone '1'.
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

/* The split vector and its names are the program's argv from here on,
 * freed at exit (the commands may rearrange argv, so main cannot: it was a
 * leak LeakSanitizer reported). */
static char **split_argv;
static char *split_names;
/* split_from[i]: the option name whose value split_argv[i] is, else NULL */
static const char **split_from;
static int split_n;
static void free_split(void)
{
    free(split_argv);
    free(split_names);
    free(split_from);
}

/* The option ("--no-quit") whose "=value" arg was in argv (--no-quit=1 gave
 * "--no-quit" "1": the "1"), or NULL. */
static const char *value_of_option(const char *arg)
{
    for (int i = 0; i < split_n; i++)
        if (split_argv[i] == arg)
            return split_from[i];
    return NULL;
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
    const char **from = calloc((size_t)*argc + (size_t)extra + 1, sizeof *from);
    if (!out || !names || !from) {
        free(out);
        free(names);
        free(from);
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
        from[n] = next;
        next += len + 1;
        out[n++] = (char *)eq + 1;
    }
    out[n] = NULL;
    *argc = n;
    split_argv = out;
    split_names = names;
    split_from = from;
    split_n = n;
    atexit(free_split);
    return out; /* lives as long as the program */
}

int flag_given_value(const char *cmd, const char *arg)
{
    const char *opt = value_of_option(arg);
    if (opt)
        fprintf(stderr, "%s: %s takes no value (given as %s=%s)\n", cmd, opt, opt, arg);
    return opt != NULL;
}

void unexpected_argument(const char *cmd, const char *arg, const char *takes)
{
    if (flag_given_value(cmd, arg))
        return;
    if (arg[0] == '-')
        fprintf(stderr, "%s: unknown option '%s'; %s takes: %s\n", cmd, arg, cmd, takes);
    else
        fprintf(stderr, "%s: unexpected argument '%s'; %s takes: %s\n", cmd, arg, cmd, takes);
}
