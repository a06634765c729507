/* The manual's experiment 4 as listed: ang is an int, so ang + 0.1 stays 0
 * and the loop never ends. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

int main(void)
{
    int gd = DETECT, gm, h, k, r, x, y, ang = 0, angnd = 2.1214;
    float i = 0.1;
    scanf("%d%d%d", &h, &k, &r);
    initgraph(&gd, &gm, "");
    while (angnd > ang) {
        x = r * cos(ang);
        y = r * sin(ang);
        putpixel(h + x, k + y, 5); putpixel(h + y, k + x, 5);
        putpixel(h - y, k + x, 5); putpixel(h - x, k + y, 5);
        putpixel(h - x, k - y, 5); putpixel(h - y, k - x, 5);
        putpixel(h + y, k - x, 5); putpixel(h + x, k - y, 5);
        ang = ang + i;
    }
    getch();
    closegraph();
    return 0;
}
