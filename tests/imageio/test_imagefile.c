/*
 * test_imagefile.c - the image-file room (src/imageio/) and WinBGIm's
 * readimagefile / writeimagefile through graphics.h on the memory backend:
 *  - PPM/PGM by the netpbm grammar (whitespace after every token, the one
 *    character that ends maxval, comments standing for their line end);
 *  - 16-bit PNG without gAMA reads like the same data as 16-bit PPM;
 *  - BMP read (1-, 4- and 8-bit palettes bottom-up, 24-bit, 32-bit top-down) and
 *    written (24-bit bottom-up, padded rows) exactly;
 *  - truncated files at every length, FIFOs, directories and devices get
 *    an error (never a hang, never a read past the end);
 *  - readimagefile draws the exact pixels, scaled; a bad file draws
 *    nothing and sets graphresult; writeimagefile writes what is on screen.
 * Runs in its build directory (files t-*).
 */
#include <errno.h>
#include <limits.h>
#include <png.h>
#include <signal.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "barebgi.h"
#include "check.h" /* tests/lab-extras: CHECK(cond, fmt, ...), done() */
#include "graphics.h"

static void write_bytes(const char *path, const void *b, size_t n)
{
    FILE *f = fopen(path, "wb");
    CHECK(f && fwrite(b, 1, n, f) == n, "write %s", path);
    if (f)
        fclose(f);
}

static int load_str(const char *bytes, size_t n, struct bgi_rgb_image *im, char *err, size_t errlen)
{
    /* an exact-size copy, so that ASan sees any read past the end */
    char *c = malloc(n ? n : 1);
    memcpy(c, bytes, n);
    int rc = bgi_image_decode(c, n, im, err, errlen);
    free(c);
    return rc;
}

static bool px(const struct bgi_rgb_image *im, int x, int y, int r, int g, int b)
{
    const unsigned char *p = im->rgb + ((size_t)y * im->w + x) * 3;
    return p[0] == r && p[1] == g && p[2] == b;
}

#define LOAD_OK(lit, im) (load_str(lit, sizeof lit - 1, im, err, sizeof err) == 0)
#define LOAD_BAD(lit, im) (load_str(lit, sizeof lit - 1, im, err, sizeof err) == -EINVAL && (im)->rgb == NULL)

static void test_pnm(void)
{
    struct bgi_rgb_image im;
    char err[256];
    CHECK(LOAD_OK("P6 1 1 255\nABC", &im) && px(&im, 0, 0, 'A', 'B', 'C'), "%s", err);
    bgi_image_free(&im);
    /* the whitespace kinds, and exactly one character ends maxval */
    CHECK(LOAD_OK("P6\t1\r1\n255  BC", &im) && px(&im, 0, 0, ' ', 'B', 'C'), "%s", err);
    bgi_image_free(&im);
    /* "P64 4 255": no whitespace after the magic number */
    CHECK(LOAD_BAD("P64 4 255\n0123456789abcdef0123456789abcdef0123456789abcdef", &im), "P64 accepted");
    CHECK(strstr(err, "magic") != NULL, "message: %s", err);
    /* a comment right after maxval stands for its line end, which ends the header */
    CHECK(LOAD_OK("P6 1 1 255#comment\nABC", &im) && px(&im, 0, 0, 'A', 'B', 'C'), "%s", err);
    bgi_image_free(&im);
    /* after the character that ends maxval, "#" is a sample */
    CHECK(LOAD_OK("P6 1 1 255\n#AB", &im) && px(&im, 0, 0, '#', 'A', 'B'), "%s", err);
    bgi_image_free(&im);
    /* comments inside and between tokens of the header */
    CHECK(LOAD_OK("P6#c\n2#c\n1 #c\n255\nABCDEF", &im) && im.w == 2 && px(&im, 1, 0, 'D', 'E', 'F'), "%s", err);
    bgi_image_free(&im);
    /* tokens must end in whitespace; numbers in range */
    CHECK(LOAD_BAD("P6 1x 1 255\nABC", &im), "1x accepted");
    CHECK(LOAD_BAD("P6 -1 1 255\nABC", &im), "-1 accepted");
    CHECK(LOAD_BAD("P6 1 1 0\nABC", &im), "maxval 0 accepted");
    CHECK(LOAD_BAD("P6 1 1 65536\nABCDEF", &im), "maxval 65536 accepted");
    CHECK(LOAD_BAD("P6 1 1 255", &im), "no raster accepted");
    CHECK(LOAD_BAD("P6 2 2 255\nABCDEFGHIJK", &im), "short raster accepted");
    CHECK(strstr(err, "ends early") != NULL, "message: %s", err);
    CHECK(load_str("P6 4097 1 255\n", 14, &im, err, sizeof err) == -EFBIG, "4097 wide: %s", err);
    /* 16 bits, big-endian, rounded to 8 */
    CHECK(LOAD_OK("P6 1 1 65535\n\xff\xff\x80\x80\x00\x80", &im) && px(&im, 0, 0, 255, 128, 0), "%s", err);
    bgi_image_free(&im);
    /* plain P3 with comments, maxval 15; a last sample at the end of the file */
    CHECK(LOAD_OK("P3\n# a comment\n2 1 # another\n15\n15 0 7 # in the raster\n 1 2 3", &im) &&
              px(&im, 0, 0, 255, 0, 119) && px(&im, 1, 0, 17, 34, 51),
          "%s", err);
    bgi_image_free(&im);
    CHECK(LOAD_BAD("P3 1 1 10 11 0 0", &im), "sample above maxval");
    CHECK(LOAD_BAD("P3 1 1 10 1 2", &im), "missing sample");
    CHECK(LOAD_BAD("P3 1 1 10 1 2 3x", &im), "junk in a sample");
    /* PGM: grey */
    CHECK(LOAD_OK("P5 2 1 255\n\x10\xf0", &im) && px(&im, 0, 0, 16, 16, 16) && px(&im, 1, 0, 240, 240, 240), "%s",
          err);
    bgi_image_free(&im);
    CHECK(LOAD_OK("P2 1 1 4 2", &im) && px(&im, 0, 0, 128, 128, 128), "%s", err);
    bgi_image_free(&im);
    CHECK(LOAD_BAD("P4 1 1\n\x80", &im), "PBM is not read");
    CHECK(LOAD_BAD("hello", &im), "text");
}

/* A 16-bit PNG with no gAMA or sRGB chunk, through libpng's full API. */
static void write_png16(const char *path, int colour, const uint16_t *v, int w)
{
    FILE *f = fopen(path, "wb");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png_create_info_struct(png);
    if (!f || !png || !info || setjmp(png_jmpbuf(png))) {
        CHECK(0, "cannot write %s", path);
        return;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)w, 1, 16, colour ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    int n = w * (colour ? 3 : 1);
    unsigned char row[64];
    for (int i = 0; i < n; i++) {
        row[2 * i] = (unsigned char)(v[i] >> 8);
        row[2 * i + 1] = (unsigned char)v[i];
    }
    png_write_row(png, row);
    png_write_end(png, NULL);
    png_destroy_write_struct(&png, &info);
    fclose(f);
}

static void test_png(void)
{
    struct bgi_rgb_image a, b;
    char err[256];
    /* grey 0x8080 in 16 bits: 128, as the same data in a 16-bit PPM */
    const uint16_t grey[3] = { 0x8080, 0x0000, 0xffff };
    write_png16("t-grey16.png", 0, grey, 3);
    CHECK(bgi_image_load("t-grey16.png", &a, err, sizeof err) == 0, "%s", err);
    CHECK(a.rgb && px(&a, 0, 0, 128, 128, 128) && px(&a, 1, 0, 0, 0, 0) && px(&a, 2, 0, 255, 255, 255),
          "16-bit grey PNG: %d", a.rgb ? a.rgb[0] : -1);
    CHECK(load_str("P5 3 1 65535\n\x80\x80\x00\x00\xff\xff", 19, &b, err, sizeof err) == 0, "%s", err);
    CHECK(a.rgb && b.rgb && memcmp(a.rgb, b.rgb, 9) == 0, "PNG and PGM differ");
    bgi_image_free(&a);
    bgi_image_free(&b);
    const uint16_t rgb[6] = { 0x8080, 0x4040, 0xffff, 0x1234, 0xfedc, 0x0101 };
    write_png16("t-rgb16.png", 1, rgb, 2);
    CHECK(bgi_image_load("t-rgb16.png", &a, err, sizeof err) == 0, "%s", err);
    CHECK(load_str("P6 2 1 65535\n\x80\x80\x40\x40\xff\xff\x12\x34\xfe\xdc\x01\x01", 25, &b, err, sizeof err) == 0,
          "%s", err);
    CHECK(a.rgb && b.rgb && memcmp(a.rgb, b.rgb, 6) == 0, "16-bit RGB PNG %d %d %d, PPM %d %d %d",
          a.rgb ? a.rgb[0] : -1, a.rgb ? a.rgb[1] : -1, a.rgb ? a.rgb[2] : -1, b.rgb ? b.rgb[0] : -1,
          b.rgb ? b.rgb[1] : -1, b.rgb ? b.rgb[2] : -1);
    bgi_image_free(&a);
    bgi_image_free(&b);
    /* 8-bit round trip through bgi_image_save */
    unsigned char pix[2 * 3 * 3];
    for (size_t i = 0; i < sizeof pix; i++)
        pix[i] = (unsigned char)(i * 37 + 5);
    struct bgi_rgb_image src = { 3, 2, pix };
    CHECK(bgi_image_save("t-rt.png", &src, err, sizeof err) == 0, "%s", err);
    CHECK(bgi_image_load("t-rt.png", &a, err, sizeof err) == 0 && a.w == 3 && a.h == 2 &&
              memcmp(a.rgb, pix, sizeof pix) == 0,
          "PNG round trip: %s", err);
    bgi_image_free(&a);
    CHECK(bgi_image_save("t-rt.ppm", &src, err, sizeof err) == 0, "%s", err);
    CHECK(bgi_image_load("t-rt.ppm", &a, err, sizeof err) == 0 && memcmp(a.rgb, pix, sizeof pix) == 0,
          "PPM round trip: %s", err);
    bgi_image_free(&a);
    CHECK(bgi_image_save("t-rt.jpg", &src, err, sizeof err) == -EINVAL, "unknown extension written");
    /* damaged PNG */
    CHECK(LOAD_BAD("\x89PNG\r\n\x1a\n garbage", &a), "broken PNG");
}

static void put32(unsigned char *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

/* The file and info headers of a w x h BMP of bpp bits with the pixels at off. */
static void bmp_header(unsigned char *b, uint32_t off, int32_t w, int32_t h, int bpp)
{
    b[0] = 'B';
    b[1] = 'M';
    put32(b + 10, off);
    put32(b + 14, 40);
    put32(b + 18, (uint32_t)w);
    put32(b + 22, (uint32_t)h);
    b[26] = 1;
    b[28] = (unsigned char)bpp;
}

/* An 8-bit BMP 3x2 with a 4-colour palette, bottom row first, rows padded to 4. */
static size_t bmp8(unsigned char *b)
{
    memset(b, 0, 200);
    size_t off = 14 + 40 + 16;
    bmp_header(b, (uint32_t)off, 3, 2, 8);
    put32(b + 46, 4);
    const unsigned char pal[16] = { 0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0 }; /* B G R x */
    memcpy(b + 54, pal, 16);
    const unsigned char rows[8] = { 1, 2, 3, 0, 3, 3, 0, 0 }; /* bottom row: blue green red; top: red red black */
    memcpy(b + off, rows, 8);
    size_t n = off + 8;
    put32(b + 2, (uint32_t)n);
    return n;
}

static void test_bmp(void)
{
    struct bgi_rgb_image im;
    char err[256];
    unsigned char b[200];
    size_t n = bmp8(b);
    CHECK(load_str((const char *)b, n, &im, err, sizeof err) == 0, "8-bit BMP: %s", err);
    CHECK(im.rgb && im.w == 3 && im.h == 2 && px(&im, 0, 0, 255, 0, 0) && px(&im, 1, 0, 255, 0, 0) &&
              px(&im, 2, 0, 0, 0, 0) && px(&im, 0, 1, 0, 0, 255) && px(&im, 1, 1, 0, 255, 0) &&
              px(&im, 2, 1, 255, 0, 0),
          "8-bit BMP pixels");
    bgi_image_free(&im);
    /* cut short anywhere: refused */
    int bad = 0;
    for (size_t k = 0; k < n; k++)
        bad += load_str((const char *)b, k, &im, err, sizeof err) == 0;
    CHECK(bad == 0, "%d truncated BMPs loaded", bad);
    unsigned char c[200];
#define BMP_BAD(what)                                                                         \
    do {                                                                                      \
        memcpy(c, b, n);                                                                      \
        what;                                                                                 \
        CHECK(load_str((const char *)c, n, &im, err, sizeof err) < 0 && im.rgb == NULL, #what); \
    } while (0)
    BMP_BAD(c[28] = 16);                 /* 16 bits per pixel */
    BMP_BAD(c[28] = 2);                  /* 2 bits per pixel */
    BMP_BAD(c[30] = 1);                  /* RLE8 */
    BMP_BAD(put32(c + 18, 0xfffffffdu)); /* width -3 */
    BMP_BAD(put32(c + 18, 5000));        /* too wide */
    BMP_BAD(put32(c + 46, 300));         /* 300 palette colours */
    BMP_BAD(c[14 + 40 + 16] = 7);        /* index outside the palette */
    BMP_BAD(put32(c + 10, 190));         /* pixels beyond the end */
    BMP_BAD(put32(c + 14, 64));          /* OS/2 2.x header */
    /* 4 bits: two pixels a byte, the first in the high half; 1 bit: 9 pixels
     * across two bytes, the first in the top bit */
    unsigned char q[14 + 40 + 64 + 8] = { 0 };
    bmp_header(q, 14 + 40 + 64, 3, 2, 4);
    for (int i = 0; i < 16; i++) { /* palette entry i: R = 16 i, G = 255 - i, B = i */
        q[54 + 4 * i] = (unsigned char)i;
        q[54 + 4 * i + 1] = (unsigned char)(255 - i);
        q[54 + 4 * i + 2] = (unsigned char)(16 * i);
    }
    const unsigned char rows4[8] = { 0x12, 0x30, 0, 0, 0xfe, 0xd0, 0, 0 }; /* bottom: 1 2 3, top: 15 14 13 */
    memcpy(q + 118, rows4, 8);
    CHECK(load_str((const char *)q, sizeof q, &im, err, sizeof err) == 0 && px(&im, 0, 0, 240, 240, 15) &&
              px(&im, 2, 0, 208, 242, 13) && px(&im, 0, 1, 16, 254, 1) && px(&im, 2, 1, 48, 252, 3),
          "4-bit BMP: %s", err);
    bgi_image_free(&im);
    unsigned char o[14 + 40 + 8 + 4] = { 0 };
    bmp_header(o, 14 + 40 + 8, 9, 1, 1);
    const unsigned char pal1[8] = { 0, 0, 0, 0, 255, 255, 255, 0 };
    memcpy(o + 54, pal1, 8);
    o[62] = 0xa5; /* 1 0 1 0 0 1 0 1 */
    o[63] = 0x80; /* 1 */
    CHECK(load_str((const char *)o, sizeof o, &im, err, sizeof err) == 0 && px(&im, 0, 0, 255, 255, 255) &&
              px(&im, 1, 0, 0, 0, 0) && px(&im, 7, 0, 255, 255, 255) && px(&im, 8, 0, 255, 255, 255) &&
              px(&im, 6, 0, 0, 0, 0),
          "1-bit BMP: %s", err);
    bgi_image_free(&im);
    put32(o + 46, 1); /* a 1-colour palette: index 1 is outside it */
    CHECK(load_str((const char *)o, sizeof o, &im, err, sizeof err) == -EINVAL, "index outside a short palette");
    /* 32-bit top-down */
    unsigned char t[14 + 40 + 8] = { 0 };
    bmp_header(t, 54, 1, -2, 32);
    const unsigned char px32[8] = { 1, 2, 3, 0, 4, 5, 6, 0 };
    memcpy(t + 54, px32, 8);
    CHECK(load_str((const char *)t, sizeof t, &im, err, sizeof err) == 0 && px(&im, 0, 0, 3, 2, 1) &&
              px(&im, 0, 1, 6, 5, 4),
          "32-bit top-down: %s", err);
    bgi_image_free(&im);
    /* written 24-bit bottom-up with padding (width 5: 15 bytes + 1), read back */
    unsigned char pix[5 * 3 * 3];
    for (size_t i = 0; i < sizeof pix; i++)
        pix[i] = (unsigned char)(i * 11 + 1);
    struct bgi_rgb_image src = { 5, 3, pix };
    CHECK(bgi_image_save("t-rt.bmp", &src, err, sizeof err) == 0, "%s", err);
    struct stat st;
    CHECK(stat("t-rt.bmp", &st) == 0 && st.st_size == 54 + 16 * 3, "BMP size %lld", (long long)st.st_size);
    FILE *f = fopen("t-rt.bmp", "rb");
    unsigned char hd[54 + 16];
    CHECK(f && fread(hd, 1, sizeof hd, f) == sizeof hd, "read back");
    if (f)
        fclose(f);
    CHECK(hd[28] == 24 && hd[30] == 0 && hd[22] == 3, "24-bit, BI_RGB, height +3 (bottom-up)");
    CHECK(hd[54] == pix[2 * 15 + 2] && hd[55] == pix[2 * 15 + 1] && hd[56] == pix[2 * 15], "bottom row first, BGR");
    CHECK(bgi_image_load("t-rt.bmp", &im, err, sizeof err) == 0 && memcmp(im.rgb, pix, sizeof pix) == 0,
          "BMP round trip: %s", err);
    bgi_image_free(&im);
}

static void on_alarm(int sig)
{
    (void)sig;
    static const char msg[] = "test_imagefile: blocked on a FIFO\n";
    if (write(2, msg, sizeof msg - 1) < 0)
        _exit(3);
    _exit(2);
}

static void test_not_files(void)
{
    struct bgi_rgb_image im;
    char err[256];
    unlink("t-fifo");
    CHECK(mkfifo("t-fifo", 0600) == 0, "mkfifo");
    signal(SIGALRM, on_alarm);
    alarm(10); /* a hang fails the test instead of stalling the suite */
    CHECK(bgi_image_load("t-fifo", &im, err, sizeof err) == -EINVAL && strstr(err, "FIFO"), "FIFO: %s", err);
    alarm(0);
    mkdir("t-dir", 0700);
    CHECK(bgi_image_load("t-dir", &im, err, sizeof err) == -EISDIR && strstr(err, "a directory"), "dir: %s", err);
    CHECK(bgi_image_load("/dev/null", &im, err, sizeof err) == -EINVAL && strstr(err, "character device"), "%s",
          err);
    CHECK(bgi_image_load("no-such.png", &im, err, sizeof err) == -ENOENT && strstr(err, "no-such.png"), "%s", err);
    write_bytes("t-empty.ppm", "", 0);
    CHECK(bgi_image_load("t-empty.ppm", &im, err, sizeof err) == -EINVAL, "empty: %s", err);
    CHECK(bgi_image_load(NULL, &im, err, sizeof err) == -EINVAL, "NULL");
}

static unsigned long screen_sum(void)
{
    unsigned long s = 0;
    for (int y = 0; y <= getmaxy(); y++)
        for (int x = 0; x <= getmaxx(); x++)
            s = s * 31 + getpixel(x, y);
    return s;
}

static void test_calls(void)
{
    /* 4x3, each pixel its own colour */
    char ppm[64] = "P6 4 3 255\n";
    size_t h = strlen(ppm);
    unsigned char pix[36];
    for (int i = 0; i < 12; i++) {
        pix[3 * i] = (unsigned char)(20 * i);
        pix[3 * i + 1] = (unsigned char)(255 - 20 * i);
        pix[3 * i + 2] = (unsigned char)(i * 7);
    }
    memcpy(ppm + h, pix, 36);
    write_bytes("t-4x3.ppm", ppm, h + 36);
    readimagefile("t-4x3.ppm", 10, 20, INT_MAX, INT_MAX);
    CHECK(graphresult() == grOk, "readimagefile");
    int bad = 0, outside = 0;
    for (int y = 0; y < 30; y++)
        for (int x = 0; x < 30; x++) {
            unsigned v = getpixel(x, y);
            if (x >= 10 && x < 14 && y >= 20 && y < 23) {
                const unsigned char *p = pix + ((y - 20) * 4 + (x - 10)) * 3;
                bad += v != (unsigned)COLOR(p[0], p[1], p[2]);
            } else {
                outside += v != 0;
            }
        }
    CHECK(bad == 0 && outside == 0, "natural size: %d wrong, %d outside", bad, outside);
    /* scaled 2x into 8x6 (corners in any order), exact 2x2 blocks */
    cleardevice();
    readimagefile("t-4x3.ppm", 107, 105, 100, 100);
    bad = outside = 0;
    for (int y = 90; y < 120; y++)
        for (int x = 90; x < 120; x++) {
            unsigned v = getpixel(x, y);
            if (x >= 100 && x < 108 && y >= 100 && y < 106) {
                const unsigned char *p = pix + (((y - 100) / 2) * 4 + (x - 100) / 2) * 3;
                bad += v != (unsigned)COLOR(p[0], p[1], p[2]);
            } else {
                outside += v != 0;
            }
        }
    CHECK(bad == 0 && outside == 0, "2x: %d wrong, %d outside", bad, outside);
    /* in a viewport: relative and clipped */
    setviewport(200, 200, 201, 201, 1);
    readimagefile("t-4x3.ppm", 0, 0, INT_MAX, INT_MAX);
    setviewport(0, 0, getmaxx(), getmaxy(), 1);
    CHECK(getpixel(200, 200) == (unsigned)COLOR(pix[0], pix[1], pix[2]) && getpixel(202, 200) == 0 &&
              getpixel(201, 201) == (unsigned)COLOR(pix[15], pix[16], pix[17]),
          "viewport");

    /* bad files draw nothing and set graphresult */
    setcolor(YELLOW);
    bar(300, 300, 310, 310);
    unsigned long before = screen_sum();
    readimagefile("no-such.png", 0, 0, INT_MAX, INT_MAX);
    CHECK(graphresult() == grFileNotFound, "missing");
    write_bytes("t-bad.ppm", "P6 4 4 255\nabc", 14);
    readimagefile("t-bad.ppm", 0, 0, 100, 100);
    CHECK(graphresult() == grIOerror, "malformed");
    readimagefile("t-fifo", 0, 0, 100, 100);
    CHECK(graphresult() == grIOerror, "FIFO");
    readimagefile(NULL, 0, 0, 100, 100);
    CHECK(graphresult() == grFileNotFound, "NULL");
    CHECK(screen_sum() == before, "a bad file drew something");

    /* writeimagefile: what the screen shows, in every format */
    cleardevice();
    setfillstyle(SOLID_FILL, RED);
    bar(10, 20, 19, 24);
    putpixel(0, 0, COLOR(1, 2, 3));
    struct bgi_rgb_image a, b, c;
    char err[256];
    writeimagefile("t-screen.bmp", 0, 0, INT_MAX, INT_MAX, 1, NULL);
    CHECK(graphresult() == grOk, "write bmp");
    writeimagefile("t-screen.png", 0, 0, INT_MAX, INT_MAX, 1, NULL);
    writeimagefile("t-screen.ppm", 0, 0, INT_MAX, INT_MAX, 1, NULL);
    CHECK(bgi_image_load("t-screen.bmp", &a, err, sizeof err) == 0 && a.w == getmaxx() + 1 && a.h == getmaxy() + 1,
          "%s", err);
    CHECK(bgi_image_load("t-screen.png", &b, err, sizeof err) == 0, "%s", err);
    CHECK(bgi_image_load("t-screen.ppm", &c, err, sizeof err) == 0, "%s", err);
    size_t sz = (size_t)a.w * a.h * 3;
    CHECK(a.rgb && b.rgb && c.rgb && b.w == a.w && c.w == a.w && memcmp(a.rgb, b.rgb, sz) == 0 &&
              memcmp(a.rgb, c.rgb, sz) == 0,
          "formats differ");
    /* VGA red is DAC (42, 0, 0): 42 * 255 / 63 rounded = 170 */
    CHECK(a.rgb && px(&a, 10, 20, 170, 0, 0) && px(&a, 19, 24, 170, 0, 0) && px(&a, 20, 24, 0, 0, 0) &&
              px(&a, 0, 0, 1, 2, 3),
          "screen pixels");
    bgi_image_free(&a);
    bgi_image_free(&b);
    bgi_image_free(&c);
    /* a part, corners in any order */
    writeimagefile("t-part.ppm", 19, 24, 10, 20, 1, NULL);
    CHECK(bgi_image_load("t-part.ppm", &a, err, sizeof err) == 0 && a.w == 10 && a.h == 5 && px(&a, 0, 0, 170, 0, 0) &&
              px(&a, 9, 4, 170, 0, 0),
          "part: %s", err);
    bgi_image_free(&a);
    /* another extension: BMP, as WinBGIm */
    writeimagefile("t-other.jpg", 0, 0, 9, 9, 1, NULL);
    CHECK(graphresult() == grOk, "jpg name");
    CHECK(bgi_image_load("t-other.jpg", &a, err, sizeof err) == 0 && a.w == 10, "BMP under .jpg: %s", err);
    bgi_image_free(&a);
    /* cannot be written */
    writeimagefile("t-dir/", 0, 0, 9, 9, 1, NULL);
    CHECK(graphresult() == grIOerror, "a directory");
    writeimagefile("t-off.bmp", 5000, 5000, INT_MAX, INT_MAX, 1, NULL);
    CHECK(graphresult() == grError, "off the screen");
    /* visual page, not the active one */
    setactivepage(1);
    cleardevice();
    writeimagefile("t-visual.ppm", 10, 20, 10, 20, 0, NULL);
    CHECK(bgi_image_load("t-visual.ppm", &a, err, sizeof err) == 0 && px(&a, 0, 0, 170, 0, 0), "visual: %s", err);
    bgi_image_free(&a);
    writeimagefile("t-active.ppm", 10, 20, 10, 20, 1, NULL);
    CHECK(bgi_image_load("t-active.ppm", &a, err, sizeof err) == 0 && px(&a, 0, 0, 0, 0, 0), "active: %s", err);
    bgi_image_free(&a);
    setactivepage(0);
}

int main(void)
{
    test_pnm();
    test_png();
    test_bmp();
    test_not_files();
    readimagefile("t-4x3.ppm", 0, 0, 1, 1);
    CHECK(graphresult() == grNoInitGraph, "before initgraph");
    int gd = DETECT, gm;
    initgraph(&gd, &gm, "");
    test_calls();
    closegraph();
    return done("imagefile");
}
