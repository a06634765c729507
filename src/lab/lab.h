/*
 * lab.h - the interface of one lab experiment ("module") of bgilab.
 *
 * A module is one `const struct lab_module` with:
 *   - its description (name for the command line, the manual's number, title,
 *     aim, method, short answers to the manual's questions),
 *   - its parameters (name, type, range, default; parsed and validated here,
 *     not in the module),
 *   - compute(): the algorithm itself, pure C, no graphics: it fills a
 *     struct lab_result with the step trace (the table a student writes by
 *     hand) and, for raster algorithms, the pixels in the order they are
 *     chosen plus the ideal curve they approximate,
 *   - draw(): the scene on the current graphics.h context (640x480, 16
 *     colours), drawn from the result.
 *
 * Adding a module (e.g. in src/lab/extras/):
 *   1. write src/lab/extras/NAME.c defining
 *        const struct lab_module lab_module_NAME = { ... };
 *   2. add 'NAME.c' to src/lab/extras/meson.build,
 *   3. add LAB_MODULE(NAME) to src/lab/registry.def (the order there is the
 *      order of `bgilab list` and of the kiosk menu).
 *   tests/lab/test_registry.c then checks its parameters and defaults, and the
 *   gallery renders its default scene.
 *
 * Conventions: coordinates of pixels and scenes are the screen's (x right,
 * y down, as the manual's programs use them) unless a module says otherwise;
 * the pixel-grid view draws y upwards, like the textbook figures. Nothing
 * here exits or prints except lab_trace_print.
 */
#ifndef BAREBGI_LAB_H
#define BAREBGI_LAB_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

#define LAB_MAX_PARAMS 16
#define LAB_MAX_POINTS 64 /* vertices in one LAB_POINTS parameter */
#define LAB_MAX_TEXT 1024 /* bytes in one LAB_FILE value, with its '\0' */

/* ---- parameters ---- */
enum lab_type {
    LAB_INT,    /* integer in [min, max] */
    LAB_REAL,   /* real number in [min, max] */
    LAB_CHOICE, /* one word of `choices` ("translate|rotate|scale") */
    LAB_POINTS, /* "x,y x,y ..." (commas, spaces or ';'), each coordinate in [min, max],
                   between min_points and max_points vertices */
    LAB_FILE    /* the path of a file that can be opened for reading (checked when
                   set: missing or unreadable is an error), or "" for none; min and
                   max unused. The module opens it itself in compute(). */
};

struct lab_param {
    const char *name;    /* the option: --NAME VALUE; [a-z0-9-] */
    enum lab_type type;
    double min, max;     /* LAB_INT, LAB_REAL, LAB_POINTS: inclusive range */
    const char *def;     /* default, written as the user types it */
    const char *choices; /* LAB_CHOICE only: words separated by '|' */
    const char *help;    /* one line for --help and the kiosk form */
    int min_points, max_points; /* LAB_POINTS only (0, 0 means 1..LAB_MAX_POINTS) */
};

/* One parsed value; which field is meaningful depends on the parameter's type. */
struct lab_value {
    double num;   /* LAB_INT (integral value), LAB_REAL */
    int choice;   /* LAB_CHOICE: index into the words of choices */
    int npoints;  /* LAB_POINTS */
    double xy[2 * LAB_MAX_POINTS];
    char text[LAB_MAX_TEXT]; /* LAB_FILE */
};

struct lab_module;

/* The values of all parameters of one module (v[i] belongs to params[i]). */
struct lab_args {
    const struct lab_module *module;
    struct lab_value v[LAB_MAX_PARAMS];
    unsigned given; /* bit i: v[i] was set after the defaults (by the user) */
};

/* Accessors by name (a name the module does not have is a programming error:
 * logged as "BUG:" and 0 / NULL returned). */
int lab_int(const struct lab_args *a, const char *name);
double lab_real(const struct lab_args *a, const char *name);
int lab_choice(const struct lab_args *a, const char *name);
const char *lab_choice_word(const struct lab_args *a, const char *name); /* static string */
/* lab_points - number of vertices; *xy points at x0,y0,x1,y1,... */
int lab_points(const struct lab_args *a, const char *name, const double **xy);
/* lab_given - was parameter name set by the user, not left at its default? */
int lab_given(const struct lab_args *a, const char *name);
/* lab_text - a LAB_FILE value ("" for none; points into a). */
const char *lab_text(const struct lab_args *a, const char *name);

/* lab_param_index - the index in m->params of the parameter called name,
 * or -1 when m has none. */
int lab_param_index(const struct lab_module *m, const char *name);
/* lab_args_defaults - every parameter at its default. Returns 0, or -1 if a
 * default itself is invalid (a bug in the module; tests check this). */
int lab_args_defaults(const struct lab_module *m, struct lab_args *a);
/* lab_args_set - parses text as the value of parameter name. Returns 0, or -1
 * with a one-line message in err, e.g.
 *   "--x1: 'abc' is not an integer (expected -10000..10000)". */
int lab_args_set(struct lab_args *a, const char *name, const char *text, char *err, size_t errlen);
/* lab_args_format - the current value of parameter i as text (for forms). */
void lab_args_format(const struct lab_args *a, int i, char *buf, size_t len);

/* ---- step trace: tables and notes, in the order they were written ---- */
enum lab_line_kind { LAB_HEADER, LAB_ROW, LAB_NOTE };
struct lab_line {
    enum lab_line_kind kind;
    char *text; /* LAB_HEADER / LAB_ROW: cells separated by '|'; LAB_NOTE: free text */
    int step;   /* the step of the views this line belongs to, -1: set-up, shown always */
};
struct lab_trace {
    int n, cap;
    struct lab_line *lines;
    int rows;           /* LAB_ROW lines so far */
    int explicit_steps; /* lab_trace_set_step was called */
    int cur_step;       /* the step of the lines written from now on (explicit_steps) */
};
/* lab_trace_header - starts a table: "k|x|y|p". */
void lab_trace_header(struct lab_trace *t, const char *cells);
/* lab_trace_row - one row of the current table, printf-style, cells separated by '|'. */
void lab_trace_row(struct lab_trace *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* lab_trace_note - a line of text (a matrix row, "trivially accepted", ...). */
void lab_trace_note(struct lab_trace *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* lab_trace_set_step - the lines written from now on belong to step k of the
 * views (-1: to none; they are set-up, shown at every step). Without it, the
 * k-th LAB_ROW is step k and notes and headers belong to no step. */
void lab_trace_set_step(struct lab_trace *t, int k);
/* lab_trace_steps - highest step of any line + 1 (0: no steps). */
int lab_trace_steps(const struct lab_trace *t);
/* lab_trace_text_column - column col of the table whose header is line
 * header holds words (most cells below the header have a letter): such columns
 * are aligned left, numbers right. */
int lab_trace_text_column(const struct lab_trace *t, int header, int col);
/* lab_trace_rows - how many LAB_ROW lines; lab_trace_cell - cell col of the
 * row-th LAB_ROW line (0-based) copied into buf; returns buf, or NULL. */
int lab_trace_rows(const struct lab_trace *t);
const char *lab_trace_cell(const struct lab_trace *t, int row, int col, char *buf, size_t len);
/* lab_trace_cell_of - the same for one line's text. */
const char *lab_trace_cell_of(const char *text, int col, char *buf, size_t len);
/* lab_trace_print - tables with aligned columns, notes as they are. */
void lab_trace_print(const struct lab_trace *t, FILE *f);

/* ---- pixels chosen by a raster algorithm, and the ideal curve ---- */
struct lab_pixel {
    int x, y;
    int step;  /* the trace row (0-based) that chose this pixel */
    int color; /* colour index the scene plots it in */
};
struct lab_pixels {
    int n, cap;
    struct lab_pixel *p;
};
/* lab_plot - appends a pixel (the grid view and tests read them in this order). */
void lab_plot(struct lab_pixels *px, int x, int y, int step, int color);

enum lab_shape_kind { LAB_SHAPE_NONE, LAB_SHAPE_LINE, LAB_SHAPE_ELLIPSE, LAB_SHAPE_POLYGON };
struct lab_shape {
    enum lab_shape_kind kind;
    double x1, y1, x2, y2; /* LAB_SHAPE_LINE: from (x1,y1) to (x2,y2) */
    double cx, cy, rx, ry; /* LAB_SHAPE_ELLIPSE (a circle has rx == ry) */
    int n;                 /* LAB_SHAPE_POLYGON: n vertices xy (closed) */
    double xy[2 * LAB_MAX_POINTS];
};

/* ---- what compute() produces ---- */
struct lab_result {
    struct lab_trace trace;
    struct lab_pixels pixels; /* empty unless a raster algorithm */
    struct lab_shape ideal;   /* what the pixels approximate (grid view, tests) */
    int extent_set;           /* the grid view shows at least x0..x1, y0..y1 (a fill's canvas) */
    int extent_x0, extent_y0, extent_x1, extent_y1;
    char error[256];          /* compute() returning -1 says why here */
    void *data;               /* the module's own results for draw() */
    void (*free_data)(void *data);
};
void lab_result_init(struct lab_result *r);
void lab_result_free(struct lab_result *r);
/* lab_fail - formats r->error and returns -1 (for "return lab_fail(r, ...)"). */
int lab_fail(struct lab_result *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* ---- the module ---- */
struct lab_qa {
    const char *q, *a;
};

struct lab_module {
    const char *name;   /* command-line name: "dda-line" */
    const char *number; /* the manual's experiment number ("2", "8.1"), or "S" and the item of
                           the syllabus appendix ("S1" DDA circle, "S9" colour models); unique */
    const char *title;  /* "DDA line" */
    const char *aim;    /* one or two sentences */
    const char *method; /* the method in a few lines, our words */
    const struct lab_qa *pre, *post; /* questions and short answers, ended by {NULL, NULL} */
    const struct lab_param *params;
    int nparams;
    /* compute - runs the algorithm on a (already validated one by one); checks
     * what involves several parameters (e.g. xmin < xmax); fills r. 0 or lab_fail(). */
    int (*compute)(const struct lab_args *a, struct lab_result *r);
    /* draw - the scene on the current graphics context (after initgraph,
     * cleared); must not wait for keys. */
    void (*draw)(const struct lab_args *a, const struct lab_result *r);
    /* compare_with - optional: the module the compare view overlays by default
     * (same parameter names for the shared ones), e.g. "bresenham-line". */
    const char *compare_with;
    /* play - optional interactive or animated run (kiosk, `bgilab run --play`):
     * may use getch()/kbhit()/delay(); returns when the user presses Esc.
     * NULL: draw() and wait for a key. */
    void (*play)(const struct lab_args *a, const struct lab_result *r);
    /* draw_step - optional, for modules that are not raster algorithms: the
     * scene at step k (0 .. lab_steps() - 1; the last one is draw()'s scene),
     * the trace lines of step k (lab_trace_set_step) highlighted. A raster
     * module steps through its pixels in the grid view instead; a module
     * with neither has nothing to step, and `--step` says so. */
    void (*draw_step)(const struct lab_args *a, const struct lab_result *r, int k);
};

/* lab_steps - how many steps m's result r can be shown at (0: nothing to step). */
int lab_steps(const struct lab_module *m, const struct lab_result *r);

/* ---- registry (src/lab/registry.def) ---- */
int lab_module_count(void);
const struct lab_module *lab_module_at(int i);
const struct lab_module *lab_find(const char *name); /* by name or number; NULL if none */

/* lab_run - defaults already in a; runs compute into r (initialised here). */
int lab_run(const struct lab_args *a, struct lab_result *r);

/* ---- helpers for draw() ---- */
/* lab_caption - the title bar every scene has (number and title, top left). */
void lab_caption(const struct lab_module *m);
/* lab_label - text at (x, y) in colour, printf-style, in the current text
 * style, however long (never cut to a buffer); lab_labelv takes a va_list. */
void lab_label(int x, int y, int color, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
void lab_labelv(int x, int y, int color, const char *fmt, va_list ap)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 0)))
#endif
    ;
/* lab_wrap_cut - how much of s goes on a line of at most cols characters:
 * up to a newline, or to the last space that parts two words (never one
 * inside a formula such as "p >= 0": see wrap.c); a word longer than the
 * line is broken. Returns the line's length without trailing blanks; *next
 * is where the next line starts in s (blanks and the newline skipped). */
int lab_wrap_cut(const char *s, int cols, int *next);
/* Scenes in mathematical coordinates (y up) with the origin at screen
 * position (ox, oy): lab_axes draws the two axes, lab_sx/lab_sy map a point. */
void lab_axes(int ox, int oy);
int lab_sx(int ox, double x);
int lab_sy(int oy, double y);
/* lab_scene_fit - the zoom and origin that fit the world box xmin..xmax,
 * ymin..ymax (y up) into the screen rectangle l..r, t..b, centred, zoomed in
 * at most max_zoom; lab_sx/lab_sy use that zoom until the next lab_caption.
 * Returns the zoom (< 1: zoomed out, which the scene says). */
double lab_scene_fit(double xmin, double ymin, double xmax, double ymax, int l, int t, int r, int b,
                     double max_zoom, int *ox, int *oy);
/* Scenes in the manual's screen coordinates (x right, y down: figures, the
 * decagon), fitted into a part of a canvas of any size: the box x0..x1,
 * y0..y1 is zoomed (at most max_zoom) and centred in l..r, t..b. */
struct lab_screen_map {
    double zoom, ox, oy, x0, y0;
};
void lab_screen_fit(struct lab_screen_map *m, double x0, double y0, double x1, double y1, int l, int t, int r,
                    int b, double max_zoom);
int lab_mx(const struct lab_screen_map *m, double x);
int lab_my(const struct lab_screen_map *m, double y);
int lab_mlen(const struct lab_screen_map *m, double len); /* a radius, at least 1 if len > 0 */
/* lab_poly - closed outline through n points xy (math coordinates) in colour. */
void lab_poly(int ox, int oy, int n, const double *xy, int color);
/* lab_iround - nearest integer, halves away from zero, saturated to int range. */
int lab_iround(double v);

#endif
