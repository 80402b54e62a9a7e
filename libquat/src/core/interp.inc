/*
 * interp.inc — body of exp/log/pow, slerp, nlerp and squad (interp.h),
 * compiled once per precision by interp.c. See real.h for the macro names.
 */

#include "helpers.inc"

/* sin(x)/x with sinc(0) = 1. Below x⁴ < ε the two-term series is exact to
 * rounding (the next term is x⁴/120); above it sin(x)/x is a correctly
 * rounded quotient of a faithfully rounded sine. */
static R LOCAL(sinc)(R x)
{
    R x2 = x * x;
    if (x2 * x2 < R_EPS)
        return RC(1.0) - x2 / RC(6.0);
    return RSIN(x) / x;
}

/* k·x, except that a zero x stays zero even when k is infinite, so that
 * exp((1000, 0, 0, 0)) is (inf, 0, 0, 0) and not (inf, NaN, NaN, NaN). */
static R LOCAL(mul_keep_zero)(R k, R x)
{
    return x == RC(0.0) ? x : k * x;
}

/* |v| of the vector part, without overflow or underflow. */
static R LOCAL(vec_norm)(Q q)
{
    return LOCAL(q_norm)(QF(make)(RC(0.0), q.x, q.y, q.z));
}

Q QF(exp)(Q q)
{
    R vn = LOCAL(vec_norm)(q);
    R ew = REXP(q.w);
    R k = ew * LOCAL(sinc)(vn);
    return QF(make)(ew * RCOS(vn), LOCAL(mul_keep_zero)(k, q.x), LOCAL(mul_keep_zero)(k, q.y),
                    LOCAL(mul_keep_zero)(k, q.z));
}

Q QF(log)(Q q)
{
    R vn = LOCAL(vec_norm)(q);
    R lw = RLOG(LOCAL(q_norm)(q));
    R k;
    if (vn == RC(0.0)) {
        /* Real q: the angle is 0 (w > 0), undefined axis at w < 0 (x is
         * chosen), and log 0 = −inf. */
        if (q.w < RC(0.0))
            return QF(make)(lw, R_PI, RC(0.0), RC(0.0));
        return QF(make)(lw, RC(0.0), RC(0.0), RC(0.0));
    }
    if (vn < R_MIN_NORMAL && !(q.w > RC(0.0) && vn < q.w)) {
        /* Subnormal |v| with w <= |v| (q near −1, or q itself subnormal):
         * atan2(|v|, w)/|v| would overflow to infinity (π/1e-320), so the
         * direction v/|v| (each ratio at most 1) is formed first. */
        /* The direction is taken from v scaled by 2^25 (float) or 2^54
         * (double), exact for subnormals, since a subnormal |v| itself
         * has too few digits to divide by. */
        R a = RATAN2(vn, q.w);
        R s = R_IS_FLOAT ? RC(33554432.0) : RC(18014398509481984.0);
        Q d = QF(make)(RC(0.0), q.x * s, q.y * s, q.z * s);
        R dn = LOCAL(vec_norm)(d);
        return QF(make)(lw, (d.x / dn) * a, (d.y / dn) * a, (d.z / dn) * a);
    }
    if (q.w > RC(0.0) && vn < q.w) {
        /* atan2(|v|, w)/|v| = atan(r)/(r w) with r = |v|/w; for r² < ε the
         * series 1 − r²/3 is exact to rounding (the next term is r⁴/5) and
         * needs neither atan2 nor a division by a possibly subnormal |v|. */
        R r = vn / q.w;
        if (r * r < R_EPS)
            k = (RC(1.0) - r * r / RC(3.0)) / q.w;
        else
            k = RATAN2(vn, q.w) / vn;
    } else {
        k = RATAN2(vn, q.w) / vn;
    }
    return QF(make)(lw, k * q.x, k * q.y, k * q.z);
}

Q QF(pow)(Q q, R t)
{
    Q l;
    if (t == RC(0.0))
        return QF(identity)();
    if (t == RC(1.0))
        return q;
    l = QF(log)(q);
    return QF(exp)(QF(make)(t * l.w, t * l.x, t * l.y, t * l.z));
}

/* q itself when |q|² is within 4ε of 1 (so unit input passes through bit
 * for bit and the endpoints can be exact), else q/|q| (identity for zero,
 * NaN for non-finite input). */
static inline Q LOCAL(unitize)(Q q)
{
    R n2 = QF(norm2)(q);
    if (RFABS(n2 - RC(1.0)) <= RC(4.0) * R_EPS)
        return q;
    return LOCAL(q_normalize)(q);
}

static inline Q LOCAL(div)(Q q, R s)
{
    return QF(make)(q.w / s, q.x / s, q.y / s, q.z / s);
}

/* u − (u·v) v, renormalised: u made orthogonal to unit v. Zero when u
 * is parallel to v. */
static inline Q LOCAL(orthogonalize)(Q u, Q v)
{
    R k = QF(dot)(u, v);
    Q r = QF(make)(u.w - k * v.w, u.x - k * v.x, u.y - k * v.y, u.z - k * v.z);
    R rn = LOCAL(q_norm)(r);
    if (rn < R_MIN_NORMAL)
        return QF(make)(RC(0.0), RC(0.0), RC(0.0), RC(0.0));
    return LOCAL(div)(r, rn);
}

/*
 * The great-circle arc through unit a (t = 0) and b (t = 1), written
 * about the midpoint: with m = (a + b)/|a + b| and n = (b − a)/|b − a|
 * (orthonormal for unit a, b) and Ω = 2·atan2(|b − a|, |a + b|),
 *   a = cos(Ω/2) m − sin(Ω/2) n,   b = cos(Ω/2) m + sin(Ω/2) n,
 *   r(t) = cos((t − ½)Ω) m + sin((t − ½)Ω) n.
 * This equals Shoemake's (sin((1−t)Ω) a + sin(tΩ) b)/sin Ω but never
 * divides by sin Ω: there is no small-angle branch at all. The only
 * singular inputs are exact ones: b = a (|b − a| = 0; n is then unused,
 * its coefficient being sin 0) and b a negative multiple of a (only
 * reachable from slerp_long; m is taken as a ⊗ i, so the path turns
 * about a's x axis).
 * Inputs are unit only to rounding, and when |a| ≠ |b| by an ulp the
 * short one of a ± b picks up a component along the other of relative
 * size ε/|a ± b|; it is therefore made orthogonal to the accurate one,
 * which keeps the angular speed right for nearly equal and nearly
 * antipodal inputs. The result is renormalised.
 */
static inline Q LOCAL(arc)(Q a, Q b, R t)
{
    Q s = QF(add)(a, b);
    Q d = QF(sub)(b, a);
    R sn = LOCAL(q_norm)(s);
    R dn = LOCAL(q_norm)(d);
    R omega = RC(2.0) * RATAN2(dn, sn);
    R phi = (t - RC(0.5)) * omega;
    R c = RCOS(phi), sp = RSIN(phi);
    Q zero = QF(make)(RC(0.0), RC(0.0), RC(0.0), RC(0.0));
    Q m = sn == RC(0.0) ? zero : LOCAL(div)(s, sn);
    Q n = dn == RC(0.0) ? zero : LOCAL(div)(d, dn);
    if (dn <= sn) {
        n = LOCAL(orthogonalize)(n, m);
    } else {
        m = LOCAL(orthogonalize)(m, n);
        /* b is a negative multiple of a (exactly antipodal directions):
         * every great circle fits; take the one through a ⊗ i, which is
         * orthogonal to a. */
        if (QF(norm2)(m) == RC(0.0))
            m = LOCAL(orthogonalize)(QF(mul)(a, QF(make)(RC(0.0), RC(1.0), RC(0.0), RC(0.0))), n);
    }
    return LOCAL(q_normalize)(QF(make)(c * m.w + sp * n.w, c * m.x + sp * n.x, c * m.y + sp * n.y,
                                  c * m.z + sp * n.z));
}

Q QF(slerp)(Q a, Q b, R t)
{
    a = LOCAL(unitize)(a);
    b = LOCAL(unitize)(b);
    if (QF(dot)(a, b) < RC(0.0))
        b = QF(neg)(b);
    if (t == RC(0.0))
        return a;
    if (t == RC(1.0))
        return b;
    return LOCAL(arc)(a, b, t);
}

Q QF(slerp_long)(Q a, Q b, R t)
{
    a = LOCAL(unitize)(a);
    b = LOCAL(unitize)(b);
    if (t == RC(0.0))
        return a;
    if (t == RC(1.0))
        return b;
    return LOCAL(arc)(a, b, t);
}

Q QF(nlerp)(Q a, Q b, R t)
{
    R u = RC(1.0) - t;
    if (QF(dot)(a, b) < RC(0.0))
        b = QF(neg)(b);
    if (t == RC(0.0))
        return LOCAL(q_normalize)(a);
    if (t == RC(1.0))
        return LOCAL(q_normalize)(b);
    return LOCAL(q_normalize)(
        QF(make)(u * a.w + t * b.w, u * a.x + t * b.x, u * a.y + t * b.y, u * a.z + t * b.z));
}

/* Shoemake 1985: s_i = q_i exp(−(log(q_i⁻¹ q_{i+1}) + log(q_i⁻¹ q_{i−1}))/4).
 * The relative rotations are unit, so their logs are pure; their real
 * parts (rounding noise) are dropped to keep s unit. */
Q QF(squad_control)(Q prev, Q q, Q next)
{
    Q qn = LOCAL(q_normalize)(q);
    Q pn = LOCAL(q_normalize)(prev);
    Q nn = LOCAL(q_normalize)(next);
    Q qi, lp, ln;
    if (QF(dot)(pn, qn) < RC(0.0))
        pn = QF(neg)(pn);
    if (QF(dot)(nn, qn) < RC(0.0))
        nn = QF(neg)(nn);
    qi = QF(conj)(qn);
    ln = QF(log)(QF(mul)(qi, nn));
    lp = QF(log)(QF(mul)(qi, pn));
    return QF(mul)(qn, QF(exp)(QF(make)(RC(0.0), -(ln.x + lp.x) * RC(0.25),
                                        -(ln.y + lp.y) * RC(0.25), -(ln.z + lp.z) * RC(0.25))));
}

Q QF(squad)(Q q1, Q s1, Q s2, Q q2, R t)
{
    Q p = QF(slerp_long)(q1, q2, t);
    Q s = QF(slerp_long)(s1, s2, t);
    return QF(slerp_long)(p, s, RC(2.0) * t * (RC(1.0) - t));
}
