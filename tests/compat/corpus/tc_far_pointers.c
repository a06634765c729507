/* Old memory-model keywords: far and huge pointers, a near function. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

int near square(int v) { return v * v; }

void far label(char far *text, int y)
{
    outtextxy(20, y, text);
}

main()
{
    int gd = DETECT, gm, i;
    char far *title = "far pointers";
    int huge *table;
    static int data[10];
    table = data;
    for (i = 0; i < 10; i++)
        table[i] = square(i);
    initgraph(&gd, &gm, "");
    label(title, 10);
    for (i = 0; i < 10; i++)
        bar(20 + i * 30, 400 - table[i] * 3, 40 + i * 30, 400);
    printf("%d\n", table[9]);
    getch();
    closegraph();
}
