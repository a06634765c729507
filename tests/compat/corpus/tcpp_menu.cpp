// A do..while menu of figures with cin, clrscr and a switch.
#include <iostream.h>
#include <conio.h>
#include <graphics.h>

void main()
{
    int gd = DETECT, gm, ch;
    initgraph(&gd, &gm, "");
    do {
        cout << "1 line  2 circle  3 box  0 exit: ";
        cin >> ch;
        switch (ch) {
        case 1: line(50, 50, 300, 200); break;
        case 2: circle(400, 300, 60); break;
        case 3: rectangle(100, 300, 250, 420); break;
        case 0: break;
        default: cout << "wrong choice" << endl;
        }
    } while (ch != 0);
    closegraph();
}
