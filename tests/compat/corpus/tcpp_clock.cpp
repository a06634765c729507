// dos.h's gettime in a C++ program, the seconds as a growing arc.
#include <iostream.h>
#include <dos.h>
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm;
    struct time t;
    initgraph(&gd, &gm, "");
    for (int i = 0; i < 3; i++) {
        gettime(&t);
        setcolor(i + 10);
        arc(320, 240, 90, 90 + t.ti_sec * 6 + 6, 100 + i * 20);
        delay(1000);
    }
    cout << (int)t.ti_hour << ":" << (int)t.ti_min << ":" << (int)t.ti_sec << endl;
    getch();
    closegraph();
}
