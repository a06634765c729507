/* A Turbo C folder copied over: trip.chr beside the program (initgraph's
 * "" is the current directory; DOS names in any case), the sans serif and
 * small fonts from no file (the stand-ins), a user font by
 * installuserfont, and a broken file that must fall back to the default
 * font. */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>

void show(int font, int size, int y, char *label)
{
    int err;
    settextstyle(font, HORIZ_DIR, size);
    err = graphresult();
    outtextxy(20, y, label);
    printf("%s: font %d, %s, textheight %d\n", label, font, err == grOk ? "ok" : grapherrormsg(err),
           textheight("H"));
}

int main()
{
    int gd = DETECT, gm, mine, bad;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk)
        return 1;
    show(TRIPLEX_FONT, 4, 10, "Triplex");
    show(SANS_SERIF_FONT, 4, 80, "Sans serif");
    show(SMALL_FONT, 6, 150, "Small font");
    mine = installuserfont("MYFONT.CHR");
    show(mine, 3, 210, "My own font");
    bad = installuserfont("BROKEN.CHR");
    show(bad, 3, 280, "Broken font");
    printf("installuserfont: %d %d\n", mine, bad);
    setcolor(YELLOW);
    show(TRIPLEX_FONT, 2, 350, "Triplex again, small");
    getch();
    closegraph();
    return 0;
}
