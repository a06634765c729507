/* Polar circle that truncates r cos(t) with (int) instead of rounding:
 * the circle is pulled toward its centre. The step is fine (1/r). */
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
    for (t = 0; t <= M_PI / 4 + 1e-9; t += 0.5 / (r > 0 ? r : 1)) {
        x = (int)(r * cos(t));
        y = (int)(r * sin(t));
        putpixel(h + x, k + y, 5); putpixel(h + y, k + x, 5);
        putpixel(h - y, k + x, 5); putpixel(h - x, k + y, 5);
        putpixel(h - x, k - y, 5); putpixel(h - y, k - x, 5);
        putpixel(h + y, k - x, 5); putpixel(h + x, k - y, 5);
    }
    getch();
    closegraph();
    return 0;
}
