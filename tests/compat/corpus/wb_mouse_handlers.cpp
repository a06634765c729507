// WinBGIm mouse handlers: a dot where the left button goes down, a cross
// where the right one does, a trail of the moves; a key ends it.
#include <graphics.h>
#include <stdio.h>

static int downs = 0, moves = 0;

void left_down(int x, int y)
{
    setcolor(YELLOW);
    circle(x, y, 8);
    downs++;
}

void right_down(int x, int y)
{
    setcolor(LIGHTRED);
    line(x - 8, y - 8, x + 8, y + 8);
    line(x - 8, y + 8, x + 8, y - 8);
    downs++;
}

void moved(int x, int y)
{
    putpixel(x, y, LIGHTGREEN);
    moves++;
}

int main()
{
    initwindow(640, 480, "handlers");
    registermousehandler(WM_LBUTTONDOWN, left_down);
    registermousehandler(WM_RBUTTONDOWN, right_down);
    registermousehandler(WM_MOUSEMOVE, moved);
    while (!kbhit())
        delay(20);
    getch();
    printf("%d presses, %d moves, last at %d,%d\n", downs, moves, mousex(), mousey());
    closegraph();
    return 0;
}
