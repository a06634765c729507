/*
 * grade.h - a student's picture against the reference algorithm's pixels
 * (bgilab check). Pure C, no graphics: the picture is a struct lab_image
 * (the program's snapshot), the reference a computed struct lab_result.
 *
 * What is graded: the pixels of the colour the program drew the shape in
 * (the commonest colour on and next to the reference pixels), in the
 * connected pieces that touch the reference. Other drawing (prompts, axes,
 * labels in another colour or away from the shape) is counted and reported,
 * never graded, so a program that prints its inputs or writes a title is
 * judged on its shape alone.
 *
 * A pixel the program chose instead of the reference's is accepted when
 * both lie within half a pixel of the ideal curve, next to each other: an
 * exact tie (x.5) that float rounding may break either way. Everything else
 * that differs is a missing or an extra pixel, and the verdict fails.
 *
 * A fill is graded by its pixel centres: every centre inside the polygon
 * filled, none outside. A centre exactly on an edge may go either way (a
 * tie), and an interior pixel that an outline drawn afterwards in another
 * colour covers is not missing.
 *
 * Curves whose pixels depend on the program's own step (the DDA and polar
 * circles, a transformed line) are graded by properties instead
 * (lab_grade_props): every pixel within a tolerance of the ideal curve, the
 * whole curve covered with no gaps, one 8-connected piece, and for a circle
 * symmetric about its centre.
 */
#ifndef BAREBGI_LAB_GRADE_H
#define BAREBGI_LAB_GRADE_H

#include "lab.h"
#include "extras/image.h"

#define LAB_GRADE_REASONS 8

/* Where a pixel stands against the reference (lab_grade's map, for pictures). */
enum lab_mark { LAB_MARK_NONE, LAB_MARK_OK, LAB_MARK_TIE, LAB_MARK_MISSING, LAB_MARK_EXTRA,
                LAB_MARK_OTHER };

struct lab_grade {
    int pass;
    int ref_pixels;   /* distinct reference pixels (inside the picture) */
    int drawn;        /* graded pixels of the program */
    int missing, extra, ties;
    int other;        /* drawn pixels not graded (text, axes, other colours) */
    unsigned color;   /* 0xRRGGBB the shape was drawn in (when drawn > 0) */
    int connected8;   /* the graded pixels form one 8-connected piece */
    int connected4;   /* ... and one 4-connected piece */
    double max_off;   /* largest distance of a graded pixel from the ideal curve */
    double tol;       /* lab_grade_props' tolerance (0: the reference's exact pixels) */
    int off_in, off_out; /* graded pixels beyond tol inside / outside a circle */
    int asym;         /* circle pixels whose mirror images are not drawn */
    int covered;      /* fill: interior pixels under an outline of another colour */
    int on_outline;   /* fill: extra pixels within half a pixel of the outline */
    int leaked;       /* fill: extra pixels more than 1.5 px outside the outline */
    int span_left, span_right; /* fill: wrong pixels at spans' left / right ends */
    int vertex_rows;  /* fill: wrong pixels on the rows of the polygon's vertices */
    int bbox[4];      /* x0, y0, x1, y1 of reference and graded pixels together */
    int nreasons;
    char reasons[LAB_GRADE_REASONS][320]; /* what a student can act on, most telling first */
    int w, h;
    unsigned char *map; /* w*h enum lab_mark, for the picture of the differences */
};

/* lab_grade_run - grades shot against ref (pixels and ideal shape). fill:
 * ref's pixels are an area (a filled interior), not a curve. Returns 0, or
 * -1 when out of memory. lab_grade_free releases g->map. */
int lab_grade_run(const struct lab_image *shot, const struct lab_result *ref, int fill,
                  struct lab_grade *g);
void lab_grade_free(struct lab_grade *g);
/* lab_grade_props - grades shot against ref's ideal curve by properties:
 * each graded pixel within tol of ref->ideal (those within tol of also, the
 * object before a transformation, when also is not NULL, are other
 * drawing, not graded), every reference pixel with a graded one at most one
 * pixel away, one 8-connected piece, a circle symmetric. Returns 0 or -1. */
int lab_grade_props(const struct lab_image *shot, const struct lab_result *ref, double tol,
                    const struct lab_shape *also, struct lab_grade *g);

/* lab_ideal_distance - distance of pixel (x, y) from the ideal shape: for a
 * line along its minor axis (what the algorithms minimise; beyond the end
 * points, the distance to the nearer one), for a circle radially. */
double lab_ideal_distance(const struct lab_shape *s, int x, int y);

#endif
