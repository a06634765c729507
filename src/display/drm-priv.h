/* drm-priv.h - what drm.c and drm-setup.c share. */
#ifndef BAREBGI_DRM_PRIV_H
#define BAREBGI_DRM_PRIV_H

#include <signal.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include "convert.h"

typedef struct drm_buf {
    uint32_t handle, fb_id, pitch;
    uint64_t size;
    uint8_t *map;
    bgi_converter cv;
    bgi_rect stale; /* what this buffer misses of the newest frame */
    bgi_cursor_drawn cursor; /* where this buffer shows the mouse cursor */
} drm_buf;

typedef struct drm_out {
    int fd;
    char path[64];
    uint32_t conn_id, crtc_id;
    drmModeModeInfo mode;
    drmModeModeInfo *modes; /* the connector's, for a smaller one when video memory is short */
    int nmodes;
    uint32_t fourcc;   /* DRM_FORMAT_XRGB8888 or RGB565 ... */
    bgi_pixfmt fmt;
    drmModeCrtc *saved; /* the CRTC as we found it, restored at close */
    drm_buf buf[2];
    int nbuf, front;   /* front: the buffer on screen */
    bool flip_pending;
    bool console;
    volatile sig_atomic_t lost;     /* VT came back: redraw everything */
    volatile sig_atomic_t released; /* VT away: master dropped */
} drm_out;

/* Finds a card (BGI_DRM_DEVICE or the first /dev/dri/card* with dumb buffers
 * and a connected connector), the mode for a w x h picture (BGI_MODE=WxH, or
 * the preferred one unless it shows the picture at 1x: see pick_mode), a
 * CRTC and the pixel format the primary plane takes (BGI_DRM_FORMAT, or
 * bgi_drm_choose_format's choice). Fills o (fd open,
 * master held, the connector's modes copied). Returns 0 or a negative errno
 * with one line in why[]; -EINVAL only when BGI_MODE or BGI_DRM_FORMAT was
 * refused (malformed, or not what the display offers: why[] names it). */
int bgi_drm_setup(drm_out *o, int w, int h, char *why, size_t whylen);
/* The pixel format for a primary plane that takes formats[0..n-1] (known:
 * false when the driver gave no plane list): with want (BGI_DRM_FORMAT's
 * value, NULL or "" for none) that format, else XRGB8888 when the plane takes
 * it, else RGB565 (a 16-bit-only driver), else XBGR8888, else XRGB8888 (the
 * driver refuses it when the framebuffer is added, with its reason). Sets
 * *fourcc. BGI_PIX_NONE with one line in why[] when want names none of
 * XRGB8888, RGB565, XBGR8888 (any case), or the plane does not take it. */
bgi_pixfmt bgi_drm_choose_format(const uint32_t *formats, size_t n, bool known, const char *want,
                                 uint32_t *fourcc, char *why, size_t whylen);
/* Sets o->mode to the largest of the connector's modes smaller than it that
 * still holds the w x h picture at 1x; false when there is none. */
bool bgi_drm_smaller_mode(drm_out *o, int w, int h);

#endif
