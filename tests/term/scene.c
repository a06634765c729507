/*
 * scene.c - the fixed scene the terminal tests look at, then keys and
 * mouse clicks (getmouseclick, then mousex/mousey) reported to the file named by TERMTEST_LOG (one per line),
 * until 'q' ('p' prints on the graphics screen, 'r' restorecrtmode and
 * prints, 'g' back to graphics, 'c' crashes, 'n' logs a notice: readimagefile of a
 * file that is not there, 's' scanf of a number on the graphics screen, 'm' a
 * small change: a cyan 32x32 square in the picture's bottom right corner). "scene N" plays N animation frames
 * (delay(1) each) first. On the 640x480 VGAHI canvas: 16 colour bars
 * across the top (40 x 120 each), a white frame, a filled red circle, a
 * yellow diagonal, and a green bar whose top edge is in the middle of a
 * tmux cell of a 160x60 window (half blocks there).
 */
#include <graphics.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static FILE *logf_;

static void note(const char *what, int a, int b)
{
    if (!logf_)
        return;
    fprintf(logf_, "%s %d %d\n", what, a, b);
    fflush(logf_);
}

static void scene(void)
{
    for (int i = 0; i < 16; i++) {
        setfillstyle(SOLID_FILL, i);
        bar(i * 40, 0, i * 40 + 39, 119);
    }
    setcolor(WHITE);
    rectangle(8, 136, 631, 471);
    setfillstyle(SOLID_FILL, RED);
    setcolor(RED);
    fillellipse(160, 300, 80, 80);
    setcolor(YELLOW);
    line(300, 160, 620, 460);
    setfillstyle(SOLID_FILL, GREEN);
    bar(400, 164, 559, 263);
}

int main(int argc, char **argv)
{
    const char *log = getenv("TERMTEST_LOG");
    logf_ = log ? fopen(log, "w") : NULL;
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    int err = graphresult();
    if (err != grOk) {
        note("initgraph-failed", err, 0);
        return 1;
    }
    scene();
    int frames = argc > 1 ? atoi(argv[1]) : 0;
    for (int f = 0; f < frames; f++) {
        setfillstyle(SOLID_FILL, f & 1 ? LIGHTBLUE : MAGENTA);
        bar(40, 400, 71, 431);
        delay(1);
    }
    note("pid", (int)getpid(), 0);
    note("ready", getmaxx() + 1, getmaxy() + 1);
    for (;;) {
        while (!kbhit()) {
            int x, y;
            if (ismouseclick(WM_LBUTTONDOWN)) {
                getmouseclick(WM_LBUTTONDOWN, &x, &y);
                note("click", x, y);
                note("at", mousex(), mousey());
            }
            delay(10);
        }
        int c = getch();
        note("key", c, 0);
        if (c == 'q')
            break;
        if (c == 'p') { /* the DOS text layer on the graphics screen */
            printf("hello");
            fflush(stdout);
        } else if (c == 'r') { /* text mode, as Borland's own example does */
            restorecrtmode();
            printf("TEXTMODE\n");
            fflush(stdout);
        } else if (c == 's') { /* the DOS text layer reads too */
            int v = -1;
            if (scanf("%d", &v) != 1)
                v = -2;
            note("scanf", v, 0);
        } else if (c == 'n') { /* a library notice while the picture is shown */
            readimagefile("no-such-image.png", 0, 0, 10, 10);
        } else if (c == 'm') { /* a small damaged area in the last cells of the picture */
            setfillstyle(SOLID_FILL, CYAN);
            bar(608, 448, 639, 479);
        } else if (c == 'c') { /* a crash */
            raise(SIGSEGV);
        } else if (c == 'g') {
            setgraphmode(getgraphmode());
            scene();
        }
    }
    closegraph();
    note("closed", 0, 0);
    return 0;
}
