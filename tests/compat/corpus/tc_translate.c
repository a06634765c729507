/* 2D translation of a triangle; reads the offsets. */
#include <stdio.h>
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, tx, ty;
    int x1 = 100, y1 = 100, x2 = 200, y2 = 100, x3 = 150, y3 = 40;
    printf("Enter tx ty: ");
    scanf("%d %d", &tx, &ty);
    initgraph(&gd, &gm, "");
    setcolor(WHITE);
    line(x1, y1, x2, y2); line(x2, y2, x3, y3); line(x3, y3, x1, y1);
    setcolor(YELLOW);
    line(x1 + tx, y1 + ty, x2 + tx, y2 + ty);
    line(x2 + tx, y2 + ty, x3 + tx, y3 + ty);
    line(x3 + tx, y3 + ty, x1 + tx, y1 + ty);
    getch();
    closegraph();
}
