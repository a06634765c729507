/* Code::Blocks style sketch pad: a line to every
 * left click, a double click closes the shape, Esc ends. */
#include <graphics.h>
#include <stdio.h>
#include <iostream>

int main(void)
{
    int x0 = -1, y0 = -1, fx = 0, fy = 0, x, y, n = 0;
    initwindow(640, 480, "sketch");
    setcolor(WHITE);
    outtextxy(10, 10, "click points, double click closes");
    for (;;) {
        if (kbhit() && getch() == 27)
            break;
        if (ismouseclick(WM_LBUTTONDBLCLK)) {
            clearmouseclick(WM_LBUTTONDBLCLK);
            clearmouseclick(WM_LBUTTONDOWN);
            if (x0 >= 0)
                line(x0, y0, fx, fy);
            x0 = -1;
            continue;
        }
        if (ismouseclick(WM_LBUTTONDOWN)) {
            getmouseclick(WM_LBUTTONDOWN, x, y);
            if (x0 < 0) {
                fx = x;
                fy = y;
            } else {
                line(x0, y0, x, y);
            }
            x0 = x;
            y0 = y;
            n++;
        }
        delay(5);
    }
    std::cout << n << " points, pointer at " << mousex() << "," << mousey() << std::endl;
    closegraph();
    return 0;
}
