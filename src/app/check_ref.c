/*
 * check_ref.c - references for `bgilab check` that are not a module's own
 * result as it stands: the seed fill's painted pixels alone (not its
 * boundary), and a rotated line in the screen's coordinates, with the
 * classic mistakes of a rotation program as inputs the reference can make
 * the same mistake with.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "geom.h"

enum { SEED_FILL_COLOR = 10 }; /* seed_fill.c's FILL */

/* The program draws the boundary itself (in its own colour, not graded):
 * only what the fill paints is compared, against the polygon. */
int check_ref_seed_fill(const struct lab_args *a, struct lab_result *r, struct lab_shape *also)
{
    also->kind = LAB_SHAPE_NONE;
    if (lab_run(a, r) < 0)
        return -1;
    int n = 0;
    for (int i = 0; i < r->pixels.n; i++)
        if (r->pixels.p[i].color == SEED_FILL_COLOR)
            r->pixels.p[n++] = r->pixels.p[i];
    r->pixels.n = n;
    const double *xy;
    r->ideal.kind = LAB_SHAPE_POLYGON;
    r->ideal.n = lab_points(a, "points", &xy);
    for (int i = 0; i < 2 * r->ideal.n; i++)
        r->ideal.xy[i] = lab_iround(xy[i]);
    return 0;
}

/* The line (x1,y1)-(x2,y2) of the screen rotated by angle degrees about
 * (px,py), counter-clockwise as the screen shows it: the screen's y points
 * down, so the module (y up) gets the mirror image, and its result is
 * mirrored back. The pixels are Bresenham's between the rounded ends. */
int check_ref_rotation(const struct lab_args *a, struct lab_result *r, struct lab_shape *also)
{
    lab_result_init(r);
    also->kind = LAB_SHAPE_NONE;
    const double *xy;
    if (lab_points(a, "points", &xy) != 2)
        return lab_fail(r, "a rotated line has two points (--points 'x1,y1 x2,y2')");
    if (strcmp(lab_choice_word(a, "op"), "rotate-pivot") != 0)
        return lab_fail(r, "check transform2d grades a rotation about a pivot (--op rotate-pivot)");
    struct lab_args m = *a;
    char text[128], err[256];
    snprintf(text, sizeof text, "%.17g,%.17g %.17g,%.17g", xy[0], -xy[1], xy[2], -xy[3]);
    int ipy = lab_param_index(m.module, "py");
    if (lab_args_set(&m, "points", text, err, sizeof err) < 0 || ipy < 0)
        return lab_fail(r, "%s", err);
    m.v[ipy].num = -a->v[ipy].num;
    struct lab_result t;
    if (lab_run(&m, &t) < 0) {
        lab_fail(r, "%s", t.error);
        lab_result_free(&t);
        return -1;
    }
    const struct lab_xform2d *d = t.data;
    double e[4] = { d->out[0], -d->out[1], d->out[2], -d->out[3] };
    lab_result_free(&t);
    struct lab_args b;
    const struct lab_module *line = lab_find("bresenham-line");
    if (!line || lab_args_defaults(line, &b) < 0)
        return lab_fail(r, "BUG: no bresenham-line");
    static const char *const names[4] = { "x1", "y1", "x2", "y2" };
    for (int i = 0; i < 4; i++) {
        snprintf(text, sizeof text, "%d", lab_iround(e[i]));
        if (lab_args_set(&b, names[i], text, err, sizeof err) < 0)
            return lab_fail(r, "the rotated line ends off the screen's coordinates: %s", err);
    }
    if (lab_run(&b, r) < 0)
        return -1;
    r->ideal = (struct lab_shape){ .kind = LAB_SHAPE_LINE, .x1 = e[0], .y1 = e[1], .x2 = e[2], .y2 = e[3] };
    *also = (struct lab_shape){ .kind = LAB_SHAPE_LINE, .x1 = xy[0], .y1 = xy[1], .x2 = xy[2], .y2 = xy[3] };
    return 0;
}

static void set_num(struct lab_args *a, const char *name, double v)
{
    int i = lab_param_index(a->module, name);
    if (i >= 0)
        a->v[i].num = v;
}

static void about_origin(struct lab_args *a)
{
    set_num(a, "px", 0);
    set_num(a, "py", 0);
}

/* Degrees handed to sin() and cos() turn by that many radians. */
static void in_radians(struct lab_args *a)
{
    set_num(a, "angle", fmod(lab_real(a, "angle") * 180 / M_PI, 360));
}

static void clockwise(struct lab_args *a)
{
    set_num(a, "angle", -lab_real(a, "angle"));
}

static void origin_radians(struct lab_args *a)
{
    about_origin(a);
    in_radians(a);
}

static void radians_clockwise(struct lab_args *a)
{
    in_radians(a);
    clockwise(a);
}

const struct check_mistake check_rotation_mistakes[] = {
    { "it rotates about the origin (0,0), the screen's top left corner, not about the pivot: "
      "move the pivot to the origin, rotate, move it back: x' = xr + (x - xr) cos a + (y - yr) sin a, "
      "y' = yr - (x - xr) sin a + (y - yr) cos a", about_origin },
    { "the angle is passed to sin() and cos() in degrees, and they take radians: multiply by "
      "M_PI / 180 first", in_radians },
    { "it turns clockwise on the screen: the screen's y axis points down, so a counter-clockwise "
      "turn is x' = xr + (x - xr) cos a + (y - yr) sin a, y' = yr - (x - xr) sin a + (y - yr) cos a",
      clockwise },
    { "it rotates about the origin (0,0), not the pivot, and passes degrees to sin() and cos(), "
      "which take radians (the manual's listing does both): convert with M_PI / 180, and move the "
      "pivot to the origin and back", origin_radians },
    { "the angle is passed to sin() and cos() in degrees (they take radians: multiply by M_PI / "
      "180), and the turn is clockwise on the screen (its y axis points down)", radians_clockwise },
    { NULL, NULL }
};
