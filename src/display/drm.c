/*
 * drm.c - DRM/KMS: two dumb buffers, page flips on vsync (drmHandleEvent),
 * the CRTC saved at start and restored at close. With one buffer
 * (BGI_DRM_BUFFERS=1, or flips refused) it draws in place and calls
 * drmModeDirtyFB (bochs answers -ENOSYS: harmless).
 *
 * The buffers are written, never read: each present converts the damage
 * from the page in system memory; with two buffers the back buffer also gets
 * what changed in the frame before (its stale rectangle).
 */
#include "display.h"

#include <drm_fourcc.h>
#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include "drm-priv.h"
#include "../base/log.h"
#include "../console/console.h"

/* ---- buffers ---- */

static void buf_destroy(drm_out *o, drm_buf *b)
{
    bgi_converter_free(&b->cv);
    if (b->map)
        munmap(b->map, b->size);
    if (b->fb_id)
        drmModeRmFB(o->fd, b->fb_id);
    if (b->handle)
        drmModeDestroyDumbBuffer(o->fd, b->handle);
    memset(b, 0, sizeof *b);
}

static int buf_create(drm_out *o, drm_buf *b, int lw, int lh)
{
    int bpp = bgi_pixfmt_bytes(o->fmt);
    uint32_t w = o->mode.hdisplay, h = o->mode.vdisplay;
    memset(b, 0, sizeof *b);
    if (drmModeCreateDumbBuffer(o->fd, w, h, (uint32_t)bpp * 8, 0, &b->handle, &b->pitch,
                                &b->size) != 0)
        return -errno;
    uint32_t handles[4] = { b->handle }, pitches[4] = { b->pitch }, offsets[4] = { 0 };
    if (drmModeAddFB2(o->fd, w, h, o->fourcc, handles, pitches, offsets, &b->fb_id, 0) != 0) {
        int e = -errno;
        b->fb_id = 0;
        buf_destroy(o, b);
        return e;
    }
    uint64_t off = 0;
    if (drmModeMapDumbBuffer(o->fd, b->handle, &off) != 0) {
        int e = -errno;
        buf_destroy(o, b);
        return e;
    }
    void *m = mmap(NULL, b->size, PROT_READ | PROT_WRITE, MAP_SHARED, o->fd, (off_t)off);
    if (m == MAP_FAILED) {
        int e = -errno;
        buf_destroy(o, b);
        return e;
    }
    b->map = m;
    bgi_surface s = { b->map, b->pitch, (int)w, (int)h, o->fmt };
    int rc = bgi_converter_init(&b->cv, &s, lw, lh, 0);
    if (rc) {
        buf_destroy(o, b);
        return rc;
    }
    bgi_convert_clear(&b->cv);
    b->stale = bgi_rect_empty();
    return 0;
}

static int set_crtc(drm_out *o, int i)
{
    return drmModeSetCrtc(o->fd, o->crtc_id, o->buf[i].fb_id, 0, 0, &o->conn_id, 1, &o->mode);
}

/* ---- flips ---- */

static void on_flip(int fd, unsigned seq, unsigned sec, unsigned usec, void *data)
{
    (void)fd; (void)seq; (void)sec; (void)usec;
    ((drm_out *)data)->flip_pending = false;
}

/* Waits (up to ~100 ms: a vblank that never comes must not hang us) for the
 * pending flip, so the buffer it leaves may be drawn into. */
static void wait_flip(drm_out *o)
{
    drmEventContext ev = { .version = 2, .page_flip_handler = on_flip };
    for (int tries = 0; o->flip_pending && tries < 10; tries++) {
        struct pollfd p = { .fd = o->fd, .events = POLLIN };
        int n = poll(&p, 1, 10);
        if (n > 0)
            drmHandleEvent(o->fd, &ev);
        else if (n < 0 && errno != EINTR)
            break;
    }
    o->flip_pending = false;
}

/* ---- console hooks (signal context: ioctls only) ---- */

static void drm_release(void *ctx)
{
    drm_out *o = ctx;
    o->released = 1;
    drmDropMaster(o->fd);
}

static void drm_acquire(void *ctx)
{
    drm_out *o = ctx;
    drmSetMaster(o->fd);
    set_crtc(o, o->front);
    o->released = 0;
    o->lost = 1;
}

static void drm_restore(void *ctx)
{
    drm_out *o = ctx;
    drmModeCrtc *c = o->saved;
    if (!c)
        return;
    if (c->mode_valid && c->buffer_id)
        drmModeSetCrtc(o->fd, c->crtc_id, c->buffer_id, c->x, c->y, &o->conn_id, 1, &c->mode);
    else
        drmModeSetCrtc(o->fd, c->crtc_id, 0, 0, 0, NULL, 0, NULL);
}

/* ---- backend ---- */

static void drm_free(drm_out *o)
{
    for (int i = 0; i < 2; i++)
        buf_destroy(o, &o->buf[i]);
    if (o->saved)
        drmModeFreeCrtc(o->saved);
    if (o->fd >= 0)
        close(o->fd);
    free(o->modes);
    free(o);
}

static bool no_memory(int rc) { return rc == -ENOMEM || rc == -ENOSPC || rc == -E2BIG; }

/* The buffers for o->mode, and buffer 0 on the screen. With two buffers
 * that do not fit in video memory together, one (said once). Returns 0, or
 * a negative errno with why[] (no buffer left). */
static int show_mode(drm_out *o, int w, int h, int nbuf, char *why, size_t whylen)
{
    o->nbuf = nbuf;
    for (int i = 0; i < o->nbuf; i++) {
        int rc = buf_create(o, &o->buf[i], w, h);
        if (rc && i == 1) { /* one buffer will do */
            bgi_log_info("drm: %s: no memory for a second %ux%u buffer (%s); drawing into one",
                         o->path, o->mode.hdisplay, o->mode.vdisplay, strerror(-rc));
            o->nbuf = 1;
        } else if (rc) {
            snprintf(why, whylen, "%s: dumb buffer %ux%u %s: %s", o->path, o->mode.hdisplay,
                     o->mode.vdisplay, bgi_pixfmt_name(o->fmt), strerror(-rc));
            return rc;
        }
    }
    o->front = 0;
    if (set_crtc(o, 0) == 0)
        return 0;
    int e = errno;
    if (o->nbuf == 2 && no_memory(-e)) {
        buf_destroy(o, &o->buf[1]);
        o->nbuf = 1;
        if (set_crtc(o, 0) == 0) {
            bgi_log_info("drm: %s: two %ux%u buffers do not fit in video memory (%s); "
                         "drawing into one", o->path, o->mode.hdisplay, o->mode.vdisplay,
                         strerror(e));
            return 0;
        }
        e = errno;
    }
    snprintf(why, whylen, "%s: setting mode %ux%u: %s", o->path, o->mode.hdisplay,
             o->mode.vdisplay, strerror(e));
    return -e;
}

static int drm_open(bgi_display *d, int w, int h, char *why, size_t whylen)
{
    drm_out *o = calloc(1, sizeof *o);
    if (!o) {
        snprintf(why, whylen, "out of memory");
        return -ENOMEM;
    }
    int rc = bgi_drm_setup(o, w, h, why, whylen);
    if (rc == -EBUSY && !bgi_console_own_vt())
        rc = -EPERM; /* not on a console (a desktop's terminal): auto may try the others */
    d->refused_setting = rc == -EINVAL;
    if (rc) {
        free(o);
        return rc;
    }
    o->saved = drmModeGetCrtc(o->fd, o->crtc_id);

    bgi_console_hooks hooks = { drm_release, drm_acquire, drm_restore, o, &d->suspended, &d->redraw };
    char cwhy[200] = "";
    rc = bgi_console_open(&hooks, cwhy, sizeof cwhy);
    if (rc == 0) {
        o->console = true;
    } else if (rc == -EBUSY) { /* a live program on this console: never draw over it */
        snprintf(why, whylen, "%s", cwhy);
        drm_free(o);
        return rc;
    } else if (d->probing) {
        snprintf(why, whylen, "%s (set BGI_BACKEND=drm to draw anyway)", cwhy);
        drm_free(o);
        return rc;
    } else {
        bgi_log_info("drm: %s; drawing without owning the console", cwhy);
    }

    const char *nb = getenv("BGI_DRM_BUFFERS");
    int nbuf = nb && strcmp(nb, "1") == 0 ? 1 : 2;
    /* A mode whose one buffer does not fit either: the next smaller one. */
    while ((rc = show_mode(o, w, h, nbuf, why, whylen)) != 0) {
        unsigned ow = o->mode.hdisplay, oh = o->mode.vdisplay;
        for (int i = 0; i < 2; i++)
            buf_destroy(o, &o->buf[i]);
        if (!no_memory(rc) || !bgi_drm_smaller_mode(o, w, h))
            break;
        bgi_log_info("drm: %s: %ux%u does not fit in video memory (%s); trying %ux%u", o->path,
                     ow, oh, strerror(-rc), o->mode.hdisplay, o->mode.vdisplay);
    }
    if (rc) {
        if (o->console)
            bgi_console_close(); /* restores the saved CRTC too */
        else
            drm_restore(o);
        drm_free(o);
        return rc;
    }
    d->priv = o;
    d->dev_w = o->mode.hdisplay;
    d->dev_h = o->mode.vdisplay;
    d->scale = o->buf[0].cv.scale;
    d->ox = o->buf[0].cv.ox;
    d->oy = o->buf[0].cv.oy;
    d->format = bgi_pixfmt_name(o->fmt);
    bgi_log_debug("drm: %s %ux%u@%u %s, %d buffer(s), scale %d", o->path, o->mode.hdisplay,
                  o->mode.vdisplay, o->mode.vrefresh, d->format, o->nbuf, d->scale);
    return 0;
}

/* From two buffers to one: the one on the screen becomes buffer 0, the
 * other is freed (its video memory may be what was missing). */
static void one_buffer(drm_out *o)
{
    if (o->front == 1) {
        drm_buf t = o->buf[0];
        o->buf[0] = o->buf[1];
        o->buf[1] = t;
        o->front = 0;
    }
    buf_destroy(o, &o->buf[1]);
    o->nbuf = 1;
}

static void dirty(drm_out *o, drm_buf *b, bgi_rect r)
{
    bgi_rect dr = bgi_convert_device_rect(&b->cv, r);
    if (bgi_rect_is_empty(dr))
        return;
    drmModeClip clip = { (uint16_t)dr.x0, (uint16_t)dr.y0, (uint16_t)(dr.x1 + 1),
                         (uint16_t)(dr.y1 + 1) };
    drmModeDirtyFB(o->fd, b->fb_id, &clip, 1); /* -ENOSYS on bochs: nothing to flush */
}

static int drm_present(bgi_display *d, const bgi_canvas *page, const uint32_t *lut, bgi_rect r,
                       bool whole)
{
    drm_out *o = d->priv;
    (void)whole;
    int rc = 0;
    bgi_console_lock();
    if (d->suspended || o->released)
        goto out;
    bgi_rect all = { 0, 0, page->w - 1, page->h - 1 };
    if (o->lost) {
        o->lost = 0;
        o->flip_pending = false; /* events of before the switch are gone */
        for (int i = 0; i < o->nbuf; i++)
            o->buf[i].stale = all;
    }
    if (o->nbuf == 1) {
        drm_buf *b = &o->buf[0];
        bgi_rect todo = bgi_convert_with_cursor(&b->cv, page, lut, bgi_rect_union(r, b->stale),
                                                &b->cursor, d->cursor_shown, d->cursor_x,
                                                d->cursor_y);
        b->stale = bgi_rect_empty();
        dirty(o, b, todo);
        goto out;
    }
    wait_flip(o);
    int bi = 1 - o->front;
    drm_buf *b = &o->buf[bi];
    bgi_convert_with_cursor(&b->cv, page, lut, bgi_rect_union(r, b->stale), &b->cursor,
                            d->cursor_shown, d->cursor_x, d->cursor_y);
    b->stale = bgi_rect_empty();
    o->buf[o->front].stale = bgi_rect_union(o->buf[o->front].stale, r);
    if (drmModePageFlip(o->fd, o->crtc_id, b->fb_id, DRM_MODE_PAGE_FLIP_EVENT, o) == 0) {
        o->flip_pending = true;
        o->front = bi;
    } else {
        int flip_err = errno;
        if (set_crtc(o, bi) == 0) {
            /* No flips here (or refused once): show it by mode set, draw in place from now on. */
            bgi_log_debug("drm: page flip failed (%s); drawing into one buffer", strerror(flip_err));
            o->front = bi;
        } else {
            /* Neither flip nor mode set can show the back buffer: typically
             * no video memory to pin a second one (bochs with 16 MB at
             * 1680x1050, small-VRAM server chips). The front buffer is on
             * the screen: free the other and draw in place. */
            bgi_log_info("drm: %s: cannot show a second buffer at %ux%u (page flip: %s; "
                         "mode set: %s); drawing into the one on the screen",
                         o->path, o->mode.hdisplay, o->mode.vdisplay, strerror(flip_err),
                         strerror(errno));
        }
        one_buffer(o);
        drm_buf *f = &o->buf[0];
        bgi_rect todo = bgi_convert_with_cursor(&f->cv, page, lut, all, &f->cursor,
                                                d->cursor_shown, d->cursor_x, d->cursor_y);
        f->stale = bgi_rect_empty();
        dirty(o, f, todo);
    }
out:
    bgi_console_unlock();
    return rc;
}

static void drm_close(bgi_display *d)
{
    drm_out *o = d->priv;
    if (!o)
        return;
    if (!o->released)
        wait_flip(o);
    if (o->console)
        bgi_console_close(); /* runs drm_restore */
    else
        drm_restore(o);
    drm_free(o);
    d->priv = NULL;
}

static void drm_suspend(bgi_display *d)
{
    drm_out *o = d->priv;
    wait_flip(o);
    if (o->console)
        bgi_console_close();
    else
        drm_restore(o);
    o->console = false;
    d->suspended = true;
}

static int drm_resume(bgi_display *d)
{
    drm_out *o = d->priv;
    char why[200] = "";
    bgi_console_hooks hooks = { drm_release, drm_acquire, drm_restore, o, &d->suspended, &d->redraw };
    if (bgi_console_open(&hooks, why, sizeof why) == 0)
        o->console = true;
    if (!drmIsMaster(o->fd))
        drmSetMaster(o->fd);
    int rc = set_crtc(o, o->front) == 0 ? 0 : -errno;
    o->lost = 1;
    o->released = 0;
    d->suspended = false;
    d->redraw = true;
    return rc;
}

const bgi_backend_ops bgi_backend_drm = {
    .name = "drm",
    .open = drm_open,
    .close = drm_close,
    .present = drm_present,
    .suspend = drm_suspend,
    .resume = drm_resume,
    .refresh_ms = 16,
};
