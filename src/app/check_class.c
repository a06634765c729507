/*
 * check_class.c - compiling students' sources, checking one program with
 * its verdict line, and a whole class directory with CSV and HTML reports.
 */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app.h"
#include "check.h"
#include "trace_format.h"

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n > k && !strcmp(s + n - k, suffix);
}

static int is_source(const char *name)
{
    return ends_with(name, ".c") || ends_with(name, ".cpp") || ends_with(name, ".C") ||
           ends_with(name, ".cc");
}

static int on_path(const char *prog)
{
    const char *path = getenv("PATH");
    char dir[4096];
    while (path && *path) {
        size_t n = strcspn(path, ":");
        snprintf(dir, sizeof dir, "%.*s/%s", (int)n, path, prog);
        if (access(dir, X_OK) == 0)
            return 1;
        path += n + (path[n] == ':');
    }
    return 0;
}

/* 'text' for the shell, with ' written as '\''. */
static size_t shell_quote(const char *text, char *out, size_t len)
{
    size_t w = 0;
    if (len < 3)
        return 0;
    out[w++] = '\'';
    for (const char *s = text; *s && w + 6 < len; s++) {
        if (*s == '\'') {
            memcpy(out + w, "'\\''", 4);
            w += 4;
        } else
            out[w++] = *s;
    }
    out[w++] = '\'';
    out[w] = '\0';
    return w;
}

/* The bgicc that belongs with this bgilab: beside it when installed, in
 * the build tree's src/bgicc/ when run from there (a teacher trying the
 * README's first command has nothing installed); "" when neither exists. */
static const char *own_bgicc(char *buf, size_t len)
{
    char self[4096];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0)
        return "";
    self[n] = '\0';
    char *slash = strrchr(self, '/');
    if (!slash)
        return "";
    *slash = '\0';
    static const char *const near[] = {"/bgicc", "/../bgicc/bgicc"};
    for (size_t i = 0; i < sizeof near / sizeof near[0]; i++) {
        char path[4200];
        snprintf(path, sizeof path, "%s%s", self, near[i]);
        if (access(path, X_OK) == 0) {
            snprintf(buf, len, "%s", path);
            return buf;
        }
    }
    return "";
}

static size_t shell_quote(const char *text, char *out, size_t len);

int check_compile(const char *src, const char *out, const char *cc, char *err, size_t len)
{
    char mine[4200], quoted[8500], own_cc[8600];
    if (!cc && own_bgicc(mine, sizeof mine)[0] && shell_quote(mine, quoted, sizeof quoted)) {
        snprintf(own_cc, sizeof own_cc, "%s {src} -o {out}", quoted);
        cc = own_cc;
    }
    if (!cc) {
        if (on_path("bgicc"))
            cc = "bgicc {src} -o {out}";
        else if (ends_with(src, ".c"))
            cc = "cc {src} -o {out} $(pkg-config --cflags --libs barebgi) -lm";
        else
            cc = "c++ {src} -o {out} $(pkg-config --cflags --libs barebgi) -lm";
    }
    char cmd[8192];
    size_t w = 0;
    for (const char *s = cc; *s && w + 1 < sizeof cmd; s++) {
        const char *val = !strncmp(s, "{src}", 5) ? src : !strncmp(s, "{out}", 5) ? out : NULL;
        if (val) {
            w += shell_quote(val, cmd + w, sizeof cmd - w);
            s += 4;
        } else
            cmd[w++] = *s;
    }
    snprintf(cmd + w, sizeof cmd - w, " 2>&1");
    fflush(NULL);
    FILE *p = popen(cmd, "r");
    if (!p) {
        snprintf(err, len, "cannot run the compiler: %s", strerror(errno));
        return -1;
    }
    char line[512], first[512] = "";
    while (fgets(line, sizeof line, p))
        if (!first[0] && strstr(line, "error"))
            snprintf(first, sizeof first, "%s", line);
    int st = pclose(p);
    if (st != 0 || access(out, X_OK) < 0) {
        first[strcspn(first, "\n")] = '\0';
        snprintf(err, len, "it does not compile: %s", first[0] ? first : "the compiler failed");
        return -1;
    }
    return 0;
}

void check_remove_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    char path[4400];
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        unlink(path);
    }
    closedir(d);
    rmdir(dir);
}

/* The program to run: prog itself, or prog compiled into the work dir. */
static int prepare(const char *prog, const char *cc, const char *workdir, char *exe, size_t len,
                   char *err, size_t errlen)
{
    if (!is_source(prog)) {
        snprintf(exe, len, "%s%s", strchr(prog, '/') ? "" : "./", prog);
        if (access(exe, X_OK) < 0) {
            snprintf(err, errlen, "%s is not an executable (nor a .c/.cpp source)", prog);
            return -1;
        }
        return 0;
    }
    snprintf(exe, len, "%s/program", workdir);
    unlink(exe);
    return check_compile(prog, exe, cc, err, errlen);
}

int check_one(const struct check_spec *spec, const struct lab_args *a, int user_set,
              const char *prog, const char *cc, const struct check_opts *o)
{
    char exe[4200], err[600];
    char in[128];
    check_order_text(o->input ? o->input : spec->input, in, sizeof in);
    printf("bgilab check %s %s (input: %s%s%s)\n", spec->module, prog, in, o->input ? "" : ", ",
           o->input ? "" : check_spec_order(spec));
    if (prepare(prog, cc, o->workdir, exe, sizeof exe, err, sizeof err) < 0) {
        printf("WRONG: %s\n", err);
        return 1;
    }
    struct check_verdict v;
    int rc = check_program(spec, a, user_set, exe, o, &v);
    if (rc < 0)
        return 1;
    const char *hint = o->out ? "" : " (--out FILE.png marks the differences)";
    if (rc == 0 && v.cases == 1)
        printf("RIGHT: %s on these inputs\n", spec->module);
    else if (rc == 0)
        printf("RIGHT: %s on all %d input sets\n", spec->module, v.cases);
    else if (v.cases == 1)
        printf("WRONG on these inputs%s\n", hint);
    else
        printf("WRONG: %d of %d input sets%s\n", v.cases - v.passed, v.cases, hint);
    if (o->out)
        printf("wrote %s\n", o->out);
    return rc;
}

static int copy_file(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb"), *out = in ? fopen(to, "wb") : NULL;
    int ok = in && out;
    char buf[65536];
    size_t n;
    while (ok && (n = fread(buf, 1, sizeof buf, in)) > 0)
        ok = fwrite(buf, 1, n, out) == n;
    if (in)
        fclose(in);
    if (out && fclose(out) != 0)
        ok = 0;
    return ok ? 0 : -1;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The entries of dir worth checking, sorted: sources and executables. */
static int list_programs(const char *dir, char ***names)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0, cap = 0;
    *names = NULL;
    struct dirent *e;
    while ((e = readdir(d))) {
        char path[4400];
        struct stat st;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (e->d_name[0] == '.' || stat(path, &st) < 0 || !S_ISREG(st.st_mode))
            continue;
        if (!is_source(e->d_name) && access(path, X_OK) < 0)
            continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 32;
            char **more = realloc(*names, sizeof *more * (size_t)cap);
            if (!more)
                break;
            *names = more;
        }
        (*names)[n++] = strdup(e->d_name);
    }
    closedir(d);
    if (n)
        qsort(*names, (size_t)n, sizeof **names, by_name);
    return n;
}

int check_class(const struct check_spec *spec, const char *dir, const char *cc,
                const char *report_dir, const struct check_opts *o)
{
    char **names;
    int n = list_programs(dir, &names);
    if (n < 0) {
        fprintf(stderr, "bgilab check: cannot read %s: %s\n", dir, strerror(errno));
        return EXIT_USAGE;
    }
    if (n == 0) {
        fprintf(stderr, "bgilab check: no *.c, *.cpp or executable in %s\n", dir);
        free(names);
        return EXIT_USAGE;
    }
    if (mkdir(report_dir, 0777) < 0 && errno != EEXIST) {
        fprintf(stderr, "bgilab check: cannot create %s: %s\n", report_dir, strerror(errno));
        return 1;
    }
    char path[4400];
    snprintf(path, sizeof path, "%s/class.csv", report_dir);
    FILE *csv = fopen(path, "w");
    snprintf(path, sizeof path, "%s/class.html", report_dir);
    FILE *html = csv ? fopen(path, "w") : NULL;
    if (!html) {
        fprintf(stderr, "bgilab check: cannot write %s: %s\n", path, strerror(errno));
        if (csv)
            fclose(csv);
        return 1;
    }
    fputs("program,verdict,right,input sets,first reason\n", csv);
    fprintf(html, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>bgilab check %s"
                  "</title>\n<style>body{font-family:sans-serif} td{vertical-align:top;padding:4px 8px}"
                  " .RIGHT{color:#070} .WRONG{color:#b00} img{image-rendering:pixelated}</style>"
                  "</head><body>\n<h1>bgilab check %s: %s</h1>\n<table>\n<tr><th>program</th>"
                  "<th>verdict</th><th>picture</th><th>differences</th><th>reason</th></tr>\n",
            spec->module, spec->module, dir);
    int wrong = 0;
    for (int i = 0; i < n; i++) {
        char src[4400], exe[4400], err[600], diff[4400], shot[4400];
        snprintf(src, sizeof src, "%s/%s", dir, names[i]);
        snprintf(diff, sizeof diff, "%s/%s-diff.png", report_dir, names[i]);
        snprintf(shot, sizeof shot, "%s/%s.png", report_dir, names[i]);
        struct check_opts po = *o;
        po.quiet = 1;
        po.out = diff;
        struct check_verdict v = { 0 };
        int rc;
        unlink(diff);
        unlink(shot);
        if (prepare(src, cc, o->workdir, exe, sizeof exe, err, sizeof err) < 0) {
            rc = 1;
            snprintf(v.first_reason, sizeof v.first_reason, "%.399s", err);
        } else {
            rc = check_program(spec, NULL, 0, exe, &po, &v);
            if (rc < 0) {
                rc = 1;
                snprintf(v.first_reason, sizeof v.first_reason, "could not be checked");
            }
            if (v.shot[0] && copy_file(v.shot, shot) < 0)
                fprintf(stderr, "bgilab check: cannot write %s\n", shot);
        }
        const char *verdict = rc == 0 ? "RIGHT" : "WRONG";
        wrong += rc != 0;
        printf("%-24s %s %d/%d%s%s\n", names[i], verdict, v.passed, v.cases,
               v.first_reason[0] ? "  " : "", v.first_reason);
        lab_csv_cell(csv, names[i]);
        fprintf(csv, ",%s,%d,%d,", verdict, v.passed, v.cases);
        lab_csv_cell(csv, v.first_reason);
        fputc('\n', csv);
        fputs("<tr><td>", html);
        lab_html_text(html, names[i]);
        fprintf(html, "</td><td class=\"%s\">%s %d/%d</td><td>", verdict, verdict, v.passed, v.cases);
        if (access(shot, R_OK) == 0) {
            fprintf(html, "<img src=\"%s.png\" width=\"160\" alt=\"its picture\">", names[i]);
        }
        fputs("</td><td>", html);
        if (access(diff, R_OK) == 0)
            fprintf(html, "<img src=\"%s-diff.png\" width=\"160\" alt=\"differences\">", names[i]);
        fputs("</td><td>", html);
        lab_html_text(html, v.first_reason);
        fputs("</td></tr>\n", html);
        free(names[i]);
    }
    free(names);
    fprintf(html, "</table>\n<p>%d of %d programs right.</p>\n</body></html>\n", n - wrong, n);
    int bad = fclose(csv) != 0;
    bad |= fclose(html) != 0;
    printf("%d of %d programs right; wrote %s/class.csv and %s/class.html\n", n - wrong, n, report_dir,
           report_dir);
    if (bad) {
        fprintf(stderr, "bgilab check: cannot write the reports in %s\n", report_dir);
        return 1;
    }
    return wrong ? 1 : 0;
}
