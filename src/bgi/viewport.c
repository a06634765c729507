/* viewport.c - the viewport, clearing, and pages. */
#include <string.h>

#include "internal.h"
#include "present.h"

BGI_EXPORT void bgi_setviewport(struct bgi *g, int left, int top, int right, int bottom, int clip)
{
    if (!bgi_ready(g))
        return;
    if (left < 0 || top < 0 || right >= g->w || bottom >= g->h || left > right || top > bottom) {
        bgi_seterr(g, grError);
        return;
    }
    bgi_viewport_set(g, left, top, right, bottom, clip != 0);
    g->cpx = g->cpy = 0;
}

void bgi_viewport_set(struct bgi *g, int left, int top, int right, int bottom, bool clip)
{
    g->vp_left = left;
    g->vp_top = top;
    g->vp_right = right;
    g->vp_bottom = bottom;
    g->vp_clip = clip;
    /* computed here once, not by every drawing call */
    bgi_rect screen = { 0, 0, g->w - 1, g->h - 1 }, vp = { left, top, right, bottom };
    g->clip = clip ? bgi_rect_intersect(vp, screen) : screen;
}

BGI_EXPORT void bgi_getviewsettings(struct bgi *g, struct viewporttype *vp)
{
    if (!vp)
        return;
    if (!g->opened) {
        /* no mode, no viewport: not the last mode's (getmaxx is 0 too) */
        memset(vp, 0, sizeof *vp);
        bgi_seterr(g, grNoInitGraph);
        return;
    }
    vp->left = g->vp_left;
    vp->top = g->vp_top;
    vp->right = g->vp_right;
    vp->bottom = g->vp_bottom;
    vp->clip = g->vp_clip;
}

/* What "background" is in a cell: index 0 (palette entry 0, which
 * setbkcolor changes), or the true colour given to setbkcolor. */
static bgi_paint background(const struct bgi *g)
{
    bgi_paint p = { 0, 0, NULL };
    if (bgi_is_rgb(g->bkcolor))
        p.color = bgi_color_cell(g, g->bkcolor);
    return p;
}

BGI_EXPORT void bgi_clearviewport(struct bgi *g)
{
    if (!bgi_ready(g))
        return;
    bgi_paint p = background(g);
    bgi_rect all = { 0, 0, g->w - 1, g->h - 1 };
    bgi_raster_bar(bgi_active(g), all, g->vp_left, g->vp_top, g->vp_right, g->vp_bottom, &p);
    g->cpx = g->cpy = 0;
    bgi_drawn(g);
}

BGI_EXPORT void bgi_cleardevice(struct bgi *g)
{
    if (!bgi_ready(g))
        return;
    /* A whole-page clear also makes a page that held COLOR() byte cells again. */
    bgi_canvas_clear(bgi_active(g), background(g).color);
    g->cpx = g->cpy = 0;
    bgi_drawn(g);
}

BGI_EXPORT void bgi_setactivepage(struct bgi *g, int page)
{
    if (!bgi_ready(g))
        return;
    if (page < 0 || page >= g->npages) {
        bgi_seterr(g, grError);
        return;
    }
    g->active = page;
}

BGI_EXPORT void bgi_setvisualpage(struct bgi *g, int page)
{
    if (!bgi_ready(g))
        return;
    if (page < 0 || page >= g->npages) {
        bgi_seterr(g, grError);
        return;
    }
    bool changed = page != g->visual;
    g->visual = page;
    if (changed)
        bgi_present_whole(g);
    else
        bgi_present(g, true);
}

BGI_EXPORT int bgi_getactivepage(struct bgi *g) { return g->active; }
BGI_EXPORT int bgi_getvisualpage(struct bgi *g) { return g->visual; }

BGI_EXPORT void bgi_swapbuffers(struct bgi *g)
{
    if (!bgi_ready(g))
        return;
    int a = g->active;
    g->active = g->visual;
    g->visual = a;
    bgi_present_whole(g);
}
