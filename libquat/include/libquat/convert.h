/*
 * libquat/convert.h — conversions between quaternions, axis–angle,
 * rotation vectors and matrices; adapters for foreign layouts.
 *
 * STORAGE ORDER w, x, y, z. Matrices row-major, acting on column vectors.
 * Conversions with no natural sign (matrix → quaternion) return w >= 0.
 */
#ifndef LIBQUAT_CONVERT_H
#define LIBQUAT_CONVERT_H

#include "libquat/export.h"
#include "libquat/status.h"
#include "libquat/types.h"

LQ_BEGIN_DECLS

/* ---- axis–angle and rotation vectors ------------------------------------ */

/*
 * q = (cos θ/2, n sin θ/2) with n = axis/|axis| (paper §3.2). The axis need
 * not be unit length. Any angle is accepted (θ and θ + 4π give the same q;
 * θ and θ + 2π give q and −q). Zero axis (or one shorter than the
 * smallest normal number): the identity. Huge axes (1e30) are fine. NaN or
 * infinite axis or angle: NaN in all four components. Result is unit
 * within 1 ulp per component.
 * Accuracy (float, measured): 4 u.
 */
LQ_API lq_quatf lq_quatf_from_axis_angle(lq_vec3f axis, float angle);
LQ_API lq_quatd lq_quatd_from_axis_angle(lq_vec3d axis, double angle);

/* As above; returns LQ_ERR_ZERO_NORM (identity written) for a zero axis,
 * LQ_ERR_NOT_FINITE (NaN written) for a non-finite input,
 * LQ_ERR_NULL_POINTER when out is NULL. */
LQ_API lq_status lq_quatf_from_axis_angle_checked(lq_vec3f axis, float angle, lq_quatf *out);
LQ_API lq_status lq_quatd_from_axis_angle_checked(lq_vec3d axis, double angle, lq_quatd *out);

/*
 * The axis (unit) and angle θ in [0, π] of q/|q|, taking the sign of q
 * into account so that the pair rotates like q (θ via atan2, accurate at
 * 0 and at π). Degenerate input: for the identity (θ = 0, or |v| below the
 * smallest normal number) and for the zero quaternion the axis is
 * (1, 0, 0) and θ = 0. NaN or infinite q: NaN axis and angle. Either
 * output pointer may be NULL.
 * Accuracy (float, measured): axis 3 u, angle 3 ulp.
 */
LQ_API void lq_quatf_to_axis_angle(lq_quatf q, lq_vec3f *axis, float *angle);
LQ_API void lq_quatd_to_axis_angle(lq_quatd q, lq_vec3d *axis, double *angle);

/* The rotation vector r = θ n (SciPy's from_rotvec): exp of the pure
 * quaternion r/2. r = 0 gives the identity; accurate for small |r| (a
 * series below |r| = 0.01, full relative precision down to subnormals).
 * NaN or infinite r, or a finite r whose length overflows (beyond the
 * largest finite number): NaN.
 * Accuracy (float, measured): 4 u. */
LQ_API lq_quatf lq_quatf_from_rotvec(lq_vec3f r);
LQ_API lq_quatd lq_quatd_from_rotvec(lq_vec3d r);

/* The rotation vector θ n of q/|q| with θ in [0, π] (the shortest, as
 * SciPy's as_rotvec). Identity and zero quaternion give (0, 0, 0); a
 * subnormal vector part gives 2 v/|w|; NaN or infinite q gives NaN.
 * Accuracy (float, measured): 4.5 u of |r|. */
LQ_API lq_vec3f lq_quatf_to_rotvec(lq_quatf q);
LQ_API lq_vec3d lq_quatd_to_rotvec(lq_quatd q);

/* ---- quaternion → matrix ---------------------------------------------- */

/*
 * The rotation matrix R with R v = q v q̄ / |q|² — scaled by 2/|q|², so
 * that any non-zero q (unit or not, including huge and subnormal ones,
 * which are rescaled by their largest component first) gives an
 * orthonormal matrix. Zero q gives the identity matrix; NaN or infinite q
 * gives an all-NaN matrix. q and −q give the same matrix.
 * Accuracy (float, measured): entries within 9 u (unit q), 11 u (any q).
 */
LQ_API lq_mat3f lq_quatf_to_mat3(lq_quatf q);
LQ_API lq_mat3d lq_quatd_to_mat3(lq_quatd q);

/* [R 0; 0ᵀ 1] with R as lq_quat?_to_mat3. */
LQ_API lq_mat4f lq_quatf_to_mat4(lq_quatf q);
LQ_API lq_mat4d lq_quatd_to_mat4(lq_quatd q);

/* ---- matrix → quaternion ---------------------------------------------- */

/*
 * The unit quaternion of a rotation matrix by Shepperd's method (Shepperd
 * 1978, "Quaternion from rotation matrix"): of the four candidates
 * 4w², 4x², 4y², 4z² built from the trace and the diagonal, the largest
 * is square-rooted and the other three components come from off-diagonal
 * sums divided by it — well conditioned for every rotation including
 * those near 180°. The result is renormalised and has w >= 0 (when w = 0
 * the first non-zero of x, y, z is made positive).
 * The matrix is expected to be a rotation; for other matrices the result
 * is the quaternion of some nearby rotation, with no guarantee of which —
 * use lq_mat3?_to_quat_orthonormalize for noisy input or
 * lq_mat3?_to_quat_checked to reject it. The zero matrix gives the
 * identity. NaN or infinite input gives NaN in all four components.
 * Accuracy (float, measured, also within 1e-6 rad of 180°): 3.5 u.
 */
LQ_API lq_quatf lq_mat3f_to_quat(lq_mat3f m);
LQ_API lq_quatd lq_mat3d_to_quat(lq_mat3d m);

/*
 * The quaternion of the rotation closest to m in the Frobenius norm (the
 * orthogonal polar factor of m), for matrices that are not quite rotations
 * (accumulated round-off, scaled or sheared input). Computed as the
 * dominant eigenvector of Bar-Itzhack's symmetric 4×4 matrix K(m)
 * (Bar-Itzhack 2000, "New method for extracting the quaternion from a
 * rotation matrix"), which is exactly the closest-rotation quaternion,
 * w >= 0. For det(m) <= 0 there is no nearby rotation: the result is the
 * eigenvector anyway (the closest proper rotation) and
 * lq_mat3?_to_quat_checked reports LQ_ERR_NOT_ROTATION.
 * Zero matrix gives the identity; NaN or infinite input gives NaN. The
 * eigenproblem is solved in double (cyclic Jacobi) for both precisions
 * and is scale-free (1e300·R and 1e-300·R give R's quaternion); measured
 * agreement with the polar factor: within 64 ulp of the working precision
 * for noisy (1e-3), scaled (0.1–10) and sheared (0.2) rotations.
 */
LQ_API lq_quatf lq_mat3f_to_quat_orthonormalize(lq_mat3f m);
LQ_API lq_quatd lq_mat3d_to_quat_orthonormalize(lq_mat3d m);

/*
 * As lq_mat3?_to_quat, also checking that m is a rotation: returns
 * LQ_ERR_NOT_FINITE for NaN/infinity, LQ_ERR_NOT_ROTATION when
 * max|MᵀM − I| > tol or det(M) <= 0 (reflections, scalings, shears,
 * zero matrix), LQ_ERR_NULL_POINTER when out is NULL, else LQ_OK. A
 * result is written in every non-NULL case: for LQ_OK the lq_mat3?_to_quat
 * (Shepperd) quaternion, for LQ_ERR_NOT_ROTATION the best-effort
 * lq_mat3?_to_quat_orthonormalize one (identity for the zero matrix), for
 * LQ_ERR_NOT_FINITE NaN. A tol <= 0 or NaN selects the default 1e-4
 * (float) or 1e-9 (double).
 */
LQ_API lq_status lq_mat3f_to_quat_checked(lq_mat3f m, float tol, lq_quatf *out);
LQ_API lq_status lq_mat3d_to_quat_checked(lq_mat3d m, double tol, lq_quatd *out);

/* Quaternion of the upper-left 3×3 block of a 4×4 matrix (lq_mat3?_to_quat). */
LQ_API lq_quatf lq_mat4f_to_quat(lq_mat4f m);
LQ_API lq_quatd lq_mat4d_to_quat(lq_mat4d m);

/* ---- from two vectors -------------------------------------------------- */

/*
 * The shortest-arc rotation q with q (u/|u|) q̄ = v/|v|. Robust near
 * parallel (returns the identity-close result, no NaN) and near
 * antiparallel: the axis u × v is computed as u × (v − u) near parallel
 * and u × (v + u) near antiparallel, and the half angle from |u + v| and
 * |v − u|, so both limits keep full relative accuracy (1e-7 rad from
 * antiparallel in float gives the right axis). For exactly antiparallel
 * input the result is the 180° rotation about u × e, e the coordinate axis
 * of u's smallest component (ties: x before y before z) — chosen from u
 * alone, deterministic, not a fixed world axis; e.g. u = x gives
 * (0, 0, 0, 1). Exactly parallel gives the identity. Zero u or v (or
 * shorter than the smallest normal number) gives the identity; NaN or
 * infinite input gives NaN. Result w >= 0.
 * Accuracy (float, measured, angle ≤ 170°): 12 u; grows like 1/cos(θ/2)
 * towards antiparallel, where the axis is undefined.
 */
LQ_API lq_quatf lq_quatf_from_two_vectors(lq_vec3f u, lq_vec3f v);
LQ_API lq_quatd lq_quatd_from_two_vectors(lq_vec3d u, lq_vec3d v);

/* ---- adapters for foreign layouts -------------------------------------- */

/* From/to an array in x, y, z, w order (Eigen coeffs(), GLM, cglm, ROS,
 * SciPy as_quat()). */
LQ_API lq_quatf lq_quatf_load_xyzw(const float xyzw[4]);
LQ_API lq_quatd lq_quatd_load_xyzw(const double xyzw[4]);
LQ_API void lq_quatf_store_xyzw(lq_quatf q, float xyzw[4]);
LQ_API void lq_quatd_store_xyzw(lq_quatd q, double xyzw[4]);

/* From/to an array in libquat's own w, x, y, z order. */
LQ_API lq_quatf lq_quatf_load_wxyz(const float wxyz[4]);
LQ_API lq_quatd lq_quatd_load_wxyz(const double wxyz[4]);
LQ_API void lq_quatf_store_wxyz(lq_quatf q, float wxyz[4]);
LQ_API void lq_quatd_store_wxyz(lq_quatd q, double wxyz[4]);

/*
 * JPL quaternions (Trawny & Roumeliotis 2005; scalar last, i j = −k,
 * passive: C(q̄_JPL) maps global to local coordinates). A JPL quaternion
 * (x, y, z, w) with matrix C corresponds to the Hamilton quaternion
 * (w, −x, −y, −z) whose active matrix is the same C, and JPL products map
 * to Hamilton products in the same order:
 *   from_jpl(p ⊗_JPL q) = from_jpl(p) ⊗ from_jpl(q).
 */
LQ_API lq_quatf lq_quatf_from_jpl(const float jpl_xyzw[4]);
LQ_API lq_quatd lq_quatd_from_jpl(const double jpl_xyzw[4]);
LQ_API void lq_quatf_to_jpl(lq_quatf q, float jpl_xyzw[4]);
LQ_API void lq_quatd_to_jpl(lq_quatd q, double jpl_xyzw[4]);

/* From/to 9 or 16 numbers in column-major order (OpenGL, GLM, Eigen's
 * default): a[col * n + row]. */
LQ_API lq_mat3f lq_mat3f_from_colmajor(const float a[9]);
LQ_API lq_mat3d lq_mat3d_from_colmajor(const double a[9]);
LQ_API void lq_mat3f_to_colmajor(lq_mat3f m, float a[9]);
LQ_API void lq_mat3d_to_colmajor(lq_mat3d m, double a[9]);
LQ_API lq_mat4f lq_mat4f_from_colmajor(const float a[16]);
LQ_API lq_mat4d lq_mat4d_from_colmajor(const double a[16]);
LQ_API void lq_mat4f_to_colmajor(lq_mat4f m, float a[16]);
LQ_API void lq_mat4d_to_colmajor(lq_mat4d m, double a[16]);

/* From/to 9 or 16 numbers in row-major order (a[row * n + col]). */
LQ_API lq_mat3f lq_mat3f_from_rowmajor(const float a[9]);
LQ_API lq_mat3d lq_mat3d_from_rowmajor(const double a[9]);
LQ_API void lq_mat3f_to_rowmajor(lq_mat3f m, float a[9]);
LQ_API void lq_mat3d_to_rowmajor(lq_mat3d m, double a[9]);
LQ_API lq_mat4f lq_mat4f_from_rowmajor(const float a[16]);
LQ_API lq_mat4d lq_mat4d_from_rowmajor(const double a[16]);
LQ_API void lq_mat4f_to_rowmajor(lq_mat4f m, float a[16]);
LQ_API void lq_mat4d_to_rowmajor(lq_mat4d m, double a[16]);

/* Precision changes (round to nearest / exact widening). */
LQ_API lq_quatf lq_quatd_to_quatf(lq_quatd q);
LQ_API lq_quatd lq_quatf_to_quatd(lq_quatf q);

LQ_END_DECLS

#endif /* LIBQUAT_CONVERT_H */
