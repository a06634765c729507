/* drm-setup.c - choosing card, connector, mode, CRTC and pixel format. */
#include "drm-priv.h"

#include "../base/log.h"

#include <dirent.h>
#include <drm_fourcc.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

static const char *errno_hint(int e)
{
    return e == EACCES || e == EPERM ? " (add the user to the video group)" : "";
}

/* What a mode shows of a w x h picture: the integer scale and the share of
 * the mode's pixels the scaled picture covers (in 1/10000). */
static int mode_scale(const drmModeModeInfo *m, int w, int h, int *cover)
{
    int s = (int)m->hdisplay / w < (int)m->vdisplay / h ? (int)m->hdisplay / w
                                                         : (int)m->vdisplay / h;
    long long area = (long long)m->hdisplay * m->vdisplay;
    *cover = s < 1 || area == 0 ? 0 : (int)((long long)w * s * h * s * 10000 / area);
    return s;
}

static bool usable_mode(const drmModeModeInfo *m)
{
    return m->hdisplay > 0 && m->vdisplay > 0 &&
           !(m->flags & (DRM_MODE_FLAG_INTERLACE | DRM_MODE_FLAG_DBLSCAN));
}

/*
 * The mode to use for a w x h picture: BGI_MODE=WxH when the connector has
 * it; else the preferred mode (else the first), unless that shows the
 * picture at 1x (640x480 on 1280x800, 1366x768, 1440x900: a third of the
 * screen): then the mode where the integer-scaled picture covers the most of
 * the panel, the larger scale first on a tie (1280x960 at 2x rather than
 * 640x480 at 1x), the connector's order after that.
 */
static bool pick_mode(const drmModeConnector *c, int w, int h, drmModeModeInfo *out, char *why,
                      size_t whylen)
{
    const char *want = getenv("BGI_MODE");
    unsigned ww = 0, wh = 0;
    char extra;
    if (want && *want && (sscanf(want, "%ux%u%c", &ww, &wh, &extra) != 2 || !ww || !wh)) {
        snprintf(why, whylen, "BGI_MODE=%s: expected WIDTHxHEIGHT, e.g. 1280x960", want);
        return false;
    }
    int best = -1;
    for (int i = 0; i < c->count_modes; i++) {
        const drmModeModeInfo *m = &c->modes[i];
        if (ww && (m->hdisplay != ww || m->vdisplay != wh))
            continue;
        if (best < 0 || (m->type & DRM_MODE_TYPE_PREFERRED &&
                         !(c->modes[best].type & DRM_MODE_TYPE_PREFERRED)))
            best = i;
    }
    if (best < 0) {
        char list[160] = "";
        size_t n = 0;
        for (int i = 0; i < c->count_modes && n + 12 < sizeof list; i++) {
            bool dup = false;
            for (int j = 0; j < i; j++)
                dup |= c->modes[j].hdisplay == c->modes[i].hdisplay &&
                       c->modes[j].vdisplay == c->modes[i].vdisplay;
            if (!dup)
                n += (size_t)snprintf(list + n, sizeof list - n, "%s%ux%u", n ? " " : "",
                                      c->modes[i].hdisplay, c->modes[i].vdisplay);
        }
        snprintf(why, whylen, "BGI_MODE=%s: the display has no such mode (it has: %s)", want,
                 list);
        return false;
    }
    int cover, scale = mode_scale(&c->modes[best], w, h, &cover);
    if (ww) {
        bgi_log_debug("drm: BGI_MODE=%s: %ux%u shows %dx%d at %dx (%d%% of the screen)", want,
                      ww, wh, w, h, scale, cover / 100);
    } else if (scale <= 1) {
        const drmModeModeInfo *pref = &c->modes[best];
        int pick = best, pick_scale = scale, pick_cover = cover;
        for (int i = 0; i < c->count_modes; i++) {
            int ci, si = mode_scale(&c->modes[i], w, h, &ci);
            if (!usable_mode(&c->modes[i]) || si < 1)
                continue;
            if (ci > pick_cover || (ci == pick_cover && si > pick_scale)) {
                pick = i;
                pick_scale = si;
                pick_cover = ci;
            }
        }
        if (pick != best)
            bgi_log_debug("drm: the preferred mode %ux%u shows %dx%d at %dx (%d%% of the "
                          "screen); choosing %ux%u: %dx, %d%% (BGI_MODE=WxH chooses another)",
                          pref->hdisplay, pref->vdisplay, w, h, scale, cover / 100,
                          c->modes[pick].hdisplay, c->modes[pick].vdisplay, pick_scale,
                          pick_cover / 100);
        else
            bgi_log_debug("drm: mode %ux%u: %dx, %d%% of the screen (no mode of the display "
                          "does better)", pref->hdisplay, pref->vdisplay, scale, cover / 100);
        best = pick;
    } else {
        bgi_log_debug("drm: the preferred mode %ux%u shows %dx%d at %dx (%d%% of the screen)",
                      c->modes[best].hdisplay, c->modes[best].vdisplay, w, h, scale,
                      cover / 100);
    }
    *out = c->modes[best];
    return true;
}

bool bgi_drm_smaller_mode(drm_out *o, int w, int h)
{
    long long area = (long long)o->mode.hdisplay * o->mode.vdisplay, best_area = 0;
    int best = -1;
    for (int i = 0; i < o->nmodes; i++) {
        const drmModeModeInfo *m = &o->modes[i];
        long long a = (long long)m->hdisplay * m->vdisplay;
        int cover;
        if (!usable_mode(m) || a >= area || mode_scale(m, w, h, &cover) < 1)
            continue;
        if (a > best_area || (a == best_area && m->type & DRM_MODE_TYPE_PREFERRED)) {
            best = i;
            best_area = a;
        }
    }
    if (best < 0)
        return false;
    o->mode = o->modes[best];
    return true;
}

static uint32_t pick_crtc(int fd, const drmModeRes *res, const drmModeConnector *c)
{
    if (c->encoder_id) {
        drmModeEncoder *e = drmModeGetEncoder(fd, c->encoder_id);
        if (e) {
            uint32_t id = e->crtc_id;
            drmModeFreeEncoder(e);
            if (id)
                return id;
        }
    }
    for (int i = 0; i < c->count_encoders; i++) {
        drmModeEncoder *e = drmModeGetEncoder(fd, c->encoders[i]);
        if (!e)
            continue;
        for (int j = 0; j < res->count_crtcs; j++)
            if (e->possible_crtcs & (1u << j)) {
                drmModeFreeEncoder(e);
                return res->crtcs[j];
            }
        drmModeFreeEncoder(e);
    }
    return 0;
}

/* Our formats a primary plane may take, in the order we prefer them when
 * nothing is asked: XRGB8888 is what nearly every driver takes and the
 * converter's fastest row; RGB565 is what 16-bit-only scanout (small SPI
 * panels, vc4's fbdev default) takes; XBGR8888 last. */
static const struct {
    uint32_t fourcc;
    bgi_pixfmt fmt;
} drm_formats[] = {
    { DRM_FORMAT_XRGB8888, BGI_PIX_XRGB8888 },
    { DRM_FORMAT_RGB565, BGI_PIX_RGB565 },
    { DRM_FORMAT_XBGR8888, BGI_PIX_XBGR8888 },
};
enum { N_DRM_FORMATS = sizeof drm_formats / sizeof drm_formats[0] };

static bool plane_takes(const uint32_t *formats, size_t n, uint32_t fourcc)
{
    for (size_t i = 0; i < n; i++)
        if (formats[i] == fourcc)
            return true;
    return false;
}

bgi_pixfmt bgi_drm_choose_format(const uint32_t *formats, size_t n, bool known, const char *want,
                                 uint32_t *fourcc, char *why, size_t whylen)
{
    if (want && *want) {
        for (int i = 0; i < N_DRM_FORMATS; i++) {
            if (strcasecmp(want, bgi_pixfmt_name(drm_formats[i].fmt)) != 0)
                continue;
            /* without the plane's list, trust the user: adding the
             * framebuffer says it if the driver does not take it */
            if (known && !plane_takes(formats, n, drm_formats[i].fourcc)) {
                size_t k = (size_t)snprintf(why, whylen,
                                            "BGI_DRM_FORMAT=%s: the display's primary plane does "
                                            "not take it (it takes:", want);
                for (size_t j = 0; j < n && k + 6 < whylen; j++) {
                    char cc[5];
                    for (int b = 0; b < 4; b++) {
                        char c = (char)(formats[j] >> (8 * b) & 0xff);
                        cc[b] = c > ' ' && c < 127 ? c : '?';
                    }
                    cc[4] = '\0';
                    k += (size_t)snprintf(why + k, whylen - k, " %s", cc);
                }
                if (k + 1 < whylen)
                    snprintf(why + k, whylen - k, ")");
                return BGI_PIX_NONE;
            }
            *fourcc = drm_formats[i].fourcc;
            return drm_formats[i].fmt;
        }
        snprintf(why, whylen, "BGI_DRM_FORMAT=%s: expected XRGB8888, RGB565 or XBGR8888", want);
        return BGI_PIX_NONE;
    }
    for (int i = 0; known && i < N_DRM_FORMATS; i++)
        if (plane_takes(formats, n, drm_formats[i].fourcc)) {
            *fourcc = drm_formats[i].fourcc;
            return drm_formats[i].fmt;
        }
    /* no list, or none of ours: XRGB8888, which adding the framebuffer
     * then accepts or refuses with the driver's reason */
    *fourcc = DRM_FORMAT_XRGB8888;
    return BGI_PIX_XRGB8888;
}

/* The format of the primary plane of the CRTC (bgi_drm_choose_format), with
 * BGI_DRM_FORMAT. False with why[] when that asks for what the plane does not
 * take or names no format. */
static bool pick_format(drm_out *o, const char *path, const drmModeRes *res, char *why,
                        size_t whylen)
{
    uint32_t formats[64];
    size_t n = 0;
    bool known = false;
    int crtc_index = -1;
    for (int j = 0; j < res->count_crtcs; j++)
        if (res->crtcs[j] == o->crtc_id)
            crtc_index = j;
    drmModePlaneRes *pr = NULL;
    if (crtc_index >= 0 && drmSetClientCap(o->fd, DRM_CLIENT_CAP_UNIVERSAL_PLANES, 1) == 0)
        pr = drmModeGetPlaneResources(o->fd);
    for (uint32_t i = 0; pr && i < pr->count_planes && !known; i++) {
        drmModePlane *p = drmModeGetPlane(o->fd, pr->planes[i]);
        if (!p)
            continue;
        bool primary = false;
        drmModeObjectProperties *props =
            drmModeObjectGetProperties(o->fd, p->plane_id, DRM_MODE_OBJECT_PLANE);
        for (uint32_t k = 0; props && k < props->count_props; k++) {
            drmModePropertyRes *pp = drmModeGetProperty(o->fd, props->props[k]);
            if (pp && strcmp(pp->name, "type") == 0 && props->prop_values[k] == DRM_PLANE_TYPE_PRIMARY)
                primary = true;
            drmModeFreeProperty(pp);
        }
        drmModeFreeObjectProperties(props);
        if (primary && (p->possible_crtcs & (1u << crtc_index))) {
            known = true;
            for (uint32_t f = 0; f < p->count_formats && n < sizeof formats / sizeof formats[0]; f++)
                formats[n++] = p->formats[f];
        }
        drmModeFreePlane(p);
    }
    if (pr) {
        drmModeFreePlaneResources(pr);
        drmSetClientCap(o->fd, DRM_CLIENT_CAP_UNIVERSAL_PLANES, 0);
    }
    char own[200];
    o->fmt = bgi_drm_choose_format(formats, n, known, getenv("BGI_DRM_FORMAT"), &o->fourcc, own,
                                   sizeof own);
    if (o->fmt == BGI_PIX_NONE) {
        snprintf(why, whylen, "%s: %s", path, own);
        return false;
    }
    return true;
}

/* Tries one card. Returns 0 (o filled, fd kept) or a negative errno with why[]. */
static int try_card(drm_out *o, const char *path, int w, int h, char *why, size_t whylen)
{
    int fd = open(path, O_RDWR | O_CLOEXEC);
    if (fd < 0) {
        int e = errno;
        snprintf(why, whylen, "%s: %s%s", path, strerror(e), errno_hint(e));
        return -e;
    }
    uint64_t dumb = 0;
    if (drmGetCap(fd, DRM_CAP_DUMB_BUFFER, &dumb) != 0 || !dumb) {
        snprintf(why, whylen, "%s: no dumb buffers (not a display controller)", path);
        close(fd);
        return -ENODEV;
    }
    drmModeRes *res = drmModeGetResources(fd);
    if (!res) {
        int e = errno;
        snprintf(why, whylen, "%s: no mode setting (%s)", path, strerror(e));
        close(fd);
        return -ENODEV;
    }
    int rc = -ENODEV;
    snprintf(why, whylen, "%s: no connected display", path);
    for (int i = 0; i < res->count_connectors && rc != 0; i++) {
        drmModeConnector *c = drmModeGetConnector(fd, res->connectors[i]);
        if (!c)
            continue;
        if (c->connection == DRM_MODE_CONNECTED && c->count_modes > 0) {
            o->fd = fd;
            char own[240];
            if (!pick_mode(c, w, h, &o->mode, own, sizeof own)) {
                snprintf(why, whylen, "%s: %s", path, own); /* which card, as for the format */
                rc = -EINVAL;
            } else if (!(o->crtc_id = pick_crtc(fd, res, c))) {
                snprintf(why, whylen, "%s: no CRTC for the connected display", path);
            } else if (!pick_format(o, path, res, why, whylen)) {
                rc = -EINVAL;
            } else if (!(o->modes = malloc((size_t)c->count_modes * sizeof *o->modes))) {
                snprintf(why, whylen, "out of memory");
                rc = -ENOMEM;
            } else {
                memcpy(o->modes, c->modes, (size_t)c->count_modes * sizeof *o->modes);
                o->nmodes = c->count_modes;
                o->conn_id = c->connector_id;
                rc = 0;
            }
        }
        drmModeFreeConnector(c);
    }
    drmModeFreeResources(res);
    if (rc == 0 && !drmIsMaster(fd) && drmSetMaster(fd) != 0) {
        int e = errno;
        snprintf(why, whylen,
                 "%s: another program is the DRM master (%s): a desktop or another "
                 "graphics program runs; stop it or switch to its console first",
                 path, strerror(e));
        rc = -EBUSY;
    }
    if (rc != 0) {
        close(fd);
        o->fd = -1;
        free(o->modes);
        o->modes = NULL;
        o->nmodes = 0;
        return rc;
    }
    snprintf(o->path, sizeof o->path, "%s", path);
    return 0;
}

int bgi_drm_setup(drm_out *o, int w, int h, char *why, size_t whylen)
{
    const char *dev = getenv("BGI_DRM_DEVICE");
    o->fd = -1;
    if (dev && *dev)
        return try_card(o, dev, w, h, why, whylen);
    /* Card numbers are not stable (Raspberry Pi: the v3d render node may be
     * card0): try each card in order until one drives a display. */
    char first_why[256] = "";
    int first_rc = 0;
    bool any = false;
    for (int i = 0; i < 16; i++) {
        char path[32];
        snprintf(path, sizeof path, "/dev/dri/card%d", i);
        if (access(path, F_OK) != 0)
            continue;
        any = true;
        int rc = try_card(o, path, w, h, why, whylen);
        if (rc == 0)
            return 0;
        bgi_log_debug("drm: %s (trying the next card)", why);
        /* Report the most telling reason: a permission or busy error beats
         * "not a display controller". */
        if (!first_rc || (first_rc == -ENODEV && rc != -ENODEV)) {
            first_rc = rc;
            snprintf(first_why, sizeof first_why, "%s", why);
        }
    }
    if (!any) {
        snprintf(why, whylen, "/dev/dri/card*: no DRM device");
        return -ENOENT;
    }
    snprintf(why, whylen, "%s", first_why);
    return first_rc;
}
