/* Bresenham for the first octant only (0 <= m <= 1, x1 < x2), the way the
 * textbook derives it; it also draws its title in another colour. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2, dx, dy, p, x, y;
    initgraph(&gd, &gm, "");
    printf("Enter x1 x2 y1 y2: ");
    scanf("%d %d %d %d", &x1, &x2, &y1, &y2);
    setcolor(LIGHTGREEN);
    outtextxy(10, 10, "Bresenham line");
    dx = x2 - x1;
    dy = y2 - y1;
    p = 2 * dy - dx;
    x = x1;
    y = y1;
    putpixel(x, y, WHITE);
    while (x < x2) {
        x++;
        if (p < 0)
            p += 2 * dy;
        else {
            y++;
            p += 2 * dy - 2 * dx;
        }
        putpixel(x, y, WHITE);
    }
    getch();
    closegraph();
    return 0;
}
