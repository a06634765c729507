/* Rotation of a square about its centre; math.h without asking for -lm. */
#include <stdio.h>
#include <graphics.h>
#include <math.h>
#include <conio.h>

#define PI 3.14159

main()
{
    int gd = DETECT, gm, i, a;
    float px[4] = { 250, 390, 390, 250 }, py[4] = { 170, 170, 310, 310 };
    float r, c, s, nx[4], ny[4];
    printf("Angle: ");
    scanf("%d", &a);
    initgraph(&gd, &gm, "");
    r = a * PI / 180;
    c = cos(r);
    s = sin(r);
    for (i = 0; i < 4; i++) {
        nx[i] = 320 + (px[i] - 320) * c - (py[i] - 240) * s;
        ny[i] = 240 + (px[i] - 320) * s + (py[i] - 240) * c;
    }
    for (i = 0; i < 4; i++) {
        setcolor(WHITE);
        line(px[i], py[i], px[(i + 1) % 4], py[(i + 1) % 4]);
        setcolor(LIGHTRED);
        line(nx[i], ny[i], nx[(i + 1) % 4], ny[(i + 1) % 4]);
    }
    getch();
    closegraph();
}
