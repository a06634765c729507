/* A cross moved by arrows as getch() gives them: 0, then the scan code. */
#include <graphics.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, c, x = 320, y = 240;
    initgraph(&gd, &gm, "");
    for (;;) {
        putpixel(x, y, WHITE);
        c = getch();
        if (c == 27 || c == 'q')
            break;
        if (c == 0) {
            c = getch();
            if (c == 72) y -= 5;
            if (c == 80) y += 5;
            if (c == 75) x -= 5;
            if (c == 77) x += 5;
            line(x - 3, y, x + 3, y);
            line(x, y - 3, x, y + 3);
        }
    }
    closegraph();
}
