/* Moving a box with the arrow keys read by bioskey(0); Esc ends. */
#include <graphics.h>
#include <bios.h>
#include <conio.h>

#define UP 0x4800
#define DOWN 0x5000
#define LEFT 0x4b00
#define RIGHT 0x4d00
#define ESC 0x011b

void main()
{
    int gd = DETECT, gm, key, x = 300, y = 220;
    initgraph(&gd, &gm, "");
    do {
        setfillstyle(SOLID_FILL, LIGHTBLUE);
        bar(x, y, x + 40, y + 40);
        while (bioskey(1) == 0)
            ;
        key = bioskey(0);
        setfillstyle(SOLID_FILL, DARKGRAY);
        bar(x, y, x + 40, y + 40);
        switch (key) {
        case UP: y -= 20; break;
        case DOWN: y += 20; break;
        case LEFT: x -= 20; break;
        case RIGHT: x += 20; break;
        }
    } while (key != ESC);
    setfillstyle(SOLID_FILL, LIGHTBLUE);
    bar(x, y, x + 40, y + 40);
    closegraph();
}
