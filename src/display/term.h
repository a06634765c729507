/*
 * term.h - the terminal backend's parts that are pure (tested without a
 * terminal): what the terminal answered to our queries, which output mode
 * to use, and where the picture goes in the window.
 *
 * The backend itself (term.c) draws through libchafa: sixel, the kitty
 * graphics protocol, iTerm2 inline images, or Unicode block symbols.
 */
#ifndef BAREBGI_TERM_H
#define BAREBGI_TERM_H

#include <stdbool.h>
#include <stddef.h>

typedef enum bgi_term_mode {
    BGI_TERM_SYMBOLS,
    BGI_TERM_SIXEL,
    BGI_TERM_KITTY,
    BGI_TERM_ITERM,
} bgi_term_mode;

/* "symbols", "sixel", "kitty", "iterm". */
const char *bgi_term_mode_name(bgi_term_mode m);
/* BGI_TERM_MODE's values; returns 0 or -EINVAL. */
int bgi_term_mode_parse(const char *s, bgi_term_mode *m);

/* What the terminal said (0 / false: not answered). */
typedef struct bgi_term_reply {
    bool da1;            /* answered Primary Device Attributes (every VT100 does) */
    bool sixel;          /* DA1 lists attribute 4 */
    bool kitty;          /* answered the kitty graphics query with OK */
    int win_w, win_h;    /* XTWINOPS 14t: text area in pixels */
    int cell_w, cell_h;  /* XTWINOPS 16t: one cell in pixels */
    int rows, cols;      /* XTWINOPS 18t: text area in cells */
    int pixel_mouse;     /* DECRQM 1016 (SGR pixel mouse): 1 known, 0 not, -1 unasked */
} bgi_term_reply;

/* A byte-at-a-time parser of replies (they may come split or mixed with
 * typed keys, which are skipped). */
typedef struct bgi_term_parser {
    int state;
    unsigned char buf[96];
    int len;
    bgi_term_reply r;
} bgi_term_parser;

void bgi_term_parser_init(bgi_term_parser *p);
void bgi_term_parser_feed(bgi_term_parser *p, const unsigned char *b, size_t n);

/* The queries, in the order written; DA1 comes last, since every terminal
 * answers it: its reply means all answers that will come have come. */
extern const char bgi_term_queries[];

/*
 * Where the picture of lw x lh logical pixels goes in a window of cols x
 * rows cells of cell_w x cell_h pixels (pixel modes), or of cells of about
 * 1:2 (cell_w x cell_h only as an aspect; 0 means 1:2) in symbols mode.
 */
typedef struct bgi_term_layout {
    bgi_term_mode mode;
    int cols, rows, cell_w, cell_h;
    int c0, r0, nc, nr; /* the picture's box: first cell (0-based), size in cells */
    int scale;          /* pixel modes: device pixels per logical pixel */
    int px, py;         /* pixel modes: the picture's offset inside its box */
    int sub_w, sub_h;   /* symbols mode: the box in chafa's 8x8 sub-pixels */
    bool reduced;       /* symbols mode: fewer cells than a cell per 8x16 pixels */
    int full_cols, full_rows; /* symbols mode: the window that shows every pixel */
} bgi_term_layout;

/*
 * Fits lw x lh into the window in mode m. Pixel modes scale by an integer
 * and keep the bottom row free (an image touching it would scroll the
 * screen), and 5 pixels above it (a sixel image is sent in rows of 6);
 * when not even scale 1 fits, symbols mode is used and *fellback says so.
 * Symbols mode shows every pixel with one cell per 8 pixels across and 16
 * down (a cell is about twice as tall as wide); a smaller window down to
 * one cell per 16x32 pixels gets the picture reduced (L->reduced, and
 * L->full_cols x full_rows is the window for every pixel). Returns 0, or
 * -ENOSPC with the size needed in *need_cols x *need_rows.
 */
int bgi_term_fit(bgi_term_mode m, int lw, int lh, int cols, int rows, int cell_w, int cell_h,
                 bgi_term_layout *out, bool *fellback, int *need_cols, int *need_rows);

/* The largest picture (about) that the window shows in mode m: at scale 1
 * in pixel modes, at the densest symbols allow (for bgi_display_size: a
 * kiosk that fills the window). */
void bgi_term_capacity(bgi_term_mode m, int cols, int rows, int cell_w, int cell_h, int *w, int *h);

/* Pixel modes: the cells [*ca..*cb] x [*ra..*rb] of the picture's box that
 * logical pixels [x0..x1] x [y0..y1] cover, at L's scale and offset inside
 * the box (a cell the picture covers only partly counts). */
void bgi_term_damage_cells(const bgi_term_layout *L, int x0, int y0, int x1, int y1, int *ca,
                           int *cb, int *ra, int *rb);

/* iTerm2 images have no id to replace: a new one overwrites the cells it
 * covers, and the terminal keeps every older one that still shows in a cell
 * (mlterm holds at most 512 and shows no more once they are all in use).
 * So damaged cells are widened to the tiles of a fixed grid of at most
 * BGI_TERM_ITERM_GRID x BGI_TERM_ITERM_GRID over the box: every image covers
 * whole tiles, each tile shows one image, and at most GRID^2 are kept. */
#define BGI_TERM_ITERM_GRID 16
void bgi_term_iterm_tiles(const bgi_term_layout *L, int *ca, int *cb, int *ra, int *rb);

/* The logical pixel under terminal position (x, y): 1-based cells, or
 * 1-based pixels of the text area when pixels is true (SGR 1016). False when outside the
 * picture (the position is then clamped to its edge). */
bool bgi_term_to_logical(const bgi_term_layout *L, int lw, int lh, int x, int y, bool pixels,
                         int *lx, int *ly);

#endif
