/*
 * text_calls.c - the BGI text calls (outtext, settextstyle, textwidth, ...).
 *
 * Owned by the text room (src/text/); the BGI layer reaches the fonts only
 * through these functions and bgi_fonts_new/free.
 *
 * Borland's rules kept here:
 *  - settextstyle: a font number that is neither built in nor installed:
 *    grInvalidFontNum, nothing changes; a direction other than HORIZ_DIR /
 *    VERT_DIR: grError, nothing changes; a stroked font whose file is missing:
 *    grFontNotFound, a corrupt one grInvalidFont, and DEFAULT_FONT is used.
 *    charsize is clamped to 1..10 for the bitmap font (8n x 8n cells) and to
 *    0..10 for stroked fonts (0 = setusercharsize's ratios).
 *  - Justification places the text's box relative to the anchor point: LEFT
 *    / TOP put the box's left / top edge at it, CENTER the middle (size/2),
 *    RIGHT / BOTTOM the box's far edge (box starts at anchor - size).
 *  - VERT_DIR text is the horizontal text, justified the same way, turned
 *    90 degrees counter-clockwise about the anchor: the horizontal
 *    justification runs along the text (LEFT_TEXT: the text starts at the
 *    anchor and goes up from it, RIGHT_TEXT: it ends there), the vertical
 *    one across it (TOP_TEXT: the tops of the letters, which face left, are
 *    at the anchor, so the box lies right of it; BOTTOM_TEXT: left of it).
 *    Source: Borland's Turbo C Library Reference: settextstyle's VERT_DIR
 *    is "bottom to top", the text turned 90 degrees counter-clockwise, and
 *    settextjustify justifies the text "around the current position"; the
 *    one reading that keeps both for every justification is the rotation
 *    of the whole justified box about the anchor. So with the default
 *    LEFT_TEXT, TOP_TEXT vertical text stands above the anchor, reading up
 *    from it, as other BGI implementations draw it (issue 11; barebgi
 *    drew it below the anchor before). The Free Pascal Graph unit's older
 *    sources justify vertical text on the screen axes instead.
 *  - outtext advances the CP by textwidth only for HORIZ_DIR with
 *    LEFT_TEXT; otherwise the CP stays (Borland's documented rule).
 *  - The bitmap font in a clipping viewport is clipped per character: one
 *    that does not fit entirely is not drawn. Stroked fonts clip per pixel.
 *  - NULL strings draw nothing and measure 0; bytes are unsigned (CP437).
 */
#include <string.h>

#include "internal.h"
#include "../text/text.h"

struct bgi_fonts *bgi_fonts_of(struct bgi *g)
{
    if (!g->fonts)
        g->fonts = bgi_fonts_new();
    return g->fonts;
}

/* The current stroked font, or NULL for the bitmap font (also when the
 * stroked font cannot be had: settextstyle already fell back then). */
static const bgi_stroke_font *current_stroke(struct bgi *g)
{
    if (g->text.font == DEFAULT_FONT)
        return NULL;
    const bgi_stroke_font *f = NULL;
    struct bgi_fonts *fonts = bgi_fonts_of(g);
    if (!fonts || bgi_fonts_get(fonts, g->text.font, &f) != grOk)
        return NULL;
    return f;
}

static int bitmap_size(const struct bgi *g)
{
    int n = g->text.charsize;
    return n < 1 ? 1 : n > 10 ? 10 : n;
}

/* The current scale of a stroked font as the ratios x = mx/dx, y = my/dy. */
static bgi_stroke_scale stroke_scale(const struct bgi *g)
{
    if (g->text.charsize == 0)
        return bgi_stroke_scale_user(g->text.multx, g->text.divx, g->text.multy, g->text.divy);
    return bgi_stroke_scale_size(g->text.charsize);
}

static int64_t text_width(struct bgi *g, const unsigned char *s, size_t n)
{
    const bgi_stroke_font *f = current_stroke(g);
    if (!f)
        return (int64_t)n * 8 * bitmap_size(g);
    return bgi_stroke_text_width(f, s, n, stroke_scale(g));
}

static int64_t text_height(struct bgi *g)
{
    const bgi_stroke_font *f = current_stroke(g);
    if (!f)
        return 8 * (int64_t)bitmap_size(g);
    return bgi_stroke_text_height(f, stroke_scale(g));
}

/* Before initgraph (and after closegraph) the text calls do nothing and
 * graphresult() says grNoInitGraph, "graphics not installed (use
 * initgraph)", as Borland's do: its settings belong to the graphics system
 * initgraph installs, and initgraph resets them anyway. */
static bool installed(struct bgi *g)
{
    if (g->opened)
        return true;
    bgi_seterr(g, grNoInitGraph);
    return false;
}

BGI_EXPORT int bgi_textwidth(struct bgi *g, const char *s)
{
    if (!installed(g))
        return 0;
    if (!s)
        return 0;
    return bgi_clamp_int(text_width(g, (const unsigned char *)s, strlen(s)));
}

BGI_EXPORT int bgi_textheight(struct bgi *g, const char *s)
{
    (void)s; /* Borland's textheight depends on the font and size only */
    if (!installed(g))
        return 0;
    return bgi_clamp_int(text_height(g));
}

/* Offset of the box start from the anchor along one axis. */
static int64_t just_offset(int just, int64_t size, bool far_is_high)
{
    /* LEFT_TEXT == BOTTOM_TEXT == 0 and TOP_TEXT == RIGHT_TEXT == 2, so which
     * end is "far" depends on the axis: horizontally RIGHT (2) moves the box
     * left; vertically BOTTOM (0) moves it up. */
    if (just == 1)
        return -size / 2;
    if (far_is_high)
        return just == 2 ? -size : 0;
    return just == 0 ? -size : 0;
}

static void draw_text(struct bgi *g, int x, int y, const unsigned char *s, size_t n)
{
    const bgi_stroke_font *f = current_stroke(g);
    int64_t w = f ? bgi_stroke_text_width(f, s, n, stroke_scale(g)) : (int64_t)n * 8 * bitmap_size(g);
    int64_t h = f ? bgi_stroke_text_height(f, stroke_scale(g)) : 8 * (int64_t)bitmap_size(g);
    bool vert = g->text.direction == VERT_DIR;
    /* the box of the horizontal text relative to the anchor: columns
     * along .. along + w - 1, rows across .. across + h - 1 */
    int64_t along = just_offset(g->text.horiz, w, true), across = just_offset(g->text.vert, h, false);
    int64_t left, top;
    if (!vert) {
        left = bgi_cx(g, x) + along;
        top = bgi_cy(g, y) + across;
    } else {
        /* turned counter-clockwise about the anchor: (dx, dy) -> (dy, -dx) */
        left = bgi_cx(g, x) + across;
        top = bgi_cy(g, y) - (along + w - 1);
    }
    bgi_rect clip = bgi_clip(g);
    bool drawn;
    if (!f) {
        bgi_cell color = bgi_color_cell(g, g->color);
        drawn = bgi_text_bitmap_draw(bgi_active(g), clip, g->vp_clip != 0, left, top, s, n, bitmap_size(g),
                                     vert ? 1 : 0, color);
    } else {
        bgi_pen pen = bgi_current_pen(g);
        pen.style = 0xFFFF; /* strokes are always solid and copied */
        pen.op = BGI_OP_COPY;
        drawn = bgi_stroke_draw(bgi_active(g), clip, f, left, top, s, n, stroke_scale(g), vert ? 1 : 0, &pen);
    }
    if (drawn)
        bgi_drawn(g);
}

BGI_EXPORT void bgi_outtextxy(struct bgi *g, int x, int y, const char *s)
{
    if (!bgi_ready(g) || !s || !*s)
        return;
    draw_text(g, x, y, (const unsigned char *)s, strlen(s));
}

BGI_EXPORT void bgi_outtext(struct bgi *g, const char *s)
{
    if (!bgi_ready(g) || !s || !*s)
        return;
    size_t n = strlen(s);
    draw_text(g, g->cpx, g->cpy, (const unsigned char *)s, n);
    if (g->text.direction == HORIZ_DIR && g->text.horiz == LEFT_TEXT)
        g->cpx = bgi_clamp_int((int64_t)g->cpx + text_width(g, (const unsigned char *)s, n));
}

BGI_EXPORT void bgi_settextstyle(struct bgi *g, int font, int direction, int charsize)
{
    if (!installed(g))
        return;
    if (direction != HORIZ_DIR && direction != VERT_DIR) {
        bgi_log_bug("settextstyle: direction %d", direction);
        bgi_seterr(g, grError);
        return;
    }
    struct bgi_fonts *fonts = bgi_fonts_of(g);
    if (font < 0 || (font != DEFAULT_FONT && (!fonts || !bgi_fonts_valid(fonts, font)))) {
        bgi_log_bug("settextstyle: font %d", font);
        bgi_seterr(g, grInvalidFontNum);
        return;
    }
    if (font != DEFAULT_FONT) {
        const bgi_stroke_font *f = NULL;
        int err = bgi_fonts_get(fonts, font, &f);
        if (err != grOk) {
            bgi_seterr(g, err);
            font = DEFAULT_FONT;
        }
    }
    if (charsize > 10)
        charsize = 10;
    if (charsize < 0)
        charsize = 1;
    if (font == DEFAULT_FONT && charsize == 0)
        charsize = 1;
    g->text.font = font;
    g->text.direction = direction;
    g->text.charsize = charsize;
}

BGI_EXPORT void bgi_settextjustify(struct bgi *g, int horiz, int vert)
{
    if (!installed(g))
        return;
    if (horiz < LEFT_TEXT || horiz > RIGHT_TEXT || vert < BOTTOM_TEXT || vert > TOP_TEXT) {
        bgi_log_bug("settextjustify: %d, %d", horiz, vert);
        bgi_seterr(g, grError);
        return;
    }
    g->text.horiz = horiz;
    g->text.vert = vert;
}

BGI_EXPORT void bgi_setusercharsize(struct bgi *g, int multx, int divx, int multy, int divy)
{
    if (!installed(g))
        return;
    if (multx <= 0 || divx <= 0 || multy <= 0 || divy <= 0) {
        bgi_log_bug("setusercharsize: %d/%d, %d/%d", multx, divx, multy, divy);
        bgi_seterr(g, grError);
        return;
    }
    g->text.multx = multx;
    g->text.divx = divx;
    g->text.multy = multy;
    g->text.divy = divy;
    /* Borland's documentation says the ratios act "only if charsize equals
     * 0", yet its own example (settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4),
     * then setusercharsize(1, 3, 1, 1) "Short" and (3, 1, 1, 1) "Wide")
     * shows them acting at once: Borland's BGI keeps one current scale, which
     * both calls overwrite. So a stroked font switches to USER_CHAR_SIZE
     * here (gettextsettings then reports charsize 0, as Borland's does); the
     * 8x8 bitmap font is not scaled by ratios and keeps its size. */
    if (g->text.font != DEFAULT_FONT)
        g->text.charsize = USER_CHAR_SIZE;
}

BGI_EXPORT void bgi_gettextsettings(struct bgi *g, struct textsettingstype *info)
{
    if (!info)
        return;
    info->font = g->text.font;
    info->direction = g->text.direction;
    info->charsize = g->text.charsize;
    info->horiz = g->text.horiz;
    info->vert = g->text.vert;
}

BGI_EXPORT int bgi_installuserfont(struct bgi *g, const char *path)
{
    if (!installed(g))
        return grNoInitGraph;
    struct bgi_fonts *fonts = bgi_fonts_of(g);
    int r = fonts ? bgi_fonts_install(fonts, path) : grNoFontMem;
    if (r < 0)
        bgi_seterr(g, r);
    return r;
}
