/* DDA circle with y computed from the old x: each step grows the radius by
 * sqrt(1 + e^2), and the curve spirals outwards. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

int main(void)
{
    int gd = DETECT, gm, h, k, r, n = 0, i, steps;
    double x, y, e, xo;
    printf("centre and radius: ");
    scanf("%d%d%d", &h, &k, &r);
    initgraph(&gd, &gm, "");
    while ((1 << n) <= r)
        n++;
    e = 1.0 / (1 << n);
    steps = (int)ceil(2 * M_PI / e);
    x = r;
    y = 0;
    for (i = 0; i <= steps; i++) {
        putpixel(h + (int)floor(x + 0.5), k + (int)floor(y + 0.5), LIGHTBLUE);
        xo = x;
        x = x - e * y;
        y = y + e * xo;
    }
    getch();
    closegraph();
    return 0;
}
