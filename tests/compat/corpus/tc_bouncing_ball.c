/* A ball bouncing inside a box; stops at Esc. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

main()
{
    int gd = DETECT, gm, x = 100, y = 100, dx = 4, dy = 3, key = 0;
    initgraph(&gd, &gm, "");
    while (key != 27) {
        setcolor(WHITE);
        rectangle(20, 20, 620, 460);
        setfillstyle(SOLID_FILL, RED);
        setcolor(RED);
        fillellipse(x, y, 15, 15);
        delay(20);
        setfillstyle(SOLID_FILL, BLACK);
        setcolor(BLACK);
        fillellipse(x, y, 15, 15);
        x += dx;
        y += dy;
        if (x < 36 || x > 604) dx = -dx;
        if (y < 36 || y > 444) dy = -dy;
        if (kbhit())
            key = getch();
    }
    setcolor(RED);
    setfillstyle(SOLID_FILL, RED);
    fillellipse(x, y, 15, 15);
    closegraph();
}
