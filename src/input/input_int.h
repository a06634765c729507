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

/* Parses a BGI_INPUT script, calling emit(ctx, byte) for each getch() byte
 * in order (emit may be NULL to only validate). Returns the number of bytes,
 * or -EINVAL (nothing emitted past the error is meaningful) with what is
 * wrong and where in why (NULL: not wanted). */
int bgi_script_parse(const char *script, void (*emit)(void *ctx, unsigned char b), void *ctx,
                     char *why, size_t whylen);

/* Opens the scripted source s (ops bgi_source_script) on a copy of script,
 * as its open does on BGI_INPUT. Returns 0 or a negative errno, saying why. */
int bgi_script_source_open(struct bgi_input_source *s, const char *script, char *why, size_t whylen);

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
