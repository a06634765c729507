/*
 * seed_fill.c - Experiment 13 (seed fills): flood fill and boundary fill,
 * 4- and 8-connected, on a small grid a student can follow pixel by pixel.
 *
 * boundary fill: from the seed, paint every pixel that is neither the
 *   boundary colour nor already painted, and continue to its neighbours.
 * flood fill: paint every pixel that has the seed's original colour, and
 *   continue to its neighbours (the region is defined by its colour).
 * 4-connected: neighbours right, left, up, down; 8-connected adds the
 * diagonals, and so leaks through a boundary drawn as an 8-connected line.
 * The textbook writes both recursively; here the recursion is an explicit
 * stack (the same order: the last neighbour pushed is visited first), so a
 * large region cannot overflow the C stack.
 */
#include <stdlib.h>
#include <string.h>

#include "lab.h"
#include "views.h"

/* The island is magenta, apart from the views' red step marker. */
enum { BG = 0, BORDER = 15, ISLAND = 13, FILL = 10 };
enum { MAXW = 64, MAXH = 48 };

static const struct lab_param params[] = {
    { "method", LAB_CHOICE, 0, 0, "boundary", "boundary|flood", "boundary fill or flood fill", 0, 0 },
    { "connect", LAB_CHOICE, 0, 0, "4", "4|8", "neighbours: 4 or 8", 0, 0 },
    { "points", LAB_POINTS, 0, 63, "2,2 17,2 17,7 10,13 2,10", NULL,
      "the boundary polygon, drawn with 8-connected lines", 3, LAB_MAX_POINTS },
    { "seedx", LAB_INT, 0, 63, "6", NULL, "seed pixel x", 0, 0 },
    { "seedy", LAB_INT, 0, 47, "6", NULL, "seed pixel y", 0, 0 },
    { "island", LAB_CHOICE, 0, 0, "yes", "yes|no",
      "a 2x2 block of another colour inside: flood fill leaves it, boundary fill paints it", 0, 0 },
    { "width", LAB_INT, 4, MAXW, "22", NULL, "grid width", 0, 0 },
    { "height", LAB_INT, 4, MAXH, "16", NULL, "grid height", 0, 0 },
};

/* An 8-connected line between two pixels, the very pixels graphics.h's
 * line() draws (src/raster/line.c): along the major axis u, oriented so
 * that u grows, the minor coordinate is the ideal one rounded to nearest,
 * ties toward larger v. A student's program draws its boundary with
 * line(), so the region to fill is the same as here. */
static void border_line(unsigned char *g, int w, int h, int x0, int y0, int x1, int y1)
{
    int xmajor = abs(x1 - x0) >= abs(y1 - y0);
    int u0 = xmajor ? x0 : y0, v0 = xmajor ? y0 : x0, u1 = xmajor ? x1 : y1, v1 = xmajor ? y1 : x1;
    if (u0 > u1) {
        int tu = u0, tv = v0;
        u0 = u1, v0 = v1, u1 = tu, v1 = tv;
    }
    long du = u1 - u0, dv = labs((long)v1 - v0), sv = v1 < v0 ? -1 : 1;
    for (long t = 0; t <= du; t++) {
        long m = du ? (2 * t * dv + du - (sv < 0)) / (2 * du) : 0;
        int u = (int)(u0 + t), v = (int)(v0 + sv * m);
        int x = xmajor ? u : v, y = xmajor ? v : u;
        if (x >= 0 && x < w && y >= 0 && y < h)
            g[y * w + x] = BORDER;
    }
}

static int compute(const struct lab_args *a, struct lab_result *r)
{
    int w = lab_int(a, "width"), h = lab_int(a, "height");
    int sx = lab_int(a, "seedx"), sy = lab_int(a, "seedy");
    int boundary = lab_choice(a, "method") == 0, eight = lab_choice(a, "connect") == 1;
    if (sx >= w || sy >= h)
        return lab_fail(r, "the seed (%d,%d) is outside the %dx%d grid", sx, sy, w, h);
    unsigned char *g = calloc((size_t)w * h, 1);
    int *stack = malloc(sizeof(int) * (size_t)w * h * 8 + sizeof(int));
    if (!g || !stack) {
        free(g);
        free(stack);
        return lab_fail(r, "out of memory");
    }
    const double *xy;
    int n = lab_points(a, "points", &xy);
    for (int i = 0; i < n; i++) {
        int j = (i + 1) % n;
        border_line(g, w, h, lab_iround(xy[2 * i]), lab_iround(xy[2 * i + 1]), lab_iround(xy[2 * j]),
                    lab_iround(xy[2 * j + 1]));
    }
    if (lab_choice(a, "island") == 0)
        for (int y = sy + 1; y <= sy + 2 && y < h; y++)
            for (int x = sx + 2; x <= sx + 3 && x < w; x++)
                if (g[y * w + x] == BG)
                    g[y * w + x] = ISLAND;
    /* Step 0: the picture before filling; the grid view shows the whole canvas. */
    struct lab_trace *t = &r->trace;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            if (g[y * w + x] != BG)
                lab_plot(&r->pixels, x, y, 0, g[y * w + x]);
    r->extent_set = 1;
    r->extent_x0 = r->extent_y0 = 0;
    r->extent_x1 = w - 1;
    r->extent_y1 = h - 1;
    unsigned char old = g[sy * w + sx];
    lab_trace_note(t, "%s fill, %s-connected, seed (%d,%d) of colour %d; boundary colour %d (white), fill "
                   "colour %d (green)%s",
                   boundary ? "boundary" : "flood", eight ? "8" : "4", sx, sy, old, BORDER, FILL,
                   lab_choice(a, "island") == 0 ? "; the island is colour 13 (magenta)" : "");
    lab_trace_header(t, "k|x|y|stack");
    lab_trace_row(t, "0|-|-|boundary drawn");
    static const int nb[8][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 }, { 1, 1 }, { -1, 1 }, { -1, -1 }, { 1, -1 } };
    int nn = eight ? 8 : 4;
    int top = 0, k = 1;
    stack[top++] = sy * w + sx;
    if (boundary ? old == BORDER : old == FILL)
        top = 0, lab_trace_note(t, "the seed is on the boundary (or already filled): nothing to do");
    while (top > 0) {
        int p = stack[--top];
        int x = p % w, y = p / w;
        unsigned char c = g[p];
        int paint = boundary ? (c != BORDER && c != FILL) : (c == old);
        if (!paint)
            continue;
        g[p] = FILL;
        lab_plot(&r->pixels, x, y, k, FILL);
        lab_trace_row(t, "%d|%d|%d|%d", k, x, y, top);
        k++;
        /* Push in reverse so that the first neighbour is visited first, as
         * the recursive version would. */
        for (int i = nn - 1; i >= 0; i--) {
            int qx = x + nb[i][0], qy = y + nb[i][1];
            if (qx < 0 || qy < 0 || qx >= w || qy >= h)
                continue;
            stack[top++] = qy * w + qx;
        }
    }
    lab_trace_note(t, "%d pixels filled", k - 1);
    free(g);
    free(stack);
    return 0;
}

static const struct lab_qa pre[] = {
    { "What is the difference between flood fill and boundary fill?",
      "Boundary fill stops at pixels of one boundary colour and paints everything else it reaches; "
      "flood fill replaces only pixels of the seed's old colour, so regions may be bounded by "
      "several colours and other-coloured areas inside are left alone." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "Why does an 8-connected fill leak out of some shapes?",
      "A diagonal boundary line drawn one pixel per step has gaps between its pixels that a "
      "diagonal move can pass; 8-connected fills need a 4-connected boundary." },
    { NULL, NULL }
};

const struct lab_module lab_module_seed_fill = {
    .name = "seed-fill",
    .number = "13.1",
    .title = "Flood fill and boundary fill",
    .aim = "Fill a region from a seed pixel, by boundary colour or by old colour, 4- or 8-connected.",
    .method = "fill(x, y): if the pixel may be painted (boundary: not boundary and not filled; flood: "
              "of the old colour) paint it and fill its 4 (or 8) neighbours. Here with a stack.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = lab_draw_raster,
};
