/*
 * views.h - the teaching views shared by the modules and bgilab: the zoomed
 * pixel grid with the step table beside it, and compare mode.
 *
 * Every layout here is a function of (canvas width, height, text scale)
 * only: lab_frame_of() gives the frame, lab_view_layout() places the grid
 * and the panel in it, and the drawing follows the layout. Tests call the
 * layout directly at any size.
 */
#ifndef BAREBGI_LAB_VIEWS_H
#define BAREBGI_LAB_VIEWS_H

#include "lab.h"

/* ---- the frame every view shares ---- */
struct lab_frame {
    int w, h;      /* canvas size in pixels */
    int scale;     /* text scale: the 8x8 font drawn scale times larger */
    int cw, lh;    /* character width, line height (8 * scale, 10 * scale) */
    int top;       /* first row below the caption bar */
    int bottom;    /* first row of the footer bar (nothing of a view goes below it) */
    int footer_h;  /* the footer bar's height */
};
/* lab_frame_of - the frame of a w x h canvas at text scale (>= 1). */
void lab_frame_of(struct lab_frame *f, int w, int h, int scale);
/* lab_frame_current - the frame of the current graphics context. */
void lab_frame_current(struct lab_frame *f);
/* lab_text_scale - the text scale for a w x h canvas: the one set by
 * lab_set_text_scale, or the largest that keeps 640x400 character cells
 * (480 lines: 1, 800 and 1080 lines: 2, so text is >= 16 pixels there). */
int lab_text_scale(int w, int h);
void lab_set_text_scale(int scale); /* 0: automatic */

/* ---- the grid view ---- */
#define LAB_PANEL_LINES 160
#define LAB_PANEL_TEXT 256

struct lab_panel_line {
    int x, y, color;
    char text[LAB_PANEL_TEXT];
};

struct lab_view {
    struct lab_frame f;
    /* the grid: cell (x, y) has its top left corner at
     * (ox + floor((x - minx) * cell), oy + floor((maxy - y) * cell)) */
    int minx, miny, maxx, maxy; /* the pixels' extent (without the margin cell) */
    double cell;                /* screen pixels per lab pixel (< 1: zoomed out) */
    int ox, oy;
    int grid_l, grid_t, grid_r, grid_b; /* the grid with its margin cells, on screen */
    int label_every, label_every_y;     /* x and y labels at multiples of these */
    /* the panel beside it */
    int panel_l, panel_t, panel_r, panel_b;
    int chars;             /* panel width in characters */
    int n;                 /* lines laid out */
    int current;           /* index of the current step's last line, -1 if none */
    int hidden_above;      /* trace lines scrolled out above */
    struct lab_panel_line line[LAB_PANEL_LINES];
};

/* lab_view_layout - the grid view of r at step upto on frame f (other !=
 * NULL: compare mode with om's result). v is large: allocate it. */
void lab_view_layout(struct lab_view *v, const struct lab_frame *f, const struct lab_module *m,
                     const struct lab_result *r, int upto, const struct lab_module *om,
                     const struct lab_result *other);

/* lab_panel_layout - only the trace panel of r at step upto, in the
 * rectangle l..rt, t..b of frame f (as wide as its text needs, at most the
 * rectangle). The scenes that are not grids put their trace there. */
void lab_panel_layout(struct lab_view *v, const struct lab_frame *f, const struct lab_result *r, int upto,
                      int l, int t, int rt, int b);
/* The step views of the scenes that are not grids: the frame below the
 * caption is split into the scene, a band at the bottom (a grey legend line,
 * then step k's trace lines in yellow: a row as "header value" pairs, so the
 * outcodes or p, q, u1, u2 of that step are named; several rows as a table)
 * and, when the canvas is wide, the whole trace panel on the right.
 * lab_step_area - the scene's rectangle; lab_step_view draws band and panel
 * (call it after the scene, with the same k and legend). */
void lab_step_area(const struct lab_result *r, int k, const char *legend, int *l, int *t, int *rt, int *b);
void lab_step_view(const struct lab_result *r, int k, const char *legend);
/* lab_step_screen - for scenes in screen coordinates (y down): the box
 * x0..x1, y0..y1 fitted into step k's scene area, zoomed in at most to the
 * text scale (which the scene's text is then set to); says when zoomed out. */
void lab_step_screen(const struct lab_result *r, int k, const char *legend, double x0, double y0, double x1,
                     double y1, struct lab_screen_map *m);
/* lab_scene_zoom640 - for scenes laid out for 640x480: the factor that
 * stretches that layout over the canvas above the footer (1 at 640x480). */
double lab_scene_zoom640(void);
/* lab_scene_zoomed - says "zoomed out 1:N" at the scene's top left when zoom < 1. */
void lab_scene_zoomed(double zoom, int l, int t);

/* lab_draw_raster - a raster module's draw(): the grid view with every step shown. */
void lab_draw_raster(const struct lab_args *a, const struct lab_result *r);

/*
 * lab_grid_draw - the zoomed pixel grid of r (y upwards), the ideal curve
 * over it, pixels of steps 0..upto filled (those of step upto highlighted),
 * and the trace rows up to upto beside it. other != NULL: compare mode, its
 * pixels outlined, pixels only one of the two chose marked.
 */
void lab_grid_draw(const struct lab_module *m, const struct lab_result *r, int upto,
                   const struct lab_module *om, const struct lab_result *other);

/* lab_grid_steps - the number of steps (highest pixel step + 1). */
int lab_grid_steps(const struct lab_result *r);

/* lab_compare_count - pixels in exactly one of the two sets (duplicates ignored). */
int lab_compare_count(const struct lab_result *a, const struct lab_result *b);
/* lab_distinct_pixels - pixels of r counted once however often they are plotted. */
int lab_distinct_pixels(const struct lab_result *r);

#endif
