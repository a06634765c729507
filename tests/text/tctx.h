/*
 * tctx.h - a bare drawing context for the text tests: one page, full-screen
 * viewport, colour 15, Borland's text defaults, and helpers to look at the
 * pixels (checksums, PNG files for looking at them).
 */
#ifndef TEXT_TESTS_TCTX_H
#define TEXT_TESTS_TCTX_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "bgi/internal.h"
#include "text/text.h"

extern int tctx_failures;
#define CHECK(cond)                                                                  \
    do {                                                                             \
        if (!(cond)) {                                                               \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
            tctx_failures++;                                                         \
        }                                                                            \
    } while (0)
#define CHECK_EQ(a, b)                                                                                       \
    do {                                                                                                     \
        long long a_ = (long long)(a), b_ = (long long)(b);                                                  \
        if (a_ != b_) {                                                                                      \
            fprintf(stderr, "%s:%d: CHECK_EQ failed: %s == %lld, %s == %lld\n", __FILE__, __LINE__, #a, a_, \
                    #b, b_);                                                                                 \
            tctx_failures++;                                                                                 \
        }                                                                                                    \
    } while (0)

struct bgi *tctx_new(int w, int h);
void tctx_free(struct bgi *g);
void tctx_clear(struct bgi *g);
/* FNV-1a over the page's cells. */
uint32_t tctx_checksum(const struct bgi *g);
/* Number of cells != 0, and their bounding box (empty if none). */
long tctx_count(const struct bgi *g, bgi_rect *box);
static inline bgi_cell tctx_px(const struct bgi *g, int x, int y) { return bgi_canvas_get(&g->pages[0], x, y); }
/* With TEXT_PNG_DIR set, writes the page there as NAME.png (cells != 0 white). */
void tctx_png(const struct bgi *g, const char *name);
/* Exit status for main. */
int tctx_done(const char *name);

#endif
