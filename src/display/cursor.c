/* cursor.c - see cursor.h. */
#include "cursor.h"

/* A plain arrow: outline and fill, hot spot at the tip. */
const char *const bgi_cursor_shape[BGI_CURSOR_H] = {
    "X          ", "XX         ", "X.X        ", "X..X       ", "X...X      ", "X....X     ",
    "X.....X    ", "X......X   ", "X.......X  ", "X........X ", "X.....XXXXX", "X..X..X    ",
    "X.X X..X   ", "XX  X..X   ", "X    X..X  ", "      XX   ",
};
