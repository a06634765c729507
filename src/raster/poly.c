/*
 * poly.c - polygon fill: scanline with an edge table and an active edge list.
 *
 * Rule: pixel (x, y) is inside when the horizontal line through its centre
 * (x + 1/2, y + 1/2) crosses the polygon's edges an odd number of times at
 * or left of the centre (even-odd). Vertices are integers, so the centre
 * line never passes through a vertex and a horizontal edge is never crossed.
 *
 * Exactness: an edge crossing the centre line of row y at
 *     xi = xa + (2(y - ya) + 1) dx / (2 dy)
 * counts for every pixel x >= L = ceil(xi - 1/2), so all we need per edge and
 * row is the integer L = ceil(num / D) of
 *     num = 2 xa dy + (2(y - ya) + 1) dx - dy,   D = 2 dy,
 * carried from row to row as quotient and remainder; num steps by 2 dx per
 * row: no floating point, no drift, and the start state at the first visible
 * row is computed directly (128-bit when the numbers need it), so edges
 * reaching far above the clip cost nothing for their invisible part.
 *
 * Rows are walked in runs between events (an edge starting or ending), so
 * the per-row work is only stepping, ordering and the spans; the common run
 * of exactly two edges has a loop of its own.
 */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>

#include "rast_int.h"

typedef struct edge {
    int64_t x;            /* L on the current row */
    int64_t r;            /* num - x D, in (-D, 0] */
    int64_t xstep, rstep; /* 2 dx = xstep D + rstep, rstep in [0, D) */
    int64_t D;
    int y0, y1;           /* visible rows [y0, y1]: inside the clip, hence int */
} edge;

/* Polygons up to this many vertices keep their edges on the stack (3 KiB):
 * the usual fillpoly has a handful of points, and for those the allocator
 * and qsort calls were a visible share of the set-up. */
#define STACK_EDGES 32

/* Coordinates below this magnitude keep num (at most about 2^61, see
 * edge_init) in int64, so the start state needs no 128-bit division. */
#define SMALL_COORD ((int64_t)1 << 29)

BGI_INLINE int64_t fdiv64(int64_t n, int64_t d) /* d > 0 */
{
    int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}
BGI_INLINE int64_t cdiv64(int64_t n, int64_t d) /* d > 0 */
{
    int64_t q = n / d;
    return (n % d != 0 && n > 0) ? q + 1 : q;
}

/* Advances an edge by one row. Branch-free carry: steep and flat edges mix
 * unpredictably. */
BGI_INLINE void edge_step(edge *e)
{
    int64_t r = e->r + e->rstep, carry = r > 0;
    e->r = r - (e->D & -carry);
    e->x += e->xstep + carry;
}

static int cmp_y0(const void *a, const void *b)
{
    int x = ((const edge *)a)->y0, y = ((const edge *)b)->y0;
    return (x > y) - (x < y);
}

static int cmp_x(const void *a, const void *b)
{
    int64_t x = ((const edge *)a)->x, y = ((const edge *)b)->x;
    return (x > y) - (x < y);
}

/* The edge table by first row: a few edges are sorted faster by insertion
 * than by qsort's call overhead; many go to qsort (O(n log n) whatever the
 * order). */
static void sort_table(edge *e, size_t n)
{
    if (n > STACK_EDGES) {
        qsort(e, n, sizeof *e, cmp_y0);
        return;
    }
    for (size_t i = 1; i < n; i++) {
        if (e[i - 1].y0 <= e[i].y0)
            continue;
        edge v = e[i];
        size_t j = i;
        for (; j > 0 && e[j - 1].y0 > v.y0; j--)
            e[j] = e[j - 1];
        e[j] = v;
    }
}

/* Insertion sort: the active list is nearly sorted from the row before, so
 * this is linear for ordinary polygons. Crossing-heavy rows would make it
 * quadratic, so past a move budget it hands over to qsort. The active list
 * holds the edges themselves, not indices: stepping them is a sequential
 * walk, which matters once there are more edges than fit in cache. */
static void sort_active(edge *a, size_t n)
{
    size_t budget = 8 * n + 64;
    for (size_t i = 1; i < n; i++) {
        /* compare keys before copying whole edges: the usual row is already
         * in order, and a wide load right after the stepping loop's narrow
         * stores would stall on store forwarding */
        if (a[i - 1].x <= a[i].x)
            continue;
        edge v = a[i];
        size_t j = i;
        while (j > 0 && a[j - 1].x > v.x) {
            a[j] = a[j - 1];
            j--;
            if (--budget == 0) {
                a[j] = v;
                qsort(a, n, sizeof *a, cmp_x);
                return;
            }
        }
        a[j] = v;
    }
}

/* Sets up the edge (xa,ya)-(xb,yb) for the visible rows; false if it has none. */
static bool edge_init(edge *e, int64_t xa, int64_t ya, int64_t xb, int64_t yb, bgi_rect clip)
{
    if (ya == yb)
        return false; /* horizontal: never crossed by a centre line */
    if (ya > yb) {
        int64_t t = xa; xa = xb; xb = t;
        t = ya; ya = yb; yb = t;
    }
    /* rows whose centre y + 1/2 lies in [ya, yb) */
    int64_t y0 = bgi__max64(ya, clip.y0), y1 = bgi__min64(yb - 1, clip.y1);
    if (y0 > y1)
        return false;
    if (xa > clip.x1 && xb > clip.x1)
        return false; /* crossings right of the clip never count for a visible pixel */
    e->y0 = (int)y0;
    e->y1 = (int)y1;
    int64_t dx = xb - xa, dy = yb - ya; /* |.| <= 2^61: coordinates are clamped */
    e->D = 2 * dy;
    if (xa < clip.x0 && xb < clip.x0) {
        /* left of the clip: counts for every visible pixel; a constant L
         * is exact for the parity and keeps the numbers small */
        e->x = (int64_t)clip.x0 - 1;
        e->r = 0;
        e->xstep = e->rstep = 0;
        return true;
    }
    /* With |xa|, |ya|, |xb|, |yb| < 2^29: |dx|, |dy| < 2^30, y0 - ya <= dy,
     * so |2 xa dy| < 2^60, |(2(y0 - ya) + 1) dx| < 2^61 and |num| < 2^62. */
    if (bgi__abs64(xa) < SMALL_COORD && bgi__abs64(xb) < SMALL_COORD && bgi__abs64(ya) < SMALL_COORD &&
        bgi__abs64(yb) < SMALL_COORD) {
        int64_t num = 2 * xa * dy + (2 * (y0 - ya) + 1) * dx - dy;
        e->x = cdiv64(num, e->D);
        e->r = num - e->x * e->D;
    } else {
        bgi_i128 num = (bgi_i128)2 * xa * dy + (bgi_i128)(2 * (y0 - ya) + 1) * dx - dy;
        e->x = (int64_t)bgi__cdiv(num, e->D);
        e->r = (int64_t)(num - (bgi_i128)e->x * e->D);
    }
    /* 2 dx and D are at most 2^62 in magnitude: int64 always */
    e->xstep = fdiv64(2 * dx, e->D);
    e->rstep = 2 * dx - e->xstep * e->D;
    return true;
}

/* Damage box of the spans. It starts as INT_MAX/INT_MIN bounds rather than
 * an empty bgi_rect, so each span updates it with plain min/max and no
 * emptiness test. */
typedef struct box {
    int x0, x1, y0, y1;
} box;

BGI_INLINE void span(bgi_canvas *c, box *b, int64_t x0, int64_t x1, int y, const bgi_paint *p)
{
    bgi__span(c, (int)x0, (int)x1, y, p);
    b->x0 = x0 < b->x0 ? (int)x0 : b->x0;
    b->x1 = x1 > b->x1 ? (int)x1 : b->x1;
    b->y0 = y < b->y0 ? y : b->y0;
    b->y1 = y; /* rows only grow */
}

/* Rows [y, stop) with exactly two edges: no list to keep in order, the span
 * runs from the smaller L to the larger one (they may cross: self-
 * intersecting polygons). */
static void rows_pair(bgi_canvas *c, bgi_rect clip, edge *a, int y, int stop, const bgi_paint *p, box *b)
{
    edge e0 = a[0], e1 = a[1];
    for (; y < stop; y++) {
        int64_t lo = bgi__min64(e0.x, e1.x), hi = bgi__max64(e0.x, e1.x);
        int64_t x0 = bgi__max64(lo, clip.x0), x1 = bgi__min64(hi - 1, clip.x1);
        if (x0 <= x1)
            span(c, b, x0, x1, y, p);
        edge_step(&e0);
        edge_step(&e1);
    }
    a[0] = e0;
    a[1] = e1;
}

/* Rows [y, stop) with any number of edges. Crossings only matter as pixel
 * boundaries inside the clip, so L is clamped to [clip.x0, clip.x1 + 1]
 * (parity is unchanged for every visible pixel). Busy rows (many more
 * crossings than the clip is wide) toggle a parity byte per column instead
 * of sorting: O(active + width) per row whatever the polygon does. */
static void rows_any(bgi_canvas *c, bgi_rect clip, edge *act, size_t na, uint8_t *tog, size_t width, int y,
                     int stop, const bgi_paint *p, box *b)
{
    bool busy = tog && na > 64 && na > width / 4;
    for (; y < stop; y++) {
        if (busy) {
            for (size_t k = 0; k < na; k++) {
                int64_t L = bgi__min64(bgi__max64(act[k].x, clip.x0), (int64_t)clip.x1 + 1);
                tog[L - clip.x0] ^= 1;
            }
            int in = 0;
            int64_t start = 0;
            for (int64_t x = clip.x0; x <= (int64_t)clip.x1 + 1; x++) {
                uint8_t *t = &tog[x - clip.x0];
                if (!*t)
                    continue;
                *t = 0;
                in ^= 1;
                if (in)
                    start = x;
                else if (x > start)
                    span(c, b, start, x - 1, y, p);
            }
            if (in) /* partner dropped right of the clip */
                span(c, b, start, clip.x1, y, p);
        } else {
            sort_active(act, na);
            /* spans between pairs: pixels x with L_k <= x < L_k+1; an odd
             * count means the partner edge was dropped right of the clip */
            for (size_t k = 0; k < na; k += 2) {
                int64_t x0 = bgi__max64(act[k].x, clip.x0);
                int64_t x1 = k + 1 < na ? bgi__min64(act[k + 1].x - 1, clip.x1) : clip.x1;
                if (x0 <= x1)
                    span(c, b, x0, x1, y, p);
            }
        }
        for (size_t k = 0; k < na; k++)
            edge_step(&act[k]);
    }
}

int BGI_RFN(bgi_raster_fill_poly)(bgi_canvas *c, bgi_rect clip, const int64_t *xy, int n, const bgi_paint *p)
{
    clip = bgi__safe_clip(c, clip);
    if (n < 3 || bgi_rect_is_empty(clip))
        return 0;
    edge stack[2 * STACK_EDGES];
    edge *edges = stack;
    if (n > STACK_EDGES) {
        edges = malloc(2 * (size_t)n * sizeof *edges);
        if (!edges)
            return -ENOMEM;
    }
    edge *act = edges + n; /* the table is read front to back, the active list is its own */
    size_t ne = 0;
    for (int i = 0; i < n; i++) {
        int j = i + 1 == n ? 0 : i + 1;
        ne += edge_init(&edges[ne], bgi__clampc(xy[2 * i]), bgi__clampc(xy[2 * i + 1]), bgi__clampc(xy[2 * j]),
                        bgi__clampc(xy[2 * j + 1]), clip);
    }
    sort_table(edges, ne);
    /* parity row for busy rows; optional (without it we sort) */
    size_t width = (size_t)(clip.x1 - clip.x0) + 2;
    uint8_t *tog = ne > 64 ? calloc(width, 1) : NULL;

    box bb = { INT_MAX, INT_MIN, INT_MAX, INT_MIN };
    size_t na = 0, next = 0;
    int y = 0;
    while (next < ne || na > 0) {
        if (na == 0)
            y = edges[next].y0; /* skip empty rows at once */
        /* activate edges starting on this row (their state is already for row y0) */
        while (next < ne && edges[next].y0 == y)
            act[na++] = edges[next++];
        /* the active set is fixed until the next edge starts or one ends */
        int stop = next < ne ? edges[next].y0 : INT_MAX;
        for (size_t k = 0; k < na; k++)
            stop = act[k].y1 < stop ? act[k].y1 + 1 : stop; /* y1 < canvas height: no overflow */
        if (na == 2)
            rows_pair(c, clip, act, y, stop, p, &bb);
        else
            rows_any(c, clip, act, na, tog, width, y, stop, p, &bb);
        y = stop;
        /* drop the edges that ended (stepped once past their end, unused),
         * keeping the others in order */
        size_t w = 0;
        for (size_t k = 0; k < na; k++)
            if (act[k].y1 >= y) {
                if (w != k)
                    act[w] = act[k];
                w++;
            }
        na = w;
    }
    if (edges != stack)
        free(edges);
    free(tog);
    if (bb.x0 <= bb.x1)
        bgi__damage(c, (bgi_rect){ bb.x0, bb.y0, bb.x1, bb.y1 });
    return 0;
}
