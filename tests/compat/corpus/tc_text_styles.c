/* Fonts, sizes, directions and justification of outtextxy. */
#include <graphics.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, i;
    initgraph(&gd, &gm, "C:\\TC\\BGI");
    for (i = 1; i <= 4; i++) {
        settextstyle(DEFAULT_FONT, HORIZ_DIR, i);
        outtextxy(10, 10 + i * 30, "Default");
    }
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 3);
    outtextxy(300, 40, "Triplex");
    settextstyle(SANS_SERIF_FONT, HORIZ_DIR, 3);
    outtextxy(300, 100, "Sans serif");
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    outtextxy(320, 300, "Centred");
    settextjustify(LEFT_TEXT, TOP_TEXT);
    outtextxy(10, 400, "Width: ");
    getch();
    closegraph();
}
