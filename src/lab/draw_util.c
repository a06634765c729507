/* draw_util.c - small drawing helpers every scene uses. */
#include <graphics.h>
#include <stdlib.h>

#include "lab.h"
#include "views.h"

/* The zoom of the scene being drawn (lab_scene_fit); every scene starts
 * with lab_caption, which resets it to 1. */
static double scene_zoom = 1;

void lab_caption(const struct lab_module *m)
{
    scene_zoom = 1;
    char buf[160];
    snprintf(buf, sizeof buf, "Experiment %s: %s", m->number, m->title);
    /* The text scale of the views (lab_text_scale), so the bar is as high as
     * lab_frame's top says. */
    int s = lab_text_scale(getmaxx() + 1, getmaxy() + 1);
    setcolor(WHITE);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, s);
    settextjustify(LEFT_TEXT, TOP_TEXT);
    outtextxy(8 * s, 6 * s, buf);
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    setcolor(DARKGRAY);
    line(0, 18 * s, getmaxx(), 18 * s);
}

void lab_labelv(int x, int y, int color, const char *fmt, va_list ap)
{
    char small[256], *buf = small;
    va_list again;
    va_copy(again, ap);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    if (n >= (int)sizeof small) { /* longer: the whole of it, never cut */
        char *big = malloc((size_t)n + 1);
        if (big) {
            vsnprintf(big, (size_t)n + 1, fmt, again);
            buf = big;
        }
    }
    va_end(again);
    int old = getcolor();
    setcolor(color);
    outtextxy(x, y, buf);
    setcolor(old);
    if (buf != small)
        free(buf);
}

void lab_label(int x, int y, int color, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    lab_labelv(x, y, color, fmt, ap);
    va_end(ap);
}

void lab_axes(int ox, int oy)
{
    setcolor(DARKGRAY);
    setlinestyle(DOTTED_LINE, 0, NORM_WIDTH);
    line(0, oy, getmaxx(), oy);
    line(ox, 20, ox, getmaxy());
    setlinestyle(SOLID_LINE, 0, NORM_WIDTH);
    lab_label(getmaxx() - 10, oy + 4, DARKGRAY, "x");
    lab_label(ox + 4, 24, DARKGRAY, "y");
}

int lab_sx(int ox, double x)
{
    return lab_iround(ox + scene_zoom * x);
}

int lab_sy(int oy, double y)
{
    return lab_iround(oy - scene_zoom * y);
}

double lab_scene_fit(double xmin, double ymin, double xmax, double ymax, int l, int t, int r, int b,
                     double max_zoom, int *ox, int *oy)
{
    double w = xmax - xmin, h = ymax - ymin;
    if (!(w > 0))
        w = 1;
    if (!(h > 0))
        h = 1;
    double z = (r - l) / w < (b - t) / h ? (r - l) / w : (b - t) / h;
    if (z > max_zoom)
        z = max_zoom;
    if (z < 1e-3)
        z = 1e-3;
    scene_zoom = z;
    *ox = lab_iround((l + r) / 2.0 - z * (xmin + xmax) / 2);
    *oy = lab_iround((t + b) / 2.0 + z * (ymin + ymax) / 2);
    return z;
}

void lab_poly(int ox, int oy, int n, const double *xy, int color)
{
    if (n < 1)
        return;
    setcolor(color);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        line(lab_sx(ox, xy[2 * i]), lab_sy(oy, xy[2 * i + 1]), lab_sx(ox, xy[2 * j]),
             lab_sy(oy, xy[2 * j + 1]));
    }
}

void lab_screen_fit(struct lab_screen_map *m, double x0, double y0, double x1, double y1, int l, int t, int r,
                    int b, double max_zoom)
{
    double w = x1 - x0 > 1 ? x1 - x0 : 1, h = y1 - y0 > 1 ? y1 - y0 : 1;
    double z = (r - l) / w < (b - t) / h ? (r - l) / w : (b - t) / h;
    if (z > max_zoom)
        z = max_zoom;
    if (z < 1e-3)
        z = 1e-3;
    m->zoom = z;
    m->x0 = x0;
    m->y0 = y0;
    m->ox = (l + r) / 2.0 - z * w / 2;
    m->oy = (t + b) / 2.0 - z * h / 2;
}

int lab_mx(const struct lab_screen_map *m, double x)
{
    return lab_iround(m->ox + m->zoom * (x - m->x0));
}

int lab_my(const struct lab_screen_map *m, double y)
{
    return lab_iround(m->oy + m->zoom * (y - m->y0));
}

int lab_mlen(const struct lab_screen_map *m, double len)
{
    int v = lab_iround(m->zoom * len);
    return len > 0 && v < 1 ? 1 : v;
}
