/* Turbo C's string extras: strupr, strlwr, strrev, stricmp, strcmpi, ltoa, ultoa. */
#include <string.h>
#include <stdlib.h>
#include <stdio.h>
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm;
    char a[32] = "Computer Graphics", b[32], num[40];
    initgraph(&gd, &gm, "");
    strcpy(b, a);
    outtextxy(10, 10, strupr(b));
    outtextxy(10, 30, strlwr(b));
    outtextxy(10, 50, strrev(b));
    printf("%d %d %d\n", stricmp("LINE", "line"), strcmpi("abc", "ABD") < 0, strnicmp("CIRCLEx", "circley", 6));
    outtextxy(10, 70, ltoa(-123456L, num, 10));
    outtextxy(10, 90, ultoa(4000000000UL, num, 16));
    outtextxy(10, 110, itoa(-1, num, 16));
    outtextxy(10, 130, itoa(10, num, 2));
    printf("%s\n", num);
    getch();
    closegraph();
}
