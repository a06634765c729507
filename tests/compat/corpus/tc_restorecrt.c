/* restorecrtmode to print in text mode, setgraphmode to come back. */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, mode;
    initgraph(&gd, &gm, "");
    outtextxy(10, 10, "graphics 1");
    mode = getgraphmode();
    getch();
    restorecrtmode();
    printf("text mode, press a key\n");
    getch();
    setgraphmode(mode);
    circle(320, 240, 80);
    outtextxy(10, 10, "graphics 2");
    getch();
    closegraph();
}
