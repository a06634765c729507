/* The classic hand-written mouse functions over int86(0x33, ...). */
#include <graphics.h>
#include <dos.h>
#include <conio.h>
#include <stdio.h>

union REGS in, out;

int initmouse()
{
    in.x.ax = 0;
    int86(0x33, &in, &out);
    return out.x.ax;
}

void showmouseptr()
{
    in.x.ax = 1;
    int86(0x33, &in, &out);
}

void hidemouseptr()
{
    in.x.ax = 2;
    int86(0x33, &in, &out);
}

void getmousepos(int *button, int *x, int *y)
{
    in.x.ax = 3;
    int86(0x33, &in, &out);
    *button = out.x.bx;
    *x = out.x.cx;
    *y = out.x.dx;
}

void restrictmouseptr(int x1, int y1, int x2, int y2)
{
    in.x.ax = 7;
    in.x.cx = x1;
    in.x.dx = x2;
    int86(0x33, &in, &out);
    in.x.ax = 8;
    in.x.cx = y1;
    in.x.dx = y2;
    int86(0x33, &in, &out);
}

void main()
{
    int gd = DETECT, gm, status, button, x, y;
    char msg[40];
    initgraph(&gd, &gm, "");
    status = initmouse();
    if (status == 0) {
        outtextxy(10, 10, "Mouse support not available.");
        printf("no mouse\n");
    } else {
        showmouseptr();
        restrictmouseptr(100, 100, 500, 400);
        getmousepos(&button, &x, &y);
        sprintf(msg, "x=%d y=%d b=%d", x, y, button);
        outtextxy(10, 10, msg);
        hidemouseptr();
    }
    rectangle(100, 100, 500, 400);
    getch();
    closegraph();
}
