/* A house filled with floodfill: the seed-fill experiment. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    setcolor(WHITE);
    rectangle(200, 200, 440, 400);
    line(200, 200, 320, 100);
    line(320, 100, 440, 200);
    rectangle(290, 300, 350, 400);
    rectangle(230, 240, 280, 280);
    setfillstyle(SOLID_FILL, RED);
    floodfill(320, 150, WHITE);
    setfillstyle(HATCH_FILL, BROWN);
    floodfill(210, 350, WHITE);
    setfillstyle(SOLID_FILL, BLUE);
    floodfill(255, 260, WHITE);
    setfillstyle(SOLID_FILL, GREEN);
    floodfill(320, 350, WHITE);
    getch();
    closegraph();
}
