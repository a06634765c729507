// WinBGIm's KEY_* constants with getch(): a snake of squares steered by arrows.
#include <graphics.h>

int main()
{
    initwindow(640, 480);
    int x = 320, y = 240;
    for (;;) {
        setfillstyle(SOLID_FILL, LIGHTGREEN);
        bar(x, y, x + 9, y + 9);
        int c = getch();
        if (c == 27)
            break;
        if (c != 0)
            continue;
        switch (getch()) {
        case KEY_UP: y -= 10; break;
        case KEY_DOWN: y += 10; break;
        case KEY_LEFT: x -= 10; break;
        case KEY_RIGHT: x += 10; break;
        case KEY_HOME: x = 0; y = 0; break;
        }
    }
    closegraph();
    return 0;
}
