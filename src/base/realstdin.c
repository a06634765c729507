/* realstdin.c - see realstdin.h. */
#include "realstdin.h"

/* NULL: stdin is the program's own. */
static FILE *real_stdin;

FILE *bgi_real_stdin(void) { return real_stdin ? real_stdin : stdin; }

void bgi_real_stdin_set(FILE *f) { real_stdin = f; }
