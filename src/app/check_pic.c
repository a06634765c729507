/*
 * check_pic.c - the picture of a check: the pixels around the shape,
 * zoomed so each is a square, coloured by what they are (right, a tie,
 * missing, extra, other drawing), over the ideal curve, and a legend.
 * Unzoomed, missing and extra pixels are drawn 3 pixels wide to be seen.
 */
#include <graphics.h>
#include <barebgi.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "app.h"
#include "check.h"

static const int mark_color[] = {
    [LAB_MARK_NONE] = BLACK,     [LAB_MARK_OK] = WHITE,          [LAB_MARK_TIE] = LIGHTGREEN,
    [LAB_MARK_MISSING] = LIGHTRED, [LAB_MARK_EXTRA] = YELLOW,     [LAB_MARK_OTHER] = DARKGRAY,
};

int check_picture(const struct lab_grade *g, const struct lab_result *ref, const char *title,
                  const char *path)
{
    use_memory_backend();
    int gd = DETECT, gm = 0;
    initgraph(&gd, &gm, "");
    if (graphresult() != grOk)
        return -1;
    int W = getmaxx() + 1, H = getmaxy() + 1;
    /* The first reason whole, wrapped (lab_wrap_cut), under the grid: as
     * many lines as it needs, then the counts and the legend. */
    const char *why = g->nreasons > 0 ? g->reasons[0] : "";
    int cols = W / 8 - 1, nlines = 0;
    for (const char *w = why; *w; nlines++) {
        int next;
        lab_wrap_cut(w, cols, &next);
        w += next;
    }
    int top = 16, bottom = H - 32 - 10 * nlines;
    int x0 = g->bbox[0] - 2, y0 = g->bbox[1] - 2, x1 = g->bbox[2] + 2, y1 = g->bbox[3] + 2;
    if (g->bbox[2] < g->bbox[0]) { /* nothing at all: the whole screen */
        x0 = 0;
        y0 = 0;
        x1 = g->w - 1;
        y1 = g->h - 1;
    }
    int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
    int z = W / bw < (bottom - top) / bh ? W / bw : (bottom - top) / bh;
    if (z > 24)
        z = 24;
    if (z < 1) { /* larger than the picture: show it unzoomed from its corner */
        z = 1;
    }
    int ox = (W - bw * z) / 2, oy = top + (bottom - top - bh * z) / 2;
    if (ox < 0)
        ox = 0;
    if (oy < top)
        oy = top;
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            int m = x >= 0 && y >= 0 && x < g->w && y < g->h ? g->map[y * g->w + x] : LAB_MARK_NONE;
            int sx = ox + (x - x0) * z, sy = oy + (y - y0) * z;
            if (sy > bottom || sx >= W)
                continue;
            if (z >= 4) {
                setcolor(z >= 8 ? DARKGRAY : BLACK);
                rectangle(sx, sy, sx + z, sy + z);
            }
            if (m == LAB_MARK_NONE)
                continue;
            setfillstyle(SOLID_FILL, mark_color[m]);
            if (z >= 3)
                bar(sx + 1, sy + 1, sx + z - 1, sy + z - 1);
            else if (m == LAB_MARK_MISSING || m == LAB_MARK_EXTRA)
                bar(sx - 1, sy - 1, sx + z, sy + z); /* a single pixel would not be seen */
            else
                bar(sx, sy, sx + z - 1, sy + z - 1);
            if (m == LAB_MARK_MISSING && z >= 6) { /* a cross: nothing is drawn here */
                setcolor(BLACK);
                line(sx + 2, sy + 2, sx + z - 2, sy + z - 2);
                line(sx + z - 2, sy + 2, sx + 2, sy + z - 2);
            }
        }
    /* The ideal curve through pixel centres. */
    setcolor(LIGHTCYAN);
    const struct lab_shape *s = &ref->ideal;
#define SX(px) (ox + (int)lround(((px) - x0 + 0.5) * z))
#define SY(py) (oy + (int)lround(((py) - y0 + 0.5) * z))
    if (s->kind == LAB_SHAPE_LINE)
        line(SX(s->x1), SY(s->y1), SX(s->x2), SY(s->y2));
    else if (s->kind == LAB_SHAPE_ELLIPSE && z * s->rx < 4000 && z * s->ry < 4000)
        ellipse(SX(s->cx), SY(s->cy), 0, 360, (int)lround(s->rx * z), (int)lround(s->ry * z));
#undef SX
#undef SY
    setfillstyle(SOLID_FILL, BLACK);
    bar(0, 0, W - 1, top - 2);
    bar(0, bottom + 1, W - 1, H - 1);
    setcolor(g->pass ? LIGHTGREEN : LIGHTRED);
    outtextxy(4, 4, title);
    char counts[200];
    snprintf(counts, sizeof counts, "%d drawn, %d missing, %d extra, %d ties, %d other; x %d..%d y %d..%d",
             g->drawn, g->missing, g->extra, g->ties, g->other, x0, x1, y0, y1);
    int row = 0;
    for (const char *w = why; *w; row++) {
        int next, n = lab_wrap_cut(w, cols, &next);
        lab_label(4, bottom + 4 + 10 * row, g->pass ? LIGHTGREEN : YELLOW, "%.*s", n, w);
        w += next;
    }
    setcolor(LIGHTGRAY);
    outtextxy(4, bottom + 6 + 10 * nlines, counts);
    static const char *const legend[] = { "right", "tie", "missing", "extra", "other drawing", "ideal" };
    static const int colors[] = { WHITE, LIGHTGREEN, LIGHTRED, YELLOW, DARKGRAY, LIGHTCYAN };
    int lx = 4;
    for (int i = 0; i < 6; i++) {
        setfillstyle(SOLID_FILL, colors[i]);
        bar(lx, bottom + 18 + 10 * nlines, lx + 8, bottom + 26 + 10 * nlines);
        setcolor(LIGHTGRAY);
        outtextxy(lx + 12, bottom + 18 + 10 * nlines, legend[i]);
        lx += 12 + textwidth(legend[i]) + 16;
    }
    int rc = bgi_snapshot(path);
    closegraph();
    return rc < 0 ? -1 : 0;
}
