/* Scaling and reflection of a polygon, a menu read with scanf. */
#include <stdio.h>
#include <graphics.h>
#include <conio.h>
#include <process.h>

int pts[10] = { 100, 100, 200, 100, 220, 160, 150, 200, 100, 100 };

void draw(int *p, int col)
{
    setcolor(col);
    drawpoly(5, p);
}

void main()
{
    int gd = DETECT, gm, ch, i, q[10];
    float sx, sy;
    printf("1.Scale 2.Reflect 3.Exit: ");
    scanf("%d", &ch);
    if (ch == 3)
        exit(0);
    initgraph(&gd, &gm, "");
    line(0, 240, 639, 240);
    line(320, 0, 320, 479);
    draw(pts, WHITE);
    switch (ch) {
    case 1:
        scanf("%f %f", &sx, &sy);
        for (i = 0; i < 10; i += 2) {
            q[i] = pts[i] * sx;
            q[i + 1] = pts[i + 1] * sy;
        }
        break;
    default:
        for (i = 0; i < 10; i += 2) {
            q[i] = 640 - pts[i];
            q[i + 1] = 480 - pts[i + 1];
        }
    }
    draw(q, LIGHTMAGENTA);
    getch();
    closegraph();
}
