/* term-layout.c - where the picture goes in a terminal window (term.h). */
#include <errno.h>
#include <string.h>

#include "convert.h"
#include "term.h"

/* chafa's symbols are chosen on 8 x 8 pixels per cell */
#define SUB 8

/* How much smaller than a cell per 8x16 pixels symbols may go (each way). */
#define MAX_REDUCTION 2

/* The smallest box of the picture's aspect (cells of cw:ch) with a cell per
 * px pixels across and py down at most. */
static void min_box(int lw, int lh, int cw, int ch, int px, int py, int *cols, int *rows)
{
    int mc = (lw + px - 1) / px, mr = (lh + py - 1) / py;
    long long kc = ((long long)mr * ch * lw + (long long)lh * cw - 1) / ((long long)lh * cw);
    long long kr = ((long long)mc * cw * lh + (long long)lw * ch - 1) / ((long long)lw * ch);
    *cols = (int)(kc > mc ? kc : mc);
    *rows = (int)(kr > mr ? kr : mr);
}

static int fit_symbols(int lw, int lh, bgi_term_layout *L, int *need_cols, int *need_rows)
{
    /* the cell's aspect: measured, else the usual 1:2 */
    int cw = L->cell_w > 0 && L->cell_h > 0 ? L->cell_w : 1;
    int ch = L->cell_w > 0 && L->cell_h > 0 ? L->cell_h : 2;
    /* widest box of the picture's aspect: nc*cw / (nr*ch) = lw / lh */
    int nc = L->cols;
    int nr = (int)(((long long)nc * cw * lh + (long long)lw * ch / 2) / ((long long)lw * ch));
    if (nr > L->rows) {
        nr = L->rows;
        nc = (int)(((long long)nr * ch * lw + (long long)lh * cw / 2) / ((long long)lh * cw));
        if (nc > L->cols)
            nc = L->cols;
    }
    /* Every pixel shows (as a sixth of a sextant, say) with a cell per 8
     * pixels across and 16 down: 80x30 cells for 640x480. A standard 80x24
     * terminal is smaller; it still gets the picture, down-scaled (a cell
     * per 10x20 pixels there: fills, bars and discs as drawn, one-pixel
     * lines fainter), with a notice. Below a cell per 16x32 pixels (40x15
     * cells for 640x480) it is no picture any more: the window is refused
     * with the size it needs. */
    int full_c, full_r, need_c, need_r;
    min_box(lw, lh, cw, ch, 8, 16, &full_c, &full_r);
    min_box(lw, lh, cw, ch, MAX_REDUCTION * 8, MAX_REDUCTION * 16, &need_c, &need_r);
    if (nc < (lw + MAX_REDUCTION * 8 - 1) / (MAX_REDUCTION * 8) ||
        nr < (lh + MAX_REDUCTION * 16 - 1) / (MAX_REDUCTION * 16) || nc < 1 || nr < 1) {
        *need_cols = need_c;
        *need_rows = need_r;
        return -ENOSPC;
    }
    L->reduced = nc < (lw + 7) / 8 || nr < (lh + 15) / 16;
    L->full_cols = full_c;
    L->full_rows = full_r;
    L->mode = BGI_TERM_SYMBOLS;
    L->nc = nc;
    L->nr = nr;
    L->c0 = (L->cols - nc) / 2;
    L->r0 = (L->rows - nr) / 2;
    L->scale = 1;
    L->px = L->py = 0;
    L->sub_w = nc * SUB;
    L->sub_h = nr * SUB;
    return 0;
}

int bgi_term_fit(bgi_term_mode m, int lw, int lh, int cols, int rows, int cell_w, int cell_h,
                 bgi_term_layout *out, bool *fellback, int *need_cols, int *need_rows)
{
    bgi_term_layout L;
    memset(&L, 0, sizeof L);
    L.cols = cols;
    L.rows = rows;
    L.cell_w = cell_w;
    L.cell_h = cell_h;
    *fellback = false;
    *need_cols = *need_rows = 0;
    if (lw <= 0 || lh <= 0 || cols <= 0 || rows <= 0)
        return -EINVAL;
    if (m != BGI_TERM_SYMBOLS) {
        /* sixel images are sent in rows of 6 pixels: up to 5 more below the
         * picture, which must stay above the free bottom row too */
        int ww = cols * cell_w, wh = (rows - 1) * cell_h - 5;
        if (cell_w > 0 && cell_h > 0 && ww >= lw && wh >= lh) {
            int s = bgi_fit_scale(lw, lh, ww, wh);
            int pw = lw * s, ph = lh * s;
            int x = (ww - pw) / 2, y = (wh - ph) / 2;
            L.mode = m;
            L.scale = s;
            L.c0 = x / cell_w;
            L.r0 = y / cell_h;
            L.px = x - L.c0 * cell_w;
            L.py = y - L.r0 * cell_h;
            L.nc = (L.px + pw + cell_w - 1) / cell_w;
            L.nr = (L.py + ph + cell_h - 1) / cell_h;
            *out = L;
            return 0;
        }
        *fellback = true;
    }
    int rc = fit_symbols(lw, lh, &L, need_cols, need_rows);
    if (rc == 0)
        *out = L;
    return rc;
}

void bgi_term_damage_cells(const bgi_term_layout *L, int x0, int y0, int x1, int y1, int *ca,
                           int *cb, int *ra, int *rb)
{
    int s = L->scale;
    *ca = (L->px + x0 * s) / L->cell_w;
    *cb = (L->px + x1 * s + s - 1) / L->cell_w;
    *ra = (L->py + y0 * s) / L->cell_h;
    *rb = (L->py + y1 * s + s - 1) / L->cell_h;
}

void bgi_term_iterm_tiles(const bgi_term_layout *L, int *ca, int *cb, int *ra, int *rb)
{
    int tw = (L->nc + BGI_TERM_ITERM_GRID - 1) / BGI_TERM_ITERM_GRID;
    int th = (L->nr + BGI_TERM_ITERM_GRID - 1) / BGI_TERM_ITERM_GRID;
    *ca = *ca / tw * tw;
    *ra = *ra / th * th;
    *cb = (*cb / tw + 1) * tw - 1;
    *rb = (*rb / th + 1) * th - 1;
    if (*cb > L->nc - 1)
        *cb = L->nc - 1;
    if (*rb > L->nr - 1)
        *rb = L->nr - 1;
}

static int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

bool bgi_term_to_logical(const bgi_term_layout *L, int lw, int lh, int x, int y, bool pixels,
                         int *lx, int *ly)
{
    long long fx, fy; /* position inside the picture, in its own units */
    int rx, ry;
    if (L->mode == BGI_TERM_SYMBOLS) {
        /* cells: the centre of the cell, in sub-pixels of the box */
        long long sx = (long long)(x - 1 - L->c0) * SUB + SUB / 2;
        long long sy = (long long)(y - 1 - L->r0) * SUB + SUB / 2;
        if (pixels && L->cell_w > 0 && L->cell_h > 0) {
            sx = ((long long)x - 1 - (long long)L->c0 * L->cell_w) * SUB / L->cell_w;
            sy = ((long long)y - 1 - (long long)L->r0 * L->cell_h) * SUB / L->cell_h;
        }
        fx = sx < 0 ? -1 : sx * lw / L->sub_w;
        fy = sy < 0 ? -1 : sy * lh / L->sub_h;
    } else {
        long long dx, dy;
        if (pixels) {
            /* 1016 counts pixels from 1, as cells are (xterm: the text
             * area's first pixel is 1;1) */
            dx = x - 1;
            dy = y - 1;
        } else {
            dx = (long long)(x - 1) * L->cell_w + L->cell_w / 2;
            dy = (long long)(y - 1) * L->cell_h + L->cell_h / 2;
        }
        dx -= (long long)L->c0 * L->cell_w + L->px;
        dy -= (long long)L->r0 * L->cell_h + L->py;
        fx = dx < 0 ? -1 : dx / L->scale;
        fy = dy < 0 ? -1 : dy / L->scale;
    }
    rx = fx < 0 ? -1 : fx > lw ? lw : (int)fx;
    ry = fy < 0 ? -1 : fy > lh ? lh : (int)fy;
    bool inside = rx >= 0 && ry >= 0 && rx < lw && ry < lh;
    *lx = clampi(rx, 0, lw - 1);
    *ly = clampi(ry, 0, lh - 1);
    return inside;
}

void bgi_term_capacity(bgi_term_mode m, int cols, int rows, int cell_w, int cell_h, int *w, int *h)
{
    bgi_term_layout L;
    bool fell;
    int nc, nr;
    if (m != BGI_TERM_SYMBOLS && cell_w > 0 && cell_h > 0) {
        *w = cols * cell_w;
        *h = (rows - 1) * cell_h - 5;
        if (*w >= 16 && *h >= 16)
            return;
    }
    /* symbols: 8 pixels a column, as tall as the cells' aspect allows, at
     * most 16 a row; shrunk until the fit agrees (rounding) */
    int cw = cell_w > 0 && cell_h > 0 ? cell_w : 1, ch = cell_w > 0 && cell_h > 0 ? cell_h : 2;
    long long lw = (long long)cols * 8, lh = (long long)rows * 8 * ch / cw;
    if (lh > (long long)rows * 16) {
        lh = (long long)rows * 16;
        lw = (long long)cols * cw * 16 / ch;
    }
    while (lw > 16 && lh > 16 &&
           bgi_term_fit(BGI_TERM_SYMBOLS, (int)lw, (int)lh, cols, rows, cell_w, cell_h, &L, &fell,
                        &nc, &nr) != 0) {
        lw -= lw / 100 + 1;
        lh -= lh / 100 + 1;
    }
    *w = (int)(lw < 16 ? 16 : lw);
    *h = (int)(lh < 16 ? 16 : lh);
}
