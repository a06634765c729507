/* cli.c - bgilab list / run / compare / help: parameters from the command line. */
#include <graphics.h>
#include <barebgi.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "views.h"
#include "play.h"
#include "check.h"
#include "trace_format.h"

void usage(FILE *f)
{
    fputs("usage: bgilab [COMMAND]\n"
          "  (none)                  the kiosk on the console or in the terminal; without\n"
          "                          a display, renders the gallery into ./bgilab-gallery/\n"
          "  list                    the experiments, numbered as the lab manual\n"
          "  run NAME [--PARAM VALUE ...] [--trace [--format text|csv|markdown]]\n"
          "           [--out FILE.png] [--step K]\n"
          "                          one experiment: --trace prints the step table,\n"
          "                          --out renders the scene to a PNG (no display needed),\n"
          "                          neither: the interactive view on the display (the\n"
          "                          console, or the terminal: sixel, kitty, text blocks);\n"
          "                          --step K: the scene at step K (0 is the first)\n"
          "  run NAME --help         the experiment's aim, method, parameters, questions\n"
          "  compare A B [--PARAM VALUE ...] [--out FILE.png]\n"
          "                          two raster algorithms on one grid, differences marked\n"
          "  check NAME PROGRAM [--PARAM VALUE ...] [--out FILE.png]\n"
          "                          a student's program against the reference algorithm\n"
          "  check NAME --class DIR  every program in DIR, with CSV and HTML reports\n"
          "  report NAME [--PARAM VALUE ...] --out RECORD.html|RECORD.md\n"
          "                          the lab record: aim, algorithm, inputs, step table,\n"
          "                          output picture, questions and answers\n"
          "  gallery DIR             every experiment's default scene as DIR/NAME.png\n"
          "  kiosk [--idle SECONDS]  the full-screen menu (arrows, Enter, Esc)\n"
          "NAME is a name from `bgilab list` or the manual's number (e.g. 3).\n",
          f);
}

static void wrap(FILE *f, const char *indent, const char *text)
{
    /* Simple word wrap at 76 columns. */
    int col = 0;
    const char *s = text;
    fputs(indent, f);
    col = (int)strlen(indent);
    while (*s) {
        if (*s == '\n') {
            fputc('\n', f);
            fputs(indent, f);
            col = (int)strlen(indent);
            s++;
            continue;
        }
        size_t w = strcspn(s, " \n");
        if (col + (int)w > 76 && col > (int)strlen(indent)) {
            fputc('\n', f);
            fputs(indent, f);
            col = (int)strlen(indent);
        }
        fwrite(s, 1, w, f);
        col += (int)w;
        s += w;
        if (*s == ' ') {
            fputc(' ', f);
            col++;
            s++;
        }
    }
    fputc('\n', f);
}

static const char *type_name(const struct lab_param *p)
{
    switch (p->type) {
    case LAB_INT: return "integer";
    case LAB_REAL: return "number";
    case LAB_CHOICE: return "one of";
    case LAB_POINTS: return "points";
    case LAB_FILE: return "file";
    }
    return "?";
}

/* What parameter p takes, as help and errors say it: "integer 0..639". */
static void param_takes(const struct lab_param *p, char *buf, size_t len)
{
    char range[512];
    if (p->type == LAB_CHOICE) {
        snprintf(range, sizeof range, "%s", p->choices);
        for (char *c = range; *c; c++)
            if (*c == '|')
                *c = ',';
    } else if (p->type == LAB_FILE)
        snprintf(range, sizeof range, "(a path)");
    else
        snprintf(range, sizeof range, "%g..%g", p->min, p->max);
    snprintf(buf, len, "%s %s", type_name(p), range);
}

void module_help(const struct lab_module *m, FILE *f)
{
    fprintf(f, "Experiment %s: %s  (bgilab run %s)\n\n", m->number, m->title, m->name);
    fputs("Aim:\n", f);
    wrap(f, "  ", m->aim);
    fputs("Method:\n", f);
    wrap(f, "  ", m->method);
    fputs("Parameters:\n", f);
    if (m->nparams == 0)
        fputs("  none\n", f);
    for (int i = 0; i < m->nparams; i++) {
        const struct lab_param *p = &m->params[i];
        char takes[600];
        param_takes(p, takes, sizeof takes);
        fprintf(f, "  --%-10s %s, default %s\n", p->name, takes, p->def[0] ? p->def : "none");
        wrap(f, "               ", p->help);
    }
    const struct lab_qa *lists[2] = { m->pre, m->post };
    const char *titles[2] = { "Pre-experiment questions:", "Post-experiment questions:" };
    for (int l = 0; l < 2; l++) {
        if (!lists[l] || !lists[l][0].q)
            continue;
        fprintf(f, "%s\n", titles[l]);
        for (int i = 0; lists[l][i].q; i++) {
            fprintf(f, "  Q%d. %s\n", i + 1, lists[l][i].q);
            wrap(f, "      ", lists[l][i].a);
        }
    }
    const struct check_spec *spec = check_spec_find(m->name);
    if (spec) {
        char order[128];
        check_order_text(spec->input, order, sizeof order);
        fprintf(f, "The manual's program reads: %s (bgilab check %s PROGRAM feeds it so)\n", order,
                m->name);
    }
    fputs("Options: --trace (print the step table; --format text|csv|markdown), --out FILE.png", f);
    if (m->draw_step || m->draw == lab_draw_raster)
        fprintf(f, ", --step K (the scene at step K: %s)\n", m->draw_step ? "see the step table" : "one trace row per step");
    else
        fputs("\n  (nothing to step: the scene is one picture, --step is refused)\n", f);
    fprintf(f, "The lab record: bgilab report %s --out RECORD.html (or .md)\n", m->name);
}

int cmd_help(int argc, char **argv)
{
    if (argc >= 2) {
        const struct lab_module *m = lab_find(argv[1]);
        if (!m) {
            fprintf(stderr, "bgilab: no experiment '%s' (see bgilab list)\n", argv[1]);
            return EXIT_USAGE;
        }
        module_help(m, stdout);
        return 0;
    }
    usage(stdout);
    return 0;
}

int cmd_list(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        puts("usage: bgilab list\n  the experiments: number, name (for bgilab run), title");
        return 0;
    }
    if (argc >= 2) {
        unexpected_argument("bgilab list", argv[1], "nothing (or --help)");
        return EXIT_USAGE;
    }
    for (int i = 0; i < lab_module_count(); i++) {
        const struct lab_module *m = lab_module_at(i);
        printf("%-5s %-20s %s\n", m->number, m->name, m->title);
    }
    return 0;
}

int parse_params(struct lab_args *a, int argc, char **argv, int from,
                 int (*is_flag)(const char *opt, int *takes_value))
{
    char err[512];
    for (int i = from; i < argc; i++) {
        const char *opt = argv[i];
        if (strncmp(opt, "--", 2) != 0) {
            if (!flag_given_value("bgilab", opt))
                fprintf(stderr, "bgilab: unexpected argument '%s' (parameters are --NAME VALUE)\n", opt);
            return -1;
        }
        int takes = 0;
        if (is_flag && is_flag(opt, &takes)) {
            i += takes;
            continue;
        }
        char name[64];
        const char *value;
        const char *eq = strchr(opt + 2, '=');
        if (eq) {
            snprintf(name, sizeof name, "%.*s", (int)(eq - opt - 2), opt + 2);
            value = eq + 1;
        } else {
            snprintf(name, sizeof name, "%s", opt + 2);
            if (i + 1 >= argc) {
                int k = lab_param_index(a->module, name);
                char what[600];
                if (k < 0) { /* says it has no such parameter, and which it has */
                    lab_args_set(a, name, "", err, sizeof err);
                    fprintf(stderr, "bgilab %s: %s\n", a->module->name, err);
                } else {
                    param_takes(&a->module->params[k], what, sizeof what);
                    fprintf(stderr, "bgilab %s: %s needs a value: %s\n", a->module->name, opt, what);
                }
                return -1;
            }
            value = argv[++i];
        }
        if (lab_args_set(a, name, value, err, sizeof err) < 0) {
            fprintf(stderr, "bgilab %s: %s\n", a->module->name, err);
            return -1;
        }
    }
    return 0;
}

static int run_flag(const char *opt, int *takes_value)
{
    static const char *const with_value[] = { "--out", "--step", "--format", NULL };
    static const char *const without[] = { "--trace", "--help", "-h", NULL };
    for (int i = 0; with_value[i]; i++)
        if (!strcmp(opt, with_value[i])) {
            *takes_value = 1;
            return 1;
        }
    for (int i = 0; without[i]; i++)
        if (!strcmp(opt, without[i])) {
            *takes_value = 0;
            return 1;
        }
    return 0;
}

struct run_opts {
    int trace, help;
    int format; /* of --trace: enum lab_trace_format */
    int format_given;
    const char *out;
    int step; /* -1: all */
};

static int get_opts(int argc, char **argv, int from, struct run_opts *o)
{
    memset(o, 0, sizeof *o);
    o->step = -1;
    for (int i = from; i < argc; i++) {
        if (!strcmp(argv[i], "--trace"))
            o->trace = 1;
        else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h"))
            o->help = 1;
        else if (!strcmp(argv[i], "--format")) {
            if (i + 1 >= argc || (o->format = lab_trace_format_named(argv[i + 1])) < 0 ||
                o->format == LAB_TRACE_HTML) {
                fprintf(stderr, "bgilab: --format: '%s' is not one of text, csv, markdown\n",
                        i + 1 < argc ? argv[i + 1] : "");
                return -1;
            }
            o->format_given = 1;
            i++;
        } else if (!strcmp(argv[i], "--out") || !strcmp(argv[i], "--step")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "bgilab: %s needs a value: %s\n", argv[i],
                        !strcmp(argv[i], "--out") ? "FILE.png or FILE.ppm" : "a step number 0..1000000");
                return -1;
            }
            if (!strcmp(argv[i], "--out"))
                o->out = argv[i + 1];
            else {
                char *end;
                long k = strtol(argv[i + 1], &end, 10);
                if (*argv[i + 1] == '\0' || *end != '\0' || k < 0 || k > 1000000) {
                    fprintf(stderr, "bgilab: --step: '%s' is not a step number (0..1000000)\n",
                            argv[i + 1]);
                    return -1;
                }
                o->step = (int)k;
            }
            i++;
        } else if (!strncmp(argv[i], "--", 2) && !strchr(argv[i], '='))
            i++; /* a parameter and its value */
    }
    return 0;
}

int cmd_run(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? EXIT_USAGE : 0;
    }
    const struct lab_module *m = lab_find(argv[1]);
    if (!m) {
        fprintf(stderr, "bgilab run: no experiment '%s' (see bgilab list)\n", argv[1]);
        return EXIT_USAGE;
    }
    struct run_opts o;
    if (get_opts(argc, argv, 2, &o) < 0)
        return EXIT_USAGE;
    if (o.help) {
        module_help(m, stdout);
        return 0;
    }
    if (o.format_given && !o.trace) {
        fprintf(stderr, "bgilab run: --format is the format of --trace: give --trace too\n");
        return EXIT_USAGE;
    }
    struct lab_args a;
    if (lab_args_defaults(m, &a) < 0)
        return 1;
    if (parse_params(&a, argc, argv, 2, run_flag) < 0)
        return EXIT_USAGE;
    struct lab_result r;
    if (lab_run(&a, &r) < 0) {
        fprintf(stderr, "bgilab %s: %s\n", m->name, r.error);
        lab_result_free(&r);
        return EXIT_USAGE;
    }
    int rc = 0, steps = lab_steps(m, &r);
    if (o.step >= 0 && steps == 0) {
        fprintf(stderr, "bgilab %s: this experiment has nothing to step (its scene is one picture); "
                        "leave out --step\n", m->name);
        lab_result_free(&r);
        return EXIT_USAGE;
    }
    if (o.step >= steps) {
        fprintf(stderr, "bgilab %s: --step %d: these parameters give steps 0..%d\n", m->name, o.step,
                steps - 1);
        lab_result_free(&r);
        return EXIT_USAGE;
    }
    if (o.trace)
        lab_trace_write(&r.trace, stdout, (enum lab_trace_format)o.format);
    if (o.out) {
        if (o.step >= 0) {
            use_memory_backend();
            int gd = DETECT, gm = 0;
            initgraph(&gd, &gm, "");
            if (graphresult() != grOk) {
                fprintf(stderr, "bgilab: cannot open the memory backend\n");
                rc = 1;
            } else {
                if (r.pixels.n > 0)
                    lab_grid_draw(m, &r, o.step, NULL, NULL);
                else
                    m->draw_step(&a, &r, o.step);
                if (bgi_snapshot(o.out) < 0) {
                    fprintf(stderr, "bgilab: cannot write %s\n", o.out);
                    rc = 1;
                }
                closegraph();
            }
        } else if (render_png(&a, &r, o.out) < 0)
            rc = 1;
        if (rc == 0)
            printf("wrote %s\n", o.out);
    }
    if (!o.trace && !o.out) {
        play_first_step = o.step;
        rc = play_module(&a, &r, 1);
    }
    lab_result_free(&r);
    return rc;
}

int cmd_compare(int argc, char **argv)
{
    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        puts("usage: bgilab compare A [B] [--PARAM VALUE ...] [--out FILE.png]\n"
             "  overlays two raster algorithms (B defaults to A's usual rival, e.g.\n"
             "  dda-line -> bresenham-line) on the same parameters; pixels only one\n"
             "  of them chose are marked and counted.");
        return 0;
    }
    if (argc < 2) {
        fprintf(stderr, "usage: bgilab compare A [B] [--PARAM VALUE ...] [--out FILE.png]\n");
        return EXIT_USAGE;
    }
    const struct lab_module *ma = lab_find(argv[1]), *mb = NULL;
    if (!ma) {
        fprintf(stderr, "bgilab compare: no experiment '%s' (see bgilab list)\n", argv[1]);
        return EXIT_USAGE;
    }
    int from = 2;
    if (argc > 2 && strncmp(argv[2], "--", 2) != 0) {
        mb = lab_find(argv[2]);
        if (!mb) {
            fprintf(stderr, "bgilab compare: no experiment '%s' (see bgilab list)\n", argv[2]);
            return EXIT_USAGE;
        }
        from = 3;
    } else if (ma->compare_with)
        mb = lab_find(ma->compare_with);
    if (!mb) {
        fprintf(stderr, "bgilab compare: %s has no usual rival; name the second algorithm\n",
                ma->name);
        return EXIT_USAGE;
    }
    struct run_opts o;
    if (get_opts(argc, argv, from, &o) < 0)
        return EXIT_USAGE;
    struct lab_args a, b;
    if (lab_args_defaults(ma, &a) < 0 || lab_args_defaults(mb, &b) < 0)
        return 1;
    if (parse_params(&a, argc, argv, from, run_flag) < 0)
        return EXIT_USAGE;
    /* B takes A's values for the parameters they share (same name). */
    for (int i = 0; i < ma->nparams; i++) {
        char buf[2048], err[256];
        lab_args_format(&a, i, buf, sizeof buf);
        for (int j = 0; j < mb->nparams; j++)
            if (!strcmp(ma->params[i].name, mb->params[j].name) &&
                lab_args_set(&b, mb->params[j].name, buf, err, sizeof err) < 0) {
                fprintf(stderr, "bgilab compare %s: %s\n", mb->name, err);
                return EXIT_USAGE;
            }
    }
    struct lab_result ra, rb;
    lab_result_init(&ra);
    lab_result_init(&rb);
    if (lab_run(&a, &ra) < 0 || lab_run(&b, &rb) < 0) {
        fprintf(stderr, "bgilab compare: %s\n", ra.error[0] ? ra.error : rb.error);
        lab_result_free(&ra);
        lab_result_free(&rb);
        return EXIT_USAGE;
    }
    int rc = 0;
    if (ra.pixels.n == 0 || rb.pixels.n == 0) {
        fprintf(stderr, "bgilab compare: %s and %s must both be raster algorithms\n", ma->name,
                mb->name);
        rc = EXIT_USAGE;
    } else {
        /* Distinct pixels: the symmetric copies of an octant's end points are
         * plotted twice, which a count of plot calls would include. */
        const struct lab_result *rs[2] = { &ra, &rb };
        const struct lab_module *ms[2] = { ma, mb };
        for (int k = 0; k < 2; k++) {
            int d = lab_distinct_pixels(rs[k]);
            printf("%s: %d pixels", ms[k]->name, d);
            if (d != rs[k]->pixels.n)
                printf(" (%d plot calls)", rs[k]->pixels.n);
            fputs(", ", stdout);
        }
        printf("%d differ\n", lab_compare_count(&ra, &rb));
        if (o.out) {
            if (render_compare_png(&a, &ra, &b, &rb, o.out) < 0)
                rc = 1;
            else
                printf("wrote %s\n", o.out);
        } else
            rc = play_compare(&a, &ra, &b, &rb);
    }
    lab_result_free(&ra);
    lab_result_free(&rb);
    return rc;
}
