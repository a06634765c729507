/* WinBGIm's double buffering with swapbuffers: a square sliding across. */
#include <graphics.h>

int main()
{
    int x;
    initwindow(640, 480, "swap", 0, 0, 1);
    for (x = 0; x < 600; x += 8) {
        cleardevice();
        setfillstyle(SOLID_FILL, LIGHTRED);
        bar(x, 200, x + 40, 240);
        swapbuffers();
        delay(16);
    }
    getch();
    closegraph();
    return 0;
}
