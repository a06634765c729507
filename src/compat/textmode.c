/* textmode.c - see textmode.h. */
#include "textmode.h"

#include <linux/kd.h>
#include <stdio.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "conio.h"
#include "../base/log.h"
#include "../textlayer/ansi.h"

static int mode_now = C80, mode_before = C80;

static bool ansi(void) { return isatty(1); }

/* The terminal's rows (TIOCGWINSZ), 0 when it does not say. */
static int terminal_rows(void)
{
    struct winsize ws;
    return ioctl(1, TIOCGWINSZ, &ws) == 0 ? ws.ws_row : 0;
}

void bgi_ts_textmode(int mode)
{
    int m = mode == LASTMODE ? mode_before : mode;
    int h = 25;
    switch (m) {
    case BW40:
    case C40:
        bgi_log_info("textmode(%d): 40-column text is shown in 80 columns here", m);
        break;
    case BW80:
    case C80:
    case MONO:
        break;
    case C4350:
        h = 50;
        if (ansi() && terminal_rows() > 0 && terminal_rows() < 50) {
            bgi_log_info("textmode(C4350): the terminal has %d rows, not 50: 25 rows", terminal_rows());
            h = 25;
        }
        break;
    default:
        bgi_log_bug("textmode(%d): not a Turbo C text mode; C80 instead", mode);
        m = C80;
        break;
    }
    mode_before = mode_now;
    mode_now = m;
    bgi_ts_reset(h);
}

/* True when stdout is a Linux virtual terminal (its own cursor sequence). */
static bool linux_vt(void)
{
    int kd;
    return ioctl(1, KDGETMODE, &kd) == 0;
}

void bgi_ts_cursortype(int type)
{
    if (!ansi())
        return;
    /* Hidden; or shown as a block (_SOLIDCURSOR) or an underline
     * (_NORMALCURSOR): the Linux console's "ESC [ ? n c" (6 block, 2
     * underline), DECSCUSR (2 block, 4 underline; steady, as DOS's) on
     * other terminals. */
    if (type == _NOCURSOR)
        fputs("\033[?25l", stdout);
    else if (linux_vt())
        fputs(type == _SOLIDCURSOR ? "\033[?25h\033[?6c" : "\033[?25h\033[?2c", stdout);
    else
        fputs(type == _SOLIDCURSOR ? "\033[?25h\033[2 q" : "\033[?25h\033[4 q", stdout);
    fflush(stdout);
}

void bgi_ts_screen_info(const bgi_tscreen *s, struct text_info *r)
{
    r->winleft = (unsigned char)(s->wl + 1);
    r->wintop = (unsigned char)(s->wt + 1);
    r->winright = (unsigned char)(s->wr + 1);
    r->winbottom = (unsigned char)(s->wb + 1);
    r->screenwidth = (unsigned char)(s->cols > 255 ? 255 : s->cols);
    r->screenheight = (unsigned char)(s->rows > 255 ? 255 : s->rows);
}

void bgi_ts_info(struct text_info *r)
{
    bgi_ts_screen_info(bgi_ts_screen(), r);
    r->currmode = (unsigned char)mode_now;
}
