/* Bar chart of marks with bar3d, labels from itoa, values from stdin. */
#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>
#include <conio.h>

int main(void)
{
    int gd = DETECT, gm, n, i, v[8];
    char label[10];
    printf("How many subjects? ");
    scanf("%d", &n);
    if (n > 8) n = 8;
    for (i = 0; i < n; i++) {
        printf("Marks %d: ", i + 1);
        scanf("%d", &v[i]);
    }
    initgraph(&gd, &gm, "");
    line(50, 420, 600, 420);
    line(50, 420, 50, 40);
    for (i = 0; i < n; i++) {
        setfillstyle(SOLID_FILL, i + 9);
        bar3d(80 + i * 60, 420 - v[i] * 3, 120 + i * 60, 420, 10, 1);
        itoa(v[i], label, 10);
        outtextxy(85 + i * 60, 405 - v[i] * 3 - 20, label);
    }
    outtextxy(250, 450, "Marks");
    getch();
    closegraph();
    return 0;
}
