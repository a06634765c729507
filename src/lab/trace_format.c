/*
 * trace_format.c - the step trace for lab records and spreadsheets.
 * Cells are written whole: a record a student hands in must show the very
 * values of the table, and a spreadsheet must be able to compute with them.
 */
#include <string.h>

#include "trace_format.h"

int lab_trace_format_named(const char *name)
{
    if (!strcmp(name, "text"))
        return LAB_TRACE_TEXT;
    if (!strcmp(name, "csv"))
        return LAB_TRACE_CSV;
    if (!strcmp(name, "markdown") || !strcmp(name, "md"))
        return LAB_TRACE_MARKDOWN;
    if (!strcmp(name, "html"))
        return LAB_TRACE_HTML;
    return -1;
}

void lab_html_text(FILE *f, const char *s)
{
    for (; *s; s++)
        switch (*s) {
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '&': fputs("&amp;", f); break;
        case '"': fputs("&quot;", f); break;
        default: fputc(*s, f);
        }
}

void lab_md_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (strchr("|*_`\\<[]#", *s))
            fputc('\\', f);
        fputc(*s, f);
    }
}

void lab_csv_cell(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n") && s[0] != ' ' && s[0] != '\0') {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

static int cells_of(const char *text)
{
    int n = 1;
    for (const char *s = text; *s; s++)
        n += *s == '|';
    return n;
}

/* One table line (header or row) with cells in the format's syntax. */
static void table_line(FILE *f, const struct lab_line *l, int ncols, enum lab_trace_format fmt)
{
    char cell[512];
    int header = l->kind == LAB_HEADER;
    if (fmt == LAB_TRACE_HTML)
        fputs("<tr>", f);
    for (int c = 0; c < ncols; c++) {
        if (!lab_trace_cell_of(l->text, c, cell, sizeof cell))
            cell[0] = '\0';
        switch (fmt) {
        case LAB_TRACE_CSV:
            if (c)
                fputc(',', f);
            lab_csv_cell(f, cell);
            break;
        case LAB_TRACE_MARKDOWN:
            fputs(c ? " " : "| ", f);
            lab_md_text(f, cell);
            fputs(" |", f);
            break;
        case LAB_TRACE_HTML:
            fputs(header ? "<th>" : "<td>", f);
            lab_html_text(f, cell);
            fputs(header ? "</th>" : "</td>", f);
            break;
        case LAB_TRACE_TEXT:
            break;
        }
    }
    fputs(fmt == LAB_TRACE_HTML ? "</tr>\n" : "\n", f);
    if (header && fmt == LAB_TRACE_MARKDOWN) {
        for (int c = 0; c < ncols; c++)
            fputs(c ? " ---: |" : "| ---: |", f);
        fputc('\n', f);
    }
}

void lab_trace_write(const struct lab_trace *t, FILE *f, enum lab_trace_format fmt)
{
    if (fmt == LAB_TRACE_TEXT) {
        lab_trace_print(t, f);
        return;
    }
    int ncols = 0, in_table = 0;
    for (int i = 0; i < t->n; i++) {
        const struct lab_line *l = &t->lines[i];
        if (l->kind != LAB_ROW && in_table) {
            fputs(fmt == LAB_TRACE_HTML ? "</table>\n" : fmt == LAB_TRACE_MARKDOWN ? "\n" : "", f);
            in_table = 0;
        }
        if (l->kind == LAB_NOTE) {
            if (fmt == LAB_TRACE_CSV) {
                lab_csv_cell(f, l->text);
                fputc('\n', f);
            } else if (fmt == LAB_TRACE_MARKDOWN) {
                lab_md_text(f, l->text);
                fputs("\n\n", f);
            } else {
                fputs("<p>", f);
                lab_html_text(f, l->text);
                fputs("</p>\n", f);
            }
            continue;
        }
        if (l->kind == LAB_HEADER) {
            ncols = cells_of(l->text);
            in_table = 1;
            if (fmt == LAB_TRACE_HTML)
                fputs("<table class=\"trace\">\n", f);
        } else if (!in_table) { /* rows without a header: a table of their own */
            ncols = cells_of(l->text);
            in_table = 1;
            if (fmt == LAB_TRACE_HTML)
                fputs("<table class=\"trace\">\n", f);
        }
        table_line(f, l, ncols, fmt);
    }
    if (in_table && fmt == LAB_TRACE_HTML)
        fputs("</table>\n", f);
}
