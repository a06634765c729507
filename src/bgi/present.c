/*
 * present.c - when the screen is updated, and what time it is.
 *
 * Drawing only marks damage. The visible page is shown when the program
 * waits (getch, kbhit, delay, closegraph), on page flips, and from drawing
 * calls at most once per refresh interval, so a program drawing a million
 * pixels costs one conversion per frame, not per pixel.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "internal.h"
#include "present.h"

static uint64_t mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000u + (uint64_t)ts.tv_nsec / 1000u;
}

static uint64_t mono_ms(void) { return mono_us() / 1000u; }

/* The memory backend's last resort for unattended programs: the snapshot is
 * written by closegraph, then the program ends normally. The one exit() in
 * the library (docs/HACKING.md's rule names it): a program looping for ever
 * on a key that can never come would otherwise hang CI, and there is no
 * error code it would look at. */
static void end_unattended(struct bgi *g, const char *why, unsigned secs)
{
    bgi_log_info("%s: %s %u s (virtual); ending the program (unattended programs always finish)",
                 g->opened ? "memory backend" : "text mode, the input has ended", why, secs);
    bgi_closegraph(g);
    exit(0);
}

static uint64_t clock_origin;

void bgi_clock_start(struct bgi *g)
{
    clock_origin = mono_ms();
    g->vclock_ms = 0;
    g->last_present_ms = 0;
}

uint64_t bgi_now_ms(struct bgi *g)
{
    return g->realtime ? mono_ms() - clock_origin : g->vclock_ms;
}

static void show(struct bgi *g, bool whole)
{
    bgi_display *d = &g->display;
    bgi_canvas *page = &g->pages[g->visual];
    if (!d->ops || !d->ops->present) {
        page->dirty = bgi_rect_empty();
        return;
    }
    /* The mouse cursor (drawn by the backend over what it sends): a new
     * serial means it moved or showed/hid, worth a present of its own.
     * Asked even while suspended: it tells the input room we have seen it. */
    unsigned serial = 0;
    int cx = 0, cy = 0;
    bool shown = bgi_input_cursor(&g->input, &cx, &cy, &serial);
    bool moved = serial != d->cursor_serial;
    d->cursor_serial = serial;
    d->cursor_shown = shown;
    d->cursor_x = cx;
    d->cursor_y = cy;
    if (d->suspended) {
        page->dirty = bgi_rect_empty();
        return;
    }
    if (d->redraw) {
        /* our VT came back: everything on the screen is gone */
        d->redraw = false;
        whole = true;
    }
    if (whole)
        bgi_canvas_repaint_all(page);
    /* a frame the display held back is owed even without new damage */
    if (bgi_rect_is_empty(page->dirty) && !moved && !d->deferred)
        return;
    bgi_rect r = page->dirty;
    page->dirty = bgi_rect_empty();
    const uint32_t *lut = bgi_palette_lut(g);
    uint64_t t0 = mono_us();
    int err = d->ops->present(d, page, lut, r, whole);
    g->present_cost_us = mono_us() - t0;
    if (err < 0 && err != -EAGAIN)
        bgi_log_debug("present: %d", err);
    g->last_present_ms = bgi_now_ms(g);
}

void bgi_present(struct bgi *g, bool force)
{
    if (bgi_signal_pending)
        bgi_signal_act(g);
    if (!g->opened)
        return;
    if (!force) {
        int refresh = g->display.ops ? g->display.ops->refresh_ms : 0;
        if (refresh <= 0)
            return;
        /* While the program keeps drawing, presenting takes at most a
         * twentieth of its time: a slow present (a big screen, a slow
         * board) spaces the next one out instead of slowing the program. */
        uint64_t interval = (uint64_t)refresh;
        uint64_t spaced = g->present_cost_us * 20u / 1000u;
        if (spaced > interval)
            interval = spaced;
        if (bgi_now_ms(g) - g->last_present_ms < interval)
            return;
    }
    show(g, false);
}

void bgi_present_whole(struct bgi *g)
{
    if (g->opened)
        show(g, true);
}

void bgi_drawn_slow(struct bgi *g)
{
    /* Looking at the clock on every call would cost more than a putpixel:
     * every 256th drawing call is often enough to keep within a frame. */
    bgi_present(g, false);
}

static void sleep_ms(unsigned ms)
{
    struct timespec ts = { (time_t)(ms / 1000u), (long)(ms % 1000u) * 1000000L };
    while (nanosleep(&ts, &ts) < 0 && errno == EINTR && !bgi_signal_pending)
        ;
}

/* A real wait with a mouse cursor on the screen: wait in the input's poll,
 * which returns early when the cursor moves, and show it each time. Keys
 * that arrive meanwhile are queued for getch (as kbhit would). Once a key is
 * queued the poll no longer waits: sleep the rest. */
static void wait_with_cursor(struct bgi *g, unsigned ms)
{
    uint64_t end = mono_ms() + ms;
    for (;;) {
        uint64_t now = mono_ms();
        if (now >= end)
            return;
        if (bgi_input_exhausted(&g->input)) {
            sleep_ms((unsigned)(end - now));
            return;
        }
        if (bgi_input_poll(&g->input, (int)(end - now))) {
            now = mono_ms();
            if (now < end)
                sleep_ms((unsigned)(end - now));
            return;
        }
        bgi_present(g, true);
    }
}

void bgi_wait_ms(struct bgi *g, unsigned ms)
{
    bgi_present(g, true);
    if (g->realtime) {
        /* a frame the display held back (its frame rate) is shown after
         * its refresh interval, not after the whole wait */
        unsigned held = (unsigned)(g->display.deferred && g->display.ops ? g->display.ops->refresh_ms : 0);
        if (held > 0 && held < ms) {
            sleep_ms(held);
            ms -= held;
            bgi_present(g, true);
        }
        if (ms > 0 && g->display.cursor_shown)
            wait_with_cursor(g, ms);
        else
            sleep_ms(ms);
        return;
    }
    g->vclock_ms += ms;
    if (g->vclock_ms > BGI_VCLOCK_END_MS)
        end_unattended(g, "the program has run for", BGI_VCLOCK_END_MS / 1000u);
}

void bgi_idle(struct bgi *g, unsigned ms)
{
    if (!g->idle) {
        g->idle = true;
        g->idle_since_ms = g->vclock_ms;
        g->idle_esc_ms = g->vclock_ms;
    }
    g->vclock_ms += ms;
    if (g->vclock_ms - g->idle_since_ms > BGI_IDLE_END_MS)
        end_unattended(g, "no input came, waiting for it", BGI_IDLE_END_MS / 1000u);
}
