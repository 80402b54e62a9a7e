/*
 * lanes_avx512.h — lane shim for AVX-512 (F, VL, DQ, BW): 16 float
 * lanes, 8 double lanes; masks are k registers. Names and meanings as in
 * lanes_sse2.h. Strided access uses the hardware gather and scatter while
 * the lane offsets fit their 32-bit indices. The packed transposes (ld3
 * st3, and ld4 st4 at stride 4) are two-source permutes (vpermt2ps/pd)
 * over whole registers: record numbers map to lanes by fixed index
 * vectors, a third source merged under a mask. ld4/st4 at other strides
 * move 128-bit records and transpose within lanes.
 */
#ifndef LIBQUAT_LANES_AVX512_H
#define LIBQUAT_LANES_AVX512_H

#include <float.h>
#include <immintrin.h>
#include <limits.h>
#include <stddef.h>

typedef __m512 lqf_v;
typedef __mmask16 lqf_m;
#define LQF_W 16
typedef __m512d lqd_v;
typedef __mmask8 lqd_m;
#define LQD_W 8

static inline __m512i lqf_index_(size_t s)
{
    return _mm512_mullo_epi32(_mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15),
                              _mm512_set1_epi32((int)s));
}
static inline __m256i lqd_index_(size_t s)
{
    return _mm256_mullo_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32((int)s));
}

static inline lqf_v lqf_set1(float x) { return _mm512_set1_ps(x); }
static inline lqf_v lqf_loadu(const float *p) { return _mm512_loadu_ps(p); }
static inline void lqf_storeu(float *p, lqf_v v) { _mm512_storeu_ps(p, v); }
static inline lqf_v lqf_gather(const float *p, size_t s)
{
    if (s == 1)
        return _mm512_loadu_ps(p);
    if (s <= (size_t)(INT_MAX / 16))
        return _mm512_i32gather_ps(lqf_index_(s), p, 4);
    {
        float t[16];
        size_t l;
        for (l = 0; l < 16; ++l)
            t[l] = p[l * s];
        return _mm512_loadu_ps(t);
    }
}
static inline void lqf_scatter(float *p, size_t s, lqf_v v)
{
    if (s == 1) {
        _mm512_storeu_ps(p, v);
    } else if (s <= (size_t)(INT_MAX / 16)) {
        _mm512_i32scatter_ps(p, lqf_index_(s), v, 4);
    } else {
        float t[16];
        size_t l;
        _mm512_storeu_ps(t, v);
        for (l = 0; l < 16; ++l)
            p[l * s] = t[l];
    }
}
static inline lqf_v lqf_add(lqf_v a, lqf_v b) { return _mm512_add_ps(a, b); }
static inline lqf_v lqf_sub(lqf_v a, lqf_v b) { return _mm512_sub_ps(a, b); }
static inline lqf_v lqf_mul(lqf_v a, lqf_v b) { return _mm512_mul_ps(a, b); }
static inline lqf_v lqf_div(lqf_v a, lqf_v b) { return _mm512_div_ps(a, b); }
static inline lqf_v lqf_sqrt(lqf_v a) { return _mm512_sqrt_ps(a); }
static inline lqf_v lqf_neg(lqf_v a) { return _mm512_xor_ps(a, _mm512_set1_ps(-0.0f)); }
static inline lqf_v lqf_abs(lqf_v a) { return _mm512_andnot_ps(_mm512_set1_ps(-0.0f), a); }
static inline lqf_v lqf_xorsign(lqf_v a, lqf_v b) { return _mm512_xor_ps(a, _mm512_and_ps(b, _mm512_set1_ps(-0.0f))); }
static inline lqf_v lqf_min(lqf_v a, lqf_v b) { return _mm512_min_ps(a, b); }
static inline lqf_v lqf_max(lqf_v a, lqf_v b) { return _mm512_max_ps(a, b); }
static inline lqf_v lqf_fma(lqf_v a, lqf_v b, lqf_v c) { return _mm512_fmadd_ps(a, b, c); }
static inline lqf_v lqf_fms(lqf_v a, lqf_v b, lqf_v c) { return _mm512_fmsub_ps(a, b, c); }
static inline lqf_v lqf_fnma(lqf_v a, lqf_v b, lqf_v c) { return _mm512_fnmadd_ps(a, b, c); }
static inline lqf_m lqf_lt(lqf_v a, lqf_v b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
static inline lqf_m lqf_le(lqf_v a, lqf_v b) { return _mm512_cmp_ps_mask(a, b, _CMP_LE_OQ); }
static inline lqf_m lqf_eq(lqf_v a, lqf_v b) { return _mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ); }
static inline lqf_m lqf_mor(lqf_m a, lqf_m b) { return (lqf_m)(a | b); }
static inline lqf_m lqf_mand(lqf_m a, lqf_m b) { return (lqf_m)(a & b); }
static inline lqf_v lqf_sel(lqf_m m, lqf_v a, lqf_v b) { return _mm512_mask_blend_ps(m, b, a); }
static inline unsigned lqf_bits(lqf_m m) { return (unsigned)m; }
static inline lqf_m lqf_bad(lqf_v x)
{
    return _mm512_cmp_ps_mask(_mm512_abs_ps(x), _mm512_set1_ps(FLT_MAX), _CMP_NLE_UQ);
}

static inline lqd_v lqd_set1(double x) { return _mm512_set1_pd(x); }
static inline lqd_v lqd_loadu(const double *p) { return _mm512_loadu_pd(p); }
static inline void lqd_storeu(double *p, lqd_v v) { _mm512_storeu_pd(p, v); }
static inline lqd_v lqd_gather(const double *p, size_t s)
{
    if (s == 1)
        return _mm512_loadu_pd(p);
    if (s <= (size_t)(INT_MAX / 8))
        return _mm512_i32gather_pd(lqd_index_(s), p, 8);
    {
        double t[8];
        size_t l;
        for (l = 0; l < 8; ++l)
            t[l] = p[l * s];
        return _mm512_loadu_pd(t);
    }
}
static inline void lqd_scatter(double *p, size_t s, lqd_v v)
{
    if (s == 1) {
        _mm512_storeu_pd(p, v);
    } else if (s <= (size_t)(INT_MAX / 8)) {
        _mm512_i32scatter_pd(p, lqd_index_(s), v, 8);
    } else {
        double t[8];
        size_t l;
        _mm512_storeu_pd(t, v);
        for (l = 0; l < 8; ++l)
            p[l * s] = t[l];
    }
}
static inline lqd_v lqd_add(lqd_v a, lqd_v b) { return _mm512_add_pd(a, b); }
static inline lqd_v lqd_sub(lqd_v a, lqd_v b) { return _mm512_sub_pd(a, b); }
static inline lqd_v lqd_mul(lqd_v a, lqd_v b) { return _mm512_mul_pd(a, b); }
static inline lqd_v lqd_div(lqd_v a, lqd_v b) { return _mm512_div_pd(a, b); }
static inline lqd_v lqd_sqrt(lqd_v a) { return _mm512_sqrt_pd(a); }
static inline lqd_v lqd_neg(lqd_v a) { return _mm512_xor_pd(a, _mm512_set1_pd(-0.0)); }
static inline lqd_v lqd_abs(lqd_v a) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), a); }
static inline lqd_v lqd_xorsign(lqd_v a, lqd_v b) { return _mm512_xor_pd(a, _mm512_and_pd(b, _mm512_set1_pd(-0.0))); }
static inline lqd_v lqd_min(lqd_v a, lqd_v b) { return _mm512_min_pd(a, b); }
static inline lqd_v lqd_max(lqd_v a, lqd_v b) { return _mm512_max_pd(a, b); }
static inline lqd_v lqd_fma(lqd_v a, lqd_v b, lqd_v c) { return _mm512_fmadd_pd(a, b, c); }
static inline lqd_v lqd_fms(lqd_v a, lqd_v b, lqd_v c) { return _mm512_fmsub_pd(a, b, c); }
static inline lqd_v lqd_fnma(lqd_v a, lqd_v b, lqd_v c) { return _mm512_fnmadd_pd(a, b, c); }
static inline lqd_m lqd_lt(lqd_v a, lqd_v b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
static inline lqd_m lqd_le(lqd_v a, lqd_v b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
static inline lqd_m lqd_eq(lqd_v a, lqd_v b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
static inline lqd_m lqd_mor(lqd_m a, lqd_m b) { return (lqd_m)(a | b); }
static inline lqd_m lqd_mand(lqd_m a, lqd_m b) { return (lqd_m)(a & b); }
static inline lqd_v lqd_sel(lqd_m m, lqd_v a, lqd_v b) { return _mm512_mask_blend_pd(m, b, a); }
static inline unsigned lqd_bits(lqd_m m) { return (unsigned)m; }
static inline lqd_m lqd_bad(lqd_v x)
{
    return _mm512_cmp_pd_mask(_mm512_abs_pd(x), _mm512_set1_pd(DBL_MAX), _CMP_NLE_UQ);
}

/* ---- AoS <-> SoA transposes ---------------------------------------------- */
/* 128-bit chunks at p, p + s, p + 2s, p + 3s as lanes 0..3, and back. */
static inline lqf_v lqf_ld4x_(const float *p, size_t s)
{
    lqf_v v = _mm512_castps128_ps512(_mm_loadu_ps(p));
    v = _mm512_insertf32x4(v, _mm_loadu_ps(p + s), 1);
    v = _mm512_insertf32x4(v, _mm_loadu_ps(p + 2 * s), 2);
    return _mm512_insertf32x4(v, _mm_loadu_ps(p + 3 * s), 3);
}
static inline void lqf_st4x_(float *p, size_t s, lqf_v v)
{
    _mm_storeu_ps(p, _mm512_castps512_ps128(v));
    _mm_storeu_ps(p + s, _mm512_extractf32x4_ps(v, 1));
    _mm_storeu_ps(p + 2 * s, _mm512_extractf32x4_ps(v, 2));
    _mm_storeu_ps(p + 3 * s, _mm512_extractf32x4_ps(v, 3));
}
static inline lqd_v lqd_ld4x_(const double *p, size_t s)
{
    lqd_v v = _mm512_castpd128_pd512(_mm_loadu_pd(p));
    v = _mm512_insertf64x2(v, _mm_loadu_pd(p + s), 1);
    v = _mm512_insertf64x2(v, _mm_loadu_pd(p + 2 * s), 2);
    return _mm512_insertf64x2(v, _mm_loadu_pd(p + 3 * s), 3);
}
static inline void lqd_st4x_(double *p, size_t s, lqd_v v)
{
    _mm_storeu_pd(p, _mm512_castpd512_pd128(v));
    _mm_storeu_pd(p + s, _mm512_extractf64x2_pd(v, 1));
    _mm_storeu_pd(p + 2 * s, _mm512_extractf64x2_pd(v, 2));
    _mm_storeu_pd(p + 3 * s, _mm512_extractf64x2_pd(v, 3));
}
/* In-lane 4×4 transpose (each 128-bit lane on its own; its own inverse):
 * with lane k of r_j = record 4k + j, lane k of the results holds records
 * 4k..4k+3 of one component. */
static inline void lqf_tr4_(lqf_v r0, lqf_v r1, lqf_v r2, lqf_v r3, lqf_v *a, lqf_v *b, lqf_v *c, lqf_v *d)
{
    lqf_v t0 = _mm512_unpacklo_ps(r0, r1), t1 = _mm512_unpacklo_ps(r2, r3);
    lqf_v t2 = _mm512_unpackhi_ps(r0, r1), t3 = _mm512_unpackhi_ps(r2, r3);
    *a = _mm512_shuffle_ps(t0, t1, _MM_SHUFFLE(1, 0, 1, 0));
    *b = _mm512_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 2, 3, 2));
    *c = _mm512_shuffle_ps(t2, t3, _MM_SHUFFLE(1, 0, 1, 0));
    *d = _mm512_shuffle_ps(t2, t3, _MM_SHUFFLE(3, 2, 3, 2));
}
/* Component c of 16 packed 3-number records (48 numbers in a, b, c):
 * lane e is number 3e + c, from a|b while it is below 32, else from c (the
 * index taken mod 32 by the two-source permute and mod 16 by the other). */
static inline void lqf_ld3(const float *p, lqf_v *x, lqf_v *y, lqf_v *z)
{
    const lqf_v a = _mm512_loadu_ps(p), b = _mm512_loadu_ps(p + 16), c = _mm512_loadu_ps(p + 32);
    const __m512i ix = _mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36, 39, 42, 45);
    const __m512i iy = _mm512_setr_epi32(1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 34, 37, 40, 43, 46);
    const __m512i iz = _mm512_setr_epi32(2, 5, 8, 11, 14, 17, 20, 23, 26, 29, 32, 35, 38, 41, 44, 47);
    *x = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(a, ix, b), 0xF800, ix, c);
    *y = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(a, iy, b), 0xF800, iy, c);
    *z = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(a, iz, b), 0xFC00, iz, c);
}
/* Output register j lane i is number 16j + i: record (16j+i)/3, component
 * (16j+i)%3; x and y by a two-source permute, z merged under a mask. */
static inline void lqf_int3_(lqf_v x, lqf_v y, lqf_v z, lqf_v *a, lqf_v *b, lqf_v *c)
{
    const __m512i i0 = _mm512_setr_epi32(0, 16, 0, 1, 17, 1, 2, 18, 2, 3, 19, 3, 4, 20, 4, 5);
    const __m512i i1 = _mm512_setr_epi32(21, 5, 6, 22, 6, 7, 23, 7, 8, 24, 8, 9, 25, 9, 10, 26);
    const __m512i i2 = _mm512_setr_epi32(10, 11, 27, 11, 12, 28, 12, 13, 29, 13, 14, 30, 14, 15, 31, 15);
    *a = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(x, i0, y), 0x4924, i0, z);
    *b = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(x, i1, y), 0x2492, i1, z);
    *c = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(x, i2, y), 0x9249, i2, z);
}
static inline void lqf_st3(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v a, b, c;
    lqf_int3_(x, y, z, &a, &b, &c);
    _mm512_storeu_ps(p, a);
    _mm512_storeu_ps(p + 16, b);
    _mm512_storeu_ps(p + 32, c);
}
/* p 64-byte aligned. */
static inline void lqf_st3_nt(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v a, b, c;
    lqf_int3_(x, y, z, &a, &b, &c);
    _mm512_stream_ps(p, a);
    _mm512_stream_ps(p + 16, b);
    _mm512_stream_ps(p + 32, c);
}
/* Stride 4: lane e of component c is number 4e + c, from a|b for e < 8
 * and from c|d (the index mod 32) above. */
static inline void lqf_ld4(const float *p, size_t s, lqf_v *w, lqf_v *x, lqf_v *y, lqf_v *z)
{
    if (s != 4) {
        lqf_v r[4];
        int j;
        for (j = 0; j < 4; ++j)
            r[j] = lqf_ld4x_(p + j * s, 4 * s);
        lqf_tr4_(r[0], r[1], r[2], r[3], w, x, y, z);
        return;
    }
    {
        const lqf_v a = _mm512_loadu_ps(p), b = _mm512_loadu_ps(p + 16);
        const lqf_v c = _mm512_loadu_ps(p + 32), d = _mm512_loadu_ps(p + 48);
        const __m512i i0 = _mm512_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28, 32, 36, 40, 44, 48, 52, 56, 60);
        const __m512i i1 = _mm512_setr_epi32(1, 5, 9, 13, 17, 21, 25, 29, 33, 37, 41, 45, 49, 53, 57, 61);
        const __m512i i2 = _mm512_setr_epi32(2, 6, 10, 14, 18, 22, 26, 30, 34, 38, 42, 46, 50, 54, 58, 62);
        const __m512i i3 = _mm512_setr_epi32(3, 7, 11, 15, 19, 23, 27, 31, 35, 39, 43, 47, 51, 55, 59, 63);
        *w = _mm512_mask_blend_ps(0xFF00, _mm512_permutex2var_ps(a, i0, b), _mm512_permutex2var_ps(c, i0, d));
        *x = _mm512_mask_blend_ps(0xFF00, _mm512_permutex2var_ps(a, i1, b), _mm512_permutex2var_ps(c, i1, d));
        *y = _mm512_mask_blend_ps(0xFF00, _mm512_permutex2var_ps(a, i2, b), _mm512_permutex2var_ps(c, i2, d));
        *z = _mm512_mask_blend_ps(0xFF00, _mm512_permutex2var_ps(a, i3, b), _mm512_permutex2var_ps(c, i3, d));
    }
}
/* Output register j lane i is number 16j + i: w|x and y|z by two-source
 * permutes, blended on the component. */
static inline void lqf_st4(float *p, size_t s, lqf_v w, lqf_v x, lqf_v y, lqf_v z)
{
    if (s != 4) {
        lqf_v r[4];
        int j;
        lqf_tr4_(w, x, y, z, &r[0], &r[1], &r[2], &r[3]);
        for (j = 0; j < 4; ++j)
            lqf_st4x_(p + j * s, 4 * s, r[j]);
        return;
    }
    {
        const __m512i i0 = _mm512_setr_epi32(0, 16, 0, 16, 1, 17, 1, 17, 2, 18, 2, 18, 3, 19, 3, 19);
        const __m512i i1 = _mm512_setr_epi32(4, 20, 4, 20, 5, 21, 5, 21, 6, 22, 6, 22, 7, 23, 7, 23);
        const __m512i i2 = _mm512_setr_epi32(8, 24, 8, 24, 9, 25, 9, 25, 10, 26, 10, 26, 11, 27, 11, 27);
        const __m512i i3 = _mm512_setr_epi32(12, 28, 12, 28, 13, 29, 13, 29, 14, 30, 14, 30, 15, 31, 15, 31);
        _mm512_storeu_ps(p + 0, _mm512_mask_blend_ps(0xCCCC, _mm512_permutex2var_ps(w, i0, x), _mm512_permutex2var_ps(y, i0, z)));
        _mm512_storeu_ps(p + 16, _mm512_mask_blend_ps(0xCCCC, _mm512_permutex2var_ps(w, i1, x), _mm512_permutex2var_ps(y, i1, z)));
        _mm512_storeu_ps(p + 32, _mm512_mask_blend_ps(0xCCCC, _mm512_permutex2var_ps(w, i2, x), _mm512_permutex2var_ps(y, i2, z)));
        _mm512_storeu_ps(p + 48, _mm512_mask_blend_ps(0xCCCC, _mm512_permutex2var_ps(w, i3, x), _mm512_permutex2var_ps(y, i3, z)));
    }
}
/* Double: the same maps over 8 lanes (indices mod 16 and mod 8). */
static inline void lqd_ld3(const double *p, lqd_v *x, lqd_v *y, lqd_v *z)
{
    const lqd_v a = _mm512_loadu_pd(p), b = _mm512_loadu_pd(p + 8), c = _mm512_loadu_pd(p + 16);
    const __m512i ix = _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 18, 21);
    const __m512i iy = _mm512_setr_epi64(1, 4, 7, 10, 13, 16, 19, 22);
    const __m512i iz = _mm512_setr_epi64(2, 5, 8, 11, 14, 17, 20, 23);
    *x = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(a, ix, b), 0xC0, ix, c);
    *y = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(a, iy, b), 0xE0, iy, c);
    *z = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(a, iz, b), 0xE0, iz, c);
}
static inline void lqd_int3_(lqd_v x, lqd_v y, lqd_v z, lqd_v *a, lqd_v *b, lqd_v *c)
{
    const __m512i i0 = _mm512_setr_epi64(0, 8, 0, 1, 9, 1, 2, 10);
    const __m512i i1 = _mm512_setr_epi64(2, 3, 11, 3, 4, 12, 4, 5);
    const __m512i i2 = _mm512_setr_epi64(13, 5, 6, 14, 6, 7, 15, 7);
    *a = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(x, i0, y), 0x24, i0, z);
    *b = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(x, i1, y), 0x49, i1, z);
    *c = _mm512_mask_permutexvar_pd(_mm512_permutex2var_pd(x, i2, y), 0x92, i2, z);
}
static inline void lqd_st3(double *p, lqd_v x, lqd_v y, lqd_v z)
{
    lqd_v a, b, c;
    lqd_int3_(x, y, z, &a, &b, &c);
    _mm512_storeu_pd(p, a);
    _mm512_storeu_pd(p + 8, b);
    _mm512_storeu_pd(p + 16, c);
}
static inline void lqd_st3_nt(double *p, lqd_v x, lqd_v y, lqd_v z)
{
    lqd_v a, b, c;
    lqd_int3_(x, y, z, &a, &b, &c);
    _mm512_stream_pd(p, a);
    _mm512_stream_pd(p + 8, b);
    _mm512_stream_pd(p + 16, c);
}
static inline void lqd_ld4(const double *p, size_t s, lqd_v *w, lqd_v *x, lqd_v *y, lqd_v *z)
{
    if (s != 4) {
        /* 128-bit lane k: records 2k (a, c) and 2k + 1 (b, d). */
        const lqd_v a = lqd_ld4x_(p, 2 * s), b = lqd_ld4x_(p + s, 2 * s);
        const lqd_v c = lqd_ld4x_(p + 2, 2 * s), d = lqd_ld4x_(p + s + 2, 2 * s);
        *w = _mm512_unpacklo_pd(a, b);
        *x = _mm512_unpackhi_pd(a, b);
        *y = _mm512_unpacklo_pd(c, d);
        *z = _mm512_unpackhi_pd(c, d);
        return;
    }
    {
        const lqd_v a = _mm512_loadu_pd(p), b = _mm512_loadu_pd(p + 8);
        const lqd_v c = _mm512_loadu_pd(p + 16), d = _mm512_loadu_pd(p + 24);
        const __m512i i0 = _mm512_setr_epi64(0, 4, 8, 12, 16, 20, 24, 28);
        const __m512i i1 = _mm512_setr_epi64(1, 5, 9, 13, 17, 21, 25, 29);
        const __m512i i2 = _mm512_setr_epi64(2, 6, 10, 14, 18, 22, 26, 30);
        const __m512i i3 = _mm512_setr_epi64(3, 7, 11, 15, 19, 23, 27, 31);
        *w = _mm512_mask_blend_pd(0xF0, _mm512_permutex2var_pd(a, i0, b), _mm512_permutex2var_pd(c, i0, d));
        *x = _mm512_mask_blend_pd(0xF0, _mm512_permutex2var_pd(a, i1, b), _mm512_permutex2var_pd(c, i1, d));
        *y = _mm512_mask_blend_pd(0xF0, _mm512_permutex2var_pd(a, i2, b), _mm512_permutex2var_pd(c, i2, d));
        *z = _mm512_mask_blend_pd(0xF0, _mm512_permutex2var_pd(a, i3, b), _mm512_permutex2var_pd(c, i3, d));
    }
}
static inline void lqd_st4(double *p, size_t s, lqd_v w, lqd_v x, lqd_v y, lqd_v z)
{
    if (s != 4) {
        lqd_st4x_(p, 2 * s, _mm512_unpacklo_pd(w, x));
        lqd_st4x_(p + s, 2 * s, _mm512_unpackhi_pd(w, x));
        lqd_st4x_(p + 2, 2 * s, _mm512_unpacklo_pd(y, z));
        lqd_st4x_(p + s + 2, 2 * s, _mm512_unpackhi_pd(y, z));
        return;
    }
    {
        const __m512i i0 = _mm512_setr_epi64(0, 8, 0, 8, 1, 9, 1, 9);
        const __m512i i1 = _mm512_setr_epi64(2, 10, 2, 10, 3, 11, 3, 11);
        const __m512i i2 = _mm512_setr_epi64(4, 12, 4, 12, 5, 13, 5, 13);
        const __m512i i3 = _mm512_setr_epi64(6, 14, 6, 14, 7, 15, 7, 15);
        _mm512_storeu_pd(p + 0, _mm512_mask_blend_pd(0xCC, _mm512_permutex2var_pd(w, i0, x), _mm512_permutex2var_pd(y, i0, z)));
        _mm512_storeu_pd(p + 8, _mm512_mask_blend_pd(0xCC, _mm512_permutex2var_pd(w, i1, x), _mm512_permutex2var_pd(y, i1, z)));
        _mm512_storeu_pd(p + 16, _mm512_mask_blend_pd(0xCC, _mm512_permutex2var_pd(w, i2, x), _mm512_permutex2var_pd(y, i2, z)));
        _mm512_storeu_pd(p + 24, _mm512_mask_blend_pd(0xCC, _mm512_permutex2var_pd(w, i3, x), _mm512_permutex2var_pd(y, i3, z)));
    }
}
/* Packed float quaternions in record order (lanes_rec4.h: lane 4L + j
 * holds element 4j + L of the block, L and j in 0…3). */
#include "lanes_rec4.h"
/* Packed 3-vectors in the same record order (lane 4L + j: element
 * 4j + L), for kernels that mix them with ld4r (rotate_each): the same
 * permutes as ld3 / st3, with the lanes' index vectors reordered. */
#define LQF_REC3 1
static inline void lqf_ld3r(const float *p, lqf_v *x, lqf_v *y, lqf_v *z)
{
    const lqf_v a = _mm512_loadu_ps(p), b = _mm512_loadu_ps(p + 16), c = _mm512_loadu_ps(p + 32);
    const __m512i ix = _mm512_setr_epi32(0, 12, 24, 36, 3, 15, 27, 39, 6, 18, 30, 42, 9, 21, 33, 45);
    const __m512i iy = _mm512_setr_epi32(1, 13, 25, 37, 4, 16, 28, 40, 7, 19, 31, 43, 10, 22, 34, 46);
    const __m512i iz = _mm512_setr_epi32(2, 14, 26, 38, 5, 17, 29, 41, 8, 20, 32, 44, 11, 23, 35, 47);
    *x = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(a, ix, b), 0xC888, ix, c);
    *y = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(a, iy, b), 0xC888, iy, c);
    *z = _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(a, iz, b), 0xCC88, iz, c);
}
static inline void lqf_st3r(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    const __m512i i0 = _mm512_setr_epi32(0, 16, 0, 4, 20, 4, 8, 24, 8, 12, 28, 12, 1, 17, 1, 5);
    const __m512i i1 = _mm512_setr_epi32(21, 5, 9, 25, 9, 13, 29, 13, 2, 18, 2, 6, 22, 6, 10, 26);
    const __m512i i2 = _mm512_setr_epi32(10, 14, 30, 14, 3, 19, 3, 7, 23, 7, 11, 27, 11, 15, 31, 15);
    _mm512_storeu_ps(p, _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(x, i0, y), 0x4924, i0, z));
    _mm512_storeu_ps(p + 16, _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(x, i1, y), 0x2492, i1, z));
    _mm512_storeu_ps(p + 32, _mm512_mask_permutexvar_ps(_mm512_permutex2var_ps(x, i2, y), 0x9249, i2, z));
}
/* One number per element (nlerp's t) into record order. */
static inline lqf_v lqf_loadr(const float *p)
{
    return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15),
                                 _mm512_loadu_ps(p));
}

/* Double Hamilton products of whole records, without transposes: each
 * 256-bit lane holds one w x y z quaternion, and
 * r = a_w b + s1·(a_x b1) + s2·(a_y b2) + s3·(a_z b3), with b1..b3 the
 * in-lane permutes (x w z y), (y z w x), (z y x w) of b, the a_c broadcast
 * in the lane and the signs s applied exactly by flipping the sign bit.
 * Lane by lane these are the operations of lq_quat?_mul in its order
 * (x − y = x + (−y) exactly), so the result is the same bit for bit.
 * LQD_QREC: quaternions per call (kernels.inc, k_mul). Float has the
 * record order instead (ld4r / st4r), whose in-lane transposes measured
 * 8 % faster than products of whole records. */
#define LQD_QREC 2
static inline void lqd_qmul_rec(const double *a, const double *b, double *o)
{
    const long long n = LLONG_MIN;
    const __m512d s1 = _mm512_castsi512_pd(_mm512_setr_epi64(n, 0, n, 0, n, 0, n, 0));
    const __m512d s2 = _mm512_castsi512_pd(_mm512_setr_epi64(n, 0, 0, n, n, 0, 0, n));
    const __m512d s3 = _mm512_castsi512_pd(_mm512_setr_epi64(n, n, 0, 0, n, n, 0, 0));
    const __m512d va = _mm512_loadu_pd(a), vb = _mm512_loadu_pd(b);
    __m512d r = _mm512_mul_pd(_mm512_permutex_pd(va, 0x00), vb);
    r = _mm512_add_pd(r, _mm512_xor_pd(_mm512_mul_pd(_mm512_permutex_pd(va, 0x55),
                                                     _mm512_permutex_pd(vb, _MM_SHUFFLE(2, 3, 0, 1))), s1));
    r = _mm512_add_pd(r, _mm512_xor_pd(_mm512_mul_pd(_mm512_permutex_pd(va, 0xAA),
                                                     _mm512_permutex_pd(vb, _MM_SHUFFLE(1, 0, 3, 2))), s2));
    r = _mm512_add_pd(r, _mm512_xor_pd(_mm512_mul_pd(_mm512_permutex_pd(va, 0xFF),
                                                     _mm512_permutex_pd(vb, _MM_SHUFFLE(0, 1, 2, 3))), s3));
    _mm512_storeu_pd(o, r);
}

/* Packed 3×3 matrices through ld3 / st3 (kernels.inc, k_st9 / k_ld9):
 * two-source permutes make those cheaper here than 4-number records at
 * stride 9. */
#define LQF_M9 1
#define LQD_M9 1

/* Alignment (bytes) st3_nt needs. */
#define LQF_NT_ALIGN 64
#define LQD_NT_ALIGN 64
static inline void lqf_fence(void) { _mm_sfence(); }
static inline void lqd_fence(void) { _mm_sfence(); }
#define LQF_STREAM 1
#define LQD_STREAM 1
static inline void lqf_stream(float *p, lqf_v v) { _mm512_stream_ps(p, v); }
static inline void lqd_stream(double *p, lqd_v v) { _mm512_stream_pd(p, v); }

#endif /* LIBQUAT_LANES_AVX512_H */
