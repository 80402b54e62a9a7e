/*
 * euler.inc — body of the Euler-angle conversions (euler.h), compiled once
 * per precision by euler.c. See real.h for the macro names.
 *
 * Notation: an extrinsic sequence (i, j, k) with angles (e0, e1, e2) is
 * the rotation q_k(e2) ⊗ q_j(e1) ⊗ q_i(e0) (first e0 about world axis i).
 * An intrinsic sequence (i, j, k) with angles (a0, a1, a2) is
 * q_i(a0) ⊗ q_j(a1) ⊗ q_k(a2), i.e. the extrinsic sequence (k, j, i)
 * with angles (a2, a1, a0); the extraction below is written for the
 * extrinsic form only.
 */

#include "helpers.inc"

#if R_IS_FLOAT
static const R LOCAL(gimbal_tol) = LQ_EULER_GIMBAL_TOL_F;
#else
static const R LOCAL(gimbal_tol) = LQ_EULER_GIMBAL_TOL_D;
#endif

/* ---- to rotations ----------------------------------------------------- */

/*
 * q_i(e0) ⊗ q_j(e1) ⊗ q_m(e2), with q_a(e) = (cos(e/2), sin(e/2) e_a),
 * i ≠ j (consecutive Euler axes differ), and m the third axis k
 * (Tait–Bryan) or m = i (proper). This is lq_quat?_mul twice with the
 * zero products left out: in t = q_i ⊗ q_j every component has one
 * non-zero product, in t ⊗ q_m two, and adding or subtracting an exact
 * zero changes no non-zero sum and no rounding, so the result equals the
 * two general products bit for bit in every non-zero component (a zero
 * may differ in sign; the canonical sign step makes every zero +0). The
 * vector parts are written along (e_i, e_j, e_k); σ = ±1 is the sign of
 * e_k in e_i × e_j (a multiply by σ is exact).
 */
static inline R LOCAL(axis_sigma)(const int ax[3])
{
    return (ax[1] - ax[0] + 3) % 3 == 1 ? RC(1.0) : RC(-1.0);
}

/* The product with its vector part along (e_i, e_j, e_k) in (x, y, z)
 * (not yet placed on the coordinate axes); proper: m = i. σ is applied
 * to the first two factors, before the third sine-cosine pair is needed:
 * σ·(a·b) = (σ·a)·b exactly, as rounding to nearest is symmetric, and
 * that keeps a multiply off the path from the last pair to the result. */
static inline Q LOCAL(axis_product3_ijk)(R sigma, int proper, const R e[3])
{
    const R h0 = RC(0.5) * e[0], h1 = RC(0.5) * e[1], h2 = RC(0.5) * e[2];
    const R c1 = RCOS(h0), s1 = RSIN(h0), c2 = RCOS(h1), s2 = RSIN(h1);
    /* t = (c1 c2, s1 c2 e_i + c1 s2 e_j + σ s1 s2 e_k) */
    const R tw = c1 * c2, ti = s1 * c2, tj = c1 * s2, s12 = s1 * s2, tk = sigma * s12;
    const R sti = sigma * ti, stj = sigma * tj;
    const R c3 = RCOS(h2), s3 = RSIN(h2);
    if (!proper) /* m = k: t ⊗ (c3, s3 e_k) */
        return QF(make)(tw * c3 - tk * s3, ti * c3 + stj * s3, tj * c3 - sti * s3, tw * s3 + tk * c3);
    /* m = i: t ⊗ (c3, s3 e_i); σ·tk = s1 s2 */
    return QF(make)(tw * c3 - ti * s3, tw * s3 + ti * c3, tj * c3 + s12 * s3, tk * c3 - stj * s3);
}

/* q_canonical_sign's result for a quaternion with finite
 * components, the same bits: when all four are non-zero the rule is w's
 * sign, and flipping sign bits gives what its multiply by ±1 and +0 give
 * (one logical operation, where those took two floating-point latencies
 * on the path to the result: 1.5 of 12.6 ns per element in a loop of
 * float from_euler, measured); any zero component takes the rule
 * itself. */
static inline Q LOCAL(q_canonical_sign_finite)(Q q)
{
    if (q.w != RC(0.0) && q.x != RC(0.0) && q.y != RC(0.0) && q.z != RC(0.0))
        return QF(make)(RFABS(q.w), LOCAL(flip_sign)(q.x, q.w), LOCAL(flip_sign)(q.y, q.w),
                        LOCAL(flip_sign)(q.z, q.w));
    return LOCAL(q_canonical_sign)(q);
}

static inline Q LOCAL(axis_product3)(const int ax[3], const R e[3])
{
    const int i = ax[0], j = ax[1];
    const Q t = LOCAL(axis_product3_ijk)(LOCAL(axis_sigma)(ax), ax[2] == i, e);
    /* Placed by selects on the axes, which a loop over one convention
     * predicts, rather than through an indexed array in memory. */
    return QF(make)(t.w, i == 0 ? t.x : j == 0 ? t.y : t.z, i == 1 ? t.x : j == 1 ? t.y : t.z,
                    i == 2 ? t.x : j == 2 ? t.y : t.z);
}

/* 1 when angles is non-NULL, conv valid and all three angles finite; the
 * axes are written to ax. */
static int LOCAL(from_euler_args)(const R angles[3], lq_euler conv, int ax[3])
{
    if (!angles || lq_euler_axes(conv, ax) != LQ_OK)
        return 0;
    return LOCAL(finite)(angles[0]) && LOCAL(finite)(angles[1]) && LOCAL(finite)(angles[2]);
}

Q QF(from_euler)(const R angles[3], lq_euler conv)
{
    int ax[3];
    Q q;
    if (!LOCAL(from_euler_args)(angles, conv, ax)) {
        R nan = (R)NAN;
        return QF(make)(nan, nan, nan, nan);
    }
    if (lq_euler_is_intrinsic(conv)) {
        q = LOCAL(axis_product3)(ax, angles);
    } else {
        const int rax[3] = {ax[2], ax[1], ax[0]};
        const R rang[3] = {angles[2], angles[1], angles[0]};
        q = LOCAL(axis_product3)(rax, rang);
    }
    return LOCAL(q_canonical_sign_finite)(q);
}

/* The active rotation by `angle` about coordinate axis n (0, 1, 2 = x, y, z). */
static M3 LOCAL(axis_matrix)(int n, R angle)
{
    return n == 0 ? M3F(rotation_x)(angle) : n == 1 ? M3F(rotation_y)(angle) : M3F(rotation_z)(angle);
}

M3 M3F(from_euler)(const R angles[3], lq_euler conv)
{
    int ax[3];
    if (!LOCAL(from_euler_args)(angles, conv, ax)) {
        M3 m;
        int i, j;
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j)
                m.m[i][j] = (R)NAN;
        return m;
    }
    if (lq_euler_is_intrinsic(conv))
        return M3F(mul)(M3F(mul)(LOCAL(axis_matrix)(ax[0], angles[0]),
                                             LOCAL(axis_matrix)(ax[1], angles[1])),
                              LOCAL(axis_matrix)(ax[2], angles[2]));
    return M3F(mul)(M3F(mul)(LOCAL(axis_matrix)(ax[2], angles[2]),
                                         LOCAL(axis_matrix)(ax[1], angles[1])),
                          LOCAL(axis_matrix)(ax[0], angles[0]));
}

/* ---- from rotations --------------------------------------------------- */

/* x ∈ [−2π, 2π] into (−π, π]: −π becomes π (one representative of the
 * half turn) and −0 becomes +0. Whole turns are fl(2π) = 2 fl(π), not
 * 2π: the angles being wrapped are sums of atan2 results, which return
 * fl(π) for a half turn, so fl(π) + fl(π) must wrap to exactly 0. The
 * subtraction is exact (Sterbenz). */
static R LOCAL(wrap)(R x)
{
    const R two_pi = RC(2.0) * R_PI;
    if (x > R_PI)
        x = x - two_pi;
    else if (x < -R_PI)
        x = x + two_pi;
    if (x <= -R_PI)
        x = R_PI;
    return x + RC(0.0);
}

/* What the extraction found besides the angles. */
typedef struct LOCAL(lock_info) {
    int locked; /* 1 at gimbal lock */
    /* At lock the triples of the rotation are exactly those with the
     * middle angle at its singular value (mod 2π) and
     * angles[0] + sign·angles[2] ≡ angles[0] of the canonical triple
     * (whose angles[2] is 0) mod 2π; sign is +1 or −1. */
    int sign;
} LOCAL(lock_info);

/*
 * Bernardes & Viollet 2022, "Quaternion to Euler angles conversion: a
 * direct, general and computationally efficient method" (PLoS ONE 17(11)),
 * for the extrinsic sequence (i, j, k), k == i for proper Euler.
 *
 * Proper (i, j, i) with third axis t and ε the sign of the permutation
 * (i, j, t): expanding q_i(e2) q_j(e1) q_i(e0) gives
 *   w = cos(e1/2) cos(σ),   q_i = cos(e1/2) sin(σ),
 *   q_j = sin(e1/2) cos(δ), ε q_t = sin(e1/2) sin(δ),
 * σ = (e0 + e2)/2, δ = (e2 − e0)/2; so with (a, b, c, d) = (w, q_i, q_j,
 * ε q_t): e1 = 2 atan2(|(c, d)|, |(a, b)|) ∈ [0, π], σ = atan2(b, a),
 * δ = atan2(d, c). Tait–Bryan (i, j, k): R_k(γ) = R_j(−π/2) R_i(εγ)
 * R_j(π/2), so (1 + e_j) ⊗ q (up to the factor 1/√2, which atan2 ignores)
 * is the proper sequence (i, j, i) with angles (e0, e1 + π/2, ε e2).
 * Only atan2 and hypot: any finite non-zero scale of q gives the same
 * angles, and no input can push an argument out of a domain.
 *
 * zero_first chooses which outer angle is 0 at gimbal lock: e0 (1, for
 * intrinsic conventions, whose angles[2] is e0) or e2 (0). q must be
 * finite and non-zero.
 */
static void LOCAL(extract)(Q q, int i, int j, int k, int zero_first, R e[3],
                           LOCAL(lock_info) *info)
{
    const R comp[3] = {q.x, q.y, q.z};
    const R tol = LOCAL(gimbal_tol);
    int proper = i == k;
    int t = 3 - i - j;
    R eps = (j - i + 3) % 3 == 1 ? RC(1.0) : RC(-1.0);
    R a, b, c, d, theta, hs, hd, p0, p2;
    if (proper) {
        a = q.w;
        b = comp[i];
        c = comp[j];
        d = eps * comp[t];
    } else {
        a = q.w - comp[j];
        b = comp[i] + eps * comp[t];
        c = comp[j] + q.w;
        d = eps * comp[t] - comp[i];
    }
    theta = RC(2.0) * RATAN2(RHYPOT(c, d), RHYPOT(a, b));
    hs = RATAN2(b, a);
    hd = RATAN2(d, c);
    info->locked = 1;
    if (theta <= tol) {
        /* θ = 0: only the sum e0 + e2 = 2σ is defined. The middle angle is
         * snapped to its singular value: the returned triple then differs
         * from q by exactly θ (keeping θ would allow up to 2θ). */
        theta = RC(0.0);
        p0 = zero_first ? RC(0.0) : RC(2.0) * hs;
        p2 = zero_first ? RC(2.0) * hs : RC(0.0);
        info->sign = 1;
    } else if (theta >= R_PI - tol) {
        /* θ = π: only the difference e2 − e0 = 2δ is defined. */
        theta = R_PI;
        p0 = zero_first ? RC(0.0) : RC(-2.0) * hd;
        p2 = zero_first ? RC(2.0) * hd : RC(0.0);
        info->sign = -1;
    } else {
        p0 = hs - hd;
        p2 = hs + hd;
        info->locked = 0;
        info->sign = 1;
    }
    e[0] = LOCAL(wrap)(p0);
    if (proper) {
        e[1] = theta;
        e[2] = LOCAL(wrap)(p2);
    } else {
        /* theta ∈ [0, fl(π)] and fl(π)/2 is exact, so e1 ∈ [−π/2, π/2]. */
        e[1] = (theta - RC(0.5) * R_PI) + RC(0.0);
        e[2] = LOCAL(wrap)(eps * p2);
        /* e0 + s p2 = e0 + s ε e2 */
        info->sign = eps < RC(0.0) ? -info->sign : info->sign;
    }
}

/* Shared by to_euler and to_euler_closest: arguments checked in the
 * documented order, then the canonical triple. */
static lq_status LOCAL(to_euler_impl)(Q q, lq_euler conv, R angles[3], int *gimbal_lock,
                                      LOCAL(lock_info) *info)
{
    int ax[3];
    R n, e[3];
    info->locked = 0;
    info->sign = 1;
    if (lq_euler_axes(conv, ax) != LQ_OK)
        return LQ_ERR_BAD_CONVENTION;
    if (!angles)
        return LQ_ERR_NULL_POINTER;
    if (gimbal_lock)
        *gimbal_lock = 0;
    if (!LOCAL(finite)(q.w) || !LOCAL(finite)(q.x) || !LOCAL(finite)(q.y) ||
        !LOCAL(finite)(q.z)) {
        angles[0] = angles[1] = angles[2] = (R)NAN;
        return LQ_ERR_NOT_FINITE;
    }
    n = LOCAL(q_norm)(q);
    if (n < R_MIN_NORMAL) {
        angles[0] = angles[1] = angles[2] = RC(0.0);
        return LQ_ERR_ZERO_NORM;
    }
    /* The method is scale-free; rescaling input far from unit length
     * keeps w ± q_j from overflowing near R_MAX and the sums of tiny
     * input in the normal range. */
    if (n < RC(0.5) || n > RC(2.0)) {
        /* By the largest component, not by n: |q| itself overflows when
         * the components are near R_MAX. */
        R big = RFMAX(RFMAX(RFABS(q.w), RFABS(q.x)), RFMAX(RFABS(q.y), RFABS(q.z)));
        q = QF(make)(q.w / big, q.x / big, q.y / big, q.z / big);
    }
    if (lq_euler_is_intrinsic(conv)) {
        LOCAL(extract)(q, ax[2], ax[1], ax[0], 1, e, info);
        angles[0] = e[2];
        angles[1] = e[1];
        angles[2] = e[0];
    } else {
        LOCAL(extract)(q, ax[0], ax[1], ax[2], 0, e, info);
        angles[0] = e[0];
        angles[1] = e[1];
        angles[2] = e[2];
    }
    /* The relation e0 + s e2 ≡ C is the same relation for (e2, e0) as
     * e2 + s e0 ≡ s C, so info->sign holds for the output order too. */
    if (gimbal_lock)
        *gimbal_lock = info->locked;
    return LQ_OK;
}

lq_status QF(to_euler)(Q q, lq_euler conv, R angles[3], int *gimbal_lock)
{
    LOCAL(lock_info) info;
    return LOCAL(to_euler_impl)(q, conv, angles, gimbal_lock, &info);
}

lq_status M3F(to_euler)(M3 m, lq_euler conv, R angles[3], int *gimbal_lock)
{
    int i, j;
    if (!lq_euler_is_valid(conv))
        return LQ_ERR_BAD_CONVENTION;
    if (!angles)
        return LQ_ERR_NULL_POINTER;
    /* Checked here so the result does not depend on what the matrix
     * conversion makes of NaN. */
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            if (!LOCAL(finite)(m.m[i][j])) {
                if (gimbal_lock)
                    *gimbal_lock = 0;
                angles[0] = angles[1] = angles[2] = (R)NAN;
                return LQ_ERR_NOT_FINITE;
            }
    return QF(to_euler)(M3F(to_quat)(m), conv, angles, gimbal_lock);
}

/* t + 2πk for the integer k that brings it closest to p (whole turns
 * as fl(2π), as in wrap). */
static R LOCAL(nearest_turn)(R t, R p)
{
    const R two_pi = RC(2.0) * R_PI;
    R k = RFLOOR((p - t) / two_pi + RC(0.5));
    if (k == RC(0.0))
        return t;
    return t + k * two_pi;
}

/* Max-norm distance, after moving each angle of t by whole turns towards
 * p (t is overwritten with the moved angles). */
static R LOCAL(unwrap3)(R t[3], const R p[3])
{
    R dist = RC(0.0);
    int i;
    for (i = 0; i < 3; ++i) {
        t[i] = LOCAL(nearest_turn)(t[i], p[i]);
        dist = RFMAX(dist, RFABS(t[i] - p[i]));
    }
    return dist;
}

lq_status QF(to_euler_closest)(Q q, lq_euler conv, const R prev[3], R angles[3], int *gimbal_lock)
{
    /* Beyond this magnitude whole turns are no longer representable
     * (2π exceeds the spacing of the numbers), so prev cannot be matched. */
    const R max_prev = RC(2.0) * R_PI / R_EPS;
    LOCAL(lock_info) info;
    lq_status st, st_zero = LQ_OK;
    R c[3];
    if (!lq_euler_is_valid(conv))
        return LQ_ERR_BAD_CONVENTION;
    if (!angles || !prev)
        return LQ_ERR_NULL_POINTER;
    st = LOCAL(to_euler_impl)(q, conv, c, gimbal_lock, &info);
    if (st == LQ_ERR_NOT_FINITE) {
        angles[0] = angles[1] = angles[2] = (R)NAN;
        return st;
    }
    if (st == LQ_ERR_ZERO_NORM) {
        /* Treated as the identity, so an animation curve stays continuous
         * through a zero frame. */
        st_zero = st;
        st = LOCAL(to_euler_impl)(QF(identity)(), conv, c, gimbal_lock, &info);
    }
    if (!LOCAL(finite)(prev[0]) || !LOCAL(finite)(prev[1]) || !LOCAL(finite)(prev[2]) ||
        RFMAX(RFABS(prev[0]), RFMAX(RFABS(prev[1]), RFABS(prev[2]))) > max_prev) {
        /* No usable reference: the canonical triple. */
        angles[0] = c[0];
        angles[1] = c[1];
        angles[2] = c[2];
        return LOCAL(finite)(prev[0]) && LOCAL(finite)(prev[1]) && LOCAL(finite)(prev[2])
                   ? LQ_ERR_BAD_ARGUMENT
                   : LQ_ERR_NOT_FINITE;
    }
    if (info.locked) {
        /* The free sum/difference is split with angles[0] = prev[0]; the
         * rest goes to angles[2] (canonical c[2] is 0, so the constant of
         * the lock relation is c[0]). */
        R a2 = (R)info.sign * (c[0] - prev[0]);
        angles[0] = prev[0];
        angles[1] = LOCAL(nearest_turn)(c[1], prev[1]);
        angles[2] = LOCAL(nearest_turn)(a2, prev[2]);
    } else {
        int tait_bryan = !lq_euler_is_proper(conv);
        R t1[3], t2[3], d1, d2;
        t1[0] = c[0];
        t1[1] = c[1];
        t1[2] = c[2];
        /* The other triple of the same rotation. */
        t2[0] = c[0] + R_PI;
        t2[1] = tait_bryan ? R_PI - c[1] : -c[1];
        t2[2] = c[2] + R_PI;
        d1 = LOCAL(unwrap3)(t1, prev);
        d2 = LOCAL(unwrap3)(t2, prev);
        if (d2 < d1) {
            t1[0] = t2[0];
            t1[1] = t2[1];
            t1[2] = t2[2];
        }
        angles[0] = t1[0];
        angles[1] = t1[1];
        angles[2] = t1[2];
    }
    return st_zero != LQ_OK ? st_zero : st;
}
