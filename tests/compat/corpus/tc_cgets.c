/* cgets reads the name (first byte: the most characters), then a greeting in graphics. */
#include <conio.h>
#include <stdio.h>
#include <graphics.h>
#include <string.h>

void main()
{
    int gd = DETECT, gm;
    char buf[23], *name, msg[40];
    buf[0] = 20;
    cputs("Your name: ");
    name = cgets(buf);
    printf("read %d: %s\n", buf[1], name);
    initgraph(&gd, &gm, "");
    strcpy(msg, "Hello, ");
    strcat(msg, name);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(50, 200, msg);
    getch();
    closegraph();
}
