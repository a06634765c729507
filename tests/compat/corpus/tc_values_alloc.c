/* values.h's limits, alloc.h's farmalloc/coreleft and mem.h's setmem/movmem. */
#include <values.h>
#include <alloc.h>
#include <mem.h>
#include <stdio.h>
#include <graphics.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, i;
    char far *buf;
    char copy[64];
    printf("MAXINT %d, MAXSHORT %d, coreleft > 0: %d\n", MAXINT, MAXSHORT, coreleft() > 0);
    buf = (char far *)farmalloc(64);
    if (buf == NULL)
        return 1;
    setmem(buf, 64, 'x');
    buf[63] = 0;
    movmem(buf, copy, 64);
    initgraph(&gd, &gm, "");
    for (i = 0; i < 8; i++) {
        copy[8 + i] = 0;
        outtextxy(10, 10 + i * 12, copy + i);
        copy[8 + i] = 'x';
    }
    farfree(buf);
    getch();
    closegraph();
    return 0;
}
