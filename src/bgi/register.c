/*
 * register.c - registerbgidriver and registerbgifont of linked-in objects.
 *
 * Turbo C's BGIOBJ turned EGAVGA.BGI and the .CHR fonts into objects a
 * program linked in and registered, so it needed no files at run time.
 * Here drivers and fonts are built in; the objects are functions (and
 * BGIOBJ /F's far arrays) of graphics.h whose addresses say which one was
 * meant. Borland's return values (Turbo C Reference Guide,
 * registerbgidriver/registerbgifont): the driver number or the font ID, or
 * a negative error code when the object is not a driver (grInvalidDriver)
 * or a font (grInvalidFont; grInvalidFontNum for a font the table has no
 * place for). A font's bytes in memory are parsed as a .CHR file is.
 */
#include <stddef.h>
#include <stdint.h>

#include "internal.h"
#include "../text/text.h"

BGI_EXPORT int bgi_registerbgidriver(struct bgi *g, const void *driver)
{
    static const struct { const void *object, *far; int number; } drivers[] = {
        {(const void *)EGAVGA_driver, EGAVGA_driver_far, VGA},
        {(const void *)CGA_driver, CGA_driver_far, CGA},
        {(const void *)Herc_driver, Herc_driver_far, HERCMONO},
        {(const void *)ATT_driver, ATT_driver_far, ATT400},
        {(const void *)PC3270_driver, PC3270_driver_far, PC3270},
        {(const void *)IBM8514_driver, IBM8514_driver_far, IBM8514},
    };
    for (size_t i = 0; driver && i < sizeof drivers / sizeof drivers[0]; i++)
        if (driver == drivers[i].object || driver == drivers[i].far)
            return drivers[i].number;
    /* a .BGI file the program read into memory: its header starts so (the
     * bytes are looked at one by one, as far as they match) */
    static const char sig[] = "pk\b\bBGI";
    const unsigned char *b = driver;
    size_t k = 0;
    while (b && k < sizeof sig - 1 && b[k] == (unsigned char)sig[k])
        k++;
    if (k == sizeof sig - 1)
        return VGA; /* DOS code cannot run here; the screen is VGA's */
    bgi_log_info("registerbgidriver: %s: grInvalidDriver", driver ? "not a BGI driver" : "NULL");
    bgi_seterr(g, grInvalidDriver);
    return grInvalidDriver;
}

BGI_EXPORT int bgi_registerbgifont(struct bgi *g, const void *font)
{
    /* the four objects of BGIOBJ: the fonts are built in */
    static void (*const objects[])(void) = {triplex_font, small_font, sansserif_font, gothic_font};
    static const int *const far_objects[] = {triplex_font_far, small_font_far, sansserif_font_far, gothic_font_far};
    static const int ids[] = {TRIPLEX_FONT, SMALL_FONT, SANS_SERIF_FONT, GOTHIC_FONT};
    for (size_t i = 0; font && i < sizeof ids / sizeof ids[0]; i++)
        if (font == (const void *)objects[i] || font == far_objects[i])
            return ids[i];
    /* else, as Borland's, the font header the pointer leads to: a .CHR's
     * bytes the program embeds or read itself (the length is the header's) */
    size_t len = font ? bgi_chr_size(font, SIZE_MAX) : 0;
    struct bgi_fonts *fonts = len ? bgi_fonts_of(g) : NULL;
    int r = !len ? grInvalidFont : fonts ? bgi_fonts_register(fonts, font, len) : grNoFontMem;
    if (r < 0) {
        if (r == grInvalidFont)
            bgi_log_info("registerbgifont: %s: grInvalidFont", !font ? "NULL" : len ? "a malformed .CHR font"
                                                                   : "not a Borland .CHR font in memory");
        bgi_seterr(g, r);
    }
    return r;
}
