/*
 * lanes_neon.h — lane shim for AArch64 Advanced SIMD: 4 float lanes, 2
 * double lanes, fused multiply-add. Names and meanings as in
 * lanes_sse2.h.
 */
#ifndef LIBQUAT_LANES_NEON_H
#define LIBQUAT_LANES_NEON_H

#include <arm_neon.h>
#include <float.h>
#include <stddef.h>
#include <stdint.h>

typedef float32x4_t lqf_v;
typedef uint32x4_t lqf_m;
#define LQF_W 4
typedef float64x2_t lqd_v;
typedef uint64x2_t lqd_m;
#define LQD_W 2

static inline lqf_v lqf_set1(float x) { return vdupq_n_f32(x); }
static inline lqf_v lqf_loadu(const float *p) { return vld1q_f32(p); }
static inline void lqf_storeu(float *p, lqf_v v) { vst1q_f32(p, v); }
static inline lqf_v lqf_gather(const float *p, size_t s)
{
    float t[4];
    if (s == 1)
        return vld1q_f32(p);
    t[0] = p[0];
    t[1] = p[s];
    t[2] = p[2 * s];
    t[3] = p[3 * s];
    return vld1q_f32(t);
}
static inline void lqf_scatter(float *p, size_t s, lqf_v v)
{
    if (s == 1) {
        vst1q_f32(p, v);
        return;
    }
    p[0] = vgetq_lane_f32(v, 0);
    p[s] = vgetq_lane_f32(v, 1);
    p[2 * s] = vgetq_lane_f32(v, 2);
    p[3 * s] = vgetq_lane_f32(v, 3);
}
static inline lqf_v lqf_add(lqf_v a, lqf_v b) { return vaddq_f32(a, b); }
static inline lqf_v lqf_sub(lqf_v a, lqf_v b) { return vsubq_f32(a, b); }
static inline lqf_v lqf_mul(lqf_v a, lqf_v b) { return vmulq_f32(a, b); }
static inline lqf_v lqf_div(lqf_v a, lqf_v b) { return vdivq_f32(a, b); }
static inline lqf_v lqf_sqrt(lqf_v a) { return vsqrtq_f32(a); }
static inline lqf_v lqf_neg(lqf_v a) { return vnegq_f32(a); }
static inline lqf_v lqf_abs(lqf_v a) { return vabsq_f32(a); }
static inline lqf_v lqf_xorsign(lqf_v a, lqf_v b)
{
    return vreinterpretq_f32_u32(
        veorq_u32(vreinterpretq_u32_f32(a), vandq_u32(vreinterpretq_u32_f32(b), vdupq_n_u32(0x80000000u))));
}
static inline lqf_v lqf_min(lqf_v a, lqf_v b) { return vminq_f32(a, b); }
static inline lqf_v lqf_max(lqf_v a, lqf_v b) { return vmaxq_f32(a, b); }
static inline lqf_v lqf_fma(lqf_v a, lqf_v b, lqf_v c) { return vfmaq_f32(c, a, b); }
static inline lqf_v lqf_fms(lqf_v a, lqf_v b, lqf_v c) { return vnegq_f32(vfmsq_f32(c, a, b)); }
static inline lqf_v lqf_fnma(lqf_v a, lqf_v b, lqf_v c) { return vfmsq_f32(c, a, b); }
static inline lqf_m lqf_lt(lqf_v a, lqf_v b) { return vcltq_f32(a, b); }
static inline lqf_m lqf_le(lqf_v a, lqf_v b) { return vcleq_f32(a, b); }
static inline lqf_m lqf_eq(lqf_v a, lqf_v b) { return vceqq_f32(a, b); }
static inline lqf_m lqf_mor(lqf_m a, lqf_m b) { return vorrq_u32(a, b); }
static inline lqf_m lqf_mand(lqf_m a, lqf_m b) { return vandq_u32(a, b); }
static inline lqf_v lqf_sel(lqf_m m, lqf_v a, lqf_v b) { return vbslq_f32(m, a, b); }
static inline unsigned lqf_bits(lqf_m m)
{
    static const uint32_t weights[4] = {1u, 2u, 4u, 8u};
    return (unsigned)vaddvq_u32(vandq_u32(m, vld1q_u32(weights)));
}
static inline lqf_m lqf_bad(lqf_v x) { return vmvnq_u32(vcleq_f32(vabsq_f32(x), vdupq_n_f32(FLT_MAX))); }

static inline lqd_v lqd_set1(double x) { return vdupq_n_f64(x); }
static inline lqd_v lqd_loadu(const double *p) { return vld1q_f64(p); }
static inline void lqd_storeu(double *p, lqd_v v) { vst1q_f64(p, v); }
static inline lqd_v lqd_gather(const double *p, size_t s)
{
    double t[2];
    if (s == 1)
        return vld1q_f64(p);
    t[0] = p[0];
    t[1] = p[s];
    return vld1q_f64(t);
}
static inline void lqd_scatter(double *p, size_t s, lqd_v v)
{
    if (s == 1) {
        vst1q_f64(p, v);
        return;
    }
    p[0] = vgetq_lane_f64(v, 0);
    p[s] = vgetq_lane_f64(v, 1);
}
static inline lqd_v lqd_add(lqd_v a, lqd_v b) { return vaddq_f64(a, b); }
static inline lqd_v lqd_sub(lqd_v a, lqd_v b) { return vsubq_f64(a, b); }
static inline lqd_v lqd_mul(lqd_v a, lqd_v b) { return vmulq_f64(a, b); }
static inline lqd_v lqd_div(lqd_v a, lqd_v b) { return vdivq_f64(a, b); }
static inline lqd_v lqd_sqrt(lqd_v a) { return vsqrtq_f64(a); }
static inline lqd_v lqd_neg(lqd_v a) { return vnegq_f64(a); }
static inline lqd_v lqd_abs(lqd_v a) { return vabsq_f64(a); }
static inline lqd_v lqd_xorsign(lqd_v a, lqd_v b)
{
    return vreinterpretq_f64_u64(veorq_u64(vreinterpretq_u64_f64(a),
                                           vandq_u64(vreinterpretq_u64_f64(b), vdupq_n_u64(0x8000000000000000u))));
}
static inline lqd_v lqd_min(lqd_v a, lqd_v b) { return vminq_f64(a, b); }
static inline lqd_v lqd_max(lqd_v a, lqd_v b) { return vmaxq_f64(a, b); }
static inline lqd_v lqd_fma(lqd_v a, lqd_v b, lqd_v c) { return vfmaq_f64(c, a, b); }
static inline lqd_v lqd_fms(lqd_v a, lqd_v b, lqd_v c) { return vnegq_f64(vfmsq_f64(c, a, b)); }
static inline lqd_v lqd_fnma(lqd_v a, lqd_v b, lqd_v c) { return vfmsq_f64(c, a, b); }
static inline lqd_m lqd_lt(lqd_v a, lqd_v b) { return vcltq_f64(a, b); }
static inline lqd_m lqd_le(lqd_v a, lqd_v b) { return vcleq_f64(a, b); }
static inline lqd_m lqd_eq(lqd_v a, lqd_v b) { return vceqq_f64(a, b); }
static inline lqd_m lqd_mor(lqd_m a, lqd_m b) { return vorrq_u64(a, b); }
static inline lqd_m lqd_mand(lqd_m a, lqd_m b) { return vandq_u64(a, b); }
static inline lqd_v lqd_sel(lqd_m m, lqd_v a, lqd_v b) { return vbslq_f64(m, a, b); }
static inline unsigned lqd_bits(lqd_m m)
{
    return (unsigned)((vgetq_lane_u64(m, 0) & 1u) | ((vgetq_lane_u64(m, 1) & 1u) << 1));
}
static inline lqd_m lqd_bad(lqd_v x)
{
    return veorq_u64(vcleq_f64(vabsq_f64(x), vdupq_n_f64(DBL_MAX)), vdupq_n_u64(~(uint64_t)0));
}

/* ---- AoS <-> SoA transposes ---------------------------------------------- */
static inline void lqf_ld3(const float *p, lqf_v *x, lqf_v *y, lqf_v *z)
{
    float32x4x3_t r = vld3q_f32(p);
    *x = r.val[0];
    *y = r.val[1];
    *z = r.val[2];
}
static inline void lqf_st3(float *p, lqf_v x, lqf_v y, lqf_v z)
{
    float32x4x3_t r;
    r.val[0] = x;
    r.val[1] = y;
    r.val[2] = z;
    vst3q_f32(p, r);
}
static inline void lqf_st3_nt(float *p, lqf_v x, lqf_v y, lqf_v z) { lqf_st3(p, x, y, z); }
static inline void lqf_ld4(const float *p, size_t s, lqf_v *w, lqf_v *x, lqf_v *y, lqf_v *z)
{
    if (s == 4) {
        float32x4x4_t r = vld4q_f32(p);
        *w = r.val[0];
        *x = r.val[1];
        *y = r.val[2];
        *z = r.val[3];
        return;
    }
    *w = lqf_gather(p, s);
    *x = lqf_gather(p + 1, s);
    *y = lqf_gather(p + 2, s);
    *z = lqf_gather(p + 3, s);
}
static inline void lqf_st4(float *p, size_t s, lqf_v w, lqf_v x, lqf_v y, lqf_v z)
{
    if (s == 4) {
        float32x4x4_t r;
        r.val[0] = w;
        r.val[1] = x;
        r.val[2] = y;
        r.val[3] = z;
        vst4q_f32(p, r);
        return;
    }
    lqf_scatter(p, s, w);
    lqf_scatter(p + 1, s, x);
    lqf_scatter(p + 2, s, y);
    lqf_scatter(p + 3, s, z);
}

static inline void lqd_ld3(const double *p, lqd_v *x, lqd_v *y, lqd_v *z)
{
    float64x2x3_t r = vld3q_f64(p);
    *x = r.val[0];
    *y = r.val[1];
    *z = r.val[2];
}
static inline void lqd_st3(double *p, lqd_v x, lqd_v y, lqd_v z)
{
    float64x2x3_t r;
    r.val[0] = x;
    r.val[1] = y;
    r.val[2] = z;
    vst3q_f64(p, r);
}
static inline void lqd_st3_nt(double *p, lqd_v x, lqd_v y, lqd_v z) { lqd_st3(p, x, y, z); }
static inline void lqd_ld4(const double *p, size_t s, lqd_v *w, lqd_v *x, lqd_v *y, lqd_v *z)
{
    if (s == 4) {
        float64x2x4_t r = vld4q_f64(p);
        *w = r.val[0];
        *x = r.val[1];
        *y = r.val[2];
        *z = r.val[3];
        return;
    }
    *w = lqd_gather(p, s);
    *x = lqd_gather(p + 1, s);
    *y = lqd_gather(p + 2, s);
    *z = lqd_gather(p + 3, s);
}
static inline void lqd_st4(double *p, size_t s, lqd_v w, lqd_v x, lqd_v y, lqd_v z)
{
    if (s == 4) {
        float64x2x4_t r;
        r.val[0] = w;
        r.val[1] = x;
        r.val[2] = y;
        r.val[3] = z;
        vst4q_f64(p, r);
        return;
    }
    lqd_scatter(p, s, w);
    lqd_scatter(p + 1, s, x);
    lqd_scatter(p + 2, s, y);
    lqd_scatter(p + 3, s, z);
}

static inline void lqf_fence(void) {}
static inline void lqd_fence(void) {}

/* Packed 3×3 matrices through vld3 / vst3 (kernels.inc, k_st9 / k_ld9). */
#define LQF_M9 1
#define LQD_M9 1

#define LQF_NT_ALIGN 16
#define LQD_NT_ALIGN 16

#endif /* LIBQUAT_LANES_NEON_H */
