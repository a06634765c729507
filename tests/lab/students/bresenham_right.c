/* Bresenham in all octants; never calls closegraph and reads no key. */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2;
    initgraph(&gd, &gm, "");
    printf("x1 x2 y1 y2? ");
    if (scanf("%d%d%d%d", &x1, &x2, &y1, &y2) != 4)
        return 1;
    int dx = abs(x2 - x1), dy = abs(y2 - y1);
    int sx = x1 < x2 ? 1 : -1, sy = y1 < y2 ? 1 : -1;
    int err = dx - dy, x = x1, y = y1;
    printf("drawing from (%d,%d) to (%d,%d)\n", x1, y1, x2, y2);
    for (;;) {
        putpixel(x, y, LIGHTMAGENTA);
        if (x == x2 && y == y2)
            break;
        int e2 = 2 * err;
        if (e2 > -dy) { err -= dy; x += sx; }
        if (e2 < dx) { err += dx; y += sy; }
    }
    return 0;
}
