/*
 * test-screen.c - the text screen model both renderers share (screen.h):
 * cells and cursor after writes, wraps and scrolls inside a window,
 * delline/insline/clreol/clrscr inside the window only, positions outside
 * it ignored, \n as LF or CR LF, tabs as blanks or a glyph, attributes;
 * and what a renderer is told, in order (a recording renderer).
 */
#include <stdarg.h>
#include <string.h>

#include "check.h"
#include "textlayer/screen.h"

/* What the renderer was told, as text: "p(col,row,ch,attr)" etc. */
static char told[4096];

static void say(const char *fmt, ...)
{
    size_t n = strlen(told);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(told + n, sizeof told - n, fmt, ap);
    va_end(ap);
}
static void on_put(void *c, int col, int row, unsigned char ch, int attr)
{
    CHECK(c == told);
    say("p%d,%d,%c,%x ", col, row, ch, attr);
}
static void on_clear(void *c, int l, int t, int r, int b, int attr, bool eol)
{
    (void)c;
    say("c%d,%d,%d,%d,%x,%d ", l, t, r, b, attr, eol);
}
static void on_shift(void *c, int from, int to, int dir, int attr)
{
    (void)c;
    say("s%d,%d,%d,%x ", from, to, dir, attr);
}
static void on_control(void *c, unsigned char ch)
{
    (void)c;
    say("k%d ", ch);
}
static void on_moved(void *c)
{
    (void)c;
    say("m ");
}
static const bgi_tscreen_ops rec = {on_put, on_clear, on_shift, on_control, on_moved};

/* Row `row` of the screen from column c0, n characters, as text. */
static const char *text(const bgi_tscreen *s, int c0, int row, int n)
{
    static char b[128];
    for (int i = 0; i < n; i++)
        b[i] = (char)(bgi_tscreen_cell(s, c0 + i, row) & 0xff);
    b[n] = 0;
    return b;
}

#define TOLD(want)                                                                                 \
    do {                                                                                           \
        if (strcmp(told, want) != 0) {                                                             \
            fprintf(stderr, "%s:%d: told \"%s\", want \"%s\"\n", __FILE__, __LINE__, told, want);  \
            exit(1);                                                                               \
        }                                                                                          \
        told[0] = 0;                                                                               \
    } while (0)

int main(void)
{
    bgi_tscreen s = {0};
    bgi_tscreen_init(&s, 20, 6, &rec, told);
    CHECK(s.cols == 20 && s.rows == 6 && s.attr == 7);
    CHECK(s.wl == 0 && s.wt == 0 && s.wr == 19 && s.wb == 5 && s.x == 0 && s.y == 0);
    CHECK_EQ(bgi_tscreen_cell(&s, 19, 5), ' ' | 7 << 8);
    CHECK_EQ(bgi_tscreen_cell(&s, 20, 0), -1);
    CHECK_EQ(bgi_tscreen_cell(&s, 0, 6), -1);
    CHECK_EQ(bgi_tscreen_cell(&s, -1, 0), -1);
    TOLD("");

    /* glyphs, LF only (conio), \r, \b not past the edge, \a left alone */
    bgi_tscreen_write(&s, "ab\ncd", 5, 0);
    TOLD("p0,0,a,7 p1,0,b,7 k10 m p2,1,c,7 p3,1,d,7 ");
    CHECK(s.x == 4 && s.y == 1);
    bgi_tscreen_write(&s, "\r\b\a", 3, 0);
    TOLD("k13 m k8 m k7 ");
    CHECK(s.x == 0 && s.y == 1);
    /* CR LF (stdio) */
    bgi_tscreen_write(&s, "xy\n", 3, BGI_TS_CRLF);
    CHECK(s.x == 0 && s.y == 2);
    CHECK(strcmp(text(&s, 0, 1, 4), "xycd") == 0);
    told[0] = 0;

    /* tabs: blanks to the next multiple of 8, or one glyph */
    bgi_tscreen_write(&s, "q\tr", 3, BGI_TS_TABS);
    CHECK(s.x == 9 && strcmp(text(&s, 0, 2, 10), "q       r ") == 0);
    bgi_tscreen_write(&s, "\t", 1, 0);
    CHECK(s.x == 10 && bgi_tscreen_cell(&s, 9, 2) == ('\t' | 7 << 8));
    told[0] = 0;

    /* attributes: textattr keeps 8 bits, textcolor the foreground and
     * BLINK, textbackground 3 bits of background */
    bgi_tscreen_textattr(&s, 0x1ff);
    CHECK_EQ(s.attr, 0xff);
    bgi_tscreen_textcolor(&s, 0x02);
    CHECK_EQ(s.attr, 0x72);
    bgi_tscreen_textbackground(&s, 0x0c);
    CHECK_EQ(s.attr, 0x42);
    bgi_tscreen_textcolor(&s, 0x8e);
    CHECK_EQ(s.attr, 0xce);

    /* a window: 1-based, inclusive; invalid ones ignored */
    CHECK(!bgi_tscreen_window(&s, 0, 1, 5, 5));
    CHECK(!bgi_tscreen_window(&s, 1, 1, 21, 5));
    CHECK(!bgi_tscreen_window(&s, 1, 1, 5, 7));
    CHECK(!bgi_tscreen_window(&s, 6, 1, 5, 5));
    CHECK(s.wr == 19 && s.x == 10);
    TOLD("");
    CHECK(bgi_tscreen_window(&s, 3, 2, 6, 4)); /* columns 2..5, rows 1..3 */
    TOLD("m ");
    CHECK(s.x == 2 && s.y == 1 && bgi_tscreen_wherex(&s) == 1 && bgi_tscreen_wherey(&s) == 1);
    /* positions outside the window are ignored, inside relative to it */
    CHECK(!bgi_tscreen_gotoxy(&s, 5, 1) && !bgi_tscreen_gotoxy(&s, 1, 4) && !bgi_tscreen_gotoxy(&s, 0, 1));
    TOLD("");
    CHECK(bgi_tscreen_gotoxy(&s, 4, 3) && s.x == 5 && s.y == 3);
    TOLD("m ");

    /* wrapping at the window's right edge and scrolling at its bottom:
     * only the window's columns move, the new line is blank of the attr */
    bgi_tscreen_textattr(&s, 0x1e);
    bgi_tscreen_clrscr(&s);
    TOLD("c2,1,5,3,1e,0 m ");
    bgi_tscreen_write(&s, "ABCDEFGHIJKLMN", 14, 0);
    /* ABCD / EFGH / IJKL, then MN scrolled: EFGH / IJKL / MN */
    CHECK(strcmp(text(&s, 2, 1, 4), "EFGH") == 0);
    CHECK(strcmp(text(&s, 2, 2, 4), "IJKL") == 0);
    CHECK(strcmp(text(&s, 2, 3, 4), "MN  ") == 0);
    CHECK_EQ(bgi_tscreen_cell(&s, 5, 3), ' ' | 0x1e << 8);
    CHECK(s.x == 4 && s.y == 3);
    /* outside the window nothing moved: "xycd" stays on row 1 */
    CHECK(strcmp(text(&s, 0, 1, 2), "xy") == 0 && bgi_tscreen_cell(&s, 6, 1) == (' ' | 7 << 8));
    /* the wrap after L: down at the bottom is a scroll, then the cursor moved */
    CHECK(strstr(told, "p5,3,L,1e s1,3,1,1e m p2,3,M,1e p3,3,N,1e ") != NULL);
    told[0] = 0;

    /* delline at row 1 of the window: IJKL, MN up, a blank line at its bottom */
    CHECK(bgi_tscreen_gotoxy(&s, 2, 1));
    bgi_tscreen_delline(&s);
    TOLD("m s1,3,1,1e ");
    CHECK(strcmp(text(&s, 2, 1, 4), "IJKL") == 0 && strcmp(text(&s, 2, 2, 4), "MN  ") == 0);
    CHECK(strcmp(text(&s, 2, 3, 4), "    ") == 0);
    CHECK(s.x == 3 && s.y == 1); /* the cursor stays */
    /* insline at row 2: MN down, the cursor's line blank */
    CHECK(bgi_tscreen_gotoxy(&s, 1, 2));
    bgi_tscreen_insline(&s);
    TOLD("m s2,3,-1,1e ");
    CHECK(strcmp(text(&s, 2, 1, 4), "IJKL") == 0 && strcmp(text(&s, 2, 2, 4), "    ") == 0);
    CHECK(strcmp(text(&s, 2, 3, 4), "MN  ") == 0);
    /* clreol: from the cursor to the window's right edge */
    CHECK(bgi_tscreen_gotoxy(&s, 2, 1));
    bgi_tscreen_textattr(&s, 0x20);
    bgi_tscreen_clreol(&s);
    TOLD("m c3,1,5,1,20,1 ");
    CHECK(strcmp(text(&s, 2, 1, 4), "I   ") == 0 && bgi_tscreen_cell(&s, 3, 1) == (' ' | 0x20 << 8));
    CHECK(bgi_tscreen_cell(&s, 2, 1) == ('I' | 0x1e << 8));
    CHECK(s.x == 3 && s.y == 1);
    /* clrscr: the window only, cursor to its top left */
    bgi_tscreen_clrscr(&s);
    CHECK(strcmp(text(&s, 2, 3, 4), "    ") == 0 && strcmp(text(&s, 0, 1, 2), "xy") == 0);
    CHECK(s.x == 2 && s.y == 1);
    told[0] = 0;

    /* a one-line window scrolls onto itself */
    CHECK(bgi_tscreen_window(&s, 1, 6, 20, 6));
    bgi_tscreen_write(&s, "top\n", 4, 0);
    TOLD("m p0,5,t,20 p1,5,o,20 p2,5,p,20 k10 s5,5,1,20 m ");
    CHECK(strcmp(text(&s, 0, 5, 3), "   ") == 0 && s.y == 5 && s.x == 3);

    /* init again: all blank, whole screen, attribute 7, cells reused */
    bgi_tscreen_init(&s, 20, 3, &rec, told);
    CHECK(s.rows == 3 && s.wb == 2 && s.attr == 7 && bgi_tscreen_cell(&s, 0, 1) == (' ' | 7 << 8));
    CHECK_EQ(bgi_tscreen_cell(&s, 0, 3), -1);
    TOLD("");
    /* no renderer: the model alone */
    bgi_tscreen_init(&s, 4, 2, NULL, NULL);
    bgi_tscreen_write(&s, "abcdefghij", 10, 0);
    CHECK(strcmp(text(&s, 0, 0, 4), "efgh") == 0 && strcmp(text(&s, 0, 1, 4), "ij  ") == 0);
    bgi_tscreen_free(&s);
    CHECK(s.cells == NULL && bgi_tscreen_cell(&s, 0, 0) == -1);
    return 0;
}
