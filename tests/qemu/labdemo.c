/*
 * labdemo.c - a lab-style graphics.h program for the qemu tests (linked
 * statically), also run on the host with BGI_BACKEND=memory to render what
 * the screen must show. Only graphics.h, barebgi.h and stdio, as a student
 * program would use them.
 *
 *   labdemo show            initgraph(DETECT), then the steps shapes, palette,
 *                           hidden, flip, back; after each it prints
 *                           "@@LAB <step>" on stderr and waits with getch(),
 *                           printing "@@KEY <step> <a> <b>" (b: the second
 *                           byte of an extended key, else -1)
 *   labdemo upto STEP       the same steps up to STEP, then closegraph (for
 *                           BGI_SNAPSHOT on the host); STEP may be "ask"
 *   labdemo ask             draws, printf("x? "), scanf("%d"), draws with it,
 *                           prints "@@LAB ask", then reads keys up to Esc and
 *                           prints them as "@@KEYS ask k1 k2 ..." on stderr
 *   labdemo loop            draws, prints "@@LAB loop", loops forever (no kbhit)
 *   labdemo hold close|wait|segv
 *                           draws, prints "@@HELD <pid> <backend>" on stdout;
 *                           on SIGCONT closegraph / (wait: until a signal) /
 *                           crashes with a NULL write
 *   labdemo mouse           draws the shapes, prints "@@MOUSE ready <mousex>
 *                           <mousey>", waits with getch() (the host moves the
 *                           mouse, takes screendumps, clicks, presses a key),
 *                           then prints "@@CLICK <key> <ismouseclick> <x> <y>
 *                           <mousex> <mousey>" from getmouseclick(WM_LBUTTONDOWN),
 *                           then "@@INT33 <buttons> <x> <y> <installed> <buttons>"
 *                           from int86(0x33) functions 3 and 0
 *   labdemo echo            draws the shapes, prints "@@ECHO <pid>" on stderr, then
 *                           "@@GOT <k>" for every getch() value until Esc (27)
 *                           (the hotplug and SYN_DROPPED tests)
 *   labdemo hash            draws the shapes, prints "@@BACKEND <name>" and
 *                           "@@HASH <fnv1a of the visible RGB>" on stdout
 *   labdemo crtmode         draws, printf("in graphics"), "@@LAB crtmode-graphics",
 *                           getch; restorecrtmode, printf("in text mode"),
 *                           "@@CRT text <getgraphmode()> <graphresult()>",
 *                           getch; setgraphmode
 *                           with the mode saved before, draws, printf("back"),
 *                           "@@LAB crtmode-back", getch, closegraph; every key
 *                           as "@@KEY <step> <k> -1" (on a console with stdout
 *                           on the VT: printf through the DOS text layer)
 *   labdemo sound           initgraph, then Turbo C's siren in two notes:
 *                           sound(440), delay(600), nosound(), delay(2000),
 *                           sound(880), delay(600), nosound(), delay(2000);
 *                           "@@SOUND <step>" on stderr before each (the host
 *                           hears QEMU's PC speaker through a wav file)
 *   labdemo maxsize         "@@MAXSIZE before <getmaxwidth> <getmaxheight>"
 *                           before initgraph (what the display reports), then
 *                           "@@MAXSIZE open <w> <h>" with the display open
 * Options before the command: --uid N --gid N (drop privileges first).
 */
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "barebgi.h"
#include "dos.h"
#include "graphics.h"
#include "guest_user.h"

static const char *const steps[] = { "shapes", "palette", "hidden", "flip", "back", NULL };

static void step_shapes(void)
{
    setcolor(YELLOW);
    line(0, 0, 639, 479);
    setcolor(LIGHTRED);
    circle(320, 240, 100);
    setcolor(GREEN);
    rectangle(20, 300, 200, 460);
    setlinestyle(DASHED_LINE, 0, THICK_WIDTH);
    setcolor(WHITE);
    line(20, 50, 620, 80);
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    setfillstyle(SOLID_FILL, LIGHTBLUE);
    bar(400, 300, 500, 380);
    setfillstyle(HATCH_FILL, MAGENTA);
    bar(510, 300, 620, 380);
    setfillstyle(XHATCH_FILL, CYAN);
    setcolor(LIGHTGREEN);
    int poly[] = { 40, 120, 200, 110, 240, 220, 120, 260, 60, 200, 40, 120 };
    fillpoly(6, poly);
    setcolor(WHITE);
    circle(110, 380, 50);
    setfillstyle(INTERLEAVE_FILL, BROWN);
    floodfill(110, 380, WHITE);
    setcolor(RED); /* recoloured by the palette step */
    bar3d(260, 390, 360, 450, 15, 1);
    setcolor(LIGHTCYAN);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    outtextxy(250, 20, "barebgi lab test");
    setcolor(LIGHTMAGENTA);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(250, 100, "Hello, BGI");
    settextstyle(DEFAULT_FONT, VERT_DIR, 1);
    setcolor(RED);
    outtextxy(630, 300, "vertical");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}

static void step(int i)
{
    switch (i) {
    case 0: step_shapes(); break;
    case 1: /* what is drawn in 0 and RED changes colour on the screen */
        setbkcolor(BLUE);
        setpalette(RED, EGA_LIGHTGREEN);
        break;
    case 2: /* drawing on the hidden page shows nothing */
        setactivepage(1);
        setbkcolor(BLUE);
        cleardevice();
        setfillstyle(WIDE_DOT_FILL, YELLOW);
        bar(50, 50, 590, 430);
        setcolor(WHITE);
        settextstyle(DEFAULT_FONT, HORIZ_DIR, 3);
        outtextxy(100, 200, "page one");
        settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
        break;
    case 3: setvisualpage(1); break;
    case 4:
        setvisualpage(0);
        setactivepage(0);
        setcolor(WHITE);
        outtextxy(250, 40, "back on page 0");
        break;
    }
}

static int step_index(const char *name)
{
    for (int i = 0; steps[i]; i++)
        if (strcmp(steps[i], name) == 0)
            return i;
    return -1;
}

static int open_graph(void)
{
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    int err = graphresult();
    if (err != grOk) {
        fprintf(stderr, "@@FAIL initgraph %s\n", grapherrormsg(err));
        return -1;
    }
    return 0;
}

/* Waits for a key: the host takes its screendump first, then sends one. */
static void marker(const char *name)
{
    delay(1); /* presents: what the host dumps is on the screen */
    fprintf(stderr, "@@LAB %s\n", name);
}

static void ask_draw(int n)
{
    setcolor(YELLOW);
    rectangle(100, 200, 540, 420);
    setfillstyle(SOLID_FILL, n > 0 ? GREEN : RED);
    bar(110, 300, 110 + n * 10, 320);
}

static int cmd_ask(bool expect)
{
    if (open_graph())
        return 1;
    int n = 0;
    if (expect) {
        /* What the DOS text layer shows on a real console (stdout is the VT):
         * LIGHTGRAY 8x8 cells from the top left, the echo of "42" and Enter. */
        n = 42;
        setcolor(LIGHTGRAY);
        outtextxy(0, 0, "x? 42");
        outtextxy(0, 8, "got 42");
        ask_draw(n);
        closegraph();
        return 0;
    }
    printf("x? ");
    fprintf(stderr, "@@WANTKEYS 42\n");
    if (scanf("%d", &n) != 1)
        n = -1;
    ask_draw(n);
    printf("got %d\n", n);
    marker("ask");
    char line[512];
    int len = snprintf(line, sizeof line, "@@KEYS ask");
    for (;;) {
        int k = getch();
        if (len < (int)sizeof line - 8)
            len += snprintf(line + len, sizeof line - (size_t)len, " %d", k);
        if (k == 27)
            break;
    }
    fprintf(stderr, "%s\n", line);
    closegraph();
    return 0;
}

static void crt_draw(bool again)
{
    setcolor(YELLOW);
    rectangle(100, 200, 540, 420);
    setfillstyle(SOLID_FILL, again ? LIGHTBLUE : GREEN);
    bar(120, 240, again ? 300 : 500, 300);
    if (again) {
        setcolor(LIGHTRED);
        circle(420, 330, 60);
    }
}

static void crt_key(const char *step)
{
    int k = getch();
    fprintf(stderr, "@@KEY %s %d -1\n", step, k);
}

/* restorecrtmode and back, as Borland's example does it: the mode saved
 * before (getgraphmode needs graphics mode). */
static int cmd_crtmode(const char *upto)
{
    if (open_graph())
        return 1;
    if (upto) {
        /* What the screen must show: the text layer's LIGHTGRAY 8x8 cells
         * from the top left (after setgraphmode: a cleared screen, the
         * cursor at the top left again). */
        bool back = strcmp(upto, "crtmode-back") == 0;
        crt_draw(back);
        setcolor(LIGHTGRAY);
        outtextxy(0, 0, back ? "back" : "in graphics");
        closegraph();
        return 0;
    }
    crt_draw(false);
    printf("in graphics\n");
    fflush(stdout);
    marker("crtmode-graphics");
    crt_key("crtmode-graphics");
    int mode = getgraphmode();
    restorecrtmode();
    printf("in text mode\n");
    fflush(stdout);
    /* getgraphmode in text mode: -1 (grNoInitGraph), recorded for
     * graphresult, which reads and clears it before setgraphmode's. */
    int textmode = getgraphmode();
    fprintf(stderr, "@@CRT text %d %d\n", textmode, graphresult());
    crt_key("crtmode-text");
    setgraphmode(mode);
    int err = graphresult();
    if (err != grOk) {
        fprintf(stderr, "@@FAIL setgraphmode %s\n", grapherrormsg(err));
        closegraph();
        return 1;
    }
    crt_draw(true);
    printf("back\n");
    fflush(stdout);
    marker("crtmode-back");
    crt_key("crtmode-back");
    closegraph();
    return 0;
}

static volatile sig_atomic_t got_cont;
static void on_cont(int sig) { (void)sig; got_cont = 1; }

static int cmd_hold(const char *how)
{
    signal(SIGINT, SIG_DFL); /* as a foreground program (see bgiprobe hold) */
    alarm(60);
    struct sigaction sa = { .sa_handler = on_cont };
    sigaction(SIGCONT, &sa, NULL);
    if (open_graph())
        return 1;
    step_shapes();
    delay(1);
    printf("@@HELD %d %s\n", (int)getpid(), bgi_backend_name());
    fflush(stdout);
    if (strcmp(how, "wait") == 0)
        for (;;)
            pause();
    while (!got_cont)
        pause();
    if (strcmp(how, "segv") == 0) {
        volatile int *p = NULL;
        *p = 1;
    }
    closegraph();
    return 0;
}

static int cmd_mouse(void)
{
    if (open_graph())
        return 1;
    step_shapes();
    delay(1);
    fprintf(stderr, "@@MOUSE ready %d %d\n", mousex(), mousey());
    int k = getch();
    int had = ismouseclick(WM_LBUTTONDOWN), x = -1, y = -1;
    getmouseclick(WM_LBUTTONDOWN, &x, &y);
    fprintf(stderr, "@@CLICK %d %d %d %d %d %d\n", k, had, x, y, mousex(), mousey());
    /* the same mouse through dos.h's INT 33h, as hand-written mouse code asks */
    union REGS r;
    r.x.ax = 3;
    int86(0x33, &r, &r);
    int b = r.x.bx, ix = r.x.cx, iy = r.x.dx;
    r.x.ax = 0;
    int86(0x33, &r, &r);
    fprintf(stderr, "@@INT33 %d %d %d %d %d\n", b, ix, iy, r.x.ax == 0xFFFF, r.x.bx);
    closegraph();
    return 0;
}

static int cmd_echo(void)
{
    alarm(120); /* never outlive the test */
    if (open_graph())
        return 1;
    step_shapes();
    delay(1);
    fprintf(stderr, "@@ECHO %d\n", (int)getpid());
    int k;
    do {
        k = getch();
        fprintf(stderr, "@@GOT %d\n", k);
    } while (k != 27);
    closegraph();
    return 0;
}

static int cmd_hash(void)
{
    if (open_graph())
        return 1;
    step_shapes();
    static unsigned rgb[640 * 480];
    int w = 0, h = 0;
    if (bgi_visual_rgb(rgb, &w, &h) < 0 || w != 640 || h != 480) {
        printf("@@FAIL visual_rgb %dx%d\n", w, h);
        return 1;
    }
    unsigned hash = 2166136261u;
    for (int i = 0; i < w * h; i++)
        hash = (hash ^ (rgb[i] & 0xffffffu)) * 16777619u;
    printf("@@BACKEND %s\n@@HASH %08x\n", bgi_backend_name(), hash);
    fflush(stdout);
    closegraph();
    return 0;
}

static int cmd_sound(void)
{
    if (open_graph())
        return 1;
    step_shapes();
    static const unsigned notes[2] = {440, 880};
    for (int i = 0; i < 2; i++) {
        fprintf(stderr, "@@SOUND %u\n", notes[i]);
        sound(notes[i]);
        delay(600);
        nosound();
        fprintf(stderr, "@@SOUND off\n");
        delay(2000); /* long: a tone that did not stop shows in the wav */
    }
    closegraph();
    return 0;
}

static int cmd_maxsize(void)
{
    fprintf(stderr, "@@MAXSIZE before %d %d\n", getmaxwidth(), getmaxheight());
    if (open_graph())
        return 1;
    fprintf(stderr, "@@MAXSIZE open %d %d\n", getmaxwidth(), getmaxheight());
    closegraph();
    return 0;
}

int main(int argc, char **argv)
{
    int a = 1;
    if (guest_user_options(argc, argv, &a) < 0)
        return 2;
    const char *cmd = a < argc ? argv[a] : "show";
    const char *arg = a + 1 < argc ? argv[a + 1] : NULL;
    if (strcmp(cmd, "ask") == 0)
        return cmd_ask(false);
    if (strcmp(cmd, "upto") == 0 && arg && strcmp(arg, "ask") == 0)
        return cmd_ask(true);
    if (strcmp(cmd, "crtmode") == 0)
        return cmd_crtmode(NULL);
    if (strcmp(cmd, "upto") == 0 && arg && strncmp(arg, "crtmode-", 8) == 0)
        return cmd_crtmode(arg);
    if (strcmp(cmd, "loop") == 0) {
        if (open_graph())
            return 1;
        step_shapes();
        marker("loop");
        for (volatile unsigned long i = 0;; i++)
            ;
    }
    if (strcmp(cmd, "hold") == 0)
        return cmd_hold(arg ? arg : "close");
    if (strcmp(cmd, "hash") == 0)
        return cmd_hash();
    if (strcmp(cmd, "mouse") == 0)
        return cmd_mouse();
    if (strcmp(cmd, "echo") == 0)
        return cmd_echo();
    if (strcmp(cmd, "sound") == 0)
        return cmd_sound();
    if (strcmp(cmd, "maxsize") == 0)
        return cmd_maxsize();
    int upto = -1;
    if (strcmp(cmd, "upto") == 0) {
        /* loop draws what shapes draws */
        upto = arg ? step_index(strcmp(arg, "loop") == 0 ? "shapes" : arg) : -1;
        if (upto < 0)
            return 2;
    } else if (strcmp(cmd, "show") != 0) {
        fprintf(stderr, "usage: labdemo [--uid N] [--gid N] show|upto STEP|ask|crtmode|loop|hold HOW|hash|echo|sound|maxsize\n");
        return 2;
    }
    if (open_graph())
        return 1;
    for (int i = 0; steps[i]; i++) {
        step(i);
        if (i == upto)
            break;
        if (upto >= 0)
            continue;
        marker(steps[i]);
        int k = getch(), k2 = -1;
        if (k == 0)
            k2 = getch();
        fprintf(stderr, "@@KEY %s %d %d\n", steps[i], k, k2);
    }
    closegraph();
    return 0;
}
