/*
 * test_image.c - image operations exact on small images, and PPM/PNG
 * reading (files written here, in the build directory).
 */
#include <errno.h>
#include <png.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "image.h"

/* a 3x2 image: red green blue / grey dark white */
static const unsigned char base[2][3][3] = {
    { { 255, 0, 0 }, { 0, 255, 0 }, { 0, 0, 255 } },
    { { 128, 128, 128 }, { 10, 20, 30 }, { 255, 255, 255 } },
};

static void make(struct lab_image *im)
{
    CHECK(lab_image_new(im, 3, 2) == 0, "new");
    memcpy(im->rgb, base, sizeof base);
}

static int same(const struct lab_image *a, const struct lab_image *b)
{
    return a->w == b->w && a->h == b->h && memcmp(a->rgb, b->rgb, (size_t)a->w * a->h * 3) == 0;
}

static int px_is(const struct lab_image *im, int x, int y, int r, int g, int b)
{
    const unsigned char *p = lab_px(im, x, y);
    if (p[0] == r && p[1] == g && p[2] == b)
        return 1;
    fprintf(stderr, "pixel (%d,%d) is %d,%d,%d, want %d,%d,%d\n", x, y, p[0], p[1], p[2], r, g, b);
    return 0;
}

static void point_ops(void)
{
    struct lab_image a, b;

    make(&a);
    make(&b);
    lab_image_negative(&a);
    CHECK(px_is(&a, 0, 0, 0, 255, 255) && px_is(&a, 1, 1, 245, 235, 225) && px_is(&a, 2, 1, 0, 0, 0),
          "negative");
    lab_image_negative(&a);
    CHECK(same(&a, &b), "negative twice is the original");

    lab_image_grayscale(&a);
    /* luma 0.299 R + 0.587 G + 0.114 B rounded: 76.245, 149.685, 29.07, 128, 18.15, 255 */
    CHECK(px_is(&a, 0, 0, 76, 76, 76) && px_is(&a, 1, 0, 150, 150, 150) &&
              px_is(&a, 2, 0, 29, 29, 29) && px_is(&a, 0, 1, 128, 128, 128) &&
              px_is(&a, 1, 1, 18, 18, 18) && px_is(&a, 2, 1, 255, 255, 255),
          "grayscale");
    lab_image_free(&a);

    make(&a);
    lab_image_brightness(&a, 100);
    CHECK(px_is(&a, 0, 0, 255, 100, 100) && px_is(&a, 1, 1, 110, 120, 130) && px_is(&a, 0, 1, 228, 228, 228),
          "brightness +100 (clamped at 255)");
    lab_image_brightness(&a, -120);
    CHECK(px_is(&a, 0, 0, 135, 0, 0) && px_is(&a, 1, 1, 0, 0, 10), "brightness -120 (clamped at 0)");
    lab_image_free(&a);

    make(&a);
    lab_image_contrast(&a, 2.0);
    /* (v - 128) * 2 + 128: 255 -> 382 -> 255, 0 -> -128 -> 0, 128 -> 128, 10 -> -108 -> 0 */
    CHECK(px_is(&a, 0, 0, 255, 0, 0) && px_is(&a, 0, 1, 128, 128, 128) && px_is(&a, 1, 1, 0, 0, 0),
          "contrast 2");
    lab_image_free(&a);
    make(&a);
    lab_image_contrast(&a, 0.5);
    /* 255 -> 191.5 -> 192 (halves away from zero), 0 -> 64, 10 -> 69, 20 -> 74, 30 -> 79 */
    CHECK(px_is(&a, 0, 0, 192, 64, 64) && px_is(&a, 1, 1, 69, 74, 79), "contrast 0.5");
    lab_image_free(&a);
    lab_image_contrast(&b, 1.0);
    make(&a);
    CHECK(same(&a, &b), "contrast 1 changes nothing");
    lab_image_free(&a);

    make(&a);
    lab_image_threshold(&a, 128);
    CHECK(px_is(&a, 0, 0, 0, 0, 0) && px_is(&a, 1, 0, 255, 255, 255) && px_is(&a, 0, 1, 255, 255, 255) &&
              px_is(&a, 1, 1, 0, 0, 0),
          "threshold 128 (grey 128 is white)");
    lab_image_free(&a);
    make(&a);
    lab_image_threshold(&a, 256);
    for (int i = 0; i < 6; i++)
        CHECK(a.rgb[i * 3] == 0, "threshold 256: all black");
    lab_image_free(&a);
    lab_image_free(&b);
}

static void geometry(void)
{
    struct lab_image a, b, c, d;

    make(&a);
    make(&b);
    lab_image_flip_h(&a);
    CHECK(px_is(&a, 0, 0, 0, 0, 255) && px_is(&a, 1, 0, 0, 255, 0) && px_is(&a, 2, 1, 128, 128, 128),
          "flip left-right");
    lab_image_flip_h(&a);
    CHECK(same(&a, &b), "two flips");
    lab_image_flip_v(&a);
    CHECK(px_is(&a, 0, 0, 128, 128, 128) && px_is(&a, 2, 1, 0, 0, 255), "flip upside down");
    lab_image_flip_h(&a); /* now rotated by 180 */
    CHECK(lab_image_rotate(&b, 2, &c) == 0 && same(&a, &c), "rotate 180 = both flips");
    lab_image_free(&c);

    /* 90 degrees counter-clockwise: 3x2 becomes 2x3, the top row the left column upwards */
    CHECK(lab_image_rotate(&b, 1, &c) == 0 && c.w == 2 && c.h == 3, "rotate 90 size");
    CHECK(px_is(&c, 0, 2, 255, 0, 0) && px_is(&c, 0, 1, 0, 255, 0) && px_is(&c, 0, 0, 0, 0, 255) &&
              px_is(&c, 1, 2, 128, 128, 128) && px_is(&c, 1, 0, 255, 255, 255),
          "rotate 90 pixels");
    CHECK(lab_image_rotate(&c, 3, &d) == 0 && same(&d, &b), "90 then 270 is the original");
    lab_image_free(&d);
    CHECK(lab_image_rotate(&c, 1, &d) == 0, "rotate");
    lab_image_free(&c);
    CHECK(lab_image_rotate(&d, 1, &c) == 0, "rotate");
    lab_image_free(&d);
    CHECK(lab_image_rotate(&c, 1, &d) == 0 && same(&d, &b), "four quarter turns");
    lab_image_free(&c);
    lab_image_free(&d);

    CHECK(lab_image_crop(&b, 1, 0, 2, 2, &c) == 0 && c.w == 2 && c.h == 2, "crop");
    CHECK(px_is(&c, 0, 0, 0, 255, 0) && px_is(&c, 1, 1, 255, 255, 255), "crop pixels");
    lab_image_free(&c);
    CHECK(lab_image_crop(&b, 0, 0, 3, 2, &c) == 0 && same(&c, &b), "crop of everything");
    lab_image_free(&c);
    CHECK(lab_image_crop(&b, 2, 0, 2, 1, &c) == -EINVAL, "crop past the right edge");
    CHECK(lab_image_crop(&b, -1, 0, 1, 1, &c) == -EINVAL, "crop at a negative x");
    CHECK(lab_image_crop(&b, 0, 0, 0, 1, &c) == -EINVAL, "crop of width 0");
    CHECK(lab_image_crop(&b, 0, 1, 1, 2, &c) == -EINVAL, "crop past the bottom");

    unsigned long h[4][256];
    lab_image_histogram(&b, h);
    unsigned long total = 0;
    for (int v = 0; v < 256; v++)
        total += h[3][v];
    CHECK(total == 6, "histogram counts every pixel once");
    CHECK(h[0][255] == 2 && h[0][0] == 2 && h[0][128] == 1 && h[0][10] == 1, "red histogram");
    CHECK(h[3][76] == 1 && h[3][150] == 1 && h[3][29] == 1 && h[3][255] == 1, "grey histogram");
    CHECK(lab_image_new(&c, 0, 5) == -EINVAL && lab_image_new(&c, 5, LAB_IMAGE_MAX + 1) == -EINVAL,
          "bad sizes");
    lab_image_free(&a);
    lab_image_free(&b);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL, "cannot write %s", path);
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static void files(void)
{
    struct lab_image a, b;
    char err[256];

    make(&a);
    CHECK(lab_image_save(&a, "t-binary.ppm", err, sizeof err) == 0, "write P6: %s", err);
    CHECK(lab_image_load(&b, "t-binary.ppm", err, sizeof err) == 0 && same(&a, &b), "P6 round trip: %s", err);
    lab_image_free(&b);

    /* plain P3, comments anywhere in the header, maxval 15 scaled to 255 */
    write_text("t-plain.ppm", "P3\n# a comment\n2 1 # another\n15\n15 0 7\n 1 2 3\n");
    CHECK(lab_image_load(&b, "t-plain.ppm", err, sizeof err) == 0, "P3: %s", err);
    CHECK(b.w == 2 && b.h == 1 && px_is(&b, 0, 0, 255, 0, 119) && px_is(&b, 1, 0, 17, 34, 51),
          "P3 values scaled by 255/15");
    lab_image_free(&b);

    /* 16-bit P6 */
    {
        FILE *f = fopen("t-16bit.ppm", "wb");
        const unsigned char px[6] = { 0xff, 0xff, 0x80, 0x00, 0x00, 0x00 };
        fprintf(f, "P6 1 1 65535\n");
        fwrite(px, 1, 6, f);
        fclose(f);
    }
    CHECK(lab_image_load(&b, "t-16bit.ppm", err, sizeof err) == 0 && px_is(&b, 0, 0, 255, 128, 0),
          "16-bit P6: %s", err);
    lab_image_free(&b);

    write_text("t-short.ppm", "P6\n4 4\n255\nabc");
    CHECK(lab_image_load(&b, "t-short.ppm", err, sizeof err) < 0 && b.rgb == NULL, "truncated PPM");
    CHECK(strstr(err, "ends early") != NULL, "message: %s", err);
    write_text("t-over.ppm", "P3 1 1 10 11 0 0");
    CHECK(lab_image_load(&b, "t-over.ppm", err, sizeof err) < 0, "value above maxval");
    write_text("t-bad.ppm", "P6 0 5 255 ");
    CHECK(lab_image_load(&b, "t-bad.ppm", err, sizeof err) < 0, "width 0");
    write_text("t-gray.pgm", "P5 1 1 255 x");
    CHECK(lab_image_load(&b, "t-gray.pgm", err, sizeof err) == 0 && px_is(&b, 0, 0, 'x', 'x', 'x'),
          "PGM read as grey: %s", err);
    lab_image_free(&b);
    /* the netpbm grammar (issue 12): whitespace after the magic number; a
     * comment right after maxval ends the header at its line end */
    write_text("t-p64.ppm", "P64 4 255\n0123456789abcdef0123456789abcdef0123456789abcdef");
    CHECK(lab_image_load(&b, "t-p64.ppm", err, sizeof err) < 0 && b.rgb == NULL, "P64 4 255 accepted");
    write_text("t-hash.ppm", "P6 1 1 255#comment\nABC");
    CHECK(lab_image_load(&b, "t-hash.ppm", err, sizeof err) == 0 && px_is(&b, 0, 0, 'A', 'B', 'C'),
          "comment after maxval read as pixels: %s", err);
    lab_image_free(&b);
    /* what BGILAB_IMAGE names may be a FIFO: refused at once, said what it is */
    unlink("t-fifo");
    CHECK(mkfifo("t-fifo", 0600) == 0, "mkfifo");
    alarm(10); /* blocking would end the test (SIGALRM) instead of stalling the suite */
    CHECK(lab_image_load(&b, "t-fifo", err, sizeof err) < 0 && strstr(err, "FIFO") != NULL, "FIFO: %s", err);
    alarm(0);
    write_text("t-text.txt", "hello world");
    CHECK(lab_image_load(&b, "t-text.txt", err, sizeof err) < 0, "not an image");
    CHECK(lab_image_load(&b, "no-such-file.png", err, sizeof err) == -ENOENT, "missing file");

    /* PNG: write one with libpng, read it back; a grey PNG comes back as equal R, G, B */
    png_image png;
    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = 3;
    png.height = 2;
    png.format = PNG_FORMAT_RGB;
    CHECK(png_image_write_to_file(&png, "t-rgb.png", 0, a.rgb, 0, NULL), "write png");
    CHECK(lab_image_load(&b, "t-rgb.png", err, sizeof err) == 0 && same(&a, &b), "PNG round trip: %s", err);
    lab_image_free(&b);
    {
        unsigned char grey[4] = { 0, 85, 170, 255 };
        memset(&png, 0, sizeof png);
        png.version = PNG_IMAGE_VERSION;
        png.width = 4;
        png.height = 1;
        png.format = PNG_FORMAT_GRAY;
        CHECK(png_image_write_to_file(&png, "t-grey.png", 0, grey, 0, NULL), "write grey png");
        CHECK(lab_image_load(&b, "t-grey.png", err, sizeof err) == 0 && b.w == 4, "grey PNG: %s", err);
        for (int x = 0; x < 4 && b.rgb; x++)
            CHECK(px_is(&b, x, 0, grey[x], grey[x], grey[x]), "grey PNG pixel %d", x);
        lab_image_free(&b);
    }
    write_text("t-broken.png", "\x89PNG\r\n\x1a\n garbage");
    CHECK(lab_image_load(&b, "t-broken.png", err, sizeof err) < 0 && b.rgb == NULL, "broken PNG");
    lab_image_free(&a);
}

static void samples(void)
{
    struct lab_image a;

    CHECK(lab_image_sample(&a, 0, 240, 180) == 0, "bars");
    CHECK(px_is(&a, 0, 0, 255, 255, 255) && px_is(&a, 239, 0, 0, 0, 0) && px_is(&a, 0, 179, 0, 0, 0) &&
              px_is(&a, 239, 179, 255, 255, 255),
          "bars: white first, black last, grey ramp below");
    lab_image_free(&a);
}

int main(void)
{
    point_ops();
    geometry();
    files();
    samples();
    return done("test_image");
}
