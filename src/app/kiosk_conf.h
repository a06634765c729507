/* kiosk_conf.h - /etc/bgilab/kiosk.conf: what the lab's kiosk shows and how.
 *
 * The file is read once at start (kiosk_conf_load) into a struct the kiosk
 * applies in two places: the menu's entries and, before initgraph, the
 * library's variables (kiosk_conf_apply). A bad line is reported and its
 * setting keeps the default: the kiosk must come up whatever an admin typed. */
#ifndef BGILAB_KIOSK_CONF_H
#define BGILAB_KIOSK_CONF_H

#include <stddef.h>
#include <stdio.h>

#include "lab.h"

enum { KIOSK_CONF_MAX_MENU = 256 };

struct kiosk_conf {
    /* the menu, in order; nmenu == 0: every experiment, as the manual */
    const struct lab_module *menu[KIOSK_CONF_MAX_MENU];
    int nmenu;
    unsigned idle_s;        /* seconds without a key before returning to the menu; 0 never */
    char exit_chord[64];    /* BGI_QUIT_CHORD syntax, or "none" */
    char keymap[16];        /* "console" or "us" */
    unsigned mode_w, mode_h; /* 0: the display's preferred mode */
    FILE *report;           /* where problems are said as found (stderr; NULL: nowhere) */
    int nproblems;          /* lines reported */
    char problems[480];     /* the first of them, for the screen ("" when none) */
};

/* kiosk_conf_defaults - what the kiosk does without a file. */
void kiosk_conf_defaults(struct kiosk_conf *c);
/* kiosk_conf_parse - len bytes of text (need not end in NUL, may hold any
 * byte) over c's current values; origin names the file in reports, which go
 * to c->report (stderr: the journal under systemd) and into c->problems.
 * Returns the number of problems (0: all good). */
int kiosk_conf_parse(struct kiosk_conf *c, const char *text, size_t len, const char *origin);
/* kiosk_conf_load - defaults, then path if it exists. A missing file is
 * fine when !required (the built-in defaults); an unreadable one is a problem.
 * Returns the number of problems. */
int kiosk_conf_load(struct kiosk_conf *c, const char *path, int required);
/* kiosk_conf_apply - the library's side (BGI_QUIT_CHORD, BGI_KEYMAP, BGI_MODE),
 * before initgraph. */
void kiosk_conf_apply(const struct kiosk_conf *c);

#endif
