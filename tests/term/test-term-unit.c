/*
 * test-term-unit.c - the terminal backend's pure parts: the replies parser
 * (whole, split byte by byte, mixed with keys, hostile), BGI_TERM_MODE's
 * values, the layout (integer scale, centring, the free bottom row, the
 * symbols fallback, the too-small limit and the size it asks for), mouse
 * positions to canvas pixels, damaged pixels to cells and iTerm2's tiles,
 * and SGR mouse reports in the key parser.
 */
#include <errno.h>
#include <string.h>

#include "../display/check.h"
#include "display/term.h"
#include "input/termesc.h"

static bgi_term_reply parse(const char *s, bool bytewise)
{
    bgi_term_parser p;
    bgi_term_parser_init(&p);
    size_t n = strlen(s);
    if (bytewise)
        for (size_t i = 0; i < n; i++)
            bgi_term_parser_feed(&p, (const unsigned char *)s + i, 1);
    else
        bgi_term_parser_feed(&p, (const unsigned char *)s, n);
    return p.r;
}

static void test_replies(void)
{
    const char *xterm = "\033[4;585;720t\033[6;13;6t\033[8;45;120t\033[?1016;2$y\033[?63;1;2;4;6;9;15;22c";
    for (int bw = 0; bw < 2; bw++) {
        bgi_term_reply r = parse(xterm, bw);
        CHECK(r.da1 && r.sixel && !r.kitty, "xterm da1 %d sixel %d kitty %d", r.da1, r.sixel, r.kitty);
        CHECK(r.win_w == 720 && r.win_h == 585, "window %dx%d", r.win_w, r.win_h);
        CHECK(r.cell_w == 6 && r.cell_h == 13, "cell %dx%d", r.cell_w, r.cell_h);
        CHECK(r.cols == 120 && r.rows == 45, "text %dx%d", r.cols, r.rows);
        CHECK(r.pixel_mouse == 1, "pixel mouse %d", r.pixel_mouse);
    }
    bgi_term_reply k = parse("\033_Gi=31;OK\033\\\033[?62;22c", false);
    CHECK(k.kitty && k.da1 && !k.sixel, "kitty %d da1 %d sixel %d", k.kitty, k.da1, k.sixel);
    bgi_term_reply ke = parse("\033_Gi=31;ENOTSUPPORTED:no\033\\\033[?62;22c", true);
    CHECK(!ke.kitty && ke.da1, "a kitty error is not kitty");
    /* a plain VT100's DA1 (ESC [ ? 1 ; 2 c): the 2 is not sixel's 4 */
    bgi_term_reply vt = parse("\033[?1;2c", false);
    CHECK(vt.da1 && !vt.sixel && vt.pixel_mouse == -1, "vt100");
    /* the first parameter of DA1 is the class: 4 there is not sixel */
    bgi_term_reply cls = parse("\033[?4c", false);
    CHECK(cls.da1 && !cls.sixel, "class 4");
    /* keys typed meanwhile, and a DECRQM that says "unknown" */
    bgi_term_reply mix = parse("ab\033OP\r\033[?1016;0$yq\033[?62;4c", true);
    CHECK(mix.da1 && mix.sixel && mix.pixel_mouse == 0, "mixed: da1 %d pm %d", mix.da1,
          mix.pixel_mouse);
    /* nothing, and hostile input: no answer, no crash */
    bgi_term_reply none = parse("", false);
    CHECK(!none.da1 && none.pixel_mouse == -1, "nothing");
    char junk[600];
    memset(junk, ';', sizeof junk - 1);
    junk[0] = 27;
    junk[1] = '[';
    junk[sizeof junk - 1] = 0;
    bgi_term_reply j = parse(junk, false);
    CHECK(!j.da1, "long junk");
    bgi_term_reply neg = parse("\033[4;0;0t\033[6;99999999999;5t\033[8;-3;7t", false);
    CHECK(neg.win_w == 0 && neg.cell_h == 0 && neg.rows == 0, "bad sizes taken: %d %d %d",
          neg.win_w, neg.cell_h, neg.rows);
}

static void test_modes(void)
{
    bgi_term_mode m = BGI_TERM_SYMBOLS;
    CHECK(bgi_term_mode_parse("sixel", &m) == 0 && m == BGI_TERM_SIXEL, "sixel");
    CHECK(bgi_term_mode_parse("kitty", &m) == 0 && m == BGI_TERM_KITTY, "kitty");
    CHECK(bgi_term_mode_parse("iterm", &m) == 0 && m == BGI_TERM_ITERM, "iterm");
    CHECK(bgi_term_mode_parse("symbols", &m) == 0 && m == BGI_TERM_SYMBOLS, "symbols");
    CHECK(bgi_term_mode_parse("Sixel", &m) == -EINVAL, "case");
    CHECK(bgi_term_mode_parse("", &m) == -EINVAL && bgi_term_mode_parse(NULL, &m) == -EINVAL,
          "empty");
    CHECK(strcmp(bgi_term_mode_name(BGI_TERM_KITTY), "kitty") == 0, "name");
}

static void test_layout(void)
{
    bgi_term_layout L;
    bool fell;
    int nc, nr;
    /* xterm 120x45 of 6x13: 720x567 usable (bottom row and 5 pixels above it kept free): scale 1, centred */
    CHECK(bgi_term_fit(BGI_TERM_SIXEL, 640, 480, 120, 45, 6, 13, &L, &fell, &nc, &nr) == 0, "fit");
    CHECK(L.mode == BGI_TERM_SIXEL && !fell && L.scale == 1, "mode %d scale %d", L.mode, L.scale);
    int x = L.c0 * 6 + L.px, y = L.r0 * 13 + L.py;
    CHECK(x == 40 && y == 43, "picture at %d,%d", x, y); /* (585 - 13 - 5 - 480) / 2 */
    CHECK(L.px < 6 && L.py < 13 && (L.px + 640 + 5) / 6 == L.nc && (L.py + 480 + 12) / 13 == L.nr,
          "box %dx%d off %d,%d", L.nc, L.nr, L.px, L.py);
    CHECK((L.r0 + L.nr) <= 44, "bottom row free: rows %d..%d", L.r0, L.r0 + L.nr - 1);
    /* twice the size: scale 2 */
    CHECK(bgi_term_fit(BGI_TERM_KITTY, 640, 480, 240, 90, 6, 13, &L, &fell, &nc, &nr) == 0 &&
          L.scale == 2, "scale %d", L.scale);
    /* a pixel window smaller than the picture: symbols instead */
    CHECK(bgi_term_fit(BGI_TERM_SIXEL, 640, 480, 100, 40, 6, 13, &L, &fell, &nc, &nr) == 0 &&
          fell && L.mode == BGI_TERM_SYMBOLS, "fallback %d", fell);
    /* symbols: 160x60 is exactly 4x8 pixels per cell */
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 160, 60, 0, 0, &L, &fell, &nc, &nr) == 0, "sym");
    CHECK(L.nc == 160 && L.nr == 60 && L.c0 == 0 && L.r0 == 0 && L.sub_w == 1280 && L.sub_h == 480,
          "sym box %dx%d at %d,%d", L.nc, L.nr, L.c0, L.r0);
    /* wider window: height-limited, centred */
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 200, 60, 0, 0, &L, &fell, &nc, &nr) == 0 &&
          L.nc == 160 && L.c0 == 20, "centred %d at %d", L.nc, L.c0);
    /* 80x30 shows every pixel of 640x480 */
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 80, 30, 0, 0, &L, &fell, &nc, &nr) == 0 &&
          !L.reduced, "80x30");
    /* 80x24, the standard terminal: reduced to 64x24 (a cell per 10x20 pixels), centred */
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 80, 24, 0, 0, &L, &fell, &nc, &nr) == 0 &&
          L.reduced && L.nc == 64 && L.nr == 24 && L.c0 == 8 && L.full_cols == 80 &&
          L.full_rows == 30, "80x24: %dx%d at %d, reduced %d (full %dx%d)", L.nc, L.nr, L.c0,
          L.reduced, L.full_cols, L.full_rows);
    /* 40x15 is the least (a cell per 16x32 pixels); one less either way is refused */
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 40, 15, 0, 0, &L, &fell, &nc, &nr) == 0 &&
          L.reduced && L.nc == 40 && L.nr == 15, "40x15: %dx%d", L.nc, L.nr);
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 39, 30, 0, 0, &L, &fell, &nc, &nr) == -ENOSPC &&
          nc == 40 && nr == 15, "39x30 needs %dx%d", nc, nr);
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 80, 14, 0, 0, &L, &fell, &nc, &nr) == -ENOSPC &&
          nc == 40 && nr == 15, "80x14 needs %dx%d", nc, nr);
    CHECK(bgi_term_fit(BGI_TERM_SIXEL, 640, 480, 40, 12, 6, 13, &L, &fell, &nc, &nr) == -ENOSPC &&
          nc == 44 && nr == 15, "40x12 (cells 6x13) needs %dx%d", nc, nr);
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 0, 0, 0, 0, &L, &fell, &nc, &nr) == -EINVAL,
          "no window");
    CHECK(bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 1, 100000, 0, 0, &L, &fell, &nc, &nr) == -ENOSPC,
          "a column");
}

static void test_pointer(void)
{
    bgi_term_layout L;
    bool fell;
    int nc, nr, lx, ly;
    bgi_term_fit(BGI_TERM_SYMBOLS, 640, 480, 160, 60, 0, 0, &L, &fell, &nc, &nr);
    /* cell (1,1) is pixels 0..3 x 0..7: its centre */
    CHECK(bgi_term_to_logical(&L, 640, 480, 1, 1, false, &lx, &ly) && lx == 2 && ly == 4,
          "cell 1,1 -> %d,%d", lx, ly);
    CHECK(bgi_term_to_logical(&L, 640, 480, 160, 60, false, &lx, &ly) && lx == 638 && ly == 476,
          "last cell -> %d,%d", lx, ly);
    bgi_term_fit(BGI_TERM_SIXEL, 640, 480, 120, 45, 6, 13, &L, &fell, &nc, &nr);
    /* pixels count from 1 (xterm's 1016): the picture's first is pixel 41,44 */
    CHECK(bgi_term_to_logical(&L, 640, 480, 41, 44, true, &lx, &ly) && lx == 0 && ly == 0,
          "pixel 41,44 -> %d,%d", lx, ly);
    CHECK(!bgi_term_to_logical(&L, 640, 480, 40, 43, true, &lx, &ly) && lx == 0 && ly == 0,
          "pixel 40,43 is outside -> %d,%d", lx, ly);
    CHECK(bgi_term_to_logical(&L, 640, 480, 680, 523, true, &lx, &ly) && lx == 639 && ly == 479,
          "pixel 680,523 -> %d,%d", lx, ly);
    CHECK(!bgi_term_to_logical(&L, 640, 480, 681, 524, true, &lx, &ly) && lx == 639 && ly == 479,
          "pixel 681,524 is outside -> %d,%d", lx, ly);
    CHECK(!bgi_term_to_logical(&L, 640, 480, 1, 1, false, &lx, &ly) && lx == 0 && ly == 0,
          "outside, clamped: %d,%d", lx, ly);
    CHECK(!bgi_term_to_logical(&L, 640, 480, 120, 45, false, &lx, &ly) && lx == 639 && ly == 479,
          "outside bottom right, clamped: %d,%d", lx, ly);
    /* cell (8,5): pixels 42..47 x 52..64, centre 45,58 -> logical 5,15 */
    CHECK(bgi_term_to_logical(&L, 640, 480, 8, 5, false, &lx, &ly) && lx == 5 && ly == 15,
          "cell 8,5 -> %d,%d", lx, ly);
}

static void test_capacity(void)
{
    int w, h;
    bgi_term_layout L;
    bool fell;
    int nc, nr;
    bgi_term_capacity(BGI_TERM_SIXEL, 120, 45, 6, 13, &w, &h);
    CHECK(w == 720 && h == 567, "sixel capacity %dx%d", w, h);
    CHECK(bgi_term_fit(BGI_TERM_SIXEL, w, h, 120, 45, 6, 13, &L, &fell, &nc, &nr) == 0 && !fell &&
          L.scale == 1, "sixel capacity fits");
    /* symbols: what is reported always fits, and uses (nearly) the whole window */
    static const int win[][4] = { { 160, 60, 0, 0 }, { 160, 60, 6, 13 }, { 200, 50, 10, 20 },
                                  { 100, 40, 9, 9 }, { 80, 30, 8, 16 } };
    for (unsigned i = 0; i < sizeof win / sizeof win[0]; i++) {
        bgi_term_capacity(BGI_TERM_SYMBOLS, win[i][0], win[i][1], win[i][2], win[i][3], &w, &h);
        int rc = bgi_term_fit(BGI_TERM_SYMBOLS, w, h, win[i][0], win[i][1], win[i][2], win[i][3], &L,
                              &fell, &nc, &nr);
        CHECK(rc == 0 && (L.nc >= win[i][0] - 2 || L.nr >= win[i][1] - 1),
              "symbols capacity of %dx%d (cells %dx%d): %dx%d, rc %d, box %dx%d", win[i][0],
              win[i][1], win[i][2], win[i][3], w, h, rc, L.nc, L.nr);
    }
    bgi_term_capacity(BGI_TERM_SYMBOLS, 160, 60, 0, 0, &w, &h);
    CHECK(w == 1280 && h == 960, "160x60 of 1:2 cells: %dx%d", w, h);
}

/* Damaged pixels to cells (pixel modes), and iTerm2's tiles: every device
 * pixel of the damage inside the cells, no cell more; the tiles on their
 * grid, inside the box, at most GRID^2 of them, above the free bottom row. */
static void test_damage_cells(void)
{
    static const int win[][4] = { { 120, 45, 6, 13 }, { 240, 90, 6, 13 }, { 213, 80, 9, 18 },
                                  { 300, 100, 7, 15 }, { 97, 60, 7, 9 } };
    static const int pic[][2] = { { 640, 480 }, { 320, 200 }, { 64, 48 } };
    unsigned seed = 7;
    for (unsigned wi = 0; wi < sizeof win / sizeof win[0]; wi++) {
        for (unsigned pi = 0; pi < sizeof pic / sizeof pic[0]; pi++) {
            bgi_term_layout L;
            bool fell;
            int nc, nr, lw = pic[pi][0], lh = pic[pi][1];
            if (bgi_term_fit(BGI_TERM_ITERM, lw, lh, win[wi][0], win[wi][1], win[wi][2],
                             win[wi][3], &L, &fell, &nc, &nr) != 0 || fell)
                continue;
            int s = L.scale, cw = L.cell_w, ch = L.cell_h;
            int tw = (L.nc + BGI_TERM_ITERM_GRID - 1) / BGI_TERM_ITERM_GRID;
            int th = (L.nr + BGI_TERM_ITERM_GRID - 1) / BGI_TERM_ITERM_GRID;
            CHECK(((L.nc + tw - 1) / tw) * ((L.nr + th - 1) / th) <=
                      BGI_TERM_ITERM_GRID * BGI_TERM_ITERM_GRID,
                  "%dx%d in %dx%d: %dx%d tiles", lw, lh, win[wi][0], win[wi][1],
                  (L.nc + tw - 1) / tw, (L.nr + th - 1) / th);
            CHECK(L.r0 + L.nr <= L.rows - 1, "the box leaves the bottom row free");
            int ca, cb, ra, rb;
            bgi_term_damage_cells(&L, 0, 0, lw - 1, lh - 1, &ca, &cb, &ra, &rb);
            bgi_term_iterm_tiles(&L, &ca, &cb, &ra, &rb);
            CHECK(ca == 0 && ra == 0 && cb == L.nc - 1 && rb == L.nr - 1,
                  "the whole picture is the whole box: %d..%d x %d..%d", ca, cb, ra, rb);
            for (int k = 0; k < 300; k++) {
                seed = seed * 1103515245u + 12345u;
                int x0 = (int)(seed >> 8) % lw;
                seed = seed * 1103515245u + 12345u;
                int y0 = (int)(seed >> 8) % lh;
                seed = seed * 1103515245u + 12345u;
                int x1 = x0 + (int)(seed >> 8) % (k < 200 ? 40 : lw);
                seed = seed * 1103515245u + 12345u;
                int y1 = y0 + (int)(seed >> 8) % (k < 200 ? 40 : lh);
                x1 = x1 < lw ? x1 : lw - 1;
                y1 = y1 < lh ? y1 : lh - 1;
                bgi_term_damage_cells(&L, x0, y0, x1, y1, &ca, &cb, &ra, &rb);
                int dx0 = L.px + x0 * s, dx1 = L.px + (x1 + 1) * s; /* device [dx0, dx1) */
                int dy0 = L.py + y0 * s, dy1 = L.py + (y1 + 1) * s;
                bool ok = ca * cw <= dx0 && (ca + 1) * cw > dx0 && (cb + 1) * cw >= dx1 &&
                          cb * cw < dx1 && ra * ch <= dy0 && (ra + 1) * ch > dy0 &&
                          (rb + 1) * ch >= dy1 && rb * ch < dy1 && cb < L.nc && rb < L.nr;
                CHECK(ok, "%dx%d s%d: pixels %d..%d x %d..%d in cells %d..%d x %d..%d", lw, lh, s,
                      x0, x1, y0, y1, ca, cb, ra, rb);
                int ta = ca, tb = cb, tra = ra, trb = rb;
                bgi_term_iterm_tiles(&L, &ta, &tb, &tra, &trb);
                ok = ta <= ca && tb >= cb && tra <= ra && trb >= rb && ta % tw == 0 &&
                     tra % th == 0 && (tb == L.nc - 1 || (tb + 1) % tw == 0) &&
                     (trb == L.nr - 1 || (trb + 1) % th == 0) && tb < L.nc && trb < L.nr &&
                     ta > ca - tw && tra > ra - th && tb < cb + tw && trb < rb + th;
                CHECK(ok, "tiles %d..%d x %d..%d of cells %d..%d x %d..%d (tile %dx%d, box %dx%d)",
                      ta, tb, tra, trb, ca, cb, ra, rb, tw, th, L.nc, L.nr);
            }
        }
    }
}

static int got_b, got_x, got_y, got_press, got_n;
static void on_mouse(void *ctx, int b, int x, int y, bool press)
{
    (void)ctx;
    got_b = b;
    got_x = x;
    got_y = y;
    got_press = press;
    got_n++;
}

static void feed(bgi_termesc *e, bgi_keyq *q, const char *s)
{
    for (; *s; s++)
        bgi_termesc_feed(e, (unsigned char)*s, q);
}

static void test_sgr_mouse(void)
{
    bgi_termesc e;
    memset(&e, 0, sizeof e);
    bgi_keyq q;
    memset(&q, 0, sizeof q);
    /* without a callback: dropped, no stray keys */
    feed(&e, &q, "\033[<0;10;20M");
    CHECK(bgi_keyq_empty(&q), "dropped report gave keys");
    e.mouse = on_mouse;
    feed(&e, &q, "\033[<0;10;20M");
    CHECK(got_n == 1 && got_b == 0 && got_x == 10 && got_y == 20 && got_press, "press %d %d,%d",
          got_b, got_x, got_y);
    feed(&e, &q, "\033[<2;1234;567m");
    CHECK(got_n == 2 && got_b == 2 && got_x == 1234 && got_y == 567 && !got_press, "release");
    feed(&e, &q, "\033[<35;3;4M");
    CHECK(got_n == 3 && got_b == 35, "motion");
    feed(&e, &q, "\033[<1;2M"); /* two parameters: not a report */
    CHECK(got_n == 3 && bgi_keyq_empty(&q), "short report");
    feed(&e, &q, "\033[A"); /* keys still work */
    CHECK(bgi_keyq_get(&q) == 0 && bgi_keyq_get(&q) == 72, "up after mouse");
}

int main(void)
{
    test_replies();
    test_modes();
    test_layout();
    test_pointer();
    test_capacity();
    test_damage_cells();
    test_sgr_mouse();
    return check_result("test-term-unit");
}
