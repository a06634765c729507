/* Fonts from the BGI directory given to initgraph (SANS.CHR there), then
 * from BGI_FONTDIR (TRIP.CHR, LITT.CHR there); a font in neither, with
 * BGI_FONTDIR set, is not found and the default font is used. */
#include <graphics.h>
#include <stdio.h>
#include <conio.h>

int main(void)
{
    int gd = DETECT, gm, i, err;
    static int fonts[] = { TRIPLEX_FONT, SANS_SERIF_FONT, SMALL_FONT, GOTHIC_FONT };
    static char *names[] = { "Triplex", "Sans serif", "Small", "Gothic" };
    initgraph(&gd, &gm, "BGI");
    for (i = 0; i < 4; i++) {
        settextstyle(fonts[i], HORIZ_DIR, i == 2 ? 7 : 4);
        err = graphresult();
        setcolor(i + 10);
        outtextxy(20, 20 + 100 * i, names[i]);
        printf("%s: %s, textheight %d\n", names[i], err == grOk ? "ok" : grapherrormsg(err), textheight("H"));
    }
    getch();
    closegraph();
    return 0;
}
