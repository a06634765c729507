// WinBGIm image files: a picture saved with writeimagefile as BMP, PNG and
// PPM (by the extension), read back with readimagefile at its own size,
// enlarged and shrunk; a missing file and a broken one set graphresult and
// draw nothing.
#include <graphics.h>
#include <stdio.h>

static long size_of(const char *name)
{
    FILE *f = fopen(name, "rb");
    long n = -1;
    if (f) {
        fseek(f, 0, SEEK_END);
        n = ftell(f);
        fclose(f);
    }
    return n;
}

int main()
{
    initwindow(640, 480, "image files");
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, 0, 159, 119);
    setcolor(YELLOW);
    circle(80, 60, 40);
    setfillstyle(SOLID_FILL, LIGHTRED);
    fillellipse(80, 60, 20, 10);
    setcolor(COLOR(255, 128, 0));
    line(0, 119, 159, 0);
    writeimagefile("scene.bmp", 0, 0, 159, 119);
    writeimagefile("scene.png", 0, 0, 159, 119);
    writeimagefile("scene.ppm", 0, 0, 159, 119);
    printf("bmp %ld bytes, png > 0: %d, ppm %ld bytes\n", size_of("scene.bmp"), size_of("scene.png") > 0,
           size_of("scene.ppm"));
    cleardevice();
    readimagefile("scene.bmp", 0, 0, 159, 119);   // its own size
    printf("bmp: %d\n", graphresult());
    readimagefile("scene.png", 200, 0, 519, 239); // twice as big
    printf("png: %d\n", graphresult());
    readimagefile("scene.ppm", 0, 300, 79, 359);  // half
    printf("ppm: %d\n", graphresult());
    readimagefile("scene.bmp", 560, 300);          // the default corner: its own size, clipped
    printf("bmp at 560,300: %d\n", graphresult());

    setcolor(WHITE);
    rectangle(299, 299, 401, 401);
    readimagefile("missing.bmp", 300, 300, 400, 400);
    int missing = graphresult();
    FILE *f = fopen("broken.png", "wb");
    fputs("\x89PNG\r\n\x1a\nthis is not a picture", f);
    fclose(f);
    readimagefile("broken.png", 300, 300, 400, 400);
    int broken = graphresult();
    printf("missing: %s; broken: %s\n", grapherrormsg(missing), grapherrormsg(broken));
    printf("inside the box: %d\n", getpixel(350, 350));
    getch();
    closegraph();
    return 0;
}
