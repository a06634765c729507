/* fillpoly of a star and a concave shape, points read with scanf. */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, n, i, p[40];
    printf("Number of vertices: ");
    scanf("%d", &n);
    for (i = 0; i < 2 * n; i++)
        scanf("%d", &p[i]);
    initgraph(&gd, &gm, "");
    setfillstyle(XHATCH_FILL, LIGHTMAGENTA);
    fillpoly(n, p);
    getch();
    closegraph();
}
