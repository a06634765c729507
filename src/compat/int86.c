/*
 * int86.c - dos.h's int86/int86x: the few BIOS and driver services lab
 * programs call by hand, on barebgi's own state. INT 33h is the Microsoft
 * mouse driver's interface (functions 0..8 as documented for it), INT 10h
 * the video BIOS (AH=0 set mode, AH=0x0F get mode). Everything else has no
 * meaning without DOS: carry set, a BUG: line, nothing changed.
 */
#include "dos.h"
#include "graphics.h"
#include "../bgi/internal.h"
#include "../input/input.h"

#define IN (&bgi_the_context.input)

static void ok(union REGS *r)
{
    r->x.cflag = 0;
    r->x.flags &= (unsigned short)~1u;
}

static void refuse(int intno, union REGS *r, const char *why)
{
    bgi_log_bug("int86(0x%02X) AX=0x%04X not served (%s): carry set, nothing done", intno,
                r->x.ax, why);
    r->x.cflag = 1;
    r->x.flags |= 1u;
}

static void mouse(union REGS *r)
{
    bgi_input *in = IN;
    switch (r->x.ax) {
    case 0: /* reset: installed? buttons */
        if (bgi_input_mouse_present(in)) {
            bgi_input_mouse_reset(in);
            r->x.ax = 0xFFFF;
            r->x.bx = 2;
        } else {
            r->x.ax = 0;
            r->x.bx = 0;
        }
        break;
    case 1:
        bgi_input_mouse_show(in, true);
        break;
    case 2:
        bgi_input_mouse_show(in, false);
        break;
    case 3: {
        unsigned b;
        int x, y;
        bgi_input_mouse_state(in, &b, &x, &y);
        r->x.bx = (unsigned short)b;
        r->x.cx = (unsigned short)x;
        r->x.dx = (unsigned short)y;
        break;
    }
    case 4:
        bgi_input_mouse_warp(in, (short)r->x.cx, (short)r->x.dx);
        break;
    case 7:
    case 8:
        bgi_input_mouse_limits(in, r->x.ax == 8, (short)r->x.cx, (short)r->x.dx);
        break;
    default:
        refuse(0x33, r, "mouse functions 0, 1, 2, 3, 4, 7 and 8 only");
        return;
    }
    ok(r);
}

/* BIOS video modes and the VGA driver's modes of the same screen. */
static int vga_mode_of(int bios)
{
    switch (bios) {
    case 0x0E: return VGALO;  /* 640x200, 16 colours */
    case 0x10: return VGAMED; /* 640x350 */
    case 0x12: return VGAHI;  /* 640x480 */
    }
    return -1;
}

static void video(union REGS *r)
{
    struct bgi *g = bgi_current();
    int ah = r->h.ah, al = r->h.al & 0x7f; /* bit 7: keep the screen (ignored) */
    if (ah == 0x0F) {
        static const int bios_of_vga[] = { 0x0E, 0x10, 0x12 };
        bool vga = g->graphics && g->driver == VGA && g->mode >= VGALO && g->mode <= VGAHI;
        r->h.al = (unsigned char)(vga ? bios_of_vga[g->mode] : g->graphics ? 0x12 : 0x03);
        r->h.ah = 80;
        r->h.bh = 0;
        ok(r);
        return;
    }
    if (ah != 0) {
        refuse(0x10, r, "only AH=0 set mode and AH=0x0F get mode");
        return;
    }
    if (al == 0x02 || al == 0x03 || al == 0x07) {
        if (g->graphics)
            bgi_restorecrtmode(g);
        ok(r);
        return;
    }
    int mode = vga_mode_of(al);
    if (mode < 0) {
        refuse(0x10, r, "modes 2, 3, 7, 0x0E, 0x10 and 0x12 only");
        return;
    }
    if (g->opened && g->driver == VGA) {
        bgi_setgraphmode(g, mode);
    } else {
        int gd = VGA, gm = mode;
        bgi_initgraph(g, &gd, &gm, "");
    }
    if (g->result != grOk) {
        refuse(0x10, r, "the graphics mode could not be set");
        return;
    }
    ok(r);
}

BGI_EXPORT int int86x(int intno, union REGS *in, union REGS *out, struct SREGS *seg)
{
    (void)seg; /* no segments here; no service below takes a pointer */
    if (!in || !out) {
        bgi_log_bug("int86(0x%02X): NULL registers", intno & 0xff);
        return 0;
    }
    union REGS r = *in;
    switch (intno) {
    case 0x33:
        mouse(&r);
        break;
    case 0x10:
        video(&r);
        break;
    default:
        refuse(intno, &r, "no DOS or BIOS here");
        break;
    }
    *out = r;
    return out->x.ax;
}

BGI_EXPORT int int86(int intno, union REGS *in, union REGS *out)
{
    return int86x(intno, in, out, NULL);
}
