/*
 * bench-pack565.c - the AVX2 loop of true colours to RGB565 (the one present
 * of 32-bit cells in the speed table still below half of memcpy: the first
 * present of unmarked true-colour rows, a 32-row band at scale 1; rows
 * marked all true colours go without the group test, the "no group test"
 * variant here), measured alone beside memcpy, with the variants tried
 * instead of it. Not a test and not the library's code: each variant is a
 * copy of the loop with one thing changed, so that the README's "every
 * other pack tried was slower or equal" can be measured again. The first
 * variant is the library's loop (src/display/convert_row32.h), the others
 * differ from it as their names say. Every variant's pixels are compared
 * with the first's.
 *
 * Usage: bench-pack565 [rows [rounds]]   (rows 32: the band, 40 KB of pixels
 *        from 80 KB of cells; 4: everything in L1, where only the instructions
 *        cost; rounds 30, 1 as a smoke test)
 */
#include <immintrin.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "graphics.h" /* BAREBGI_RGB_FLAG */

enum { W = 640 };

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

#define AI static inline __attribute__((always_inline, target("avx2")))
#define KEEP (0x00f8fcf8 | BAREBGI_RGB_FLAG)

AI __m256i load(const uint32_t *p) { return _mm256_loadu_si256((const __m256i *)p); }
AI __m256i load_kept(const uint32_t *p) { return _mm256_and_si256(load(p), _mm256_set1_epi32(KEEP)); }
AI void store(uint16_t *p, __m256i v) { _mm256_storeu_si256((__m256i *)p, v); }
AI int all_rgb(__m256i a, __m256i b, __m256i c, __m256i d)
{
    __m256i t = _mm256_and_si256(_mm256_and_si256(a, b), _mm256_and_si256(c, d));
    return _mm256_testc_si256(t, _mm256_set1_epi32(BAREBGI_RGB_FLAG));
}

/* 16 kept cells to 16 pixels: B*1 + G*64 and R*1 (pmaddubsw), then *1 and
 * *2048 (pmaddwd): the 565 value times 8; >> 3, one pack, the lane fix. */
AI __m256i madd_pair(__m256i v)
{
    v = _mm256_maddubs_epi16(v, _mm256_set1_epi32(0x00014001));
    return _mm256_madd_epi16(v, _mm256_set1_epi32(0x08000001));
}
AI __m256i pack_lib(__m256i a, __m256i b)
{
    a = _mm256_srli_epi32(madd_pair(a), 3);
    b = _mm256_srli_epi32(madd_pair(b), 3);
    return _mm256_permute4x64_epi64(_mm256_packus_epi32(a, b), 0xd8);
}
/* The lane fix by vpermd instead of vpermq. */
AI __m256i pack_permd(__m256i a, __m256i b)
{
    a = _mm256_srli_epi32(madd_pair(a), 3);
    b = _mm256_srli_epi32(madd_pair(b), 3);
    return _mm256_permutevar8x32_epi32(_mm256_packus_epi32(a, b),
                                       _mm256_setr_epi32(0, 1, 4, 5, 2, 3, 6, 7));
}
/* The shift by a multiply on one of the two vectors: pmulhrsw by 4096 and
 * 32767 gives B + G*64 >> 3 and R (exact: the low 3 bits are 0), pmaddwd
 * by 1 and 256 puts R in place. */
AI __m256i pack_mulhrs_half(__m256i a, __m256i b)
{
    a = _mm256_srli_epi32(madd_pair(a), 3);
    b = _mm256_maddubs_epi16(b, _mm256_set1_epi32(0x00014001));
    b = _mm256_mulhrs_epi16(b, _mm256_set1_epi32(0x7fff1000));
    b = _mm256_madd_epi16(b, _mm256_set1_epi32(0x01000001));
    return _mm256_permute4x64_epi64(_mm256_packus_epi32(a, b), 0xd8);
}
/* The value built at bits 8..23 (R*4, then *32 and *16384) and narrowed by
 * pshufb and OR instead of a shift and a pack. */
AI __m256i pack_shuf_or(__m256i a, __m256i b)
{
    const __m256i bw = _mm256_set1_epi32(0x00044001), ww = _mm256_set1_epi32(0x40000020);
    const __m256i lo = _mm256_setr_epi8(1, 2, 5, 6, 9, 10, 13, 14, -1, -1, -1, -1, -1, -1, -1, -1,
                                        1, 2, 5, 6, 9, 10, 13, 14, -1, -1, -1, -1, -1, -1, -1, -1);
    const __m256i hi = _mm256_setr_epi8(-1, -1, -1, -1, -1, -1, -1, -1, 1, 2, 5, 6, 9, 10, 13, 14,
                                        -1, -1, -1, -1, -1, -1, -1, -1, 1, 2, 5, 6, 9, 10, 13, 14);
    a = _mm256_shuffle_epi8(_mm256_madd_epi16(_mm256_maddubs_epi16(a, bw), ww), lo);
    b = _mm256_shuffle_epi8(_mm256_madd_epi16(_mm256_maddubs_epi16(b, bw), ww), hi);
    return _mm256_permute4x64_epi64(_mm256_or_si256(a, b), 0xd8);
}

static const uint32_t *cells;
static uint16_t *dst;
static int rows;

/* One group of 32 cells a round, tested; PACK and how the cells are loaded
 * (LOAD) vary. */
#define GROUP_LOOP(NAME, LOAD, PACK)                                                          \
    __attribute__((noinline, target("avx2"))) static void NAME(void)                          \
    {                                                                                         \
        for (int y = 0; y < rows; y++) {                                                      \
            const uint32_t *in = cells + (size_t)y * W;                                       \
            uint16_t *out = dst + (size_t)y * W;                                              \
            for (int i = 0; i + 32 <= W; i += 32) {                                           \
                __m256i a = LOAD(in + i), b = LOAD(in + i + 8), c = LOAD(in + i + 16),        \
                        d = LOAD(in + i + 24);                                                \
                if (!all_rgb(a, b, c, d))                                                     \
                    abort();                                                                  \
                store(out + i, PACK(a, b));                                                   \
                store(out + i + 16, PACK(c, d));                                              \
            }                                                                                 \
        }                                                                                     \
    }
GROUP_LOOP(v_library, load_kept, pack_lib)
GROUP_LOOP(v_permd, load_kept, pack_permd)
GROUP_LOOP(v_mulhrs_half, load_kept, pack_mulhrs_half)
GROUP_LOOP(v_shuf_or, load_kept, pack_shuf_or)

/* Loaded unmasked, the mask a separate instruction after the load (the
 * loop before this session). */
AI __m256i pack_masked(__m256i a, __m256i b)
{
    const __m256i k = _mm256_set1_epi32(0x00f8fcf8);
    return pack_lib(_mm256_and_si256(a, k), _mm256_and_si256(b, k));
}
GROUP_LOOP(v_mask_after_load, load, pack_masked)

/* No group test (wrong on mixed pages: only what the test costs). */
__attribute__((noinline, target("avx2"))) static void v_no_test(void)
{
    for (int y = 0; y < rows; y++) {
        const uint32_t *in = cells + (size_t)y * W;
        uint16_t *out = dst + (size_t)y * W;
        for (int i = 0; i + 16 <= W; i += 16)
            store(out + i, pack_lib(load_kept(in + i), load_kept(in + i + 8)));
    }
}

/* One test for two groups. */
__attribute__((noinline, target("avx2"))) static void v_test_two_groups(void)
{
    for (int y = 0; y < rows; y++) {
        const uint32_t *in = cells + (size_t)y * W;
        uint16_t *out = dst + (size_t)y * W;
        for (int i = 0; i + 64 <= W; i += 64) {
            __m256i a = load_kept(in + i), b = load_kept(in + i + 8), c = load_kept(in + i + 16),
                    d = load_kept(in + i + 24), e = load_kept(in + i + 32),
                    f = load_kept(in + i + 40), g = load_kept(in + i + 48),
                    h = load_kept(in + i + 56);
            if (!all_rgb(_mm256_and_si256(a, b), _mm256_and_si256(c, d), _mm256_and_si256(e, f),
                         _mm256_and_si256(g, h)))
                abort();
            store(out + i, pack_lib(a, b));
            store(out + i + 16, pack_lib(c, d));
            store(out + i + 32, pack_lib(e, f));
            store(out + i + 48, pack_lib(g, h));
        }
    }
}

/* The group test on the integer side: the 32 cells' flags AND-ed as 16
 * 64-bit words (the asm keeps GCC from making it vector code again), so
 * that the vector pipes do only the pack. */
__attribute__((noinline, target("avx2"))) static void v_scalar_test(void)
{
    const uint64_t flags = (uint64_t)BAREBGI_RGB_FLAG << 32 | BAREBGI_RGB_FLAG;
    for (int y = 0; y < rows; y++) {
        const uint32_t *in = cells + (size_t)y * W;
        uint16_t *out = dst + (size_t)y * W;
        for (int i = 0; i + 32 <= W; i += 32) {
            uint64_t acc[4] = { flags, flags, flags, flags }, w;
            _Pragma("GCC unroll 16") for (int k = 0; k < 16; k++) {
                memcpy(&w, in + i + 2 * k, 8);
                __asm__("and %1, %0" : "+r"(acc[k % 4]) : "rm"(w));
            }
            if (((acc[0] & acc[1]) & (acc[2] & acc[3]) & flags) != flags)
                abort();
            __m256i a = load_kept(in + i), b = load_kept(in + i + 8), c = load_kept(in + i + 16),
                    d = load_kept(in + i + 24);
            store(out + i, pack_lib(a, b));
            store(out + i + 16, pack_lib(c, d));
        }
    }
}

/* A row built in a buffer on the stack, then copied by memcpy. */
__attribute__((noinline, target("avx2"))) static void v_row_buffer(void)
{
    uint16_t buf[W] __attribute__((aligned(64)));
    for (int y = 0; y < rows; y++) {
        const uint32_t *in = cells + (size_t)y * W;
        for (int i = 0; i + 32 <= W; i += 32) {
            __m256i a = load_kept(in + i), b = load_kept(in + i + 8), c = load_kept(in + i + 16),
                    d = load_kept(in + i + 24);
            if (!all_rgb(a, b, c, d))
                abort();
            store(buf + i, pack_lib(a, b));
            store(buf + i + 16, pack_lib(c, d));
        }
        memcpy(dst + (size_t)y * W, buf, sizeof buf);
    }
}

/* The memory traffic alone: the cells loaded and 16-bit lanes stored, two
 * shifts and a pack for 16 cells (wrong pixels: no comparison). */
__attribute__((noinline, target("avx2"))) static void v_load_store_only(void)
{
    for (int y = 0; y < rows; y++) {
        const uint32_t *in = cells + (size_t)y * W;
        uint16_t *out = dst + (size_t)y * W;
        for (int i = 0; i + 16 <= W; i += 16)
            store(out + i, _mm256_packus_epi32(_mm256_srli_epi32(load(in + i), 16),
                                               _mm256_srli_epi32(load(in + i + 8), 16)));
    }
}

static const uint16_t *copy_src;
__attribute__((noinline)) static void v_memcpy(void)
{
    memcpy(dst, copy_src, (size_t)rows * W * sizeof *dst);
    __asm__ volatile("" : : "r"(dst) : "memory");
}

int main(int argc, char **argv)
{
    rows = argc > 1 ? atoi(argv[1]) : 32;
    int rounds = argc > 2 ? atoi(argv[2]) : 30;
    if (rows < 1 || rows > 480 || rounds < 1) {
        fprintf(stderr, "bench-pack565: rows must be 1..480, rounds at least 1\n");
        return 2;
    }
    if (!__builtin_cpu_supports("avx2")) {
        printf("bench-pack565: this CPU has no AVX2: nothing to measure\n");
        return 0;
    }
    size_t n = (size_t)rows * W;
    const char *off = getenv("PACK565_CELL_OFFSET"); /* bytes past a page, a multiple of 64 */
    size_t cell_off = off ? (size_t)atoi(off) % 4096 / 64 * 64 : 0;
    uint8_t *cell_block = aligned_alloc(4096, (n * 4 + 4096 + 4095) & ~(size_t)4095);
    uint32_t *c = (uint32_t *)(cell_block + cell_off);
    dst = aligned_alloc(4096, (n * 2 + 4095) & ~(size_t)4095);
    uint8_t *src_block = malloc(n * 2 + 4096); /* half a page off dst, as bench.c */
    uint16_t *ref = malloc(n * 2);
    if (!cell_block || !dst || !src_block || !ref)
        return 1;
    copy_src = (const uint16_t *)(src_block + ((uintptr_t)dst + 2048 - (uintptr_t)src_block) % 4096);
    for (size_t i = 0; i < n; i++) { /* a gradient, as bench.c's rgb page */
        unsigned x = (unsigned)(i % W), y = (unsigned)(i / W);
        c[i] = BAREBGI_RGB_FLAG | (x * 255 / 639) << 16 | (y * 8 & 255) << 8 | ((x + y) & 255);
    }
    cells = c;
    memset(src_block, 2, n * 2 + 4096);
    static const struct {
        const char *name;
        void (*fn)(void);
        int exact; /* writes the right pixels */
    } v[] = {
        { "memcpy", v_memcpy, 0 },
        { "library (cells masked as loaded)", v_library, 1 },
        { "mask after the load (before)", v_mask_after_load, 1 },
        { "lane fix by vpermd", v_permd, 1 },
        { "pmulhrsw for half the shifts", v_mulhrs_half, 1 },
        { "value at bits 8-23, pshufb + or", v_shuf_or, 1 },
        { "one test for two groups", v_test_two_groups, 1 },
        { "row buffer + memcpy", v_row_buffer, 1 },
        { "group test on the integer side", v_scalar_test, 1 },
        { "no group test (wrong on mixed pages)", v_no_test, 1 },
        { "loads and stores only (no pack)", v_load_store_only, 0 },
    };
    enum { NV = sizeof v / sizeof v[0] };
    v_library();
    memcpy(ref, dst, n * 2);
    for (int k = 1; k < NV; k++) {
        memset(dst, 0, n * 2);
        v[k].fn();
        if (v[k].exact && memcmp(dst, ref, n * 2) != 0) {
            printf("bench-pack565: %s writes other pixels than the library's loop\n", v[k].name);
            return 1;
        }
    }
    /* short rounds in turn, the best of each (as bench.c) */
    long reps = 64000 / rows;
    double best[NV] = { 0 };
    for (int round = 0; round < rounds; round++)
        for (int k = 0; k < NV; k++) {
            double t = now();
            for (long i = 0; i < reps; i++)
                v[k].fn();
            double r = (double)reps / (now() - t);
            best[k] = r > best[k] ? r : best[k];
        }
    printf("%d rows of %d true colours to RGB565 (%zu KB of cells, %zu KB of pixels), best of %d rounds\n",
           rows, W, n * 4 / 1024, n * 2 / 1024, rounds);
    for (int k = 0; k < NV; k++)
        printf("%-40s %9.0f/s %8.2f ns per 32 cells %6.1f%% of memcpy\n", v[k].name, best[k],
               1e9 / best[k] / ((double)n / 32), 100 * best[k] / best[0]);
    free(cell_block);
    free(dst);
    free(src_block);
    free(ref);
    return 0;
}
