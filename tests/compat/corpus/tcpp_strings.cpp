// Turbo C string extras from C++, and char* strings printed with cout.
#include <iostream.h>
#include <string.h>
#include <stdlib.h>
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm;
    char word[20] = "Bresenham", num[12];
    strupr(word);
    cout << word << " " << itoa(2026, num, 10) << " " << strrev(num) << endl;
    initgraph(&gd, &gm, "");
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 3);
    outtextxy(50, 100, word);
    outtextxy(50, 200, num);
    getch();
    closegraph();
}
