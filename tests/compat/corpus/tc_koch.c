/* Koch snowflake: recursion, as in the fractal experiments. */
#include <graphics.h>
#include <math.h>
#include <conio.h>

void koch(double x1, double y1, double x2, double y2, int n)
{
    double dx, dy, xa, ya, xb, yb, xc, yc;
    if (n == 0) {
        line((int)x1, (int)y1, (int)x2, (int)y2);
        return;
    }
    dx = (x2 - x1) / 3;
    dy = (y2 - y1) / 3;
    xa = x1 + dx; ya = y1 + dy;
    xb = x1 + 2 * dx; yb = y1 + 2 * dy;
    xc = xa + dx * cos(M_PI / 3) + dy * sin(M_PI / 3);
    yc = ya - dx * sin(M_PI / 3) + dy * cos(M_PI / 3);
    koch(x1, y1, xa, ya, n - 1);
    koch(xa, ya, xc, yc, n - 1);
    koch(xc, yc, xb, yb, n - 1);
    koch(xb, yb, x2, y2, n - 1);
}

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    setcolor(LIGHTCYAN);
    koch(170, 340, 470, 340, 4);
    koch(470, 340, 320, 80, 4);
    koch(320, 80, 170, 340, 4);
    getch();
    closegraph();
}
