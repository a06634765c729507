/* Window to viewport mapping of a triangle. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

float wxmin = 0, wymin = 0, wxmax = 100, wymax = 100;
int vxmin = 350, vymin = 250, vxmax = 600, vymax = 450;

void map(float x, float y, int *vx, int *vy)
{
    *vx = vxmin + (x - wxmin) * (vxmax - vxmin) / (wxmax - wxmin);
    *vy = vymin + (y - wymin) * (vymax - vymin) / (wymax - wymin);
}

void main()
{
    int gd = DETECT, gm, i, vx[3], vy[3];
    float x[3] = { 10, 90, 50 }, y[3] = { 90, 90, 10 };
    initgraph(&gd, &gm, "");
    rectangle(0, 0, 100, 100);
    rectangle(vxmin, vymin, vxmax, vymax);
    for (i = 0; i < 3; i++) {
        line(x[i], y[i], x[(i + 1) % 3], y[(i + 1) % 3]);
        map(x[i], y[i], &vx[i], &vy[i]);
    }
    setcolor(LIGHTRED);
    for (i = 0; i < 3; i++)
        line(vx[i], vy[i], vx[(i + 1) % 3], vy[(i + 1) % 3]);
    getch();
    closegraph();
}
