/* Bresenham's line, void main(), as printed in many lab manuals. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>
#include <stdlib.h>

void main()
{
    int gd = DETECT, gm;
    int x, y, x1, y1, x2, y2, dx, dy, p, end;
    clrscr();
    printf("Enter starting point: ");
    scanf("%d%d", &x1, &y1);
    printf("Enter end point: ");
    scanf("%d%d", &x2, &y2);
    initgraph(&gd, &gm, "c:\\turboc3\\bgi");
    dx = abs(x1 - x2);
    dy = abs(y1 - y2);
    p = 2 * dy - dx;
    if (x1 > x2) { x = x2; y = y2; end = x1; }
    else { x = x1; y = y1; end = x2; }
    putpixel(x, y, YELLOW);
    while (x < end) {
        x = x + 1;
        if (p < 0)
            p = p + 2 * dy;
        else {
            y = y + 1;
            p = p + 2 * (dy - dx);
        }
        putpixel(x, y, YELLOW);
    }
    getch();
    closegraph();
}
