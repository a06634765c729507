/* Analog clock from dos.h's gettime; runs until a key. */
#include <graphics.h>
#include <dos.h>
#include <math.h>
#include <conio.h>
#include <stdio.h>

void hand(double frac, int len, int col)
{
    double a = frac * 2 * 3.14159265 - 3.14159265 / 2;
    setcolor(col);
    line(320, 240, 320 + (int)(len * cos(a)), 240 + (int)(len * sin(a)));
}

void main()
{
    int gd = DETECT, gm, i;
    struct time t;
    char buf[16];
    initgraph(&gd, &gm, "");
    while (!kbhit()) {
        gettime(&t);
        cleardevice();
        setcolor(WHITE);
        circle(320, 240, 200);
        for (i = 0; i < 12; i++)
            circle(320 + (int)(180 * cos(i * 3.14159265 / 6)), 240 + (int)(180 * sin(i * 3.14159265 / 6)), 3);
        hand((t.ti_hour % 12 + t.ti_min / 60.0) / 12.0, 100, LIGHTRED);
        hand(t.ti_min / 60.0, 150, LIGHTGREEN);
        hand(t.ti_sec / 60.0, 170, YELLOW);
        sprintf(buf, "%02d:%02d:%02d", t.ti_hour, t.ti_min, t.ti_sec);
        outtextxy(290, 460, buf);
        delay(1000);
    }
    getch();
    closegraph();
}
