/*
 * fonts.c - a context's table of stroked fonts, loaded lazily.
 *
 * Borland font 1..10 is, in this order: Borland's own .CHR file (TRIP.CHR,
 * ...; any case of the name) from the directory initgraph was given when
 * that is a directory here, then from $BGI_FONTDIR; else the Hershey face
 * of Debian's hershey-fonts-data that looks most like it, read from
 * $BGI_FONTDIR or else BAREBGI_HERSHEY_DIR (meson option hershey_dir) and
 * scaled to the metrics of Borland's own files (org_to_cap / org_to_dec of
 * each .CHR header), so textheight and layouts match Borland's. A .CHR that
 * is there but malformed is grInvalidFont (Borland's answer), not replaced.
 *
 *  font              Borland file  Hershey face            cap  dec
 *  TRIPLEX_FONT      TRIP.CHR      rowmant (Roman triplex)  24   -6
 *  SMALL_FONT        LITT.CHR      futural (Futura light)    7   -1
 *  SANS_SERIF_FONT   SANS.CHR      futuram (Futura medium)  25   -6
 *  GOTHIC_FONT       GOTH.CHR      gothiceng (Gothic Eng.)  25   -6
 *  SCRIPT_FONT       SCRI.CHR      scripts (Script simplex) 25  -11
 *  SIMPLEX_FONT      SIMP.CHR      rowmans (Roman simplex)  28   -6
 *  TRIPLEX_SCR_FONT  TSCR.CHR      scriptc (Script complex) 24   -6
 *  COMPLEX_FONT      LCOM.CHR      timesr (Times roman)     28   -6
 *  EUROPEAN_FONT     EURO.CHR      rowmand (Roman duplex)   45   -9
 *  BOLD_FONT         BOLD.CHR      timesrb (Times bold)     53   -6
 *
 * installuserfont's files are .CHR or .jhf, told apart by their first bytes.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config.h"
#include "graphics.h"
#include "text.h"
#include "../base/log.h"
#include "../filekind.h"

static const struct {
    const char *chr, *file;
    int cap, dec;
} builtin[11] = {
    { NULL, NULL, 0, 0 },
    { "TRIP.CHR", "rowmant.jhf", 24, -6 },  { "LITT.CHR", "futural.jhf", 7, -1 },
    { "SANS.CHR", "futuram.jhf", 25, -6 },  { "GOTH.CHR", "gothiceng.jhf", 25, -6 },
    { "SCRI.CHR", "scripts.jhf", 25, -11 }, { "SIMP.CHR", "rowmans.jhf", 28, -6 },
    { "TSCR.CHR", "scriptc.jhf", 24, -6 },  { "LCOM.CHR", "timesr.jhf", 28, -6 },
    { "EURO.CHR", "rowmand.jhf", 45, -9 },  { "BOLD.CHR", "timesrb.jhf", 53, -6 },
};

#define NSLOTS (BGI_FIRST_USER_FONT + BGI_MAX_USER_FONTS)

struct bgi_fonts {
    struct {
        char *path;             /* user fonts: as installed */
        bgi_stroke_font *font;  /* NULL until loaded */
        bgi_stroke_font *registered; /* registerbgifont's, for fonts 1..10 */
    } slot[NSLOTS];
    int nuser;
    char *driver_dir; /* initgraph's directory, when it is one */
};

const char *bgi_fonts_hershey_file(int font)
{
    return font >= 1 && font <= 10 ? builtin[font].file : NULL;
}

const char *bgi_fonts_chr_file(int font)
{
    return font >= 1 && font <= 10 ? builtin[font].chr : NULL;
}

struct bgi_fonts *bgi_fonts_new(void)
{
    return calloc(1, sizeof(struct bgi_fonts));
}

void bgi_fonts_free(struct bgi_fonts *fonts)
{
    if (!fonts)
        return;
    for (int i = 0; i < NSLOTS; i++) {
        free(fonts->slot[i].path);
        bgi_stroke_font_free(fonts->slot[i].font);
        bgi_stroke_font_free(fonts->slot[i].registered);
    }
    free(fonts->driver_dir);
    free(fonts);
}

bool bgi_fonts_valid(const struct bgi_fonts *fonts, int font)
{
    return (font >= 1 && font <= 10) || (font >= BGI_FIRST_USER_FONT && font < BGI_FIRST_USER_FONT + fonts->nuser);
}

static const char *font_dir(void)
{
    const char *d = getenv("BGI_FONTDIR");
    return d && *d ? d : BAREBGI_HERSHEY_DIR;
}

/* What the last font path read_file refused was, if not a regular file
 * (for the message; fonts load on the program's thread only). */
static const char *refused_kind;

/* Reads a whole regular file of at most BGI_JHF_MAX_BYTES. Opened without
 * blocking and checked before any read: a FIFO never hangs the program. */
static int read_file(const char *path, char **buf, size_t *len)
{
    refused_kind = NULL;
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0)
        return errno == ENOMEM ? grNoFontMem : grFontNotFound;
    struct stat st;
    if (fstat(fd, &st) < 0) {
        close(fd);
        return grFontNotFound;
    }
    if (!S_ISREG(st.st_mode)) {
        refused_kind = bgi_file_kind(st.st_mode);
        close(fd);
        return grFontNotFound;
    }
    if (st.st_size <= 0 || (unsigned long long)st.st_size > BGI_JHF_MAX_BYTES) {
        close(fd);
        return grInvalidFont;
    }
    size_t n = (size_t)st.st_size, got = 0;
    char *b = malloc(n);
    if (!b) {
        close(fd);
        return grNoFontMem;
    }
    while (got < n) {
        ssize_t r = read(fd, b + got, n - got);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            break; /* shrank while reading: parse what is there */
        got += (size_t)r;
    }
    close(fd);
    *buf = b;
    *len = got;
    return grOk;
}

static void bgi_log_font_error(const char *path, int err)
{
    if (err == grFontNotFound && refused_kind) {
        bgi_log_info("stroked font %s: is %s, not a font file; using DEFAULT_FONT", path, refused_kind);
        return;
    }
    bgi_log_info("stroked font %s: %s", path,
                 err == grFontNotFound ? "not found (set BGI_FONTDIR?), using DEFAULT_FONT"
                 : err == grNoFontMem  ? "out of memory"
                                       : "not a valid Borland .CHR or Hershey .jhf font, using DEFAULT_FONT");
}

/* A .CHR (by its signature) or a .jhf; cap and dec scale a .jhf (0: its own). */
static int load(const char *path, int cap, int dec, bgi_stroke_font **out)
{
    char *buf = NULL;
    size_t len = 0;
    int err = read_file(path, &buf, &len);
    if (err != grOk)
        return err;
    if (bgi_chr_is_chr(buf, len))
        err = bgi_chr_load(buf, len, out, NULL);
    else
        err = bgi_jhf_load(buf, len, cap, dec, out);
    free(buf);
    if (err == grOk)
        bgi_log_debug("stroked font %s loaded", path);
    return err;
}

/* dir/name in a fresh buffer, or NULL. */
static char *join(const char *dir, const char *name)
{
    size_t a = strlen(dir), b = strlen(name);
    char *p = malloc(a + b + 2);
    if (!p)
        return NULL;
    memcpy(p, dir, a);
    p[a] = '/';
    memcpy(p + a + 1, name, b + 1);
    return p;
}

/* dir/name, or the entry of dir whose name is name in another case (DOS
 * names: TRIP.CHR, trip.chr, Trip.Chr); NULL if neither is there. */
static char *find_in(const char *dir, const char *name)
{
    char *p = join(dir, name);
    if (!p || access(p, F_OK) == 0)
        return p;
    free(p);
    DIR *d = opendir(dir);
    if (!d)
        return NULL;
    char *found = NULL;
    for (struct dirent *e; !found && (e = readdir(d));)
        if (strcasecmp(e->d_name, name) == 0)
            found = join(dir, e->d_name);
    closedir(d);
    return found;
}

/* Looks for name in initgraph's directory, then in $BGI_FONTDIR, and loads
 * the first found into *out. grFontNotFound when it is in neither. */
static int load_borland(const struct bgi_fonts *fonts, const char *name, int cap, int dec, bgi_stroke_font **out)
{
    const char *env = getenv("BGI_FONTDIR");
    const char *dirs[2] = { fonts->driver_dir, env && *env ? env : NULL };
    for (int i = 0; i < 2; i++) {
        if (!dirs[i])
            continue;
        char *path = find_in(dirs[i], name);
        if (!path)
            continue;
        int err = load(path, cap, dec, out);
        if (err != grOk)
            bgi_log_font_error(path, err);
        free(path);
        if (err != grFontNotFound)
            return err;
    }
    return grFontNotFound;
}

void bgi_fonts_set_driver_dir(struct bgi_fonts *fonts, const char *path)
{
    const char *dir = path && *path ? path : "."; /* Turbo C: "" is the current directory */
    struct stat st;
    bool usable = path && stat(dir, &st) == 0 && S_ISDIR(st.st_mode);
    if (path && !usable) {
        /* A DOS path ("C:\\TC\\BGI", the usual one) is expected and harmless
         * (the drivers are built in): said with BGI_DEBUG only. Any other
         * path that is not a directory is probably a mistake: said always. */
        bool dos = strchr(path, '\\') || (path[0] && path[1] == ':');
        bgi_log(dos ? BGI_LOG_DEBUG : BGI_LOG_INFO,
                "initgraph's path \"%s\" is not a directory here: .CHR fonts are looked for in BGI_FONTDIR, "
                "else the Hershey equivalents are used",
                path);
    }
    free(fonts->driver_dir);
    fonts->driver_dir = usable ? strdup(dir) : NULL;
    /* each initgraph looks again (the directory, BGI_FONTDIR or the files
     * may have changed since), as Borland's closegraph forgets its fonts */
    for (int i = 1; i < NSLOTS; i++) {
        bgi_stroke_font_free(fonts->slot[i].font);
        fonts->slot[i].font = NULL;
    }
}

int bgi_fonts_get(struct bgi_fonts *fonts, int font, const bgi_stroke_font **out)
{
    *out = NULL;
    if (!bgi_fonts_valid(fonts, font))
        return grInvalidFontNum;
    if (fonts->slot[font].registered) {
        *out = fonts->slot[font].registered;
        return grOk;
    }
    if (fonts->slot[font].font) {
        *out = fonts->slot[font].font;
        return grOk;
    }
    int err;
    if (font <= 10) {
        err = load_borland(fonts, builtin[font].chr, 0, 0, &fonts->slot[font].font);
        if (err == grFontNotFound) {
            char *path = join(font_dir(), builtin[font].file);
            if (!path)
                return grNoFontMem;
            err = load(path, builtin[font].cap, builtin[font].dec, &fonts->slot[font].font);
            if (err != grOk)
                bgi_log_font_error(path, err);
            free(path);
        }
    } else {
        const char *path = fonts->slot[font].path;
        err = load(path, 0, 0, &fonts->slot[font].font);
        if (err == grFontNotFound && !strchr(path, '/')) {
            /* a bare name: initgraph's directory, BGI_FONTDIR, the Hershey directory */
            err = load_borland(fonts, path, 0, 0, &fonts->slot[font].font);
            if (err == grFontNotFound) {
                char *alt = find_in(font_dir(), path);
                if (alt) {
                    err = load(alt, 0, 0, &fonts->slot[font].font);
                    free(alt);
                }
            }
        }
        if (err != grOk)
            bgi_log_font_error(path, err);
    }
    *out = fonts->slot[font].font;
    return err;
}

int bgi_fonts_install(struct bgi_fonts *fonts, const char *path)
{
    if (!path || !*path)
        return grError;
    for (int i = 0; i < fonts->nuser; i++)
        if (strcmp(fonts->slot[BGI_FIRST_USER_FONT + i].path, path) == 0)
            return BGI_FIRST_USER_FONT + i;
    if (fonts->nuser >= BGI_MAX_USER_FONTS)
        return grError;
    char *copy = strdup(path);
    if (!copy)
        return grNoFontMem;
    int id = BGI_FIRST_USER_FONT + fonts->nuser++;
    fonts->slot[id].path = copy;
    return id;
}

int bgi_fonts_register(struct bgi_fonts *fonts, const void *chr, size_t len)
{
    bgi_stroke_font *f = NULL;
    char name[5];
    int err = bgi_chr_load(chr, len, &f, name);
    if (err != grOk)
        return err;
    /* Borland's table knows its fonts by the header's 4-letter name */
    for (int i = 1; i <= 10; i++) {
        if (strncasecmp(builtin[i].chr, name, 4) == 0) {
            bgi_stroke_font_free(fonts->slot[i].registered);
            fonts->slot[i].registered = f;
            bgi_log_debug("registerbgifont: %s registered as font %d", name, i);
            return i;
        }
    }
    bgi_log_info("registerbgifont: a font named \"%s\" is none of Borland's ten (TRIP LITT SANS GOTH SCRI SIMP "
                 "TSCR LCOM EURO BOLD): grInvalidFontNum", name);
    bgi_stroke_font_free(f);
    return grInvalidFontNum;
}
