/* Midpoint circle, as the manual means it: h k r, eight points per step. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

static void plot8(int h, int k, int x, int y)
{
    putpixel(h + x, k + y, WHITE); putpixel(h - x, k + y, WHITE);
    putpixel(h + x, k - y, WHITE); putpixel(h - x, k - y, WHITE);
    putpixel(h + y, k + x, WHITE); putpixel(h - y, k + x, WHITE);
    putpixel(h + y, k - x, WHITE); putpixel(h - y, k - x, WHITE);
}

int main(void)
{
    int gd = DETECT, gm, h, k, r;
    initgraph(&gd, &gm, "");
    printf("enter h,k,r\n");
    scanf("%d%d%d", &h, &k, &r);
    int x = 0, y = r, p = 1 - r;
    while (x <= y) {
        plot8(h, k, x, y);
        if (p < 0)
            p += 2 * x + 3;
        else {
            p += 2 * (x - y) + 5;
            y--;
        }
        x++;
    }
    getch();
    closegraph();
    return 0;
}
