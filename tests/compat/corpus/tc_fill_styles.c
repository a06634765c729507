/* The twelve fill patterns in a grid, labelled with itoa. */
#include <graphics.h>
#include <stdlib.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, i, x, y;
    char num[8];
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (i = 0; i < 12; i++) {
        x = 20 + (i % 4) * 150;
        y = 30 + (i / 4) * 140;
        setfillstyle(i, i + 1);
        bar(x, y, x + 120, y + 100);
        setcolor(WHITE);
        rectangle(x, y, x + 120, y + 100);
        itoa(i, num, 10);
        outtextxy(x, y + 110, num);
    }
    getch();
    closegraph();
}
