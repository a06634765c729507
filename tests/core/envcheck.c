/*
 * envcheck.c - a lab program for envcheck.py: what the environment makes
 * of it. Prints "ran WxH" once initgraph succeeded, then reads as many keys
 * as argv[1] says (printing each as "key N"), draws a line, and ends with
 * closegraph. argv[1] "wait": loops on delay(10) until a signal ends it;
 * "spin": loops without calling the library at all; "text": no initgraph,
 * a kbhit() wait, getch() and a kbhit() flush in text mode; "textwait":
 * text mode waiting on after its input ran out; "ignore":
 * initgraph's result not looked at, as many lab programs do.
 */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "textwait") == 0) {
        /* a second wait after the script ran out, then a loop that only
         * 'q' would end: both must end (Esc; then the idle rule) */
        while (!kbhit())
            ;
        printf("key %d\n", getch());
        while (!kbhit())
            ;
        printf("then %d\n", getch());
        fflush(stdout);
        for (;;)
            if (kbhit() && getch() == 'q')
                break;
        printf("q came\n");
        return 4;
    }
    if (argc > 1 && strcmp(argv[1], "text") == 0) {
        while (!kbhit())
            ;
        printf("key %d\n", getch());
        while (kbhit())
            getch();
        printf("flushed\n");
        return 0;
    }
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    if (argc > 1 && strcmp(argv[1], "ignore") == 0) {
        line(0, 0, 10, 10);
        printf("getch %d\n", getch());
        closegraph();
        return 0;
    }
    int err = graphresult();
    if (err != grOk) {
        printf("initgraph: %s\n", grapherrormsg(err));
        return 1; /* Borland's example: exit(1) */
    }
    printf("ran %dx%d\n", getmaxx() + 1, getmaxy() + 1);
    fflush(stdout);
    setcolor(YELLOW);
    line(0, 0, getmaxx(), getmaxy());
    if (argc > 1 && strcmp(argv[1], "wait") == 0) {
        printf("waiting\n");
        fflush(stdout);
        for (;;)
            delay(10);
    }
    if (argc > 1 && strcmp(argv[1], "spin") == 0) {
        printf("waiting\n");
        fflush(stdout);
        for (volatile unsigned long n = 0;; n++)
            ;
    }
    int keys = argc > 1 ? atoi(argv[1]) : 0;
    for (int i = 0; i < keys; i++)
        printf("key %d\n", getch());
    closegraph();
    return 0;
}
