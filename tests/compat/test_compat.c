/*
 * test_compat.c - the Turbo C and WinBGIm calls behind the corpus, one by
 * one with exact values: itoa & co, bioskey, int86 (INT 33h with a mouse
 * made present, INT 10h, others), gettime/getdate on the virtual clock,
 * sound, converttorgb, getmaxwidth, setcurrentwindow, and conio's window,
 * delline and insline on the DOS text layer of a page.
 */
#include <stdlib.h>
#include <string.h>

#include "../core/check.h"
#include "bgi/internal.h"
#include "input/input_int.h"
#include "conio.h"
#include "dos.h"
#include "bios.h"

#define CHECK_STR(a, b)                                                                    \
    do {                                                                                   \
        const char *sa_ = (a), *sb_ = (b);                                                 \
        if (strcmp(sa_, sb_) != 0) {                                                       \
            fprintf(stderr, "%s:%d: %s is \"%s\", expected \"%s\"\n", __FILE__, __LINE__, #a, \
                    sa_, sb_);                                                             \
            check_failures++;                                                              \
        }                                                                                  \
    } while (0)

unsigned bgi_sound_frequency(void);

static void strings(void)
{
    char b[80];
    CHECK_STR(itoa(0, b, 10), "0");
    CHECK_STR(itoa(-1234, b, 10), "-1234");
    CHECK_STR(itoa(-1, b, 16), "ffffffff"); /* the bits, as Borland's (32-bit int here) */
    CHECK_STR(itoa(255, b, 2), "11111111");
    CHECK_STR(itoa(35, b, 36), "z");
    CHECK_STR(itoa(5, b, 1), "");  /* bad radix: empty */
    CHECK_STR(itoa(5, b, 37), "");
    CHECK_STR(ltoa(-2147483647L - 1, b, 10), "-2147483648");
    CHECK_STR(ultoa(4294967295UL, b, 16), "ffffffff");
    CHECK_STR(ultoa(0, b, 8), "0");
    strcpy(b, "Bresenham Line");
    CHECK_STR(strupr(b), "BRESENHAM LINE");
    CHECK_STR(strlwr(b), "bresenham line");
    CHECK_STR(strrev(b), "enil mahneserb");
    strcpy(b, "");
    CHECK_STR(strrev(b), "");
    strcpy(b, "x");
    CHECK_STR(strrev(b), "x");
    CHECK_EQ(stricmp("Circle", "cIRCLE"), 0);
    CHECK(stricmp("abc", "abd") < 0);
    CHECK(strcmpi("B", "a") > 0);
    CHECK_EQ(strnicmp("ELLIPSEx", "ellipsey", 7), 0);
    CHECK(strncmpi("ELLIPSEx", "ellipsey", 8) != 0);
}

static void regs(union REGS *r, unsigned ax, unsigned bx, unsigned cx, unsigned dx)
{
    memset(r, 0, sizeof *r);
    r->x.ax = (unsigned short)ax;
    r->x.bx = (unsigned short)bx;
    r->x.cx = (unsigned short)cx;
    r->x.dx = (unsigned short)dx;
}

static void mouse(void)
{
    union REGS in, out;
    bgi_input *inp = &bgi_the_context.input;
    bgi_mouse *m = &bgi_input_priv_of(inp)->mouse;

    /* no pointer device: the driver is "not installed" */
    regs(&in, 0, 0, 0, 0);
    CHECK_EQ(int86(0x33, &in, &out), 0);
    CHECK_EQ(out.x.ax, 0);
    CHECK_EQ(out.x.cflag, 0);

    m->present = true; /* as the evdev reader does when a mouse opens */
    regs(&in, 0, 0, 0, 0);
    CHECK_EQ(int86(0x33, &in, &out), 0xFFFF);
    CHECK_EQ(out.x.bx, 2);
    CHECK(!bgi_input_cursor(inp, NULL, NULL, NULL)); /* reset hides the cursor */
    regs(&in, 3, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.cx, 320); /* the centre */
    CHECK_EQ(out.x.dx, 240);
    CHECK_EQ(out.x.bx, 0);
    regs(&in, 1, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK(bgi_input_cursor(inp, NULL, NULL, NULL));
    regs(&in, 2, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK(!bgi_input_cursor(inp, NULL, NULL, NULL));

    regs(&in, 4, 0, 100, 50);
    int86(0x33, &in, &out);
    regs(&in, 3, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.cx, 100);
    CHECK_EQ(out.x.dx, 50);
    CHECK_EQ(mousex(), 100); /* WinBGIm's view is the same pointer */

    bgi_mouse_button(m, 0, true, 1000);
    bgi_mouse_button(m, 1, true, 1000);
    regs(&in, 3, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.bx, 3);
    bgi_mouse_button(m, 0, false, 1100);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.bx, 2);
    bgi_mouse_button(m, 1, false, 1100);

    /* limits: the pointer moves inside, motion stops at them; swapped bounds accepted */
    regs(&in, 7, 0, 300, 200);
    int86(0x33, &in, &out);
    regs(&in, 8, 0, 60, 400);
    int86(0x33, &in, &out);
    regs(&in, 3, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.cx, 200);
    CHECK_EQ(out.x.dx, 60);
    bgi_mouse_motion_rel(m, 1000, 1000);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.cx, 300);
    CHECK_EQ(out.x.dx, 400);
    regs(&in, 4, 0, 0, 0);
    int86(0x33, &in, &out);
    regs(&in, 3, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.cx, 200);
    CHECK_EQ(out.x.dx, 60);
    /* a reset gives the whole screen back */
    regs(&in, 0, 0, 0, 0);
    int86(0x33, &in, &out);
    bgi_mouse_motion_rel(m, -1000, -1000);
    regs(&in, 3, 0, 0, 0);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.cx, 0);
    CHECK_EQ(out.x.dx, 0);

    /* a function not served: carry, registers otherwise as given */
    regs(&in, 0x24, 7, 8, 9);
    int86(0x33, &in, &out);
    CHECK_EQ(out.x.cflag, 1);
    CHECK_EQ(out.x.flags & 1, 1);
    CHECK_EQ(out.x.bx, 7);
    CHECK_EQ(out.x.dx, 9);
    m->present = false;
}

static void video(void)
{
    union REGS in, out;
    struct SREGS seg;
    regs(&in, 0x0F00, 0, 0, 0);
    int86(0x10, &in, &out);
    CHECK_EQ(out.h.al, 0x12);
    CHECK_EQ(out.h.ah, 80);
    regs(&in, 0x0003, 0, 0, 0);
    int86(0x10, &in, &out);
    CHECK_EQ(out.x.cflag, 0);
    CHECK(!bgi_the_context.graphics);
    regs(&in, 0x0F00, 0, 0, 0);
    int86(0x10, &in, &out);
    CHECK_EQ(out.h.al, 0x03);
    regs(&in, 0x0010, 0, 0, 0); /* 640x350 */
    int86(0x10, &in, &out);
    CHECK_EQ(out.x.cflag, 0);
    CHECK(bgi_the_context.graphics);
    CHECK_EQ(getmaxy(), 349);
    regs(&in, 0x0012, 0, 0, 0);
    int86x(0x10, &in, &out, &seg);
    CHECK_EQ(getmaxy(), 479);
    CHECK_EQ(getgraphmode(), VGAHI);
    /* 320x200x256 and a cursor call: not served */
    regs(&in, 0x0013, 0, 0, 0);
    int86(0x10, &in, &out);
    CHECK_EQ(out.x.cflag, 1);
    CHECK_EQ(getmaxy(), 479);
    regs(&in, 0x0200, 0, 0, 0x0505);
    int86(0x10, &in, &out);
    CHECK_EQ(out.x.cflag, 1);
    /* DOS itself */
    regs(&in, 0x4C00, 0, 0, 0);
    CHECK_EQ(int86(0x21, &in, &out), 0x4C00);
    CHECK_EQ(out.x.cflag, 1);
    CHECK(bgi_the_context.graphics); /* and the program goes on */
    CHECK_EQ(int86(0x21, NULL, &out), 0);
    /* h.al is the low byte of x.ax */
    in.x.ax = 0x1234;
    CHECK_EQ(in.h.al, 0x34);
    CHECK_EQ(in.h.ah, 0x12);
}

static void keys(void)
{
    CHECK_EQ(bgi_input_script("a{up}\rZ\x1b"), 0);
    CHECK_EQ(bioskey(1), 0x1E61);
    CHECK_EQ(bioskey(1), 0x1E61); /* looking does not take it */
    CHECK_EQ(bioskey(0), 0x1E61);
    CHECK_EQ(bioskey(1), 0x4800);
    CHECK_EQ(getch(), 0); /* getch reads what bioskey(1) looked at */
    CHECK_EQ(getch(), 72);
    CHECK_EQ(bioskey(0), 0x1C0D);
    CHECK_EQ(bioskey(0), 0x2C5A); /* Z: the z key's scan code */
    CHECK_EQ(bioskey(2), 0);
    CHECK_EQ(bioskey(0), 0x011B);
    CHECK_EQ(bioskey(9), 0);
}

static void clock_and_sound(void)
{
    struct time t;
    struct date d;
    gettime(&t);
    unsigned h0 = t.ti_hour, m0 = t.ti_min, s0 = t.ti_sec, c0 = t.ti_hund;
    delay(61500);
    gettime(&t);
    /* 61.5 s later on the virtual clock */
    unsigned before = ((h0 * 60 + m0) * 60 + s0) * 100 + c0;
    unsigned after = ((t.ti_hour * 60u + t.ti_min) * 60 + t.ti_sec) * 100 + t.ti_hund;
    CHECK_EQ(after - before, 6150);
    CHECK_EQ(t.ti_hour, 10);
    getdate(&d);
    CHECK_EQ(d.da_year, 1990);
    CHECK_EQ(d.da_mon, 1);
    CHECK_EQ(d.da_day, 1);
    sleep(2);
    gettime(&t);
    CHECK_EQ(((t.ti_hour * 60u + t.ti_min) * 60 + t.ti_sec) * 100 + t.ti_hund - before, 6350);
    gettime(NULL);
    getdate(NULL);
    sound(440); /* silent here (no console), but recorded */
    CHECK_EQ(bgi_sound_frequency(), 440);
    nosound();
    CHECK_EQ(bgi_sound_frequency(), 0);
}

static void winbgim(void)
{
    CHECK_EQ(converttorgb(LIGHTRED), COLOR(0xFF, 0x55, 0x55));
    CHECK_EQ(converttorgb(COLOR(1, 2, 3)), COLOR(1, 2, 3));
    setpalette(LIGHTRED, EGA_BLUE);
    CHECK_EQ(converttorgb(LIGHTRED), COLOR(0, 0, 0xAA));
    CHECK_EQ(RED_VALUE(RGB(10, 20, 30)), 10);
    CHECK_EQ(GREEN_VALUE(RGB(10, 20, 30)), 20);
    CHECK_EQ(BLUE_VALUE(RGB(10, 20, 30)), 30);
    CHECK_EQ(getcurrentwindow(), 0);
    graphresult();
    setcurrentwindow(0);
    CHECK_EQ(graphresult(), grOk);
    setcurrentwindow(2);
    CHECK_EQ(graphresult(), grError);
    closewindow(5);
    CHECK_EQ(graphresult(), grError);
    CHECK_EQ(getcurrentwindow(), 0);
    CHECK_EQ(getmaxwidth(), 640); /* open: the display's size */
    CHECK_EQ(KEY_UP, 72);
    CHECK_EQ(KEY_F1, 59);
    CHECK_EQ(KEY_DELETE, 83);
}

/* ---- the text layer: window, wrapping, delline, insline ---- */

static bgi_canvas *tl_page(void *ctx) { return bgi_active(ctx); }
static void tl_drawn(void *ctx) { (void)ctx; }
static int tl_getkey(void *ctx) { return bgi_getch(ctx); }

/* True when the 8x8 cell (col,row), 1-based, has a pixel of colour c. */
static bool cell_has(int col, int row, int c)
{
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            if ((int)getpixel((col - 1) * 8 + x, (row - 1) * 8 + y) == c)
                return true;
    return false;
}

static void textlayer(void)
{
    struct bgi *g = &bgi_the_context;
    bgi_textlayer_host host = { tl_page, tl_drawn, tl_getkey, g };
    cleardevice();
    bgi_textlayer_init(&g->textlayer, &host, g->w, g->h);
    g->textlayer_on = true; /* as on a real display (stdio left alone here) */

    window(11, 6, 20, 9); /* 10 columns, 4 rows */
    textattr(YELLOW | (BLUE << 4));
    clrscr();
    CHECK(cell_has(11, 6, BLUE) && cell_has(20, 9, BLUE));
    CHECK(!cell_has(10, 6, BLUE) && !cell_has(21, 6, BLUE) && !cell_has(11, 10, BLUE));
    CHECK_EQ(wherex(), 1);
    CHECK_EQ(wherey(), 1);
    cputs("0123456789AB"); /* wraps at the window's edge */
    CHECK_EQ(wherex(), 3);
    CHECK_EQ(wherey(), 2);
    CHECK(cell_has(20, 6, YELLOW));  /* '9' in the last column */
    CHECK(cell_has(12, 7, YELLOW));  /* 'B' on the next row */
    CHECK(!cell_has(21, 6, YELLOW)); /* nothing past the window */
    gotoxy(11, 1); /* outside the window: ignored */
    CHECK_EQ(wherex(), 3);
    gotoxy(1, 1);
    delline(); /* row 1 goes, "AB" comes up */
    CHECK(cell_has(11, 6, YELLOW) && cell_has(12, 6, YELLOW) && !cell_has(13, 6, YELLOW));
    CHECK(!cell_has(11, 7, YELLOW));
    insline(); /* and back down, row 1 empty */
    CHECK(!cell_has(11, 6, YELLOW) && cell_has(11, 7, YELLOW));
    gotoxy(1, 4);
    cputs("xxxxxxxxxx");
    cputs("y"); /* the last row is full: the window scrolls */
    CHECK_EQ(wherey(), 4);
    CHECK(cell_has(11, 6, YELLOW) && !cell_has(13, 6, YELLOW)); /* "AB" scrolled up into row 1 */
    CHECK(cell_has(11, 9, YELLOW));            /* 'y' on the new last row */
    CHECK(!cell_has(12, 9, YELLOW));
    gotoxy(1, 2);
    clreol();
    CHECK(!cell_has(11, 7, YELLOW) && !cell_has(20, 7, YELLOW));
    CHECK(!cell_has(21, 7, BLUE)); /* clreol stops at the window */
    window(0, 1, 10, 10);          /* invalid: ignored */
    CHECK_EQ(wherey(), 2);
    struct text_info ti;
    gettextinfo(&ti);
    CHECK_EQ(ti.winleft, 11);
    CHECK_EQ(ti.winbottom, 9);
    CHECK_EQ(ti.attribute, YELLOW | (BLUE << 4));
    CHECK_EQ(ti.screenwidth, 80);
    CHECK_EQ(ti.screenheight, 60);
    g->textlayer_on = false;
}

int main(void)
{
    strings();
    CHECK_EQ(getmaxwidth(), 640); /* BGI_SIZE unset, memory backend, not open */
    setenv("BGI_SIZE", "800x600", 1);
    CHECK_EQ(getmaxwidth(), 800);
    CHECK_EQ(getmaxheight(), 600);
    unsetenv("BGI_SIZE");
    CHECK_EQ(getcurrentwindow(), -1);
    CHECK_EQ(converttorgb(BROWN), COLOR(0xAA, 0x55, 0)); /* before initgraph: the default palette */
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    CHECK_EQ(graphresult(), grOk);
    mouse();
    video();
    keys();
    clock_and_sound();
    winbgim();
    textlayer();
    closegraph();
    CHECK_DONE();
}
