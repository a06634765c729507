/* A car driving across the screen until a key is pressed: kbhit, delay, cleardevice. */
#include <graphics.h>
#include <conio.h>
#include <dos.h>

void car(int x)
{
    setcolor(YELLOW);
    rectangle(x, 300, x + 120, 340);
    rectangle(x + 25, 270, x + 95, 300);
    circle(x + 25, 350, 12);
    circle(x + 95, 350, 12);
}

void main()
{
    int gd = DETECT, gm, x = 0;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    while (!kbhit()) {
        cleardevice();
        line(0, 362, 639, 362);
        car(x);
        x = (x + 5) % 520;
        delay(30);
    }
    getch();
    closegraph();
}
