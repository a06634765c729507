/*
 * turboc.h - what Turbo C / Borland C++ gave every program and glibc does
 * not (barebgi). graphics.h, conio.h, dos.h and the Turbo C++ headers
 * (iostream.h, bios.h, ...) include it; bgicc also includes it first in
 * every program, so that old code gets it without naming any header.
 *
 *  - far, near, huge (and _far, _near, _huge): memory-model keywords of
 *    16-bit DOS; one flat address space here, so they mean nothing. Only
 *    with BAREBGI_TURBOC defined (bgicc defines it; by hand:
 *    -DBAREBGI_TURBOC): today's programs use these words as names (the
 *    near and far planes of a 3D view, a huge[] array).
 *  - itoa, ltoa, ultoa, strupr, strlwr, strrev, stricmp, strcmpi,
 *    strnicmp, strncmpi (Turbo C's <stdlib.h> and <string.h>). None of
 *    them is a glibc or POSIX name. Define BAREBGI_NO_TURBOC_STRING to
 *    declare none (a program that defines its own itoa with another
 *    signature).
 *  - void main(): C++ rejects it ("'::main' must return 'int'") and in C
 *    its exit status is garbage. With BAREBGI_VOID_MAIN defined (bgicc
 *    defines it when the program's main is void) main is renamed
 *    bgi_void_main and the library's own main calls it and returns 0.
 *    int main is never renamed.
 *
 * Turbo C's max() and min() macros came from <stdlib.h>; bgicc's dialect
 * directory gives them (see dialect/stdlib.h), never this header: lab
 * programs written for gcc often define functions of those names.
 */
#ifndef BAREBGI_TURBOC_H
#define BAREBGI_TURBOC_H

#include <stddef.h>

#ifdef BAREBGI_TURBOC
#ifndef far
#define far
#endif
#ifndef near
#define near
#endif
#ifndef huge
#define huge
#endif
#ifndef _far
#define _far
#endif
#ifndef _near
#define _near
#endif
#ifndef _huge
#define _huge
#endif
#endif

#ifndef BAREBGI_NO_TURBOC_STRING
#ifdef __cplusplus
extern "C" {
#endif
/* itoa, ltoa, ultoa - value in radix 2..36 into string (digits a..z
 * lower case); a negative value has a '-' only in radix 10 (other radixes
 * show the two's complement, as Borland's). Radix out of range: "" . */
char *itoa(int value, char *string, int radix);
char *ltoa(long value, char *string, int radix);
char *ultoa(unsigned long value, char *string, int radix);
/* strupr, strlwr, strrev - in place; return s. */
char *strupr(char *s);
char *strlwr(char *s);
char *strrev(char *s);
/* stricmp/strcmpi, strnicmp/strncmpi - compare ignoring ASCII case. */
int stricmp(const char *s1, const char *s2);
int strcmpi(const char *s1, const char *s2);
int strnicmp(const char *s1, const char *s2, size_t maxlen);
int strncmpi(const char *s1, const char *s2, size_t maxlen);
#ifdef __cplusplus
}
#endif
#endif

#if defined(BAREBGI_VOID_MAIN) && !defined(main)
#define main bgi_void_main
#endif

#endif
