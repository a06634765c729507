/* Rotation about the pivot with the angle in degrees handed to cos() and
 * sin(), which take radians. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

int rot_x(double x, double y, double xr, double yr, double a)
{
    return (int)floor(xr + (x - xr) * cos(a) + (y - yr) * sin(a) + 0.5);
}

int rot_y(double x, double y, double xr, double yr, double a)
{
    return (int)floor(yr - (x - xr) * sin(a) + (y - yr) * cos(a) + 0.5);
}

int main(void)
{
    int gd = DETECT, gm, choice, object, x1, y1, x2, y2;
    double a, xr, yr;
    scanf("%d%d", &choice, &object);
    scanf("%d%d%d%d", &x1, &y1, &x2, &y2);
    scanf("%lf", &a);
    scanf("%lf%lf", &xr, &yr);
    initgraph(&gd, &gm, "");
    setcolor(WHITE);
    line(x1, y1, x2, y2);
    setcolor(YELLOW);
    line(rot_x(x1, y1, xr, yr, a), rot_y(x1, y1, xr, yr, a), rot_x(x2, y2, xr, yr, a),
         rot_y(x2, y2, xr, yr, a));
    getch();
    closegraph();
    return 0;
}
