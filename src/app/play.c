/* play.c - stepping through a raster algorithm on the grid, and the other views. */
#include <graphics.h>
#include <barebgi.h>
#include <conio.h>
#include <dos.h>
#include <string.h>

#include "app.h"
#include "play.h"
#include "views.h"

unsigned play_idle_ms;
const char *play_snapshot_dir;
int play_timed_out;
int play_first_step = -1;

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

/* The footer bar: lab_frame's bottom rows, which no view draws into. */
static void footer(const char *text)
{
    struct lab_frame f;
    lab_frame_current(&f);
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, f.bottom, getmaxx(), getmaxy());
    setcolor(WHITE);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f.scale);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    outtextxy(4 * f.scale, f.bottom + 2 * f.scale, text);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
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
        footer(buf);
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
            footer("H help  Esc back");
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
    footer("any key: back");
    read_key(play_idle_ms);
    closegraph();
    return 0;
}

/* Word-wrapped text in the 8x8 font, from y; returns the next y. */
static int text_block(int x, int y, int color, const char *text, int cols)
{
    char line[128];
    const char *s = text;
    while (*s && y < getmaxy() - 20) {
        int n = 0, last_space = -1;
        while (s[n] && s[n] != '\n' && n < cols) {
            if (s[n] == ' ')
                last_space = n;
            n++;
        }
        if (s[n] && s[n] != '\n' && last_space > 0)
            n = last_space;
        snprintf(line, sizeof line, "%.*s", n, s);
        lab_label(x, y, color, "%s", line);
        y += 10;
        s += n;
        while (*s == ' ' || *s == '\n')
            s++;
    }
    return y;
}

int show_help(const struct lab_module *m)
{
    graphdefaults();
    cleardevice();
    lab_caption(m);
    int y = 26;
    lab_label(8, y, YELLOW, "Aim");
    y = text_block(16, y + 12, WHITE, m->aim, 76) + 4;
    lab_label(8, y, YELLOW, "Method");
    y = text_block(16, y + 12, WHITE, m->method, 76) + 4;
    const struct lab_qa *lists[2] = { m->pre, m->post };
    const char *titles[2] = { "Pre-experiment questions", "Post-experiment questions" };
    for (int l = 0; l < 2; l++) {
        if (!lists[l])
            continue;
        lab_label(8, y, YELLOW, "%s", titles[l]);
        y += 12;
        for (int i = 0; lists[l][i].q; i++) {
            char q[256];
            snprintf(q, sizeof q, "Q%d. %s", i + 1, lists[l][i].q);
            y = text_block(16, y, LIGHTCYAN, q, 76);
            y = text_block(32, y, LIGHTGRAY, lists[l][i].a, 74) + 2;
        }
    }
    footer("any key: back");
    return read_key(play_idle_ms);
}
