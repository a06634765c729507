/*
 * console.h - owning the virtual terminal while a real backend draws.
 *
 * While in graphics the VT is in KD_GRAPHICS (fbcon does not draw over us),
 * its keyboard is off (K_OFF: keys do not reach the shell; read them from
 * evdev), and it switches under VT_PROCESS: when the user switches away the
 * backend's release hook drops the device (DRM master) and the display is
 * suspended; when the user comes back the acquire hook takes it again and
 * display->redraw asks for the whole page.
 *
 * Everything is put back as it was found (display mode, keyboard mode, VT mode, termios, and the
 * backend's saved video mode through its restore hook) on
 * bgi_console_close, at exit, on SIGINT/SIGTERM/SIGHUP and on fatal signals
 * (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT; re-raised afterwards with their
 * default action). What a crashed predecessor left (the VT in graphics with
 * no live owner, the keyboard off or raw) is repaired instead: text mode,
 * K_UNICODE (K_XLATE when the console is not UTF-8).
 *
 * One console per process. Only real backends (drm, fbdev) open it.
 */
#ifndef BAREBGI_CONSOLE_H
#define BAREBGI_CONSOLE_H

#include <stdbool.h>
#include <stddef.h>

/* The backend's part. All three run in signal handlers: async-signal-safe
 * calls only (ioctl, write; no malloc, no stdio, no locks). */
typedef struct bgi_console_hooks {
    void (*release)(void *ctx); /* VT leaving: drop the device (e.g. DRM master) */
    void (*acquire)(void *ctx); /* VT back: take the device, set our mode again */
    void (*restore)(void *ctx); /* put the saved video mode back (exit, crash) */
    void *ctx;
    /* The display's flags (bgi_display's suspended, redraw; NULL: none):
     * set while the VT is away / when it came back and the whole page must
     * be sent again. Flags, not the display itself: the console sits below
     * the display room and knows none of its types. */
    volatile bool *suspended, *redraw;
} bgi_console_hooks;

/*
 * Takes the VT: the controlling terminal when it is a VT, else the active VT
 * (through /dev/tty0). BGI_CONSOLE=0 skips it (returns -ENOTTY). Returns 0,
 * or a negative errno with one line in why[] (then nothing was changed).
 * The hooks are copied. -EBUSY: another live graphics program holds the VT
 * (a lock on the VT device taken here and freed when its holder ends,
 * however it ends); nothing is touched and nothing else may draw there.
 */
int bgi_console_open(const bgi_console_hooks *hooks, char *why, size_t whylen);
/* The VT the program was started on (fd 0, 1 or 2 is it), else 0. */
int bgi_console_own_vt(void);
/* Restores everything and lets the VT go; safe when not open. */
void bgi_console_close(void);
/* True between a successful bgi_console_open and bgi_console_close. */
bool bgi_console_active(void);

/* Brackets a present: VT switch signals wait until it is done, so that the
 * device is never released in the middle of drawing into it. */
void bgi_console_lock(void);
void bgi_console_unlock(void);

/* ---- for the input room ---- */
/* True while the VT keyboard is off (K_OFF): the terminal delivers no keys,
 * read the keyboard through evdev. */
bool bgi_console_keyboard_off(void);
/* Turns the VT keyboard back on (when no evdev keyboard can be read and keys
 * must come through the terminal). Returns 0 or a negative errno. */
int bgi_console_keyboard_on(void);
/* The VT's file descriptor (-1 when not open): the terminal to read in raw mode. */
int bgi_console_fd(void);
/* With the keyboard off the kernel ignores Ctrl+Alt+Fn: the evdev source
 * calls this for it. Switches to VT n (1..63). Returns 0 or a negative errno. */
int bgi_console_switch_vt(int n);

#endif
