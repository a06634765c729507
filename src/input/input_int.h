/*
 * input_int.h - what the files of the input room (src/input/) share.
 */
#ifndef BAREBGI_INPUT_INT_H
#define BAREBGI_INPUT_INT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "input.h"
#include "keys.h"

#include "keymap.h"
#include "mouse.h"

struct bgi_evdev;
/* in->priv: the input room's own state, created on first use. */
typedef struct bgi_input_priv {
    bgi_mouse mouse;
    bgi_keymap km;
    struct bgi_evdev *evdev;
    /* the mouse serial bgi_input_cursor last handed out (under mouse.lock),
     * and whether anyone asks (the present path of a real display) */
    unsigned cursor_seen;
    bool cursor_watched;
    /* the display is this terminal (bgi_input_set_terminal) */
    bgi_pointer_map term_map;
    void *term_ctx;
} bgi_input_priv;
bgi_input_priv *bgi_input_priv_of(bgi_input *in);

/* CLOCK_MONOTONIC in milliseconds. */
uint64_t bgi_input_now_ms(void);

/* Free slots of q (an extended key needs two). */
unsigned bgi_keyq_room(const bgi_keyq *q);

/* One mouse action of a BGI_INPUT script (script.c). A step, what one look
 * of the program takes in, is an action and those after it with `joins`. */
typedef struct bgi_script_mouse {
    enum { BGI_SCRIPT_MOVE, BGI_SCRIPT_DOWN, BGI_SCRIPT_UP } op;
    int button;      /* 0 left, 1 right, 2 middle */
    int x, y;        /* MOVE: where to, 0..32767 */
    unsigned dt_ms;  /* script time since the action before (double clicks) */
    bool joins;      /* part of the step of the action before */
    size_t at;       /* the character of the script it comes from (0-based) */
} bgi_script_mouse;

/* Where a parse puts what it reads; any member may be NULL. */
typedef struct bgi_script_sink {
    void (*key)(void *ctx, unsigned char b);            /* each getch() byte */
    void (*mouse)(void *ctx, const bgi_script_mouse *m); /* each mouse action */
    void *ctx;
} bgi_script_sink;

/* Parses a BGI_INPUT script, calling the sink's key and mouse in the
 * script's order (sink NULL: only validate). Returns the number of bytes
 * (*nmouse, if not NULL, the number of mouse actions), or -EINVAL (nothing
 * emitted past the error is meaningful) with what is wrong and where in
 * why (NULL: not wanted). */
int bgi_script_parse(const char *script, const bgi_script_sink *sink, int *nmouse, char *why, size_t whylen);

/* Opens the scripted source s (ops bgi_source_script) on a copy of script,
 * as its open does on BGI_INPUT. Returns 0 or a negative errno, saying why. */
int bgi_script_source_open(struct bgi_input_source *s, const char *script, char *why, size_t whylen);
/* The script of s has mouse events. */
bool bgi_script_source_has_mouse(const struct bgi_input_source *s);
/* Its mouse steps move m (which then is present, as a mouse would be). */
void bgi_script_source_attach(struct bgi_input_source *s, bgi_mouse *m);
/* The program looks at the mouse (what: which query, one of BGI_LOOK_*): a
 * query that already saw the present state lets the next step happen,
 * when the keys before it were taken from q (script.c says why). */
void bgi_script_source_look(struct bgi_input_source *s, bgi_keyq *q, unsigned what);
/* The program set the pointer's position itself (INT 33h function 4): no
 * query has seen it yet. */
void bgi_script_source_changed(struct bgi_input_source *s);
enum { BGI_LOOK_X, BGI_LOOK_Y, BGI_LOOK_STATE, BGI_LOOK_ISCLICK, BGI_LOOK_GETCLICK = BGI_LOOK_ISCLICK + 10 };

/* Opens a source into in->src[in->nsrc]. Failure is logged in one line
 * (at debug level when quiet: an expected absence) and returns its errno. */
int bgi_input_add_source(bgi_input *in, const bgi_input_source_ops *ops, bool quiet);

/* The real-display part (console.c): keyboards, terminal fallback, mouse. */
void bgi_input_open_console(bgi_input *in);
void bgi_input_close_console(bgi_input *in);
/* Called on every poll from the program's thread: runs what must not run
 * elsewhere (mouse handlers). */
void bgi_input_service(bgi_input *in);
/* True when the cursor moved since bgi_input_cursor last reported it (and
 * someone draws it): bgi_input_poll then returns, so the caller presents. */
bool bgi_input_cursor_unseen(bgi_input *in);

/* The quit chord was pressed (chord: which, for the log): restores the
 * input state and ends the process (input.h: bgi_input_set_quit_hook).
 * Called from a reader thread; does not return unless a hook does. */
void bgi_input_quit_now(const char *chord);

/* The sources (each file keeps its state in s->priv). */
extern const bgi_input_source_ops bgi_source_script; /* BGI_INPUT */
extern const bgi_input_source_ops bgi_source_stdin;  /* piped stdin, through stdio */
extern const bgi_input_source_ops bgi_source_tty;    /* the controlling terminal, raw */
/* SGR mouse reports of an open terminal source go to fn (see termesc.h). */
void bgi_tty_src_set_mouse(bgi_input_source *s, void (*fn)(void *ctx, int b, int x, int y, bool press),
                           void *ctx);

/* True when a byte of stdin can be read without blocking: stdio's buffer
 * holds one, or fd 0 polls readable (data or EOF). */
bool bgi_stdin_ready(void);

#endif
