// WinBGIm in C++: initwindow with a title and a position, default arguments for the rest.
#include <graphics.h>
#include <iostream>

int main()
{
    int w = initwindow(800, 600, "Midpoint circle", 100, 50);
    std::cout << "window " << w << " " << getmaxx() << "x" << getmaxy() << std::endl;
    int r = 200, x = 0, y = r, p = 1 - r;
    while (x <= y) {
        putpixel(400 + x, 300 + y, YELLOW); putpixel(400 - x, 300 + y, YELLOW);
        putpixel(400 + x, 300 - y, YELLOW); putpixel(400 - x, 300 - y, YELLOW);
        putpixel(400 + y, 300 + x, YELLOW); putpixel(400 - y, 300 + x, YELLOW);
        putpixel(400 + y, 300 - x, YELLOW); putpixel(400 - y, 300 - x, YELLOW);
        x++;
        if (p < 0) p += 2 * x + 1;
        else { y--; p += 2 * (x - y) + 1; }
    }
    getch();
    closegraph();
    return 0;
}
