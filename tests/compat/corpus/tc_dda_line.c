/* DDA line, Turbo C 2.0 style: implicit int main, no return, scanf input. */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>
#include <math.h>

main()
{
    int gd = DETECT, gm, i;
    float x1, y1, x2, y2, dx, dy, steps, xinc, yinc, x, y;
    printf("Enter x1 y1 x2 y2: ");
    scanf("%f %f %f %f", &x1, &y1, &x2, &y2);
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    dx = x2 - x1;
    dy = y2 - y1;
    steps = fabs(dx) > fabs(dy) ? fabs(dx) : fabs(dy);
    xinc = dx / steps;
    yinc = dy / steps;
    x = x1;
    y = y1;
    for (i = 0; i <= steps; i++) {
        putpixel((int)(x + 0.5), (int)(y + 0.5), WHITE);
        x += xinc;
        y += yinc;
    }
    outtextxy(10, 10, "DDA line");
    getch();
    closegraph();
}
