/* Writes through a null pointer after drawing. */
#include <graphics.h>
#include <stdio.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2;
    int *table = NULL;
    initgraph(&gd, &gm, "");
    scanf("%d%d%d%d", &x1, &x2, &y1, &y2);
    line(x1, y1, x2, y2);
    table[x1] = y1;
    closegraph();
    return 0;
}
