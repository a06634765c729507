/*
 * test_kiosk.c BGILAB - `bgilab kiosk` on the memory backend, driven by
 * BGI_INPUT key scripts, with --snapshot-dir (the screen before every key it
 * reads: snapshot k is what the user sees when pressing key k).
 *
 * Expected text is drawn here with the same library (8x8 font) at the
 * places the kiosk's layout puts it, and compared pixel for pixel; views
 * are compared with `bgilab run NAME --out FILE.ppm` for the same
 * parameters (all but the kiosk's footer bar, the bottom 12 rows); a grid
 * view opens at its last step (`--step LAST`: 4 for the default line
 * (0,0)-(3,4), 7 for (0,0)-(7,4)).
 */
#include <graphics.h>
#include <barebgi.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"

extern char **environ;

static const char *bgilab;
static char tmp[] = "/tmp/test_kiosk.XXXXXX";

struct ppm {
    int w, h;
    unsigned char *rgb;
};

static int ppm_read(const char *path, struct ppm *p)
{
    FILE *f = fopen(path, "rb");
    p->rgb = NULL;
    if (!f)
        return -1;
    int max = 0;
    if (fscanf(f, "P6 %d %d %d", &p->w, &p->h, &max) != 3 || max != 255 || fgetc(f) == EOF ||
        p->w <= 0 || p->h <= 0 || p->w > 4096 || p->h > 4096) {
        fclose(f);
        return -1;
    }
    size_t n = (size_t)p->w * p->h * 3;
    p->rgb = malloc(n);
    int ok = p->rgb && fread(p->rgb, 1, n, f) == n;
    fclose(f);
    if (!ok) {
        free(p->rgb);
        p->rgb = NULL;
        return -1;
    }
    return 0;
}

static unsigned px(const struct ppm *p, int x, int y)
{
    const unsigned char *c = p->rgb + 3 * ((size_t)y * p->w + x);
    return (unsigned)c[0] << 16 | (unsigned)c[1] << 8 | c[2];
}

/* Runs bgilab with BGI_INPUT=keys and argv extra (NULL-ended); returns the
 * exit status. Kiosk snapshots go to tmp/snap (emptied first). */
static int run(const char *keys, const char *const *extra)
{
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf %s/snap && mkdir %s/snap", tmp, tmp);
    if (system(cmd) != 0)
        return -1;
    setenv("BGI_INPUT", keys, 1);
    /* A cross build's bgilab runs through meson's exe_wrapper (one word:
     * qemu-aarch64), as tests/exewrap.sh does for the scripts. */
    const char *wrapper = getenv("MESON_EXE_WRAPPER");
    const char *argv[32];
    int n = 0;
    if (wrapper && *wrapper)
        argv[n++] = wrapper;
    argv[n++] = bgilab;
    for (int i = 0; extra[i] && n < 31; i++)
        argv[n++] = extra[i];
    argv[n] = NULL;
    pid_t pid;
    if (posix_spawn(&pid, argv[0], NULL, NULL, (char **)argv, environ) != 0)
        return -1;
    int st;
    if (waitpid(pid, &st, 0) < 0)
        return -1;
    unsetenv("BGI_INPUT");
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static int kiosk(const char *keys, const char *idle)
{
    char dir[64];
    snprintf(dir, sizeof dir, "%s/snap", tmp);
    const char *argv[] = { "kiosk", "--idle", idle, "--snapshot-dir", dir, NULL };
    return run(keys, argv);
}

static int snap(int k, struct ppm *p)
{
    char path[128];
    snprintf(path, sizeof path, "%s/snap/%04d.ppm", tmp, k);
    return ppm_read(path, p);
}

static int nsnaps(void)
{
    int k = 0;
    for (;; k++) {
        char path[128];
        snprintf(path, sizeof path, "%s/snap/%04d.ppm", tmp, k);
        if (access(path, F_OK) != 0)
            return k;
    }
}

/* The expected picture of text in colour at (x, y) on background bg, drawn
 * with the library, compared with the same rectangle of s. */
static int text_on(const struct ppm *s, int x, int y, int color, int bg, const char *text)
{
    cleardevice();
    int x2 = x + 8 * (int)strlen(text);
    setfillstyle(SOLID_FILL, bg);
    bar(x, y, x2 - 1, y + 7);
    lab_label(x, y, color, "%s", text);
    int w = 640, h = 480;
    static unsigned want[640 * 480];
    if (bgi_visual_rgb(want, &w, &h) < 0 || w != s->w || h != s->h)
        return 0;
    for (int yy = y; yy < y + 8; yy++)
        for (int xx = x; xx < x2 && xx < w; xx++)
            if ((want[yy * w + xx] & 0xffffff) != px(s, xx, yy))
                return 0;
    return 1;
}

static int text_at(const struct ppm *s, int x, int y, int color, const char *text)
{
    return text_on(s, x, y, color, BLACK, text);
}

/* Nothing but black in the rectangle. */
static int blank(const struct ppm *s, int x, int y, int w, int h)
{
    for (int yy = y; yy < y + h; yy++)
        for (int xx = x; xx < x + w; xx++)
            if (px(s, xx, yy) != 0)
                return 0;
    return 1;
}

/* Which screen: the footers differ. */
static int is_menu(const struct ppm *s)
{
    return text_on(s, 4, 470, WHITE, BLUE, "Up/Down choose   Enter open   H help   Esc quit");
}

static int is_form(const struct ppm *s)
{
    return text_on(s, 4, 470, WHITE, BLUE, "Up/Down choose   Enter edit/run   H help   Esc back");
}

/* The menu: row i of the list at y = 40 + 14 i, the highlight bar
 * (CYAN, from y - 3) behind the selected row only. */
static int menu_row_y(int i) { return 40 + 14 * i; }

static int highlighted_row(const struct ppm *s)
{
    int found = -1;
    if (!is_menu(s))
        return -3;
    for (int i = 0; i < lab_module_count(); i++)
        if (px(s, 14, menu_row_y(i) - 2) == 0x00aaaa) {
            if (found >= 0)
                return -2; /* two bars */
            found = i;
        }
    return found;
}

/* The form of module m: its caption, then [ Run ] and one line per parameter. */
static int form_line_y(int i) { return 30 + 16 * i; }

static int same_but_footer(const struct ppm *a, const struct ppm *b)
{
    if (a->w != b->w || a->h != b->h)
        return 0;
    return memcmp(a->rgb, b->rgb, (size_t)a->w * (a->h - 12) * 3) == 0;
}

static int run_out_equals(const struct ppm *s, const char *const *args)
{
    char out[128];
    snprintf(out, sizeof out, "%s/run.ppm", tmp);
    const char *argv[32];
    int n = 0;
    argv[n++] = "run";
    for (int i = 0; args[i]; i++)
        argv[n++] = args[i];
    argv[n++] = "--out";
    argv[n++] = out;
    argv[n] = NULL;
    if (run("", argv) != 0)
        return 0;
    struct ppm r;
    if (ppm_read(out, &r) < 0)
        return 0;
    int same = same_but_footer(s, &r);
    free(r.rgb);
    return same;
}


/* Text drawn at charsize k (each 8x8 glyph pixel a k x k square) at (x, y)
 * of s, in colour on bg: the 640x480 rendering at (0, 0), scaled. */
static int text_scaled(const struct ppm *s, int x, int y, int k, int color, int bg, const char *text)
{
    cleardevice();
    int w1 = 8 * (int)strlen(text);
    setfillstyle(SOLID_FILL, bg);
    bar(0, 0, w1 - 1, 7);
    lab_label(0, 0, color, "%s", text);
    int w = 640, h = 480;
    static unsigned want[640 * 480];
    if (bgi_visual_rgb(want, &w, &h) < 0 || x + w1 * k > s->w || y + 8 * k > s->h)
        return 0;
    for (int yy = 0; yy < 8 * k; yy++)
        for (int xx = 0; xx < w1 * k; xx++)
            if ((want[(yy / k) * w + xx / k] & 0xffffff) != px(s, x + xx, y + yy))
                return 0;
    return 1;
}

/* The kiosk on a BGI_SIZE screen (the memory backend's stand-in for a panel). */
static int kiosk_sized(const char *keys, const char *size)
{
    setenv("BGI_SIZE", size, 1);
    int rc = kiosk(keys, "300");
    unsetenv("BGI_SIZE");
    return rc;
}

/* The menu laid out at scale k on a w x h screen: rows, bar, footer. */
static void check_menu_scaled(int w, int h, int k)
{
    struct ppm s;
    CHECK(kiosk_sized("{down}", w == 1280 ? "1280x800" : "1920x1080") == 0);
    if (snap(1, &s) < 0) {
        CHECK_MSG(0, "no kiosk snapshot at %dx%d", w, h);
        return;
    }
    CHECK_MSG(s.w == w && s.h == h, "kiosk screen %dx%d, want %dx%d", s.w, s.h, w, h);
    int n = lab_module_count();
    for (int i = 0; i < n; i++) {
        const struct lab_module *m = lab_module_at(i);
        char line[128];
        snprintf(line, sizeof line, "%5s  %s", m->number, m->title);
        int y = k * (40 + 14 * i);
        CHECK_MSG(text_scaled(&s, 20 * k, y, k, i == 1 ? BLACK : LIGHTGRAY, i == 1 ? CYAN : BLACK, line),
                  "%dx%d: menu row %d is not '%s' at scale %d", w, h, i, line, k);
    }
    CHECK(px(&s, 14 * k, k * (40 + 14) - 2 * k) == 0x00aaaa); /* the bar on row 1 */
    CHECK(px(&s, w - 13 * k, k * (40 + 14)) == 0x00aaaa);    /* as wide as the screen */
    CHECK_MSG(text_scaled(&s, 4 * k, h - 10 * k, k, WHITE, BLUE,
                          "Up/Down choose   Enter open   H help   Esc quit"),
              "%dx%d: no footer at the bottom", w, h);
    CHECK(px(&s, w - 1, h - 1) == 0x0000aa); /* the footer bar spans the screen */
    free(s.rgb);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_kiosk BGILAB\n");
        return 2;
    }
    bgilab = argv[1];
    if (!mkdtemp(tmp))
        return 1;
    setenv("BGI_BACKEND", "memory", 1);
    unsetenv("BGI_SNAPSHOT");
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    CHECK(graphresult() == grOk);
    struct ppm s;
    int n = lab_module_count();

    /* 1. No keys: the menu, then Esc (keys ran out) quits with status 0. */
    CHECK(kiosk("", "300") == 0);
    CHECK(nsnaps() == 1);
    CHECK(snap(0, &s) == 0);
    if (s.rgb) {
        CHECK(highlighted_row(&s) == 0);
        for (int i = 0; i < n; i++) {
            const struct lab_module *m = lab_module_at(i);
            char line[128];
            snprintf(line, sizeof line, "%5s  %s", m->number, m->title);
            CHECK_MSG(text_at(&s, 20, menu_row_y(i), i == 0 ? BLACK : LIGHTGRAY, line) || i == 0,
                      "menu row %d is not '%s'", i, line);
        }
        /* numbered as the manual: 1, 2, 3, ... 8, 8.1, 8.2, ... 13, 13.1, 13.2 */
        CHECK(text_at(&s, 20, menu_row_y(1), LIGHTGRAY, "    2  Line by the digital differential analyzer (DDA)"));
        CHECK(text_at(&s, 20, menu_row_y(8), LIGHTGRAY, "  8.1  Window-to-viewport mapping"));
        CHECK(text_at(&s, 20, menu_row_y(16), LIGHTGRAY, " 13.2  fillpoly with every fill style"));
        free(s.rgb);
    }

    /* 2. Arrows move the highlight bar (and wrap round). */
    CHECK(kiosk("{down}{down}{up}{up}{up}{end}{home}", "300") == 0);
    CHECK(nsnaps() == 8);
    /* before each key: 0, {down} 1, {down} 2, {up} 1, {up} 0, {up} wraps to the
     * last, {end} stays there, {home} 0 */
    int want_rows[8] = { 0, 1, 2, 1, 0, n - 1, n - 1, 0 };
    for (int k = 0; k < 8; k++) {
        if (snap(k, &s) < 0) {
            CHECK_MSG(0, "no snapshot %d", k);
            continue;
        }
        CHECK_MSG(highlighted_row(&s) == want_rows[k], "snapshot %d: bar on row %d, want %d", k,
                  highlighted_row(&s), want_rows[k]);
        free(s.rgb);
    }

    /* 3. Enter opens the form of bresenham-line (row 2) with the defaults;
     *    a bad x2 shows the message and does not run; a good one runs, and the
     *    view equals `bgilab run bresenham-line --x2 7 --out`; Esc, Esc back.
     *    Snapshot k is the screen before key k. */
    const char *keys = "{down}{down}\r"       /* 0 1 2: menu rows 0 1 2 */
                       "{down}{down}{down}\r" /* 3: form, Run; 4 x1; 5 y1; 6 x2 selected */
                       "\177abc\r"            /* 7: editing "3"; 8..11 typing */
                       "\r\1777\r"            /* 12: the form, message; 13..15 editing */
                       "{up}{up}{up}\r"       /* 16: form, x2 = 7; 17 18 19: up to Run */
                       "\e\e";                /* 20: the view; 21: the form */
    CHECK(kiosk(keys, "300") == 0);           /* 22: the menu, then keys ran out: Esc */
    CHECK_MSG(nsnaps() == 23, "%d snapshots", nsnaps());
    const struct lab_module *bl = lab_module_at(2);
    CHECK(!strcmp(bl->name, "bresenham-line"));
    if (snap(3, &s) == 0) {
        CHECK(is_form(&s));
        CHECK(text_at(&s, 20, form_line_y(1), LIGHTGRAY, "x1         0"));
        CHECK(text_at(&s, 20, form_line_y(2), LIGHTGRAY, "y1         0"));
        CHECK(text_at(&s, 20, form_line_y(3), LIGHTGRAY, "x2         3"));
        CHECK(text_at(&s, 20, form_line_y(4), LIGHTGRAY, "y2         4"));
        free(s.rgb);
    }
    int msg_y = form_line_y(bl->nparams + 1) + 24;
    const char *msg = "--x2: 'abc' is not an integer (expected -10000..10000)";
    if (snap(12, &s) == 0) {
        CHECK(is_form(&s));
        CHECK_MSG(text_at(&s, 20, msg_y, LIGHTRED, msg), "no validation message");
        CHECK(text_on(&s, 20, form_line_y(3), BLACK, CYAN, "x2         3")); /* unchanged */
        free(s.rgb);
    }
    if (snap(16, &s) == 0) {
        CHECK(is_form(&s));
        CHECK(text_on(&s, 20, form_line_y(3), BLACK, CYAN, "x2         7"));
        CHECK(blank(&s, 20, msg_y, 8 * (int)strlen(msg), 8)); /* message gone */
        free(s.rgb);
    }
    if (snap(20, &s) == 0) {
        const char *args[] = { "bresenham-line", "--x2", "7", "--step", "7", NULL };
        CHECK_MSG(run_out_equals(&s, args), "kiosk view differs from bgilab run --x2 7 --out");
        const char *defaults[] = { "bresenham-line", "--step", "4", NULL };
        CHECK(!run_out_equals(&s, defaults));
        free(s.rgb);
    }
    if (snap(21, &s) == 0) {
        CHECK(is_form(&s));
        CHECK(text_on(&s, 20, form_line_y(0), BLACK, CYAN, "[ Run ]"));
        CHECK(text_at(&s, 20, form_line_y(3), LIGHTGRAY, "x2         7"));
        free(s.rgb);
    }
    if (snap(22, &s) == 0) {
        CHECK(highlighted_row(&s) == 2);
        free(s.rgb);
    }

    /* 4. A scene without steps: transform2d (row 6), angle (form line 5)
     *    90 -> 30; then no more keys: the view, Esc to the form, Esc to the
     *    menu (a kbhit loop sees Esc every 10 s of virtual time), Esc quits. */
    const struct lab_module *t2 = lab_module_at(6);
    CHECK(!strcmp(t2->name, "transform2d") && !strcmp(t2->params[4].name, "angle"));
    CHECK(kiosk("{down}{down}{down}{down}{down}{down}\r"
                "{down}{down}{down}{down}{down}\r\177\17730\r{up}{up}{up}{up}{up}\r", "300") == 0);
    int last = nsnaps();
    CHECK_MSG(last == 27, "%d snapshots", last); /* 24 keys, view, form, menu */
    if (snap(24, &s) == 0) {
        const char *args[] = { "transform2d", "--angle", "30", NULL };
        CHECK_MSG(run_out_equals(&s, args), "kiosk view differs from bgilab run transform2d --angle 30 --out");
        free(s.rgb);
    }
    if (snap(25, &s) == 0) {
        CHECK(is_form(&s));
        CHECK(text_at(&s, 20, form_line_y(5), LIGHTGRAY, "angle      30"));
        free(s.rgb);
    }
    if (snap(26, &s) == 0) {
        CHECK(highlighted_row(&s) == 6);
        free(s.rgb);
    }

    /* 5. The idle timeout (virtual clock): in a view, no more keys: after 2 s
     *    the kiosk is back at the menu, not the form. */
    CHECK(kiosk("{down}{down}\r\r", "2") == 0);
    CHECK_MSG(nsnaps() == 6, "%d snapshots", nsnaps());
    if (snap(4, &s) == 0) {
        const char *args[] = { "bresenham-line", "--step", "4", NULL };
        CHECK(run_out_equals(&s, args));
        free(s.rgb);
    }
    if (snap(5, &s) == 0) {
        CHECK_MSG(highlighted_row(&s) == 2, "after the timeout: not the menu");
        free(s.rgb);
    }
    /* In the form the timeout also goes back to the menu. */
    CHECK(kiosk("{down}\r", "2") == 0);
    CHECK_MSG(nsnaps() == 4, "%d snapshots", nsnaps());
    if (snap(3, &s) == 0) {
        CHECK(highlighted_row(&s) == 1);
        free(s.rgb);
    }
    /* --idle 0: the view's Esc (keys ran out) goes back to the form. */
    CHECK(kiosk("{down}{down}\r\r", "0") == 0);
    if (snap(5, &s) == 0) {
        CHECK(is_form(&s));
        free(s.rgb);
    }

    /* 6. Full screen: bgilab's own screens use the whole panel, the 8x8 text
     *    at scale 2 (16 pixels tall) on 1280x800 and on 1920x1080. */
    check_menu_scaled(1280, 800, 2);
    check_menu_scaled(1920, 1080, 2);
    /* ... and the form there: a value typed replaces the old one. */
    CHECK(kiosk_sized("{down}{down}\r{down}{down}{down}7\r", "1280x800") == 0);
    if (snap(8, &s) == 0) {
        CHECK(s.w == 1280 && s.h == 800);
        CHECK(text_scaled(&s, 40, 2 * form_line_y(3), 2, BLACK, CYAN, "x2         7"));
        CHECK(text_scaled(&s, 40, 2 * form_line_y(1), 2, LIGHTGRAY, BLACK, "x1         0"));
        free(s.rgb);
    }

    /* 7. Forms at 640x480: typing on a field replaces its value (7 on x2 = 3
     *    gives 7, not 37), ranges are shown, the view runs with it. */
    CHECK(kiosk("{down}{down}\r{down}{down}{down}7\r{up}{up}{up}\r\e\e", "300") == 0);
    CHECK_MSG(nsnaps() == 15, "%d snapshots", nsnaps());
    if (snap(6, &s) == 0) {
        CHECK(text_on(&s, 20, form_line_y(3), BLACK, CYAN, "x2         3"));
        CHECK(text_on(&s, 451, form_line_y(3), BLACK, CYAN, "integer -10000..10000"));
        CHECK(text_at(&s, 451, form_line_y(1), DARKGRAY, "integer -10000..10000"));
        free(s.rgb);
    }
    if (snap(8, &s) == 0) {
        CHECK(is_form(&s));
        CHECK(text_on(&s, 20, form_line_y(3), BLACK, CYAN, "x2         7"));
        free(s.rgb);
    }
    if (snap(12, &s) == 0) {
        const char *args[] = { "bresenham-line", "--x2", "7", "--step", "7", NULL };
        CHECK_MSG(run_out_equals(&s, args), "typed 7: the view differs from bgilab run --x2 7");
        free(s.rgb);
    }
    /*    A message longer than a line is wrapped, not cut at 76 characters. */
    CHECK(kiosk("{down}{down}\r{down}{down}{down}"
                "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\r", "300") == 0);
    int last_snap = nsnaps() - 2; /* the form with the message, then the menu */
    if (snap(last_snap, &s) == 0) {
        CHECK(is_form(&s));
        CHECK_MSG(text_at(&s, 20, msg_y, LIGHTRED,
                          "--x2: 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa' is not"),
                  "the message's first line");
        CHECK_MSG(text_at(&s, 20, msg_y + 10, LIGHTRED, "an integer (expected -10000..10000)"),
                  "the message's second line");
        free(s.rgb);
    }
    /*    Choices: Left/Right cycle through the words, which are listed. */
    CHECK(kiosk("{down}{down}{down}{down}{down}{down}\r{down}{left}{left}{left}{right}", "300") == 0);
    /* snapshot 8: rotate-pivot; Left: 9 rotate, 10 translate, 11 composite (round); Right: 12 */
    const char *const ops[] = { "rotate-pivot", "rotate", "translate", "composite", "translate" };
    for (int k = 8; k <= 12; k++)
        if (snap(k, &s) == 0) {
            char line[64];
            snprintf(line, sizeof line, "op         %-13s", ops[k - 8]);
            CHECK_MSG(text_on(&s, 20, form_line_y(1), BLACK, CYAN, line), "snapshot %d: not '%s'", k, line);
            if (k == 9) {
                CHECK(text_on(&s, 4, 470, WHITE, BLUE, "Up/Down choose   Left/Right change   Enter run"));
                int help_y = form_line_y(t2->nparams + 1) + 8;
                CHECK_MSG(text_at(&s, 20, help_y + 20, WHITE,
                                  "translate [rotate] rotate-pivot scale scale-fixed reflect-x reflect-y"),
                          "the choices are not listed with the current one in brackets");
            }
            free(s.rgb);
        }

    /* 8. --no-quit (the service's command line): Esc and q on the menu do
     *    nothing, the footer does not offer them, Esc still goes back from
     *    the form; when the script has run out it ends (status 0). Without
     *    it the first Esc ends the kiosk. */
    {
        char dir[64];
        snprintf(dir, sizeof dir, "%s/snap", tmp);
        const char *no_quit[] = { "kiosk", "--no-quit", "--snapshot-dir", dir, NULL };
        /* before: 0 Esc, 1 q, 2 Esc, 3 {down}, 4 q, 5 Enter, 6 Esc (form), 7 Esc (menu); 8 the end */
        CHECK(run("\eq\e{down}q\r\e\e", no_quit) == 0);
        CHECK_MSG(nsnaps() == 9, "--no-quit: %d snapshots, want 9", nsnaps());
        const int rows[9] = { 0, 0, 0, 0, 1, 1, -1, 1, 1 };
        for (int k = 0; k < 9; k++) {
            if (snap(k, &s) < 0) {
                CHECK_MSG(0, "--no-quit: no snapshot %d", k);
                continue;
            }
            if (rows[k] >= 0) {
                /* the footer, then blue where "   Esc quit" was */
                CHECK_MSG(text_on(&s, 4, 470, WHITE, BLUE, "Up/Down choose   Enter open   H help           "),
                          "--no-quit: snapshot %d: not the menu's footer without Esc quit", k);
                /* the highlighted row: the bar colour at the row's left */
                int found = -1;
                for (int i = 0; i < n; i++)
                    if (px(&s, 14, menu_row_y(i) - 2) == 0x00aaaa)
                        found = found < 0 ? i : -2;
                CHECK_MSG(found == rows[k], "--no-quit: snapshot %d: bar on row %d, want %d", k, found, rows[k]);
            } else
                CHECK_MSG(is_form(&s), "--no-quit: snapshot %d: not the form", k);
            free(s.rgb);
        }
        CHECK(kiosk("\e{down}", "300") == 0);
        CHECK_MSG(nsnaps() == 1, "without --no-quit: %d snapshots, want 1 (Esc ends it)", nsnaps());
    }

    closegraph();
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmp);
    if (system(cmd) != 0)
        return 1;
    return check_done("test_kiosk");
}
