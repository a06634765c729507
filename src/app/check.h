/* check.h - bgilab check: a student's program against the reference algorithm. */
#ifndef BGILAB_CHECK_H
#define BGILAB_CHECK_H

#include "lab.h"
#include "grade.h"

#define CHECK_MAX_CASES 10

/* One set of inputs: a label and parameters as on the command line. */
struct check_case {
    const char *label;
    const char *params; /* "x1=100 y1=400 x2=500 y2=60" */
};

/* A classic mistake a failing picture may be right for: apply() changes
 * the inputs so that the reference makes the mistake too (check_ref.c). */
struct check_mistake {
    const char *reason;
    void (*apply)(struct lab_args *a);
};

/* What checking one experiment needs (check_spec.c). */
struct check_spec {
    const char *module; /* lab module name */
    /* The program's standard input, as the manual's program reads it:
     * {NAME} is the parameter's value ("{x1} {x2} {y1} {y2}\n"). */
    const char *input;
    /* Other orders students read the same values in ('|' between them): a
     * failing picture right for one of these is reported as that order. */
    const char *other_inputs;
    int fill;                /* the reference pixels are an interior */
    const char *drift_hint;  /* appended when pixels stray from the ideal curve */
    const char *flat_hint;   /* appended when a sloping line stays flat */
    struct check_case cases[CHECK_MAX_CASES];
    /* > 0: the pixels depend on the program's own step, so they are graded
     * by properties (lab_grade_props) within this many pixels. */
    double tol;
    const char *gap_hint;  /* appended when a curve has gaps */
    const char *leak_hint; /* appended when a fill leaks out */
    const char *hang_hint; /* appended when the program does not finish */
    /* The reference for inputs a (NULL: lab_run); also: what is drawn but
     * not graded (the object before a transformation), else kind NONE. */
    int (*reference)(const struct lab_args *a, struct lab_result *r, struct lab_shape *also);
    const struct check_mistake *mistakes; /* ended by { NULL, NULL } */
    /* Whose order input is (NULL: "the manual's order"), and how the
     * picture is graded, for --help (NULL: the reference's exact pixels). */
    const char *order_note, *graded;
};
/* check_spec_order - spec's order_note or "the manual's order". */
const char *check_spec_order(const struct check_spec *spec);

/* References and mistakes of the experiments that need their own (check_ref.c). */
int check_ref_seed_fill(const struct lab_args *a, struct lab_result *r, struct lab_shape *also);
int check_ref_rotation(const struct lab_args *a, struct lab_result *r, struct lab_shape *also);
extern const struct check_mistake check_rotation_mistakes[];

const struct check_spec *check_spec_find(const char *module);
/* check_order_text - "{x1} {x2} {y1} {y2}\n" as a person reads it: "x1 x2 y1 y2". */
void check_order_text(const char *tmpl, char *out, size_t len);
/* check_spec_list - the checkable experiments' names, ", " between them. */
const char *check_spec_list(void);
/* check_input_text - fills template tmpl ({NAME} from a) into out. -1 if a
 * {NAME} is not a parameter or out is too small. */
int check_input_text(const char *tmpl, const struct lab_args *a, char *out, size_t len);
/* check_args_from_input - the reverse: the values a program reading
 * template tmpl would take from text, set in a (defaults kept for the
 * others). -1 if text does not fit tmpl or a value is out of range. */
int check_args_from_input(const char *tmpl, const char *text, struct lab_args *a);

/* How one run of the program ended (check_run.c). */
struct check_run {
    int exited, status;   /* exit status when exited */
    int signal;           /* the signal that ended it, else 0 */
    int timed_out;        /* killed after the wall-clock or CPU limit */
    int snapshot;         /* it left a picture */
    char output[512];     /* the start of what it printed (stdout and stderr) */
};
/* check_run_program - runs prog on the memory backend with input on stdin,
 * its picture written to shot (BGI_SNAPSHOT); text: its printf/scanf text
 * on that picture too (BGI_TEXTLAYER=1). Returns 0, or -1 if it could not
 * be started (message on stderr). */
int check_run_program(const char *prog, const char *input, const char *shot, unsigned timeout_s,
                      int text, struct check_run *o);

/* check_picture - the differences of g marked on a zoomed grid, as PNG. */
int check_picture(const struct lab_grade *g, const struct lab_result *ref, const char *title,
                  const char *path);

/* The result of checking one program on every case (check.c). */
struct check_verdict {
    int cases, passed;
    int failed_case;          /* index of the first failing case, or -1 */
    char first_reason[1300];  /* of that case (or why it could not run) */
    char shot[4096];          /* the picture of the case shown (failing or first) */
};
struct check_opts {
    const char *input;    /* --stdin template or text (NULL: the spec's) */
    const char *out;      /* --out FILE.png */
    unsigned timeout_s;
    int quiet;            /* no per-case lines (class mode) */
    int text;             /* --text: the program's prompts and answers on its picture */
    const char *workdir;  /* where snapshots go */
};
/* check_program - runs every case (or the user's one set: cases = NULL
 * means the spec's) and prints the lines. Returns 0 pass, 1 fail, -1 error. */
int check_program(const struct check_spec *spec, const struct lab_args *user, int user_set,
                  const char *prog, const struct check_opts *o, struct check_verdict *v);

int cmd_check(int argc, char **argv);
/* check_one - one program (a .c/.cpp source is compiled with cc first):
 * a header, the cases' lines, the verdict. Returns the exit status. */
int check_one(const struct check_spec *spec, const struct lab_args *a, int user_set,
              const char *prog, const char *cc, const struct check_opts *o);
/* check_compile - src into the executable out with template cc ({src},
 * {out}; NULL: the default). 0, or -1 with the first error line in err. */
int check_compile(const char *src, const char *out, const char *cc, char *err, size_t len);
void check_remove_dir(const char *dir);
int check_class(const struct check_spec *spec, const char *dir, const char *cc,
                const char *report_dir, const struct check_opts *o);

#endif
