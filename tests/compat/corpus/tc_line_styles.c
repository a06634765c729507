/* Line styles, a user bit pattern and thick lines. */
#include <graphics.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, s;
    initgraph(&gd, &gm, "");
    for (s = 0; s < 4; s++) {
        setlinestyle(s, 0, NORM_WIDTH);
        line(50, 50 + s * 40, 590, 50 + s * 40);
        setlinestyle(s, 0, THICK_WIDTH);
        line(50, 250 + s * 40, 590, 250 + s * 40);
    }
    setlinestyle(USERBIT_LINE, 0xF0F0, NORM_WIDTH);
    rectangle(30, 30, 610, 450);
    getch();
    closegraph();
}
