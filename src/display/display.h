/*
 * display.h - the contract between the BGI layer and a display backend.
 *
 * A backend is a small const table of operations (as SDL's VideoBootStrap):
 * `open` doubles as the probe and says in one line why it cannot open, so the
 * next backend of bgi_backends[] is tried. Backends know nothing of
 * rasterising: they receive a page of colour cells, the palette as a lookup
 * table, and the damaged rectangle, and show it (integer-scaled, centred,
 * letterboxed) in the device's pixel format.
 */
#ifndef BAREBGI_DISPLAY_H
#define BAREBGI_DISPLAY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "../canvas/canvas.h"

struct bgi_display;

typedef struct bgi_backend_ops {
    const char *name; /* "drm", "fbdev", "term", "memory": the BGI_BACKEND values */
    /* Opens the device for a logical screen of w x h cells. Returns 0, or a
     * negative errno with one line in why[] (device, cause, remedy). Must
     * undo its own partial setup on failure. */
    int (*open)(struct bgi_display *d, int w, int h, char *why, size_t whylen);
    void (*close)(struct bgi_display *d);
    /* Shows rectangle r (logical coordinates, non-empty, inside the page) of
     * page. lut maps a palette index (cell & 0xff) to 0x00RRGGBB; cells with
     * BAREBGI_RGB_FLAG carry 0xRRGGBB themselves. `whole` says the entire
     * page changed (a page flip): DRM may flip buffers instead of copying.
     * r may be empty when only the mouse cursor moved (d->cursor_*): the
     * backend draws the cursor over what it sends, never into the page.
     * Returns 0 or a negative errno. NULL for backends with nothing to show. */
    int (*present)(struct bgi_display *d, const bgi_canvas *page, const uint32_t *lut, bgi_rect r,
                   bool whole);
    /* Leave / re-enter graphics for restorecrtmode() and setgraphmode(). May be NULL. */
    void (*suspend)(struct bgi_display *d);
    int (*resume)(struct bgi_display *d);
    /* Milliseconds between refreshes (for lazy presentation); 0 = not a real display. */
    int refresh_ms;
    /* A terminal's mouse report (1-based cells, or pixels of the text area
     * when `pixels`) to the logical pixel under it; false when outside the
     * picture (clamped to its edge). NULL where the mouse is not reported
     * through the display (evdev). */
    bool (*pointer)(struct bgi_display *d, int x, int y, bool pixels, int *lx, int *ly);
} bgi_backend_ops;

typedef struct bgi_display {
    const bgi_backend_ops *ops;
    void *priv;      /* the backend's own state */
    int w, h;        /* logical size */
    /* In text mode, or our VT is switched away: present nothing. Changed from
     * signal handlers (VT switching), hence volatile. */
    volatile bool suspended;
    /* Set when what was on the screen is lost (our VT came back): the BGI
     * layer presents the whole visual page as soon as it can and clears it.
     * The backend also widens its next present to the whole page itself. */
    volatile bool redraw;
    /* The backend held a frame back (term: at most one per refresh_ms): a
     * caller about to wait presents again within refresh_ms. */
    bool deferred;
    /* Set by bgi_display_open while `auto` tries backends: a real backend
     * then refuses to draw without a VT it can own (e.g. under X or ssh). */
    bool probing;
    /* Set by a backend whose open failed only because it refused a value
     * the user set (drm: BGI_MODE, BGI_DRM_FORMAT; its why names it): when
     * auto then draws on another backend, that is said as a notice, not a
     * debug line, since the user did not get what was asked for. */
    bool refused_setting;
    /* What the device shows, for messages and tests (0 / NULL on memory):
     * device size, integer scale, position of logical (0,0), pixel format.
     * term: dev_w x dev_h is the largest picture the window shows (at scale
     * 1 in pixel modes, at most 8x16 pixels per cell in symbols mode), the
     * mode ("sixel", "kitty", "iterm", "symbols"), ox/oy in pixels (cells
     * in symbols mode). */
    int dev_w, dev_h, scale, ox, oy;
    const char *format;
    /* The mouse cursor to show, set by the BGI layer before each present
     * (hot spot in logical coordinates), and the input room's serial of the
     * last position presented (a new serial means: present even without damage). */
    bool cursor_shown;
    int cursor_x, cursor_y;
    unsigned cursor_serial;
} bgi_display;

/* NULL-terminated, in the order auto tries them: drm, fbdev, term, memory. */
extern const bgi_backend_ops *const bgi_backends[];
extern const bgi_backend_ops bgi_backend_memory;
extern const bgi_backend_ops bgi_backend_fbdev;
extern const bgi_backend_ops bgi_backend_drm; /* defined only when built with libdrm */
extern const bgi_backend_ops bgi_backend_term; /* defined only when built with libchafa */

/*
 * Opens the backend named by `name`; NULL means the environment's
 * BGI_BACKEND, and that unset, empty or "auto" means each in turn. For
 * auto, a failed probe is a debug message when a later display opens (a
 * notice, naming what was used instead, when it refused a setting the user
 * gave: refused_setting); when
 * only the memory fallback is left, every probe's reason is reported as one
 * error line "barebgi: <backend>: <why>" (through the log handler) first. A
 * backend answering -EBUSY (the console or device is another live
 * program's) ends auto with that error: nothing else is tried. A named
 * backend's failure is reported as an error. Returns 0 or a negative errno.
 */
int bgi_display_open(bgi_display *d, const char *name, int w, int h);
/* auto over the NULL-terminated list (bgi_backends; a test's own list of
 * stand-ins to check the choice and what it says). */
int bgi_display_open_auto(bgi_display *d, const bgi_backend_ops *const *list, int w, int h);
/* Closes the backend (restoring the console and the saved mode); safe to call twice. */
void bgi_display_close(bgi_display *d);

#endif
