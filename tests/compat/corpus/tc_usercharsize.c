/* Borland's setusercharsize example: "Norm", then one third as wide
 * ("Short"), then three times as wide ("Wide"), at size 4 of the triplex
 * font, each after the other on one line. */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, w1, w2, w3;
    initgraph(&gd, &gm, "");
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    moveto(0, getmaxy() / 2);
    outtext("Norm ");
    w1 = textwidth("Norm ");
    setusercharsize(1, 3, 1, 1);
    outtext("Short ");
    w2 = textwidth("Short ");
    setusercharsize(3, 1, 1, 1);
    outtext("Wide");
    w3 = textwidth("Wide");
    printf("widths %d %d %d, x %d\n", w1, w2, w3, getx());
    getch();
    closegraph();
}
