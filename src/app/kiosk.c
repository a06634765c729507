/*
 * kiosk.c - the full-screen menu for the lab room: experiments numbered as
 * the manual, a parameter form with defaults and validation, the views.
 * Arrows move, Enter chooses, Esc goes back; after idle_ms without a key
 * any screen returns to the menu (so the next student finds it there).
 * --snapshot-dir DIR (a test hook, see play.h) writes the screen before
 * every key it reads; tests/lab/test_kiosk.c drives the kiosk with it.
 */
#include <graphics.h>
#include <barebgi.h>
#include <conio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"
#include "play.h"

static void footer(const char *text)
{
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, getmaxy() - 11, getmaxx(), getmaxy());
    setcolor(WHITE);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    outtextxy(4, getmaxy() - 9, text);
}

static void draw_menu(int sel)
{
    graphdefaults();
    cleardevice();
    setcolor(YELLOW);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(16, 8, "Computer Graphics Lab");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    int n = lab_module_count();
    int per = (getmaxy() - 60) / 14;
    int first = sel >= per ? sel - per + 1 : 0;
    for (int i = first; i < n && i < first + per; i++) {
        const struct lab_module *m = lab_module_at(i);
        int y = 40 + (i - first) * 14;
        if (i == sel) {
            setfillstyle(SOLID_FILL, CYAN);
            bar(12, y - 3, getmaxx() - 12, y + 10);
        }
        lab_label(20, y, i == sel ? BLACK : LIGHTGRAY, "%5s  %s", m->number, m->title);
    }
    footer("Up/Down choose   Enter open   H help   Esc quit");
}

/* Edits buf in place on the form line; returns 1 accepted, 0 cancelled, -1 timeout. */
static int edit_line(int x, int y, char *buf, size_t len)
{
    size_t n = strlen(buf);
    for (;;) {
        setfillstyle(SOLID_FILL, WHITE);
        bar(x - 2, y - 2, getmaxx() - 12, y + 9);
        lab_label(x, y, BLACK, "%s_", buf);
        int c = read_key(play_idle_ms);
        if (c == KEY_TIMEOUT)
            return -1;
        if (c == KEY_ENTER)
            return 1;
        if (c == KEY_ESC)
            return 0;
        if (c == KEY_BACKSPACE || c == 127) {
            if (n > 0)
                buf[--n] = '\0';
        } else if (c >= 32 && c < 127 && n + 1 < len) {
            buf[n++] = (char)c;
            buf[n] = '\0';
        }
    }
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
        graphdefaults();
        cleardevice();
        lab_caption(m);
        int y = 30;
        for (int i = 0; i <= m->nparams; i++, y += 16) {
            if (i == sel) {
                setfillstyle(SOLID_FILL, CYAN);
                bar(12, y - 3, getmaxx() - 12, y + 10);
            }
            int col = i == sel ? BLACK : LIGHTGRAY;
            if (i == 0) {
                lab_label(20, y, i == sel ? BLACK : YELLOW, "[ Run ]   (defaults are the manual's example)");
                continue;
            }
            char val[256];
            lab_args_format(&a, i - 1, val, sizeof val);
            lab_label(20, y, col, "%-10s %.50s", m->params[i - 1].name, val);
        }
        if (sel > 0)
            lab_label(20, y + 8, LIGHTCYAN, "%.76s", m->params[sel - 1].help);
        if (message[0])
            lab_label(20, y + 24, LIGHTRED, "%.76s", message);
        footer("Up/Down choose   Enter edit/run   H help   Esc back");
        int c = read_key(play_idle_ms);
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
        case 'h':
        case 'H':
        case KEY_F1:
            if (show_help(m) == KEY_TIMEOUT)
                return -1;
            break;
        case KEY_ENTER:
            message[0] = '\0';
            if (sel == 0) {
                struct lab_result r;
                if (lab_run(&a, &r) < 0) {
                    snprintf(message, sizeof message, "%s", r.error);
                    lab_result_free(&r);
                    break;
                }
                play_timed_out = 0;
                play_module(&a, &r, 0);
                lab_result_free(&r);
                /* A timeout inside the view goes on back to the menu. */
                if (play_timed_out)
                    return -1;
                break;
            } else {
                char buf[1024];
                lab_args_format(&a, sel - 1, buf, sizeof buf);
                int ok = edit_line(20 + 11 * 8, 30 + sel * 16, buf, sizeof buf);
                if (ok < 0)
                    return -1;
                if (ok && lab_args_set(&a, m->params[sel - 1].name, buf, message, sizeof message) == 0)
                    message[0] = '\0';
            }
            break;
        default:
            break;
        }
    }
}

int kiosk_run(unsigned idle_ms)
{
    play_idle_ms = idle_ms;
    int sel = 0, n = lab_module_count();
    for (;;) {
        draw_menu(sel);
        int c = read_key(0);
        switch (c) {
        case KEY_ESC:
        case 'q':
            return 0;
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
            show_help(lab_module_at(sel));
            break;
        case KEY_ENTER:
            form(lab_module_at(sel));
            break;
        default:
            break;
        }
    }
}

int cmd_kiosk(int argc, char **argv)
{
    unsigned idle = 300;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            puts("usage: bgilab kiosk [--idle SECONDS] [--snapshot-dir DIR]\n"
                 "  the full-screen menu: Up/Down choose, Enter open, Esc back, H help.\n"
                 "  After SECONDS (default 300, 0 = never) without a key it returns to the menu.\n"
                 "  --snapshot-dir DIR (for tests): before reading each key, write the screen\n"
                 "  to DIR/0000.ppm, DIR/0001.ppm, ... (DIR must exist); the only way it runs\n"
                 "  on the memory backend. Without a display it says so and exits 1.");
            return 0;
        }
        if (!strcmp(argv[i], "--idle") && i + 1 < argc) {
            char *end;
            long s = strtol(argv[i + 1], &end, 10);
            if (*argv[i + 1] == '\0' || *end != '\0' || s < 0 || s > 86400) {
                fprintf(stderr, "bgilab kiosk: --idle: '%s' is not a number of seconds (0..86400)\n",
                        argv[i + 1]);
                return EXIT_USAGE;
            }
            idle = (unsigned)s;
            i++;
            continue;
        }
        if (!strcmp(argv[i], "--snapshot-dir") && i + 1 < argc) {
            play_snapshot_dir = argv[++i];
            continue;
        }
        fprintf(stderr, "bgilab kiosk: unexpected argument '%s'\n", argv[i]);
        return EXIT_USAGE;
    }
    /* On the memory backend nobody could use it (and under systemd it would
     * restart for ever): only the test hook, scripted, may run it there. */
    if (open_screen("kiosk", "bgilab gallery DIR renders every experiment's default scene into "
                    "DIR, bgilab run NAME --out FILE.png one of them",
                    play_snapshot_dir != NULL) < 0)
        return 1;
    int rc = kiosk_run(idle * 1000u);
    closegraph();
    return rc;
}
