/* The calls Borland answers with grNoInitGraph before initgraph and after
 * closegraph; registerbgidriver/registerbgifont's return values (every
 * BGIOBJ object, near and far, a .BGI file's bytes); cprintf
 * at any length. Each of these was answered wrongly before (issue 12). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "conio.h"
#include "graphics.h"

static void no_graphics(const char *when)
{
    fprintf(stderr, "-- %s\n", when);
    (void)graphresult();
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grNoInitGraph);
    CHECK_EQ(textwidth("abc"), 0);
    CHECK_EQ(graphresult(), grNoInitGraph);
    CHECK_EQ(textheight("abc"), 0);
    CHECK_EQ(graphresult(), grNoInitGraph);
    CHECK_EQ(installuserfont("LITT.CHR"), grNoInitGraph);
    CHECK_EQ(graphresult(), grNoInitGraph);
    settextjustify(CENTER_TEXT, CENTER_TEXT);
    CHECK_EQ(graphresult(), grNoInitGraph);
    setusercharsize(1, 2, 3, 4);
    CHECK_EQ(graphresult(), grNoInitGraph);
    struct viewporttype vp;
    memset(&vp, 0x55, sizeof vp);
    getviewsettings(&vp);
    CHECK_EQ(graphresult(), grNoInitGraph);
    CHECK(vp.left == 0 && vp.top == 0 && vp.right == 0 && vp.bottom == 0 && vp.clip == 0);
    CHECK_EQ(graphresult(), grOk); /* graphresult resets */
}

int main(void)
{
    no_graphics("before initgraph");

    /* BGIOBJ's linked-in objects: Borland returns the driver number and the font ID */
    CHECK_EQ(registerbgidriver(EGAVGA_driver), VGA);
    CHECK_EQ(registerbgifont(triplex_font), TRIPLEX_FONT);
    CHECK_EQ(registerbgifont(small_font), SMALL_FONT);
    CHECK_EQ(registerbgifont(sansserif_font), SANS_SERIF_FONT);
    CHECK_EQ(registerbgifont(gothic_font), GOTHIC_FONT);
    CHECK_EQ(registerfarbgifont((void *)gothic_font), GOTHIC_FONT);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(registerbgifont(NULL), grInvalidFont);
    CHECK_EQ(graphresult(), grInvalidFont);
    CHECK_EQ(registerbgifont(EGAVGA_driver), grInvalidFont); /* a driver is not a font */
    CHECK_EQ(registerbgidriver(NULL), grInvalidDriver);
    CHECK_EQ(graphresult(), grInvalidDriver);
    /* every driver object of Turbo C's BGIOBJ, and /F's far ones: its number */
    CHECK_EQ(registerbgidriver(CGA_driver), CGA);
    CHECK_EQ(registerbgidriver(Herc_driver), HERCMONO);
    CHECK_EQ(registerbgidriver(ATT_driver), ATT400);
    CHECK_EQ(registerbgidriver(PC3270_driver), PC3270);
    CHECK_EQ(registerbgidriver(IBM8514_driver), IBM8514);
    CHECK_EQ(registerfarbgidriver(EGAVGA_driver_far), VGA);
    CHECK_EQ(registerfarbgidriver(Herc_driver_far), HERCMONO);
    CHECK_EQ(registerfarbgifont(triplex_font_far), TRIPLEX_FONT);
    CHECK_EQ(registerfarbgifont(gothic_font_far), GOTHIC_FONT);
    CHECK_EQ(graphresult(), grOk);
    /* a .BGI file's bytes read into memory, and anything else */
    static const char egavga_bgi[] = "pk\b\bBGI Device Driver (EGAVGA) 2.00 - Mar 21 1988\r\n\x1a";
    CHECK_EQ(registerfarbgidriver((void *)egavga_bgi), VGA);
    static const char junk[] = "pk\b\bXYZ";
    CHECK_EQ(registerfarbgidriver((void *)junk), grInvalidDriver);
    CHECK_EQ(registerfarbgidriver((void *)gothic_font), grInvalidDriver); /* a font is not a driver */
    CHECK_EQ(graphresult(), grInvalidDriver);

    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    CHECK_EQ(graphresult(), grOk);
    setviewport(10, 20, 100, 200, 1);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(textwidth("abc"), 48);
    struct viewporttype vp;
    getviewsettings(&vp);
    CHECK(vp.left == 10 && vp.top == 20 && vp.right == 100 && vp.bottom == 200 && vp.clip == 1);
    CHECK_EQ(graphresult(), grOk);
    closegraph();
    no_graphics("after closegraph");

    /* cprintf: all of a long text, and its length */
    char *big = malloc(5001);
    CHECK(big != NULL);
    for (int i = 0; i < 5000; i++)
        big[i] = (char)('a' + i % 26);
    big[5000] = 0;
    FILE *out = tmpfile();
    CHECK(out != NULL);
    fflush(stdout);
    FILE *saved = stdout;
    stdout = out;
    int n = cprintf("[%s]", big);
    fflush(stdout);
    stdout = saved;
    CHECK_EQ(n, 5002);
    CHECK_EQ(ftell(out), 5002);
    rewind(out);
    char *back = malloc(5003);
    CHECK(back != NULL);
    CHECK_EQ(fread(back, 1, 5003, out), 5002);
    CHECK(back[0] == '[' && memcmp(back + 1, big, 5000) == 0 && back[5001] == ']');
    fclose(out);
    free(back);
    free(big);
    CHECK_DONE();
}
