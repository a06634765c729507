/* Double buffering with setactivepage/setvisualpage: a rotating line. */
#include <graphics.h>
#include <conio.h>
#include <math.h>
#include <dos.h>

void main()
{
    int gd = VGA, gm = VGAMED, page = 0, a = 0;
    initgraph(&gd, &gm, "");
    while (!kbhit()) {
        setactivepage(page);
        cleardevice();
        line(320, 175, 320 + (int)(150 * cos(a * M_PI / 180)), 175 + (int)(150 * sin(a * M_PI / 180)));
        setvisualpage(page);
        page = 1 - page;
        a += 6;
        delay(40);
    }
    getch();
    closegraph();
}
