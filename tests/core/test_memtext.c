/*
 * test_memtext.c - the DOS text layer on the memory backend (BGI_TEXTLAYER=1):
 * printf and scanf show on the graphics screen as on DOS, scanf's answers
 * read from the piped stdin and echoed there, so a snapshot shows the
 * prompts; without the variable stdout stays the program's own (what CI
 * captures) and the screen shows no text.
 */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "check.h"

/* The text at row 0..7 from x = 0 is what outtextxy draws there: compared
 * as lit / unlit pixels against page 1, where outtextxy wrote it. */
static int row_matches(int row, const char *text)
{
    int w = 8 * (int)strlen(text), y0 = row * 8, differ = 0, lit = 0;
    setactivepage(1);
    cleardevice();
    setcolor(WHITE);
    outtextxy(0, y0, text);
    for (int y = y0; y < y0 + 8; y++)
        for (int x = 0; x < w + 8; x++) {
            setactivepage(1);
            int want = getpixel(x, y) != 0;
            setactivepage(0);
            int got = getpixel(x, y) != 0;
            differ += want != got;
            lit += got;
        }
    setactivepage(0);
    if (differ)
        fprintf(stderr, "row %d: %d pixels differ from '%s' (%d lit)\n", row, differ, text, lit);
    return differ == 0 && lit > 0;
}

int main(void)
{
    FILE *own = stdout;
    int p[2];
    CHECK(pipe(p) == 0);
    CHECK(write(p[1], "12 34\n", 6) == 6);
    close(p[1]);
    dup2(p[0], 0);
    close(p[0]);

    setenv("BGI_TEXTLAYER", "1", 1);
    int gd = DETECT, gm = 0, a = 0, b = 0;
    initgraph(&gd, &gm, "");
    CHECK_EQ(graphresult(), grOk);
    CHECK(stdout != own); /* the layer has it */
    printf("N? ");
    CHECK_EQ(scanf("%d %d", &a, &b), 2);
    CHECK_EQ(a, 12);
    CHECK_EQ(b, 34);
    printf("sum %d\n", a + b);
    fflush(stdout);
    CHECK(row_matches(0, "N? 12 34"));
    CHECK(row_matches(1, "sum 46"));
    closegraph();
    CHECK(stdout == own);

    /* Off (the default): nothing on the screen, stdout untouched. */
    unsetenv("BGI_TEXTLAYER");
    initgraph(&gd, &gm, "");
    CHECK(stdout == own);
    printf("not on the screen\n");
    fflush(stdout);
    int lit = 0;
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 200; x++)
            lit += getpixel(x, y) != 0;
    CHECK_EQ(lit, 0);
    closegraph();
    return check_failures ? 1 : 0;
}
