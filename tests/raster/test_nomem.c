/* test_nomem.c - fill_poly and flood report -ENOMEM cleanly when memory runs
 * out (address space limited with setrlimit; skipped under ASan, whose
 * shadow memory needs the address space). */
#include <errno.h>
#include <sys/resource.h>

#include "common.h"

#if defined(__SANITIZE_ADDRESS__)
int main(void)
{
    printf("raster_nomem: skipped under ASan\n");
    return 77;
}
#else
static size_t vm_bytes(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (f) {
        if (fscanf(f, "%lu", &pages) != 1)
            pages = 0;
        fclose(f);
    }
    return (size_t)pages * 4096u;
}

int main(void)
{
    /* a big canvas (untouched pages cost no memory) whose flood bitmap needs 32 MiB */
    bgi_canvas c;
    if (bgi_canvas_init(&c, 16384, 16384) != 0) {
        printf("raster_nomem: no 1 GiB of address space for the canvas, skipped\n");
        return 77;
    }
    size_t npts = 4000000;
    int64_t *xy = malloc(sizeof(int64_t) * 2 * npts);
    CHECK(xy != NULL, "points");
    for (size_t i = 0; i < 2 * npts; i++)
        xy[i] = (int64_t)(i * 7919 % 1000);
    struct rlimit rl = { vm_bytes() + (16u << 20), RLIM_INFINITY };
    rl.rlim_max = rl.rlim_cur;
    CHECK(setrlimit(RLIMIT_AS, &rl) == 0, "setrlimit");
    bgi_paint p = { 1, 0, NULL };
    int rc = bgi_raster_flood(&c, t_full(&c), 5, 5, 9, &p);
    CHECK(rc == -ENOMEM, "flood rc %d", rc);
    CHECK(t_get(&c, 5, 5) == 0, "flood painted without memory");
    rc = bgi_raster_fill_poly(&c, t_full(&c), xy, (int)npts, &p);
    CHECK(rc == -ENOMEM, "fill_poly rc %d", rc);
    CHECK(bgi_rect_is_empty(c.dirty), "damage without drawing");
#ifndef T_WIDE
    /* a true colour on the big byte page needs 1 GiB of 32-bit cells: no
     * widening, nothing drawn, the page as it was */
    bgi_paint tc = { 0x04123456u, 0, NULL };
    rc = bgi_raster_fill_poly(&c, t_full(&c), xy, 3, &tc);
    CHECK(rc == -ENOMEM, "fill_poly in true colour without memory to widen: rc %d", rc);
    bgi_pen tpen = { 0x04123456u, 0xFFFF, 1, BGI_OP_COPY };
    bgi_raster_line(&c, t_full(&c), 0, 0, 100, 100, &tpen);
    CHECK(!c.wide && t_get(&c, 50, 50) == 0 && bgi_rect_is_empty(c.dirty), "line in true colour drew");
    CHECK(!bgi_canvas_store(&c, 7, 7, 0x04123456u) && t_get(&c, 7, 7) == 0, "store widened without memory");
    CHECK(c.widen_failed, "the failed widening is not recorded for graphresult");
#endif
    /* small work still succeeds under the same limit */
    bgi_canvas s;
    CHECK(bgi_canvas_init(&s, 64, 64) == 0, "small canvas");
    CHECK(bgi_raster_flood(&s, t_full(&s), 1, 1, 9, &p) == 0 && t_get(&s, 63, 63) == 1, "small flood");
    int64_t tri[] = { 0, 0, 60, 0, 0, 60 };
    CHECK(bgi_raster_fill_poly(&s, t_full(&s), tri, 3, &p) == 0, "small poly");
    return t_finish("raster_nomem");
}
#endif
