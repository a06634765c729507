/*
 * trace.c - the step trace: tables and notes, kept as text so that the
 * command line, the kiosk's step table and the tests all read the same rows.
 */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "lab.h"

static void add_line(struct lab_trace *t, enum lab_line_kind kind, const char *fmt, va_list ap)
{
    char buf[1024];
    vsnprintf(buf, sizeof buf, fmt, ap);
    if (t->n == t->cap) {
        int cap = t->cap ? 2 * t->cap : 64;
        struct lab_line *l = realloc(t->lines, (size_t)cap * sizeof *l);
        if (!l)
            return; /* out of memory: the trace is shorter, nothing breaks */
        t->lines = l;
        t->cap = cap;
    }
    char *text = strdup(buf);
    if (!text)
        return;
    t->lines[t->n].kind = kind;
    t->lines[t->n].text = text;
    t->lines[t->n].step = t->explicit_steps ? t->cur_step : kind == LAB_ROW ? t->rows : -1;
    t->rows += kind == LAB_ROW;
    t->n++;
}

static void add(struct lab_trace *t, enum lab_line_kind kind, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    add_line(t, kind, fmt, ap);
    va_end(ap);
}

void lab_trace_header(struct lab_trace *t, const char *cells)
{
    add(t, LAB_HEADER, "%s", cells);
}

void lab_trace_row(struct lab_trace *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    add_line(t, LAB_ROW, fmt, ap);
    va_end(ap);
}

void lab_trace_note(struct lab_trace *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    add_line(t, LAB_NOTE, fmt, ap);
    va_end(ap);
}

void lab_trace_set_step(struct lab_trace *t, int k)
{
    t->explicit_steps = 1;
    t->cur_step = k < -1 ? -1 : k;
}

int lab_trace_steps(const struct lab_trace *t)
{
    int n = 0;
    for (int i = 0; i < t->n; i++)
        if (t->lines[i].step + 1 > n)
            n = t->lines[i].step + 1;
    return n;
}

int lab_trace_text_column(const struct lab_trace *t, int header, int col)
{
    /* Words in most of its cells (a column of numbers with one "boundary
     * drawn" stays a column of numbers). */
    char cell[256];
    int words = 0, cells = 0;
    for (int i = header + 1; i < t->n && t->lines[i].kind == LAB_ROW; i++)
        if (lab_trace_cell_of(t->lines[i].text, col, cell, sizeof cell)) {
            cells++;
            for (const char *c = cell; *c; c++)
                if (isalpha((unsigned char)*c)) {
                    words++;
                    break;
                }
        }
    return 2 * words > cells;
}

int lab_trace_rows(const struct lab_trace *t)
{
    int n = 0;
    for (int i = 0; i < t->n; i++)
        n += t->lines[i].kind == LAB_ROW;
    return n;
}

/* Cell col of a '|'-separated line, blanks trimmed. */
const char *lab_trace_cell_of(const char *text, int col, char *buf, size_t len)
{
    const char *s = text;
    for (int c = 0; c < col; c++) {
        s = strchr(s, '|');
        if (!s)
            return NULL;
        s++;
    }
    while (*s == ' ')
        s++;
    size_t n = strcspn(s, "|");
    while (n > 0 && s[n - 1] == ' ')
        n--;
    if (len == 0)
        return NULL;
    if (n >= len)
        n = len - 1;
    memcpy(buf, s, n);
    buf[n] = '\0';
    return buf;
}

const char *lab_trace_cell(const struct lab_trace *t, int row, int col, char *buf, size_t len)
{
    for (int i = 0; i < t->n; i++)
        if (t->lines[i].kind == LAB_ROW && row-- == 0)
            return lab_trace_cell_of(t->lines[i].text, col, buf, len);
    return NULL;
}

static int count_cells(const char *text)
{
    int n = 1;
    for (const char *s = text; *s; s++)
        n += *s == '|';
    return n;
}

#define MAX_COLS 16

/* Prints lines [from, to) (one header and its rows) with aligned columns. */
static void print_table(const struct lab_trace *t, int from, int to, FILE *f)
{
    int width[MAX_COLS] = { 0 };
    int ncols = 0;
    char cell[256];
    for (int i = from; i < to; i++) {
        int n = count_cells(t->lines[i].text);
        if (n > MAX_COLS)
            n = MAX_COLS;
        if (n > ncols)
            ncols = n;
        for (int c = 0; c < n; c++) {
            lab_trace_cell_of(t->lines[i].text, c, cell, sizeof cell);
            int w = (int)strlen(cell);
            if (w > width[c])
                width[c] = w;
        }
    }
    for (int i = from; i < to; i++) {
        int n = count_cells(t->lines[i].text);
        if (n > MAX_COLS)
            n = MAX_COLS;
        for (int c = 0; c < n; c++) {
            lab_trace_cell_of(t->lines[i].text, c, cell, sizeof cell);
            /* Words (source code, decisions) read left-aligned, numbers right. */
            int left = t->lines[from].kind == LAB_HEADER && lab_trace_text_column(t, from, c);
            int w = left ? (c == n - 1 ? 0 : -width[c]) : width[c]; /* no trailing blanks */
            fprintf(f, "%s%*s", c ? " | " : "", w, cell);
        }
        fputc('\n', f);
        if (t->lines[i].kind == LAB_HEADER) {
            for (int c = 0; c < ncols; c++) {
                if (c)
                    fputs("-+-", f);
                for (int k = 0; k < width[c]; k++)
                    fputc('-', f);
            }
            fputc('\n', f);
        }
    }
}

void lab_trace_print(const struct lab_trace *t, FILE *f)
{
    int i = 0;
    while (i < t->n) {
        if (t->lines[i].kind == LAB_NOTE) {
            fprintf(f, "%s\n", t->lines[i].text);
            i++;
            continue;
        }
        int j = i + 1;
        while (j < t->n && t->lines[j].kind == LAB_ROW)
            j++;
        print_table(t, i, j, f);
        i = j;
    }
}
