/*
 * cursor.h - the mouse cursor's shape. The display draws it over what it
 * sends to the device (never into the canvas, see convert.h's
 * bgi_convert_cursor); the input room only says where it is and whether it
 * is shown (input.h's bgi_input_cursor), so the shape lives with the display.
 */
#ifndef BAREBGI_CURSOR_H
#define BAREBGI_CURSOR_H

/* Rows of BGI_CURSOR_W characters: 'X' black outline, '.' white,
 * ' ' transparent; the hot spot is at (0,0). */
#define BGI_CURSOR_W 11
#define BGI_CURSOR_H 16
extern const char *const bgi_cursor_shape[BGI_CURSOR_H];

#endif
