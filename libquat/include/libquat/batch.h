/*
 * libquat/batch.h — the same operations over arrays, with SIMD kernels
 * chosen at run time (dispatch.h).
 *
 * STORAGE ORDER w, x, y, z; matrices row-major. See types.h.
 *
 * ---- common contract (every function below) ------------------------------
 * Arrays. A quaternion array holds w, x, y, z per element, a vector array
 * x, y, z, a 3×3 matrix array 9 entries row-major, a 4×4 array 16, an
 * Euler array 3 angles in sequence order. `*_stride` is the distance
 * between consecutive elements in numbers of the real type (float or
 * double), so interleaved records (a vertex struct of floats, say) can be
 * read or written in place; 0 means packed (3 for vectors and Euler
 * triples, 4 for quaternions, 9 and 16 for matrices). Scalar arrays
 * (t, distances, times) are always packed. No alignment or padding is
 * asked of any array.
 * SoA entry points (*_soa) take one packed array per component, bundled
 * in the structs below.
 *
 * Errors, checked once per call before anything is written, in this
 * order: n == 0 → LQ_OK (nothing read, pointers may be NULL); an enum
 * argument out of range → LQ_ERR_BAD_CONVENTION (Euler) or
 * LQ_ERR_BAD_ARGUMENT; a NULL array → LQ_ERR_NULL_POINTER; a non-zero
 * stride smaller than the element → LQ_ERR_BAD_ARGUMENT (as is a stride
 * whose span n·stride overflows size_t); an output that overlaps an input
 * or another output → LQ_ERR_OVERLAP. Exact in-place use is allowed where
 * the output has the input's element type: out == in with the same
 * element size and the same stride (a SoA output array equal to an input
 * array). Two arrays with equal strides whose elements interleave without
 * sharing any number (positions and normals of one vertex array) do not
 * overlap; with different strides the byte ranges spanned are compared.
 *
 * Semantics. Element i of the output is what the scalar function named in
 * each comment returns for element i of the inputs, degenerate inputs
 * included (zero, NaN, infinite, non-unit): the batch result for a lane
 * never depends on its neighbours.
 * Accuracy: every ISA returns the scalar core's result bit for bit (NaN
 * payloads aside; slerp, sample_track's slerp and squad, from_euler,
 * to_euler's angles and angular_distance, whose kernels use polynomials
 * in place of libm, are the exceptions, with their bounds stated there),
 * measured by tests/simd over every supported ISA. The
 * kernels repeat the core's operations in its order and rounding (plain
 * multiplies and adds, correctly rounded sqrt and divide, no fused
 * multiply-add, in AVX2 and AVX-512 too), and send every lane that would
 * take another branch of the scalar function (a norm outside [smallest
 * normal, max], a non-finite input, t exactly 0 or 1 in nlerp, a matrix
 * entry outside [−4, 4] in mat3_to_quat: in the SIMD ISAs every matrix
 * with Σ m² > 16)
 * through the scalar core.
 * LQ_ISA_SCALAR runs the same kernels one element wide (inlined plain C,
 * no fused multiply-add), within the same bounds, except from_euler,
 * which there loops over the scalar function (bit-identical). The scalar
 * functions themselves (quat.h, interp.h, euler.h) are the reference.
 * Every op has SIMD kernels in every SIMD ISA.
 * Speed: packed arrays (stride 0 or the element size) are transposed to
 * SoA with shuffles; other strides are gathered number by number. Packed
 * double products (lq_batchd_mul with every stride 4) under AVX-512
 * multiply whole quaternions in their registers instead. Rotating a large
 * packed array (8 MiB of output or more) into a separate one writes it
 * with streaming stores, past the cache; under AVX-512 so do rotate_each,
 * mul, normalize, conj, inverse and to_mat4, and in float nlerp and
 * to_mat3 (the results are the same; the stores are ordered by a fence
 * before the call returns). Under AVX2 and AVX-512 every call returns
 * with the upper halves of the vector registers cleared (vzeroupper), so
 * the caller's SSE code after it runs at full speed.
 *
 * Thread safety: reentrant; the only shared state is the active kernel
 * table (dispatch.h), read once per call.
 */
#ifndef LIBQUAT_BATCH_H
#define LIBQUAT_BATCH_H

#include <stddef.h>

#include "libquat/euler.h"
#include "libquat/export.h"
#include "libquat/status.h"
#include "libquat/types.h"

LQ_BEGIN_DECLS

/* SoA views: one packed array of n numbers per component. */
typedef struct lq_vec3f_soa { float *x, *y, *z; } lq_vec3f_soa;
typedef struct lq_vec3d_soa { double *x, *y, *z; } lq_vec3d_soa;
typedef struct lq_vec3f_csoa { const float *x, *y, *z; } lq_vec3f_csoa;
typedef struct lq_vec3d_csoa { const double *x, *y, *z; } lq_vec3d_csoa;
typedef struct lq_quatf_soa { float *w, *x, *y, *z; } lq_quatf_soa;
typedef struct lq_quatd_soa { double *w, *x, *y, *z; } lq_quatd_soa;
typedef struct lq_quatf_csoa { const float *w, *x, *y, *z; } lq_quatf_csoa;
typedef struct lq_quatd_csoa { const double *w, *x, *y, *z; } lq_quatd_csoa;

/* Interpolation schemes for sampling a keyframe track. */
typedef enum lq_track_interp {
    LQ_TRACK_SLERP = 0, /* lq_quat?_slerp between neighbouring keys */
    LQ_TRACK_NLERP = 1, /* lq_quat?_nlerp between neighbouring keys */
    LQ_TRACK_SQUAD = 2  /* lq_quat?_squad with Shoemake's control points */
} lq_track_interp;

/* ---- rotating vectors ---------------------------------------------------- */

/* n vectors by one quaternion, by the matrix path: out[i] =
 * lq_mat3?_mul_vec3(lq_quat?_to_mat3(q), v[i]), bit for bit. The matrix is
 * made once per call; each vector then costs 9 multiplications and 6
 * additions instead of lq_quat?_rotate's 15 and 15 (Miller 2006, the
 * operation counts of rotating many vectors). For unit q the result is
 * the rotation of v[i] within 8 u of |v| (measured 6.1 u in float and
 * 5.1 u in double, where lq_quat?_rotate measures 6.4 u and 10.6 u; tests/
 * simd). As lq_quat?_to_mat3 scales by 2/|q|², a non-unit q
 * rotates by q/|q| (unlike lq_quat?_rotate), q and −q give the same
 * result bit for bit, a zero q copies the vectors (identity) and a
 * non-finite q gives NaN vectors. SIMD. */
LQ_API lq_status lq_batchf_rotate(lq_quatf q, const float *v, size_t v_stride, float *out, size_t out_stride,
                                  size_t n);
LQ_API lq_status lq_batchd_rotate(lq_quatd q, const double *v, size_t v_stride, double *out,
                                  size_t out_stride, size_t n);

/* out[i] = lq_quat?_rotate(q[i], v[i]). SIMD. */
LQ_API lq_status lq_batchf_rotate_each(const float *q, size_t q_stride, const float *v, size_t v_stride,
                                       float *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_rotate_each(const double *q, size_t q_stride, const double *v, size_t v_stride,
                                       double *out, size_t out_stride, size_t n);

/* SoA forms of the two above (rotate_soa by the matrix path too). SIMD. */
LQ_API lq_status lq_batchf_rotate_soa(lq_quatf q, lq_vec3f_csoa v, lq_vec3f_soa out, size_t n);
LQ_API lq_status lq_batchd_rotate_soa(lq_quatd q, lq_vec3d_csoa v, lq_vec3d_soa out, size_t n);
LQ_API lq_status lq_batchf_rotate_each_soa(lq_quatf_csoa q, lq_vec3f_csoa v, lq_vec3f_soa out, size_t n);
LQ_API lq_status lq_batchd_rotate_each_soa(lq_quatd_csoa q, lq_vec3d_csoa v, lq_vec3d_soa out, size_t n);

/* out[i] = lq_mat4?_transform_point(t, p[i]) (homogeneous divide unless
 * t is affine) and lq_mat4?_transform_dir(t, d[i]). SIMD (both). */
LQ_API lq_status lq_batchf_transform_points(lq_mat4f t, const float *p, size_t p_stride, float *out,
                                            size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_transform_points(lq_mat4d t, const double *p, size_t p_stride, double *out,
                                            size_t out_stride, size_t n);
LQ_API lq_status lq_batchf_transform_dirs(lq_mat4f t, const float *d, size_t d_stride, float *out,
                                          size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_transform_dirs(lq_mat4d t, const double *d, size_t d_stride, double *out,
                                          size_t out_stride, size_t n);

/* ---- algebra ------------------------------------------------------------- */

/* out[i] = lq_quat?_mul(a[i], b[i]) = a[i] ⊗ b[i] ("b[i], then a[i]").
 * out may be a or b exactly. SIMD (AoS and SoA). */
LQ_API lq_status lq_batchf_mul(const float *a, size_t a_stride, const float *b, size_t b_stride, float *out,
                               size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_mul(const double *a, size_t a_stride, const double *b, size_t b_stride,
                               double *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchf_mul_soa(lq_quatf_csoa a, lq_quatf_csoa b, lq_quatf_soa out, size_t n);
LQ_API lq_status lq_batchd_mul_soa(lq_quatd_csoa a, lq_quatd_csoa b, lq_quatd_soa out, size_t n);

/* out[i] = lq_quat?_conj(q[i]), lq_quat?_inverse(q[i]) (zero → zero
 * quaternion), lq_quat?_normalize(q[i]) (zero → identity, NaN/Inf → NaN).
 * SIMD (all three). */
LQ_API lq_status lq_batchf_conj(const float *q, size_t q_stride, float *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_conj(const double *q, size_t q_stride, double *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchf_inverse(const float *q, size_t q_stride, float *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_inverse(const double *q, size_t q_stride, double *out, size_t out_stride,
                                   size_t n);
LQ_API lq_status lq_batchf_normalize(const float *q, size_t q_stride, float *out, size_t out_stride,
                                     size_t n);
LQ_API lq_status lq_batchd_normalize(const double *q, size_t q_stride, double *out, size_t out_stride,
                                     size_t n);

/* ---- interpolation ------------------------------------------------------- */

/* out[i] = lq_quat?_slerp(a[i], b[i], t[i]) and lq_quat?_nlerp(...):
 * shortest path, every guard of the scalar functions in every lane.
 * nlerp: SIMD (its hemisphere test rounds the dot product as the scalar
 * core does, so a·b near 0 picks the same sign).
 * slerp: SIMD, with polynomial atan, sin and cos in place of libm's (for
 * blocks whose t all lie in [0, 1], power series of the arc's two
 * coefficients in the cosine of the half angle instead), so not
 * bit-identical: each component is within 4ε·(1 + 2|t − ½|) of the
 * scalar function's (ε = FLT_EPSILON or DBL_EPSILON; measured maximum
 * 2ε·(1 + 2|t − ½|), 1.6ε in float and 1.8ε in double where the ISA
 * has fused multiply-add). The guards are the scalar function's, rounded as
 * it rounds them: the same hemisphere choice, t exactly 0 or 1 returns its
 * result bit for bit, and lanes with zero, subnormal, huge or non-finite
 * input, a == b to within rounding, or |t − ½|·angle above 8192 take the
 * scalar function itself (bit-identical). LQ_ISA_SCALAR: the same kernel
 * one element wide, within the same bound (measured maximum as without
 * fused multiply-add: 1.95ε float, 1.92ε double). */
LQ_API lq_status lq_batchf_slerp(const float *a, size_t a_stride, const float *b, size_t b_stride,
                                 const float *t, float *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_slerp(const double *a, size_t a_stride, const double *b, size_t b_stride,
                                 const double *t, double *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchf_nlerp(const float *a, size_t a_stride, const float *b, size_t b_stride,
                                 const float *t, float *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_nlerp(const double *a, size_t a_stride, const double *b, size_t b_stride,
                                 const double *t, double *out, size_t out_stride, size_t n);

/*
 * Sample one keyframe track at n times. Keys: n_keys quaternions (packed,
 * w x y z) at strictly increasing, finite key_times. A time t in
 * [key_times[k], key_times[k+1]) is mapped to u = (t − key_times[k]) /
 * (key_times[k+1] − key_times[k]) on segment k and evaluated with
 *   LQ_TRACK_SLERP  lq_quat?_slerp(keys[k], keys[k+1], u)
 *   LQ_TRACK_NLERP  lq_quat?_nlerp(keys[k], keys[k+1], u)
 *   LQ_TRACK_SQUAD  lq_quat?_squad(keys[k], s[k], s[k+1], keys[k+1], u),
 *                   s[j] = lq_quat?_squad_control(keys[j−1], keys[j],
 *                   keys[j+1]) with the end key standing in for the
 *                   missing neighbour at either end.
 * Times before the first key give segment 0 at u = 0 (the first key, as
 * the scheme returns it); times at or after the last key give the last
 * segment at u = 1. One key: every time gives that key normalised
 * (lq_quat?_normalize). A NaN time gives NaN in all four components.
 * Squad keeps signs (as the scalar function): make the keys continuous
 * first (lq_batch?_make_continuous). Errors besides the common ones:
 * n_keys == 0 with n > 0, key times not strictly increasing or not
 * finite, or a bad method → LQ_ERR_BAD_ARGUMENT.
 * SIMD: segment and u are found per sample exactly as above, then the
 * samples are interpolated in blocks with the batch kernels: NLERP bit
 * for bit; SLERP within lq_batch?_slerp's bound (8ε per component at
 * most); SQUAD, three nested slerps, within 24ε per component (measured
 * maximum 1ε). At u = 0 or 1 (a key time, or outside the track) every
 * scheme returns the key as the scalar function does, bit for bit.
 * LQ_ISA_SCALAR: the same kernels one element wide, within the same bounds.
 */
LQ_API lq_status lq_batchf_sample_track(const float *key_times, const float *keys, size_t n_keys,
                                        lq_track_interp method, const float *times, float *out,
                                        size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_sample_track(const double *key_times, const double *keys, size_t n_keys,
                                        lq_track_interp method, const double *times, double *out,
                                        size_t out_stride, size_t n);

/* ---- conversions --------------------------------------------------------- */

/* out[i] = lq_quat?_to_mat3(q[i]) (9 numbers, row-major; zero q → I,
 * NaN/Inf q → all NaN) and lq_quat?_to_mat4(q[i]) (16 numbers).
 * SIMD (both). */
LQ_API lq_status lq_batchf_to_mat3(const float *q, size_t q_stride, float *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_to_mat3(const double *q, size_t q_stride, double *out, size_t out_stride,
                                   size_t n);
LQ_API lq_status lq_batchf_to_mat4(const float *q, size_t q_stride, float *out, size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_to_mat4(const double *q, size_t q_stride, double *out, size_t out_stride,
                                   size_t n);

/* out[i] = lq_mat3?_to_quat(m[i]) (Shepperd, w >= 0; m is 9 numbers
 * row-major). SIMD (Shepperd's pivot chosen per lane). */
LQ_API lq_status lq_batchf_mat3_to_quat(const float *m, size_t m_stride, float *out, size_t out_stride,
                                        size_t n);
LQ_API lq_status lq_batchd_mat3_to_quat(const double *m, size_t m_stride, double *out, size_t out_stride,
                                        size_t n);

/* out[i] = lq_quat?_from_euler(angles[i], conv). An invalid conv returns
 * LQ_ERR_BAD_CONVENTION and writes nothing (the scalar function would
 * write NaN). SIMD, with polynomial sin and cos of the half angles in
 * place of libm's, so not bit-identical: each component within 4ε of the
 * scalar function's result q (measured maximum 2ε), or of −q where
 * |q.w| <= 4ε (the canonical sign w >= 0 is then decided by rounding; both
 * are the same rotation). Non-finite angles and angles beyond ±16384 take
 * the scalar function (bit-identical: NaN for non-finite). LQ_ISA_SCALAR:
 * the scalar function, bit for bit. A non-finite angle may set errno
 * (it reaches libm's sin and cos, which return NaN for it). */
LQ_API lq_status lq_batchf_from_euler(const float *angles, size_t angles_stride, lq_euler conv, float *out,
                                      size_t out_stride, size_t n);
LQ_API lq_status lq_batchd_from_euler(const double *angles, size_t angles_stride, lq_euler conv,
                                      double *out, size_t out_stride, size_t n);

/* lq_quat?_to_euler(q[i], conv, angles[i], &gimbal_lock[i]) for every i
 * (gimbal_lock may be NULL: no flags written). Every element is written
 * as the scalar function writes it. Returns LQ_ERR_BAD_CONVENTION (nothing
 * written) for an invalid conv; otherwise the status of the lowest-index
 * element that failed (LQ_ERR_NOT_FINITE or LQ_ERR_ZERO_NORM), or LQ_OK
 * when none did. gimbal_lock must not overlap the other arrays.
 * SIMD, with a polynomial atan2 and a square root in place of libm's
 * atan2 and hypot: flags and statuses are the scalar function's exactly
 * (lanes within 64ε of a gimbal-lock threshold, non-finite, or with |q|
 * outside [0.55, 1.8] take the scalar function), each angle within
 * 8ε·π of the scalar function's modulo 2π (measured maximum 2.6ε·π; an
 * angle at ±π may come out as the other end of (−π, π]).
 * LQ_ISA_SCALAR: the same kernel one element wide, within the same bound. */
LQ_API lq_status lq_batchf_to_euler(const float *q, size_t q_stride, lq_euler conv, float *angles,
                                    size_t angles_stride, int *gimbal_lock, size_t n);
LQ_API lq_status lq_batchd_to_euler(const double *q, size_t q_stride, lq_euler conv, double *angles,
                                    size_t angles_stride, int *gimbal_lock, size_t n);

/* ---- comparing and sequences -------------------------------------------- */

/* out[i] = lq_quat?_angular_distance(a[i], b[i]) in [0, π] (out packed).
 * Double: SIMD, with a polynomial atan for libm's atan2, so not
 * bit-identical: within 4ε·out[i] of the scalar function's result
 * (relative; measured maximum 2ε), small angles included; zero,
 * subnormal, huge or non-finite input takes the scalar function
 * (bit-identical). Float: the scalar function computes in double, and so
 * does the SIMD kernel (inputs widened, the double kernel, results
 * rounded): the scalar result or one float ulp from it.
 * LQ_ISA_SCALAR: the same kernels one element wide, within the same bounds. */
LQ_API lq_status lq_batchf_angular_distance(const float *a, size_t a_stride, const float *b,
                                            size_t b_stride, float *out, size_t n);
LQ_API lq_status lq_batchd_angular_distance(const double *a, size_t a_stride, const double *b,
                                            size_t b_stride, double *out, size_t n);

/* In place, as lq_quat?_make_continuous: q[i] is negated when
 * q[i] · q[i−1] < 0 (q[i−1] already processed); q[0] is left alone.
 * SIMD (the dot products lane-wise, the sign decisions a scan). */
LQ_API lq_status lq_batchf_make_continuous(float *q, size_t q_stride, size_t n);
LQ_API lq_status lq_batchd_make_continuous(double *q, size_t q_stride, size_t n);

LQ_END_DECLS

#endif /* LIBQUAT_BATCH_H */
