/* Bresenham whose decision parameter is not updated after a y step. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2;
    initgraph(&gd, &gm, "");
    scanf("%d%d%d%d", &x1, &x2, &y1, &y2);
    int dx = abs(x2 - x1), dy = abs(y2 - y1);
    int sx = x1 < x2 ? 1 : -1, sy = y1 < y2 ? 1 : -1;
    int x = x1, y = y1;
    if (dx >= dy) {
        int p = 2 * dy - dx;
        for (int i = 0; i <= dx; i++) {
            putpixel(x, y, WHITE);
            x += sx;
            if (p < 0)
                p += 2 * dy;
            else
                y += sy; /* p should drop by 2dx here */
        }
    } else {
        int p = 2 * dx - dy;
        for (int i = 0; i <= dy; i++) {
            putpixel(x, y, WHITE);
            y += sy;
            if (p < 0)
                p += 2 * dx;
            else
                x += sx;
        }
    }
    getch();
    closegraph();
    return 0;
}
