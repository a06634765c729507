/* A window as large as the screen: initwindow(getmaxwidth(), getmaxheight()). */
#include <graphics.h>
#include <stdio.h>

int main(void)
{
    int w = getmaxwidth(), h = getmaxheight();
    initwindow(w, h, "full screen");
    rectangle(0, 0, w - 1, h - 1);
    line(0, 0, w - 1, h - 1);
    printf("%d %d %d\n", w, h, getcurrentwindow());
    getch();
    closewindow(getcurrentwindow());
    printf("after closewindow: %d\n", getcurrentwindow());
    return 0;
}
