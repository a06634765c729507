/*
 * ui.h - bgilab's own screens (menu, forms, help, footers) for the screen
 * they get: a 640x480 page as Borland's, or the display's whole panel in
 * the kiosk. Sizes are those of the 640x480 layout times ui_scale() (the
 * views' lab_text_scale), so the 8x8 text is 16 pixels tall or more
 * whenever the screen has room for it; lab_caption is drawn at that scale.
 */
#ifndef BGILAB_UI_H
#define BGILAB_UI_H

#include "lab.h"

/* ui_scale - the layout's scale: lab_text_scale of the screen (>= 1). */
int ui_scale(void);
#define U(n) ((n) * ui_scale())

/* ui_text - text at (x, y) in colour, 8x8 font at ui_scale(), printf-style. */
void ui_text(int x, int y, int color, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* ui_wrap - text word-wrapped between x and right, from y, lines U(10) apart,
 * never cut: a word longer than a line is broken. Returns the next y. */
int ui_wrap(int x, int y, int right, int color, const char *text);
/* ui_footer - the key help bar at the bottom (lab_frame's), over the whole screen. */
void ui_footer(const char *text);
int ui_footer_height(void);

#endif
