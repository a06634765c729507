/* Code::Blocks + WinBGIm in C: initwindow(w, h) with the default arguments, COLOR and RGB. */
#include <graphics.h>
#include <stdio.h>

int main()
{
    int i;
    initwindow(640, 480);
    for (i = 0; i < 256; i++) {
        setcolor(COLOR(i, 0, 255 - i));
        line(i * 2, 0, i * 2, 200);
        setcolor(RGB(0, i, 0));
        line(i * 2 + 1, 200, i * 2 + 1, 400);
    }
    setcolor(WHITE);
    outtextxy(10, 420, "COLOR and RGB gradients");
    printf("%d x %d\n", getwindowwidth(), getwindowheight());
    getch();
    closegraph();
    return 0;
}
