/* Frames shown with dos.h's sleep(), on the virtual clock in tests. */
#include <graphics.h>
#include <dos.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, i;
    initgraph(&gd, &gm, "");
    for (i = 1; i <= 4; i++) {
        setcolor(i + 8);
        circle(320, 240, i * 40);
        sleep(1);
    }
    getch();
    closegraph();
}
