/*
 * kernels.h — the kernel table every ISA provides (internal, not
 * exported).
 *
 * A kernel receives arguments the batch entry point has already checked
 * (src/batch): n > 0, no NULL array, strides resolved (never 0) and no
 * partial overlap. Strides are in numbers of the real type.
 *
 * The op list is one X-macro so that the table struct, the scalar
 * kernels' prototypes and every table initialiser are generated from the
 * same list and cannot drift apart (initialisers are positional, in list
 * order).
 */
#ifndef LIBQUAT_ISA_KERNELS_H
#define LIBQUAT_ISA_KERNELS_H

#include <stddef.h>

#include "libquat/batch.h"
#include "libquat/dispatch.h"

/* X(return type, name, parameter list, argument list) for one precision:
 * the argument list names the parameters in order, for wrappers that
 * forward a call (simd_table.inc). Two lists: the ops whose kernels hand
 * nothing to a loop over the core (they call the core per element where
 * a lane needs it), and the ops that also have such a loop, lq_ks_*
 * (scalar_kernels.inc), which their kernels call for whole blocks. */
#define LQ_KERNEL_OPS_OWN(X, R, Q, M4, CS3, S3, CS4, S4)                                                              \
    X(void, rotate, (Q q, const R *v, size_t vs, R *o, size_t os, size_t n), (q, v, vs, o, os, n))                    \
    X(void, rotate_each, (const R *q, size_t qs, const R *v, size_t vs, R *o, size_t os, size_t n),                   \
      (q, qs, v, vs, o, os, n))                                                                                       \
    X(void, rotate_soa, (Q q, CS3 v, S3 o, size_t n), (q, v, o, n))                                                   \
    X(void, rotate_each_soa, (CS4 q, CS3 v, S3 o, size_t n), (q, v, o, n))                                            \
    X(void, transform_points, (const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n), (t, p, ps, o, os, n))  \
    X(void, transform_dirs, (const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n), (t, p, ps, o, os, n))    \
    X(void, mul, (const R *a, size_t as, const R *b, size_t bs, R *o, size_t os, size_t n), (a, as, b, bs, o, os, n)) \
    X(void, mul_soa, (CS4 a, CS4 b, S4 o, size_t n), (a, b, o, n))                                                    \
    X(void, conj, (const R *q, size_t qs, R *o, size_t os, size_t n), (q, qs, o, os, n))                              \
    X(void, inverse, (const R *q, size_t qs, R *o, size_t os, size_t n), (q, qs, o, os, n))                           \
    X(void, normalize, (const R *q, size_t qs, R *o, size_t os, size_t n), (q, qs, o, os, n))                         \
    X(void, slerp, (const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n),             \
      (a, as, b, bs, t, o, os, n))                                                                                    \
    X(void, nlerp, (const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n),             \
      (a, as, b, bs, t, o, os, n))                                                                                    \
    X(void, make_continuous, (R *q, size_t qs, size_t n), (q, qs, n))

#define LQ_KERNEL_OPS_LOOPED(X, R, Q, M4, CS3, S3, CS4, S4)                                                           \
    X(void, sample_track,                                                                                             \
      (const R *kt, const R *keys, size_t nk, lq_track_interp method, const R *times, R *o, size_t os,                \
       size_t n),                                                                                                     \
      (kt, keys, nk, method, times, o, os, n))                                                                        \
    X(void, to_mat3, (const R *q, size_t qs, R *o, size_t os, size_t n), (q, qs, o, os, n))                           \
    X(void, to_mat4, (const R *q, size_t qs, R *o, size_t os, size_t n), (q, qs, o, os, n))                           \
    X(void, mat3_to_quat, (const R *m, size_t ms, R *o, size_t os, size_t n), (m, ms, o, os, n))                      \
    X(void, from_euler, (const R *a, size_t as, lq_euler conv, R *o, size_t os, size_t n), (a, as, conv, o, os, n))   \
    X(lq_status, to_euler, (const R *q, size_t qs, lq_euler conv, R *ang, size_t as, int *gimbal, size_t n),          \
      (q, qs, conv, ang, as, gimbal, n))                                                                              \
    X(void, angular_distance, (const R *a, size_t as, const R *b, size_t bs, R *o, size_t n), (a, as, b, bs, o, n))

#define LQ_KERNEL_OPS(X, R, Q, M4, CS3, S3, CS4, S4)    \
    LQ_KERNEL_OPS_OWN(X, R, Q, M4, CS3, S3, CS4, S4)    \
    LQ_KERNEL_OPS_LOOPED(X, R, Q, M4, CS3, S3, CS4, S4)

/* An op list (LQ_KERNEL_OPS or one of its parts) for float or double. */
#define LQ_KERNEL_LIST_F(list, X) \
    list(X, float, lq_quatf, lq_mat4f, lq_vec3f_csoa, lq_vec3f_soa, lq_quatf_csoa, lq_quatf_soa)
#define LQ_KERNEL_LIST_D(list, X) \
    list(X, double, lq_quatd, lq_mat4d, lq_vec3d_csoa, lq_vec3d_soa, lq_quatd_csoa, lq_quatd_soa)
#define LQ_KERNEL_OPS_F(X) LQ_KERNEL_LIST_F(LQ_KERNEL_OPS, X)
#define LQ_KERNEL_OPS_D(X) LQ_KERNEL_LIST_D(LQ_KERNEL_OPS, X)

#define LQ_KERNEL_FIELD_(ret, name, params, args) ret(*name) params;
typedef struct lq_kernels_f { LQ_KERNEL_OPS_F(LQ_KERNEL_FIELD_) } lq_kernels_f;
typedef struct lq_kernels_d { LQ_KERNEL_OPS_D(LQ_KERNEL_FIELD_) } lq_kernels_d;

/* One ISA's implementation: its id (for lq_isa_active), float and double
 * kernels. */
typedef struct lq_kernels {
    lq_isa isa;
    lq_kernels_f f;
    lq_kernels_d d;
} lq_kernels;

/* The loops over the core (scalar_kernels.inc, compiled in
 * scalar_loops.c): the kernels of every ISA call them for the blocks they
 * hand to the core, and the scalar table's from_euler is one. */
#define LQ_KERNEL_PROTO_F_(ret, name, params, args) ret lq_ks_##name##_f params;
#define LQ_KERNEL_PROTO_D_(ret, name, params, args) ret lq_ks_##name##_d params;
LQ_KERNEL_LIST_F(LQ_KERNEL_OPS_LOOPED, LQ_KERNEL_PROTO_F_)
LQ_KERNEL_LIST_D(LQ_KERNEL_OPS_LOOPED, LQ_KERNEL_PROTO_D_)

/* The tables. Those of ISAs not compiled into this build do not exist;
 * src/batch/dispatch.c knows which do from isa_config.h. */
extern const lq_kernels lq_kernels_scalar;
extern const lq_kernels lq_kernels_sse2;
extern const lq_kernels lq_kernels_avx2;
extern const lq_kernels lq_kernels_avx512;
extern const lq_kernels lq_kernels_neon;

/* A kernel body whose flag arguments must be constants where it is used
 * (so that its loops unroll and its branches fold): GCC's inliner stops
 * inlining ordinary inline functions once a translation unit is large,
 * and the scalar table holds every kernel of both precisions. Such a
 * function must not call itself (GCC refuses to inline it then). */
#if defined(__GNUC__)
#  define LQ_ALWAYS_INLINE static inline __attribute__((always_inline))
#else
#  define LQ_ALWAYS_INLINE static inline
#endif

#endif /* LIBQUAT_ISA_KERNELS_H */
