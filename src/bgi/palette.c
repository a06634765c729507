/*
 * palette.c - colours as VGA had them: 16 palette registers holding 6-bit
 * values that select one of 256 DAC registers of 6-bit red, green and blue.
 * Pixels store indices, so changing either level recolours what is already
 * on the screen. The lut (index -> 0x00RRGGBB) is what display backends use.
 */
#include <string.h>

#include "internal.h"
#include "modes.h"

static const struct palettetype default_palette = {
    16, { 0, 1, 2, 3, 4, 5, 20, 7, 56, 57, 58, 59, 60, 61, 62, 63 }
};

/* The CGA 4-colour palettes C0..C3 (colours 1..3, as default palette indices). */
static const uint8_t cga_sets[4][3] = {
    { LIGHTGREEN, LIGHTRED, YELLOW },
    { LIGHTCYAN, LIGHTMAGENTA, WHITE },
    { GREEN, RED, BROWN },
    { CYAN, MAGENTA, LIGHTGRAY },
};

/* The VGA BIOS DAC after a 16-colour mode set: registers 0..63 hold the 64
 * EGA colours (bits 0-2 = blue, green, red at 2/3 intensity; bits 3-5 the
 * same at 1/3); the rest a grey ramp and a 6x6x6 colour cube for 256-colour modes. */
void bgi_palette_reset(struct bgi *g)
{
    for (int i = 0; i < 64; i++) {
        g->dac[i][0] = (uint8_t)(((i >> 2) & 1) * 42 + ((i >> 5) & 1) * 21);
        g->dac[i][1] = (uint8_t)(((i >> 1) & 1) * 42 + ((i >> 4) & 1) * 21);
        g->dac[i][2] = (uint8_t)((i & 1) * 42 + ((i >> 3) & 1) * 21);
    }
    for (int i = 64; i < 256; i++) {
        int k = i - 64;
        if (k < 216) {
            g->dac[i][0] = (uint8_t)(k / 36 * 63 / 5);
            g->dac[i][1] = (uint8_t)(k / 6 % 6 * 63 / 5);
            g->dac[i][2] = (uint8_t)(k % 6 * 63 / 5);
        } else {
            uint8_t v = (uint8_t)((k - 216) * 63 / 39);
            g->dac[i][0] = g->dac[i][1] = g->dac[i][2] = v;
        }
    }
    memcpy(g->palette, default_palette.colors, 16);
    g->lut_dirty = true;
}

static uint32_t dac_rgb(const struct bgi *g, int reg)
{
    /* 6 -> 8 bits by replicating the top bits, so 63 gives 255. */
    uint32_t r = g->dac[reg][0], gr = g->dac[reg][1], b = g->dac[reg][2];
    r = (r << 2) | (r >> 4);
    gr = (gr << 2) | (gr >> 4);
    b = (b << 2) | (b >> 4);
    return (r << 16) | (gr << 8) | b;
}

const uint32_t *bgi_palette_lut(struct bgi *g)
{
    if (!g->lut_dirty)
        return g->lut;
    int colors = g->maxcolor + 1;
    for (int i = 0; i < 256; i++)
        g->lut[i] = colors == 256 ? dac_rgb(g, i) : 0;
    if (colors == 16) {
        for (int i = 0; i < 16; i++)
            g->lut[i] = dac_rgb(g, g->palette[i] & 63);
    } else if (colors == 4) {
        const bgi_mode_info *m = bgi_mode_lookup(g->driver, g->mode);
        int set = m && m->cga_palette >= 0 ? m->cga_palette : 1;
        g->lut[0] = dac_rgb(g, g->palette[0] & 63);
        for (int i = 0; i < 3; i++)
            g->lut[i + 1] = dac_rgb(g, default_palette.colors[cga_sets[set][i]]);
    } else if (colors == 2) {
        g->lut[0] = dac_rgb(g, g->palette[0] & 63);
        g->lut[1] = dac_rgb(g, 63);
    }
    g->lut_dirty = false;
    return g->lut;
}

static void palette_changed(struct bgi *g)
{
    g->lut_dirty = true;
    /* Every pixel of that colour changes: the whole visible page is damaged. */
    bgi_canvas_repaint_all(&g->pages[g->visual]);
    bgi_drawn(g);
}

BGI_EXPORT void bgi_setcolor(struct bgi *g, int color)
{
    if (!bgi_ready(g))
        return;
    g->color = color;
}

BGI_EXPORT int bgi_getcolor(struct bgi *g) { return g->color; }

BGI_EXPORT void bgi_setbkcolor(struct bgi *g, int color)
{
    if (!bgi_ready(g))
        return;
    if (bgi_is_rgb(color)) {
        /* True colour background: the nearest we can do is clear to it later;
         * keep palette entry 0 and remember the value. */
        g->bkcolor = color;
        return;
    }
    if (color < 0 || color > 15) {
        bgi_seterr(g, grError);
        return;
    }
    g->bkcolor = color;
    g->palette[0] = (uint8_t)default_palette.colors[color];
    palette_changed(g);
}

BGI_EXPORT int bgi_getbkcolor(struct bgi *g) { return g->bkcolor; }

BGI_EXPORT void bgi_setpalette(struct bgi *g, int colornum, int color)
{
    if (!bgi_ready(g))
        return;
    if (colornum < 0 || colornum > 15 || color < 0 || color > 63) {
        bgi_seterr(g, grError);
        return;
    }
    g->palette[colornum] = (uint8_t)color;
    palette_changed(g);
}

BGI_EXPORT void bgi_setallpalette(struct bgi *g, const struct palettetype *pal)
{
    if (!bgi_ready(g))
        return;
    if (!pal) {
        bgi_seterr(g, grError);
        return;
    }
    int n = pal->size > 16 ? 16 : pal->size;
    for (int i = 0; i < n; i++) {
        int c = pal->colors[i];
        if (c == -1)
            continue; /* -1 leaves the entry as it is */
        if (c < 0 || c > 63) {
            bgi_seterr(g, grError);
            continue;
        }
        g->palette[i] = (uint8_t)c;
    }
    palette_changed(g);
}

BGI_EXPORT void bgi_setrgbpalette(struct bgi *g, int colornum, int r, int gr, int b)
{
    if (!bgi_ready(g))
        return;
    if (colornum < 0 || colornum > 255) {
        bgi_seterr(g, grError);
        return;
    }
    r &= 0xff;
    gr &= 0xff;
    b &= 0xff;
    /* The DAC takes 6-bit levels (0..63). Programs written for 8-bit levels
     * pass larger values: then all three are taken as 8-bit (top 6 bits). */
    if (r > 63 || gr > 63 || b > 63) {
        r >>= 2;
        gr >>= 2;
        b >>= 2;
    }
    g->dac[colornum][0] = (uint8_t)r;
    g->dac[colornum][1] = (uint8_t)gr;
    g->dac[colornum][2] = (uint8_t)b;
    palette_changed(g);
}

BGI_EXPORT void bgi_getpalette(struct bgi *g, struct palettetype *pal)
{
    if (!pal)
        return;
    pal->size = 16;
    for (int i = 0; i < 16; i++)
        pal->colors[i] = (signed char)g->palette[i];
}

BGI_EXPORT int bgi_getpalettesize(struct bgi *g) { return g->maxcolor >= 15 ? 16 : g->maxcolor + 1; }

BGI_EXPORT struct palettetype *getdefaultpalette(void)
{
    /* A copy, so a program writing through the pointer cannot change the defaults. */
    static struct palettetype copy;
    copy = default_palette;
    return &copy;
}
