/* A mouse paint loop: draws while the left button is held, Esc ends. */
#include <graphics.h>
#include <dos.h>
#include <conio.h>

union REGS r;

int mouse(int fn, int *b, int *x, int *y)
{
    r.x.ax = fn;
    int86(0x33, &r, &r);
    *b = r.x.bx;
    *x = r.x.cx;
    *y = r.x.dx;
    return r.x.ax;
}

void main()
{
    int gd = DETECT, gm, b, x, y, px = -1, py = -1, present;
    initgraph(&gd, &gm, "");
    present = mouse(0, &b, &x, &y);
    outtextxy(10, 10, present ? "Paint with the left button, Esc quits" : "No mouse: Esc quits");
    mouse(1, &b, &x, &y);
    for (;;) {
        if (kbhit() && getch() == 27)
            break;
        mouse(3, &b, &x, &y);
        if (b & 1) {
            if (px >= 0)
                line(px, py, x, y);
            px = x;
            py = y;
        } else {
            px = -1;
        }
        delay(10);
    }
    closegraph();
}
