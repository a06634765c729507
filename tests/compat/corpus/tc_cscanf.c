/* cscanf for the circle's centre and radius, with getche for the answer. */
#include <conio.h>
#include <stdio.h>
#include <graphics.h>

main()
{
    int gd = DETECT, gm, x, y, r, n;
    char again;
    cprintf("Centre and radius: ");
    n = cscanf("%d %d %d", &x, &y, &r);
    cprintf("Draw it (y/n)? ");
    again = getche();
    printf("\n%d values, answer %c\n", n, again);
    if (again != 'y')
        return 1;
    initgraph(&gd, &gm, "");
    circle(x, y, r);
    getch();
    closegraph();
    return 0;
}
