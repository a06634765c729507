/* Scan-line fill as students write it: the vertices read as n, then x y
 * pairs; crossings sorted, spans from ceil(xa) to the last centre before xb;
 * the outline drawn over the fill in white afterwards. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>
#include <math.h>

int main(void)
{
    int gd = DETECT, gm, n, i, j, k, y, x, ymin, ymax, px[20], py[20], cnt;
    double xs[20], t;
    printf("Enter the number of vertices: ");
    scanf("%d", &n);
    for (i = 0; i < n; i++) {
        printf("Vertex %d (x y): ", i + 1);
        scanf("%d%d", &px[i], &py[i]);
    }
    initgraph(&gd, &gm, "");
    ymin = ymax = py[0];
    for (i = 1; i < n; i++) {
        if (py[i] < ymin) ymin = py[i];
        if (py[i] > ymax) ymax = py[i];
    }
    for (y = ymin; y <= ymax; y++) {
        cnt = 0;
        for (i = 0; i < n; i++) {
            j = (i + 1) % n;
            if (py[i] == py[j])
                continue;
            if ((y >= py[i] && y < py[j]) || (y >= py[j] && y < py[i]))
                xs[cnt++] = px[i] + (double)(y - py[i]) * (px[j] - px[i]) / (py[j] - py[i]);
        }
        for (i = 1; i < cnt; i++)
            for (k = i; k > 0 && xs[k - 1] > xs[k]; k--) {
                t = xs[k]; xs[k] = xs[k - 1]; xs[k - 1] = t;
            }
        for (k = 0; k + 1 < cnt; k += 2)
            for (x = (int)ceil(xs[k]); x < xs[k + 1]; x++)
                putpixel(x, y, YELLOW);
    }
    setcolor(WHITE);
    for (i = 0; i < n; i++)
        line(px[i], py[i], px[(i + 1) % n], py[(i + 1) % n]);
    getch();
    closegraph();
    return 0;
}
