/* Sierpinski triangle by the chaos game: Turbo C's random() and randomize(). */
#include <graphics.h>
#include <stdlib.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, i, k;
    int vx[3] = { 320, 40, 600 }, vy[3] = { 20, 460, 460 };
    int x = 320, y = 240;
    initgraph(&gd, &gm, "");
    randomize();
    for (i = 0; i < 20000; i++) {
        k = random(3);
        x = (x + vx[k]) / 2;
        y = (y + vy[k]) / 2;
        putpixel(x, y, k + 9);
    }
    getch();
    closegraph();
}
