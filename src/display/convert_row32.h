/*
 * convert_row32.h - rows of 32-bit cells into 32- and 16-bit device pixels,
 * written straight into the destination (each of the scale rows), for
 * convert.c only: a template it includes once per instruction set, with
 * R32_ISA (the suffix of every name here) and R32_VB (the bytes of the
 * target's own vectors: 16 for SSE and NEON, 32 for AVX2) defined.
 *
 * Vectors are exactly the target's width because a wider GNU C vector has
 * no machine mode there: GCC keeps it in memory, and the baseline (which
 * aarch64 builds) loaded and stored every accumulator on each step.
 *
 * A row goes group by group (32 cells on AVX2, 16 with 16-byte vectors),
 * each group loaded once into registers: the AND of its vectors tells all
 * true colours (a WinBGIm picture), then the OR all indices below 16 (the
 * rest of a 16-colour page that holds one COLOR()), so that a row of one
 * kind takes the same, predicted, branch every group. True colours are
 * packed in vectors; small indices are looked up in registers (byte
 * shuffles in the planes of the first 16 device colours); a group of both
 * is converted both ways and chosen by the flag; a group holding an index
 * of 16 or above goes cell by cell. Every vector of device
 * pixels is then repeated across by constant shuffles (scales 2, 3) and
 * stored once in each of the scale rows: no row buffer, no second pass.
 * Before, the row was AND-ed and OR-ed whole first, a pass over the cells
 * that cost as much as converting them at scale 1.
 */

#define R32_CAT2(a, b) a##b
#define R32_CAT(a, b) R32_CAT2(a, b)
#define R32(name) R32_CAT(name, R32_ISA)

typedef uint32_t R32(vu) __attribute__((vector_size(R32_VB)));
typedef uint16_t R32(vh) __attribute__((vector_size(R32_VB)));
typedef uint32_t R32(q4u) __attribute__((vector_size(16)));
typedef uint16_t R32(q8h) __attribute__((vector_size(16)));
#define VU R32(vu)
#define VH R32(vh)
#define NV (R32_VB / 4) /* cells in a vector */

/* Constant shuffles by the lane count L of a vector of device pixels:
 * R32_EVEN_L picks the low halves of 2L/2 32-bit lanes (narrowing),
 * R32_REP_L_S_P is part P of each lane repeated S times. */
#define R32_EVEN_8 0, 2, 4, 6, 8, 10, 12, 14
#define R32_EVEN_16 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30
#define R32_REP_4_2_0 0, 0, 1, 1
#define R32_REP_4_2_1 2, 2, 3, 3
#define R32_REP_4_3_0 0, 0, 0, 1
#define R32_REP_4_3_1 1, 1, 2, 2
#define R32_REP_4_3_2 2, 3, 3, 3
#define R32_REP_8_2_0 0, 0, 1, 1, 2, 2, 3, 3
#define R32_REP_8_2_1 4, 4, 5, 5, 6, 6, 7, 7
#define R32_REP_8_3_0 0, 0, 0, 1, 1, 1, 2, 2
#define R32_REP_8_3_1 2, 3, 3, 3, 4, 4, 4, 5
#define R32_REP_8_3_2 5, 5, 6, 6, 6, 7, 7, 7
#define R32_REP_16_2_0 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7
#define R32_REP_16_2_1 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13, 14, 14, 15, 15
#define R32_REP_16_3_0 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4, 5
#define R32_REP_16_3_1 5, 5, 6, 6, 6, 7, 7, 7, 8, 8, 8, 9, 9, 9, 10, 10
#define R32_REP_16_3_2 10, 11, 11, 11, 12, 12, 12, 13, 13, 13, 14, 14, 14, 15, 15, 15
#define R32_IDX(name) name
#define R32_EVEN(L) R32_IDX(R32_CAT(R32_EVEN_, L))
#define R32_REP(L, S, P) R32_IDX(R32_CAT(R32_CAT(R32_CAT(R32_REP_, L), R32_CAT(_, S)), R32_CAT(_, P)))

/* Lanes of 4- and 2-byte pixels in a vector, and the vector type whose
 * lanes they are. */
#if R32_VB == 32
#define R32_LANES4 8
#define R32_LANES2 16
#else
#define R32_LANES4 4
#define R32_LANES2 8
#endif

/* A vector of cells from anywhere (cells are only 4-byte aligned). */
typedef uint32_t R32(vu_any) __attribute__((vector_size(R32_VB), aligned(4), may_alias));
static inline __attribute__((always_inline)) VU R32(load)(const uint32_t *p)
{
    return *(const R32(vu_any) *)(const void *)p;
}

/* Cells per group: four vectors on AVX2, as many 16-byte ones (SSE,
 * NEON) as make one byte vector of indices. */
#define GN (R32_VB == 32 ? 32 : 16)

/* The group tests: whether every lane of v has all bits of m (true
 * colours), whether none has any (indices below 16). vptest on AVX2, one
 * instruction each; elsewhere the 64-bit halves OR-ed. */
#if R32_VB == 32
#define R32_ALL(v, m) _mm256_testc_si256((__m256i)(v), _mm256_set1_epi32((int)(m)))
#define R32_NONE(v, m) _mm256_testz_si256((__m256i)(v), _mm256_set1_epi32((int)(m)))
#else
static inline __attribute__((always_inline)) bool R32(none)(VU v)
{
    typedef uint64_t R32(q2d) __attribute__((vector_size(16)));
    R32(q2d) w = (R32(q2d))v;
    return !(w[0] | w[1]);
}
#define R32_ALL(v, m) R32(none)(~(v) & (m))
#define R32_NONE(v, m) R32(none)((v) & (m))
#endif

/* Stores vector d of device pixels at out and at each of the s - 1 rows
 * below, its pixels repeated s times across (PV: the vector type whose
 * lanes are pixels, L of them). Scales above 3 go pixel by pixel. */
#define R32_DEFINE_EMIT(NAME, T, DV, PV, L)                                                  \
    static inline __attribute__((always_inline)) void R32(NAME)(                           \
        uint8_t *restrict out, size_t pitch, DV d, const int s)                              \
    {                                                                                        \
        PV p = (PV)d;                                                                        \
        if (s == 1) {                                                                        \
            memcpy(out, &d, sizeof d);                                                       \
        } else if (s == 2) {                                                                 \
            PV q[2] = { __builtin_shufflevector(p, p, R32_REP(L, 2, 0)),                     \
                        __builtin_shufflevector(p, p, R32_REP(L, 2, 1)) };                   \
            for (int r = 0; r < 2; r++)                                                      \
                for (int k = 0; k < 2; k++) /* one store each: as one, via the stack */      \
                    memcpy(out + (size_t)r * pitch + k * sizeof q[0], &q[k], sizeof q[0]);   \
        } else if (s == 3) {                                                                 \
            PV q[3] = { __builtin_shufflevector(p, p, R32_REP(L, 3, 0)),                     \
                        __builtin_shufflevector(p, p, R32_REP(L, 3, 1)),                     \
                        __builtin_shufflevector(p, p, R32_REP(L, 3, 2)) };                   \
            for (int r = 0; r < 3; r++)                                                      \
                for (int k = 0; k < 3; k++)                                                  \
                    memcpy(out + (size_t)r * pitch + k * sizeof q[0], &q[k], sizeof q[0]);   \
        } else {                                                                             \
            for (int r = 0; r < s; r++)                                                      \
                for (int k = 0; k < (L); k++) {                                              \
                    T v = p[k];                                                              \
                    for (int j = 0; j < s; j++)                                              \
                        memcpy(out + (size_t)r * pitch + ((size_t)k * s + j) * sizeof v, &v, \
                               sizeof v);                                                    \
                }                                                                            \
        }                                                                                    \
    }
R32_DEFINE_EMIT(emit4, uint32_t, VU, VU, R32_LANES4)
R32_DEFINE_EMIT(emit2, uint16_t, VU, VH, R32_LANES2)
/* The same for 16 bytes of pixels (groups made in memory: loading them in
 * pieces of the size they were stored in lets the loads take the stores'
 * data; a 32-byte load of two 16-byte stores waits for both to retire). */
R32_DEFINE_EMIT(emit4q, uint32_t, R32(q4u), R32(q4u), 4)
R32_DEFINE_EMIT(emit2q, uint16_t, R32(q4u), R32(q8h), 8)

/* One vector of device pixels from the true colours at c: NV cells for
 * 32-bit pixels, 2 NV (packed in 32-bit lanes, then narrowed once) for
 * 16-bit ones. */
#define R32_DEFINE_CHUNK4(PACK)                                                              \
    static inline __attribute__((always_inline)) VU R32(chunk4_##PACK)(const VU *x)          \
    {                                                                                        \
        return v##PACK(x[0]);                                                                \
    }
#define R32_DEFINE_CHUNK2(PACK)                                                              \
    static inline __attribute__((always_inline)) VU R32(chunk2_##PACK)(const VU *x)          \
    {                                                                                        \
        VU a = v##PACK(x[0]), b = v##PACK(x[1]);                                             \
        return (VU)__builtin_shufflevector((VH)a, (VH)b, R32_EVEN(R32_LANES2));              \
    }
R32_DEFINE_CHUNK4(pack_id)
R32_DEFINE_CHUNK4(swap_rb)
#ifdef R32_MADD565
/*
 * AVX2: the three fields of 16 cells in 10 instructions instead of 22. The
 * kept bits (B & f8, G & fc, R & f8) are multiplied into place and summed
 * pairwise, byte pairs (pmaddubsw) and then 16-bit pairs (pmaddwd), as the
 * 565 value times 8: (R << 11) + (G << 6) + B for RGB565, (B << 11) +
 * (G << 6) + R for BGR565 (at most 524280, no lane overflows); >> 3 and
 * one pack. bw are the byte weights (B, G, R, X), ww the 16-bit ones.
 */
static inline __attribute__((always_inline)) VU R32(madd565)(const VU *c, int32_t bw,
                                                            int32_t ww)
{
    const __m256i b8 = _mm256_set1_epi32(bw), w16 = _mm256_set1_epi32(ww);
    __m256i x[2];
    for (int h = 0; h < 2; h++) {
        __m256i v = _mm256_maddubs_epi16((__m256i)c[h], b8); /* c masked by R32(keep_565) */
        x[h] = _mm256_srli_epi32(_mm256_madd_epi16(v, w16), 3);
    }
    return (VU)_mm256_permute4x64_epi64(_mm256_packus_epi32(x[0], x[1]), 0xd8);
}
/*
 * The kept bits and the flag, masked as the true-colour loop loads the
 * cells: the mask is then the only use of each loaded vector, so the load
 * is folded into it (one instruction instead of two), and the group's test
 * reads the flag from the masked vectors; the byte weights of the flag's
 * byte are 0. 10-15% of the band's time to RGB565 at scale 1, where the
 * loop is bound by the instructions it issues.
 */
static inline __attribute__((always_inline)) VU R32(keep_565)(VU x)
{
    return x & (0x00f8fcf8u | BAREBGI_RGB_FLAG);
}
#define R32_KEEP_pack_565 R32(keep_565)
#define R32_KEEP_pack_bgr565 R32(keep_565)
static inline __attribute__((always_inline)) VU R32(chunk2_pack_565)(const VU *c)
{
    return R32(madd565)(c, 0x00014001, 0x08000001); /* B*1 + G*64, R*1; then *1, *2048 */
}
static inline __attribute__((always_inline)) VU R32(chunk2_pack_bgr565)(const VU *c)
{
    return R32(madd565)(c, 0x00010120, 0x00010040); /* B*32 + G*1, R*1; then *64, *1 */
}
#else
R32_DEFINE_CHUNK2(pack_565)
R32_DEFINE_CHUNK2(pack_bgr565)
#define R32_KEEP_pack_565 R32(keep_all)
#define R32_KEEP_pack_bgr565 R32(keep_all)
#endif
/* What the true-colour loop keeps of the cells it loads: all of them but
 * where a pack says otherwise (R32_KEEP_<pack>). */
static inline __attribute__((always_inline)) VU R32(keep_all)(VU x) { return x; }
#define R32_KEEP_pack_id R32(keep_all)
#define R32_KEEP_swap_rb R32(keep_all)

/*
 * Indices below 16, a group of GN cells x (in registers) looked up and
 * emitted: the indices narrowed to bytes, one byte shuffle per plane of
 * the 16 device colours (pshufb, tbl: a 16-entry table lookup for 16 or 32
 * cells at once), the planes interleaved into pixels. tab holds the planes
 * (in both 16-byte halves for AVX2, whose pshufb looks up within each).
 * On AVX2 this is three times the speed of vpermd from two vectors of
 * dlut[0..15] and a blend: vpermd goes one at a time, eight cells each.
 */
#if R32_VB == 32
typedef struct {
    __m256i p[3];
} R32(ptab);
#define R32_SMALL_SETUP                                                                      \
    R32(ptab) tab;                                                                           \
    for (int j = 0; j < 3; j++)                                                              \
        tab.p[j] = _mm256_broadcastsi128_si256((__m128i)planes[j]);
/* The 32 cells as bytes, in the packs' lane order: bytes 0-15 hold cells
 * 0-3, 8-11, 16-19, 24-27, bytes 16-31 cells 4-7, 12-15, 20-23, 28-31.
 * Signed saturation keeps 0..15 and makes every other value, negative ones
 * too, a byte with a bit above the low nibble: the group test, for free. */
static inline __attribute__((always_inline)) __m256i R32(narrow)(const VU *x)
{
    __m256i a = _mm256_packs_epi32((__m256i)x[0], (__m256i)x[1]);
    __m256i b = _mm256_packs_epi32((__m256i)x[2], (__m256i)x[3]);
    return _mm256_packs_epi16(a, b);
}
/* Emits the group and returns true when all its cells are below 16. */
static inline __attribute__((always_inline)) bool
R32(small_emit4)(uint8_t *restrict out, size_t pitch, const VU *x, const int s,
                 const R32(ptab) *tab)
{
    __m256i ix = R32(narrow)(x), z = _mm256_setzero_si256();
    if (!_mm256_testz_si256(ix, _mm256_set1_epi8((char)0xf0)))
        return false;
    __m256i b = _mm256_shuffle_epi8(tab->p[0], ix), g = _mm256_shuffle_epi8(tab->p[1], ix);
    __m256i r = _mm256_shuffle_epi8(tab->p[2], ix);
    __m256i bg[2] = { _mm256_unpacklo_epi8(b, g), _mm256_unpackhi_epi8(b, g) };
    __m256i r0[2] = { _mm256_unpacklo_epi8(r, z), _mm256_unpackhi_epi8(r, z) };
    /* the unpacks undo the packs' lane order: cells 0-7, 8-15, ... */
    _Pragma("GCC unroll 2") for (int h = 0; h < 2; h++) {
        R32(emit4)(out + (size_t)(2 * h) * sizeof(VU) * (size_t)s, pitch,
                   (VU)_mm256_unpacklo_epi16(bg[h], r0[h]), s);
        R32(emit4)(out + (size_t)(2 * h + 1) * sizeof(VU) * (size_t)s, pitch,
                   (VU)_mm256_unpackhi_epi16(bg[h], r0[h]), s);
    }
    return true;
}
static inline __attribute__((always_inline)) bool
R32(small_emit2)(uint8_t *restrict out, size_t pitch, const VU *x, const int s,
                 const R32(ptab) *tab)
{
    __m256i ix = R32(narrow)(x);
    if (!_mm256_testz_si256(ix, _mm256_set1_epi8((char)0xf0)))
        return false;
    /* The indices' 4-cell pieces put in the order the unpacks want (cells
     * 0-7 and 16-23 in the low half, 8-15 and 24-31 in the high one), so
     * that both unpacks give pixels in order: one lane-crossing permute
     * for the group instead of one after each unpack. */
    ix = _mm256_permutevar8x32_epi32(ix, _mm256_setr_epi32(0, 4, 2, 6, 1, 5, 3, 7));
    __m256i lo = _mm256_shuffle_epi8(tab->p[0], ix), hi = _mm256_shuffle_epi8(tab->p[1], ix);
    R32(emit2)(out, pitch, (VU)_mm256_unpacklo_epi8(lo, hi), s);
    R32(emit2)(out + sizeof(VU) * (size_t)s, pitch, (VU)_mm256_unpackhi_epi8(lo, hi), s);
    return true;
}
#else
typedef struct {
    bgi_v16 p[3];
} R32(ptab);
#define R32_SMALL_SETUP                                                                      \
    R32(ptab) tab;                                                                           \
    for (int j = 0; j < 3; j++)                                                              \
        tab.p[j] = planes[j];
static inline __attribute__((always_inline)) void
R32(small_planes)(uint8_t *restrict out, size_t pitch, const VU *x, const int s, size_t bpp,
                  const R32(ptab) *tab)
{
    typedef uint16_t q8h __attribute__((vector_size(16)));
    q8h h0 = __builtin_shufflevector((q8h)x[0], (q8h)x[1], 0, 2, 4, 6, 8, 10, 12, 14);
    q8h h1 = __builtin_shufflevector((q8h)x[2], (q8h)x[3], 0, 2, 4, 6, 8, 10, 12, 14);
    bgi_v16 ix = __builtin_shufflevector((bgi_v16)h0, (bgi_v16)h1, 0, 2, 4, 6, 8, 10, 12, 14,
                                         16, 18, 20, 22, 24, 26, 28, 30);
    bgi_v16 b0 = plane_lookup(tab->p[0], ix), b1 = plane_lookup(tab->p[1], ix);
#define R32_ZIPLO 0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23
#define R32_ZIPHI 8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31
    bgi_v16 p[2] = { __builtin_shufflevector(b0, b1, R32_ZIPLO),
                     __builtin_shufflevector(b0, b1, R32_ZIPHI) };
    const size_t at = 16 * (size_t)s; /* bytes of 16 bytes of pixels, scaled */
    if (bpp == 2) {
        for (int k = 0; k < 2; k++)
            R32(emit2q)(out + (size_t)k * at, pitch, (R32(q4u))p[k], s);
        return;
    }
    bgi_v16 b2 = plane_lookup(tab->p[2], ix), z = { 0 };
    bgi_v16 q[2] = { __builtin_shufflevector(b2, z, R32_ZIPLO),
                     __builtin_shufflevector(b2, z, R32_ZIPHI) };
#undef R32_ZIPLO
#undef R32_ZIPHI
    for (int h = 0; h < 2; h++) {
        q8h a = (q8h)p[h], b = (q8h)q[h];
        R32(emit4q)(out + (size_t)(2 * h) * at, pitch,
                    (R32(q4u))__builtin_shufflevector(a, b, 0, 8, 1, 9, 2, 10, 3, 11), s);
        R32(emit4q)(out + (size_t)(2 * h + 1) * at, pitch,
                    (R32(q4u))__builtin_shufflevector(a, b, 4, 12, 5, 13, 6, 14, 7, 15), s);
    }
}
/* Emits the group and returns true when all its cells are below 16 (their
 * OR has no other bit). */
#define R32_SMALL_EMIT(NAME, BPP)                                                            \
    static inline __attribute__((always_inline)) bool R32(NAME)(                            \
        uint8_t *restrict out, size_t pitch, const VU *x, const int s, const R32(ptab) *tab) \
    {                                                                                        \
        VU any = x[0];                                                                       \
        _Pragma("GCC unroll 8") for (int k = 1; k < GN / NV; k++) any |= x[k];                \
        if (!R32_NONE(any, ~15u))                                                            \
            return false;                                                                    \
        _Pragma("GCC unroll 4") for (int q = 0; q < GN / 16; q++) /* 16 a byte vector */     \
            R32(small_planes)(out + (size_t)q * 16 * BPP * (size_t)s, pitch, x + 16 / NV * q, \
                              s, BPP, tab);                                                  \
        return true;                                                                         \
    }
R32_SMALL_EMIT(small_emit4, 4)
R32_SMALL_EMIT(small_emit2, 2)
#undef R32_SMALL_EMIT
#endif

/*
 * The row loop. Each group of GN cells is loaded once into registers and
 * told by kind: all true colours (the AND of its vectors has the flag), all
 * indices below 16, else mixed (R32_DEFINE_MIXED). Each kind has a loop of its
 * own that runs while the groups stay of that kind, so that a row of one
 * kind goes round one tight loop: one predicted branch a group besides the
 * loop's own, and its constants in registers. One loop with all kinds
 * (the last kind tested first) put the true-colour body out of line, with
 * its constants reloaded and two more taken branches every group: about a
 * third of the time of a row to RGB565 at scale 1. Deciding per group, a
 * kind change costs a mispredicted branch only where it happens; the
 * row-wide AND and OR passes of before cost as much as the conversion.
 */
#define R32_LOAD_GROUP(x, c)                                                                 \
    VU x[GN / NV];                                                                           \
    /* one load a vector, unrolled: as a loop, GCC made it a memcpy into the \
     * stack, and the group went by memory */                                \
    _Pragma("GCC unroll 8") for (int k = 0; k < GN / NV; k++) x[k] = R32(load)((c) + k * NV)
/* The same, each vector through KEEP (which keeps the flag). */
#define R32_LOAD_GROUP_KEPT(x, c, KEEP)                                                      \
    VU x[GN / NV];                                                                           \
    _Pragma("GCC unroll 8") for (int k = 0; k < GN / NV; k++) x[k] = KEEP(R32(load)((c) + k * NV))
#define R32_ALL_RGB(x)                                                                       \
    __extension__({                                                                          \
        VU all_ = x[0];                                                                      \
        _Pragma("GCC unroll 8") for (int k = 1; k < GN / NV; k++) all_ &= x[k];              \
        R32_ALL(all_, BAREBGI_RGB_FLAG);                                                     \
    })
/*
 * A mixed group (the edges of a COLOR() bar on a 16-colour page: true
 * colours and indices side by side) in vectors too, when its indices are
 * all below 16: both conversions of the whole group, made at scale 1 into
 * two small buffers by the code of the other two kinds (the true colours'
 * cells zeroed for the lookup), chosen pixel by pixel by the flag and
 * emitted at scale s. Cell by cell, these groups were 15% of the time of
 * such a page at scale 1. False, with nothing written, when an index is 16
 * or above (256-colour modes): the caller goes cell by cell then.
 */
#define R32_DEFINE_MIXED(NAME, T, PACK, CHUNK, EMIT, L)                                      \
    static inline __attribute__((always_inline)) bool R32(NAME##_mixed)(                   \
        uint8_t *restrict out, size_t pitch, const uint32_t *c, const int s,                 \
        const R32(ptab) *tab)                                                                \
    {                                                                                        \
        enum { NK = GN / NV, NP = GN / (L) }; /* vectors of cells, of pixels */              \
        VU x[NK], ix[NK], f[NK];                                                             \
        _Pragma("GCC unroll 8") for (int k = 0; k < NK; k++) {                               \
            x[k] = R32(load)(c + k * NV);                                                    \
            f[k] = (VU)((x[k] & BAREBGI_RGB_FLAG) != 0); /* all ones where true colour */    \
            ix[k] = x[k] & ~f[k];                                                            \
            x[k] = R32_KEEP_##PACK(x[k]);                                                    \
        }                                                                                    \
        VU lut[NP], pk[NP];                                                                  \
        if (!R32(small_##EMIT)((uint8_t *)lut, 0, ix, 1, tab))                               \
            return false;                                                                    \
        _Pragma("GCC unroll 8") for (int j = 0; j < NP; j++) {                               \
            R32(EMIT)((uint8_t *)&pk[j], 0, R32(CHUNK##_##PACK)(x + j * ((L) / NV)), 1);     \
            VU m = R32(pixel_mask_##EMIT)(f + j * ((L) / NV));                               \
            R32(EMIT)(out + (size_t)j * sizeof(VU) * (size_t)s, pitch,                       \
                      (pk[j] & m) | (lut[j] & ~m), s);                                       \
        }                                                                                    \
        return true;                                                                         \
    }
/* The flags of the cells of one vector of pixels, at the pixels' width. */
static inline __attribute__((always_inline)) VU R32(pixel_mask_emit4)(const VU *f)
{
    return f[0];
}
static inline __attribute__((always_inline)) VU R32(pixel_mask_emit2)(const VU *f)
{
    return (VU)__builtin_shufflevector((VH)f[0], (VH)f[1], R32_EVEN(R32_LANES2));
}
/* A group of true colours x, packed and emitted at out. */
#define R32_EMIT_RGB(x, CHUNK, PACK, EMIT, L)                                                \
    _Pragma("GCC unroll 8") for (int j = 0; j < GN / (L); j++)                                \
        R32(EMIT)(out + (size_t)j * sizeof(VU) * (size_t)s, pitch,                           \
                  R32(CHUNK##_##PACK)(x + j * ((L) / NV)), s)
#define R32_DEFINE_ROW(NAME, T, PACK, CHUNK, EMIT, L)                                        \
    R32_DEFINE_MIXED(NAME, T, PACK, CHUNK, EMIT, L)                                          \
    static inline __attribute__((always_inline)) void R32(NAME##_s)(                       \
        uint8_t *restrict row_out, size_t pitch, const uint32_t *restrict row_in,            \
        size_t stride, int n, int rows, const int s, const uint32_t *restrict dlut,          \
        const bgi_v16 *restrict planes, bool all_rgb, uint8_t *restrict learn)               \
    {                                                                                        \
        R32_SMALL_SETUP                                                                      \
        const size_t step = (size_t)GN * (size_t)s * sizeof(T);                              \
        for (int y = 0; y < rows; y++, row_out += (size_t)s * pitch, row_in += stride) {     \
        uint8_t *restrict out = row_out;                                                     \
        const uint32_t *restrict in = row_in;                                                \
        int i = 0;                                                                           \
        bool rgb_only = true; /* no group or cell of another kind met in the row */          \
        if (all_rgb) /* the rows are marked all true colours: no test (canvas.h) */          \
            for (; i + GN <= n; i += GN, out += step) {                                      \
                R32_LOAD_GROUP_KEPT(x, in + i, R32_KEEP_##PACK);                             \
                R32_EMIT_RGB(x, CHUNK, PACK, EMIT, L);                                       \
            }                                                                                \
        while (i + GN <= n) {                                                                \
            for (; i + GN <= n; i += GN, out += step) { /* true colours */                   \
                R32_LOAD_GROUP_KEPT(x, in + i, R32_KEEP_##PACK);                             \
                if (!R32_ALL_RGB(x))                                                         \
                    break;                                                                   \
                R32_EMIT_RGB(x, CHUNK, PACK, EMIT, L);                                       \
            }                                                                                \
            if (i + GN <= n)                                                                 \
                rgb_only = false; /* the loop above stopped at another kind */               \
            for (; i + GN <= n; i += GN, out += step) { /* indices below 16 */               \
                R32_LOAD_GROUP(x, in + i);                                                   \
                if (!R32(small_##EMIT)(out, pitch, x, s, &tab))                              \
                    break;                                                                   \
            }                                                                                \
            if (i + GN > n)                                                                  \
                break;                                                                       \
            const uint32_t *c = in + i;                                                      \
            {                                                                                \
                R32_LOAD_GROUP(x, c);                                                        \
                if (R32_ALL_RGB(x))                                                          \
                    continue; /* small ones, then true colours: round again */               \
            }                                                                                \
            if (R32(NAME##_mixed)(out, pitch, c, s, &tab)) {                                 \
                i += GN;                                                                     \
                out += step;                                                                 \
                continue;                                                                    \
            }                                                                                \
            T v[GN]; /* indices of 16 and above among them: cell by cell */                  \
            for (int k = 0; k < GN; k++)                                                     \
                v[k] = (T)CELL32(c[k], PACK);                                                \
            for (size_t j = 0; j < sizeof v / 16; j++) {                                     \
                R32(q4u) d;                                                                  \
                memcpy(&d, (const uint8_t *)v + 16 * j, sizeof d);                           \
                R32(EMIT##q)(out + j * 16 * (size_t)s, pitch, d, s);                         \
            }                                                                                \
            i += GN;                                                                         \
            out += step;                                                                     \
        }                                                                                    \
        for (; i < n; i++, out += (size_t)s * sizeof(T)) {                                   \
            T v = (T)CELL32(in[i], PACK);                                                    \
            rgb_only &= (in[i] & BAREBGI_RGB_FLAG) != 0;                                     \
            for (int r = 0; r < s; r++)                                                      \
                for (int j = 0; j < s; j++)                                                  \
                    memcpy(out + (size_t)r * pitch + (size_t)j * sizeof v, &v, sizeof v);    \
        }                                                                                    \
        if (learn && rgb_only)                                                               \
            learn[y] = 1; /* a whole row, found all true colours: marked (canvas.h) */       \
        }                                                                                    \
    }                                                                                        \
    static void R32(NAME)(uint8_t *restrict out, size_t pitch, const uint32_t *restrict in,  \
                          size_t stride, int n, int rows, int s,                             \
                          const uint32_t *restrict dlut, const bgi_v16 *restrict planes,     \
                          bool all_rgb, uint8_t *restrict learn)                             \
    {                                                                                        \
        switch (s) {                                                                         \
        case 1: R32(NAME##_s)(out, pitch, in, stride, n, rows, 1, dlut, planes, all_rgb, learn); break; \
        case 2: R32(NAME##_s)(out, pitch, in, stride, n, rows, 2, dlut, planes, all_rgb, learn); break; \
        case 3: R32(NAME##_s)(out, pitch, in, stride, n, rows, 3, dlut, planes, all_rgb, learn); break; \
        default: R32(NAME##_s)(out, pitch, in, stride, n, rows, s, dlut, planes, all_rgb, learn); break; \
        }                                                                                    \
    }

R32_DEFINE_ROW(row_xrgb, uint32_t, pack_id, chunk4, emit4, R32_LANES4)
R32_DEFINE_ROW(row_xbgr, uint32_t, swap_rb, chunk4, emit4, R32_LANES4)
R32_DEFINE_ROW(row_rgb565, uint16_t, pack_565, chunk2, emit2, R32_LANES2)
R32_DEFINE_ROW(row_bgr565, uint16_t, pack_bgr565, chunk2, emit2, R32_LANES2)
static const row32_set R32(row32_set) = {
    R32_NAME, R32(row_xrgb), R32(row_xbgr), R32(row_rgb565), R32(row_bgr565),
};

#undef VU
#undef VH
#undef NV
#undef R32_LANES4
#undef R32_LANES2
#undef R32_SMALL_SETUP
#undef GN
#undef R32_ALL
#undef R32_NONE
#undef R32_LOAD_GROUP
#undef R32_LOAD_GROUP_KEPT
#undef R32_KEEP_pack_565
#undef R32_KEEP_pack_bgr565
#undef R32_KEEP_pack_id
#undef R32_KEEP_swap_rb
#undef R32_ALL_RGB
#undef R32_EMIT_RGB
