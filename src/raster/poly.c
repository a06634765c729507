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
 * row is the integer L, carried from row to row as quotient and remainder of
 *     (2 xa dy + (2(y - ya) + 1) dx - dy) / (2 dy)
 * which steps by 2 dx per row: no floating point, no drift, and the start
 * state at the first visible row is computed directly (128-bit), so edges
 * reaching far above the clip cost nothing for their invisible part.
 */
#include <errno.h>
#include <stdlib.h>

#include "rast_int.h"

typedef struct edge {
    int64_t key;            /* L on the current row (active list only) */
    int64_t y0, y1;         /* visible rows [y0, y1] */
    int64_t q, r;           /* L numerator state: floor quotient, remainder in [0, D) */
    int64_t qstep, rstep, D;
} edge;

/* Sort records carry their key, so qsort needs no context. */
typedef struct keyed {
    int64_t key;
    uint32_t idx;
} keyed;

static int cmp_keyed(const void *a, const void *b)
{
    int64_t x = ((const keyed *)a)->key, y = ((const keyed *)b)->key;
    return (x > y) - (x < y);
}

static int cmp_edge(const void *a, const void *b)
{
    int64_t x = ((const edge *)a)->key, y = ((const edge *)b)->key;
    return (x > y) - (x < y);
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
        if (a[i - 1].key <= a[i].key)
            continue;
        edge v = a[i];
        size_t j = i;
        while (j > 0 && a[j - 1].key > v.key) {
            a[j] = a[j - 1];
            j--;
            if (--budget == 0) {
                a[j] = v;
                qsort(a, n, sizeof *a, cmp_edge);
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
    e->y0 = bgi__max64(ya, clip.y0);
    e->y1 = bgi__min64(yb - 1, clip.y1);
    if (e->y0 > e->y1)
        return false;
    if (xa > clip.x1 && xb > clip.x1)
        return false; /* crossings right of the clip never count for a visible pixel */
    int64_t dx = xb - xa, dy = yb - ya;
    e->D = 2 * dy;
    if (xa < clip.x0 && xb < clip.x0) {
        /* left of the clip: counts for every visible pixel; a constant L
         * is exact for the parity and keeps the numbers small */
        e->q = (int64_t)clip.x0 - 1;
        e->r = 0;
        e->qstep = e->rstep = 0;
        return true;
    }
    bgi_i128 num = (bgi_i128)2 * xa * dy + (bgi_i128)(2 * (e->y0 - ya) + 1) * dx - dy;
    e->q = (int64_t)bgi__fdiv(num, e->D);
    e->r = (int64_t)(num - (bgi_i128)e->q * e->D);
    e->qstep = (int64_t)bgi__fdiv((bgi_i128)2 * dx, e->D);
    e->rstep = 2 * dx - e->qstep * e->D;
    return true;
}

int BGI_RFN(bgi_raster_fill_poly)(bgi_canvas *c, bgi_rect clip, const int64_t *xy, int n, const bgi_paint *p)
{
    clip = bgi__safe_clip(c, clip);
    if (n < 3 || bgi_rect_is_empty(clip))
        return 0;
    edge *edges = malloc((size_t)n * sizeof *edges);
    keyed *order = malloc((size_t)n * sizeof *order);
    edge *act = malloc((size_t)n * sizeof *act);
    if (!edges || !order || !act) {
        free(edges);
        free(order);
        free(act);
        return -ENOMEM;
    }
    size_t ne = 0;
    for (int i = 0; i < n; i++) {
        int j = i + 1 == n ? 0 : i + 1;
        if (edge_init(&edges[ne], bgi__clampc(xy[2 * i]), bgi__clampc(xy[2 * i + 1]), bgi__clampc(xy[2 * j]),
                      bgi__clampc(xy[2 * j + 1]), clip)) {
            order[ne].key = edges[ne].y0;
            order[ne].idx = (uint32_t)ne;
            ne++;
        }
    }
    qsort(order, ne, sizeof *order, cmp_keyed);
    /* parity row for busy rows; optional (without it we sort) */
    size_t width = (size_t)(clip.x1 - clip.x0) + 2;
    uint8_t *tog = ne > 64 ? calloc(width, 1) : NULL;

    bgi_rect bb = bgi_rect_empty();
    size_t na = 0, next = 0;
    int64_t y = ne ? order[0].key : 0;
    while (next < ne || na > 0) {
        if (na == 0 && order[next].key > y)
            y = order[next].key; /* skip empty rows at once */
        /* activate edges starting on this row (their state is already for row y0) */
        while (next < ne && order[next].key == y) {
            act[na] = edges[order[next].idx];
            act[na].key = act[na].q + (act[na].r != 0);
            na++;
            next++;
        }
        /* Crossings only matter as pixel boundaries inside the clip, so L is
         * clamped to [clip.x0, clip.x1 + 1] (parity is unchanged for every
         * visible pixel). Busy rows (many more crossings than the clip is
         * wide) toggle a parity byte per column instead of sorting:
         * O(active + width) per row whatever the polygon does. */
        if (tog && na > 64 && na > width / 4) {
            for (size_t k = 0; k < na; k++) {
                int64_t L = bgi__min64(bgi__max64(act[k].key, clip.x0), (int64_t)clip.x1 + 1);
                tog[L - clip.x0] ^= 1;
            }
            int in = 0;
            int64_t start = 0;
            for (int64_t x = clip.x0; x <= (int64_t)clip.x1 + 1; x++) {
                uint8_t *b = &tog[x - clip.x0];
                if (!*b)
                    continue;
                *b = 0;
                in ^= 1;
                if (in) {
                    start = x;
                } else if (x > start) {
                    bgi__span(c, (int)start, (int)x - 1, (int)y, p);
                    bgi__bbox_add(&bb, (int)start, (int)y, (int)x - 1, (int)y);
                }
            }
            if (in) { /* partner dropped right of the clip */
                bgi__span(c, (int)start, clip.x1, (int)y, p);
                bgi__bbox_add(&bb, (int)start, (int)y, clip.x1, (int)y);
            }
        } else {
            sort_active(act, na);
            /* spans between pairs: pixels x with L_k <= x < L_k+1; an odd
             * count means the partner edge was dropped right of the clip */
            for (size_t k = 0; k < na; k += 2) {
                int64_t x0 = bgi__max64(act[k].key, clip.x0);
                int64_t x1 = k + 1 < na ? bgi__min64(act[k + 1].key - 1, clip.x1) : clip.x1;
                if (x0 <= x1) {
                    bgi__span(c, (int)x0, (int)x1, (int)y, p);
                    bgi__bbox_add(&bb, (int)x0, (int)y, (int)x1, (int)y);
                }
            }
        }
        /* step to the next row: drop finished edges, advance the others */
        size_t w = 0;
        for (size_t k = 0; k < na; k++) {
            edge *e = &act[k];
            if (e->y1 <= y)
                continue;
            /* branch-free carry: steep and flat edges mix unpredictably */
            int64_t r = e->r + e->rstep, carry = r >= e->D;
            e->r = r - (e->D & -carry);
            e->q += e->qstep + carry;
            e->key = e->q + (e->r != 0);
            if (w != k)
                act[w] = *e;
            w++;
        }
        na = w;
        y++;
    }
    free(edges);
    free(order);
    free(act);
    free(tog);
    bgi__damage(c, bb);
    return 0;
}
