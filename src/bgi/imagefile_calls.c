/*
 * imagefile_calls.c - WinBGIm's readimagefile / writeimagefile on the
 * image-file room (src/imageio/). Coordinates are viewport-relative, like
 * getimage/putimage's. A file that cannot be had sets graphresult, is
 * logged with the reason, and nothing is drawn.
 */
#include <errno.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "internal.h"
#include "../imageio/imageio.h"

static int result_of(int rc)
{
    if (rc == -ENOENT || rc == -ENOTDIR)
        return grFileNotFound;
    if (rc == -ENOMEM)
        return grNoLoadMem;
    return grIOerror;
}

/* The span lo..hi (any order) as a start and a length; hi == INT_MAX: natural. */
static void span(int lo, int hi, int natural, int64_t *start, int64_t *len)
{
    if (hi == INT_MAX) {
        *start = lo;
        *len = natural;
        return;
    }
    *start = lo < hi ? lo : hi;
    *len = (lo < hi ? (int64_t)hi - lo : (int64_t)lo - hi) + 1;
}

BGI_EXPORT int bgi_readimagefile(struct bgi *g, const char *path, int left, int top, int right, int bottom)
{
    if (!bgi_ready(g))
        return grNoInitGraph;
    if (!path) {
        bgi_log_info("readimagefile: no file named (there is no file dialog here)");
        bgi_seterr(g, grFileNotFound);
        return grFileNotFound;
    }
    struct bgi_rgb_image im;
    char err[512];
    int rc = bgi_image_load(path, &im, err, sizeof err);
    if (rc) {
        bgi_log_info("readimagefile: %s", err);
        bgi_seterr(g, result_of(rc));
        return result_of(rc);
    }
    rc = bgi_draw_rgb(g, &im, left, top, right, bottom);
    if (rc != grOk) {
        bgi_log_info("readimagefile: %s: out of memory", path);
        bgi_seterr(g, rc);
    }
    bgi_image_free(&im);
    return rc;
}

int bgi_draw_rgb(struct bgi *g, const struct bgi_rgb_image *im, int left, int top, int right, int bottom)
{
    int64_t x0, y0, w, h;
    span(left, right, im->w, &x0, &w);
    span(top, bottom, im->h, &y0, &h);
    x0 = bgi_cx(g, (int)x0);
    y0 = bgi_cy(g, (int)y0);
    /* only the part inside the clip is made, one cell per screen pixel,
     * each the image pixel under its centre (nearest, no smoothing) */
    bgi_rect clip = bgi_clip(g);
    int64_t vx0 = x0 > clip.x0 ? x0 : clip.x0, vy0 = y0 > clip.y0 ? y0 : clip.y0;
    int64_t vx1 = x0 + w - 1 < clip.x1 ? x0 + w - 1 : clip.x1, vy1 = y0 + h - 1 < clip.y1 ? y0 + h - 1 : clip.y1;
    if (vx0 > vx1 || vy0 > vy1)
        return grOk;
    int64_t vw = vx1 - vx0 + 1, vh = vy1 - vy0 + 1;
    bgi_cell *cells = malloc((size_t)vw * (size_t)vh * sizeof *cells);
    if (!cells)
        return grNoLoadMem;
    for (int64_t y = 0; y < vh; y++) {
        int64_t sy = ((2 * (vy0 + y - y0) + 1) * im->h) / (2 * h);
        for (int64_t x = 0; x < vw; x++) {
            int64_t sx = ((2 * (vx0 + x - x0) + 1) * im->w) / (2 * w);
            const unsigned char *p = im->rgb + ((size_t)sy * (size_t)im->w + (size_t)sx) * 3;
            cells[y * vw + x] = (bgi_cell)COLOR(p[0], p[1], p[2]);
        }
    }
    bgi_put_cells(g, vx0, vy0, vw, vh, cells, COPY_PUT);
    free(cells);
    return grOk;
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcasecmp(s + n - m, suffix) == 0;
}

BGI_EXPORT int bgi_writeimagefile(struct bgi *g, const char *path, int left, int top, int right, int bottom,
                                  int active)
{
    if (!bgi_ready(g))
        return grNoInitGraph;
    if (!path || !*path) {
        bgi_log_info("writeimagefile: no file named (there is no file dialog here)");
        bgi_seterr(g, grError);
        return grError;
    }
    const bgi_canvas *page = &g->pages[active ? g->active : g->visual];
    int64_t x0, y0, w, h;
    span(left, right, INT_MAX, &x0, &w);
    span(top, bottom, INT_MAX, &y0, &h);
    x0 = bgi_cx(g, (int)x0);
    y0 = bgi_cy(g, (int)y0);
    int64_t x1 = right == INT_MAX ? page->w - 1 : x0 + w - 1, y1 = bottom == INT_MAX ? page->h - 1 : y0 + h - 1;
    if (x0 < 0)
        x0 = 0;
    if (y0 < 0)
        y0 = 0;
    if (x1 > page->w - 1)
        x1 = page->w - 1;
    if (y1 > page->h - 1)
        y1 = page->h - 1;
    if (x0 > x1 || y0 > y1) {
        bgi_log_info("writeimagefile: %s: the rectangle is off the screen, nothing written", path);
        bgi_seterr(g, grError);
        return grError;
    }
    struct bgi_rgb_image im = { (int)(x1 - x0 + 1), (int)(y1 - y0 + 1), NULL };
    im.rgb = malloc((size_t)im.w * (size_t)im.h * 3);
    bgi_cell *row = malloc((size_t)im.w * sizeof *row);
    if (!im.rgb || !row) {
        free(im.rgb);
        free(row);
        bgi_seterr(g, grNoLoadMem);
        return grNoLoadMem;
    }
    const uint32_t *lut = bgi_palette_lut(g);
    for (int y = 0; y < im.h; y++) {
        bgi_canvas_read_row(page, (int)y0 + y, (int)x0, im.w, row);
        unsigned char *o = im.rgb + (size_t)y * (size_t)im.w * 3;
        for (int x = 0; x < im.w; x++) {
            bgi_cell v = row[x];
            uint32_t c = (v & BAREBGI_RGB_FLAG) ? (v & 0xffffffu) : lut[v & 0xffu];
            o[3 * x] = (unsigned char)(c >> 16);
            o[3 * x + 1] = (unsigned char)(c >> 8);
            o[3 * x + 2] = (unsigned char)c;
        }
    }
    free(row);
    char err[512];
    int rc;
    if (ends_with(path, ".png") || ends_with(path, ".ppm") || ends_with(path, ".bmp")) {
        rc = bgi_image_save(path, &im, err, sizeof err);
    } else {
        bgi_log_info("writeimagefile: %s: not .bmp, .png or .ppm: written as BMP, as WinBGIm does", path);
        rc = bgi_bmp_write(path, &im, err, sizeof err);
    }
    free(im.rgb);
    if (rc) {
        bgi_log_info("writeimagefile: %s", err);
        bgi_seterr(g, grIOerror);
        return grIOerror;
    }
    return grOk;
}
