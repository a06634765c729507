/*
 * test-textlayer.c - DOS text on the graphics page: glyphs at the cursor,
 * control characters, wrapping, scrolling, conio positions, the line editor
 * and printf/scanf through the replaced stdio streams.
 */
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "textlayer/textlayer.h"
#include "text/font8x8.h"

static bgi_canvas page;
static int drawn;
static const int *keys;
static int nkeys;

static bgi_canvas *get_page(void *ctx) { return &page; }
static void on_drawn(void *ctx) { drawn++; }
static int getkey(void *ctx)
{
    if (nkeys == 0)
        return -1;
    nkeys--;
    return *keys++;
}

/* Cell (col,row) shows character ch in fg on bg. */
static int shows(int col, int row, unsigned char ch, int fg, int bg)
{
    for (int r = 0; r < 8; r++)
        for (int i = 0; i < 8; i++) {
            bgi_cell want = (bgi_font8x8[ch][r] & (0x80 >> i)) ? (bgi_cell)fg : (bgi_cell)bg;
            if (bgi_canvas_get(&page, col * 8 + i, row * 8 + r) != want)
                return 0;
        }
    return 1;
}

#define TYPE(...)                                                  \
    do {                                                           \
        static const int k_[] = {__VA_ARGS__};                     \
        keys = k_;                                                 \
        nkeys = (int)(sizeof k_ / sizeof k_[0]);                   \
    } while (0)

int main(void)
{
    CHECK(bgi_canvas_init(&page, 640, 480) == 0);
    bgi_textlayer_host host = {get_page, on_drawn, getkey, NULL};
    static bgi_textlayer t;
    bgi_textlayer_init(&t, &host, 640, 480);
    CHECK(t.s.cols == 80 && t.s.rows == 60);

    bgi_textlayer_write(&t, "Hi\n", 3);
    CHECK(shows(0, 0, 'H', 7, 0) && shows(1, 0, 'i', 7, 0));
    CHECK(drawn > 0);
    CHECK(bgi_textlayer_wherex(&t) == 1 && bgi_textlayer_wherey(&t) == 2);
    /* \r, \b (not erasing), \t */
    bgi_textlayer_write(&t, "abc\rX\b\bY\tZ", 11);
    CHECK(shows(0, 1, 'Y', 7, 0) && shows(8, 1, 'Z', 7, 0));
    CHECK(shows(1, 1, ' ', 7, 0) && shows(7, 1, ' ', 7, 0)); /* the tab wrote spaces */
    bgi_textlayer_write(&t, "\rabc\b\bB", 7);
    CHECK(shows(0, 1, 'a', 7, 0) && shows(1, 1, 'B', 7, 0) && shows(2, 1, 'c', 7, 0));
    bgi_textlayer_write(&t, "\r\n", 2);
    CHECK(bgi_textlayer_wherey(&t) == 3);
    /* colours */
    bgi_textlayer_textcolor(&t, 14);
    bgi_textlayer_textbackground(&t, 1);
    bgi_textlayer_gotoxy(&t, 80, 60);
    bgi_textlayer_putch(&t, 'Q');
    /* writing past the last cell wrapped and scrolled: Q moved up a row,
     * the new last row is in the background colour */
    CHECK(shows(79, 58, 'Q', 14, 1));
    CHECK(shows(0, 0, 'a', 7, 0)); /* row 1 moved to row 0 */
    CHECK(bgi_canvas_get(&page, 0, 479) == 1);
    CHECK(bgi_textlayer_wherex(&t) == 1 && bgi_textlayer_wherey(&t) == 60);
    bgi_textlayer_gotoxy(&t, 0, 5); /* outside: ignored */
    CHECK(bgi_textlayer_wherex(&t) == 1 && bgi_textlayer_wherey(&t) == 60);
    bgi_textlayer_gotoxy(&t, 10, 3);
    bgi_textlayer_cputs(&t, "ok");
    CHECK(shows(9, 2, 'o', 14, 1) && bgi_textlayer_wherex(&t) == 12);
    bgi_textlayer_clrscr(&t);
    CHECK(bgi_canvas_get(&page, 0, 0) == 1 && bgi_canvas_get(&page, 639, 479) == 1);
    CHECK(bgi_textlayer_wherex(&t) == 1 && bgi_textlayer_wherey(&t) == 1);
    bgi_textlayer_textcolor(&t, 15);
    bgi_textlayer_textbackground(&t, 0);
    bgi_textlayer_clrscr(&t);

    /* the line editor: echo, Backspace, an arrow ignored, Enter */
    TYPE('1', '2', 'x', 8, '3', 0, 72, 13);
    CHECK_EQ(bgi_textlayer_readline(&t), 4);
    CHECK(memcmp(t.line, "123\n", 4) == 0);
    CHECK(shows(0, 0, '1', 15, 0) && shows(2, 0, '3', 15, 0) && shows(3, 0, ' ', 15, 0));
    CHECK(bgi_textlayer_wherey(&t) == 2);
    /* Esc clears the line; end of input gives what was typed, then 0 */
    TYPE('a', 27, 'b');
    CHECK_EQ(bgi_textlayer_readline(&t), 1);
    CHECK(t.line[0] == 'b');
    CHECK_EQ(bgi_textlayer_readline(&t), 0);

    /* printf and scanf through the replaced streams */
    FILE *orig_out = stdout, *orig_in = stdin;
    bgi_textlayer_clrscr(&t);
    CHECK(bgi_textlayer_attach_stdio(&t) == 0);
    CHECK(stdout != orig_out && stdin != orig_in);
    printf("x=");
    TYPE('4', '2', ' ', '7', 13, 'k', 13);
    int a = 0, b = 0;
    int got = scanf("%d %d", &a, &b);
    int c = getchar(); /* the newline of the line */
    char w[8] = "";
    int got2 = scanf("%7s", w);
    bgi_textlayer_detach_stdio(&t);
    CHECK(stdout == orig_out && stdin == orig_in);
    CHECK_EQ(got, 2);
    CHECK(a == 42 && b == 7 && c == '\n');
    CHECK(got2 == 1 && strcmp(w, "k") == 0);
    CHECK(shows(0, 0, 'x', 15, 0) && shows(1, 0, '=', 15, 0) && shows(2, 0, '4', 15, 0));
    CHECK(shows(0, 1, 'k', 15, 0));
    /* conio's output: \n moves down only (Turbo C's cprintf does not make
     * it CR LF; printf's stream does); the cells keep character and
     * attribute, BLINK included, and move with delline */
    CHECK(bgi_textlayer_window(&t, 1, 1, 80, 60));
    bgi_textlayer_textattr(&t, 0x07);
    bgi_textlayer_clrscr(&t);
    bgi_textlayer_textattr(&t, 0x80 | 12 | 2 << 4);
    bgi_textlayer_cwrite(&t, "ab\ncd", 5);
    CHECK(bgi_textlayer_wherex(&t) == 5 && bgi_textlayer_wherey(&t) == 2);
    CHECK(shows(2, 1, 'c', 12, 2));
    CHECK(bgi_textlayer_cell(&t, 2, 1) == ('c' | 0xac << 8));
    CHECK(bgi_textlayer_cell(&t, 0, 1) == (' ' | 0x07 << 8));
    bgi_textlayer_write(&t, "\nx", 2); /* printf's \n: CR LF */
    CHECK(bgi_textlayer_cell(&t, 0, 2) == ('x' | 0xac << 8));
    bgi_textlayer_gotoxy(&t, 1, 1);
    bgi_textlayer_delline(&t);
    CHECK(bgi_textlayer_cell(&t, 2, 0) == ('c' | 0xac << 8) && shows(2, 0, 'c', 12, 2));
    CHECK(bgi_textlayer_cell(&t, 0, 1) == ('x' | 0xac << 8));
    CHECK(bgi_textlayer_cell(&t, 0, 59) == (' ' | 0xac << 8)); /* the new bottom line */
    CHECK(bgi_textlayer_cell(&t, 80, 0) == -1 && bgi_textlayer_cell(&t, 0, -1) == -1);
    bgi_textlayer_putch(&t, '\n'); /* putch too */
    CHECK(bgi_textlayer_wherex(&t) == 1 && bgi_textlayer_wherey(&t) == 2);
    bgi_textlayer_free(&t);
    bgi_canvas_free(&page);
    return 0;
}
