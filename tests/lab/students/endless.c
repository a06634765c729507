/* A loop that never ends for a vertical line (x never reaches x2). */
#include <graphics.h>
#include <stdio.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2;
    initgraph(&gd, &gm, "");
    scanf("%d%d%d%d", &x1, &x2, &y1, &y2);
    float m = (float)(y2 - y1) / (x2 - x1);
    for (int x = x1; x != x2 + 1; x += (x2 > x1 ? 1 : -1))
        putpixel(x, (int)(y1 + m * (x - x1) + 0.5), WHITE);
    closegraph();
    return 0;
}
