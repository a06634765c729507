/* DDA with the increments in integer arithmetic (dx / steps is 0 or 1). */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2, steps, i, xinc, yinc, x, y;
    initgraph(&gd, &gm, "");
    scanf("%d%d%d%d", &x1, &x2, &y1, &y2);
    steps = abs(x2 - x1) > abs(y2 - y1) ? abs(x2 - x1) : abs(y2 - y1);
    if (steps == 0)
        steps = 1;
    xinc = (x2 - x1) / steps;
    yinc = (y2 - y1) / steps;
    x = x1;
    y = y1;
    for (i = 0; i <= steps; i++) {
        putpixel(x, y, YELLOW);
        x += xinc;
        y += yinc;
    }
    getch();
    closegraph();
    return 0;
}
