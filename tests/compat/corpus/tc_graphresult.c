/* The textbook initgraph check: graphresult, grapherrormsg, exit from process.h. */
#include <graphics.h>
#include <stdio.h>
#include <process.h>
#include <conio.h>

int main(void)
{
    int gdriver = DETECT, gmode, errorcode;
    initgraph(&gdriver, &gmode, "");
    errorcode = graphresult();
    if (errorcode != grOk) {
        printf("Graphics error: %s\n", grapherrormsg(errorcode));
        printf("Press any key to halt:");
        getch();
        exit(1);
    }
    printf("%s %s %d x %d\n", getdrivername(), getmodename(gmode), getmaxx() + 1, getmaxy() + 1);
    line(0, 0, getmaxx(), getmaxy());
    line(0, getmaxy(), getmaxx(), 0);
    getch();
    closegraph();
    return 0;
}
