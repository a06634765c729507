/* canvas.h - the lab tests' memory-backend canvas of a given size. */
#ifndef LAB_TEST_CANVAS_H
#define LAB_TEST_CANVAS_H

#include <graphics.h>
#include <stdio.h>
#include <stdlib.h>

#include "check.h"

/* Opens the memory backend at w x h ("WxH" into size, also BGI_SIZE). */
static inline void open_canvas_at(int w, int h, char *size, size_t len)
{
    snprintf(size, len, "%dx%d", w, h);
    setenv("BGI_SIZE", size, 1);
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    CHECK(graphresult() == grOk);
    CHECK(getmaxx() + 1 == w && getmaxy() + 1 == h);
}

#endif
