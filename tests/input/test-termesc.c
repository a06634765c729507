/* test-termesc.c - terminal key sequences to getch() values (pure parser). */
#include <string.h>

#include "check.h"
#include "input/termesc.h"

static bgi_keyq q;

/* Feeds s (flushing at the end when flush), checks the queue is want[0..n). */
static void expect(const char *s, int flush, const int *want, int n)
{
    bgi_termesc e;
    memset(&e, 0, sizeof e);
    memset(&q, 0, sizeof q);
    for (const char *c = s; *c; c++)
        bgi_termesc_feed(&e, (unsigned char)*c, &q);
    if (flush)
        bgi_termesc_flush(&e, &q);
    else
        CHECK(!bgi_termesc_pending(&e));
    for (int i = 0; i < n; i++) {
        int b = bgi_keyq_get(&q);
        if (b != want[i]) {
            fprintf(stderr, "sequence %d: byte %d is %d, expected %d\n", (int)(s[1] ? s[1] : s[0]), i, b, want[i]);
            exit(1);
        }
    }
    CHECK(bgi_keyq_empty(&q));
}
#define EXPECT(s, flush, ...)                                   \
    do {                                                        \
        static const int w_[] = {__VA_ARGS__};                  \
        expect(s, flush, w_, (int)(sizeof w_ / sizeof w_[0]));  \
    } while (0)

int main(void)
{
    EXPECT("ab\r", 0, 'a', 'b', 13);
    EXPECT("\x7f\x08", 0, 8, 8);
    EXPECT("\x1b[A\x1b[B\x1b[C\x1b[D", 0, 0, 72, 0, 80, 0, 77, 0, 75);
    EXPECT("\x1bOA\x1bOD", 0, 0, 72, 0, 75);                   /* application cursor keys */
    EXPECT("\x1b[H\x1b[F\x1bOH\x1bOF", 0, 0, 71, 0, 79, 0, 71, 0, 79);
    EXPECT("\x1bOP\x1bOQ\x1bOR\x1bOS", 0, 0, 59, 0, 60, 0, 61, 0, 62);
    EXPECT("\x1b[15~\x1b[17~\x1b[21~\x1b[24~", 0, 0, 63, 0, 64, 0, 68, 0, 134);
    EXPECT("\x1b[11~\x1b[14~", 0, 0, 59, 0, 62);               /* rxvt F1..F4 */
    EXPECT("\x1b[[A\x1b[[E", 0, 0, 59, 0, 63);                 /* Linux console F1, F5 */
    EXPECT("\x1b[1~\x1b[2~\x1b[3~\x1b[4~\x1b[5~\x1b[6~", 0, 0, 71, 0, 82, 0, 83, 0, 79, 0, 73, 0, 81);
    EXPECT("\x1b[1;5D\x1b[1;5C\x1b[1;2A", 0, 0, 115, 0, 116, 0, 72); /* Ctrl+arrows */
    EXPECT("x\x1b[?1;2cy", 0, 'x', 'y');                       /* a terminal report: dropped */
    EXPECT("\x1b[99~z", 0, 'z');                               /* unknown key: dropped */
    /* string replies that came late (after the terminal backend's query
     * timeout): the kitty graphics answer, DCS, OSC (BEL-ended), a long one */
    EXPECT("a\x1b_Gi=31;OK\x1b\\b", 0, 'a', 'b');
    EXPECT("\x1bP1$r0m\x1b\\\x1b]11;rgb:0000/0000/0000\x07" "c", 0, 'c');
    EXPECT("\x1b_Gi=31;ENOENT:a long error message from the terminal, longer than any key\x1b\\d",
           0, 'd');
    /* typed: Alt+_ and Alt+P alone are Esc and the key after the timeout */
    EXPECT("\x1b_", 1, 27, '_');
    EXPECT("\x1bPx", 1, 27, 'P', 'x');
    /* Esc: alone only after the timeout; followed by a key, Esc then the key */
    EXPECT("\x1b", 1, 27);
    EXPECT("\x1bx", 0, 27, 'x');
    EXPECT("\x1b\x1b[A", 0, 27, 0, 72);
    EXPECT("\x1b[", 1, 27, '[');
    /* UTF-8 in CP437 */
    EXPECT("\xc3\xa4\xc3\x9f\xe2\x96\x88", 0, 0x84, 0xe1, 0xdb);
    EXPECT("\xe2\x82\xac!", 0, '!');                           /* euro: no CP437 form */
    EXPECT("\xc3" "a", 0, 'a');                                /* broken sequence */
    expect("\xc3", 1, NULL, 0); /* unfinished at the timeout: dropped */
    return 0;
}
