/* The manual's own rotateline() (experiment 7), inputs read in the order
 * examples/manual/exp07 takes them: the angle (an int, in degrees) goes to
 * cos() and sin() as it is, the rotation is about the origin, y1 is
 * computed from the x1 just changed, and x2 uses cos() twice. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

void rotateline(int x1, int y1, int x2, int y2, int a)
{
    x1 = x1 * cos(a) + y1 * sin(a);
    y1 = -1 * x1 * sin(a) + y1 * cos(a);
    x2 = x2 * cos(a) + y2 * cos(a);
    y2 = -1 * x2 * sin(a) + y2 * cos(a);
    line(x1, y1, x2, y2);
}

int main(void)
{
    int gd = DETECT, gm, m, n, x1, y1, x2, y2, a, xr, yr;
    initgraph(&gd, &gm, "");
    printf("\n0.exit\n1.scaling\n3.rotation\nenter your choice:");
    scanf("%d", &m);
    printf("\n1.Line\n2.Circle\nenter your choice:");
    scanf("%d", &n);
    printf("enter coordinates of line end points(x1,y1,x2,y2)\n");
    scanf("%d%d%d%d", &x1, &y1, &x2, &y2);
    printf("\n enter rotating angle");
    scanf("%d", &a);
    scanf("%d%d", &xr, &yr);
    line(x1, y1, x2, y2);
    rotateline(x1, y1, x2, y2, a);
    getch();
    closegraph();
    return 0;
}
