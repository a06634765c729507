/* Cohen-Sutherland line clipping with outcode #defines. */
#include <stdio.h>
#include <graphics.h>
#include <conio.h>

#define LEFT 1
#define RIGHT 2
#define BOTTOM 4
#define TOP 8

int xmin = 150, ymin = 120, xmax = 490, ymax = 360;

int code(float x, float y)
{
    int c = 0;
    if (x < xmin) c |= LEFT;
    if (x > xmax) c |= RIGHT;
    if (y < ymin) c |= TOP;
    if (y > ymax) c |= BOTTOM;
    return c;
}

void clip(float x1, float y1, float x2, float y2)
{
    int c1 = code(x1, y1), c2 = code(x2, y2), c;
    float x, y;
    for (;;) {
        if (!(c1 | c2)) {
            setcolor(LIGHTGREEN);
            line(x1, y1, x2, y2);
            return;
        }
        if (c1 & c2)
            return;
        c = c1 ? c1 : c2;
        if (c & TOP) { x = x1 + (x2 - x1) * (ymin - y1) / (y2 - y1); y = ymin; }
        else if (c & BOTTOM) { x = x1 + (x2 - x1) * (ymax - y1) / (y2 - y1); y = ymax; }
        else if (c & RIGHT) { y = y1 + (y2 - y1) * (xmax - x1) / (x2 - x1); x = xmax; }
        else { y = y1 + (y2 - y1) * (xmin - x1) / (x2 - x1); x = xmin; }
        if (c == c1) { x1 = x; y1 = y; c1 = code(x1, y1); }
        else { x2 = x; y2 = y; c2 = code(x2, y2); }
    }
}

main()
{
    int gd = DETECT, gm;
    float x1, y1, x2, y2;
    printf("Line: ");
    scanf("%f%f%f%f", &x1, &y1, &x2, &y2);
    initgraph(&gd, &gm, "");
    rectangle(xmin, ymin, xmax, ymax);
    setcolor(DARKGRAY);
    line(x1, y1, x2, y2);
    getch();
    clip(x1, y1, x2, y2);
    getch();
    closegraph();
}
