/* Pie chart with pieslice and sprintf'd percentages. */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, i, start = 0, end;
    int share[5] = { 30, 25, 20, 15, 10 };
    char text[20];
    initgraph(&gd, &gm, "");
    for (i = 0; i < 5; i++) {
        end = start + share[i] * 360 / 100;
        setfillstyle(SOLID_FILL, i + 1);
        pieslice(320, 240, start, end, 150);
        sprintf(text, "%d%%", share[i]);
        outtextxy(20, 20 + i * 15, text);
        start = end;
    }
    getch();
    closegraph();
}
