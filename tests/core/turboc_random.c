/* A Turbo C lab program's random numbers: <graphics.h> and then <stdlib.h>
 * (no dos.h), random(n) and randomize() as Turbo C's stdlib.h had them.
 * Built as C89 -pedantic. */
#include <graphics.h>
#include <stdlib.h>
#include <stdio.h>

int main(void)
{
    int gd = DETECT, gm, i, bad = 0, seen[6] = { 0 }, k;
    initgraph(&gd, &gm, "");
    randomize();
    for (i = 0; i < 600; i++) {
        int r = random(6);
        if (r < 0 || r > 5)
            bad++;
        else
            seen[r]++;
        putpixel(random(getmaxx() + 1), random(getmaxy() + 1), random(16));
    }
    for (k = 0; k < 6; k++)
        if (seen[k] == 0)
            bad++;
    closegraph();
    printf("%s\n", bad ? "random(n) out of range or not spread" : "ok");
    return bad != 0;
}
