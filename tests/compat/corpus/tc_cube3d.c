/* A 3D cube in oblique projection and a bar3d. */
#include <graphics.h>
#include <conio.h>

int cube[8][3] = { {0,0,0},{100,0,0},{100,100,0},{0,100,0},{0,0,100},{100,0,100},{100,100,100},{0,100,100} };
int edges[12][2] = { {0,1},{1,2},{2,3},{3,0},{4,5},{5,6},{6,7},{7,4},{0,4},{1,5},{2,6},{3,7} };

void main()
{
    int gd = DETECT, gm, i, x[8], y[8];
    initgraph(&gd, &gm, "");
    for (i = 0; i < 8; i++) {
        x[i] = 150 + cube[i][0] + cube[i][2] / 2;
        y[i] = 300 - cube[i][1] - cube[i][2] / 2;
    }
    for (i = 0; i < 12; i++)
        line(x[edges[i][0]], y[edges[i][0]], x[edges[i][1]], y[edges[i][1]]);
    setfillstyle(SOLID_FILL, GREEN);
    bar3d(400, 200, 500, 350, 30, 1);
    getch();
    closegraph();
}
