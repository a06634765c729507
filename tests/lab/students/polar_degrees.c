/* Polar circle with the angle in degrees handed to cos() and sin(): 0..45
 * "degrees" are 45 radians, points scattered round the circle. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

int main(void)
{
    int gd = DETECT, gm, h, k, r, x, y;
    double t;
    scanf("%d%d%d", &h, &k, &r);
    initgraph(&gd, &gm, "");
    for (t = 0; t <= 45; t += 1) {
        x = (int)floor(r * cos(t) + 0.5);
        y = (int)floor(r * sin(t) + 0.5);
        putpixel(h + x, k + y, 5); putpixel(h + y, k + x, 5);
        putpixel(h - y, k + x, 5); putpixel(h - x, k + y, 5);
        putpixel(h - x, k - y, 5); putpixel(h - y, k - x, 5);
        putpixel(h + y, k - x, 5); putpixel(h + x, k - y, 5);
    }
    getch();
    closegraph();
    return 0;
}
