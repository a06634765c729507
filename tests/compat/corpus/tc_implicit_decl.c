/* Turbo C style without prototypes: no <stdio.h>, functions used before definition. */
#include <graphics.h>

main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    drawstar(320, 240, 150);
    printf("star drawn\n");
    getch();
    closegraph();
}

drawstar(cx, cy, r)
{
    int i;
    int px[5], py[5];
    for (i = 0; i < 5; i++) {
        px[i] = cx + r * cos(i * 4 * 3.14159 / 5 - 3.14159 / 2);
        py[i] = cy + r * sin(i * 4 * 3.14159 / 5 - 3.14159 / 2);
    }
    for (i = 0; i < 5; i++)
        line(px[i], py[i], px[(i + 1) % 5], py[(i + 1) % 5]);
}
