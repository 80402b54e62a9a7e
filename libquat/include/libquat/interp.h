/*
 * libquat/interp.h — interpolation and the quaternion exponential
 * (Miller 2006 §4; Shoemake 1985, "Animating rotation with quaternion
 * curves"), decomposition and averaging of rotations.
 *
 * STORAGE ORDER w, x, y, z. Inputs of the interpolators are expected to be
 * unit quaternions; each function says what it does otherwise.
 */
#ifndef LIBQUAT_INTERP_H
#define LIBQUAT_INTERP_H

#include "libquat/export.h"
#include "libquat/status.h"
#include "libquat/types.h"

LQ_BEGIN_DECLS

/* ---- exp, log, pow ----------------------------------------------------- */

/*
 * exp(q) = e^w (cos|v|, v sin|v| / |v|) for any quaternion q = (w, v).
 * exp of the zero pure quaternion is the identity (1, 0, 0, 0); small |v|
 * (|v|⁴ < ε) uses the series 1 − |v|²/6 of sin|v|/|v|, so the result is
 * exact to rounding near 0. Overflow of e^w gives infinite components but
 * keeps zero components zero (exp((1000, 0, 0, 0)) = (inf, 0, 0, 0));
 * NaN or infinite v gives NaN, and so does a finite v whose length is
 * beyond the largest finite number (its angle is not representable).
 * Accuracy (float, measured): 5 u for |v| ≤ π/2, 14 u up to 2π (absolute
 * in the angle: float |v| is rounded before sin/cos).
 */
LQ_API lq_quatf lq_quatf_exp(lq_quatf q);
LQ_API lq_quatd lq_quatd_exp(lq_quatd q);

/*
 * log(q) = (ln|q|, v/|v| · atan2(|v|, w)) — the principal logarithm, whose
 * vector part has length in [0, π]. For unit q the result is the pure
 * quaternion (0, n θ/2) (w = ln|q|, zero to rounding). Degenerate input:
 * v = 0 with w > 0 gives (ln w, 0, 0, 0); v = 0 with w < 0 (the rotation
 * by 2π, q = −1) gives (ln|w|, π, 0, 0) — the axis is undefined there and
 * x is chosen; zero q gives (−inf, 0, 0, 0). A subnormal v keeps its
 * digits (log((1, v)) = (0, v) exactly). NaN input gives NaN in w (and in
 * the vector part when v holds the NaN).
 * Accuracy (float, measured): w part 3.5 u absolute, vector part 7 u of
 * its length.
 */
LQ_API lq_quatf lq_quatf_log(lq_quatf q);
LQ_API lq_quatd lq_quatd_log(lq_quatd q);

/*
 * q^t = exp(t log q) for unit q (the rotation by t·θ about the same axis,
 * following q's own sign: pow(−q, t) is not pow(q, t) for non-integer t).
 * It equals slerp(1, q, t) for q.w >= 0 and slerp_long(1, q, t) otherwise
 * (measured: within 9 ε on S³ for t in [−1, 2]).
 * t = 0 gives the identity exactly for every q (NaN and zero included, as
 * C's pow(x, 0) = 1); t = 1 gives q bit for bit. Non-unit q: |q|^t times
 * the unit result; zero q gives the zero quaternion for t > 0 and
 * (inf, 0, 0, 0) for t < 0. q = −1 turns about x (see log). NaN q or t
 * (t ≠ 0) gives NaN.
 * Accuracy (float, measured): 12 u for |t| ≤ 1, 30 u for |t| ≤ 2.
 */
LQ_API lq_quatf lq_quatf_pow(lq_quatf q, float t);
LQ_API lq_quatd lq_quatd_pow(lq_quatd q, double t);

/* ---- slerp and friends ------------------------------------------------- */

/*
 * Spherical linear interpolation along the SHORTER arc from a to b:
 * b is negated first when a·b < 0. Constant angular speed in t.
 * Exact endpoints: t = 0 returns a and t = 1 returns b (or −b when b was
 * flipped) bit for bit. t outside [0, 1] extrapolates along the same great
 * circle, however small the angle. Never NaN for finite input: identical
 * inputs, opposite signs (a, −a), nearly identical and nearly opposite
 * inputs, a·b rounding above 1, all give a unit result. (The one limit:
 * when the phase (t − ½)·Ω overflows, which needs |t| > 1e38 in float or
 * 1e307 in double, the result is NaN.)
 * Method: the angle is Ω = 2·atan2(|b − a|, |a + b|) (never acos(a·b)),
 * and the arc is evaluated about the midpoint, r = cos((t − ½)Ω) m +
 * sin((t − ½)Ω) n with m ∝ a + b and n ∝ b − a made orthonormal — equal to
 * Shoemake's formula but with no division by sin Ω, so there is no
 * small-angle threshold at all (b = a exactly is the only special case:
 * the result is a). The flipped b is used throughout and the result is
 * renormalised.
 * Accuracy (measured over random, nearly identical, nearly −a and nearly
 * 180°-apart pairs, t in [−1, 2], float and double alike): | |r| − 1 |
 * <= 1.2 ε, and the angle on S³ from a to r is |t|·Ω within 4.6 ε
 * (absolute; the rotation angle, 2|t|Ω, within twice that).
 * Non-unit inputs: a and b are used as given when |q|² is within 4ε of 1
 * (so unit input keeps its bits at the endpoints), otherwise replaced by
 * q/|q| first — the endpoints are then a/|a| and ±b/|b|; zero input is
 * treated as the identity. NaN input, or t NaN or infinite, gives NaN —
 * except at t = 0 and t = 1 exactly, which return that endpoint whatever
 * the other input holds (NaN included, as C's pow(x, 0) = 1).
 * Accuracy (float vs double, measured): 4.5 u.
 */
LQ_API lq_quatf lq_quatf_slerp(lq_quatf a, lq_quatf b, float t);
LQ_API lq_quatd lq_quatd_slerp(lq_quatd a, lq_quatd b, double t);

/*
 * The paper's plain slerp formula, keeping the sign of b: when a·b < 0 the
 * path is the LONGER arc (more than 180° of rotation). Same method, guards,
 * non-unit handling and endpoint guarantees as lq_quat?_slerp (measured:
 * | |r| − 1 | <= 1.2 ε, angle from a within 2.3 ε of t·Ω for t in [0, 1]).
 * Near a = −b the path is ill-conditioned (the great circle is only as
 * well determined as a + b), but the result is still unit at the right
 * distance from a. For a = −b, or any negative multiple, the arc is not
 * defined (every great circle through a and −a has the same length): the
 * result turns about the x axis of a's frame,
 * slerp_long(a, −a, t) = a ⊗ (cos πt, sin πt, 0, 0), t = 1 still giving b.
 */
LQ_API lq_quatf lq_quatf_slerp_long(lq_quatf a, lq_quatf b, float t);
LQ_API lq_quatd lq_quatd_slerp_long(lq_quatd a, lq_quatd b, double t);

/*
 * Normalised linear interpolation on the shorter arc: normalize((1−t)a +
 * t b'), with b' = ±b as in slerp. Same path as slerp (for unit input the
 * result is measured within 1.6 ε of slerp's great circle), non-constant
 * speed, cheaper. Exact endpoints (t = 0 → a/|a|, t = 1 → b'/|b'|, both
 * by lq_quat?_normalize). If the blend passes through zero (only possible
 * for t outside [0, 1]) the result is the identity. NaN input gives NaN,
 * except at t = 0 and t = 1, which depend only on that endpoint (as slerp).
 * Accuracy (float vs double, measured): 3.5 u.
 */
LQ_API lq_quatf lq_quatf_nlerp(lq_quatf a, lq_quatf b, float t);
LQ_API lq_quatd lq_quatd_nlerp(lq_quatd a, lq_quatd b, double t);

/*
 * Shoemake's inner control point for squad at key q_i with neighbours
 * q_{i−1} and q_{i+1}:
 *   s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1})) / 4).
 * The three keys are normalised (a zero key counts as the identity) and
 * the neighbours brought into q_i's hemisphere first; the logs' real parts
 * (rounding noise for unit keys) are dropped, so s is unit. At the ends of
 * a track pass the end key itself as the missing neighbour (s = q to
 * rounding). Keys evenly spaced on one great circle give s = q. NaN in
 * any key gives NaN.
 */
LQ_API lq_quatf lq_quatf_squad_control(lq_quatf prev, lq_quatf q, lq_quatf next);
LQ_API lq_quatd lq_quatd_squad_control(lq_quatd prev, lq_quatd q, lq_quatd next);

/*
 * Spherical quadrangle interpolation between keys q1 and q2 with control
 * points s1, s2 (from lq_quat?_squad_control):
 *   squad = slerp_long(slerp_long(q1, q2, t), slerp_long(s1, s2, t), 2t(1−t)).
 * C¹-continuous across keys (for keys at evenly spaced times); t = 0
 * gives q1 and t = 1 gives q2 bit for bit; with s1 = q1 and s2 = q2 it is
 * slerp_long(q1, q2, t). The inner slerps keep signs (Shoemake's definition); keys should
 * be made continuous first (lq_quat?_make_continuous).
 */
LQ_API lq_quatf lq_quatf_squad(lq_quatf q1, lq_quatf s1, lq_quatf s2, lq_quatf q2, float t);
LQ_API lq_quatd lq_quatd_squad(lq_quatd q1, lq_quatd s1, lq_quatd s2, lq_quatd q2, double t);

/* ---- decomposition and averaging -------------------------------------- */

/*
 * Swing–twist decomposition of unit q about `axis`: q = swing ⊗ twist,
 * where twist is a rotation about axis and swing a rotation about an axis
 * perpendicular to it. twist is the normalised projection of q onto
 * span{1, axis}; when that projection vanishes (q is a 180° swing) twist
 * is the identity and swing = q. Zero axis (or one shorter than the
 * smallest normal number): twist = identity, swing = q. axis need not be
 * unit. twist has w >= 0 (the sign of q goes to swing) and is unit; swing
 * = q ⊗ twist̄, so a non-unit q leaves its length in swing, and zero q
 * gives twist = identity, swing = 0. NaN or infinite q or axis gives NaN
 * in both. Either output pointer may be NULL.
 * Tested bounds: swing ⊗ twist within 8 ε of q; twist's axis parallel and
 * swing's perpendicular to axis within 8 ε.
 */
LQ_API void lq_quatf_swing_twist(lq_quatf q, lq_vec3f axis, lq_quatf *swing, lq_quatf *twist);
LQ_API void lq_quatd_swing_twist(lq_quatd q, lq_vec3d axis, lq_quatd *swing, lq_quatd *twist);

/*
 * Weighted mean rotation of n quaternions (Markley, Cheng, Crassidis &
 * Oshman 2007, "Averaging quaternions"): the unit eigenvector of the
 * largest eigenvalue of M = Σ w_i q_i q_iᵀ, which maximises Σ w_i (q·q_i)²
 * — sign-blind, so q_i and −q_i count alike. Quaternions need not be unit
 * (each is normalised). weights may be NULL (all 1). The eigenproblem is
 * solved in double by Jacobi rotations. Result w >= 0.
 * Weights are divided by the largest one, so huge weights do not overflow.
 * Returns LQ_OK; LQ_ERR_NULL_POINTER (out NULL: nothing written; q NULL
 * with n > 0: identity written); LQ_ERR_BAD_ARGUMENT for n = 0, a
 * negative weight or all weights zero (identity written);
 * LQ_ERR_NOT_FINITE (NaN written) for a NaN or infinite quaternion
 * component or weight — this outranks the other input errors;
 * LQ_ERR_ZERO_NORM (identity written) for a zero quaternion with a
 * positive weight (with weight 0 it is ignored); LQ_ERR_NO_CONVERGENCE if
 * the Jacobi sweeps did not converge (best estimate written; not seen in
 * testing). When the largest eigenvalue is not unique (e.g. two rotations
 * 180° apart with equal weights) the mean is not unique: some unit
 * quaternion of the top eigenspace is returned and the status is still
 * LQ_OK. For two inputs with equal weights the mean is their slerp
 * midpoint (up to sign).
 */
LQ_API lq_status lq_quatf_mean(const lq_quatf *q, const float *weights, size_t n, lq_quatf *out);
LQ_API lq_status lq_quatd_mean(const lq_quatd *q, const double *weights, size_t n, lq_quatd *out);

LQ_END_DECLS

#endif /* LIBQUAT_INTERP_H */
