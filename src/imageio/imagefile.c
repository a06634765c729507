/*
 * imagefile.c - image files for the library and the lab: one loader of
 * PNG, PPM/PGM and BMP (told apart by their first bytes, not the name) and
 * one writer (chosen by the extension).
 *
 * The file is opened without blocking and checked with fstat before a byte
 * is read, so a FIFO, a device or a directory gets a clear answer instead
 * of a hang; it is read whole (at most BGI_IMAGE_MAX_FILE bytes) and
 * decoded from memory, the same code the fuzzer drives.
 */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "imageio.h"

#define BGI_EXPORT __attribute__((visibility("default")))
#define BGI_IMAGE_MAX_FILE (256u << 20) /* a 4096 x 4096 plain PPM fits */

int bgi_image_say(char *err, size_t errlen, int code, const char *fmt, ...)
{
    if (err && errlen) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, errlen, fmt, ap);
        va_end(ap);
    }
    return code;
}

int bgi_image_alloc(struct bgi_rgb_image *im, long w, long h)
{
    im->w = im->h = 0;
    im->rgb = NULL;
    if (w < 1 || h < 1 || w > BGI_IMAGE_MAX || h > BGI_IMAGE_MAX)
        return -EFBIG;
    im->rgb = calloc((size_t)w * (size_t)h, 3);
    if (!im->rgb)
        return -ENOMEM;
    im->w = (int)w;
    im->h = (int)h;
    return 0;
}

BGI_EXPORT void bgi_image_free(struct bgi_rgb_image *im)
{
    if (!im)
        return;
    free(im->rgb);
    im->rgb = NULL;
    im->w = im->h = 0;
}

const char *bgi_file_kind(unsigned mode)
{
    switch (mode & S_IFMT) {
    case S_IFREG: return "a regular file";
    case S_IFDIR: return "a directory";
    case S_IFIFO: return "a FIFO (named pipe)";
    case S_IFCHR: return "a character device";
    case S_IFBLK: return "a block device";
    case S_IFSOCK: return "a socket";
    default: return "not a regular file";
    }
}

BGI_EXPORT int bgi_image_decode(const void *buf, size_t len, struct bgi_rgb_image *im, char *err, size_t errlen)
{
    const unsigned char *b = buf;
    im->w = im->h = 0;
    im->rgb = NULL;
    if (!b)
        len = 0;
    if (len >= 8 && memcmp(b, "\x89PNG\r\n\x1a\n", 8) == 0)
        return bgi_png_decode(b, len, im, err, errlen);
    if (len >= 2 && b[0] == 'P')
        return bgi_pnm_decode(b, len, im, err, errlen);
    if (len >= 2 && b[0] == 'B' && b[1] == 'M')
        return bgi_bmp_decode(b, len, im, err, errlen);
    return bgi_image_say(err, errlen, -EINVAL, "not a PNG, PPM, PGM or BMP image");
}

BGI_EXPORT int bgi_image_load(const char *path, struct bgi_rgb_image *im, char *err, size_t errlen)
{
    im->w = im->h = 0;
    im->rgb = NULL;
    if (!path || !*path)
        return bgi_image_say(err, errlen, -EINVAL, "no image file named");
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return bgi_image_say(err, errlen, -errno, "%s: %s", path, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) < 0) {
        int e = errno;
        close(fd);
        return bgi_image_say(err, errlen, -e, "%s: %s", path, strerror(e));
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        return bgi_image_say(err, errlen, S_ISDIR(st.st_mode) ? -EISDIR : -EINVAL,
                             "%s is %s, not an image file", path, bgi_file_kind(st.st_mode));
    }
    if ((unsigned long long)st.st_size > BGI_IMAGE_MAX_FILE) {
        close(fd);
        return bgi_image_say(err, errlen, -EFBIG, "%s: %lld bytes, more than an image of %d pixels a side needs",
                             path, (long long)st.st_size, BGI_IMAGE_MAX);
    }
    size_t n = (size_t)st.st_size, got = 0;
    unsigned char *b = malloc(n ? n : 1);
    if (!b) {
        close(fd);
        return bgi_image_say(err, errlen, -ENOMEM, "%s: out of memory", path);
    }
    while (got < n) {
        ssize_t r = read(fd, b + got, n - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r < 0) {
            int e = errno;
            free(b);
            close(fd);
            return bgi_image_say(err, errlen, -e, "%s: %s", path, strerror(e));
        }
        if (r == 0)
            break; /* shrank while reading: decode what is there */
        got += (size_t)r;
    }
    close(fd);
    char why[200] = "";
    int rc = bgi_image_decode(b, got, im, why, sizeof why);
    free(b);
    if (rc)
        bgi_image_say(err, errlen, rc, "%s: %s", path, why);
    return rc;
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcasecmp(s + n - m, suffix) == 0;
}

BGI_EXPORT int bgi_image_save(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen)
{
    if (!path || !*path)
        return bgi_image_say(err, errlen, -EINVAL, "no image file named");
    if (!im || !im->rgb || im->w < 1 || im->h < 1)
        return bgi_image_say(err, errlen, -EINVAL, "%s: no image to write", path);
    if (ends_with(path, ".png"))
        return bgi_png_write(path, im, err, errlen);
    if (ends_with(path, ".ppm"))
        return bgi_ppm_write(path, im, err, errlen);
    if (ends_with(path, ".bmp"))
        return bgi_bmp_write(path, im, err, errlen);
    return bgi_image_say(err, errlen, -EINVAL, "%s: the name must end in .bmp, .png or .ppm", path);
}

static const unsigned char *image_row(void *ctx, int y, unsigned char *buf)
{
    const struct bgi_rgb_image *im = ctx;
    (void)buf;
    return im->rgb + (size_t)y * (size_t)im->w * 3;
}

bgi_image_rows bgi_image_as_rows(const struct bgi_rgb_image *im)
{
    return (bgi_image_rows){ im->w, im->h, image_row, (void *)im };
}

int bgi_ppm_write_rows(const char *path, const bgi_image_rows *src, char *err, size_t errlen)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return bgi_image_say(err, errlen, -errno, "%s: %s", path, strerror(errno));
    unsigned char *buf = malloc((size_t)src->w * 3);
    errno = 0;
    bool ok = buf && fprintf(f, "P6\n%d %d\n255\n", src->w, src->h) > 0;
    for (int y = 0; ok && y < src->h; y++)
        ok = fwrite(src->row(src->ctx, y, buf), 3, (size_t)src->w, f) == (size_t)src->w;
    int e = ok ? 0 : !buf ? ENOMEM : (errno ? errno : EIO);
    free(buf);
    if (fclose(f) != 0 && ok)
        e = errno ? errno : EIO;
    return e ? bgi_image_say(err, errlen, -e, "%s: %s", path, strerror(e)) : 0;
}

int bgi_ppm_write(const char *path, const struct bgi_rgb_image *im, char *err, size_t errlen)
{
    bgi_image_rows rows = bgi_image_as_rows(im);
    return bgi_ppm_write_rows(path, &rows, err, errlen);
}
