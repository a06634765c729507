/* play.c - stepping through a raster algorithm on the grid, and the other views. */
#include <graphics.h>
#include <barebgi.h>
#include <conio.h>
#include <dos.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "../filekind.h"
#include "app.h"
#include "play.h"
#include "views.h"
#include "ui.h"

unsigned play_idle_ms;
const char *play_snapshot_dir;
int play_timed_out;
int play_first_step = -1;

int play_set_snapshot_dir(const char *dir, char *err, size_t errlen)
{
    struct stat st;
    if (!*dir) {
        /* "" would make the pictures "/0000.ppm": the root directory */
        snprintf(err, errlen, "--snapshot-dir: empty (name a directory; . for this one)");
        return -1;
    }
    if (stat(dir, &st) < 0) {
        snprintf(err, errlen, "--snapshot-dir: %.200s: %s", dir, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        snprintf(err, errlen, "--snapshot-dir: %.200s is %s, not a directory", dir, bgi_file_kind(st.st_mode));
        return -1;
    }
    play_snapshot_dir = dir;
    return 0;
}

/* The test hook: the screen as the user sees it while a key is awaited. */
static void snapshot_before_key(void)
{
    static unsigned count;
    if (!play_snapshot_dir)
        return;
    char path[4096];
    snprintf(path, sizeof path, "%s/%04u.ppm", play_snapshot_dir, count++);
    if (bgi_snapshot(path) < 0)
        fprintf(stderr, "bgilab: cannot write %s\n", path);
}

int read_key(unsigned idle_ms)
{
    snapshot_before_key();
    if (idle_ms) {
        unsigned long long start = bgi_clock_ms();
        while (!kbhit()) {
            if (bgi_clock_ms() - start >= idle_ms) {
                play_timed_out = 1;
                return KEY_TIMEOUT;
            }
            delay(50);
        }
    }
    int c = getch();
    if (c == 0 || c == 224)
        return 256 + getch();
    return c;
}

/* The stepping view (the grid, or a module's draw_step): Right/Space step
 * forward, Left back, Home/End, p plays. */
static int step_grid(const struct lab_args *a, const struct lab_result *r)
{
    int n = lab_steps(a->module, r);
    int k = n - 1, playing = 0;
    if (play_first_step >= 0 && play_first_step < n)
        k = play_first_step;
    for (;;) {
        graphdefaults();
        cleardevice();
        if (r->pixels.n > 0)
            lab_grid_draw(a->module, r, k, NULL, NULL);
        else
            a->module->draw_step(a, r, k);
        char buf[128];
        snprintf(buf, sizeof buf, "step %d/%d  <- -> step  Home End  P play  H help  Esc back", k,
                 n - 1);
        ui_footer(buf);
        int c;
        if (playing) {
            delay(200);
            if (kbhit())
                c = read_key(0);
            else if (k < n - 1) {
                k++;
                continue;
            } else {
                playing = 0;
                continue;
            }
            playing = 0;
        } else
            c = read_key(play_idle_ms);
        switch (c) {
        case KEY_TIMEOUT:
            return 1;
        case KEY_ESC:
        case 'q':
            return 0;
        case KEY_RIGHT:
        case ' ':
        case KEY_DOWN:
            if (k < n - 1)
                k++;
            break;
        case KEY_LEFT:
        case KEY_BACKSPACE:
        case KEY_UP:
            if (k > 0)
                k--;
            break;
        case KEY_HOME:
            k = 0;
            break;
        case KEY_END:
            k = n - 1;
            break;
        case 'p':
        case 'P':
            if (k >= n - 1)
                k = 0;
            playing = 1;
            break;
        case 'h':
        case 'H':
        case KEY_F1:
            if (show_help(a->module) == KEY_TIMEOUT)
                return 1;
            break;
        default:
            break;
        }
    }
}

int play_module(const struct lab_args *a, const struct lab_result *r, int standalone)
{
    if (standalone) {
        char what[128], instead[256];
        snprintf(what, sizeof what, "run %s", a->module->name);
        snprintf(instead, sizeof instead, "bgilab run %s --out FILE.png draws the scene into a "
                 "picture, --trace prints the step table", a->module->name);
        if (open_screen(what, instead, 1) < 0)
            return 1;
    }
    int rc = 0;
    if (lab_steps(a->module, r) > 0)
        rc = step_grid(a, r);
    else if (a->module->play)
        a->module->play(a, r);
    else {
        for (;;) {
            graphdefaults();
            cleardevice();
            if (a->module->draw)
                a->module->draw(a, r);
            ui_footer("H help  Esc back");
            int c = read_key(play_idle_ms);
            if (c == 'h' || c == 'H' || c == KEY_F1) {
                if (show_help(a->module) == KEY_TIMEOUT)
                    break;
                continue;
            }
            break;
        }
    }
    if (standalone)
        closegraph();
    return rc < 0 ? 1 : 0;
}

int play_compare(const struct lab_args *a, const struct lab_result *ra,
                 const struct lab_args *b, const struct lab_result *rb)
{
    char what[160], instead[256];
    snprintf(what, sizeof what, "compare %s %s", a->module->name, b->module->name);
    snprintf(instead, sizeof instead, "bgilab compare %s %s --out FILE.png draws the overlay into a "
             "picture", a->module->name, b->module->name);
    if (open_screen(what, instead, 1) < 0)
        return 1;
    cleardevice();
    lab_grid_draw(a->module, ra, lab_grid_steps(ra), b->module, rb);
    ui_footer("any key: back");
    read_key(play_idle_ms);
    closegraph();
    return 0;
}

/* The help screen's text, laid out once into lines, shown a page at a time. */
struct help_line {
    int x, color;
    char text[256];
};

static int help_add(struct help_line *lines, int n, int max, int x, int color, const char *text)
{
    int cols = (getmaxx() - U(8) - x) / U(8);
    if (cols < 8)
        cols = 8;
    if (cols > 255)
        cols = 255;
    const char *s = text;
    do {
        int k = 0, last_space = -1;
        while (s[k] && s[k] != '\n' && k < cols) {
            if (s[k] == ' ')
                last_space = k;
            k++;
        }
        if (s[k] && s[k] != '\n' && s[k] != ' ' && last_space > 0)
            k = last_space;
        if (n < max) {
            lines[n].x = x;
            lines[n].color = color;
            snprintf(lines[n].text, sizeof lines[n].text, "%.*s", k, s);
            n++;
        }
        s += k;
        if (*s == '\n')
            s++;
        else
            while (*s == ' ')
                s++;
    } while (*s);
    return n;
}

int show_help(const struct lab_module *m)
{
    enum { MAX_LINES = 400 };
    static struct help_line lines[MAX_LINES];
    int n = 0;
    n = help_add(lines, n, MAX_LINES, U(8), YELLOW, "Aim");
    n = help_add(lines, n, MAX_LINES, U(16), WHITE, m->aim);
    n = help_add(lines, n, MAX_LINES, U(8), YELLOW, ""); /* a blank line before a heading */
    n = help_add(lines, n, MAX_LINES, U(8), YELLOW, "Method");
    n = help_add(lines, n, MAX_LINES, U(16), WHITE, m->method);
    const struct lab_qa *lists[2] = { m->pre, m->post };
    const char *titles[2] = { "Pre-experiment questions", "Post-experiment questions" };
    for (int l = 0; l < 2; l++) {
        if (!lists[l] || !lists[l][0].q)
            continue;
        n = help_add(lines, n, MAX_LINES, U(8), YELLOW, "");
        n = help_add(lines, n, MAX_LINES, U(8), YELLOW, titles[l]);
        for (int i = 0; lists[l][i].q; i++) {
            char q[512];
            snprintf(q, sizeof q, "Q%d. %s", i + 1, lists[l][i].q);
            n = help_add(lines, n, MAX_LINES, U(16), LIGHTCYAN, q);
            n = help_add(lines, n, MAX_LINES, U(32), LIGHTGRAY, lists[l][i].a);
        }
    }
    int top = U(26), per = (getmaxy() - ui_footer_height() - U(4) - top) / U(10), first = 0;
    if (per < 1)
        per = 1;
    for (;;) {
        graphdefaults();
        cleardevice();
        lab_caption(m);
        for (int i = first; i < n && i < first + per; i++)
            ui_text(lines[i].x, top + (i - first) * U(10), lines[i].color, "%s", lines[i].text);
        char foot[128];
        if (n > per)
            snprintf(foot, sizeof foot, "lines %d-%d of %d   Up/Down PgUp/PgDn scroll   other keys: back",
                     first + 1, first + per < n ? first + per : n, n);
        else
            snprintf(foot, sizeof foot, "any key: back");
        ui_footer(foot);
        int c = read_key(play_idle_ms);
        if (n <= per)
            return c;
        if (c == KEY_DOWN && first + per < n)
            first++;
        else if ((c == KEY_PGDN || c == ' ') && first + per < n)
            first = first + per < n - per ? first + per : n - per;
        else if (c == KEY_UP && first > 0)
            first--;
        else if (c == KEY_PGUP)
            first = first > per ? first - per : 0;
        else if (c != KEY_DOWN && c != KEY_PGDN && c != ' ' && c != KEY_UP)
            return c;
    }
}
