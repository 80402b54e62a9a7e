/*
 * lanes_scalar.h — lane shim of width 1 for the scalar table: the lane
 * vector is the real number itself and a mask is 0 or 1. Running
 * kernels.inc over it gives loops whose per-element body is inlined
 * plain C in the scalar core's order of operations (this file, like the
 * core, is compiled without floating-point contraction), so the scalar
 * table pays no call per element, and its exact kernels stay
 * bit-identical to the core. A select is a branch here: the kernels use
 * negif (a multiply by ±1) where the mask is a coin toss for random
 * input. Names and meanings as in lanes_sse2.h.
 */
#ifndef LIBQUAT_LANES_SCALAR_H
#define LIBQUAT_LANES_SCALAR_H

#include <float.h>
#include <math.h>
#include <stddef.h>

typedef float lqf_v;
typedef int lqf_m;
#define LQF_W 1
typedef double lqd_v;
typedef int lqd_m;
#define LQD_W 1
/* negif: −x where m, by a multiply, so one lane needs no branch (kernels.inc). */
#define LQF_NEGIF 1
#define LQD_NEGIF 1
/* Plain stores need no alignment. */
#define LQF_NT_ALIGN 4
#define LQD_NT_ALIGN 8

#define LQ_SCALAR_LANES_(T, P, MAXV, SQRT, FABS, COPYSIGN)                                                        \
    static inline T P##set1(T x) { return x; }                                                        \
    static inline T P##loadu(const T *p) { return *p; }                                               \
    static inline void P##storeu(T *p, T v) { *p = v; }                                               \
    static inline T P##gather(const T *p, size_t s) { (void)s; return *p; }                           \
    static inline void P##scatter(T *p, size_t s, T v) { (void)s; *p = v; }                           \
    static inline T P##add(T a, T b) { return a + b; }                                                \
    static inline T P##sub(T a, T b) { return a - b; }                                                \
    static inline T P##mul(T a, T b) { return a * b; }                                                \
    static inline T P##div(T a, T b) { return a / b; }                                                \
    static inline T P##sqrt(T a) { return SQRT(a); }                                                  \
    static inline T P##neg(T a) { return -a; }                                                        \
    static inline T P##abs(T a) { return FABS(a); }                                                   \
    static inline T P##xorsign(T a, T b) { return a * COPYSIGN((T)1, b); }                            \
    static inline T P##min(T a, T b) { return a < b ? a : b; }                                        \
    static inline T P##max(T a, T b) { return a > b ? a : b; }                                        \
    static inline T P##fma(T a, T b, T c) { return a * b + c; }                                       \
    static inline T P##fms(T a, T b, T c) { return a * b - c; }                                       \
    static inline T P##fnma(T a, T b, T c) { return c - a * b; }                                      \
    static inline int P##lt(T a, T b) { return a < b; }                                               \
    static inline int P##le(T a, T b) { return a <= b; }                                              \
    static inline int P##eq(T a, T b) { return a == b; }                                              \
    static inline int P##mor(int a, int b) { return a | b; }                                          \
    static inline int P##mand(int a, int b) { return a & b; }                                         \
    static inline T P##sel(int m, T a, T b) { return m ? a : b; }                                     \
    static inline T P##negif(int m, T x)                                                               \
    {                                                                                                  \
        static const T sign[2] = {1, -1};                                                              \
        return x * sign[m];                                                                            \
    }                                                                                                  \
    static inline unsigned P##bits(int m) { return (unsigned)m; }                                     \
    static inline int P##bad(T x) { return !(FABS(x) <= MAXV); }                                      \
    static inline void P##ld3(const T *p, T *x, T *y, T *z) { *x = p[0], *y = p[1], *z = p[2]; }       \
    static inline void P##st3(T *p, T x, T y, T z) { p[0] = x, p[1] = y, p[2] = z; }                   \
    static inline void P##st3_nt(T *p, T x, T y, T z) { p[0] = x, p[1] = y, p[2] = z; }                \
    static inline void P##ld4(const T *p, size_t s, T *w, T *x, T *y, T *z)                           \
    {                                                                                                  \
        (void)s;                                                                                       \
        *w = p[0], *x = p[1], *y = p[2], *z = p[3];                                                    \
    }                                                                                                  \
    static inline void P##st4(T *p, size_t s, T w, T x, T y, T z)                                     \
    {                                                                                                  \
        (void)s;                                                                                       \
        p[0] = w, p[1] = x, p[2] = y, p[3] = z;                                                        \
    }                                                                                                  \
    static inline void P##fence(void) {}

LQ_SCALAR_LANES_(float, lqf_, FLT_MAX, sqrtf, fabsf, copysignf)
LQ_SCALAR_LANES_(double, lqd_, DBL_MAX, sqrt, fabs, copysign)

#undef LQ_SCALAR_LANES_

#endif /* LIBQUAT_LANES_SCALAR_H */
