/* Cubic Bezier curve from four control points, drawn with putpixel. */
#include <graphics.h>
#include <conio.h>
#include <math.h>

main()
{
    int gd = DETECT, gm, i;
    int x[4] = { 100, 200, 440, 540 }, y[4] = { 400, 60, 60, 400 };
    double t, bx, by;
    initgraph(&gd, &gm, "");
    setcolor(DARKGRAY);
    for (i = 0; i < 3; i++)
        line(x[i], y[i], x[i + 1], y[i + 1]);
    for (t = 0; t <= 1.0; t += 0.0005) {
        bx = pow(1 - t, 3) * x[0] + 3 * t * pow(1 - t, 2) * x[1] + 3 * t * t * (1 - t) * x[2] + pow(t, 3) * x[3];
        by = pow(1 - t, 3) * y[0] + 3 * t * pow(1 - t, 2) * y[1] + 3 * t * t * (1 - t) * y[2] + pow(t, 3) * y[3];
        putpixel((int)bx, (int)by, WHITE);
    }
    getch();
    closegraph();
}
