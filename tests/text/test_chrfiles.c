/*
 * test_chrfiles.c - where graphics.h programs find Borland's .CHR files:
 * the directory given to initgraph (when it is one here; "" is the current
 * directory), then $BGI_FONTDIR, any case of the name, before the Hershey
 * stand-ins; installuserfont with a path or a bare name; a malformed file
 * is grInvalidFont and DEFAULT_FONT; registerbgifont of a .CHR's bytes in
 * memory. The .CHR files are made by chrgen with
 * metrics unlike the Hershey stand-ins', so textheight tells which was used.
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "barebgi.h"
#include "chrgen.h"
#include "config.h"
#include "graphics.h"
#include "tctx.h"

static char base[] = "/tmp/barebgi-chr-XXXXXX";

static void write_file(const char *dir, const char *name, const void *b, size_t n)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    CHECK(f && fwrite(b, 1, n, f) == n);
    if (f)
        fclose(f);
}

/* The bytes of a .CHR named name4 of Hershey's face `jhf` at org_to_cap cap,
 * org_to_dec dec (malloc'ed, *len bytes). */
static unsigned char *build_chr(const char *name4, const char *jhf, int cap, int dec, size_t *len)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", BAREBGI_HERSHEY_DIR, jhf);
    FILE *f = fopen(path, "rb");
    static char buf[BGI_JHF_MAX_BYTES];
    size_t n = f ? fread(buf, 1, sizeof buf, f) : 0;
    if (f)
        fclose(f);
    bgi_stroke_font *font = NULL;
    CHECK_EQ(bgi_jhf_load(buf, n, cap, dec, &font), grOk);
    const char *err = NULL;
    unsigned char *chr = font ? chrgen_build(font, name4, 32, 126, len, &err) : NULL;
    CHECK(chr != NULL);
    bgi_stroke_font_free(font);
    return chr;
}

static void open_with(const char *path);

/* registerbgifont of .CHR bytes in memory, as a program that embeds them does. */
static void registered(const char *dir)
{
    size_t len = 0, other = 0;
    unsigned char *goth = build_chr("GOTH", "futural.jhf", 30, -8, &len);
    unsigned char *file = build_chr("GOTH", "futural.jhf", 20, -5, &other);
    CHECK_EQ(bgi_chr_size(goth, len), len);
    CHECK_EQ(bgi_chr_size(goth, len - 1), 0u); /* never past what is there */
    CHECK_EQ(bgi_chr_size(goth, SIZE_MAX), len);
    write_file(dir, "GOTH.CHR", file, other);
    CHECK_EQ(registerfarbgifont(goth), GOTHIC_FONT);
    CHECK_EQ(graphresult(), grOk);
    goth[CHRGEN_HEADER] = 'x'; /* the caller's bytes may change: the font was parsed */
    for (int round = 0; round < 2; round++) { /* kept across initgraphs */
        open_with(dir);
        settextstyle(GOTHIC_FONT, HORIZ_DIR, 4);
        CHECK_EQ(graphresult(), grOk);
        CHECK_EQ(textheight("H"), 38); /* the registered font, not GOTH.CHR (25) beside it */
        closegraph();
    }
    /* malformed (the header byte above), not a font, a name Borland has no place for */
    CHECK_EQ(registerbgifont((void (*)(void))goth), grInvalidFont);
    CHECK_EQ(graphresult(), grInvalidFont);
    static const unsigned char junk[16] = "not a font";
    CHECK_EQ(registerfarbgifont((void *)junk), grInvalidFont);
    unsigned char *odd = build_chr("ABCD", "futural.jhf", 30, -8, &len);
    CHECK_EQ(registerfarbgifont(odd), grInvalidFontNum);
    CHECK_EQ(graphresult(), grInvalidFontNum);
    unsigned char *trip = build_chr("trip", "futural.jhf", 12, -3, &len); /* any case */
    CHECK_EQ(registerfarbgifont(trip), TRIPLEX_FONT);
    open_with(dir);
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(textheight("H"), 15);
    closegraph();
    free(goth);
    free(file);
    free(odd);
    free(trip);
}

/* A .CHR of Hershey's face `jhf` at org_to_cap cap, org_to_dec dec, in dir/name. */
static void make_chr(const char *dir, const char *name, const char *jhf, int cap, int dec)
{
    size_t len = 0;
    unsigned char *chr = build_chr("TEST", jhf, cap, dec, &len);
    if (chr)
        write_file(dir, name, chr, len);
    free(chr);
}

static char *sub(const char *name)
{
    static char p[8][4096];
    static int i;
    char *r = p[i++ % 8];
    snprintf(r, 4096, "%s/%s", base, name);
    mkdir(r, 0700);
    return r;
}

static void open_with(const char *path)
{
    int gd = DETECT, gm;
    initgraph(&gd, &gm, path);
    CHECK_EQ(graphresult(), grOk);
}

int main(void)
{
    CHECK(mkdtemp(base) != NULL);
    char *tc = sub("tc"), *env = sub("env"), *broken = sub("broken");
    make_chr(tc, "trip.chr", "rowmant.jhf", 30, -8); /* lower case, as copied by some tools */
    make_chr(tc, "MINE.CHR", "futural.jhf", 20, -5);
    make_chr(env, "TRIP.CHR", "rowmans.jhf", 16, -4);
    write_file(broken, "TRIP.CHR", "PK\b\bBGI Stroked Font\x1a\x80\x00", 23);
    char mine[4200];
    snprintf(mine, sizeof mine, "%s/MINE.CHR", tc);

    /* initgraph's directory first */
    open_with(tc);
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(textheight("H"), 38); /* 30 - -8, not the stand-in's 30 */
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 1);
    CHECK_EQ(textheight("H"), 38 * 3 / 5); /* Borland's size table on the header's metrics */
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 10);
    CHECK_EQ(textheight("H"), 38 * 4);
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    cleardevice();
    outtextxy(20, 20, "Borland .CHR");
    int lit = 0;
    for (int y = 0; y < 80; y++)
        for (int x = 0; x < 300; x++)
            lit += getpixel(x, y) != BLACK;
    CHECK(lit > 200);
    tctx_png(bgi_current(), "chrfiles_trip");
    /* fonts without a .CHR there: the Hershey stand-in */
    settextstyle(SANS_SERIF_FONT, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(textheight("H"), 31);
    /* installuserfont: a path, and a bare name found in initgraph's directory */
    int id = installuserfont(mine);
    CHECK_EQ(id, 11);
    settextstyle(id, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(textheight("H"), 25);
    int bare = installuserfont("mine.chr");
    CHECK_EQ(bare, 12);
    settextstyle(bare, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(textheight("H"), 25);
    int missing = installuserfont("NONE.CHR");
    settextstyle(missing, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grFontNotFound);
    closegraph();

    /* a DOS path is not a directory here: BGI_FONTDIR's .CHR, else Hershey */
    open_with("C:\\TC\\BGI");
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(textheight("H"), 30);
    closegraph();
    const char *hershey = getenv("BGI_FONTDIR");
    char *saved = hershey ? strdup(hershey) : NULL;
    setenv("BGI_FONTDIR", env, 1);
    open_with("C:\\TC\\BGI");
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grOk);
    CHECK_EQ(textheight("H"), 20);
    /* initgraph's directory comes before BGI_FONTDIR */
    closegraph();
    open_with(tc);
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(textheight("H"), 38);
    closegraph();
    if (saved)
        setenv("BGI_FONTDIR", saved, 1);
    free(saved);

    /* "" is the current directory, as in Turbo C */
    char cwd[4096];
    CHECK(getcwd(cwd, sizeof cwd) != NULL);
    CHECK_EQ(chdir(tc), 0);
    open_with("");
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(textheight("H"), 38);
    closegraph();
    CHECK_EQ(chdir(cwd), 0);

    /* a malformed TRIP.CHR: grInvalidFont, DEFAULT_FONT, not the stand-in */
    open_with(broken);
    settextstyle(TRIPLEX_FONT, HORIZ_DIR, 4);
    CHECK_EQ(graphresult(), grInvalidFont);
    struct textsettingstype ts;
    gettextsettings(&ts);
    CHECK_EQ(ts.font, DEFAULT_FONT);
    CHECK_EQ(textheight("H"), 32); /* the 8x8 font at size 4 */
    closegraph();

    registered(sub("registered"));

    char cmd[4200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", base);
    CHECK_EQ(system(cmd), 0);
    return tctx_done("chrfiles");
}
