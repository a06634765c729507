/* setbkcolor and setpalette change what colours show. */
#include <graphics.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, i;
    initgraph(&gd, &gm, "");
    for (i = 0; i < 16; i++) {
        setfillstyle(SOLID_FILL, i);
        bar(i * 40, 100, i * 40 + 39, 380);
    }
    setbkcolor(BLUE);
    setpalette(RED, EGA_LIGHTGREEN);
    getch();
    closegraph();
}
