/*
 * fill_styles.c - Experiment 13 (the manual's program): fillpoly with every
 * fill style, EMPTY_FILL .. CLOSE_DOT_FILL and a USER_FILL pattern.
 */
#include <graphics.h>
#include <stdlib.h>

#include "lab.h"
#include "views.h"

static const char *const style_names[] = {
    "EMPTY_FILL", "SOLID_FILL", "LINE_FILL", "LTSLASH_FILL", "SLASH_FILL", "BKSLASH_FILL",
    "LTBKSLASH_FILL", "HATCH_FILL", "XHATCH_FILL", "INTERLEAVE_FILL", "WIDE_DOT_FILL",
    "CLOSE_DOT_FILL", "USER_FILL"
};
static const char *const style_desc[] = {
    "background colour", "solid colour", "--- horizontal lines", "/// light slashes",
    "/// thick slashes", "\\\\\\ thick backslashes", "\\\\\\ light backslashes", "light hatch",
    "heavy cross hatch", "interleaving lines", "widely spaced dots", "closely spaced dots",
    "setfillpattern: a checker of 2x2 blocks"
};

static const struct lab_param params[] = {
    { "color", LAB_INT, 1, 15, "14", NULL, "fill colour (1..15)", 0, 0 },
};

static int compute(const struct lab_args *a, struct lab_result *r)
{
    lab_trace_note(&r->trace, "setfillstyle(style, %d); fillpoly(4, poly) for each style:", lab_int(a, "color"));
    lab_trace_header(&r->trace, "style|name|looks like");
    for (int i = 0; i < 13; i++)
        lab_trace_row(&r->trace, "%d|%s|%s", i, style_names[i], style_desc[i]);
    return 0;
}

static void draw(const struct lab_args *a, const struct lab_result *r)
{
    static const char user[8] = { (char)0xCC, (char)0xCC, 0x33, 0x33, (char)0xCC, (char)0xCC, 0x33, 0x33 };
    int color = lab_int(a, "color");
    lab_caption(a->module);
    /* Four columns and four rows of cells filling the frame (156 x 110 at
     * 640x480); the patterns stay 8x8 pixels, as BGI's are. */
    struct lab_frame f;
    lab_frame_current(&f);
    double cw = (f.w - 28.0) / 4, ch = (f.bottom - f.top - 8.0) / 4;
    if (ch > cw * 110 / 156) /* cells may be wider (room for the names), never taller */
        ch = cw * 110 / 156;
    double sx = cw / 156, sy = ch / 110;
    settextstyle(DEFAULT_FONT, HORIZ_DIR, f.scale);
    for (int i = 0; i < 13; i++) {
        int col = i % 4, row = i / 4;
        double l = 14 + col * cw, t = f.top + 12 + row * ch;
        /* A quadrilateral like the manual's, in its own cell. */
        static const int quad[8] = { 10, 10, 140, 20, 120, 85, 20, 75 };
        int poly[8];
        for (int v = 0; v < 4; v++) {
            poly[2 * v] = lab_iround(l + quad[2 * v] * sx);
            poly[2 * v + 1] = lab_iround(t + quad[2 * v + 1] * sy);
        }
        if (i == 12)
            setfillpattern(user, color);
        else
            setfillstyle(i, color);
        setcolor(WHITE);
        fillpoly(4, poly);
        lab_label(lab_iround(l + 4 * sx), lab_iround(t + 88 * sy), LIGHTGRAY, "%d %s", i, style_names[i]);
    }
    settextstyle(DEFAULT_FONT, HORIZ_DIR, 1);
    (void)r;
}

static const struct lab_qa pre[] = {
    { "What does fillpoly do?",
      "It outlines a polygon in the current drawing colour and fills its inside with the current "
      "fill style and colour (setfillstyle or setfillpattern), by the even-odd rule." },
    { NULL, NULL }
};
static const struct lab_qa post[] = {
    { "What do you understand by polygon filling?",
      "Colouring all pixels inside a polygon boundary, in a solid colour or an 8x8 pattern; "
      "BGI does it with a scan-line algorithm (experiment 13)." },
    { "What is a Bezier curve?",
      "A parametric curve from control points, blending them with Bernstein polynomials; "
      "it passes through the first and last and is pulled towards the others." },
    { NULL, NULL }
};

const struct lab_module lab_module_fill_styles = {
    .name = "fill-styles",
    .number = "13.2",
    .title = "fillpoly with every fill style",
    .aim = "Fill the same polygon with each of the BGI fill styles, as the manual's program meant to.",
    .method = "for (style = EMPTY_FILL; style <= CLOSE_DOT_FILL; style++) { setfillstyle(style, colour); "
              "fillpoly(4, poly); } and setfillpattern for USER_FILL.",
    .pre = pre,
    .post = post,
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .compute = compute,
    .draw = draw,
};
