/*
 * report.c - bgilab report EXPERIMENT [--PARAM VALUE ...] --out FILE.html|.md:
 * the lab record a student hands in, in the order records are written
 * (aim, algorithm, inputs, the step table, the output, the questions with
 * their answers). The picture is a PNG beside the record (FILE.png), the
 * table is the whole trace, never cut.
 */
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "trace_format.h"

struct record {
    FILE *f;
    int html;
};

static void heading(struct record *r, const char *text)
{
    if (r->html) {
        fputs("<h2>", r->f);
        lab_html_text(r->f, text);
        fputs("</h2>\n", r->f);
    } else
        fprintf(r->f, "## %s\n\n", text);
}

/* Text with '\n' between lines: one paragraph, its lines kept. */
static void paragraph(struct record *r, const char *text)
{
    char line[2048];
    const char *s = text;
    fputs(r->html ? "<p>" : "", r->f);
    while (*s) {
        size_t n = strcspn(s, "\n");
        snprintf(line, sizeof line, "%.*s", (int)n, s);
        if (r->html)
            lab_html_text(r->f, line);
        else
            lab_md_text(r->f, line);
        s += n;
        if (*s == '\n') {
            s++;
            fputs(r->html ? "<br>\n" : "  \n", r->f);
        }
    }
    fputs(r->html ? "</p>\n" : "\n\n", r->f);
}

static void inputs(struct record *r, const struct lab_args *a)
{
    const struct lab_module *m = a->module;
    if (m->nparams == 0) {
        paragraph(r, "None: the experiment draws a fixed scene.");
        return;
    }
    if (r->html)
        fputs("<table class=\"inputs\">\n<tr><th>input</th><th>value</th><th>meaning</th></tr>\n", r->f);
    else
        fputs("| input | value | meaning |\n| --- | ---: | --- |\n", r->f);
    for (int i = 0; i < m->nparams; i++) {
        char val[LAB_MAX_TEXT + 64];
        lab_args_format(a, i, val, sizeof val);
        const char *cells[3] = { m->params[i].name, val, m->params[i].help };
        fputs(r->html ? "<tr>" : "|", r->f);
        for (int c = 0; c < 3; c++) {
            if (r->html) {
                fputs("<td>", r->f);
                lab_html_text(r->f, cells[c]);
                fputs("</td>", r->f);
            } else {
                fputc(' ', r->f);
                lab_md_text(r->f, cells[c]);
                fputs(" |", r->f);
            }
        }
        fputs(r->html ? "</tr>\n" : "\n", r->f);
    }
    fputs(r->html ? "</table>\n" : "\n", r->f);
}

static void questions(struct record *r, const char *title, const struct lab_qa *qa)
{
    if (!qa || !qa[0].q)
        return;
    heading(r, title);
    for (int i = 0; qa[i].q; i++) {
        char q[1024];
        snprintf(q, sizeof q, "Q%d. %s", i + 1, qa[i].q);
        if (r->html) {
            fputs("<p class=\"q\"><b>", r->f);
            lab_html_text(r->f, q);
            fputs("</b><br>\n", r->f);
            lab_html_text(r->f, qa[i].a);
            fputs("</p>\n", r->f);
        } else {
            fputs("**", r->f);
            lab_md_text(r->f, q);
            fputs("**  \n", r->f);
            lab_md_text(r->f, qa[i].a);
            fputs("\n\n", r->f);
        }
    }
}

/* The command that made this record, so a reader can make it again. */
static void command_line(const struct lab_args *a, char *out, size_t len)
{
    const struct lab_module *m = a->module;
    size_t w = (size_t)snprintf(out, len, "bgilab report %s", m->name);
    for (int i = 0; i < m->nparams && w < len; i++) {
        char val[LAB_MAX_TEXT + 64];
        lab_args_format(a, i, val, sizeof val);
        int quote = strchr(val, ' ') != NULL || val[0] == '\0';
        w += (size_t)snprintf(out + w, len - w, quote ? " --%s '%s'" : " --%s %s", m->params[i].name, val);
    }
}

static int write_record(const struct lab_args *a, const struct lab_result *res, const char *path,
                        const char *png_name, int html)
{
    const struct lab_module *m = a->module;
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        return -1;
    }
    struct record r = { f, html };
    char title[512], cmd[4096];
    snprintf(title, sizeof title, "Experiment %s: %s", m->number, m->title);
    command_line(a, cmd, sizeof cmd);
    if (html) {
        fputs("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>", f);
        lab_html_text(f, title);
        fputs("</title>\n<style>body{font-family:sans-serif;max-width:60em;margin:auto}"
              "table{border-collapse:collapse} td,th{border:1px solid #999;padding:2px 6px}"
              "table.trace td{text-align:right;font-family:monospace}"
              "img{max-width:100%;image-rendering:pixelated}</style></head><body>\n<h1>", f);
        lab_html_text(f, title);
        fputs("</h1>\n<p>Name: ______________ &nbsp; Roll number: ________ &nbsp; Date: __________</p>\n", f);
    } else {
        fputs("# ", f);
        lab_md_text(f, title);
        fputs("\n\nName: ______________   Roll number: ________   Date: __________\n\n", f);
    }
    heading(&r, "Aim");
    paragraph(&r, m->aim);
    heading(&r, "Algorithm");
    paragraph(&r, m->method);
    heading(&r, "Inputs");
    inputs(&r, a);
    heading(&r, "Step table");
    if (res->trace.n == 0)
        paragraph(&r, "This experiment has no step table.");
    else
        lab_trace_write(&res->trace, f, html ? LAB_TRACE_HTML : LAB_TRACE_MARKDOWN);
    if (!html)
        fputc('\n', f);
    heading(&r, "Output");
    if (html) {
        fputs("<p><img src=\"", f);
        lab_html_text(f, png_name);
        fputs("\" alt=\"the output on the 640x480 screen\"></p>\n", f);
    } else {
        fputs("![the output on the 640x480 screen](", f);
        fputs(png_name, f);
        fputs(")\n\n", f);
    }
    questions(&r, "Pre-experiment questions", m->pre);
    questions(&r, "Post-experiment questions", m->post);
    heading(&r, "Result");
    char result[1024];
    snprintf(result, sizeof result, "The %s was carried out for the inputs above; the step table gives "
             "every step and the picture the output.", m->title);
    paragraph(&r, result);
    if (html) {
        fputs("<p><small>Made with <code>", f);
        lab_html_text(f, cmd);
        fputs("</code></small></p>\n</body></html>\n", f);
    } else
        fprintf(f, "<small>Made with `%s`</small>\n", cmd);
    if (fclose(f) != 0) {
        perror(path);
        return -1;
    }
    return 0;
}

static int report_flag(const char *opt, int *takes_value)
{
    *takes_value = !strcmp(opt, "--out");
    return *takes_value;
}

int cmd_report(int argc, char **argv)
{
    static const char usage_text[] =
        "usage: bgilab report EXPERIMENT [--PARAM VALUE ...] --out RECORD.html|RECORD.md\n"
        "  the lab record: aim, algorithm, inputs, the whole step table, the output\n"
        "  (RECORD.png beside the record), the pre- and post-experiment questions with\n"
        "  their answers. Parameters as for bgilab run EXPERIMENT (see its --help).\n";
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        fputs(usage_text, argc < 2 ? stderr : stdout);
        return argc < 2 ? EXIT_USAGE : 0;
    }
    const struct lab_module *m = lab_find(argv[1]);
    if (!m) {
        fprintf(stderr, "bgilab report: no experiment '%s' (see bgilab list)\n", argv[1]);
        return EXIT_USAGE;
    }
    const char *out = NULL;
    for (int i = 2; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            fputs(usage_text, stdout);
            return 0;
        }
        if (!strcmp(argv[i], "--out")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "bgilab report: --out needs a value: RECORD.html or RECORD.md\n");
                return EXIT_USAGE;
            }
            out = argv[++i];
        } else if (!strncmp(argv[i], "--", 2) && !strchr(argv[i], '='))
            i++;
    }
    if (!out) {
        fprintf(stderr, "bgilab report: --out RECORD.html or RECORD.md is needed\n");
        return EXIT_USAGE;
    }
    size_t n = strlen(out);
    int html = n > 5 && !strcmp(out + n - 5, ".html");
    int md = n > 3 && !strcmp(out + n - 3, ".md");
    if (!html && !md) {
        fprintf(stderr, "bgilab report: --out %s: the record is .html or .md\n", out);
        return EXIT_USAGE;
    }
    struct lab_args a;
    if (lab_args_defaults(m, &a) < 0)
        return 1;
    if (parse_params(&a, argc, argv, 2, report_flag) < 0)
        return EXIT_USAGE;
    struct lab_result r;
    if (lab_run(&a, &r) < 0) {
        fprintf(stderr, "bgilab report %s: %s\n", m->name, r.error);
        lab_result_free(&r);
        return EXIT_USAGE;
    }
    /* record.html -> record.png beside it; the record names it relatively. */
    char png[4096];
    snprintf(png, sizeof png, "%.*s.png", (int)(n - (html ? 5 : 3)), out);
    const char *slash = strrchr(png, '/');
    const char *png_name = slash ? slash + 1 : png;
    int rc = render_png(&a, &r, png) < 0 || write_record(&a, &r, out, png_name, html) < 0;
    lab_result_free(&r);
    if (rc == 0)
        printf("wrote %s and %s\n", out, png);
    return rc;
}
