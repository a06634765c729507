/* trace_format.h - a step trace as CSV, Markdown or HTML (lab records,
 * spreadsheets), besides lab_trace_print's aligned text. Nothing is cut. */
#ifndef BAREBGI_LAB_TRACE_FORMAT_H
#define BAREBGI_LAB_TRACE_FORMAT_H

#include "lab.h"

enum lab_trace_format { LAB_TRACE_TEXT, LAB_TRACE_CSV, LAB_TRACE_MARKDOWN, LAB_TRACE_HTML };

/* lab_trace_format_named - "text", "csv", "markdown" (or "md"), "html"; -1 if none. */
int lab_trace_format_named(const char *name);
/* lab_trace_write - t in format fmt: CSV gives each table its header row and
 * each note a row of one cell; Markdown and HTML give notes as paragraphs
 * and tables as tables, numbers right-aligned. */
void lab_trace_write(const struct lab_trace *t, FILE *f, enum lab_trace_format fmt);
/* lab_html_text / lab_md_text - s escaped for HTML or a Markdown table cell. */
void lab_html_text(FILE *f, const char *s);
void lab_md_text(FILE *f, const char *s);
/* lab_csv_cell - s as one CSV cell (quoted when it must be, or is empty). */
void lab_csv_cell(FILE *f, const char *s);

#endif
