/* A siren: sound() and nosound() with delay (silent without a console), bars for the pitch. */
#include <graphics.h>
#include <dos.h>
#include <conio.h>

void main()
{
    int gd = DETECT, gm, f, x = 10;
    initgraph(&gd, &gm, "");
    for (f = 400; f <= 1600; f += 100) {
        sound(f);
        setfillstyle(SOLID_FILL, f / 100 % 15 + 1);
        bar(x, 460 - f / 4, x + 30, 460);
        x += 40;
        delay(50);
    }
    nosound();
    outtextxy(10, 10, "Siren done");
    getch();
    closegraph();
}
