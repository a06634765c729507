// bioskey(1) looks at a key without taking it; bioskey(0) and getch take it.
#include <iostream.h>
#include <bios.h>
#include <conio.h>
#include <graphics.h>

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    while (bioskey(1) == 0)
        delay(1);
    int peek = bioskey(1);
    int key = bioskey(0);
    int next = getch();  // F1: 0, then its scan code
    int scan = getch();
    int none = bioskey(1); // nothing left: 0
    cout << hex << peek << " " << key << " " << next << " " << scan << " " << none << endl;
    setcolor(key & 0xff);
    rectangle(100, 100, 300, 300);
    getch();
    closegraph();
}
