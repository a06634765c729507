/* Midpoint circle plotting only four of the eight symmetric points. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

int main(void)
{
    int gd = DETECT, gm, h, k, r;
    initgraph(&gd, &gm, "");
    scanf("%d%d%d", &h, &k, &r);
    int x = 0, y = r, p = 1 - r;
    while (x <= y) {
        putpixel(h + x, k + y, WHITE);
        putpixel(h - x, k + y, WHITE);
        putpixel(h + y, k + x, WHITE);
        putpixel(h - y, k + x, WHITE);
        if (p < 0)
            p += 2 * x + 3;
        else {
            p += 2 * (x - y) + 5;
            y--;
        }
        x++;
    }
    getch();
    closegraph();
    return 0;
}
