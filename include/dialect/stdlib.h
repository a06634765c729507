/*
 * dialect/stdlib.h - bgicc's <stdlib.h>: the C library's, then what Turbo
 * C's had besides (barebgi). Only bgicc puts this directory on the include
 * path; a program built with pkg-config gets the plain <stdlib.h>.
 *
 * max(a,b) and min(a,b): macros in C, as Turbo C's; in C++ Borland had
 * templates, here the standard library's std::max/std::min made visible
 * (so "using namespace std;" does not make them ambiguous).
 * random(num) and randomize() as graphics.h gives them.
 */
#include_next <stdlib.h>

#ifndef BAREBGI_DIALECT_STDLIB_H
#define BAREBGI_DIALECT_STDLIB_H

#include <turboc.h>

#ifdef __cplusplus
#include <algorithm>
using std::max;
using std::min;
#else
#ifndef max
#define max(a, b) (((a) > (b)) ? (a) : (b))
#endif
#ifndef min
#define min(a, b) (((a) < (b)) ? (a) : (b))
#endif
#endif

#ifndef BAREBGI_NO_TURBOC_RANDOM
#ifdef __cplusplus
extern "C" {
#endif
int bgi_random(int num);
void bgi_randomize(void);
#ifdef __cplusplus
}
#endif
#define random(num) bgi_random(num)
#define randomize() bgi_randomize()
#endif

#endif
