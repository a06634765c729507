/* setviewport with clipping: coordinates relative to it, clearviewport. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm;
    struct viewporttype vp;
    initgraph(&gd, &gm, "");
    rectangle(99, 99, 401, 301);
    setviewport(100, 100, 400, 300, 1);
    circle(150, 100, 120);
    getviewsettings(&vp);
    setviewport(vp.left + 20, vp.top + 20, vp.left + 80, vp.top + 80, 1);
    setbkcolor(BLACK);
    clearviewport();
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    outtextxy(100, 320, "viewport");
    getch();
    closegraph();
}
