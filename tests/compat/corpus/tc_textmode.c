/* After graphics: textmode(C80), _setcursortype, gettextinfo. */
#include <graphics.h>
#include <conio.h>
#include <stdio.h>

void main()
{
    int gd = DETECT, gm;
    struct text_info ti;
    initgraph(&gd, &gm, "");
    rectangle(100, 100, 540, 380);
    outtextxy(250, 230, "press a key");
    getch();
    textmode(C80);
    _setcursortype(_NOCURSOR);
    gettextinfo(&ti);
    printf("%dx%d window %d..%d\n", ti.screenwidth, ti.screenheight, ti.winleft, ti.winright);
    _setcursortype(_NORMALCURSOR);
    printf("graphics mode? %d\n", graphresult() == grOk);
}
