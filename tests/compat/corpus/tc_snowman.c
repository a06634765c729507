/* A snowman: circles, fillellipse, arc, sector. */
#include <graphics.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    setfillstyle(SOLID_FILL, WHITE);
    fillellipse(320, 350, 90, 80);
    fillellipse(320, 210, 65, 60);
    fillellipse(320, 110, 45, 42);
    setcolor(BLACK);
    setfillstyle(SOLID_FILL, BLACK);
    fillellipse(305, 100, 5, 5);
    fillellipse(335, 100, 5, 5);
    arc(320, 110, 200, 340, 25);
    setfillstyle(SOLID_FILL, LIGHTRED);
    sector(320, 120, 250, 290, 40, 20);
    setcolor(BROWN);
    line(255, 200, 180, 150);
    line(385, 200, 460, 150);
    getch();
    closegraph();
}
