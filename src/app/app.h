/* app.h - the parts of bgilab (main.c dispatches). */
#ifndef BGILAB_APP_H
#define BGILAB_APP_H

#include "lab.h"

/* Exit statuses: 0 done, 1 something failed at run time, 2 bad usage. */
enum { EXIT_USAGE = 2, EXIT_ENV = 2 /* a BGI_ setting refused: the library's status too */ };

/* cli.c */
/* argv with every "--name=value" split in two (args.c); *argc updated. */
char **split_option_values(int *argc, char **argv);
/* When arg is an option's "=value": says on stderr "CMD: --no-quit takes no
 * value (given as --no-quit=1)" and returns 1; else 0. */
int flag_given_value(const char *cmd, const char *arg);
/* Says on stderr that `cmd` ("bgilab kiosk") did not expect arg: as
 * flag_given_value when it is an option's "=value", else the argument with
 * what cmd takes (`takes`: "--idle SECONDS, --no-quit, ..."). */
void unexpected_argument(const char *cmd, const char *arg, const char *takes);
int cmd_list(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_help(int argc, char **argv);
int cmd_compare(int argc, char **argv);
void usage(FILE *f);
void module_help(const struct lab_module *m, FILE *f);
/* parse_params - --NAME VALUE pairs from argv[from..argc) into a (defaults
 * already set); flags (--trace, --out FILE, ...) are left to the caller via
 * the is_flag callback. Returns 0, or -1 with a message on stderr. */
int parse_params(struct lab_args *a, int argc, char **argv, int from,
                 int (*is_flag)(const char *opt, int *takes_value));

/* report.c: bgilab report EXPERIMENT ... --out RECORD.html|.md */
int cmd_report(int argc, char **argv);

/* render.c */
/* render_png - m's scene for a (result r) into path with the memory backend. */
int render_png(const struct lab_args *a, const struct lab_result *r, const char *path);
int render_compare_png(const struct lab_args *a, const struct lab_result *r,
                       const struct lab_args *b, const struct lab_result *rb, const char *path);
int cmd_gallery(int argc, char **argv);
int gallery(const char *dir);
void use_memory_backend(void);

/* screen.c */
/* open_screen - initgraph for the interactive command `bgilab what`.
 * Without a display (the memory backend chosen as the fallback, or asked
 * for with BGI_BACKEND=memory unless allow_memory) it closes graphics,
 * says so with the probes' reasons and `instead` (what to do without a
 * display), and returns -1; 0 when a screen is open. */
int open_screen(const char *what, const char *instead, int allow_memory);
void no_display_help(FILE *f, const char *what, const char *instead, const char *why);

/* kiosk.c */
int cmd_kiosk(int argc, char **argv);
/* kiosk_run - the menu on an open graphics context; returns when asked to
 * quit (no_quit: not by Esc or q on the menu, only when no key can come). */
int kiosk_run(unsigned idle_ms, int no_quit);

#endif
