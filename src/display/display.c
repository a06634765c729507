/* display.c - the backend table and the choice between backends. */
#include "display.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config.h"
#include "../base/log.h"

const bgi_backend_ops *const bgi_backends[] = {
#if BAREBGI_HAVE_DRM
    &bgi_backend_drm,
#endif
    &bgi_backend_fbdev,
#if BAREBGI_HAVE_TERM
    &bgi_backend_term,
#endif
    &bgi_backend_memory,
    NULL,
};

/* Opens one backend. Its reason for failing goes to why[] (prefixed with its
 * name), and whether it refused a setting the user gave to *refused; the
 * caller decides how loudly to say it. */
static int try_open(bgi_display *d, const bgi_backend_ops *ops, int w, int h, bool probing,
                    char *why, size_t whylen, bool *refused)
{
    char own[256] = "";
    memset(d, 0, sizeof *d);
    d->ops = ops;
    d->w = w;
    d->h = h;
    d->probing = probing;
    int rc = ops->open(d, w, h, own, sizeof own);
    *refused = false;
    if (rc == 0)
        return 0;
    if (rc > 0)
        rc = -EIO;
    snprintf(why, whylen, "%s: %s", ops->name, own[0] ? own : strerror(-rc));
    *refused = d->refused_setting;
    memset(d, 0, sizeof *d);
    return rc;
}

enum { MAX_BACKENDS = 8 };

/* A setting the user gave that a backend refused, now that another one
 * draws: a notice (shown without BGI_DEBUG), naming what is used instead,
 * for a BGI_MODE with a typo silently showing fbdev's mode would look like
 * the setting does nothing. */
static void say_refused(const bgi_display *d, char (*why)[256], const bool *refused, int nwhy)
{
    for (int k = 0; k < nwhy; k++) {
        if (!refused[k])
            continue;
        if (d->dev_w > 0)
            bgi_log_info("%s; drawing with %s instead (%dx%d%s%s)", why[k], d->ops->name, d->dev_w,
                         d->dev_h, d->format ? ", " : "", d->format ? d->format : "");
        else
            bgi_log_info("%s; drawing with %s instead", why[k], d->ops->name);
    }
}

/* BGI_MODE and BGI_DRM_FORMAT are the DRM backend's. When another backend
 * draws and DRM did not refuse them (say_refused has said that), they are
 * not used at all, and a user who set one would see it do nothing: said as
 * a notice, with why DRM is not drawing (drm_why: its reason for failing,
 * or NULL when BGI_BACKEND chose another backend). */
static void say_unused_drm_settings(const bgi_display *d, const char *drm_why)
{
    static const char *const vars[] = { "BGI_MODE", "BGI_DRM_FORMAT" };
    if (strcmp(d->ops->name, "drm") == 0)
        return;
    for (size_t k = 0; k < sizeof vars / sizeof vars[0]; k++) {
        const char *v = getenv(vars[k]);
        if (!v || !*v)
            continue;
        if (drm_why)
            bgi_log_info("%s=%.40s is not used: it is for the DRM backend, which did not open (%s); "
                         "%s draws", vars[k], v, drm_why, d->ops->name);
        else
            bgi_log_info("%s=%.40s is not used: it is for the DRM backend, and BGI_BACKEND chose %s",
                         vars[k], v, d->ops->name);
    }
}

/* The reason DRM gave for not opening, unless it refused a setting. */
static const char *drm_failure(char (*why)[256], const bool *refused, int nwhy)
{
    for (int k = 0; k < nwhy; k++)
        if (strncmp(why[k], "drm: ", 5) == 0)
            return refused[k] ? NULL : why[k] + 5;
    return "not built in";
}

/*
 * auto: each backend in turn. A failed probe is only a debug message at
 * once (an fbdev-only machine must not print "no DRM device" on every run);
 * its reason is kept, and all of them are shown as errors only when no
 * display opens and the memory fallback takes over, which is when the user
 * needs to know why; a refused setting of the user's is a notice when
 * another display opens (say_refused). -EBUSY (another program draws on
 * this console or owns the DRM device here) ends the search: another device
 * on the same screen would draw invisibly, and the memory fallback would
 * hide the refusal.
 */
int bgi_display_open_auto(bgi_display *d, const bgi_backend_ops *const *list, int w, int h)
{
    char why[MAX_BACKENDS][256];
    bool refused[MAX_BACKENDS];
    int nwhy = 0, rc = -ENODEV;
    for (int i = 0; list[i]; i++) {
        const bgi_backend_ops *ops = list[i];
        if (ops == &bgi_backend_memory)
            for (int k = 0; k < nwhy; k++)
                bgi_log_error("%s", why[k]);
        int slot = nwhy < MAX_BACKENDS ? nwhy : MAX_BACKENDS - 1;
        rc = try_open(d, ops, w, h, true, why[slot], sizeof why[0], &refused[slot]);
        if (rc == 0) {
            if (ops != &bgi_backend_memory)
                say_refused(d, why, refused, nwhy);
            const char *drm_why = drm_failure(why, refused, nwhy);
            if (drm_why)
                say_unused_drm_settings(d, drm_why);
            return 0;
        }
        if (rc == -EBUSY) {
            for (int k = 0; k < nwhy; k++)
                if (refused[k])
                    bgi_log_error("%s", why[k]);
            bgi_log_error("%s", why[slot]);
            return rc;
        }
        if (!refused[slot])
            bgi_log_debug("%s (trying the next backend)", why[slot]);
        if (nwhy < MAX_BACKENDS)
            nwhy++;
    }
    return rc;
}

int bgi_display_open(bgi_display *d, const char *name, int w, int h)
{
    if (!name)
        name = getenv("BGI_BACKEND");
    if (!name || !*name || strcmp(name, "auto") == 0)
        return bgi_display_open_auto(d, bgi_backends, w, h);
    for (int i = 0; bgi_backends[i]; i++)
        if (strcmp(bgi_backends[i]->name, name) == 0) {
            char why[256];
            bool refused;
            int rc = try_open(d, bgi_backends[i], w, h, false, why, sizeof why, &refused);
            if (rc)
                bgi_log_error("%s", why);
            else
                say_unused_drm_settings(d, NULL);
            return rc;
        }
    memset(d, 0, sizeof *d);
    if (strcmp(name, "drm") == 0)
        bgi_log_error("drm: not built in (libdrm was not found at build time); "
                      "use BGI_BACKEND=fbdev or auto");
    else if (strcmp(name, "term") == 0)
        bgi_log_error("term: not built in (libchafa was not found at build time); "
                      "use BGI_BACKEND=memory or auto");
    else
        bgi_log_error("BGI_BACKEND=%s: unknown backend (use auto, drm, fbdev, term or memory)", name);
    return -EINVAL;
}

void bgi_display_close(bgi_display *d)
{
    if (d->ops && d->ops->close)
        d->ops->close(d);
    memset(d, 0, sizeof *d);
}
