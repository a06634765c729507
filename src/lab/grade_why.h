/* grade_why.h - the reasons a graded picture differs (grade.c's second half). */
#ifndef BAREBGI_LAB_GRADE_WHY_H
#define BAREBGI_LAB_GRADE_WHY_H

#include "grade.h"

/* lab_grade_explain - fills g->reasons from g's map and counts: the mistake
 * when its pattern is recognisable (integer increments, one octant, the
 * wrong direction, a missing end point, gaps, a wrong radius or centre),
 * then where pixels are missing or extra. */
void lab_grade_explain(struct lab_grade *g, const struct lab_shape *ideal, int fill);

/* lab_grade_reason - appends one reason (printf-style; dropped when full). */
void lab_grade_reason(struct lab_grade *g, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif
