/*
 * envcheck.c - a lab program for envcheck.py: what the environment makes
 * of it. Prints "ran WxH" once initgraph succeeded, then reads as many keys
 * as argv[1] says (printing each as "key N"), draws a line, and ends with
 * closegraph. argv[1] "wait": loops on delay(10) until a signal ends it;
 * "spin": loops without calling the library at all.
 */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(int argc, char **argv)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    int err = graphresult();
    if (err != grOk) {
        printf("initgraph: %s\n", grapherrormsg(err));
        return 3;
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
