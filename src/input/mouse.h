/*
 * mouse.h - the pointer of one context: position on the logical screen,
 * WinBGIm's click queues per kind, and handlers run on the program's thread.
 *
 * Written by the evdev reader thread (bgi_mouse_motion_*, _button), read by
 * the program's thread (the bgi_mouse_* calls of input.h); one mutex.
 */
#ifndef BAREBGI_INPUT_MOUSE_H
#define BAREBGI_INPUT_MOUSE_H

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>

#define BGI_MOUSE_KINDS 10 /* WM_MOUSEMOVE (0x200) .. WM_MBUTTONDBLCLK (0x209) */
#define BGI_MOUSE_QUEUE 16
#define BGI_MOUSE_DBLCLK_MS 500

typedef struct bgi_mouse_click { int x, y; } bgi_mouse_click;
typedef struct bgi_mouse_kindq {
    bgi_mouse_click q[BGI_MOUSE_QUEUE];
    int head, n;
} bgi_mouse_kindq;

typedef struct bgi_mouse {
    pthread_mutex_t lock;
    int w, h;          /* logical screen */
    double fx, fy;     /* position with the fractions of relative motion */
    bool present;      /* a pointer device is open */
    unsigned serial;   /* changes whenever the cursor moves or shows/hides */
    bgi_mouse_kindq kinds[BGI_MOUSE_KINDS];
    /* handlers owed a call, in order (run by bgi_mouse_dispatch) */
    struct { int kind; int x, y; } due[64];
    int due_head, due_n;
    void (*handler[BGI_MOUSE_KINDS])(int x, int y);
    uint64_t last_down_ms[3];
    /* The DOS mouse driver's view (dos.h int86, INT 33h): buttons held
     * (bit 0 left, 1 right, 2 middle), the cursor hidden by function 2
     * or reset, and the box the pointer is kept in (functions 7 and 8). */
    unsigned buttons;
    bool hidden;
    int lim[2][2]; /* [axis][0 low, 1 high], inside the screen */
} bgi_mouse;

void bgi_mouse_init(bgi_mouse *m);
void bgi_mouse_fini(bgi_mouse *m);
void bgi_mouse_set_screen(bgi_mouse *m, int w, int h);

/* From the reader: relative counts, an absolute axis value in [min, max]
 * (axis 0 x, 1 y), a button (0 left, 1 right, 2 middle) at time ms. */
void bgi_mouse_motion_rel(bgi_mouse *m, int dx, int dy);
void bgi_mouse_motion_abs(bgi_mouse *m, int axis, int value, int min, int max);
void bgi_mouse_button(bgi_mouse *m, int button, bool down, uint64_t ms);

/* INT 33h: moves the pointer (clamped to the limits, a motion event);
 * sets the limits of one axis (0 x, 1 y; swapped when lo > hi, clipped to
 * the screen; the pointer moves inside); the whole screen again, and
 * the cursor hidden, as the driver's reset does. */
void bgi_mouse_warp(bgi_mouse *m, int x, int y);
void bgi_mouse_set_limits(bgi_mouse *m, int axis, int lo, int hi);
void bgi_mouse_reset(bgi_mouse *m);

/* On the program's thread: runs the handlers owed a call. */
void bgi_mouse_dispatch(bgi_mouse *m);

/* The WinBGIm calls (kind is WM_*; other kinds: false / -1,-1 / ignored). */
int bgi_mouse_getx(bgi_mouse *m);
int bgi_mouse_gety(bgi_mouse *m);
bool bgi_mouse_isclick(bgi_mouse *m, int kind);
void bgi_mouse_getclick(bgi_mouse *m, int kind, int *x, int *y);
void bgi_mouse_clearclick(bgi_mouse *m, int kind);
void bgi_mouse_sethandler(bgi_mouse *m, int kind, void (*handler)(int x, int y));

#endif
