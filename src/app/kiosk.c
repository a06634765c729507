/*
 * kiosk.c - the full-screen menu for the lab room: experiments numbered as
 * the manual, a parameter form with defaults and validation, the views.
 * Arrows move, Enter chooses, Esc goes back; after idle_ms without a key
 * any screen returns to the menu (so the next student finds it there).
 * --no-quit (the service's command line): Esc and q on the menu do nothing,
 * since each exit is a restart that counts toward the unit's start limit
 * (five students' Escs in two minutes would give the console to a login
 * prompt); the instructor's exit chord is the way out.
 * --snapshot-dir DIR (a test hook, see play.h) writes the screen before
 * every key it reads; tests/lab/test_kiosk.c drives the kiosk with it.
 */
#include <graphics.h>
#include <barebgi.h>
#include <conio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "kiosk_conf.h"
#include "play.h"
#include "ui.h"

/* /etc/bgilab/kiosk.conf as read at start (NULL: every experiment, no report). */
static const struct kiosk_conf *kconf;

static int menu_count(void) { return kconf && kconf->nmenu ? kconf->nmenu : lab_module_count(); }
static const struct lab_module *menu_at(int i)
{
    return kconf && kconf->nmenu ? kconf->menu[i] : lab_module_at(i);
}

/* no_quit (--no-quit): the menu is not left by Esc or q, so its footer
 * does not offer it. */
static void draw_menu(int sel, int no_quit)
{
    graphdefaults();
    cleardevice();
    setcolor(YELLOW);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2 * ui_scale());
    outtextxy(U(16), U(8), "Computer Graphics Lab");
    int n = menu_count();
    int per = (getmaxy() - U(60)) / U(14);
    int first = sel >= per ? sel - per + 1 : 0;
    for (int i = first; i < n && i < first + per; i++) {
        const struct lab_module *m = menu_at(i);
        int y = U(40) + (i - first) * U(14);
        if (i == sel) {
            setfillstyle(SOLID_FILL, CYAN);
            bar(U(12), y - U(3), getmaxx() - U(12), y + U(10));
        }
        ui_text(U(20), y, i == sel ? BLACK : LIGHTGRAY, "%5s  %s", m->number, m->title);
    }
    /* a bad kiosk.conf is said where the admin looks: on the kiosk itself */
    if (kconf && kconf->nproblems) {
        int cols = getmaxx() / U(8) - 1, len = (int)strlen(kconf->problems);
        for (int line = 0, at = 0; line < 2 && at < len; line++, at += cols)
            ui_text(U(4), getmaxy() - U(len > cols ? 34 : 22) + U(12) * line, LIGHTRED, "%.*s", cols,
                    kconf->problems + at);
    }
    ui_footer(no_quit ? "Up/Down choose   Enter open   H help"
                           : "Up/Down choose   Enter open   H help   Esc quit");
}

/* The form's layout: line i (0 is Run) at form_y(i); values from VALUE_X. */
static int form_y(int i) { return U(30) + i * U(16); }
#define VALUE_X U(20 + 11 * 8)

/* What a parameter accepts, shown beside its value. */
static void accepted(const struct lab_param *p, char *buf, size_t len)
{
    switch (p->type) {
    case LAB_INT:
    case LAB_REAL:
        snprintf(buf, len, "%s %g..%g", p->type == LAB_INT ? "integer" : "number", p->min, p->max);
        break;
    case LAB_CHOICE:
        snprintf(buf, len, "<- -> to choose");
        break;
    case LAB_POINTS:
        snprintf(buf, len, "x,y points in %g..%g", p->min, p->max);
        break;
    case LAB_FILE:
        snprintf(buf, len, "a file name");
        break;
    }
}

/* Edits buf in place on the form line. The value is selected at first: a
 * typed character replaces it (Backspace edits it instead), as in any form.
 * Returns 1 accepted, 0 cancelled, -1 timeout. */
static int edit_line(int x, int y, char *buf, size_t len, int first_key)
{
    size_t n = strlen(buf);
    int fresh = 1;
    for (;;) {
        setfillstyle(SOLID_FILL, WHITE);
        bar(x - U(2), y - U(2), getmaxx() - U(12), y + U(9));
        if (fresh && n > 0) { /* selected: shown inverted */
            setfillstyle(SOLID_FILL, BLUE);
            bar(x, y, x + (int)n * U(8) - 1, y + U(8) - 1);
            ui_text(x, y, WHITE, "%s", buf);
        } else
            ui_text(x, y, BLACK, "%s_", buf);
        int c = first_key ? first_key : read_key(play_idle_ms);
        first_key = 0;
        if (c == KEY_TIMEOUT)
            return -1;
        if (c == KEY_ENTER)
            return 1;
        if (c == KEY_ESC)
            return 0;
        if (c == KEY_BACKSPACE || c == 127) {
            if (n > 0)
                buf[--n] = '\0';
        } else if (c >= 32 && c < 127) {
            if (fresh)
                n = 0;
            if (n + 1 < len) {
                buf[n++] = (char)c;
                buf[n] = '\0';
            }
        } else
            continue; /* arrows and the like: the value stays selected */
        fresh = 0;
    }
}

/* The words of a choice parameter, the current one [bracketed]. */
static void choice_list(const struct lab_param *p, int current, char *buf, size_t len)
{
    size_t w = 0;
    const char *s = p->choices;
    for (int k = 0; *s && w + 1 < len; k++) {
        size_t n = strcspn(s, "|");
        w += (size_t)snprintf(buf + w, len - w, k == current ? "%s[%.*s]" : "%s%.*s", k ? " " : "",
                              (int)n, s);
        s += n + (s[n] == '|');
    }
}

static int choice_count(const struct lab_param *p)
{
    int n = 1;
    for (const char *s = p->choices; *s; s++)
        n += *s == '|';
    return n;
}

/* Left/Right on a choice: the previous or next word, round. */
static void cycle_choice(struct lab_args *a, int i, int dir)
{
    const struct lab_param *p = &a->module->params[i];
    int n = choice_count(p), k = (a->v[i].choice + dir + n) % n;
    a->v[i].choice = k;
}

static void draw_form(const struct lab_module *m, const struct lab_args *a, int sel,
                      const char *message)
{
    graphdefaults();
    cleardevice();
    lab_caption(m);
    int y = form_y(0);
    for (int i = 0; i <= m->nparams; i++, y += U(16)) {
        if (i == sel) {
            setfillstyle(SOLID_FILL, CYAN);
            bar(U(12), y - U(3), getmaxx() - U(12), y + U(10));
        }
        int col = i == sel ? BLACK : LIGHTGRAY;
        if (i == 0) {
            ui_text(U(20), y, i == sel ? BLACK : YELLOW, "[ Run ]   (defaults are the manual's example)");
            continue;
        }
        const struct lab_param *p = &m->params[i - 1];
        char val[LAB_MAX_TEXT + 64], range[160];
        lab_args_format(a, i - 1, val, sizeof val);
        accepted(p, range, sizeof range);
        /* the value up to the range column, the rest of a long one on the help line */
        int range_x = getmaxx() - U(12) - ((int)strlen(range) + 1) * U(8);
        int room = (range_x - VALUE_X) / U(8) - 1;
        if (room < 8)
            room = 8;
        if ((int)strlen(val) > room)
            snprintf(val + room - 3, sizeof val - (size_t)room + 3, "...");
        ui_text(U(20), y, col, "%-10s %s", p->name, val);
        ui_text(range_x, y, i == sel ? BLACK : DARKGRAY, "%s", range);
    }
    int right = getmaxx() - U(12);
    int next = y + U(8);
    if (sel > 0) {
        const struct lab_param *p = &m->params[sel - 1];
        char val[LAB_MAX_TEXT + 64];
        lab_args_format(a, sel - 1, val, sizeof val);
        next = ui_wrap(U(20), next, right, LIGHTCYAN, p->help);
        if (p->type == LAB_CHOICE) {
            char list[512];
            choice_list(p, a->v[sel - 1].choice, list, sizeof list);
            next = ui_wrap(U(20), next, right, WHITE, list);
        } else if (p->type == LAB_POINTS || p->type == LAB_FILE)
            next = ui_wrap(U(20), next, right, LIGHTGRAY, val[0] ? val : "(none)");
    }
    if (next < y + U(24))
        next = y + U(24);
    if (message[0])
        ui_wrap(U(20), next, right, LIGHTRED, message);
    ui_footer(sel > 0 && m->params[sel - 1].type == LAB_CHOICE
                  ? "Up/Down choose   Left/Right change   Enter run   H help   Esc back"
                  : "Up/Down choose   Enter edit/run   H help   Esc back");
}

/* Runs the module with a, shows its view. Returns -1 after an idle timeout. */
static int run_form(const struct lab_args *a, char *message, size_t len)
{
    struct lab_result r;
    if (lab_run(a, &r) < 0) {
        snprintf(message, len, "%s", r.error);
        lab_result_free(&r);
        return 0;
    }
    play_timed_out = 0;
    play_module(a, &r, 0);
    lab_result_free(&r);
    /* A timeout inside the view goes on back to the menu. */
    return play_timed_out ? -1 : 0;
}

/* The parameter form: line 0 is "Run", then one line per parameter. */
static int form(const struct lab_module *m)
{
    struct lab_args a;
    if (lab_args_defaults(m, &a) < 0)
        return 0;
    int sel = 0;
    char message[512] = "";
    for (;;) {
        draw_form(m, &a, sel, message);
        const struct lab_param *p = sel > 0 ? &m->params[sel - 1] : NULL;
        int c = read_key(play_idle_ms);
        int typed = c >= 32 && c < 127 && c != 'h' && c != 'H' && c != 'q';
        if (p && p->type != LAB_CHOICE && (c == KEY_ENTER || typed)) {
            /* Enter edits the value; typing on the line replaces it at once. */
            char buf[LAB_MAX_TEXT + 64];
            lab_args_format(&a, sel - 1, buf, sizeof buf);
            int ok = edit_line(VALUE_X, form_y(sel), buf, sizeof buf, c == KEY_ENTER ? 0 : c);
            if (ok < 0)
                return -1;
            if (ok && lab_args_set(&a, p->name, buf, message, sizeof message) == 0)
                message[0] = '\0';
            continue;
        }
        switch (c) {
        case KEY_TIMEOUT:
            return -1;
        case KEY_ESC:
            return 0;
        case KEY_UP:
            sel = sel > 0 ? sel - 1 : m->nparams;
            break;
        case KEY_DOWN:
            sel = sel < m->nparams ? sel + 1 : 0;
            break;
        case KEY_LEFT:
        case KEY_RIGHT:
            if (p && p->type == LAB_CHOICE)
                cycle_choice(&a, sel - 1, c == KEY_RIGHT ? 1 : -1);
            break;
        case 'h':
        case 'H':
        case KEY_F1:
            if (show_help(m) == KEY_TIMEOUT)
                return -1;
            break;
        case KEY_ENTER:
            message[0] = '\0';
            if (run_form(&a, message, sizeof message) < 0)
                return -1;
            break;
        default:
            break;
        }
    }
}

int kiosk_run(unsigned idle_ms, int no_quit)
{
    play_idle_ms = idle_ms;
    int sel = 0, n = menu_count();
    for (;;) {
        draw_menu(sel, no_quit);
        int c = read_key(0);
        switch (c) {
        case KEY_ESC:
        case 'q':
            /* when no key can ever come (a script ran out), it ends all the same */
            if (!no_quit || bgi_input_ended() == 1)
                return 0;
            break;
        case KEY_UP:
            sel = sel > 0 ? sel - 1 : n - 1;
            break;
        case KEY_DOWN:
            sel = sel < n - 1 ? sel + 1 : 0;
            break;
        case KEY_HOME:
            sel = 0;
            break;
        case KEY_END:
            sel = n - 1;
            break;
        case 'h':
        case 'H':
        case KEY_F1:
            show_help(menu_at(sel));
            break;
        case KEY_ENTER:
            form(menu_at(sel));
            break;
        default:
            break;
        }
    }
}

int cmd_kiosk(int argc, char **argv)
{
    static struct kiosk_conf conf;
    const char *conf_path = BGILAB_KIOSK_CONF;
    int conf_required = 0, idle_given = 0, no_quit = 0;
    unsigned idle = 300;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            puts("usage: bgilab kiosk [--config FILE] [--idle SECONDS] [--no-quit] [--snapshot-dir DIR]\n"
                 "  the full-screen menu: Up/Down choose, Enter open, Esc back, H help.\n"
                 "  --no-quit: Esc and q on the menu do nothing (as the service runs it:\n"
                 "  the instructor's exit chord leaves).\n"
                 "  After SECONDS (default 300, 0 = never) without a key it returns to the menu.\n"
                 "  --config FILE: the settings (default " BGILAB_KIOSK_CONF "; see bgilab(1)).\n"
                 "  --snapshot-dir DIR (for tests): before reading each key, write the screen\n"
                 "  to DIR/0000.ppm, DIR/0001.ppm, ... (DIR must exist); the only way it runs\n"
                 "  on the memory backend. Without a display it says so and exits 1.");
            return 0;
        }
        static const char *const needs_value[][2] = {
            { "--idle", "a number of seconds (0..86400)" },
            { "--config", "a FILE (the kiosk settings)" },
            { "--snapshot-dir", "a DIR (an existing directory)" },
        };
        for (size_t k = 0; k < sizeof needs_value / sizeof needs_value[0]; k++)
            if (!strcmp(argv[i], needs_value[k][0]) && i + 1 >= argc) {
                fprintf(stderr, "bgilab kiosk: %s takes %s\n", argv[i], needs_value[k][1]);
                return EXIT_USAGE;
            }
        if (!strcmp(argv[i], "--idle")) {
            char *end;
            long s = strtol(argv[i + 1], &end, 10);
            if (*argv[i + 1] == '\0' || *end != '\0' || s < 0 || s > 86400) {
                fprintf(stderr, "bgilab kiosk: --idle: '%s' is not a number of seconds (0..86400)\n",
                        argv[i + 1]);
                return EXIT_USAGE;
            }
            idle = (unsigned)s;
            idle_given = 1;
            i++;
            continue;
        }
        if (!strcmp(argv[i], "--no-quit")) {
            no_quit = 1;
            continue;
        }
        if (!strcmp(argv[i], "--config")) {
            conf_path = argv[++i];
            conf_required = 1;
            continue;
        }
        if (!strcmp(argv[i], "--snapshot-dir")) {
            char err[300];
            if (play_set_snapshot_dir(argv[++i], err, sizeof err) < 0) {
                fprintf(stderr, "bgilab kiosk: %s\n", err);
                return EXIT_USAGE;
            }
            continue;
        }
        unexpected_argument("bgilab kiosk", argv[i],
                            "--config FILE, --idle SECONDS, --no-quit, --snapshot-dir DIR");
        return EXIT_USAGE;
    }
    kiosk_conf_load(&conf, conf_path, conf_required);
    kiosk_conf_apply(&conf);
    kconf = &conf;
    if (!idle_given)
        idle = conf.idle_s;
    /* On the memory backend nobody could use it (and under systemd it would
     * restart for ever): only the test hook, scripted, may run it there. */
    if (open_screen("kiosk", "bgilab gallery DIR renders every experiment's default scene into "
                    "DIR, bgilab run NAME --out FILE.png one of them",
                    play_snapshot_dir != NULL) < 0)
        return 1;
    /* bgilab's screens are ours, not a Turbo C program's: the whole panel,
     * not Borland's 640x480 scaled into it (BGI_SIZE still decides if set). */
    int dw, dh;
    if (!getenv("BGI_SIZE") && bgi_display_size(&dw, &dh) == 0 &&
        (dw != getmaxx() + 1 || dh != getmaxy() + 1)) {
        closegraph();
        if (bgi_initwindow(bgi_current(), dw, dh) < 0) {
            fprintf(stderr, "bgilab kiosk: cannot open the %dx%d screen: %s\n", dw, dh,
                    grapherrormsg(graphresult()));
            return 1;
        }
    }
    int rc = kiosk_run(idle * 1000u, no_quit);
    closegraph();
    return rc;
}
