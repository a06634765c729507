/* Digital clock and date: gettime, getdate, settextstyle; 5 seconds. */
#include <graphics.h>
#include <dos.h>
#include <stdio.h>
#include <conio.h>

main()
{
    int gd = DETECT, gm, n;
    struct time t;
    struct date d;
    char s[40];
    initgraph(&gd, &gm, "");
    for (n = 0; n < 5; n++) {
        gettime(&t);
        getdate(&d);
        cleardevice();
        settextstyle(DEFAULT_FONT, HORIZ_DIR, 4);
        sprintf(s, "%02d:%02d:%02d", t.ti_hour, t.ti_min, t.ti_sec);
        outtextxy(150, 200, s);
        settextstyle(DEFAULT_FONT, HORIZ_DIR, 2);
        sprintf(s, "%02d/%02d/%d", d.da_day, d.da_mon, d.da_year);
        outtextxy(200, 300, s);
        sleep(1);
    }
    printf("%02d:%02d:%02d.%02d %d-%d-%d\n", t.ti_hour, t.ti_min, t.ti_sec, t.ti_hund, d.da_year, d.da_mon, d.da_day);
    getch();
    closegraph();
}
