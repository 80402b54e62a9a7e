/*
 * lanes_sse2.h — lane shim for SSE2: 4 float lanes, 2 double lanes.
 *
 * Every shim (lanes_*.h) provides the same names, lqf_* for float and
 * lqd_* for double, which kernels.inc uses through lanes_bind.h:
 *   lq?_v / lq?_m        lane vector / lane mask types, LQ?_W lanes
 *   set1 loadu storeu    broadcast, unaligned load and store
 *   gather scatter       lanes p[0], p[s], ..., p[(W−1)s] (s = 1: loadu)
 *   add sub mul div sqrt neg
 *   abs                  |a| (the sign bit cleared)
 *   xorsign(a, b)        a with its sign flipped where b's sign bit is set
 *                        (copysign(a, b) for a >= +0)
 *   min max              the smaller / larger of a and b, for numbers
 *                        (with a NaN operand the result differs by ISA)
 *   fma(a,b,c) = a·b + c, fms = a·b − c, fnma = c − a·b (fused where the
 *                        ISA has FMA; SSE2 has not: two roundings)
 *   lt le eq             ordered compares (false for NaN)
 *   mor mand sel bits    mask or / and, sel(m, a, b) = m ? a : b per lane,
 *                        bits(m) = lane i's flag in bit i
 *   bad(x)               lanes where x is NaN or ±infinity
 *   ld3 st3              W packed 3-number records (3·W contiguous numbers)
 *                        to and from three lane vectors, by shuffles
 *   st3_nt               st3 with non-temporal (streaming) stores; p must
 *                        be 16-byte aligned; order them with fence()
 *   ld4 st4              W records of 4 numbers, s >= 4 apart, to and from
 *                        four lane vectors (a transpose)
 *   fence                orders earlier streaming stores before later stores
 *   stream(p, v)         storeu by a non-temporal (streaming) store, p aligned
 *                        to the vector's size: only in shims that define
 *                        LQ?_STREAM (AVX-512: whole cache lines; kernels.inc,
 *                        k_unary_streamed)
 */
#ifndef LIBQUAT_LANES_SSE2_H
#define LIBQUAT_LANES_SSE2_H

#include <emmintrin.h>
#include <float.h>
#include <stddef.h>

typedef __m128 lqf_v;
typedef __m128 lqf_m;
#define LQF_W 4
typedef __m128d lqd_v;
typedef __m128d lqd_m;
#define LQD_W 2

static inline lqf_v lqf_set1(float x) { return _mm_set1_ps(x); }
static inline lqf_v lqf_loadu(const float *p) { return _mm_loadu_ps(p); }
static inline void lqf_storeu(float *p, lqf_v v) { _mm_storeu_ps(p, v); }
static inline lqf_v lqf_gather(const float *p, size_t s)
{
    if (s == 1)
        return _mm_loadu_ps(p);
    return _mm_setr_ps(p[0], p[s], p[2 * s], p[3 * s]);
}
static inline void lqf_scatter(float *p, size_t s, lqf_v v)
{
    float t[4];
    if (s == 1) {
        _mm_storeu_ps(p, v);
        return;
    }
    _mm_storeu_ps(t, v);
    p[0] = t[0];
    p[s] = t[1];
    p[2 * s] = t[2];
    p[3 * s] = t[3];
}
static inline lqf_v lqf_add(lqf_v a, lqf_v b) { return _mm_add_ps(a, b); }
static inline lqf_v lqf_sub(lqf_v a, lqf_v b) { return _mm_sub_ps(a, b); }
static inline lqf_v lqf_mul(lqf_v a, lqf_v b) { return _mm_mul_ps(a, b); }
static inline lqf_v lqf_div(lqf_v a, lqf_v b) { return _mm_div_ps(a, b); }
static inline lqf_v lqf_sqrt(lqf_v a) { return _mm_sqrt_ps(a); }
static inline lqf_v lqf_neg(lqf_v a) { return _mm_xor_ps(a, _mm_set1_ps(-0.0f)); }
static inline lqf_v lqf_abs(lqf_v a) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), a); }
static inline lqf_v lqf_xorsign(lqf_v a, lqf_v b) { return _mm_xor_ps(a, _mm_and_ps(b, _mm_set1_ps(-0.0f))); }
static inline lqf_v lqf_min(lqf_v a, lqf_v b) { return _mm_min_ps(a, b); }
static inline lqf_v lqf_max(lqf_v a, lqf_v b) { return _mm_max_ps(a, b); }
static inline lqf_v lqf_fma(lqf_v a, lqf_v b, lqf_v c) { return _mm_add_ps(_mm_mul_ps(a, b), c); }
static inline lqf_v lqf_fms(lqf_v a, lqf_v b, lqf_v c) { return _mm_sub_ps(_mm_mul_ps(a, b), c); }
static inline lqf_v lqf_fnma(lqf_v a, lqf_v b, lqf_v c) { return _mm_sub_ps(c, _mm_mul_ps(a, b)); }
static inline lqf_m lqf_lt(lqf_v a, lqf_v b) { return _mm_cmplt_ps(a, b); }
static inline lqf_m lqf_le(lqf_v a, lqf_v b) { return _mm_cmple_ps(a, b); }
static inline lqf_m lqf_eq(lqf_v a, lqf_v b) { return _mm_cmpeq_ps(a, b); }
static inline lqf_m lqf_mor(lqf_m a, lqf_m b) { return _mm_or_ps(a, b); }
static inline lqf_m lqf_mand(lqf_m a, lqf_m b) { return _mm_and_ps(a, b); }
static inline lqf_v lqf_sel(lqf_m m, lqf_v a, lqf_v b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
static inline unsigned lqf_bits(lqf_m m) { return (unsigned)_mm_movemask_ps(m); }
static inline lqf_m lqf_bad(lqf_v x)
{
    /* |x| > FLT_MAX, or unordered (NaN): not-less-or-equal is true for both. */
    return _mm_cmpnle_ps(_mm_andnot_ps(_mm_set1_ps(-0.0f), x), _mm_set1_ps(FLT_MAX));
}

static inline lqd_v lqd_set1(double x) { return _mm_set1_pd(x); }
static inline lqd_v lqd_loadu(const double *p) { return _mm_loadu_pd(p); }
static inline void lqd_storeu(double *p, lqd_v v) { _mm_storeu_pd(p, v); }
static inline lqd_v lqd_gather(const double *p, size_t s)
{
    if (s == 1)
        return _mm_loadu_pd(p);
    return _mm_setr_pd(p[0], p[s]);
}
static inline void lqd_scatter(double *p, size_t s, lqd_v v)
{
    if (s == 1) {
        _mm_storeu_pd(p, v);
        return;
    }
    _mm_storel_pd(p, v);
    _mm_storeh_pd(p + s, v);
}
static inline lqd_v lqd_add(lqd_v a, lqd_v b) { return _mm_add_pd(a, b); }
static inline lqd_v lqd_sub(lqd_v a, lqd_v b) { return _mm_sub_pd(a, b); }
static inline lqd_v lqd_mul(lqd_v a, lqd_v b) { return _mm_mul_pd(a, b); }
static inline lqd_v lqd_div(lqd_v a, lqd_v b) { return _mm_div_pd(a, b); }
static inline lqd_v lqd_sqrt(lqd_v a) { return _mm_sqrt_pd(a); }
static inline lqd_v lqd_neg(lqd_v a) { return _mm_xor_pd(a, _mm_set1_pd(-0.0)); }
static inline lqd_v lqd_abs(lqd_v a) { return _mm_andnot_pd(_mm_set1_pd(-0.0), a); }
static inline lqd_v lqd_xorsign(lqd_v a, lqd_v b) { return _mm_xor_pd(a, _mm_and_pd(b, _mm_set1_pd(-0.0))); }
static inline lqd_v lqd_min(lqd_v a, lqd_v b) { return _mm_min_pd(a, b); }
static inline lqd_v lqd_max(lqd_v a, lqd_v b) { return _mm_max_pd(a, b); }
static inline lqd_v lqd_fma(lqd_v a, lqd_v b, lqd_v c) { return _mm_add_pd(_mm_mul_pd(a, b), c); }
static inline lqd_v lqd_fms(lqd_v a, lqd_v b, lqd_v c) { return _mm_sub_pd(_mm_mul_pd(a, b), c); }
static inline lqd_v lqd_fnma(lqd_v a, lqd_v b, lqd_v c) { return _mm_sub_pd(c, _mm_mul_pd(a, b)); }
static inline lqd_m lqd_lt(lqd_v a, lqd_v b) { return _mm_cmplt_pd(a, b); }
static inline lqd_m lqd_le(lqd_v a, lqd_v b) { return _mm_cmple_pd(a, b); }
static inline lqd_m lqd_eq(lqd_v a, lqd_v b) { return _mm_cmpeq_pd(a, b); }
static inline lqd_m lqd_mor(lqd_m a, lqd_m b) { return _mm_or_pd(a, b); }
static inline lqd_m lqd_mand(lqd_m a, lqd_m b) { return _mm_and_pd(a, b); }
static inline lqd_v lqd_sel(lqd_m m, lqd_v a, lqd_v b) { return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b)); }
static inline unsigned lqd_bits(lqd_m m) { return (unsigned)_mm_movemask_pd(m); }
static inline lqd_m lqd_bad(lqd_v x)
{
    return _mm_cmpnle_pd(_mm_andnot_pd(_mm_set1_pd(-0.0), x), _mm_set1_pd(DBL_MAX));
}

/* ---- AoS <-> SoA transposes ---------------------------------------------
 * Three records per pair of registers do not line up with 4 lanes, so the
 * 3-number forms use the 7-shuffle deinterleave of 12 numbers
 * (a = x0 y0 z0 x1, b = y1 z1 x2 y2, c = z2 x3 y3 z3). The AVX2 and AVX-512
 * shims run the same shuffles in each 128-bit lane. */
static inline void lqf_deint3_(lqf_v a, lqf_v b, lqf_v c, lqf_v *x, lqf_v *y, lqf_v *z)
{
    lqf_v t1 = _mm_shuffle_ps(b, c, _MM_SHUFFLE(2, 1, 3, 2)); /* x2 y2 x3 y3 */
    lqf_v t2 = _mm_shuffle_ps(a, b, _MM_SHUFFLE(1, 0, 2, 1)); /* y0 z0 y1 z1 */
    *x = _mm_shuffle_ps(a, t1, _MM_SHUFFLE(2, 0, 3, 0));
    *y = _mm_shuffle_ps(t2, t1, _MM_SHUFFLE(3, 1, 2, 0));
    *z = _mm_shuffle_ps(t2, c, _MM_SHUFFLE(3, 0, 3, 1));
}
static inline void lqf_int3_(lqf_v x, lqf_v y, lqf_v z, lqf_v *a, lqf_v *b, lqf_v *c)
{
    /* zx = (z0 z2 x1 x3) serves both a and c: eight shuffles. */
    const lqf_v zx = _mm_shuffle_ps(z, x, _MM_SHUFFLE(3, 1, 2, 0));
    *a = _mm_shuffle_ps(_mm_unpacklo_ps(x, y), zx, _MM_SHUFFLE(2, 0, 1, 0));
    *b = _mm_shuffle_ps(_mm_shuffle_ps(y, z, _MM_SHUFFLE(1, 1, 1, 1)), _mm_unpackhi_ps(x, y),
                        _MM_SHUFFLE(1, 0, 2, 0));
    *c = _mm_shuffle_ps(zx, _mm_unpackhi_ps(y, z), _MM_SHUFFLE(3, 2, 3, 1));
}
/* 4×4 transpose of rows r0..r3 (its own inverse). */
static inline void lqf_tr4_(lqf_v r0, lqf_v r1, lqf_v r2, lqf_v r3, lqf_v *a, lqf_v *b, lqf_v *c, lqf_v *d)
{
    lqf_v t0 = _mm_unpacklo_ps(r0, r1), t1 = _mm_unpacklo_ps(r2, r3);
    lqf_v t2 = _mm_unpackhi_ps(r0, r1), t3 = _mm_unpackhi_ps(r2, r3);
    *a = _mm_movelh_ps(t0, t1);
    *b = _mm_movehl_ps(t1, t0);
    *c = _mm_movelh_ps(t2, t3);
    *d = _mm_movehl_ps(t3, t2);
}
static inline void lqf_ld3(const float *p, lqf_v *x, lqf_v *y, lqf_v *z)
{
    lqf_deint3_(_mm_loadu_ps(p), _mm_loadu_ps(p + 4), _mm_loadu_ps(p + 8), x, y, z);
}
static inline void lqf_st3(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v a, b, c;
    lqf_int3_(x, y, z, &a, &b, &c);
    _mm_storeu_ps(p, a);
    _mm_storeu_ps(p + 4, b);
    _mm_storeu_ps(p + 8, c);
}
static inline void lqf_st3_nt(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v a, b, c;
    lqf_int3_(x, y, z, &a, &b, &c);
    _mm_stream_ps(p, a);
    _mm_stream_ps(p + 4, b);
    _mm_stream_ps(p + 8, c);
}
static inline void lqf_ld4(const float *p, size_t s, lqf_v *w, lqf_v *x, lqf_v *y, lqf_v *z)
{
    lqf_tr4_(_mm_loadu_ps(p), _mm_loadu_ps(p + s), _mm_loadu_ps(p + 2 * s), _mm_loadu_ps(p + 3 * s), w, x, y, z);
}
static inline void lqf_st4(float *p, size_t s, lqf_v w, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v r0, r1, r2, r3;
    lqf_tr4_(w, x, y, z, &r0, &r1, &r2, &r3);
    _mm_storeu_ps(p, r0);
    _mm_storeu_ps(p + s, r1);
    _mm_storeu_ps(p + 2 * s, r2);
    _mm_storeu_ps(p + 3 * s, r3);
}

/* Double: a = x0 y0, b = z0 x1, c = y1 z1. */
static inline void lqd_ld3(const double *p, lqd_v *x, lqd_v *y, lqd_v *z)
{
    lqd_v a = _mm_loadu_pd(p), b = _mm_loadu_pd(p + 2), c = _mm_loadu_pd(p + 4);
    *x = _mm_shuffle_pd(a, b, 2);
    *y = _mm_shuffle_pd(a, c, 1);
    *z = _mm_shuffle_pd(b, c, 2);
}
static inline void lqd_st3(double *p, lqd_v x, lqd_v y, lqd_v z)
{
    _mm_storeu_pd(p, _mm_shuffle_pd(x, y, 0));
    _mm_storeu_pd(p + 2, _mm_shuffle_pd(z, x, 2));
    _mm_storeu_pd(p + 4, _mm_shuffle_pd(y, z, 3));
}
static inline void lqd_st3_nt(double *p, lqd_v x, lqd_v y, lqd_v z)
{
    _mm_stream_pd(p, _mm_shuffle_pd(x, y, 0));
    _mm_stream_pd(p + 2, _mm_shuffle_pd(z, x, 2));
    _mm_stream_pd(p + 4, _mm_shuffle_pd(y, z, 3));
}
static inline void lqd_ld4(const double *p, size_t s, lqd_v *w, lqd_v *x, lqd_v *y, lqd_v *z)
{
    lqd_v a0 = _mm_loadu_pd(p), b0 = _mm_loadu_pd(p + 2);
    lqd_v a1 = _mm_loadu_pd(p + s), b1 = _mm_loadu_pd(p + s + 2);
    *w = _mm_unpacklo_pd(a0, a1);
    *x = _mm_unpackhi_pd(a0, a1);
    *y = _mm_unpacklo_pd(b0, b1);
    *z = _mm_unpackhi_pd(b0, b1);
}
static inline void lqd_st4(double *p, size_t s, lqd_v w, lqd_v x, lqd_v y, lqd_v z)
{
    _mm_storeu_pd(p, _mm_unpacklo_pd(w, x));
    _mm_storeu_pd(p + 2, _mm_unpacklo_pd(y, z));
    _mm_storeu_pd(p + s, _mm_unpackhi_pd(w, x));
    _mm_storeu_pd(p + s + 2, _mm_unpackhi_pd(y, z));
}

/* Alignment (bytes) st3_nt needs. */
#define LQF_NT_ALIGN 16
#define LQD_NT_ALIGN 16
static inline void lqf_fence(void) { _mm_sfence(); }
static inline void lqd_fence(void) { _mm_sfence(); }

#endif /* LIBQUAT_LANES_SSE2_H */
