/* conio's window: cputs wraps inside it, wherex/wherey are relative to it. */
#include <conio.h>
#include <stdio.h>
#include <graphics.h>

main()
{
    int gd = DETECT, gm;
    clrscr();
    window(10, 5, 30, 10);
    textbackground(BLUE);
    clrscr();
    cputs("This line is longer than the window is wide.");
    printf(" [%d,%d]\n", wherex(), wherey());
    gotoxy(3, 2);
    printf("[%d,%d]\n", wherex(), wherey());
    gotoxy(40, 2); /* outside the window: ignored */
    printf("[%d,%d]\n", wherex(), wherey());
    clreol();
    insline();
    delline();
    window(1, 1, 80, 25);
    textattr(0x1E);
    normvideo();
    initgraph(&gd, &gm, "");
    rectangle(10 * 8, 5 * 8, 30 * 8, 10 * 8);
    getch();
    closegraph();
}
