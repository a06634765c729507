/* algo.h - helpers the raster modules share (symmetry plotting, parameter tables). */
#ifndef BAREBGI_LAB_ALGO_H
#define BAREBGI_LAB_ALGO_H

#include "lab.h"

/* The eight points (xc +- x, yc +- y) and (xc +- y, yc +- x): a circle's
 * symmetry, so one octant's computation gives the whole circle. */
void lab_plot8(struct lab_pixels *px, int xc, int yc, int x, int y, int step, int color);
/* lab_next_octant - a circle trace's "next pixel" cell: "(x,y)", or "- (x > y)"
 * when that pixel is past the 45 degree line (the octant ends; the mirror
 * octant has it). Returns buf. */
const char *lab_next_octant(char *buf, size_t len, int x, int y);
/* The four points (xc +- x, yc +- y): an ellipse's symmetry. */
void lab_plot4(struct lab_pixels *px, int xc, int yc, int x, int y, int step, int color);

/* lab_ellipse_degenerate - rx or ry is 0: the ellipse is a segment along
 * the other axis; plots and traces it and returns 1. Otherwise returns 0. */
int lab_ellipse_degenerate(struct lab_result *r, int xc, int yc, int rx, int ry, int color);

/* Shared parameter tables (end points of a line; centre and radius). */
#define LAB_LINE_PARAMS(X1, Y1, X2, Y2)                                   \
    { "x1", LAB_INT, -10000, 10000, X1, NULL, "start point x", 0, 0 },   \
    { "y1", LAB_INT, -10000, 10000, Y1, NULL, "start point y", 0, 0 },   \
    { "x2", LAB_INT, -10000, 10000, X2, NULL, "end point x", 0, 0 },     \
    { "y2", LAB_INT, -10000, 10000, Y2, NULL, "end point y", 0, 0 }
#define LAB_CIRCLE_PARAMS(XC, YC, R)                                              \
    { "xc", LAB_INT, -10000, 10000, XC, NULL, "centre x (h in the manual)", 0, 0 }, \
    { "yc", LAB_INT, -10000, 10000, YC, NULL, "centre y (k in the manual)", 0, 0 }, \
    { "r", LAB_INT, 0, 2000, R, NULL, "radius", 0, 0 }

#endif
