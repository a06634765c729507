/*
 * keys.c - getch() and kbhit() on the context's input queue, and the rule
 * that makes unattended programs finish on the memory backend: when no
 * source can ever give another key, getch() gives Esc after BGI_IDLE_ESC_MS
 * of virtual time, a kbhit() loop sees Esc every BGI_IDLE_KBHIT_MS, and
 * BGI_IDLE_END_MS of such waiting ends the program (its snapshot written).
 */
#include <stdio.h>
#include <stdlib.h>
#include <errno.h>
#include <poll.h>
#include <termios.h>
#include <linux/kd.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "internal.h"
#include "present.h"
#include "../console/restore.h"
#include "../input/termesc.h"

/*
 * Outside graphics mode a terminal is read directly, in raw mode only for
 * the call (so scanf and fgets between getch calls see a normal terminal),
 * through the input room's escape parser: arrows, Home..Del and F1..F10
 * give Borland's 0 then scan code, as in graphics mode; the scan code waits
 * in tty_q for the next call. A lone Esc is Esc after BGI_ESC_TIMEOUT_MS.
 */
static bgi_keyq tty_q;
static bgi_termesc tty_esc;

static int tty_read_byte(int timeout_ms)
{
    struct pollfd p = { 0, POLLIN, 0 };
    for (;;) {
        int r = poll(&p, 1, timeout_ms);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return -1; /* timed out (or cannot poll) */
        unsigned char c;
        ssize_t n = read(0, &c, 1);
        if (n < 0 && errno == EINTR)
            continue;
        return n == 1 ? c : -2; /* -2: end of input */
    }
}

/* Reads the terminal into tty_q, in raw mode for the call only: with wait,
 * until a key is there; without, only what was already typed (bytes typed
 * while the terminal was cooked become readable once it is raw). An escape
 * sequence in progress gets BGI_ESC_TIMEOUT_MS to complete either way.
 * True when a key is waiting. */
static bool tty_fill(bool wait)
{
    if (!bgi_keyq_empty(&tty_q))
        return true;
    struct termios old, raw;
    if (tcgetattr(0, &old) < 0)
        return false;
    raw = old;
    raw.c_iflag &= ~(tcflag_t)(ICRNL | INLCR | IGNCR | IXON); /* Enter is 13, as in DOS */
    raw.c_lflag &= ~(tcflag_t)(ICANON | ECHO | IEXTEN);
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    bgi_restore_tty(0, &old, &raw); /* Ctrl+C or a crash in here still restores it */
    tcsetattr(0, TCSANOW, &raw);
    for (;;) {
        bool pending = bgi_termesc_pending(&tty_esc);
        if (!bgi_keyq_empty(&tty_q) && !pending)
            break;
        int b = tty_read_byte(pending ? BGI_ESC_TIMEOUT_MS : wait && bgi_keyq_empty(&tty_q) ? -1 : 0);
        if (b == -1) {
            if (!pending)
                break; /* nothing typed (kbhit) */
            bgi_termesc_flush(&tty_esc, &tty_q);
        } else if (b == -2) {
            bgi_termesc_flush(&tty_esc, &tty_q);
            if (bgi_keyq_empty(&tty_q))
                bgi_keyq_put(&tty_q, 27); /* the terminal is gone: Esc, as when input ends */
            break;
        } else {
            bgi_termesc_feed(&tty_esc, (unsigned char)b, &tty_q);
        }
    }
    tcsetattr(0, TCSANOW, &old);
    bgi_restore_tty_done();
    return !bgi_keyq_empty(&tty_q);
}

static int tty_getch(void)
{
    /* waiting, tty_fill returns only with a key; false: not a terminal after all */
    if (!tty_fill(true))
        return fgetc(stdin);
    return bgi_keyq_get(&tty_q);
}

static bgi_input text_input;
static bool text_input_open;
/* Text mode's input has ended (the script and stdin that is not a
 * terminal both read, or a refused script, which opens no source): kbhit's
 * Esc alternates (text_esc) so that both `while (!kbhit())` and
 * `while (kbhit()) getch();` end, and each Esc getch gives counts
 * BGI_IDLE_ESC_MS of idleness, so that a loop waiting for another key ends
 * too (bgi_idle), as in graphics mode. Before, text mode's kbhit said 0 for
 * ever: a hung CI job. */
static bool text_esc;

/* Keys come from the terminal itself in text mode: before initgraph, and
 * after restorecrtmode when stdin is a VT, where its keyboard is on again
 * and its keys reach the terminal (cooked and echoing: read there, raw for
 * the call, or getche and cgets would show every key twice and the shell
 * would get them after the program). The terminal backend keeps reading
 * its terminal through the input room. */
static bool stdin_vt(void)
{
    int mode;
    return ioctl(0, KDGETMODE, &mode) == 0;
}

static bool text_tty(const struct bgi *g)
{
    bool text = !g->opened || (!g->graphics && stdin_vt());
    return text && isatty(0) && !getenv("BGI_INPUT");
}

void bgi_keys_leave_text(struct bgi *g)
{
    if (!g->opened || !stdin_vt() || getenv("BGI_INPUT"))
        return;
    /* what the evdev keyboard saw meanwhile was read from the terminal */
    while (bgi_input_poll(&g->input, 0))
        while (bgi_keyq_get(&g->input.q) >= 0)
            ;
}

/* The queue to read: the context's in graphics, a text-mode one otherwise. */
static bgi_input *input_of(struct bgi *g)
{
    if (g->opened)
        return &g->input;
    if (!text_input_open) {
        /* A malformed BGI_INPUT opens no source (the program would run on
         * the terminal's or stdin's keys instead of the script's): the
         * input has ended at once. */
        if (bgi_require_good_script() == 0)
            bgi_input_open(&text_input, false);
        text_input_open = true;
    }
    return &text_input;
}

static int next_key(struct bgi *g, bgi_input *in)
{
    for (;;) {
        int c = bgi_keyq_get(&in->q);
        if (c >= 0) {
            /* Only input that can still come ends idleness, not the Esc
             * handed to a kbhit loop. */
            if (!bgi_input_exhausted(in))
                g->idle = false;
            return c;
        }
        if (bgi_input_exhausted(in))
            return -1;
        /* the poll returns early when the mouse cursor moved: show it; a
         * frame the display held back is shown after its refresh interval */
        bgi_present(g, true);
        bool held = g->opened && g->display.deferred;
        bgi_input_poll(in, held ? g->display.ops->refresh_ms : -1);
    }
}

/* ungetch holds one key, as Borland's did; bioskey(1) puts back the two
 * bytes of an extended key it looked at. */
static int pushed[2];
static int npushed;

BGI_EXPORT int bgi_ungetch(struct bgi *g, int ch)
{
    (void)g;
    if (npushed > 0 || ch < 0)
        return -1;
    pushed[npushed++] = ch & 0xff;
    return ch & 0xff;
}

int bgi_getch_pushed(struct bgi *g, int bytes[2])
{
    (void)g;
    for (int i = 0; i < npushed; i++)
        bytes[i] = pushed[i];
    return npushed;
}

void bgi_getch_push(struct bgi *g, const int *bytes, int n)
{
    (void)g;
    for (int i = 0; i < n && npushed < 2; i++)
        pushed[npushed++] = bytes[i] & 0xff;
}

BGI_EXPORT int bgi_getch(struct bgi *g)
{
    if (npushed > 0) {
        int c = pushed[0];
        pushed[0] = pushed[1];
        npushed--;
        return c;
    }
    /* the scan code of an extended key read in text mode comes next, even
     * if initgraph came in between */
    int waiting = bgi_keyq_get(&tty_q);
    if (waiting >= 0)
        return waiting;
    fflush(stdout); /* a prompt printed before the key is read shows first */
    if (text_tty(g))
        return tty_getch();
    bgi_present(g, true);
    bgi_input *in = input_of(g);
    int c = next_key(g, in);
    if (c >= 0)
        return c;
    /* Nothing can ever come: Esc, after the documented virtual wait (in
     * text mode too, where the wait only counts towards the end). */
    bgi_idle(g, BGI_IDLE_ESC_MS);
    return 27;
}

BGI_EXPORT int bgi_kbhit(struct bgi *g)
{
    if (g->textlayer_on)
        fflush(stdout);
    bgi_present(g, false);
    if (npushed > 0 || !bgi_keyq_empty(&tty_q)) /* the scan code of a text-mode getch waits */
        return 1;
    if (text_tty(g)) {
        fflush(stdout); /* the prompt of a text-mode kbhit loop */
        return tty_fill(false);
    }
    bgi_input *in = input_of(g);
    if (!bgi_keyq_empty(&in->q) || bgi_input_poll(in, 0))
        return 1;
    if (!bgi_input_exhausted(in))
        return 0;
    if (!g->opened) { /* text mode */
        text_esc = !text_esc;
        return text_esc; /* the Esc getch then gives */
    }
    if (g->realtime)
        return 0;
    /* A kbhit() loop with no input left: 1 ms of virtual time per call,
     * and an Esc "arrives" every BGI_IDLE_KBHIT_MS. */
    bgi_idle(g, 1);
    if (g->vclock_ms - g->idle_esc_ms >= BGI_IDLE_KBHIT_MS) {
        g->idle_esc_ms = g->vclock_ms;
        bgi_keyq_put(&in->q, 27);
        return 1;
    }
    return 0;
}

BGI_EXPORT void bgi_delay(struct bgi *g, unsigned ms)
{
    fflush(stdout);
    if (!g->opened) {
        usleep(ms * 1000u);
        return;
    }
    bgi_wait_ms(g, ms);
}

BGI_EXPORT unsigned long bgi_clock_ms(void)
{
    struct bgi *g = bgi_current();
    return g->opened ? (unsigned long)bgi_now_ms(g) : 0;
}

BGI_EXPORT int bgi_input_ended(void)
{
    struct bgi *g = bgi_current();
    if (!g->opened)
        return -ENODEV;
    return npushed == 0 && bgi_keyq_empty(&g->input.q) && bgi_input_exhausted(&g->input);
}

BGI_EXPORT int bgi_input_script(const char *script)
{
    struct bgi *g = bgi_current();
    return bgi_input_parse_script(script, &input_of(g)->q);
}
