/* Midpoint ellipse; reads the centre and radii. */
#include <stdio.h>
#include <graphics.h>
#include <conio.h>

void plot4(int xc, int yc, int x, int y)
{
    putpixel(xc + x, yc + y, LIGHTCYAN);
    putpixel(xc - x, yc + y, LIGHTCYAN);
    putpixel(xc + x, yc - y, LIGHTCYAN);
    putpixel(xc - x, yc - y, LIGHTCYAN);
}

void main()
{
    int gd = DETECT, gm;
    long xc, yc, rx, ry, x, y, p;
    printf("Centre and radii: ");
    scanf("%ld %ld %ld %ld", &xc, &yc, &rx, &ry);
    initgraph(&gd, &gm, "");
    x = 0;
    y = ry;
    p = ry * ry - rx * rx * ry + rx * rx / 4;
    while (2 * ry * ry * x <= 2 * rx * rx * y) {
        plot4(xc, yc, x, y);
        x++;
        if (p < 0)
            p += 2 * ry * ry * x + ry * ry;
        else {
            y--;
            p += 2 * ry * ry * x - 2 * rx * rx * y + ry * ry;
        }
    }
    p = ry * ry * (x * x + x) + rx * rx * (y - 1) * (y - 1) - rx * rx * ry * ry;
    while (y >= 0) {
        plot4(xc, yc, x, y);
        y--;
        if (p > 0)
            p += rx * rx - 2 * rx * rx * y;
        else {
            x++;
            p += 2 * ry * ry * x - 2 * rx * rx * y + rx * rx;
        }
    }
    getch();
    closegraph();
}
