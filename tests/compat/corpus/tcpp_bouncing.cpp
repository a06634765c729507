// A Ball class animated until a key is pressed.
#include <graphics.h>
#include <conio.h>
#include <dos.h>

class Ball {
public:
    int x, y, dx, dy, c;
    Ball(int x0, int y0, int vx, int vy, int col) : x(x0), y(y0), dx(vx), dy(vy), c(col) {}
    void show(int col) { setcolor(col); setfillstyle(SOLID_FILL, col); fillellipse(x, y, 10, 10); }
    void step()
    {
        x += dx; y += dy;
        if (x < 10 || x > 629) dx = -dx;
        if (y < 10 || y > 469) dy = -dy;
    }
};

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    Ball b[3] = { Ball(100, 100, 3, 2, RED), Ball(300, 200, -2, 4, GREEN), Ball(500, 400, 4, -3, BLUE) };
    while (!kbhit()) {
        for (int i = 0; i < 3; i++) b[i].show(BLACK), b[i].step(), b[i].show(b[i].c);
        delay(15);
    }
    getch();
    closegraph();
}
