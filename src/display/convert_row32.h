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
 * A row is first OR-ed and AND-ed whole to see whether its cells are all
 * true colours (a WinBGIm picture) or all indices below 16 (the rest of a
 * 16-colour page that holds one COLOR()); such a row goes group by group
 * with that kind fixed, so its loop has no branch; a mixed row decides per
 * group of G cells. True colours are packed in vectors; small indices are
 * looked up sixteen at a time in the byte planes of the first 16 device
 * colours (planes_gather); anything else goes cell by cell. Every vector of
 * device pixels is then repeated across by constant shuffles (scales 2, 3)
 * and stored once in each of the scale rows: no row buffer, no second pass.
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

/* The AND (OP &) or OR (OP |) of n cells, in two vector chains so that
 * the loop waits on neither. */
#define R32_DEFINE_FOLD(NAME, OP, INIT)                                                      \
    static inline __attribute__((always_inline)) uint32_t R32(NAME)(                       \
        const uint32_t *restrict in, int n)                                                  \
    {                                                                                        \
        const VU start = (VU){ 0 } + (uint32_t)(INIT);                                       \
        VU acc[2] = { start, start };                                                        \
        int i = 0;                                                                           \
        for (; i + 2 * NV <= n; i += 2 * NV)                                                 \
            for (int h = 0; h < 2; h++) {                                                    \
                VU x;                                                                        \
                memcpy(&x, in + i + h * NV, sizeof x);                                       \
                acc[h] = acc[h] OP x;                                                        \
            }                                                                                \
        acc[0] = acc[0] OP acc[1];                                                           \
        uint32_t r = acc[0][0];                                                              \
        for (int k = 1; k < NV; k++)                                                         \
            r = r OP acc[0][k];                                                              \
        for (; i < n; i++)                                                                   \
            r = r OP in[i];                                                                  \
        return r;                                                                            \
    }
R32_DEFINE_FOLD(fold_and, &, ~0u)
R32_DEFINE_FOLD(fold_or, |, 0)

/* The row's kind: the AND alone tells a true-colour row (a WinBGIm
 * picture's rows, the commonest), the OR only the others. */
static inline __attribute__((always_inline)) int R32(row_kind)(const uint32_t *restrict in, int n)
{
    if (R32(fold_and)(in, n) & BAREBGI_RGB_FLAG)
        return KIND_RGB;
    return R32(fold_or)(in, n) & ~15u ? KIND_MIXED : KIND_SMALL;
}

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
    static inline __attribute__((always_inline)) VU R32(chunk4_##PACK)(const uint32_t *c)   \
    {                                                                                        \
        VU x;                                                                                \
        memcpy(&x, c, sizeof x);                                                             \
        return v##PACK(x);                                                                   \
    }
#define R32_DEFINE_CHUNK2(PACK)                                                              \
    static inline __attribute__((always_inline)) VU R32(chunk2_##PACK)(const uint32_t *c)   \
    {                                                                                        \
        VU a, b;                                                                             \
        memcpy(&a, c, sizeof a);                                                             \
        memcpy(&b, c + NV, sizeof b);                                                        \
        a = v##PACK(a);                                                                      \
        b = v##PACK(b);                                                                      \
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
static inline __attribute__((always_inline)) VU R32(madd565)(const uint32_t *c, int32_t bw,
                                                            int32_t ww)
{
    const __m256i keep = _mm256_set1_epi32(0x00f8fcf8);
    const __m256i b8 = _mm256_set1_epi32(bw), w16 = _mm256_set1_epi32(ww);
    __m256i x[2];
    for (int h = 0; h < 2; h++) {
        __m256i v = _mm256_loadu_si256((const __m256i *)(const void *)(c + 8 * h));
        v = _mm256_maddubs_epi16(_mm256_and_si256(v, keep), b8);
        x[h] = _mm256_srli_epi32(_mm256_madd_epi16(v, w16), 3);
    }
    return (VU)_mm256_permute4x64_epi64(_mm256_packus_epi32(x[0], x[1]), 0xd8);
}
static inline __attribute__((always_inline)) VU R32(chunk2_pack_565)(const uint32_t *c)
{
    return R32(madd565)(c, 0x00014001, 0x08000001); /* B*1 + G*64, R*1; then *1, *2048 */
}
static inline __attribute__((always_inline)) VU R32(chunk2_pack_bgr565)(const uint32_t *c)
{
    return R32(madd565)(c, 0x00010120, 0x00010040); /* B*32 + G*1, R*1; then *64, *1 */
}
#else
R32_DEFINE_CHUNK2(pack_565)
R32_DEFINE_CHUNK2(pack_bgr565)
#endif

#if R32_VB == 32
/* AVX2: indices below 16 looked up in dlut[0..15] itself, held as two
 * vectors (vpermd twice and a blend per 8 cells: __builtin_shuffle's
 * two-vector form); cheaper than the byte planes, which need the indices
 * narrowed to bytes and the result built in memory. */
static inline __attribute__((always_inline)) VU R32(small4)(const uint32_t *c, VU t0, VU t1)
{
    VU x;
    memcpy(&x, c, sizeof x);
    return __builtin_shuffle(t0, t1, x); /* x < 16: the lanes of t0, then t1 */
}
static inline __attribute__((always_inline)) VU R32(small2)(const uint32_t *c, VU t0, VU t1)
{
    VU a = R32(small4)(c, t0, t1), b = R32(small4)(c + NV, t0, t1);
    return (VU)__builtin_shufflevector((VH)a, (VH)b, R32_EVEN(R32_LANES2));
}
#define R32_SMALL_SETUP                                                                      \
    VU t0, t1;                                                                               \
    memcpy(&t0, dlut, sizeof t0);                                                            \
    memcpy(&t1, dlut + NV, sizeof t1);
#define R32_SMALL_GROUP(SMALL, EMIT, L)                                                      \
    if (gk == KIND_SMALL) {                                                                  \
        for (int j = 0; j < G / (L); j++)                                                    \
            R32(EMIT)(out + j * step, pitch, R32(SMALL)(c + j * (L), t0, t1), s);            \
        continue;                                                                            \
    }
#else
#define R32_SMALL_SETUP
#define R32_SMALL_GROUP(SMALL, EMIT, L)
#endif

#define R32_DEFINE_ROW(NAME, T, PACK, CHUNK, SMALL, EMIT, L)                                       \
    static inline __attribute__((always_inline)) void R32(NAME##_run)(                     \
        uint8_t *restrict out, size_t pitch, const uint32_t *restrict in, int n,             \
        const int s, const int kind, const uint32_t *restrict dlut,                          \
        const bgi_v16 *restrict planes)                                                      \
    {                                                                                        \
        const size_t step = (size_t)(L) * (size_t)s * sizeof(T);                             \
        R32_SMALL_SETUP                                                                      \
        int i = 0;                                                                           \
        for (; i + G <= n; i += G, out += (size_t)G * (size_t)s * sizeof(T)) {               \
            const uint32_t *c = in + i;                                                      \
            int gk = kind;                                                                   \
            if (kind == KIND_MIXED) {                                                        \
                uint32_t any = 0, all = ~0u;                                                 \
                for (int k = 0; k < G; k++) {                                                \
                    any |= c[k];                                                             \
                    all &= c[k];                                                             \
                }                                                                            \
                gk = cells_kind(any, all);                                                   \
            }                                                                                \
            if (gk == KIND_RGB) {                                                            \
                for (int j = 0; j < G / (L); j++)                                            \
                    R32(EMIT)(out + j * step, pitch, R32(CHUNK##_##PACK)(c + j * (L)), s);           \
                continue;                                                                    \
            }                                                                                \
            R32_SMALL_GROUP(SMALL, EMIT, L)                                                  \
            T v[G];                                                                          \
            if (gk == KIND_SMALL) {                                                          \
                bgi_v16 ix;                                                                  \
                for (int k = 0; k < G; k++)                                                  \
                    ix[k] = (uint8_t)c[k];                                                   \
                planes_gather(v, sizeof(T), planes, ix);                                     \
            } else {                                                                         \
                for (int k = 0; k < G; k++)                                                  \
                    v[k] = (T)CELL32(c[k], PACK);                                            \
            }                                                                                \
            for (size_t j = 0; j < sizeof v / 16; j++) {                                     \
                R32(q4u) d;                                                                  \
                memcpy(&d, (const uint8_t *)v + 16 * j, sizeof d);                           \
                R32(EMIT##q)(out + j * 16 * (size_t)s, pitch, d, s);                         \
            }                                                                                \
        }                                                                                    \
        for (; i < n; i++, out += (size_t)s * sizeof(T)) {                                   \
            T v = (T)CELL32(in[i], PACK);                                                    \
            for (int r = 0; r < s; r++)                                                      \
                for (int j = 0; j < s; j++)                                                  \
                    memcpy(out + (size_t)r * pitch + (size_t)j * sizeof v, &v, sizeof v);    \
        }                                                                                    \
    }                                                                                        \
    static inline __attribute__((always_inline)) void R32(NAME##_s)(                       \
        uint8_t *restrict out, size_t pitch, const uint32_t *restrict in, int n,             \
        const int s, const uint32_t *restrict dlut, const bgi_v16 *restrict planes)          \
    {                                                                                        \
        switch (R32(row_kind)(in, n)) {                                                      \
        case KIND_RGB: R32(NAME##_run)(out, pitch, in, n, s, KIND_RGB, dlut, planes); break; \
        case KIND_SMALL:                                                                     \
            R32(NAME##_run)(out, pitch, in, n, s, KIND_SMALL, dlut, planes);                 \
            break;                                                                           \
        default: R32(NAME##_run)(out, pitch, in, n, s, KIND_MIXED, dlut, planes); break;     \
        }                                                                                    \
    }                                                                                        \
    static void R32(NAME)(uint8_t *restrict out, size_t pitch, const uint32_t *restrict in,  \
                          int n, int s, const uint32_t *restrict dlut,                       \
                          const bgi_v16 *restrict planes)                                    \
    {                                                                                        \
        switch (s) {                                                                         \
        case 1: R32(NAME##_s)(out, pitch, in, n, 1, dlut, planes); break;                    \
        case 2: R32(NAME##_s)(out, pitch, in, n, 2, dlut, planes); break;                    \
        case 3: R32(NAME##_s)(out, pitch, in, n, 3, dlut, planes); break;                    \
        default: R32(NAME##_s)(out, pitch, in, n, s, dlut, planes); break;                   \
        }                                                                                    \
    }

R32_DEFINE_ROW(row_xrgb, uint32_t, pack_id, chunk4, small4, emit4, R32_LANES4)
R32_DEFINE_ROW(row_xbgr, uint32_t, swap_rb, chunk4, small4, emit4, R32_LANES4)
R32_DEFINE_ROW(row_rgb565, uint16_t, pack_565, chunk2, small2, emit2, R32_LANES2)
R32_DEFINE_ROW(row_bgr565, uint16_t, pack_bgr565, chunk2, small2, emit2, R32_LANES2)

static const row32_set R32(row32_set) = {
    R32_NAME, R32(row_xrgb), R32(row_xbgr), R32(row_rgb565), R32(row_bgr565),
};

#undef VU
#undef VH
#undef NV
#undef R32_LANES4
#undef R32_LANES2
#undef R32_SMALL_SETUP
#undef R32_SMALL_GROUP
