/*
 * test-drmformat.c - the DRM pixel format chosen from what a primary plane
 * takes, and BGI_DRM_FORMAT. The QEMU boots run it on virtio-gpu (only
 * XRGB8888) and cirrus (RGB565, RGB888, XRGB8888); a driver that takes
 * RGB565 but not XRGB8888 (a 16-bit SPI panel on a Raspberry Pi) exists in
 * no QEMU device, so its choice is checked here.
 */
#include <drm_fourcc.h>
#include <string.h>

#include "display/drm-priv.h"
#include "check.h"

#define N(a) (sizeof(a) / sizeof((a)[0]))

static bgi_pixfmt choose(const uint32_t *f, size_t n, bool known, const char *want,
                         uint32_t *fourcc, char *why, size_t whylen)
{
    *fourcc = 0;
    why[0] = '\0';
    return bgi_drm_choose_format(f, n, known, want, fourcc, why, whylen);
}

int main(void)
{
    static const uint32_t virtio[] = { DRM_FORMAT_XRGB8888 };
    static const uint32_t cirrus[] = { DRM_FORMAT_RGB565, DRM_FORMAT_RGB888, DRM_FORMAT_XRGB8888 };
    static const uint32_t only565[] = { DRM_FORMAT_RGB565 };
    static const uint32_t bgr[] = { DRM_FORMAT_ARGB8888, DRM_FORMAT_XBGR8888 };
    static const uint32_t alien[] = { DRM_FORMAT_ARGB8888, DRM_FORMAT_NV12 };
    uint32_t fourcc;
    char why[200];

    /* nothing asked: the plane decides */
    CHECK(choose(virtio, N(virtio), true, NULL, &fourcc, why, sizeof why) == BGI_PIX_XRGB8888 &&
          fourcc == DRM_FORMAT_XRGB8888, "virtio-gpu: XRGB8888");
    CHECK(choose(cirrus, N(cirrus), true, "", &fourcc, why, sizeof why) == BGI_PIX_XRGB8888 &&
          fourcc == DRM_FORMAT_XRGB8888, "cirrus: XRGB8888 first, wherever the plane lists it");
    CHECK(choose(only565, N(only565), true, NULL, &fourcc, why, sizeof why) == BGI_PIX_RGB565 &&
          fourcc == DRM_FORMAT_RGB565, "an RGB565-only plane: RGB565");
    CHECK(choose(bgr, N(bgr), true, NULL, &fourcc, why, sizeof why) == BGI_PIX_XBGR8888 &&
          fourcc == DRM_FORMAT_XBGR8888, "XBGR8888 when that is all of ours");
    CHECK(choose(alien, N(alien), true, NULL, &fourcc, why, sizeof why) == BGI_PIX_XRGB8888 &&
          fourcc == DRM_FORMAT_XRGB8888, "none of ours: XRGB8888, for the driver to refuse");
    CHECK(choose(NULL, 0, false, NULL, &fourcc, why, sizeof why) == BGI_PIX_XRGB8888 &&
          fourcc == DRM_FORMAT_XRGB8888, "no plane list: XRGB8888");
    CHECK(why[0] == '\0', "a choice says nothing: %s", why);

    /* BGI_DRM_FORMAT */
    CHECK(choose(cirrus, N(cirrus), true, "RGB565", &fourcc, why, sizeof why) == BGI_PIX_RGB565 &&
          fourcc == DRM_FORMAT_RGB565, "asked RGB565 on cirrus");
    CHECK(choose(cirrus, N(cirrus), true, "rgb565", &fourcc, why, sizeof why) == BGI_PIX_RGB565,
          "any case");
    CHECK(choose(only565, N(only565), true, "XRGB8888", &fourcc, why, sizeof why) == BGI_PIX_NONE &&
          fourcc == 0, "asked what the plane does not take: refused");
    CHECK(strcmp(why, "BGI_DRM_FORMAT=XRGB8888: the display's primary plane does not take it "
                      "(it takes: RG16)") == 0, "and said: %s", why);
    CHECK(choose(virtio, N(virtio), true, "RGB565", &fourcc, why, sizeof why) == BGI_PIX_NONE &&
          strstr(why, "(it takes: XR24)"), "virtio-gpu refuses RGB565: %s", why);
    CHECK(choose(cirrus, N(cirrus), true, "RGB888", &fourcc, why, sizeof why) == BGI_PIX_NONE &&
          strcmp(why, "BGI_DRM_FORMAT=RGB888: expected XRGB8888, RGB565 or XBGR8888") == 0,
          "a format that is not ours: %s", why);
    CHECK(choose(cirrus, N(cirrus), true, "RGB5650", &fourcc, why, sizeof why) == BGI_PIX_NONE &&
          strstr(why, "expected"), "no prefix match: %s", why);
    CHECK(choose(NULL, 0, false, "XBGR8888", &fourcc, why, sizeof why) == BGI_PIX_XBGR8888 &&
          fourcc == DRM_FORMAT_XBGR8888, "no plane list: the asked format is tried");

    /* a long list into a short buffer: cut, terminated */
    uint32_t many[64];
    for (size_t i = 0; i < N(many); i++)
        many[i] = DRM_FORMAT_NV12;
    char small[48];
    memset(small, 'x', sizeof small);
    CHECK(choose(many, N(many), true, "RGB565", &fourcc, small, sizeof small) == BGI_PIX_NONE &&
          memchr(small, '\0', sizeof small), "cut to the buffer: %.48s", small);
    uint32_t odd[] = { 0x01020304u };
    CHECK(choose(odd, N(odd), true, "RGB565", &fourcc, why, sizeof why) == BGI_PIX_NONE &&
          strstr(why, "(it takes: ?\?\?\?)"), "unprintable codes shown as '?': %s", why);
    return check_result("test-drmformat");
}
