/* A right Bresenham that reads x1 y1 x2 y2 (not the manual's x1 x2 y1 y2). */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2;
    initgraph(&gd, &gm, "");
    scanf("%d%d%d%d", &x1, &y1, &x2, &y2);
    int dx = abs(x2 - x1), dy = abs(y2 - y1);
    int sx = x1 < x2 ? 1 : -1, sy = y1 < y2 ? 1 : -1;
    int err = dx - dy, x = x1, y = y1;
    for (;;) {
        putpixel(x, y, WHITE);
        if (x == x2 && y == y2)
            break;
        int e2 = 2 * err;
        if (e2 > -dy) { err -= dy; x += sx; }
        if (e2 < dx) { err += dx; y += sy; }
    }
    getch();
    closegraph();
    return 0;
}
