/* Boundary fill, recursive and 4-connected, as the textbooks write it: the
 * polygon (n, then x y pairs) drawn in white, then the seed. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void boundary_fill(int x, int y, int fill, int border)
{
    int c = getpixel(x, y);
    if (c == border || c == fill)
        return;
    putpixel(x, y, fill);
    boundary_fill(x + 1, y, fill, border);
    boundary_fill(x - 1, y, fill, border);
    boundary_fill(x, y + 1, fill, border);
    boundary_fill(x, y - 1, fill, border);
}

int main(void)
{
    int gd = DETECT, gm, n, i, pts[42], sx, sy;
    scanf("%d", &n);
    for (i = 0; i < n; i++)
        scanf("%d%d", &pts[2 * i], &pts[2 * i + 1]);
    pts[2 * n] = pts[0];
    pts[2 * n + 1] = pts[1];
    initgraph(&gd, &gm, "");
    setcolor(WHITE);
    drawpoly(n + 1, pts);
    printf("Enter the seed point: ");
    scanf("%d%d", &sx, &sy);
    boundary_fill(sx, sy, LIGHTGREEN, WHITE);
    getch();
    closegraph();
    return 0;
}
