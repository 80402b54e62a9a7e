/*
 * kernels_to_euler.inc — quaternion → Euler angles for n
 * (lq_batch?_to_euler) over the lanes. Part of kernels.inc's approximate
 * section; compiled once per precision.
 *
 * The core's method (Bernardes & Viollet 2022, see core/euler.inc) lane
 * by lane: the same (a, b, c, d) from q in the same operations,
 * θ = 2·atan2(|(c, d)|, |(a, b)|), σ = atan2(b, a), δ = atan2(d, c), the
 * same gimbal-lock snapping and the same wrap into (−π, π]. libm's atan2
 * is replaced by the polynomial atan of the slerp kernel with its octant
 * reduction, and hypot by a square root (the inputs here have |q| in
 * [0.55, 1.8], so no square over- or underflows harmfully); batch.h
 * states the bound. A block goes through the scalar core when a lane is
 * not finite, has |q| outside that range (the core rescales or reports
 * those), or has θ so close to a gimbal-lock threshold that the
 * polynomial could classify it differently from libm: the gimbal flags
 * and statuses are therefore always the scalar function's.
 */

/* The core's gimbal-lock threshold on θ (euler.h). */
static inline R LOCAL(k_euler_tol)(void)
{
#if R_IS_FLOAT
    return LQ_EULER_GIMBAL_TOL_F;
#else
    return LQ_EULER_GIMBAL_TOL_D;
#endif
}

/* atan2(y, x) for finite x, y: k_atan2_pos of |y| and |x| ((0, 0) gives
 * 0), then the quadrant from the signs, the sign of y's included (so a
 * zero y gives ±0 or ±π as libm does). */
static inline V LOCAL(k_atan2)(V y, V x)
{
    const V zero = VOP(set1)(RC(0.0));
#if R_IS_FLOAT
    const V pi = VOP(set1)(3.14159274f), pi_lo = VOP(set1)(-8.74227766e-8f);
#else
    const V pi = VOP(set1)(3.14159265358979323846), pi_lo = VOP(set1)(1.2246467991473532072e-16);
#endif
    const V ay = VOP(abs)(y), ax = VOP(abs)(x);
    V r = LOCAL(k_atan2_pos)(ay, ax, 1);
    r = VOP(sel)(VOP(lt)(x, zero), KADD(KSUB_(pi, r), pi_lo), r);
    return VOP(xorsign)(r, y);
}

/* The core's wrap into (−π, π] (fl(2π) = 2 fl(π); −π → π; −0 → +0). */
static inline V LOCAL(k_wrap)(V x)
{
    const V pi = VOP(set1)(R_PI), two_pi = VOP(set1)(RC(2.0) * R_PI);
    x = VOP(sel)(VOP(lt)(pi, x), KSUB_(x, two_pi), VOP(sel)(VOP(lt)(x, VOP(neg)(pi)), KADD(x, two_pi), x));
    x = VOP(sel)(VOP(le)(x, VOP(neg)(pi)), pi, x);
    return KADD(x, VOP(set1)(RC(0.0)));
}

/* One block: the core's extract(q, i, j, k, zero_first) on every lane.
 * Returns 0 (nothing computed) when a lane needs the scalar core. */
static inline int LOCAL(k_extract)(V w, V x, V y, V z, int i, int j, int k, int zero_first, V e[3], M *locked)
{
    const V zero = VOP(set1)(RC(0.0)), two = VOP(set1)(RC(2.0));
    const V tol = VOP(set1)(LOCAL(k_euler_tol)()), pi = VOP(set1)(R_PI);
    /* Further from a threshold than the polynomial θ can be from libm's
     * (a few ε·π; measured at most 4ε). */
    const V margin = VOP(set1)(RC(64.0) * R_EPS);
    const V comp[3] = {x, y, z};
    const int proper = i == k, t = 3 - i - j;
    const int neg_eps = (j - i + 3) % 3 != 1;
    V a, b, c, d, theta, hs, hd, p0, p2, p2s;
    M lock0, lockpi, near;
    if (proper) {
        a = w;
        b = comp[i];
        c = comp[j];
        d = neg_eps ? VOP(neg)(comp[t]) : comp[t];
    } else {
        const V et = neg_eps ? VOP(neg)(comp[t]) : comp[t];
        a = KSUB_(w, comp[j]);
        b = KADD(comp[i], et);
        c = KADD(comp[j], w);
        d = KSUB_(et, comp[i]);
    }
    theta = KMUL(two, LOCAL(k_atan2)(VOP(sqrt)(KADD(KMUL(c, c), KMUL(d, d))), VOP(sqrt)(KADD(KMUL(a, a), KMUL(b, b)))));
    near = VOP(mor)(VOP(le)(VOP(abs)(KSUB_(theta, tol)), margin),
                    VOP(le)(VOP(abs)(KSUB_(theta, KSUB_(pi, tol))), margin));
    if (VOP(bits)(near))
        return 0;
    hs = LOCAL(k_atan2)(b, a);
    hd = LOCAL(k_atan2)(d, c);
    lock0 = VOP(le)(theta, tol);
    lockpi = VOP(le)(KSUB_(pi, tol), theta);
    /* θ = 0: only e0 + e2 = 2σ is defined; θ = π: only e2 − e0 = 2δ. */
    p0 = KSUB_(hs, hd);
    p2 = KADD(hs, hd);
    if (zero_first) {
        p0 = VOP(sel)(VOP(mor)(lock0, lockpi), zero, p0);
        p2 = VOP(sel)(lock0, KMUL(two, hs), VOP(sel)(lockpi, KMUL(two, hd), p2));
    } else {
        p0 = VOP(sel)(lock0, KMUL(two, hs), VOP(sel)(lockpi, KMUL(VOP(set1)(RC(-2.0)), hd), p0));
        p2 = VOP(sel)(VOP(mor)(lock0, lockpi), zero, p2);
    }
    theta = VOP(sel)(lock0, zero, VOP(sel)(lockpi, pi, theta));
    e[0] = LOCAL(k_wrap)(p0);
    if (proper) {
        e[1] = theta;
        e[2] = LOCAL(k_wrap)(p2);
    } else {
        e[1] = KADD(KSUB_(theta, VOP(set1)(RC(0.5) * R_PI)), zero);
        p2s = neg_eps ? VOP(neg)(p2) : p2;
        e[2] = LOCAL(k_wrap)(p2s);
    }
    *locked = VOP(mor)(lock0, lockpi);
    return 1;
}

static lq_status LOCAL(k_to_euler)(const R *q, size_t qs, lq_euler conv, R *ang, size_t as, int *gimbal, size_t n)
{
    size_t i = 0;
    int ax[3];
    lq_status first = LQ_OK, s;
    const int intrinsic = lq_euler_is_intrinsic(conv);
    const V n2_lo = VOP(set1)(RC(0.3)), n2_hi = VOP(set1)(RC(3.25));
    if (lq_euler_axes(conv, ax) != LQ_OK)
        return KS(to_euler)(q, qs, conv, ang, as, gimbal, n);
    for (; i + VW <= n; i += VW) {
        V w, x, y, z, n2, e[3];
        M locked, ok;
        unsigned bits;
        int l;
        VOP(ld4)(q + i * qs, qs, &w, &x, &y, &z);
        n2 = KADD(KADD(KADD(KMUL(w, w), KMUL(x, x)), KMUL(y, y)), KMUL(z, z));
        /* also false for NaN */
        ok = VOP(mand)(VOP(le)(n2_lo, n2), VOP(le)(n2, n2_hi));
        if (VOP(bits)(ok) != KFULL ||
            !(intrinsic ? LOCAL(k_extract)(w, x, y, z, ax[2], ax[1], ax[0], 1, e, &locked)
                        : LOCAL(k_extract)(w, x, y, z, ax[0], ax[1], ax[2], 0, e, &locked))) {
            s = KS(to_euler)(q + i * qs, qs, conv, ang + i * as, as, gimbal ? gimbal + i : NULL, VW);
            if (s != LQ_OK && first == LQ_OK)
                first = s;
            continue;
        }
        if (intrinsic)
            LOCAL(k_st3)(ang + i * as, as, e[2], e[1], e[0]);
        else
            LOCAL(k_st3)(ang + i * as, as, e[0], e[1], e[2]);
        if (gimbal) {
            bits = VOP(bits)(locked);
            for (l = 0; l < VW; ++l)
                gimbal[i + (size_t)l] = (int)((bits >> l) & 1u);
        }
    }
    if (i < n && n >= VW && ang != q) {
        /* The last VW elements as one block (kernels.inc): a recomputed
         * element has the status it had, which was taken first if not OK. */
        s = LOCAL(k_to_euler)(q + (n - VW) * qs, qs, conv, ang + (n - VW) * as, as, gimbal ? gimbal + (n - VW) : NULL,
                              VW);
        if (s != LQ_OK && first == LQ_OK)
            first = s;
    } else if (i < n) {
        /* The tail as one more block (kernels.inc); its first status is a
         * real lane's, since the padding lanes repeat the last one. */
        R qb[4 * VW], eb[3 * VW];
        int gb[VW];
        size_t j;
        LOCAL(k_tail_in)(qb, q + i * qs, qs, 4, n - i);
        s = LOCAL(k_to_euler)(qb, 4, conv, eb, 3, gimbal ? gb : NULL, VW);
        LOCAL(k_tail_out)(ang + i * as, as, 3, eb, n - i);
        if (gimbal)
            for (j = 0; j < n - i; ++j)
                gimbal[i + j] = gb[j];
        if (s != LQ_OK && first == LQ_OK)
            first = s;
    }
    return first;
}
