/* A correct DDA line, as a student writes it: prompt, scanf, getch, closegraph. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <stdlib.h>

int main(void)
{
    int gd = DETECT, gm, x1, x2, y1, y2, steps, i;
    float x, y, xinc, yinc;
    initgraph(&gd, &gm, "");
    printf("enter x1,x2,y1,y2\n");
    scanf("%d%d%d%d", &x1, &x2, &y1, &y2);
    steps = abs(x2 - x1) > abs(y2 - y1) ? abs(x2 - x1) : abs(y2 - y1);
    xinc = steps ? (float)(x2 - x1) / steps : 0;
    yinc = steps ? (float)(y2 - y1) / steps : 0;
    x = x1;
    y = y1;
    for (i = 0; i <= steps; i++) {
        putpixel((int)(x + 0.5), (int)(y + 0.5), WHITE);
        x += xinc;
        y += yinc;
    }
    getch();
    closegraph();
    return 0;
}
