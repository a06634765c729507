/*
 * termesc.h - a terminal's key bytes (escape sequences, UTF-8) to getch()
 * values, as a small pure state machine (tested without a terminal).
 *
 * Arrow, navigation and function keys arrive as ESC [ A, ESC O P,
 * ESC [ 1 5 ~, ESC [ [ A (the Linux console's F1) ...; they become 0 and
 * the scan code. A lone ESC is the Esc key only when nothing follows within
 * BGI_ESC_TIMEOUT_MS: the caller calls bgi_termesc_flush then. DEL (127) is
 * Backspace (8); UTF-8 characters are given in CP437 (dropped without one).
 */
#ifndef BAREBGI_INPUT_TERMESC_H
#define BAREBGI_INPUT_TERMESC_H

#include <stdbool.h>

#include "input.h"

#define BGI_ESC_TIMEOUT_MS 50

typedef struct bgi_termesc {
    unsigned char buf[32];
    int len;
    unsigned utf8, utf8_left; /* a UTF-8 character being collected */
    /* SGR mouse reports (ESC [ < b ; x ; y M or m, mode 1006) go here when
     * set (else they are dropped): b the button byte (0 left, 1 middle,
     * 2 right, +32 motion, +64 wheel, +4/8/16 modifiers), x, y from 1. */
    void (*mouse)(void *ctx, int b, int x, int y, bool press);
    void *mouse_ctx;
} bgi_termesc;

/* Feeds one byte; complete keys go into q. */
void bgi_termesc_feed(bgi_termesc *e, unsigned char b, bgi_keyq *q);
/* True when an incomplete sequence waits for more bytes (or the timeout). */
static inline bool bgi_termesc_pending(const bgi_termesc *e) { return e->len > 0 || e->utf8_left > 0; }
/* The timeout passed: a lone ESC is Esc, an unfinished sequence gives its bytes. */
void bgi_termesc_flush(bgi_termesc *e, bgi_keyq *q);

#endif
