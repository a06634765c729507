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

static void text_style(int color)
{
    setcolor(color);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, ui_scale());
    settextjustify(LEFT_TEXT, TOP_TEXT);
}

void ui_text(int x, int y, int color, const char *fmt, ...)
{
    char buf[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    int old = getcolor();
    text_style(color);
    outtextxy(x, y, buf);
    setcolor(old);
}

int ui_wrap(int x, int y, int right, int color, const char *text)
{
    int cols = (right - x) / U(8);
    if (cols < 8)
        cols = 8;
    char line[512];
    if (cols > (int)sizeof line - 1)
        cols = (int)sizeof line - 1;
    const char *s = text;
    while (*s) {
        int n = 0, last_space = -1;
        while (s[n] && s[n] != '\n' && n < cols) {
            if (s[n] == ' ')
                last_space = n;
            n++;
        }
        if (s[n] && s[n] != '\n' && s[n] != ' ' && last_space > 0)
            n = last_space; /* break at the last space; a longer word is broken */
        snprintf(line, sizeof line, "%.*s", n, s);
        ui_text(x, y, color, "%s", line);
        y += U(10);
        s += n;
        if (*s == '\n')
            s++;
        else
            while (*s == ' ')
                s++;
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
