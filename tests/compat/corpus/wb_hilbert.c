/* A Hilbert-like curve with initwindow: // comments, <stdbool.h>, static functions. */
#include <graphics.h>
#include <stdbool.h>

static int cx = 10, cy = 10;

static void step(int dx, int dy)
{
    lineto(cx += dx, cy += dy);
}

static void hilbert(int level, int dx, int dy, bool flip)
{
    if (level == 0)
        return;
    // the four quarters, turned
    hilbert(level - 1, dy, dx, !flip);
    step(dx, dy);
    hilbert(level - 1, dx, dy, flip);
    step(dy, dx);
    hilbert(level - 1, dx, dy, flip);
    step(-dx, -dy);
    hilbert(level - 1, -dy, -dx, !flip);
}

int main(void)
{
    int i;
    initwindow(660, 660);
    moveto(cx, cy);
    setcolor(YELLOW);
    hilbert(6, 10, 0, false);
    for (i = 0; i < 3; i++)
        rectangle(2 + i, 2 + i, 657 - i, 657 - i);
    getch();
    closegraph();
    return 0;
}
