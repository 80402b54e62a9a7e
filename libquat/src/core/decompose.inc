/*
 * decompose.inc — body of swing–twist and the weighted mean (interp.h),
 * compiled once per precision by decompose.c. See real.h for the macros.
 */

#include "helpers.inc"

/* twist = normalize(w, (v·â) â): the rotation about â closest to q, and
 * swing = q ⊗ twist̄, whose axis is then perpendicular to â (its vector
 * component along â is (c(v·â) − w s) = 0 for twist = (c, s â)). */
void QF(swing_twist)(Q q, V3 axis, Q *swing, Q *twist)
{
    Q tw, sw;
    R an = LOCAL(q_norm)(QF(make)(RC(0.0), axis.x, axis.y, axis.z));
    if (an != an || an > R_MAX) {
        tw = LOCAL(q_nan)();
        sw = tw;
    } else if (an < R_MIN_NORMAL) {
        /* No axis to twist about. */
        tw = QF(identity)();
        sw = q;
    } else {
        R ax = axis.x / an, ay = axis.y / an, az = axis.z / an;
        R p = q.x * ax + q.y * ay + q.z * az;
        lq_status st = QF(normalize_checked)(QF(make)(q.w, p * ax, p * ay, p * az), &tw);
        if (st == LQ_ERR_ZERO_NORM) {
            /* q is a 180° swing (or zero): it has no twist component. */
            tw = QF(identity)();
            sw = q;
        } else {
            if (tw.w < RC(0.0))
                tw = QF(neg)(tw);
            sw = QF(mul)(q, QF(conj)(tw));
        }
    }
    if (swing)
        *swing = sw;
    if (twist)
        *twist = tw;
}

static int LOCAL(finite4)(lq_quatd q)
{
    return fabs(q.w) <= DBL_MAX && fabs(q.x) <= DBL_MAX && fabs(q.y) <= DBL_MAX &&
           fabs(q.z) <= DBL_MAX;
}

static lq_quatd LOCAL(widen)(Q q)
{
    return lq_quatd_make((double)q.w, (double)q.x, (double)q.y, (double)q.z);
}

/*
 * Markley, Cheng, Crassidis & Oshman 2007, "Averaging quaternions", eq. 13:
 * the mean maximises Σ w_i (q·q_i)², i.e. it is the dominant eigenvector of
 * M = Σ w_i q_i q_iᵀ. Accumulated in double with the weights divided by
 * the largest one, so no weight overflows the sum.
 */
lq_status QF(mean)(const Q *q, const R *weights, size_t n, Q *out)
{
    double m[4][4] = {{0.0}};
    double vec[4];
    double wmax = 0.0;
    int nonfinite = 0, negative = 0, zero = 0, converged = 0;
    size_t i;
    lq_quatd r;
    if (!out)
        return LQ_ERR_NULL_POINTER;
    if (n == 0) {
        *out = QF(identity)();
        return LQ_ERR_BAD_ARGUMENT;
    }
    if (!q) {
        *out = QF(identity)();
        return LQ_ERR_NULL_POINTER;
    }
    for (i = 0; i < n; ++i) {
        double wi = weights ? (double)weights[i] : 1.0;
        lq_quatd qi = LOCAL(widen)(q[i]);
        if (!LOCAL(finite4)(qi) || !(fabs(wi) <= DBL_MAX))
            nonfinite = 1;
        else if (wi < 0.0)
            negative = 1;
        else if (wi > 0.0 && lq_quatd_norm(qi) < DBL_MIN)
            zero = 1;
        else if (wi > wmax)
            wmax = wi;
    }
    if (nonfinite) {
        *out = LOCAL(q_nan)();
        return LQ_ERR_NOT_FINITE;
    }
    if (negative || wmax == 0.0) {
        *out = QF(identity)();
        return LQ_ERR_BAD_ARGUMENT;
    }
    if (zero) {
        *out = QF(identity)();
        return LQ_ERR_ZERO_NORM;
    }
    for (i = 0; i < n; ++i) {
        double wi = (weights ? (double)weights[i] : 1.0) / wmax;
        lq_quatd u;
        double c[4];
        int j, k;
        if (wi == 0.0)
            continue;
        u = lq_quatd_normalize(LOCAL(widen)(q[i]));
        c[0] = u.w;
        c[1] = u.x;
        c[2] = u.y;
        c[3] = u.z;
        for (j = 0; j < 4; ++j)
            for (k = 0; k < 4; ++k)
                m[j][k] += wi * c[j] * c[k];
    }
    (void)lq_internal_sym4_max_eigen((const double(*)[4])m, vec, &converged);
    r = lq_quatd_normalize(lq_quatd_make(vec[0], vec[1], vec[2], vec[3]));
    if (r.w < 0.0)
        r = lq_quatd_neg(r);
    *out = QF(make)((R)r.w, (R)r.x, (R)r.y, (R)r.z);
    return converged ? LQ_OK : LQ_ERR_NO_CONVERGENCE;
}
