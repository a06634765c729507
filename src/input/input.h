/*
 * input.h - key events from every source into one queue of getch() values.
 *
 * The queue holds what getch() returns, in order: a byte 1..255 for an
 * ordinary key (13 Enter, 27 Esc, 8 Backspace, 9 Tab), and for an extended
 * key a 0 followed by its scan code (up 72, down 80, left 75, right 77, Home
 * 71, End 79, PgUp 73, PgDn 81, Ins 82, Del 83, F1..F10 59..68).
 *
 * Sources (each a small ops table, like display backends): scripted
 * (BGI_INPUT), piped stdin, the controlling terminal in raw mode, evdev.
 */
#ifndef BAREBGI_INPUT_H
#define BAREBGI_INPUT_H

#include <stdbool.h>
#include <stddef.h>

#define BGI_KEYQ_SIZE 1024

typedef struct bgi_keyq {
    unsigned char buf[BGI_KEYQ_SIZE];
    unsigned head, tail; /* head == tail: empty */
} bgi_keyq;

static inline bool bgi_keyq_empty(const bgi_keyq *q) { return q->head == q->tail; }
/* Appends one getch() byte; returns false when full (the byte is dropped). */
bool bgi_keyq_put(bgi_keyq *q, unsigned char b);
/* Appends a key: k < 256 as one byte, k >= 0x100 as 0 then (k & 0xff). */
bool bgi_keyq_put_key(bgi_keyq *q, int k);
/* Removes the first byte; -1 when empty. */
int bgi_keyq_get(bgi_keyq *q);

#define BGI_KEY_EXT(scan) (0x100 | (scan))

struct bgi_input_source;
typedef struct bgi_input_source_ops {
    const char *name;
    /* Returns 0 or a negative errno with one line in why[]. */
    int (*open)(struct bgi_input_source *s, char *why, size_t whylen);
    void (*close)(struct bgi_input_source *s);
    /* A file descriptor to poll for readability, or -1 (then read is polled). */
    int (*fd)(struct bgi_input_source *s);
    /* Moves what is available now into q, never blocking. Returns the
     * number of bytes added, 0 if none, or -1 at end of input (the source is
     * then closed and dropped). */
    int (*read)(struct bgi_input_source *s, bgi_keyq *q);
    /* Optional: milliseconds after which read should be called again even
     * if fd stays quiet (a lone Esc waiting for the rest of a sequence),
     * or -1 for none. */
    int (*timeout_ms)(struct bgi_input_source *s);
} bgi_input_source_ops;

typedef struct bgi_input_source {
    const bgi_input_source_ops *ops;
    void *priv;
} bgi_input_source;

/* Parses a BGI_INPUT script into q: characters, \r \n \e \t \\ \{ escapes, and
 * {up} {down} {left} {right} {home} {end} {pgup} {pgdn} {ins} {del} {f1}..{f12}
 * {bs} {tab} {enter} {esc} {space}. Returns 0, -EINVAL for an unknown
 * escape or {name} or a { without } (nothing is queued then), -ENOTSUP
 * for a script with mouse events (only the scripted source of BGI_INPUT
 * paces them), or -ENOSPC. */
int bgi_input_parse_script(const char *script, bgi_keyq *q);
/* Checks the script in BGI_INPUT: 0 if unset, empty or well-formed;
 * -EINVAL with what is wrong and at which character in why. */
int bgi_input_check_script_env(char *why, size_t whylen);

/*
 * The input of one context: the queue and its sources. The BGI layer calls
 * only these; the sources chosen depend on the display:
 *  - memory backend: BGI_INPUT (script) first, then stdin when it is not a
 *    terminal (its bytes as keys; not read if the program uses scanf, see
 *    bgi_input_release_stdin);
 *  - a real display: BGI_INPUT_DEVICE or every evdev keyboard, else the
 *    controlling terminal in raw mode; BGI_INPUT is still read first.
 */
typedef struct bgi_input {
    bgi_keyq q;
    bgi_input_source src[8];
    int nsrc;
    bool console;   /* opened for a real display */
    void *priv;     /* the input room's own state (keymap, mouse, evdev hotplug...) */
} bgi_input;

/* Opens the sources. Never fails: a source that cannot open is reported in
 * one line and skipped. */
void bgi_input_open(bgi_input *in, bool console);
void bgi_input_close(bgi_input *in);
/* Moves available keys into in->q, waiting up to timeout_ms (0: do not wait,
 * <0: until a key comes or no source is left). Returns true when the queue
 * holds a key. Also returns (false) as soon as the mouse cursor moved since
 * bgi_input_cursor last reported it, so that the caller can present it. */
bool bgi_input_poll(bgi_input *in, int timeout_ms);
/* True when no source is left that could ever give a key (script done,
 * stdin at EOF or a terminal we do not read): the BGI layer then applies the
 * unattended-program policy (virtual time, then Esc). */
bool bgi_input_exhausted(const bgi_input *in);
/* Stop taking keys from piped stdin (the program reads it with scanf). */
void bgi_input_release_stdin(bgi_input *in);

/* Reads the console's keymap now. The BGI layer calls it before
 * bgi_display_open on a real display: once the VT keyboard is off (K_OFF)
 * the kernel no longer reports the Unicode entries (umlauts, accents). */
void bgi_input_prepare(bgi_input *in);

/* ---- for the display room (src/console/, src/display/) ---- */

/* A terminal's mouse position (1-based cells, or pixels when `pixels`) to
 * the logical pixel under it (bgi_backend_ops.pointer); false outside. */
typedef bool (*bgi_pointer_map)(void *ctx, int x, int y, bool pixels, int *lx, int *ly);
/* Before bgi_input_open: the display is the terminal itself (the term
 * backend). Keys then come from that terminal only (never evdev: the
 * keyboard belongs to whatever owns the screen, X or the remote side), and
 * its SGR mouse reports, through map, move the WinBGIm mouse. */
void bgi_input_set_terminal(bgi_input *in, bgi_pointer_map map, void *ctx);

/* Replaces what the quit chord (BGI_QUIT_CHORD, default Ctrl+Alt+Backspace)
 * does, from the input thread, after the input room restored its own state;
 * the hook must end the process. Without one: SIGTERM to the process (the
 * console's handler restores the VT), then bgi_console_close and _exit 2 s
 * later if the process still lives. */
void bgi_input_set_quit_hook(void (*hook)(void));

/* The mouse cursor for the present path: true when it is to be drawn, with
 * its hot spot in logical coordinates. *serial changes whenever it moves or
 * shows/hides (re-present then). The display draws it over what it sends
 * to the device (never into the canvas), in the display's shape
 * (src/display/cursor.h), its hot spot at (x, y). */
bool bgi_input_cursor(bgi_input *in, int *x, int *y, unsigned *serial);

/* ---- for the BGI room: the WinBGIm mouse calls on a context's input ---- */

/* The logical screen the pointer moves on (after initgraph/initwindow). */
void bgi_input_set_screen(bgi_input *in, int w, int h);
int bgi_input_mousex(bgi_input *in);
int bgi_input_mousey(bgi_input *in);
bool bgi_input_ismouseclick(bgi_input *in, int kind);
/* Oldest click of that kind, removed; -1,-1 when none. */
void bgi_input_getmouseclick(bgi_input *in, int kind, int *x, int *y);
void bgi_input_clearmouseclick(bgi_input *in, int kind);
/* The handler is called on the program's thread, from bgi_input_poll
 * (getch, kbhit, delay: whatever polls), never from a signal or thread. */
void bgi_input_registermousehandler(bgi_input *in, int kind, void (*handler)(int x, int y));

/* ---- for the BGI room: the DOS mouse driver (dos.h int86, INT 33h) ---- */
/* True when a pointer device is open. */
bool bgi_input_mouse_present(bgi_input *in);
/* Function 3: the buttons held (bit 0 left, 1 right, 2 middle) and the
 * position, read together (one look for a BGI_INPUT script's steps). */
void bgi_input_mouse_state(bgi_input *in, unsigned *buttons, int *x, int *y);
/* Function 0: limits to the whole screen, pointer to its centre, cursor hidden. */
void bgi_input_mouse_reset(bgi_input *in);
/* Functions 1 and 2: the cursor shown or hidden. */
void bgi_input_mouse_show(bgi_input *in, bool shown);
/* Function 4: the pointer to (x, y), kept inside the limits. */
void bgi_input_mouse_warp(bgi_input *in, int x, int y);
/* Functions 7 (axis 0) and 8 (axis 1): the range the pointer stays in. */
void bgi_input_mouse_limits(bgi_input *in, int axis, int lo, int hi);

#endif
