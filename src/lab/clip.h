/* clip.h - what the clipping experiments leave in lab_result.data. */
#ifndef BAREBGI_LAB_CLIP_H
#define BAREBGI_LAB_CLIP_H

#include "lab.h"

/* Shared: a window xmin..xmax, ymin..ymax (mathematical axes, y up). */
#define LAB_WINDOW_PARAMS(XMIN, YMIN, XMAX, YMAX)                                   \
    { "xmin", LAB_INT, -1000, 1000, XMIN, NULL, "clip window left", 0, 0 },        \
    { "ymin", LAB_INT, -1000, 1000, YMIN, NULL, "clip window bottom", 0, 0 },      \
    { "xmax", LAB_INT, -1000, 1000, XMAX, NULL, "clip window right", 0, 0 },       \
    { "ymax", LAB_INT, -1000, 1000, YMAX, NULL, "clip window top", 0, 0 }

/* One step of a line clipper, for its step view. */
struct lab_clip_iter {
    double x1, y1, x2, y2; /* Cohen-Sutherland: the end points at the start of the iteration */
    int code1, code2;
    int moved;             /* 1: P1 moved to (ix, iy), 2: P2, 0: accepted or rejected */
    double ix, iy;
    int edge;              /* the window edge of this step: 0 left, 1 right, 2 bottom, 3 top, -1 none */
    double u, u1, u2;      /* Liang-Barsky: q/p of this edge, u1 and u2 after it */
};

struct lab_clip_line {
    double xmin, ymin, xmax, ymax;
    int niter;
    struct lab_clip_iter it[8];
    double x1, y1, x2, y2;     /* the line */
    int accepted;              /* some part is visible */
    double cx1, cy1, cx2, cy2; /* the visible part */
    double u1, u2;             /* Liang-Barsky parameters of the visible part */
};

struct lab_clip_poly {
    double xmin, ymin, xmax, ymax;
    int n, nout;
    double in[2 * LAB_MAX_POINTS];
    double out[4 * LAB_MAX_POINTS + 8]; /* clipping a convex window adds at most one vertex per edge */
    int nstages, nstage[4];             /* the polygon after each window edge (step view) */
    double stage[4][4 * LAB_MAX_POINTS + 8];
};

/* Reads and checks the window parameters (xmin < xmax, ymin < ymax). */
int lab_window(const struct lab_args *a, struct lab_result *r, double *xmin, double *ymin, double *xmax,
               double *ymax);
/* Draws the window (and returns the mapping origin used by the scenes). */
void lab_draw_window(double xmin, double ymin, double xmax, double ymax, int ox, int oy);
/* lab_clip_scene - the scene area of step k of a clipping step view
 * (lab_step_area), zoomed so the world box (the window and the shape, plus
 * room for the region codes) fits it; sets *ox, *oy. Draws the caption. */
void lab_clip_scene(const struct lab_module *m, const struct lab_result *r, int k, const char *legend,
                    double xmin, double ymin, double xmax, double ymax, int *ox, int *oy);
/* lab_clip_line_scene - the same for a line clipper: the window and both end points. */
void lab_clip_line_scene(const struct lab_module *m, const struct lab_result *r, int k, const char *legend,
                         const struct lab_clip_line *c, int *ox, int *oy);
/* lab_draw_window_edge - window edge e (0 left, 1 right, 2 bottom, 3 top) in colour, thick. */
void lab_draw_window_edge(double xmin, double ymin, double xmax, double ymax, int ox, int oy, int e,
                          int color);

#endif
