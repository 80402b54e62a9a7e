/*
 * lanes_avx2.h — lane shim for AVX2 + FMA: 8 float lanes, 4 double lanes.
 * Names and meanings as in lanes_sse2.h. The packed transposes (ld3 st3
 * ld4 st4) run the SSE shuffles in each 128-bit lane: lane k holds records
 * 4k..4k+3 (float) or 2k..2k+1 (double), so no cross-lane shuffle is
 * needed and the lanes come out in element order. Strided loads are built from
 * scalar loads: measured faster than the hardware gather for the short
 * strides of AoS records (3 or 4 numbers) on AVX-512-class cores.
 */
#ifndef LIBQUAT_LANES_AVX2_H
#define LIBQUAT_LANES_AVX2_H

#include <float.h>
#include <immintrin.h>
#include <stddef.h>

typedef __m256 lqf_v;
typedef __m256 lqf_m;
#define LQF_W 8
typedef __m256d lqd_v;
typedef __m256d lqd_m;
#define LQD_W 4

static inline lqf_v lqf_set1(float x) { return _mm256_set1_ps(x); }
static inline lqf_v lqf_loadu(const float *p) { return _mm256_loadu_ps(p); }
static inline void lqf_storeu(float *p, lqf_v v) { _mm256_storeu_ps(p, v); }
static inline lqf_v lqf_gather(const float *p, size_t s)
{
    if (s == 1)
        return _mm256_loadu_ps(p);
    return _mm256_setr_ps(p[0], p[s], p[2 * s], p[3 * s], p[4 * s], p[5 * s], p[6 * s], p[7 * s]);
}
static inline void lqf_scatter(float *p, size_t s, lqf_v v)
{
    float t[8];
    size_t l;
    if (s == 1) {
        _mm256_storeu_ps(p, v);
        return;
    }
    _mm256_storeu_ps(t, v);
    for (l = 0; l < 8; ++l)
        p[l * s] = t[l];
}
static inline lqf_v lqf_add(lqf_v a, lqf_v b) { return _mm256_add_ps(a, b); }
static inline lqf_v lqf_sub(lqf_v a, lqf_v b) { return _mm256_sub_ps(a, b); }
static inline lqf_v lqf_mul(lqf_v a, lqf_v b) { return _mm256_mul_ps(a, b); }
static inline lqf_v lqf_div(lqf_v a, lqf_v b) { return _mm256_div_ps(a, b); }
static inline lqf_v lqf_sqrt(lqf_v a) { return _mm256_sqrt_ps(a); }
static inline lqf_v lqf_neg(lqf_v a) { return _mm256_xor_ps(a, _mm256_set1_ps(-0.0f)); }
static inline lqf_v lqf_abs(lqf_v a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a); }
static inline lqf_v lqf_xorsign(lqf_v a, lqf_v b) { return _mm256_xor_ps(a, _mm256_and_ps(b, _mm256_set1_ps(-0.0f))); }
static inline lqf_v lqf_min(lqf_v a, lqf_v b) { return _mm256_min_ps(a, b); }
static inline lqf_v lqf_max(lqf_v a, lqf_v b) { return _mm256_max_ps(a, b); }
static inline lqf_v lqf_fma(lqf_v a, lqf_v b, lqf_v c) { return _mm256_fmadd_ps(a, b, c); }
static inline lqf_v lqf_fms(lqf_v a, lqf_v b, lqf_v c) { return _mm256_fmsub_ps(a, b, c); }
static inline lqf_v lqf_fnma(lqf_v a, lqf_v b, lqf_v c) { return _mm256_fnmadd_ps(a, b, c); }
static inline lqf_m lqf_lt(lqf_v a, lqf_v b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
static inline lqf_m lqf_le(lqf_v a, lqf_v b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
static inline lqf_m lqf_eq(lqf_v a, lqf_v b) { return _mm256_cmp_ps(a, b, _CMP_EQ_OQ); }
static inline lqf_m lqf_mor(lqf_m a, lqf_m b) { return _mm256_or_ps(a, b); }
static inline lqf_m lqf_mand(lqf_m a, lqf_m b) { return _mm256_and_ps(a, b); }
static inline lqf_v lqf_sel(lqf_m m, lqf_v a, lqf_v b) { return _mm256_blendv_ps(b, a, m); }
static inline unsigned lqf_bits(lqf_m m) { return (unsigned)_mm256_movemask_ps(m); }
static inline lqf_m lqf_bad(lqf_v x)
{
    return _mm256_cmp_ps(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), x), _mm256_set1_ps(FLT_MAX), _CMP_NLE_UQ);
}

static inline lqd_v lqd_set1(double x) { return _mm256_set1_pd(x); }
static inline lqd_v lqd_loadu(const double *p) { return _mm256_loadu_pd(p); }
static inline void lqd_storeu(double *p, lqd_v v) { _mm256_storeu_pd(p, v); }
static inline lqd_v lqd_gather(const double *p, size_t s)
{
    if (s == 1)
        return _mm256_loadu_pd(p);
    return _mm256_setr_pd(p[0], p[s], p[2 * s], p[3 * s]);
}
static inline void lqd_scatter(double *p, size_t s, lqd_v v)
{
    double t[4];
    if (s == 1) {
        _mm256_storeu_pd(p, v);
        return;
    }
    _mm256_storeu_pd(t, v);
    p[0] = t[0];
    p[s] = t[1];
    p[2 * s] = t[2];
    p[3 * s] = t[3];
}
static inline lqd_v lqd_add(lqd_v a, lqd_v b) { return _mm256_add_pd(a, b); }
static inline lqd_v lqd_sub(lqd_v a, lqd_v b) { return _mm256_sub_pd(a, b); }
static inline lqd_v lqd_mul(lqd_v a, lqd_v b) { return _mm256_mul_pd(a, b); }
static inline lqd_v lqd_div(lqd_v a, lqd_v b) { return _mm256_div_pd(a, b); }
static inline lqd_v lqd_sqrt(lqd_v a) { return _mm256_sqrt_pd(a); }
static inline lqd_v lqd_neg(lqd_v a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
static inline lqd_v lqd_abs(lqd_v a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
static inline lqd_v lqd_xorsign(lqd_v a, lqd_v b) { return _mm256_xor_pd(a, _mm256_and_pd(b, _mm256_set1_pd(-0.0))); }
static inline lqd_v lqd_min(lqd_v a, lqd_v b) { return _mm256_min_pd(a, b); }
static inline lqd_v lqd_max(lqd_v a, lqd_v b) { return _mm256_max_pd(a, b); }
static inline lqd_v lqd_fma(lqd_v a, lqd_v b, lqd_v c) { return _mm256_fmadd_pd(a, b, c); }
static inline lqd_v lqd_fms(lqd_v a, lqd_v b, lqd_v c) { return _mm256_fmsub_pd(a, b, c); }
static inline lqd_v lqd_fnma(lqd_v a, lqd_v b, lqd_v c) { return _mm256_fnmadd_pd(a, b, c); }
static inline lqd_m lqd_lt(lqd_v a, lqd_v b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
static inline lqd_m lqd_le(lqd_v a, lqd_v b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
static inline lqd_m lqd_eq(lqd_v a, lqd_v b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
static inline lqd_m lqd_mor(lqd_m a, lqd_m b) { return _mm256_or_pd(a, b); }
static inline lqd_m lqd_mand(lqd_m a, lqd_m b) { return _mm256_and_pd(a, b); }
static inline lqd_v lqd_sel(lqd_m m, lqd_v a, lqd_v b) { return _mm256_blendv_pd(b, a, m); }
static inline unsigned lqd_bits(lqd_m m) { return (unsigned)_mm256_movemask_pd(m); }
static inline lqd_m lqd_bad(lqd_v x)
{
    return _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), x), _mm256_set1_pd(DBL_MAX), _CMP_NLE_UQ);
}

/* ---- AoS <-> SoA transposes (see lanes_sse2.h) --------------------------- */
/* 128-bit chunks p and q as the low and high lane. */
static inline __m256 lqf_ld2x_(const float *p, const float *q)
{
    return _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p)), _mm_loadu_ps(q), 1);
}
static inline void lqf_st2x_(float *p, float *q, __m256 v)
{
    _mm_storeu_ps(p, _mm256_castps256_ps128(v));
    _mm_storeu_ps(q, _mm256_extractf128_ps(v, 1));
}
static inline void lqf_deint3_(lqf_v a, lqf_v b, lqf_v c, lqf_v *x, lqf_v *y, lqf_v *z)
{
    lqf_v t1 = _mm256_shuffle_ps(b, c, _MM_SHUFFLE(2, 1, 3, 2));
    lqf_v t2 = _mm256_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 2, 1));
    *x = _mm256_shuffle_ps(a, t1, _MM_SHUFFLE(2, 0, 3, 0));
    *y = _mm256_shuffle_ps(t2, t1, _MM_SHUFFLE(3, 1, 2, 0));
    *z = _mm256_shuffle_ps(t2, c, _MM_SHUFFLE(3, 0, 3, 1));
}
static inline void lqf_int3_(lqf_v x, lqf_v y, lqf_v z, lqf_v *a, lqf_v *b, lqf_v *c)
{
    /* zx = (z0 z2 x1 x3) serves both a and c: eight shuffles. */
    const lqf_v zx = _mm256_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0));
    *a = _mm256_shuffle_ps(_mm256_unpacklo_ps(x, y), zx, _MM_SHUFFLE(2, 0, 1, 0));
    *b = _mm256_shuffle_ps(_mm256_shuffle_ps(y, z, _MM_SHUFFLE(1, 1, 1, 1)), _mm256_unpackhi_ps(x, y),
                           _MM_SHUFFLE(1, 0, 2, 0));
    *c = _mm256_shuffle_ps(zx, _mm256_unpackhi_ps(y, z), _MM_SHUFFLE(3, 2, 3, 1));
}
static inline void lqf_tr4_(lqf_v r0, lqf_v r1, lqf_v r2, lqf_v r3, lqf_v *a, lqf_v *b, lqf_v *c, lqf_v *d)
{
    lqf_v t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpacklo_ps(r2, r3);
    lqf_v t2 = _mm256_unpackhi_ps(r0, r1), t3 = _mm256_unpackhi_ps(r2, r3);
    *a = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(1, 0, 1, 0));
    *b = _mm256_shuffle_ps(t0, t1, _MM_SHUFFLE(3, 2, 3, 2));
    *c = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(1, 0, 1, 0));
    *d = _mm256_shuffle_ps(t2, t3, _MM_SHUFFLE(3, 2, 3, 2));
}
static inline void lqf_ld3(const float *p, lqf_v *x, lqf_v *y, lqf_v *z)
{
    lqf_deint3_(lqf_ld2x_(p, p + 12), lqf_ld2x_(p + 4, p + 16), lqf_ld2x_(p + 8, p + 20), x, y, z);
}
static inline void lqf_st3(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v a, b, c;
    lqf_int3_(x, y, z, &a, &b, &c);
    /* a b c low lanes are numbers 0..11, high lanes 12..23: store them in
     * address order. */
    _mm256_storeu_ps(p, _mm256_permute2f128_ps(a, b, 0x20));
    _mm256_storeu_ps(p + 8, _mm256_blend_ps(c, a, 0xF0));
    _mm256_storeu_ps(p + 16, _mm256_permute2f128_ps(b, c, 0x31));
}
static inline void lqf_st3_nt(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v a, b, c;
    lqf_int3_(x, y, z, &a, &b, &c);
    _mm256_stream_ps(p, _mm256_permute2f128_ps(a, b, 0x20));
    _mm256_stream_ps(p + 8, _mm256_blend_ps(c, a, 0xF0));
    _mm256_stream_ps(p + 16, _mm256_permute2f128_ps(b, c, 0x31));
}
static inline void lqf_ld4(const float *p, size_t s, lqf_v *w, lqf_v *x, lqf_v *y, lqf_v *z)
{
    lqf_tr4_(lqf_ld2x_(p, p + 4 * s), lqf_ld2x_(p + s, p + 5 * s), lqf_ld2x_(p + 2 * s, p + 6 * s),
             lqf_ld2x_(p + 3 * s, p + 7 * s), w, x, y, z);
}
static inline void lqf_st4(float *p, size_t s, lqf_v w, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v r0, r1, r2, r3;
    lqf_tr4_(w, x, y, z, &r0, &r1, &r2, &r3);
    lqf_st2x_(p, p + 4 * s, r0);
    lqf_st2x_(p + s, p + 5 * s, r1);
    lqf_st2x_(p + 2 * s, p + 6 * s, r2);
    lqf_st2x_(p + 3 * s, p + 7 * s, r3);
}

static inline __m256d lqd_ld2x_(const double *p, const double *q)
{
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loadu_pd(q), 1);
}
static inline void lqd_st2x_(double *p, double *q, __m256d v)
{
    _mm_storeu_pd(p, _mm256_castpd256_pd128(v));
    _mm_storeu_pd(q, _mm256_extractf128_pd(v, 1));
}
/* Records 0, 1 in the low lanes, 2, 3 in the high lanes. */
static inline void lqd_ld3(const double *p, lqd_v *x, lqd_v *y, lqd_v *z)
{
    lqd_v a = lqd_ld2x_(p, p + 6), b = lqd_ld2x_(p + 2, p + 8), c = lqd_ld2x_(p + 4, p + 10);
    *x = _mm256_shuffle_pd(a, b, 0xA);
    *y = _mm256_shuffle_pd(a, c, 0x5);
    *z = _mm256_shuffle_pd(b, c, 0xA);
}
static inline void lqd_st3(double *p, lqd_v x, lqd_v y, lqd_v z)
{
    lqd_v a = _mm256_shuffle_pd(x, y, 0x0), b = _mm256_shuffle_pd(z, x, 0xA), c = _mm256_shuffle_pd(y, z, 0xF);
    _mm256_storeu_pd(p, _mm256_permute2f128_pd(a, b, 0x20));
    _mm256_storeu_pd(p + 4, _mm256_blend_pd(c, a, 0xC));
    _mm256_storeu_pd(p + 8, _mm256_permute2f128_pd(b, c, 0x31));
}
static inline void lqd_st3_nt(double *p, lqd_v x, lqd_v y, lqd_v z)
{
    lqd_v a = _mm256_shuffle_pd(x, y, 0x0), b = _mm256_shuffle_pd(z, x, 0xA), c = _mm256_shuffle_pd(y, z, 0xF);
    _mm256_stream_pd(p, _mm256_permute2f128_pd(a, b, 0x20));
    _mm256_stream_pd(p + 4, _mm256_blend_pd(c, a, 0xC));
    _mm256_stream_pd(p + 8, _mm256_permute2f128_pd(b, c, 0x31));
}
static inline void lqd_ld4(const double *p, size_t s, lqd_v *w, lqd_v *x, lqd_v *y, lqd_v *z)
{
    lqd_v a = lqd_ld2x_(p, p + 2 * s), b = lqd_ld2x_(p + s, p + 3 * s);
    lqd_v c = lqd_ld2x_(p + 2, p + 2 * s + 2), d = lqd_ld2x_(p + s + 2, p + 3 * s + 2);
    *w = _mm256_unpacklo_pd(a, b);
    *x = _mm256_unpackhi_pd(a, b);
    *y = _mm256_unpacklo_pd(c, d);
    *z = _mm256_unpackhi_pd(c, d);
}
static inline void lqd_st4(double *p, size_t s, lqd_v w, lqd_v x, lqd_v y, lqd_v z)
{
    lqd_st2x_(p, p + 2 * s, _mm256_unpacklo_pd(w, x));
    lqd_st2x_(p + s, p + 3 * s, _mm256_unpackhi_pd(w, x));
    lqd_st2x_(p + 2, p + 2 * s + 2, _mm256_unpacklo_pd(y, z));
    lqd_st2x_(p + s + 2, p + 3 * s + 2, _mm256_unpackhi_pd(y, z));
}

/* Packed float quaternions in record order (lanes_rec4.h: lane 4L + j
 * holds element 2j + L): four plain loads and the in-lane transpose,
 * without the 128-bit inserts of ld4. loadr: one number per element into
 * that order. */
#include "lanes_rec4.h"
static inline lqf_v lqf_loadr(const float *p)
{
    return _mm256_permutevar8x32_ps(_mm256_loadu_ps(p), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7));
}

/* Alignment (bytes) st3_nt needs. */
#define LQF_NT_ALIGN 32
#define LQD_NT_ALIGN 32
static inline void lqf_fence(void) { _mm_sfence(); }
static inline void lqd_fence(void) { _mm_sfence(); }

#endif /* LIBQUAT_LANES_AVX2_H */
