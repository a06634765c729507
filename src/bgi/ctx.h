/*
 * ctx.h - the one context struct behind the native API (struct bgi).
 *
 * Only the library's own files see this layout; programs get an opaque
 * pointer from <barebgi.h>. graphics.h keeps a single current context.
 */
#ifndef BAREBGI_CTX_H
#define BAREBGI_CTX_H

#include <stdbool.h>
#include <stdint.h>

#include "../canvas/canvas.h"
#include "../display/display.h"
#include "../input/input.h"
#include "../textlayer/textlayer.h"

#define BGI_MAX_PAGES 4

struct bgi_fonts;

typedef struct bgi_text_state {
    int font, direction, charsize;
    int horiz, vert;
    int multx, divx, multy, divy; /* setusercharsize, used when charsize == 0 */
} bgi_text_state;

struct bgi {
    bool graphics;      /* between initgraph/setgraphmode and closegraph/restorecrtmode */
    bool opened;        /* display and pages exist */
    int driver, mode;
    int w, h;           /* logical screen size */
    int maxcolor;       /* 15 for 16-colour modes, 1 for mono, 3 for CGA */
    int result;         /* graphresult() */

    bgi_canvas pages[BGI_MAX_PAGES];
    int npages, active, visual;
    bgi_display display;
    uint64_t last_present_ms;
    unsigned drawn_calls;
    uint64_t present_cost_us;  /* how long the last present took (real time) */

    /* drawing state */
    int color, bkcolor;
    int cpx, cpy;                  /* current position, viewport-relative */
    int vp_left, vp_top, vp_right, vp_bottom, vp_clip;
    bgi_rect clip;                 /* the viewport when clipping, else the screen (bgi_viewport_set) */
    int linestyle, thickness, writemode;
    unsigned upattern;
    int fillpattern, fillcolor;
    uint8_t userfill[8];
    bgi_text_state text;
    int xasp, yasp;
    int arc_x, arc_y, arc_xs, arc_ys, arc_xe, arc_ye;
    struct bgi_fonts *fonts;

    /* colour: palette entries (0..63 on VGA) and the 256-entry DAC (6 bits each) */
    uint8_t palette[16];
    uint8_t dac[256][3];
    uint32_t lut[256];  /* index -> 0x00RRGGBB, derived from palette + dac */
    bool lut_dirty;

    /* input and time */
    bgi_input input;
    uint64_t vclock_ms;       /* virtual clock (memory backend) */
    bool idle;                /* input exhausted: waiting calls count virtual idle time */
    uint64_t idle_since_ms;   /* virtual clock when the input ran out */
    uint64_t idle_esc_ms;     /* virtual clock of the last Esc given to a kbhit loop */
    bool realtime;            /* BGI_REALTIME=1 or a real display: delay() sleeps */
    char *snapshot_path;      /* BGI_SNAPSHOT */

    /* DOS-style text on the graphics screen (real displays with stdout on the console) */
    bgi_textlayer textlayer;
    bool textlayer_on;
    bool textlayer_parked;     /* detached by restorecrtmode, back at setgraphmode */
};

#endif
