/* RED_VALUE, GREEN_VALUE, BLUE_VALUE and converttorgb on palette and true colours. */
#include <graphics.h>
#include <stdio.h>

int main()
{
    int c, i;
    initwindow(640, 480);
    c = converttorgb(LIGHTRED);
    printf("LIGHTRED = %d %d %d\n", RED_VALUE(c), GREEN_VALUE(c), BLUE_VALUE(c));
    c = COLOR(10, 20, 30);
    printf("COLOR = %d %d %d, same: %d\n", RED_VALUE(c), GREEN_VALUE(c), BLUE_VALUE(c), converttorgb(c) == c);
    for (i = 0; i < 16; i++) {
        c = converttorgb(i);
        setfillstyle(SOLID_FILL, COLOR(RED_VALUE(c), GREEN_VALUE(c), BLUE_VALUE(c)));
        bar(i * 40, 100, i * 40 + 39, 300);
    }
    getch();
    closegraph();
    return 0;
}
