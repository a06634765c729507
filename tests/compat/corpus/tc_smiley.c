/* A smiley face: fillellipse, arc, floodfill; the usual "figures" exercise. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    setcolor(YELLOW);
    circle(320, 240, 120);
    setfillstyle(SOLID_FILL, YELLOW);
    floodfill(320, 240, YELLOW);
    setcolor(BLACK);
    setfillstyle(SOLID_FILL, BLACK);
    fillellipse(280, 200, 12, 18);
    fillellipse(360, 200, 12, 18);
    setlinestyle(SOLID_LINE, 0, THICK_WIDTH);
    arc(320, 250, 200, 340, 70);
    getch();
    closegraph();
}
