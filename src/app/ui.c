/* ui.c - the scaled layout of bgilab's own screens (see ui.h). */
#include <graphics.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "ui.h"
#include "views.h"

int ui_scale(void)
{
    return lab_text_scale(getmaxx() + 1, getmaxy() + 1); /* the views' scale, too */
}

void ui_text(int x, int y, int color, const char *fmt, ...)
{
    settextstyle(DEFAULT_FONT, HORIZ_DIR, ui_scale());
    settextjustify(LEFT_TEXT, TOP_TEXT);
    va_list ap;
    va_start(ap, fmt);
    lab_labelv(x, y, color, fmt, ap);
    va_end(ap);
}

int ui_wrap(int x, int y, int right, int color, const char *text)
{
    int cols = (right - x) / U(8);
    if (cols < 8)
        cols = 8;
    for (const char *s = text; *s;) {
        int next, n = lab_wrap_cut(s, cols, &next);
        ui_text(x, y, color, "%.*s", n, s);
        y += U(10);
        s += next;
    }
    return y;
}

int ui_footer_height(void)
{
    struct lab_frame f;
    lab_frame_current(&f);
    return f.footer_h;
}

/* The footer bar: lab_frame's bottom rows, which no view draws into. */
void ui_footer(const char *text)
{
    struct lab_frame f;
    lab_frame_current(&f);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    setfillstyle(SOLID_FILL, BLUE);
    bar(0, f.bottom, getmaxx(), getmaxy());
    ui_text(4 * f.scale, f.bottom + 2 * f.scale, WHITE, "%s", text);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
}
