/*
 * console.c - the sources of a real display: evdev keyboards (evdev.c),
 * else the controlling terminal in raw mode (tty_src.c); the per-context
 * state behind in->priv; the mouse calls of input.h.
 */
#include <stdlib.h>

#include "../console/console.h"
#include "evdev.h"
#include "input_int.h"

bgi_input_priv *bgi_input_priv_of(bgi_input *in)
{
    if (!in->priv) {
        bgi_input_priv *p = calloc(1, sizeof *p);
        if (!p)
            return NULL;
        bgi_mouse_init(&p->mouse);
        in->priv = p;
    }
    return in->priv;
}

void bgi_input_prepare(bgi_input *in)
{
    bgi_input_priv *p = bgi_input_priv_of(in);
    if (p && p->km.name == NULL)
        bgi_keymap_load(&p->km);
}

void bgi_input_set_terminal(bgi_input *in, bgi_pointer_map map, void *ctx)
{
    bgi_input_priv *p = bgi_input_priv_of(in);
    if (p) {
        p->term_map = map;
        p->term_ctx = ctx;
    }
}

/* An SGR mouse report of the terminal the picture is in. */
static void term_mouse(void *ctx, int b, int x, int y, bool press)
{
    bgi_input_priv *p = ctx;
    int lx, ly;
    p->term_map(p->term_ctx, x, y, true, &lx, &ly);
    bgi_mouse *m = &p->mouse;
    if (b & 64)
        return; /* the wheel: WinBGIm has no kind for it */
    if (lx != bgi_mouse_getx(m) || ly != bgi_mouse_gety(m)) {
        bgi_mouse_motion_abs(m, 0, lx, 0, m->w - 1);
        bgi_mouse_motion_abs(m, 1, ly, 0, m->h - 1);
    }
    if (b & 32)
        return; /* motion, with or without a button held */
    static const int button[3] = {0, 2, 1}; /* SGR left, middle, right -> ours */
    if ((b & 3) < 3)
        bgi_mouse_button(m, button[b & 3], press, bgi_input_now_ms());
}

void bgi_input_open_console(bgi_input *in)
{
    bgi_input_priv *p = bgi_input_priv_of(in);
    if (p && p->term_map) {
        /* the picture is in this terminal: keys and mouse come from it */
        if (bgi_input_add_source(in, &bgi_source_tty, false) == 0)
            bgi_tty_src_set_mouse(&in->src[in->nsrc - 1], term_mouse, p);
        return;
    }
    if (p) {
        /* with the VT keyboard off, KDGKBENT hides the Unicode entries
         * (umlauts): read the keymap before the display opens where possible */
        if (p->km.name == NULL)
            bgi_keymap_load(&p->km);
        p->evdev = bgi_evdev_open(in, &p->km, &p->mouse);
        if (p->evdev)
            return;
    }
    /* no evdev keyboard: keys come through the terminal, so the VT's
     * keyboard must be on again */
    if (bgi_console_keyboard_off())
        bgi_console_keyboard_on();
    bgi_input_add_source(in, &bgi_source_tty, false);
}

void bgi_input_close_console(bgi_input *in)
{
    bgi_input_priv *p = in->priv;
    if (p && p->evdev) {
        bgi_evdev_detach(in, p->evdev);
        bgi_evdev_close(p->evdev);
        p->evdev = NULL;
        pthread_mutex_lock(&p->mouse.lock);
        p->mouse.present = false;
        p->mouse.serial++;
        pthread_mutex_unlock(&p->mouse.lock);
    }
}

void bgi_input_service(bgi_input *in)
{
    if (in->priv)
        bgi_mouse_dispatch(&((bgi_input_priv *)in->priv)->mouse);
}

/* ---- the mouse calls ---- */

static bgi_mouse *mouse_of(bgi_input *in)
{
    bgi_input_priv *p = bgi_input_priv_of(in);
    return p ? &p->mouse : NULL;
}

/* A query of the mouse state: a BGI_INPUT script's next step may come. */
static void look(bgi_input *in, unsigned what)
{
    for (int i = 0; i < in->nsrc; i++)
        if (in->src[i].ops == &bgi_source_script)
            bgi_script_source_look(&in->src[i], &in->q, what);
}

/* The program put the pointer somewhere (INT 33h function 4), to read it
 * back: new to every query of a script. */
static void changed(bgi_input *in)
{
    for (int i = 0; i < in->nsrc; i++)
        if (in->src[i].ops == &bgi_source_script)
            bgi_script_source_changed(&in->src[i]);
}

static unsigned kind_look(int kind, unsigned base)
{
    unsigned k = (unsigned)(kind - 0x200); /* WM_MOUSEMOVE .. WM_MBUTTONDBLCLK */
    return base + (k < BGI_MOUSE_KINDS ? k : 0);
}

void bgi_input_set_screen(bgi_input *in, int w, int h)
{
    bgi_mouse *m = mouse_of(in);
    if (m)
        bgi_mouse_set_screen(m, w, h);
}

int bgi_input_mousex(bgi_input *in)
{
    look(in, BGI_LOOK_X);
    bgi_mouse *m = mouse_of(in);
    return m ? bgi_mouse_getx(m) : 0;
}

int bgi_input_mousey(bgi_input *in)
{
    look(in, BGI_LOOK_Y);
    bgi_mouse *m = mouse_of(in);
    return m ? bgi_mouse_gety(m) : 0;
}

bool bgi_input_ismouseclick(bgi_input *in, int kind)
{
    look(in, kind_look(kind, BGI_LOOK_ISCLICK));
    bgi_mouse *m = mouse_of(in);
    return m && bgi_mouse_isclick(m, kind);
}

void bgi_input_getmouseclick(bgi_input *in, int kind, int *x, int *y)
{
    look(in, kind_look(kind, BGI_LOOK_GETCLICK));
    bgi_mouse *m = mouse_of(in);
    if (m) {
        bgi_mouse_getclick(m, kind, x, y);
    } else {
        if (x)
            *x = -1;
        if (y)
            *y = -1;
    }
}

void bgi_input_clearmouseclick(bgi_input *in, int kind)
{
    bgi_mouse *m = mouse_of(in);
    if (m)
        bgi_mouse_clearclick(m, kind);
}

void bgi_input_registermousehandler(bgi_input *in, int kind, void (*handler)(int x, int y))
{
    bgi_mouse *m = mouse_of(in);
    if (m)
        bgi_mouse_sethandler(m, kind, handler);
}

bool bgi_input_mouse_present(bgi_input *in)
{
    bgi_mouse *m = mouse_of(in);
    if (!m)
        return false;
    pthread_mutex_lock(&m->lock);
    bool r = m->present;
    pthread_mutex_unlock(&m->lock);
    return r;
}

void bgi_input_mouse_state(bgi_input *in, unsigned *buttons, int *x, int *y)
{
    look(in, BGI_LOOK_STATE);
    bgi_mouse *m = mouse_of(in);
    unsigned b = 0;
    int mx = 0, my = 0;
    if (m) {
        pthread_mutex_lock(&m->lock);
        b = m->buttons;
        pthread_mutex_unlock(&m->lock);
        mx = bgi_mouse_getx(m);
        my = bgi_mouse_gety(m);
    }
    if (buttons)
        *buttons = b;
    if (x)
        *x = mx;
    if (y)
        *y = my;
}

void bgi_input_mouse_reset(bgi_input *in)
{
    bgi_mouse *m = mouse_of(in);
    if (m)
        bgi_mouse_reset(m);
}

void bgi_input_mouse_show(bgi_input *in, bool shown)
{
    bgi_mouse *m = mouse_of(in);
    if (!m)
        return;
    pthread_mutex_lock(&m->lock);
    if (m->hidden == shown) {
        m->hidden = !shown;
        m->serial++;
    }
    pthread_mutex_unlock(&m->lock);
}

void bgi_input_mouse_warp(bgi_input *in, int x, int y)
{
    changed(in);
    bgi_mouse *m = mouse_of(in);
    if (m)
        bgi_mouse_warp(m, x, y);
}

void bgi_input_mouse_limits(bgi_input *in, int axis, int lo, int hi)
{
    bgi_mouse *m = mouse_of(in);
    if (m)
        bgi_mouse_set_limits(m, axis, lo, hi);
}

bool bgi_input_cursor(bgi_input *in, int *x, int *y, unsigned *serial)
{
    bgi_input_priv *p = in->priv;
    if (!p) {
        if (serial)
            *serial = 0;
        return false;
    }
    pthread_mutex_lock(&p->mouse.lock);
    bool shown = p->mouse.present && !p->mouse.hidden;
    int cx = (int)p->mouse.fx, cy = (int)p->mouse.fy;
    unsigned s = p->mouse.serial;
    p->cursor_seen = s;
    p->cursor_watched = true;
    pthread_mutex_unlock(&p->mouse.lock);
    if (x)
        *x = cx;
    if (y)
        *y = cy;
    if (serial)
        *serial = s;
    return shown;
}

bool bgi_input_cursor_unseen(bgi_input *in)
{
    bgi_input_priv *p = in->priv;
    if (!p || !p->cursor_watched)
        return false;
    pthread_mutex_lock(&p->mouse.lock);
    bool unseen = p->mouse.serial != p->cursor_seen;
    pthread_mutex_unlock(&p->mouse.lock);
    return unseen;
}
