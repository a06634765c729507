/*
 * pcprog.c - a lab program as a user builds it against an installed
 * barebgi, through barebgi.pc only (test_pkgconfig.sh). It checks what it
 * drew with getpixel; closegraph writes BGI_SNAPSHOT, which the script
 * checks byte by byte.
 */
#include <graphics.h>
#include <stdio.h>

int main(void)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk) {
        fprintf(stderr, "pcprog: initgraph: %s\n", grapherrormsg(graphresult()));
        return 1;
    }
    setcolor(YELLOW);
    line(10, 10, 100, 10);
    setfillstyle(SOLID_FILL, RED);
    bar(200, 200, 209, 209);
    int ok = getmaxx() == 639 && getpixel(10, 10) == YELLOW && getpixel(100, 10) == YELLOW &&
             getpixel(101, 10) == BLACK && getpixel(205, 205) == RED && getpixel(210, 205) == BLACK;
    closegraph();
    puts(ok ? "pcprog: drew as asked" : "pcprog: wrong pixels");
    return ok ? 0 : 1;
}
