/*
 * realstdin.h - which FILE is the program's own stdin. The text layer
 * replaces the stdio stream stdin in graphics (its reads run a line editor
 * over the key queue) while the input room's piped-stdin key source must
 * go on reading keys from the real one: both ask here, on the ground floor,
 * so that neither includes the other.
 */
#ifndef BAREBGI_REALSTDIN_H
#define BAREBGI_REALSTDIN_H

#include <stdio.h>

/* The program's own stdin: the one given to bgi_real_stdin_set while a
 * replacement is in place, else stdin. */
FILE *bgi_real_stdin(void);
/* f: stdin as it was before a replacement took its place; NULL when the
 * replacement is gone. */
void bgi_real_stdin_set(FILE *f);

#endif
