/*
 * register.c - registerbgidriver and registerbgifont of linked-in objects.
 *
 * Turbo C's BGIOBJ turned EGAVGA.BGI and the .CHR fonts into objects a
 * program linked in and registered, so it needed no files at run time.
 * Here drivers and fonts are built in; the objects are functions of
 * graphics.h whose addresses say which one was meant. Borland's return
 * values (Turbo C Reference Guide, registerbgidriver/registerbgifont): the
 * driver number or the font ID, or a negative error code when the object is
 * not a driver (grInvalidDriver) or a font (grInvalidFont).
 */
#include <stddef.h>

#include "internal.h"

BGI_EXPORT int bgi_registerbgidriver(struct bgi *g, const void *driver)
{
    if (!driver) {
        bgi_seterr(g, grInvalidDriver);
        return grInvalidDriver;
    }
    return VGA; /* the one driver there is, whatever was linked in */
}

BGI_EXPORT int bgi_registerbgifont(struct bgi *g, const void *font)
{
    /* Borland checks the font header the pointer leads to; here only the
     * four objects of BGIOBJ are fonts */
    static void (*const objects[])(void) = {triplex_font, small_font, sansserif_font, gothic_font};
    static const int ids[] = {TRIPLEX_FONT, SMALL_FONT, SANS_SERIF_FONT, GOTHIC_FONT};
    for (size_t i = 0; font && i < sizeof ids / sizeof ids[0]; i++)
        if (font == (const void *)objects[i])
            return ids[i];
    bgi_seterr(g, grInvalidFont);
    return grInvalidFont;
}
