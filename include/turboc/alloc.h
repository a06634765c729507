/*
 * alloc.h - Turbo C's <alloc.h> (barebgi): malloc, calloc, realloc, free
 * (the C library's) and the far-heap calls of 16-bit DOS, which are the
 * same heap here. coreleft() has no meaning on Linux: it gives the memory
 * the system reports free, clamped to what an unsigned long holds.
 */
#ifndef BAREBGI_ALLOC_H
#define BAREBGI_ALLOC_H

#include <stdlib.h>
#include <turboc.h>

#define farmalloc(n) malloc(n)
#define farcalloc(n, size) calloc((n), (size))
#define farrealloc(p, n) realloc((p), (n))
#define farfree(p) free(p)

#ifdef __cplusplus
extern "C" {
#endif
unsigned long coreleft(void);
#define farcoreleft() coreleft()
#ifdef __cplusplus
}
#endif

#endif
