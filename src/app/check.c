/*
 * check.c - bgilab check EXPERIMENT PROGRAM: runs a student's program on
 * several input sets and grades each picture against the reference
 * algorithm (grade.h), with reasons a student can act on.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app.h"
#include "check.h"
#include "extras/image.h"

static const char *const signal_names[] = {
    [4] = "illegal instruction", [6] = "abort", [7] = "bus error", [8] = "arithmetic error, "
    "a division by zero?", [11] = "segmentation fault: an array index or pointer out of bounds?",
};

static const char *signal_text(int sig)
{
    if (sig > 0 && sig < (int)(sizeof signal_names / sizeof signal_names[0]) && signal_names[sig])
        return signal_names[sig];
    return "killed by a signal";
}

/* One line of what the program printed, for messages. */
static void first_line(const char *s, char *out, size_t len)
{
    while (*s == '\n' || *s == ' ')
        s++;
    size_t n = strcspn(s, "\n");
    if (n > 80)
        n = 80;
    snprintf(out, len, "%.*s", (int)n, s);
}

/* "x1=3 y1=4 points=1,2 3,4 5,6": a word without '=' continues the value
 * before it (a list of points). */
static int case_args(const struct lab_module *m, const char *params, struct lab_args *a)
{
    if (lab_args_defaults(m, a) < 0)
        return -1;
    char name[64] = "", val[512] = "", err[256], buf[512];
    snprintf(buf, sizeof buf, "%s ", params); /* the last word ends with ' ' too */
    for (char *save = NULL, *tok = strtok_r(buf, " ", &save);; tok = strtok_r(NULL, " ", &save)) {
        char *eq = tok ? strchr(tok, '=') : NULL;
        if (tok && !eq) {
            if (!name[0])
                return -1;
            size_t w = strlen(val);
            snprintf(val + w, sizeof val - w, " %s", tok);
            continue;
        }
        if (name[0] && lab_args_set(a, name, val, err, sizeof err) < 0) {
            fprintf(stderr, "bgilab: BUG: check case of %s: %s\n", m->name, err);
            return -1;
        }
        if (!tok)
            return 0;
        snprintf(name, sizeof name, "%.*s", (int)(eq - tok), tok);
        snprintf(val, sizeof val, "%s", eq + 1);
    }
}

/* The reference for a (the module's result unless the spec has its own). */
static int spec_reference(const struct check_spec *spec, const struct lab_args *a, struct lab_result *r,
                          struct lab_shape *also)
{
    also->kind = LAB_SHAPE_NONE;
    return spec->reference ? spec->reference(a, r, also) : lab_run(a, r);
}

static int spec_grade(const struct check_spec *spec, const struct lab_image *shot,
                      const struct lab_result *r, const struct lab_shape *also, struct lab_grade *g)
{
    if (spec->tol > 0)
        return lab_grade_props(shot, r, spec->tol, also->kind == LAB_SHAPE_NONE ? NULL : also, g);
    return lab_grade_run(shot, r, spec->fill, g);
}

/* Is shot right for the inputs b (another order, a mistake's)? */
static int right_for(const struct check_spec *spec, const struct lab_image *shot, const struct lab_args *b)
{
    struct lab_result rb;
    struct lab_shape also;
    int ok = 0;
    if (spec_reference(spec, b, &rb, &also) == 0) {
        struct lab_grade g;
        ok = spec_grade(spec, shot, &rb, &also, &g) == 0 && g.pass;
        lab_grade_free(&g);
    }
    lab_result_free(&rb);
    return ok;
}

/* Is a failing picture right for one of the spec's classic mistakes? */
static int known_mistake(const struct check_spec *spec, const struct lab_image *shot,
                         const struct lab_args *a, char *why, size_t len)
{
    for (const struct check_mistake *k = spec->mistakes; k && k->reason; k++) {
        struct lab_args b = *a;
        k->apply(&b);
        if (right_for(spec, shot, &b)) {
            snprintf(why, len, "%s", k->reason);
            return 1;
        }
    }
    return 0;
}

/* A picture that fails as read in the manual's order but is right for
 * another order of the same values: say which order the program reads. */
static int other_order(const struct check_spec *spec, const struct lab_image *shot,
                       const char *input, char *why, size_t len)
{
    if (!spec->other_inputs)
        return 0;
    char alts[256];
    snprintf(alts, sizeof alts, "%s", spec->other_inputs);
    char *save = NULL;
    for (char *alt = strtok_r(alts, "|", &save); alt; alt = strtok_r(NULL, "|", &save)) {
        struct lab_args b;
        if (lab_args_defaults(lab_find(spec->module), &b) < 0 ||
            check_args_from_input(alt, input, &b) < 0)
            continue;
        if (right_for(spec, shot, &b)) {
            char a1[128], a2[128], lit[128];
            check_order_text(alt, a1, sizeof a1);
            check_order_text(spec->input, a2, sizeof a2);
            snprintf(lit, sizeof lit, "%s", alt);
            lit[strcspn(lit, "\n")] = '\0';
            snprintf(why, len, "it reads its inputs as %s, the manual's program as %s: it is right in "
                     "its own order (to check it so: --stdin '%s')", a1, a2, lit);
            return 1;
        }
    }
    return 0;
}

/* The spec's hint for a reason that starts with prefix, if any. */
static const char *hint_for(const struct check_spec *spec, const char *reason)
{
    if (!strncmp(reason, "pixels are up to", 16) || !strncmp(reason, "the line is not where", 21))
        return spec->drift_hint;
    if (!strncmp(reason, "the line stays flat", 19))
        return spec->flat_hint;
    if (!strncmp(reason, "the circle has gaps", 19))
        return spec->gap_hint;
    if (!strncmp(reason, "the fill leaks", 14))
        return spec->leak_hint;
    return NULL;
}

static void join_reasons(const struct lab_grade *g, const struct check_spec *spec, char *out,
                         size_t len)
{
    size_t w = 0;
    out[0] = '\0';
    for (int i = 0; i < g->nreasons && w < len; i++) {
        const char *hint = hint_for(spec, g->reasons[i]);
        w += (size_t)snprintf(out + w, len - w, "%s%s%s%s", i ? "; " : "", g->reasons[i],
                              hint ? ": " : "", hint ? hint : "");
    }
}

/* "{x1} {x2} {y1} {y2}\n" as a person reads it: "x1 x2 y1 y2"; a list of
 * points ("{points}") as "n x1 y1 ... xn yn", without n for "{points.xy}". */
void check_order_text(const char *tmpl, char *out, size_t len)
{
    size_t w = 0;
    for (const char *s = tmpl; *s && w + 1 < len; s++) {
        const char *word = NULL;
        if (!strncmp(s, "{points}", 8))
            word = "n x1 y1 ... xn yn", s += 7;
        else if (!strncmp(s, "{points.xy}", 11))
            word = "x1 y1 ... xn yn", s += 10;
        if (word)
            w += (size_t)snprintf(out + w, len - w, "%s", word);
        else if (*s == '\n')
            out[w++] = s[1] ? ' ' : '\0';
        else if (*s != '{' && *s != '}')
            out[w++] = *s;
    }
    if (w >= len)
        w = len - 1;
    out[w] = '\0';
    while (w > 0 && out[w - 1] == ' ')
        out[--w] = '\0';
}

int check_program(const struct check_spec *spec, const struct lab_args *user, int user_set,
                  const char *prog, const struct check_opts *o, struct check_verdict *v)
{
    const struct lab_module *m = lab_find(spec->module);
    memset(v, 0, sizeof *v);
    v->failed_case = -1;
    int ncases = 0;
    while (!user_set && ncases < CHECK_MAX_CASES && spec->cases[ncases].label)
        ncases++;
    if (user_set)
        ncases = 1;
    int pictured = 0;
    for (int i = 0; i < ncases; i++) {
        struct lab_args a;
        const char *label = user_set ? "yours" : spec->cases[i].label;
        if (user_set)
            a = *user;
        else if (case_args(m, spec->cases[i].params, &a) < 0)
            return -1;
        char input[1024];
        const char *tmpl = o->input ? o->input : spec->input;
        if (check_input_text(tmpl, &a, input, sizeof input) < 0) {
            fprintf(stderr, "bgilab check: --stdin '%s': {NAME} must be parameters of %s\n", tmpl,
                    m->name);
            return -1;
        }
        struct lab_result r;
        struct lab_shape also;
        if (spec_reference(spec, &a, &r, &also) < 0) {
            fprintf(stderr, "bgilab check %s: %s\n", m->name, r.error);
            lab_result_free(&r);
            return -1;
        }
        char shot[4096], reason[1200] = "";
        snprintf(shot, sizeof shot, "%s/case%d.png", o->workdir, i);
        struct check_run run;
        if (check_run_program(prog, input, shot, o->timeout_s, o->text, &run) < 0) {
            lab_result_free(&r);
            return -1;
        }
        int pass = 0;
        char said[100];
        first_line(run.output, said, sizeof said);
        struct lab_image im = { 0 };
        char err[300];
        if (run.timed_out)
            snprintf(reason, sizeof reason, "it did not finish within %u s: an endless loop (one that "
                     "never reaches its end value, or waits for input that is not there)?%s%s",
                     o->timeout_s, spec->hang_hint ? " " : "", spec->hang_hint ? spec->hang_hint : "");
        else if (run.signal)
            snprintf(reason, sizeof reason, "it crashed (%s)%s%s", signal_text(run.signal),
                     said[0] ? "; its last words: " : "", said);
        else if (!run.snapshot)
            snprintf(reason, sizeof reason, "it left no picture (exit status %d): does it call "
                     "initgraph()?%s%s", run.status, said[0] ? " It printed: " : "", said);
        else if (lab_image_load(&im, shot, err, sizeof err) < 0)
            snprintf(reason, sizeof reason, "its picture cannot be read: %s", err);
        else {
            struct lab_grade g;
            if (spec_grade(spec, &im, &r, &also, &g) < 0) {
                lab_image_free(&im);
                lab_result_free(&r);
                fprintf(stderr, "bgilab check: out of memory\n");
                return -1;
            }
            pass = g.pass;
            if (!pass && (known_mistake(spec, &im, &a, reason, sizeof reason) ||
                          other_order(spec, &im, input, reason, sizeof reason)))
                ;
            else
                join_reasons(&g, spec, reason, sizeof reason);
            if (g.other > 0) { /* said, so a teacher knows it was seen and left out */
                size_t w = strlen(reason);
                snprintf(reason + w, sizeof reason - w, "%s%d pixels of other drawing (text, axes, "
                         "...) not graded", w ? "; " : "", g.other);
            }
            if (o->out && (!pictured || (!pass && v->failed_case < 0))) {
                char title[160];
                snprintf(title, sizeof title, "bgilab check %s, input set %s: %s", m->name, label,
                         pass ? "right" : "WRONG");
                if (check_picture(&g, &r, title, o->out) < 0)
                    fprintf(stderr, "bgilab check: cannot write %s\n", o->out);
                pictured = 1;
            }
            lab_grade_free(&g);
        }
        lab_image_free(&im);
        lab_result_free(&r);
        v->cases++;
        v->passed += pass;
        if (!pass && v->failed_case < 0) {
            v->failed_case = i;
            snprintf(v->first_reason, sizeof v->first_reason, "%s: %s", label, reason);
            snprintf(v->shot, sizeof v->shot, "%s", run.snapshot ? shot : "");
        } else if (i == 0)
            snprintf(v->shot, sizeof v->shot, "%s", run.snapshot ? shot : "");
        if (!o->quiet) {
            char in[64];
            snprintf(in, sizeof in, "%.60s", input);
            for (char *c = in; *c; c++)
                if (*c == '\n')
                    *c = ' ';
            printf("  %-14s %-22s %s%s%s\n", label, in, pass ? "right" : "WRONG", reason[0] ? ": " : "",
                   reason);
        }
    }
    return v->passed == v->cases ? 0 : 1;
}

static void check_usage(FILE *f)
{
    fprintf(f,
            "usage: bgilab check EXPERIMENT PROGRAM [--PARAM VALUE ...] [--stdin TEXT]\n"
            "                    [--out FILE.png] [--timeout SECONDS] [--text]\n"
            "       bgilab check EXPERIMENT --class DIR [--report DIR] [--cc COMMAND]\n"
            "  runs a student's program (an executable, or a .c/.cpp file compiled first)\n"
            "  on the memory backend with the experiment's inputs on its standard input,\n"
            "  in the order the manual's program reads them, and compares its picture with\n"
            "  the reference algorithm's pixels: several input sets (steep, upwards, right\n"
            "  to left, a single point...) unless --PARAM values give one.\n"
            "  --stdin TEXT     the input as the program reads it, {NAME} for a parameter:\n"
            "                   --stdin '{x1} {y1} {x2} {y2}' for another order\n"
            "  --out FILE.png   the differences marked on a zoomed grid (the first wrong set)\n"
            "  --timeout S      CPU seconds a run may take (default 5; twice that in real time)\n"
            "  --text           its printf prompts and scanf answers drawn on its picture\n"
            "                   too, as DOS showed them (BGI_TEXTLAYER=1; not graded)\n"
            "  --class DIR      every *.c, *.cpp and executable in DIR: one line each, and\n"
            "                   class.csv, class.html and pictures in --report DIR\n"
            "                   (default ./check-EXPERIMENT)\n"
            "  --cc COMMAND     how to compile ({src}, {out}; default: the bgicc of this\n"
            "                   bgilab (installed beside it, or in its build tree), else\n"
            "                   bgicc on PATH, else cc with pkg-config barebgi)\n"
            "Exit status: 0 right on every input set, 1 wrong on some, 2 bad usage.\n"
            "Checkable experiments: %s\n",
            check_spec_list());
}

static void spec_help(const struct check_spec *spec, FILE *f)
{
    char in[128];
    check_order_text(spec->input, in, sizeof in);
    fprintf(f, "bgilab check %s: the program reads %s (%s) on its standard input\n", spec->module, in,
            check_spec_order(spec));
    fprintf(f, "graded: %s\ninput sets:\n",
            spec->graded ? spec->graded
                         : "the reference's pixels exactly (a tie at x.5 either way), one connected path");
    for (int i = 0; i < CHECK_MAX_CASES && spec->cases[i].label; i++)
        fprintf(f, "  %-14s %s\n", spec->cases[i].label, spec->cases[i].params);
}

/* Creates a private directory for the runs' pictures. */
static char *make_workdir(void)
{
    const char *t = getenv("TMPDIR");
    char *dir = malloc(4096);
    if (!dir)
        return NULL;
    snprintf(dir, 4096, "%s/bgilab-check.XXXXXX", t && *t ? t : "/tmp");
    if (!mkdtemp(dir)) {
        fprintf(stderr, "bgilab check: cannot create %s: %s\n", dir, strerror(errno));
        free(dir);
        return NULL;
    }
    return dir;
}

int cmd_check(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        check_usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? EXIT_USAGE : 0;
    }
    const struct lab_module *m = lab_find(argv[1]);
    if (!m) {
        fprintf(stderr, "bgilab check: no experiment '%s' (see bgilab list)\n", argv[1]);
        return EXIT_USAGE;
    }
    const struct check_spec *spec = check_spec_find(m->name);
    if (!spec) {
        fprintf(stderr, "bgilab check: %s cannot be checked yet (checkable: %s)\n", m->name,
                check_spec_list());
        return EXIT_USAGE;
    }
    struct check_opts o = { .timeout_s = 5 };
    const char *prog = NULL, *class_dir = NULL, *report = NULL, *cc = NULL;
    struct lab_args a;
    if (lab_args_defaults(m, &a) < 0)
        return 1;
    int user_set = 0;
    for (int i = 2; i < argc; i++) {
        const char *opt = argv[i];
        if (!strcmp(opt, "--help") || !strcmp(opt, "-h")) {
            spec_help(spec, stdout);
            return 0;
        }
        if (!strcmp(opt, "--text")) {
            o.text = 1;
            continue;
        }
        if (strncmp(opt, "--", 2) != 0) {
            if (flag_given_value("bgilab check", opt)) /* --text=1: not a PROGRAM named 1 */
                return EXIT_USAGE;
            if (prog) {
                fprintf(stderr, "bgilab check: unexpected argument '%s' (one PROGRAM)\n", opt);
                return EXIT_USAGE;
            }
            prog = opt;
            continue;
        }
        if (i + 1 >= argc && !strchr(opt, '=')) {
            fprintf(stderr, "bgilab check: %s needs a value\n", opt);
            return EXIT_USAGE;
        }
        const char *val = argv[i + 1];
        if (!strcmp(opt, "--stdin"))
            o.input = val;
        else if (!strcmp(opt, "--out"))
            o.out = val;
        else if (!strcmp(opt, "--class"))
            class_dir = val;
        else if (!strcmp(opt, "--report"))
            report = val;
        else if (!strcmp(opt, "--cc"))
            cc = val;
        else if (!strcmp(opt, "--timeout")) {
            char *end;
            long s = strtol(val, &end, 10);
            if (!*val || *end || s < 1 || s > 3600) {
                fprintf(stderr, "bgilab check: --timeout: '%s' is not a number of seconds (1..3600)\n",
                        val);
                return EXIT_USAGE;
            }
            o.timeout_s = (unsigned)s;
        } else {
            if (parse_params(&a, 3, (char *[]){ "", (char *)opt, (char *)val }, 1, NULL) < 0)
                return EXIT_USAGE;
            user_set = 1;
        }
        i++;
    }
    if (!prog == !class_dir) {
        fprintf(stderr, "bgilab check: give a PROGRAM or --class DIR (not both)\n");
        check_usage(stderr);
        return EXIT_USAGE;
    }
    if (o.input && !strchr(o.input, '{') && !user_set) {
        fprintf(stderr, "bgilab check: --stdin without {NAME} is one input: give its values as "
                        "--PARAM VALUE too, so that the reference draws the same\n");
        return EXIT_USAGE;
    }
    if (prog && access(prog, F_OK) < 0) {
        fprintf(stderr, "bgilab check: %s: %s\n", prog, strerror(errno));
        return EXIT_USAGE;
    }
    char *work = make_workdir();
    if (!work)
        return 1;
    o.workdir = work;
    int rc;
    if (class_dir) {
        char def[300];
        snprintf(def, sizeof def, "check-%s", m->name);
        rc = check_class(spec, class_dir, cc, report ? report : def, &o);
    } else {
        rc = check_one(spec, &a, user_set, prog, cc, &o);
    }
    check_remove_dir(work);
    free(work);
    return rc;
}
