/*
 * fbdev.c - the Linux framebuffer device (/dev/fb0, or BGI_FBDEV).
 *
 * Uses the mode that is set (no mode change), maps the framebuffer and writes
 * converted rows into it; never reads the mapping (uncached on ARM boards).
 * Double-buffers by panning only where the virtual height holds two screens
 * and a test pan really moves the display; otherwise draws in place.
 */
#include "display.h"

#include <errno.h>
#include <fcntl.h>
#include <linux/fb.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include "convert.h"
#include "../base/log.h"
#include "../console/console.h"

typedef struct fbdev {
    int fd;
    uint8_t *map;
    size_t maplen;
    struct fb_var_screeninfo var_saved; /* restored at close */
    struct fb_var_screeninfo var;       /* ours */
    bgi_converter cv[2];                /* one per buffer (base differs) */
    int nbuf, back;                     /* back: the buffer drawn next (pan mode) */
    bgi_rect stale[2];                  /* what buffer i misses of the newest frame */
    bgi_cursor_drawn cursor[2];         /* where buffer i shows the mouse cursor */
    bool console;
    volatile sig_atomic_t lost;         /* the screen was taken away and given back */
} fbdev;

static int pan_to(fbdev *f, int yoffset)
{
    struct fb_var_screeninfo v = f->var;
    v.xoffset = 0;
    v.yoffset = (unsigned)yoffset;
    v.activate = FB_ACTIVATE_VBL;
    if (ioctl(f->fd, FBIOPAN_DISPLAY, &v) != 0)
        return -errno;
    struct fb_var_screeninfo now;
    if (ioctl(f->fd, FBIOGET_VSCREENINFO, &now) != 0 || now.yoffset != (unsigned)yoffset)
        return -EIO; /* accepted but did not move: not real panning */
    f->var.xoffset = 0;
    f->var.yoffset = (unsigned)yoffset;
    return 0;
}

/* ---- console hooks (signal context) ---- */
static void fb_release(void *ctx) { (void)ctx; }
static void fb_acquire(void *ctx)
{
    fbdev *f = ctx;
    struct fb_var_screeninfo v = f->var;
    v.activate = FB_ACTIVATE_NOW | FB_ACTIVATE_FORCE;
    ioctl(f->fd, FBIOPUT_VSCREENINFO, &v);
    f->lost = 1;
}
static void fb_restore(void *ctx)
{
    fbdev *f = ctx;
    struct fb_var_screeninfo v = f->var_saved;
    v.activate = FB_ACTIVATE_NOW;
    ioctl(f->fd, FBIOPUT_VSCREENINFO, &v);
}

static void fbdev_free(fbdev *f)
{
    for (int i = 0; i < 2; i++)
        bgi_converter_free(&f->cv[i]);
    if (f->map && f->map != MAP_FAILED)
        munmap(f->map, f->maplen);
    if (f->fd >= 0)
        close(f->fd);
    free(f);
}

static int fbdev_open(bgi_display *d, int w, int h, char *why, size_t whylen)
{
    const char *path = getenv("BGI_FBDEV");
    if (!path || !*path)
        path = "/dev/fb0";
    fbdev *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(why, whylen, "out of memory");
        return -ENOMEM;
    }
    f->fd = open(path, O_RDWR | O_CLOEXEC);
    if (f->fd < 0) {
        int e = errno;
        snprintf(why, whylen, "%s: %s%s", path, strerror(e),
                 e == EACCES || e == EPERM ? " (add the user to the video group)" : "");
        fbdev_free(f);
        return -e;
    }
    struct fb_fix_screeninfo fix;
    if (ioctl(f->fd, FBIOGET_FSCREENINFO, &fix) != 0 ||
        ioctl(f->fd, FBIOGET_VSCREENINFO, &f->var_saved) != 0) {
        int e = errno;
        snprintf(why, whylen, "%s: not a framebuffer device (%s)", path, strerror(e));
        fbdev_free(f);
        return -ENODEV;
    }
    f->var = f->var_saved;
    const struct fb_var_screeninfo *v = &f->var;
    bgi_pixfmt fmt = BGI_PIX_NONE;
    if (fix.type == FB_TYPE_PACKED_PIXELS &&
        (fix.visual == FB_VISUAL_TRUECOLOR || fix.visual == FB_VISUAL_DIRECTCOLOR))
        fmt = bgi_pixfmt_from_bitfields((int)v->bits_per_pixel, (int)v->red.offset,
                                        (int)v->red.length, (int)v->green.offset,
                                        (int)v->green.length, (int)v->blue.offset,
                                        (int)v->blue.length);
    if (fmt == BGI_PIX_NONE) {
        snprintf(why, whylen,
                 "%s: unsupported pixel format (%u bpp, type %u, visual %u, red %u:%u green "
                 "%u:%u blue %u:%u)",
                 path, v->bits_per_pixel, fix.type, fix.visual, v->red.offset, v->red.length,
                 v->green.offset, v->green.length, v->blue.offset, v->blue.length);
        fbdev_free(f);
        return -ENOTSUP;
    }
    int bpp = bgi_pixfmt_bytes(fmt);
    if (v->xres == 0 || v->yres == 0 || fix.line_length < v->xres * (unsigned)bpp ||
        v->xres_virtual < v->xres || v->yres_virtual < v->yres) {
        snprintf(why, whylen, "%s: odd geometry %ux%u (virtual %ux%u, line %u bytes)", path,
                 v->xres, v->yres, v->xres_virtual, v->yres_virtual, fix.line_length);
        fbdev_free(f);
        return -EINVAL;
    }
    f->maplen = fix.smem_len ? fix.smem_len : (size_t)fix.line_length * v->yres_virtual;
    if (f->maplen < (size_t)fix.line_length * v->yres) {
        snprintf(why, whylen, "%s: framebuffer memory (%zu bytes) smaller than the screen",
                 path, f->maplen);
        fbdev_free(f);
        return -EINVAL;
    }
    f->map = mmap(NULL, f->maplen, PROT_READ | PROT_WRITE, MAP_SHARED, f->fd, 0);
    if (f->map == MAP_FAILED) {
        int e = errno;
        snprintf(why, whylen, "%s: mmap: %s", path, strerror(e));
        f->map = NULL;
        fbdev_free(f);
        return -e;
    }

    bgi_console_hooks hooks = { fb_release, fb_acquire, fb_restore, f, &d->suspended, &d->redraw };
    char cwhy[200] = "";
    int crc = bgi_console_open(&hooks, cwhy, sizeof cwhy);
    if (crc == 0) {
        f->console = true;
    } else if (crc == -EBUSY) { /* a live program on this console: never draw over it */
        snprintf(why, whylen, "%s", cwhy);
        fbdev_free(f);
        return crc;
    } else if (d->probing) {
        /* auto: drawing under someone else's screen (X, a remote shell) is wrong. */
        snprintf(why, whylen, "%s (set BGI_BACKEND=fbdev to draw anyway)", cwhy);
        fbdev_free(f);
        return crc;
    } else {
        bgi_log_info("fbdev: %s; drawing without owning the console", cwhy);
    }

    /* Two buffers only where panning really works; the display starts at 0,0. */
    f->nbuf = 1;
    size_t screen = (size_t)fix.line_length * v->yres;
    const char *pan = getenv("BGI_FBDEV_PAN");
    if ((!pan || strcmp(pan, "0") != 0) && fix.ypanstep && v->yres_virtual >= 2 * v->yres &&
        f->maplen >= 2 * screen && pan_to(f, (int)v->yres) == 0 && pan_to(f, 0) == 0)
        f->nbuf = 2;
    else if (v->xoffset || v->yoffset)
        pan_to(f, 0); /* fbcon may have scrolled by panning; when this fails we draw there */

    for (int i = 0; i < f->nbuf; i++) {
        size_t off = i ? screen : (size_t)f->var.yoffset * fix.line_length +
                                      (size_t)f->var.xoffset * (size_t)bpp;
        bgi_surface s = { f->map + off, fix.line_length, (int)v->xres, (int)v->yres, fmt };
        int rc = bgi_converter_init(&f->cv[i], &s, w, h, 0);
        if (rc) {
            snprintf(why, whylen, "%s: %s", path, strerror(-rc));
            if (f->console)
                bgi_console_close();
            fbdev_free(f);
            return rc;
        }
        bgi_convert_clear(&f->cv[i]);
        f->stale[i] = bgi_rect_empty();
    }
    f->back = f->nbuf == 2 ? 1 : 0;
    ioctl(f->fd, FBIOBLANK, FB_BLANK_UNBLANK);

    d->priv = f;
    d->dev_w = (int)v->xres;
    d->dev_h = (int)v->yres;
    d->scale = f->cv[0].scale;
    d->ox = f->cv[0].ox;
    d->oy = f->cv[0].oy;
    d->format = bgi_pixfmt_name(fmt);
    bgi_log_debug("fbdev: %s %ux%u %s, line %u bytes, %d buffer(s), scale %d", path, v->xres,
                  v->yres, d->format, fix.line_length, f->nbuf, d->scale);
    return 0;
}

static int fbdev_present(bgi_display *d, const bgi_canvas *page, const uint32_t *lut,
                         bgi_rect r, bool whole)
{
    fbdev *f = d->priv;
    (void)whole;
    int rc = 0;
    bgi_console_lock();
    if (d->suspended)
        goto out;
    bgi_rect all = { 0, 0, page->w - 1, page->h - 1 };
    if (f->lost) {
        f->lost = 0;
        for (int i = 0; i < f->nbuf; i++) {
            bgi_convert_clear(&f->cv[i]);
            f->cursor[i].shown = false;
            f->stale[i] = all;
        }
    }
    int b = f->back;
    bgi_rect todo = bgi_rect_union(r, f->stale[b]);
    bgi_convert_with_cursor(&f->cv[b], page, lut, todo, &f->cursor[b], d->cursor_shown,
                            d->cursor_x, d->cursor_y);
    f->stale[b] = bgi_rect_empty();
    if (f->nbuf == 2) {
        f->stale[1 - b] = bgi_rect_union(f->stale[1 - b], r);
        if (pan_to(f, b ? (int)f->var.yres : 0) != 0) {
            /* Panning stopped working: show buffer 0 and draw there from now on. */
            f->nbuf = 1;
            f->back = 0;
            pan_to(f, 0);
            f->stale[0] = all;
            bgi_convert_with_cursor(&f->cv[0], page, lut, all, &f->cursor[0], d->cursor_shown,
                                    d->cursor_x, d->cursor_y);
            f->stale[0] = bgi_rect_empty();
        } else {
            f->back = 1 - b;
        }
    }
out:
    bgi_console_unlock();
    return rc;
}

static void fbdev_close(bgi_display *d)
{
    fbdev *f = d->priv;
    if (!f)
        return;
    if (f->console)
        bgi_console_close(); /* runs fb_restore */
    else
        fb_restore(f);
    fbdev_free(f);
    d->priv = NULL;
}

static void fbdev_suspend(bgi_display *d)
{
    fbdev *f = d->priv;
    if (f->console)
        bgi_console_close();
    else
        fb_restore(f);
    f->console = false;
    d->suspended = true;
}

static int fbdev_resume(bgi_display *d)
{
    fbdev *f = d->priv;
    char why[200] = "";
    bgi_console_hooks hooks = { fb_release, fb_acquire, fb_restore, f, &d->suspended, &d->redraw };
    if (bgi_console_open(&hooks, why, sizeof why) == 0)
        f->console = true;
    fb_acquire(f);
    if (f->nbuf == 2)
        pan_to(f, f->back ? 0 : (int)f->var.yres);
    d->suspended = false;
    d->redraw = true;
    return 0;
}

const bgi_backend_ops bgi_backend_fbdev = {
    .name = "fbdev",
    .open = fbdev_open,
    .close = fbdev_close,
    .present = fbdev_present,
    .suspend = fbdev_suspend,
    .resume = fbdev_resume,
    .refresh_ms = 16,
};
