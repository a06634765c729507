/* Midpoint circle with K&R function definitions and implicit ints. */
#include <graphics.h>
#include <conio.h>

plot8(xc, yc, x, y, c)
int xc, yc, x, y, c;
{
    putpixel(xc + x, yc + y, c); putpixel(xc - x, yc + y, c);
    putpixel(xc + x, yc - y, c); putpixel(xc - x, yc - y, c);
    putpixel(xc + y, yc + x, c); putpixel(xc - y, yc + x, c);
    putpixel(xc + y, yc - x, c); putpixel(xc - y, yc - x, c);
}

midcircle(xc, yc, r)
int xc, yc, r;
{
    int x = 0, y = r, p = 1 - r;
    while (x <= y) {
        plot8(xc, yc, x, y, LIGHTGREEN);
        x++;
        if (p < 0)
            p += 2 * x + 1;
        else {
            y--;
            p += 2 * (x - y) + 1;
        }
    }
}

main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    midcircle(320, 240, 100);
    midcircle(320, 240, 50);
    getch();
    closegraph();
    return 0;
}
