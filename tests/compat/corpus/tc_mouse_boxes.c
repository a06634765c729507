/* A menu of boxes picked with the mouse by hand-written INT 33h calls:
 * reset (0), show (1), hide (2), position and buttons (3), set position
 * (4), horizontal and vertical limits (7, 8). Waits for a button with a
 * polling loop (no kbhit), fills the box that was clicked, a right click
 * ends it. */
#include <graphics.h>
#include <dos.h>
#include <stdio.h>

union REGS i, o;

int callmouse(int fn, int cx, int dx)
{
    i.x.ax = fn;
    i.x.cx = cx;
    i.x.dx = dx;
    int86(0x33, &i, &o);
    return o.x.ax;
}

void waitpress(int *b, int *x, int *y)
{
    do {
        callmouse(3, 0, 0);
    } while (o.x.bx == 0);
    *b = o.x.bx;
    *x = o.x.cx;
    *y = o.x.dx;
    do {
        callmouse(3, 0, 0);
    } while (o.x.bx != 0);
}

void main()
{
    int gd = DETECT, gm, k, b, x, y, picks = 0;
    char msg[60];
    initgraph(&gd, &gm, "");
    if (callmouse(0, 0, 0) == 0) {
        printf("no mouse driver\n");
        closegraph();
        return;
    }
    printf("mouse with %d buttons\n", o.x.bx);
    for (k = 0; k < 4; k++)
        rectangle(60 + k * 130, 100, 160 + k * 130, 200);
    outtextxy(60, 60, "Click a box, right button ends");
    callmouse(4, 333, 222);
    callmouse(3, 0, 0);
    sprintf(msg, "set to %d,%d", o.x.cx, o.x.dx);
    printf("%s\n", msg);
    outtextxy(60, 400, msg);
    callmouse(7, 40, 600);   /* keep it near the boxes */
    callmouse(8, 220, 90);   /* swapped limits: the driver takes 90..220 */
    callmouse(1, 0, 0);
    for (;;) {
        waitpress(&b, &x, &y);
        if (b & 2)
            break;
        callmouse(2, 0, 0);
        for (k = 0; k < 4; k++)
            if (x >= 60 + k * 130 && x <= 160 + k * 130 && y >= 100 && y <= 200) {
                setfillstyle(SOLID_FILL, k + 1);
                bar(61 + k * 130, 101, 159 + k * 130, 199);
                picks++;
            }
        printf("press at %d,%d\n", x, y);
        callmouse(1, 0, 0);
    }
    sprintf(msg, "%d boxes picked, right button at %d,%d", picks, x, y);
    outtextxy(60, 300, msg);
    printf("%s\n", msg);
    closegraph();
}
