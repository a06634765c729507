/* getimage/putimage with XOR_PUT to move a sprite, malloc(imagesize). */
#include <graphics.h>
#include <stdlib.h>
#include <conio.h>
#include <dos.h>

main()
{
    int gd = DETECT, gm, x;
    void *img;
    unsigned size;
    initgraph(&gd, &gm, "");
    setfillstyle(SOLID_FILL, YELLOW);
    fillellipse(50, 50, 20, 20);
    size = imagesize(30, 30, 70, 70);
    img = malloc(size);
    getimage(30, 30, 70, 70, img);
    putimage(30, 30, img, XOR_PUT);
    for (x = 30; x < 500; x += 10) {
        putimage(x, 200, img, XOR_PUT);
        delay(10);
        putimage(x, 200, img, XOR_PUT);
    }
    putimage(x, 200, img, COPY_PUT);
    free(img);
    getch();
    closegraph();
}
