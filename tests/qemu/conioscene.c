/*
 * conioscene.c - bgiprobe's conio commands: one Turbo C conio scene (every
 * call of conio.h's text screen) run on a real console in text mode, on
 * the graphics screen's DOS text layer, after restorecrtmode and after
 * closegraph; the same scene on the memory backend's text layer; and the
 * console's cells read back from /dev/vcsaN.
 *
 *   bgiprobe conio      the phases on the console (stdout on the VT): after
 *                       each "@@CONIO <phase> <wherex> <wherey>" on stderr
 *                       it waits for a key (the host reads the screen first);
 *                       before each scene's keyboard part "@@WANTKEYS conio";
 *                       the cursor: solid, normal (graphics, after
 *                       restorecrtmode), none (after closegraph)
 *   bgiprobe conio-memory
 *                       the scene on the memory backend's text layer
 *                       (BGI_TEXTLAYER=1, keys from BGI_INPUT), its cells
 *                       as "@@CELLS <row> <hex>" for 25 rows of 80 cells
 *                       (character, attribute), the picture at closegraph
 *                       (BGI_SNAPSHOT)
 *   bgiprobe vcsa TAG [N]
 *                       /dev/vcsaN (1): "@@VROW TAG <row> <hex>" for the top
 *                       25 rows of 80 cells, then "@@VCSA TAG <rows> <cols>
 *                       <x> <y>" (the cursor, 0-based, as vcsa's header)
 */
#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "conio.h"
#include "graphics.h"
#include "bgi/internal.h"
#include "conioscene.h"

#define ROWS 25
#define COLS 80

/* The scene, in Turbo C's 80x25 (its expected cells: conio-expect.txt). */
static void scene(bool graphics, int cursor)
{
    char buf[8];
    int a = 0, b = 0;
    if (graphics) { /* textmode would leave graphics, as Turbo C's */
        normvideo();
        window(1, 1, 80, 25);
        clrscr();
    } else {
        textmode(C80);
    }
    _setcursortype(cursor);
    textattr(YELLOW | (BLUE << 4));
    cputs("conio on a console");
    cprintf("\n%d+%d=%d", 2, 3, 5); /* \n: down only, the column kept */
    putch('!');
    gotoxy(1, 3);
    textcolor(LIGHTRED | BLINK);
    textbackground(GREEN);
    cputs("blink");
    textattr(BLACK | (LIGHTGRAY << 4));
    cputs(" inv ");

    window(41, 5, 60, 10); /* 20 columns, 6 rows */
    textattr(WHITE | (RED << 4));
    clrscr();
    cputs("abcdefghijklmnopqrstuvwxyz"); /* wraps at the window's edge */
    cprintf("\r\nline3\r\nline4\r\nline5\r\nline6");
    cprintf("\r\nline7"); /* scrolls the window only */
    gotoxy(1, 2);
    delline();
    gotoxy(1, 3);
    insline();
    gotoxy(3, 1);
    clreol();
    gotoxy(1, 3);
    int x = wherex(), y = wherey();
    cprintf("at %d,%d", x, y);

    window(1, 12, 80, 17); /* the keyboard part, full width */
    textattr(LIGHTGREEN);
    clrscr();
    cputs("scrolls away\r\n");
    cputs("key: ");
    fprintf(stderr, "@@WANTKEYS conio\n");
    int c = getche();
    cprintf(" got %d\r\n", c);
    cputs("name: ");
    buf[0] = 6; /* 5 characters and the NUL */
    cgets(buf);
    cprintf("\n[%d:%s]", buf[1], buf + 2);
    cputs("\r\nn: ");
    if (cscanf("%d %d", &a, &b) != 2)
        a = b = -1;
    cprintf("\nsum %d\r\n", a + b); /* at the window's bottom: it scrolls */
    cputs("scrolled");

    window(1, 1, 80, 25);
    textattr(LIGHTGRAY);
    gotoxy(70, 25);
    cputs("end");
}

static void phase(const char *name)
{
    fflush(stdout);
    delay(1); /* in graphics it presents: what the host dumps is on the screen */
    fprintf(stderr, "@@CONIO %s %d %d\n", name, wherex(), wherey());
    int k = getch();
    if (k != 'x')
        fprintf(stderr, "@@FAIL conio-%s-key got %d, want 120\n", name, k);
}

int conio_run(void)
{
    scene(false, _SOLIDCURSOR);
    phase("text");
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk) {
        fprintf(stderr, "@@FAIL conio-initgraph %s\n", grapherrormsg(graphresult()));
        return 1;
    }
    scene(true, _NORMALCURSOR); /* the text layer draws no cursor */
    phase("graphics");
    restorecrtmode();
    scene(false, _NORMALCURSOR);
    phase("crt");
    closegraph();
    scene(false, _NOCURSOR);
    phase("closed");
    return 0;
}

static void hex_row(const char *what, int row, const unsigned char *cells)
{
    printf("%s %d ", what, row);
    for (int i = 0; i < COLS * 2; i++)
        printf("%02x", cells[i]);
    printf("\n");
}

int conio_memory(void)
{
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk)
        return 1;
    struct bgi *g = bgi_current();
    if (!g->textlayer_on) {
        fprintf(stderr, "conio-memory: no text layer (BGI_TEXTLAYER=1)\n");
        return 1;
    }
    scene(true, _SOLIDCURSOR);
    static unsigned char cells[ROWS][COLS * 2];
    for (int r = 0; r < ROWS; r++)
        for (int i = 0; i < COLS; i++) {
            int v = bgi_textlayer_cell(&g->textlayer, i, r);
            cells[r][2 * i] = (unsigned char)(v & 0xff);
            cells[r][2 * i + 1] = (unsigned char)((v >> 8) & 0xff);
        }
    int x = g->textlayer.s.x, y = g->textlayer.s.y;
    closegraph(); /* stdout is the program's again (the layer had it) */
    for (int r = 0; r < ROWS; r++)
        hex_row("@@CELLS", r, cells[r]);
    printf("@@CURSOR %d %d\n", x, y);
    return 0;
}

int conio_vcsa(const char *tag, const char *n)
{
    char path[32];
    snprintf(path, sizeof path, "/dev/vcsa%s", n ? n : "1");
    int fd = open(path, O_RDONLY);
    if (fd < 0) {
        printf("@@FAIL vcsa-%s %s: %s\n", tag, path, strerror(errno));
        return 1;
    }
    unsigned char head[4];
    static unsigned char screen[256 * 256 * 2];
    ssize_t got = read(fd, head, 4);
    ssize_t len = got == 4 ? read(fd, screen, sizeof screen) : -1;
    close(fd);
    int rows = head[0], cols = head[1];
    if (got != 4 || cols < COLS || rows < ROWS || len < (ssize_t)rows * cols * 2) {
        printf("@@FAIL vcsa-%s %s: %dx%d, read %zd\n", tag, path, cols, rows, len);
        return 1;
    }
    char what[64];
    snprintf(what, sizeof what, "@@VROW %s", tag);
    for (int r = 0; r < ROWS; r++)
        hex_row(what, r, screen + (size_t)r * (size_t)cols * 2);
    printf("@@VCSA %s %d %d %d %d\n", tag, rows, cols, head[2], head[3]);
    return 0;
}
