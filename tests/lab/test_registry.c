/*
 * test_registry.c - every module: defaults valid, compute succeeds on them,
 * descriptions present; parameter parsing and its messages.
 */
#include "check.h"

int main(void)
{
    CHECK(lab_module_count() >= 19);
    for (int i = 0; i < lab_module_count(); i++) {
        const struct lab_module *m = lab_module_at(i);
        CHECK(m->name && m->number && m->title && m->aim && m->method && m->compute && m->draw);
        CHECK_MSG(lab_find(m->name) == m, "%s: name not unique", m->name);
        CHECK_MSG(lab_find(m->number) == m, "%s: number %s not unique", m->name, m->number);
        CHECK(m->pre && m->pre[0].q && m->pre[0].a);
        CHECK(m->post && m->post[0].q && m->post[0].a);
        CHECK(m->nparams <= LAB_MAX_PARAMS);
        struct lab_args a;
        CHECK_MSG(lab_args_defaults(m, &a) == 0, "%s: bad default", m->name);
        struct lab_result r;
        CHECK_MSG(lab_run(&a, &r) == 0, "%s: default scene fails: %s", m->name, r.error);
        CHECK_MSG(r.trace.n > 0, "%s: no trace", m->name);
        if (m->compare_with)
            CHECK_MSG(lab_find(m->compare_with) != NULL, "%s: compare_with %s", m->name, m->compare_with);
        lab_result_free(&r);
    }
    /* Every manual experiment 1..13 is there. */
    for (int e = 1; e <= 13; e++) {
        char num[8];
        snprintf(num, sizeof num, "%d", e);
        CHECK_MSG(lab_find(num) != NULL, "experiment %d missing", e);
    }

    /* Parsing and messages. */
    struct lab_args a;
    char err[256];
    CHECK(lab_args_defaults(lab_find("dda-line"), &a) == 0);
    CHECK(lab_args_set(&a, "x1", "12", err, sizeof err) == 0 && lab_int(&a, "x1") == 12);
    CHECK(lab_args_set(&a, "x1", "abc", err, sizeof err) < 0 && strstr(err, "not an integer"));
    CHECK(lab_args_set(&a, "x1", "1.5", err, sizeof err) < 0 && strstr(err, "not an integer"));
    CHECK(lab_args_set(&a, "x1", "99999", err, sizeof err) < 0 && strstr(err, "out of range"));
    CHECK(lab_args_set(&a, "x1", "", err, sizeof err) < 0);
    CHECK(lab_args_set(&a, "nope", "1", err, sizeof err) < 0 && strstr(err, "has no parameter --nope"));
    CHECK(lab_int(&a, "x1") == 12); /* failures change nothing */
    CHECK(lab_args_defaults(lab_find("transform2d"), &a) == 0);
    CHECK(lab_args_set(&a, "op", "rotate", err, sizeof err) == 0 && !strcmp(lab_choice_word(&a, "op"), "rotate"));
    CHECK(lab_args_set(&a, "op", "spin", err, sizeof err) < 0 && strstr(err, "not one of"));
    CHECK(lab_args_set(&a, "angle", "nan", err, sizeof err) < 0);
    CHECK(lab_args_set(&a, "angle", "1e400", err, sizeof err) < 0);
    CHECK(lab_args_set(&a, "points", "1,2 3", err, sizeof err) < 0 && strstr(err, "odd number"));
    CHECK(lab_args_set(&a, "points", "1,2;3,4 5,6", err, sizeof err) == 0);
    const double *xy;
    CHECK(lab_points(&a, "points", &xy) == 3 && xy[4] == 5 && xy[5] == 6);
    char many[4096] = "";
    for (int i = 0; i < LAB_MAX_POINTS + 1; i++)
        strcat(many, "1,1 ");
    CHECK(lab_args_set(&a, "points", many, err, sizeof err) < 0);
    CHECK(lab_args_set(&a, "points", "1,x", err, sizeof err) < 0 && strstr(err, "not a number"));
    /* LAB_FILE: checked when set; "" is none. */
    CHECK(lab_args_defaults(lab_find("image-ops"), &a) == 0 && !strcmp(lab_text(&a, "file"), ""));
    CHECK(lab_args_set(&a, "file", "/nonexistent/x.png", err, sizeof err) < 0 &&
          strstr(err, "--file: cannot read '/nonexistent/x.png': No such file or directory"));
    CHECK(lab_args_set(&a, "file", "/", err, sizeof err) < 0 && strstr(err, "is a directory, not a file to read"));
    CHECK(lab_args_set(&a, "file", "/proc/self/exe", err, sizeof err) == 0 && !strcmp(lab_text(&a, "file"), "/proc/self/exe"));
    char fbuf[LAB_MAX_TEXT];
    for (int i = 0; i < lab_find("image-ops")->nparams; i++)
        if (lab_find("image-ops")->params[i].type == LAB_FILE) {
            lab_args_format(&a, i, fbuf, sizeof fbuf);
            CHECK(!strcmp(fbuf, "/proc/self/exe"));
        }
    memset(fbuf, 'x', sizeof fbuf - 1);
    fbuf[sizeof fbuf - 1] = '\0';
    CHECK(lab_args_set(&a, "file", fbuf, err, sizeof err) < 0 && strstr(err, "too long"));
    CHECK(!strcmp(lab_text(&a, "file"), "/proc/self/exe")); /* failures change nothing */
    CHECK(lab_args_set(&a, "file", "", err, sizeof err) == 0 && !strcmp(lab_text(&a, "file"), ""));
    CHECK(lab_args_defaults(lab_find("transform2d"), &a) == 0);
    CHECK(lab_args_set(&a, "points", "1,2;3,4 5,6", err, sizeof err) == 0);
    char buf[64];
    lab_args_format(&a, 1, buf, sizeof buf);
    CHECK(!strcmp(buf, "1,2 3,4 5,6"));
    /* The trace printer aligns columns. */
    struct lab_result r;
    CHECK(run_module(&r, "dda-line", NULL) == 0);
    char *out = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&out, &len);
    lab_trace_print(&r.trace, f);
    fclose(f);
    CHECK(strstr(out, "k |     x |     y | plot x | plot y") != NULL);
    CHECK(strstr(out, "6 | 6.000 | 6.000 |      6 |      6") != NULL);
    free(out);
    lab_result_free(&r);
    /* Help text: no claims the lab showed wrong, the README's build command. */
    static const char *const wrong[] = { "almost always", "rarely differ", "through 4D", "-lbarebgi",
                                         "pixel nearest the curve", NULL };
    for (int i = 0; i < lab_module_count(); i++) {
        const struct lab_module *m = lab_module_at(i);
        const struct lab_qa *lists[2] = { m->pre, m->post };
        for (int w = 0; wrong[w]; w++) {
            CHECK_MSG(!strstr(m->aim, wrong[w]) && !strstr(m->method, wrong[w]), "%s: '%s'", m->name, wrong[w]);
            for (int l = 0; l < 2; l++)
                for (int q = 0; lists[l] && lists[l][q].q; q++)
                    CHECK_MSG(!strstr(lists[l][q].a, wrong[w]), "%s: '%s' in '%s'", m->name, wrong[w],
                              lists[l][q].a);
        }
    }
    CHECK(strstr(lab_find("bresenham-circle")->pre[0].a, "d = 2p + 1") != NULL);
    CHECK(strstr(lab_find("midpoint-circle")->pre[0].a, "d = 2p + 1") != NULL);
    CHECK(strstr(lab_find("bresenham-ellipse")->pre[0].a, "82 of the 400") != NULL);
    CHECK(strstr(lab_find("figures")->post[1].a, "pkg-config --cflags --libs barebgi") != NULL);
    /* the one command the README gives students, in the answers that say how to build */
    CHECK(strstr(lab_find("figures")->post[1].a, "bgicc -r hut.c") != NULL);
    CHECK(strstr(lab_find("line-slope")->post[0].a, "bgicc -r prog.c") != NULL);
    return check_done("test_registry");
}
