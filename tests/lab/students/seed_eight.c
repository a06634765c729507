/* Boundary fill to 8 neighbours: it slips between the diagonal steps of the
 * boundary's lines and fills the whole screen around the polygon. An
 * explicit stack, as a recursion that deep would overflow. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

static int sx_[640 * 480 * 2], sy_[640 * 480 * 2];

void boundary_fill(int x, int y, int fill, int border)
{
    int top = 0, dx, dy, c;
    sx_[top] = x, sy_[top++] = y;
    while (top > 0) {
        x = sx_[--top], y = sy_[top];
        if (x < 0 || y < 0 || x > getmaxx() || y > getmaxy())
            continue;
        c = getpixel(x, y);
        if (c == border || c == fill)
            continue;
        putpixel(x, y, fill);
        for (dy = -1; dy <= 1; dy++)
            for (dx = -1; dx <= 1; dx++)
                if ((dx || dy) && top < 640 * 480 * 2)
                    sx_[top] = x + dx, sy_[top++] = y + dy;
    }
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
