/* A text-mode menu with clrscr, gotoxy, textcolor and cprintf, then the chosen figure. */
#include <stdio.h>
#include <conio.h>
#include <graphics.h>

void main()
{
    int gd = DETECT, gm, ch;
    clrscr();
    textcolor(YELLOW);
    gotoxy(30, 5);
    cprintf("GRAPHICS MENU");
    textcolor(WHITE);
    gotoxy(30, 7); cprintf("1. Circle");
    gotoxy(30, 8); cprintf("2. Rectangle");
    gotoxy(30, 9); cprintf("3. Ellipse");
    gotoxy(30, 11); cprintf("Choice: ");
    scanf("%d", &ch);
    printf("at %d,%d\n", wherex(), wherey());
    initgraph(&gd, &gm, "");
    switch (ch) {
    case 1: circle(320, 240, 100); break;
    case 2: rectangle(200, 150, 440, 330); break;
    default: ellipse(320, 240, 0, 360, 150, 80); break;
    }
    getch();
    closegraph();
}
