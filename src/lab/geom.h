/* geom.h - homogeneous matrices for the transformation experiments, and
 * the results they leave in lab_result.data (tests read them). */
#ifndef BAREBGI_LAB_GEOM_H
#define BAREBGI_LAB_GEOM_H

#include "lab.h"

typedef struct { double m[3][3]; } lab_mat3;
typedef struct { double m[4][4]; } lab_mat4;

/* lab_cos_sin - of an angle in degrees, exact at multiples of 90. */
void lab_cos_sin(double degrees, double *c, double *s);

lab_mat3 lab_mat3_identity(void);
lab_mat3 lab_mat3_mul(lab_mat3 a, lab_mat3 b); /* a * b: b applies first */
void lab_mat3_apply(const lab_mat3 *m, double x, double y, double *ox, double *oy);
lab_mat3 lab_mat3_translate(double tx, double ty);
lab_mat3 lab_mat3_rotate(double degrees); /* counter-clockwise about the origin */
lab_mat3 lab_mat3_scale(double sx, double sy);
lab_mat3 lab_mat3_shear(double shx, double shy);
/* lab_mat3_note - the matrix as three trace notes under a title. */
void lab_mat3_note(struct lab_trace *t, const char *title, const lab_mat3 *m);

lab_mat4 lab_mat4_identity(void);
lab_mat4 lab_mat4_mul(lab_mat4 a, lab_mat4 b);
void lab_mat4_apply(const lab_mat4 *m, const double in[3], double out[3]);
void lab_mat4_note(struct lab_trace *t, const char *title, const lab_mat4 *m);

/* Experiment 7's result. */
struct lab_xform2d {
    int n;
    double in[2 * LAB_MAX_POINTS], out[2 * LAB_MAX_POINTS];
    lab_mat3 m;
    int nchain;          /* the basic matrices in the order they apply (step k: chain[k]) */
    lab_mat3 chain[5];
    int has_pivot, has_line;
    double px, py, angle; /* pivot / point and direction of the mirror line */
};

/* Experiment 10's result: the cube before and after, projected. */
struct lab_xform3d {
    double in[8][3], out[8][3];
    double pin[8][2], pout[8][2]; /* projected (screen offsets from the view centre) */
    int vin[8], vout[8];          /* vertex in front of the eye (perspective) */
    lab_mat4 m;
    int nchain;                   /* the basic matrices in the order they apply */
    lab_mat4 chain[5];
    int proj;                     /* 0 orthographic, 1 oblique, 2 perspective */
    double d;
};

#endif
