// Inheritance with virtual draw(): Shape, Line, Rect, Circ.
#include <iostream.h>
#include <graphics.h>
#include <conio.h>

class Shape {
public:
    virtual void draw() = 0;
    virtual ~Shape() {}
};
class Line : public Shape {
    int a, b, c, d;
public:
    Line(int x1, int y1, int x2, int y2) : a(x1), b(y1), c(x2), d(y2) {}
    void draw() { setcolor(WHITE); line(a, b, c, d); }
};
class Rect : public Shape {
    int l, t, r, bt;
public:
    Rect(int x1, int y1, int x2, int y2) : l(x1), t(y1), r(x2), bt(y2) {}
    void draw() { setcolor(YELLOW); rectangle(l, t, r, bt); }
};
class Circ : public Shape {
    int x, y, rad;
public:
    Circ(int cx, int cy, int cr) : x(cx), y(cy), rad(cr) {}
    void draw() { setcolor(LIGHTGREEN); circle(x, y, rad); }
};

void main()
{
    int gd = DETECT, gm;
    Shape *s[3];
    s[0] = new Line(20, 20, 620, 460);
    s[1] = new Rect(100, 100, 300, 250);
    s[2] = new Circ(450, 300, 90);
    initgraph(&gd, &gm, "");
    for (int i = 0; i < 3; i++) {
        s[i]->draw();
        delete s[i];
    }
    getch();
    closegraph();
}
