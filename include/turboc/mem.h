/*
 * mem.h - Turbo C's <mem.h> (barebgi): memcpy, memset, memcmp, memmove,
 * memchr (the C library's <string.h>) and Borland's setmem and movmem
 * (argument orders of their own). movedata and the segment macros are not
 * given: they copied to and from segments such as video memory (0xA000),
 * which no program can reach here.
 */
#ifndef BAREBGI_MEM_H
#define BAREBGI_MEM_H

#include <string.h>
#include <turboc.h>

#define setmem(dest, length, value) ((void)memset((dest), (value), (length)))
#define movmem(src, dest, length) ((void)memmove((dest), (src), (length)))

#endif
