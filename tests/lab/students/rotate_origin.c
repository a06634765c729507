/* Rotation of a line that forgets the pivot: the formula about the origin
 * (0,0), the screen's corner. Read as examples/manual/exp07 is driven:
 * 3 (rotation), 1 (line), x1 y1 x2 y2, the angle, the pivot. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

int main(void)
{
    int gd = DETECT, gm, choice, object, x1, y1, x2, y2;
    double a, xr, yr, c, s;
    scanf("%d%d", &choice, &object);
    scanf("%d%d%d%d", &x1, &y1, &x2, &y2);
    scanf("%lf", &a);
    scanf("%lf%lf", &xr, &yr);
    initgraph(&gd, &gm, "");
    a = a * M_PI / 180;
    c = cos(a);
    s = sin(a);
    setcolor(WHITE);
    line(x1, y1, x2, y2);
    setcolor(YELLOW);
    line((int)floor(x1 * c + y1 * s + 0.5), (int)floor(-x1 * s + y1 * c + 0.5),
         (int)floor(x2 * c + y2 * s + 0.5), (int)floor(-x2 * s + y2 * c + 0.5));
    getch();
    closegraph();
    return 0;
}
