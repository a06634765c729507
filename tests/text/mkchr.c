/*
 * mkchr - writes a Borland .CHR stroked font made from a Hershey .jhf font,
 * for tests and fixtures (test-only; not installed).
 *
 *   mkchr [--name TRIP] [--cap 24] [--dec -6] [--first 32] [--last 126] IN.jhf OUT.CHR
 *
 * The Hershey capitals are scaled to 7/8 of --cap (the proportion of
 * Borland's TRIP.CHR), the header gets org_to_cap = cap, org_to_dec = dec;
 * characters --first..--last (within 32..126).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "chrgen.h"
#include "graphics.h"

static int usage(void)
{
    fprintf(stderr, "usage: mkchr [--name NAME4] [--cap 1..63] [--dec -63..0] [--first 32..126] [--last 32..126] IN.jhf "
                    "OUT.CHR\n");
    return 2;
}

int main(int argc, char **argv)
{
    const char *name = "TRIP";
    int cap = 24, dec = -6, first = 32, last = 126, i = 1;
    for (; i + 1 < argc && strncmp(argv[i], "--", 2) == 0; i += 2) {
        if (strcmp(argv[i], "--name") == 0)
            name = argv[i + 1];
        else if (strcmp(argv[i], "--cap") == 0)
            cap = atoi(argv[i + 1]);
        else if (strcmp(argv[i], "--dec") == 0)
            dec = atoi(argv[i + 1]);
        else if (strcmp(argv[i], "--first") == 0)
            first = atoi(argv[i + 1]);
        else if (strcmp(argv[i], "--last") == 0)
            last = atoi(argv[i + 1]);
        else
            return usage();
    }
    if (argc - i != 2 || strlen(name) != 4 || cap < 1 || cap > 63 || dec > 0 || dec < -63 || first < 32 ||
        last > 126 || last < first)
        return usage();
    FILE *in = fopen(argv[i], "rb");
    if (!in) {
        perror(argv[i]);
        return 1;
    }
    static char buf[BGI_JHF_MAX_BYTES];
    size_t n = fread(buf, 1, sizeof buf, in);
    fclose(in);
    bgi_stroke_font *f = NULL;
    if (bgi_jhf_load(buf, n, cap, dec, &f) != grOk) {
        fprintf(stderr, "mkchr: %s: not a Hershey .jhf font\n", argv[i]);
        return 1;
    }
    size_t len = 0;
    const char *err = NULL;
    unsigned char *chr = chrgen_build(f, name, first, last, &len, &err);
    bgi_stroke_font_free(f);
    if (!chr) {
        fprintf(stderr, "mkchr: %s: %s\n", argv[i], err);
        return 1;
    }
    FILE *out = fopen(argv[i + 1], "wb");
    if (!out || fwrite(chr, 1, len, out) != len || fclose(out) != 0) {
        perror(argv[i + 1]);
        free(chr);
        return 1;
    }
    free(chr);
    return 0;
}
