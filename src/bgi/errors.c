/* errors.c - graphresult() and Borland's messages. */
#include <stdio.h>

#include "internal.h"

BGI_EXPORT int bgi_graphresult(struct bgi *g)
{
    int r = g->result;
    g->result = grOk;
    /* A page that could not get 32-bit cells for a COLOR() drew nothing;
     * the rasterisers cannot record it themselves, the page remembers. */
    for (int i = 0; i < BGI_MAX_PAGES; i++)
        if (g->pages[i].widen_failed) {
            g->pages[i].widen_failed = false;
            if (r == grOk)
                r = grNoLoadMem;
        }
    return r;
}

static const char *const messages[] = {
    [0] = "No error",
    [1] = "(BGI) graphics not installed",
    [2] = "Graphics hardware not detected",
    [3] = "Device driver file not found",
    [4] = "Invalid device driver file",
    [5] = "Not enough memory to load driver",
    [6] = "Out of memory in scan fill",
    [7] = "Out of memory in flood fill",
    [8] = "Font file not found",
    [9] = "Not enough memory to load font",
    [10] = "Invalid graphics mode for selected driver",
    [11] = "Graphics error",
    [12] = "Graphics I/O error",
    [13] = "Invalid font file",
    [14] = "Invalid font number",
    [15] = "Invalid device number",
    [16] = "Invalid printer initialize",
    [17] = "Printer module not linked",
    [18] = "Invalid File Version Number",
};

BGI_EXPORT char *grapherrormsg(int errorcode)
{
    static char unknown[40];
    if (errorcode <= 0 && errorcode >= -18)
        return (char *)messages[-errorcode];
    /* Borland returns a generic text for codes it does not know. */
    snprintf(unknown, sizeof unknown, "Graphics error (%d)", errorcode);
    return unknown;
}
