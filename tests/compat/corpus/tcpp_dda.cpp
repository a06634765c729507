// DDA line in Turbo C++: iostream.h, cin/cout without std::, void main().
#include <iostream.h>
#include <graphics.h>
#include <conio.h>
#include <math.h>

void main()
{
    int gd = DETECT, gm;
    float x1, y1, x2, y2;
    clrscr();
    cout << "Enter the two end points: ";
    cin >> x1 >> y1 >> x2 >> y2;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    float dx = x2 - x1, dy = y2 - y1;
    int steps = fabs(dx) > fabs(dy) ? fabs(dx) : fabs(dy);
    float x = x1, y = y1;
    for (int i = 0; i <= steps; i++) {
        putpixel(x + 0.5, y + 0.5, LIGHTGREEN);
        x += dx / steps;
        y += dy / steps;
    }
    getch();
    closegraph();
    cout << "steps = " << steps << endl;
}
