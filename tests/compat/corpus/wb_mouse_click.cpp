// WinBGIm's click loop: ismouseclick/getmouseclick until a key (no mouse in tests: Esc ends it).
#include <graphics.h>
#include <iostream>

int main()
{
    initwindow(640, 480, "clicks");
    int n = 0;
    while (!kbhit()) {
        if (ismouseclick(WM_LBUTTONDOWN)) {
            int x, y;
            getmouseclick(WM_LBUTTONDOWN, x, y);
            circle(x, y, 5);
            n++;
        }
        delay(10);
    }
    outtextxy(10, 10, "done");
    std::cout << n << " clicks, mouse at " << mousex() << "," << mousey() << std::endl;
    closegraph();
    return 0;
}
