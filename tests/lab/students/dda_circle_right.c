/* DDA circle: e = 2^-n with 2^(n-1) <= r < 2^n, y from the new x, once
 * round (2 pi / e steps), each point rounded. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

int main(void)
{
    int gd = DETECT, gm, h, k, r, n = 0, i, steps;
    double x, y, e;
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
        x = x - e * y;
        y = y + e * x;
    }
    getch();
    closegraph();
    return 0;
}
