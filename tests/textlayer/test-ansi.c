/*
 * test-ansi.c - the text screen's ANSI terminal renderer (ansi.h): the
 * exact bytes it sends to a terminal (stdout on a pty) for text, a full
 * and a window clear, clreol, a scroll of a full-width window (the
 * terminal's scrolling region) and of a narrow one (its cells drawn again
 * from the model), the cursor placed after each move; and in a pipe the
 * plain text with the controls as they are.
 */
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

#include "check.h"
#include "textlayer/ansi.h"

static int master = -1;

/* What the terminal got since the last call, as C-escaped text. */
static const char *got(void)
{
    static char raw[8192], out[16384];
    fflush(stdout);
    size_t n = 0;
    struct pollfd p = {.fd = master, .events = POLLIN};
    while (n < sizeof raw && poll(&p, 1, 0) > 0) {
        ssize_t k = read(master, raw + n, sizeof raw - n);
        if (k <= 0)
            break;
        n += (size_t)k;
    }
    size_t o = 0;
    for (size_t i = 0; i < n && o + 5 < sizeof out; i++) {
        if (raw[i] == '\033')
            o += (size_t)snprintf(out + o, sizeof out - o, "\\e");
        else
            out[o++] = raw[i];
    }
    out[o] = 0;
    return out;
}

#define GOT(want)                                                                                  \
    do {                                                                                           \
        const char *g_ = got();                                                                    \
        if (strcmp(g_, want) != 0) {                                                               \
            fprintf(stderr, "%s:%d: got \"%s\"\n  want \"%s\"\n", __FILE__, __LINE__, g_, want);   \
            exit(1);                                                                               \
        }                                                                                          \
    } while (0)

int main(void)
{
    /* a pipe first: plain text, \n \r \b as they are, the model follows */
    int pfd[2];
    CHECK(pipe(pfd) == 0);
    int saved = dup(1);
    CHECK(dup2(pfd[1], 1) == 1);
    bgi_ts_textattr(0x1e);
    bgi_ts_write("ab\ncd\r\be");
    bgi_ts_clreol();
    bgi_ts_gotoxy(5, 5);
    fflush(stdout);
    CHECK(dup2(saved, 1) == 1);
    close(pfd[1]);
    char buf[64] = "";
    CHECK(read(pfd[0], buf, sizeof buf - 1) == 8);
    CHECK(strcmp(buf, "ab\ncd\r\be") == 0);
    CHECK(bgi_ts_wherex() == 5 && bgi_ts_wherey() == 5 && bgi_ts_attr() == 0x1e);
    const bgi_tscreen *s = bgi_ts_screen();
    CHECK(s->cols == 80 && s->rows == 25);
    CHECK(bgi_tscreen_cell(s, 0, 1) == ('e' | 0x1e << 8) && bgi_tscreen_cell(s, 1, 1) == (' ' | 0x1e << 8));
    close(pfd[0]);

    /* a pty: the sequences */
    master = posix_openpt(O_RDWR | O_NOCTTY);
    CHECK(master >= 0 && grantpt(master) == 0 && unlockpt(master) == 0);
    int slave = open(ptsname(master), O_RDWR | O_NOCTTY);
    CHECK(slave >= 0);
    struct termios tio;
    CHECK(tcgetattr(slave, &tio) == 0);
    cfmakeraw(&tio); /* bytes as they are (no \n -> \r\n) */
    CHECK(tcsetattr(slave, TCSANOW, &tio) == 0);
    CHECK(dup2(slave, 1) == 1);

    bgi_ts_reset(25); /* colours told afresh, a whole-screen clear */
    GOT("\\e[0;37;40m\\e[2J\\e[1;1H");
    bgi_ts_textattr(0x9c); /* BLINK, light red on blue */
    bgi_ts_write("Hi\n!");
    GOT("\\e[0;5;91;44mHi\\e[2;3H!");
    bgi_ts_clreol(); /* blanks from the cursor, and back */
    GOT("                                                                             \\e[2;4H");
    bgi_ts_gotoxy(81, 1); /* outside: nothing */
    GOT("");

    /* a window as wide as the screen: the terminal scrolls it */
    CHECK(bgi_ts_window(1, 3, 80, 4));
    GOT("\\e[3;1H");
    bgi_ts_textattr(0x07);
    bgi_ts_write("a\nb\nc");
    GOT("\\e[0;37;40ma\\e[4;2Hb\\e[3;4r\\e[3;1H\\e[M\\e[r\\e[4;3H\\e[4;3Hc");
    bgi_ts_clrscr(); /* not the whole screen: row by row */
    GOT("\\e[3;1H                                                                                "
        "\\e[4;1H                                                                                "
        "\\e[3;1H");

    /* a narrow window: redrawn from the cells, each attribute once */
    CHECK(bgi_ts_window(2, 6, 4, 7));
    bgi_ts_textattr(0x70);
    bgi_ts_write("xyzuvw");
    GOT("\\e[6;2H\\e[0;30;47mxyz\\e[7;2Huvw"
        "\\e[6;2H\\e[0;30;47muvw\\e[7;2H   \\e[7;2H\\e[7;2H");
    bgi_ts_gotoxy(2, 1);
    bgi_ts_insline();
    GOT("\\e[6;3H\\e[6;2H\\e[0;30;47m   \\e[7;2Huvw\\e[6;3H");
    CHECK(bgi_ts_wherex() == 2 && bgi_ts_wherey() == 1);
    /* \a rings, \b and \r only move */
    bgi_ts_write("\a\b\r");
    GOT("\a\\e[6;2H\\e[6;2H");
    close(slave);
    close(master);
    return 0;
}
