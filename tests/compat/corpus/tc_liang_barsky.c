/* Liang-Barsky clipping with Turbo C's max() and min() from stdlib.h. */
#include <stdio.h>
#include <stdlib.h>
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, i;
    float x1 = 50, y1 = 400, x2 = 600, y2 = 60;
    float xl = 200, yt = 150, xr = 450, yb = 330;
    float p[4], q[4], u1 = 0, u2 = 1, r;
    initgraph(&gd, &gm, "");
    rectangle(xl, yt, xr, yb);
    setcolor(DARKGRAY);
    line(x1, y1, x2, y2);
    p[0] = -(x2 - x1); q[0] = x1 - xl;
    p[1] = x2 - x1;    q[1] = xr - x1;
    p[2] = -(y2 - y1); q[2] = y1 - yt;
    p[3] = y2 - y1;    q[3] = yb - y1;
    for (i = 0; i < 4; i++) {
        r = q[i] / p[i];
        if (p[i] < 0)
            u1 = max(u1, r);
        else
            u2 = min(u2, r);
    }
    if (u1 < u2) {
        setcolor(YELLOW);
        line(x1 + u1 * (x2 - x1), y1 + u1 * (y2 - y1), x1 + u2 * (x2 - x1), y1 + u2 * (y2 - y1));
    }
    getch();
    closegraph();
}
