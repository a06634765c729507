// A Circle class with member functions, as C++ lab programs write it; globals
// named like std's manipulators (left, right): iostream.h must not clash.
#include <iostream.h>
#include <graphics.h>
#include <conio.h>

int left = 200, right = 440;

class Circle {
    int xc, yc, r;
public:
    Circle(int x, int y, int rad) { xc = x; yc = y; r = rad; }
    void plot(int x, int y, int c)
    {
        putpixel(xc + x, yc + y, c); putpixel(xc - x, yc + y, c);
        putpixel(xc + x, yc - y, c); putpixel(xc - x, yc - y, c);
        putpixel(xc + y, yc + x, c); putpixel(xc - y, yc + x, c);
        putpixel(xc + y, yc - x, c); putpixel(xc - y, yc - x, c);
    }
    void draw(int c)
    {
        int x = 0, y = r, d = 3 - 2 * r;
        while (x <= y) {
            plot(x, y, c);
            if (d < 0) d += 4 * x + 6;
            else { d += 4 * (x - y) + 10; y--; }
            x++;
        }
    }
};

void main()
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    Circle a(left, 240, 100), b(right, 240, 60);
    a.draw(YELLOW);
    b.draw(LIGHTCYAN);
    getch();
    closegraph();
}
