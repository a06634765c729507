/*
 * scene.c - the fixed scene the terminal tests look at, then keys and
 * mouse clicks reported to the file named by TERMTEST_LOG (one per line),
 * until 'q'. "scene.c N" draws an animation of N frames first (bench and
 * the frame-rate test). Drawn on the canvas (VGAHI 640x480):
 *   16 colour bars across the top (40 x 120 each), a white frame, a filled
 *   red circle, a yellow diagonal, and a green rectangle whose top edge is
 *   in the middle of a tmux cell (half blocks).
 */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static FILE *logf_;

static void note(const char *fmt, int a, int b)
{
    if (!logf_)
        return;
    fprintf(logf_, fmt, a, b);
    fputc('\n', logf_);
    fflush(logf_);
}

int main(int argc, char **argv)
{
    const char *log = getenv("TERMTEST_LOG");
    logf_ = log ? fopen(log, "w") : NULL;
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk) {
        note("initgraph failed %d%d", graphresult(), 0);
        return 1;
    }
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
    int frames = argc > 1 ? atoi(argv[1]) : 0;
    for (int f = 0; f < frames; f++) {
        setfillstyle(SOLID_FILL, f & 1 ? LIGHTBLUE : MAGENTA);
        bar(40, 400, 71, 431);
        delay(1);
    }
    note("ready %d %d", getmaxx() + 1, getmaxy() + 1);
    for (;;) {
        while (!kbhit()) {
            int x, y;
            if (ismouseclick(WM_LBUTTONDOWN)) {
                getmouseclick(WM_LBUTTONDOWN, &x, &y);
                note("click %d %d", x, y);
            }
            delay(10);
        }
        int c = getch();
        note("key %d%.0d", c, 0);
        if (c == 'q')
            break;
        if (c == 'p') { /* the DOS text layer on the graphics screen */
            printf("hello");
            fflush(stdout);
        }
    }
    closegraph();
    note("closed %d%.0d", 0, 0);
    return 0;
}
