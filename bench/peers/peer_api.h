/*
 * peer_api.h — the benchmark's view of one peer library (Eigen, GLM,
 * cglm, or the plain C loop): one function per batch operation, each a
 * plain loop over arrays written in the idiom that library's users write.
 *
 * The peer files are compiled with -O3 -march=x86-64-v3 (the issue fixes
 * the peers' flags) while the harness that calls them stays at the
 * baseline flags, so nothing inline crosses that boundary: this header is
 * plain C, and each peer keeps its own types inside its own file.
 *
 * Arrays are in the peer's NATIVE layout, described by the flags of the
 * table: quaternions x, y, z, w (Eigen coeffs(), glm::quat, cglm versor)
 * or w, x, y, z; 3×3 and 4×4 matrices column-major (Eigen, GLM, cglm) or
 * row-major. The harness converts its inputs into that layout before
 * timing. Vectors are packed x, y, z; Euler triples are 3 angles.
 * A NULL entry means the peer has no such operation (printed as "—").
 */
#ifndef LQ_BENCH_PEER_API_H
#define LQ_BENCH_PEER_API_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Euler conventions of the peers, as the lq_euler value whose angles (in
 * sequence order) the peer reads or writes. Kept as plain ints so this
 * header does not depend on libquat. */
#define LQ_BENCH_EULER_EXTRINSIC_XYZ 0  /* LQ_EULER_EXTRINSIC_XYZ */
#define LQ_BENCH_EULER_INTRINSIC_ZYX 17 /* LQ_EULER_INTRINSIC_ZYX */

/* Generated twice, for T = float (suffix f) and T = double (suffix d). */
#define LQ_BENCH_PEER_TABLE(T, sfx)                                                                       \
    typedef struct lq_peer_##sfx {                                                                         \
        const char *name;                                                                                  \
        int quat_xyzw;      /* 1: quaternions are x, y, z, w; 0: w, x, y, z */                             \
        int mat_colmajor;   /* 1: matrices column-major; 0: row-major */                                  \
        int from_euler_conv; /* LQ_BENCH_EULER_* the from_euler input means */                             \
        int to_euler_conv;   /* LQ_BENCH_EULER_* the to_euler output means */                              \
        /* out[i] = q v[i] q̄ for one q */                                                                 \
        void (*rotate)(const T *q, const T *v, T *out, size_t n);                                          \
        /* SoA: v and out are 3 packed arrays each (x, y, z) */                                            \
        void (*rotate_soa)(const T *q, const T *const v[3], T *const out[3], size_t n);                    \
        void (*rotate_each)(const T *q, const T *v, T *out, size_t n);                                     \
        void (*mul)(const T *a, const T *b, T *out, size_t n);                                             \
        /* SoA: 4 packed arrays each, in the order w, x, y, z */                                           \
        void (*mul_soa)(const T *const a[4], const T *const b[4], T *const out[4], size_t n);              \
        void (*normalize)(const T *q, T *out, size_t n);                                                   \
        void (*slerp)(const T *a, const T *b, const T *t, T *out, size_t n);                               \
        void (*nlerp)(const T *a, const T *b, const T *t, T *out, size_t n);                               \
        /* slerp on the segment of key_times holding times[i] */                                           \
        void (*sample_track)(const T *key_times, const T *keys, size_t n_keys, const T *times, T *out,     \
                             size_t n);                                                                    \
        void (*to_mat3)(const T *q, T *out, size_t n);                                                     \
        void (*mat3_to_quat)(const T *m, T *out, size_t n);                                                \
        void (*from_euler)(const T *angles, T *out, size_t n);                                             \
        void (*to_euler)(const T *q, T *angles, size_t n);                                                 \
        /* out[i] = affine 4×4 transform m applied to the point p[i] */                                    \
        void (*transform_points)(const T *m, const T *p, T *out, size_t n);                                \
    } lq_peer_##sfx;

LQ_BENCH_PEER_TABLE(float, f)
LQ_BENCH_PEER_TABLE(double, d)

/* Each peer file is compiled three times (bench/CMakeLists.txt):
 * - as its users build it, auto-vectorised, into a static library;
 * - with the compiler's vectorisers off (LQ_PEER_SCALAR_BUILD) into a
 *   shared library of hidden symbols, so the builds' inline and template
 *   code cannot mix. This is each peer's scalar code: its own SIMD paths
 *   off too (EIGEN_DONT_VECTORIZE; GLM_FORCE_PURE; cglm, which has no
 *   switch and picks SSE/AVX from the compiler's __SSE__ ... __AVX2__
 *   macros, with those macros undefined before its headers), so a peer's
 *   product or normalize is its plain C code, as libquat's scalar ISA is.
 *   Still built -march=x86-64-v3, so the compiler may contract it into
 *   scalar fused multiply-adds and use three-operand VEX forms. What
 *   libquat's scalar path is compared with. Entry points end in
 *   _scalar_f / _scalar_d, names in "-scalar";
 * - the same scalar code at libquat's own instruction set, baseline
 *   x86-64 without -march (LQ_PEER_BASE_BUILD as well), into a third
 *   such library: the comparison that separates the code from the
 *   instruction set, since libquat's scalar ISA runs on every x86-64 CPU
 *   and so has neither fused multiply-add nor VEX. Entry points end in
 *   _base_f / _base_d, names in "-base". */
#if defined(LQ_PEER_BASE_BUILD)
#  define LQ_PEER_ENTRY(lib, sfx) lq_peer_##lib##_base_##sfx
#  define LQ_PEER_NAME(s) s "-base"
#  define LQ_PEER_API __attribute__((visibility("default")))
#elif defined(LQ_PEER_SCALAR_BUILD)
#  define LQ_PEER_ENTRY(lib, sfx) lq_peer_##lib##_scalar_##sfx
#  define LQ_PEER_NAME(s) s "-scalar"
#  define LQ_PEER_API __attribute__((visibility("default")))
#else
#  define LQ_PEER_ENTRY(lib, sfx) lq_peer_##lib##_##sfx
#  define LQ_PEER_NAME(s) s
#  define LQ_PEER_API
#endif

/* The peers. A peer without double support returns NULL from its _d. */
const lq_peer_f *lq_peer_eigen_f(void);
const lq_peer_d *lq_peer_eigen_d(void);
const lq_peer_f *lq_peer_glm_f(void);
const lq_peer_d *lq_peer_glm_d(void);
const lq_peer_f *lq_peer_cglm_f(void);
const lq_peer_d *lq_peer_cglm_d(void);
const lq_peer_f *lq_peer_plainc_f(void);
const lq_peer_d *lq_peer_plainc_d(void);
const lq_peer_f *lq_peer_eigen_scalar_f(void);
const lq_peer_d *lq_peer_eigen_scalar_d(void);
const lq_peer_f *lq_peer_glm_scalar_f(void);
const lq_peer_d *lq_peer_glm_scalar_d(void);
const lq_peer_f *lq_peer_cglm_scalar_f(void);
const lq_peer_d *lq_peer_cglm_scalar_d(void);
const lq_peer_f *lq_peer_plainc_scalar_f(void);
const lq_peer_d *lq_peer_plainc_scalar_d(void);
const lq_peer_f *lq_peer_eigen_base_f(void);
const lq_peer_d *lq_peer_eigen_base_d(void);
const lq_peer_f *lq_peer_glm_base_f(void);
const lq_peer_d *lq_peer_glm_base_d(void);
const lq_peer_f *lq_peer_cglm_base_f(void);
const lq_peer_d *lq_peer_cglm_base_d(void);
const lq_peer_f *lq_peer_plainc_base_f(void);
const lq_peer_d *lq_peer_plainc_base_d(void);

#ifdef __cplusplus
}
#endif

#endif /* LQ_BENCH_PEER_API_H */
