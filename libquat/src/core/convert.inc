/*
 * convert.inc — body of the conversions (convert.h), compiled once per
 * precision by convert.c. See real.h for the macro names.
 */

#include "helpers.inc"

/* ---- small vector helpers ---------------------------------------------- */

static R LOCAL(v3_maxabs)(V3 v)
{
    return RFMAX(RFABS(v.x), RFMAX(RFABS(v.y), RFABS(v.z)));
}

/* |v| without overflow or underflow for any finite v: the plain formula
 * when the sum of squares is in range, else scaled by the largest
 * component (dividing, since 1/s overflows for subnormal s). */
static R LOCAL(v3_norm)(V3 v)
{
    R n2 = LOCAL(v3_dot)(v, v);
    R s;
    if (n2 >= R_MIN_NORMAL && n2 <= R_MAX)
        return RSQRT(n2);
    if (n2 != n2) /* a NaN component (fmax below would drop it) */
        return n2;
    s = LOCAL(v3_maxabs)(v);
    if (s == RC(0.0) || !(s <= R_MAX))
        return s;
    {
        V3 u = LOCAL(v3_make)(v.x / s, v.y / s, v.z / s);
        return s * RSQRT(LOCAL(v3_dot)(u, u));
    }
}

/* v / |v| for any finite non-zero v, including subnormal and huge ones
 * (pre-scaled by the largest component, which keeps |v/s| in [1, √3]).
 * Returns 0 when v is zero. */
static int LOCAL(v3_unit)(V3 v, V3 *out)
{
    R s = LOCAL(v3_maxabs)(v);
    R n;
    if (s == RC(0.0))
        return 0;
    v = LOCAL(v3_make)(v.x / s, v.y / s, v.z / s);
    n = RSQRT(LOCAL(v3_dot)(v, v));
    *out = LOCAL(v3_make)(v.x / n, v.y / n, v.z / n);
    return 1;
}

/* ---- axis–angle and rotation vectors ------------------------------------ */

lq_status QF(from_axis_angle_checked)(V3 axis, R angle, Q *out)
{
    V3 n;
    R h, s;
    if (!out)
        return LQ_ERR_NULL_POINTER;
    if (!LOCAL(v3_finite)(axis) || !(RFABS(angle) <= R_MAX)) {
        *out = LOCAL(q_nan)();
        return LQ_ERR_NOT_FINITE;
    }
    /* Same threshold as lq_quat?_normalize: an axis shorter than the
     * smallest normal number carries no reliable direction. */
    if (LOCAL(v3_norm)(axis) < R_MIN_NORMAL || !LOCAL(v3_unit)(axis, &n)) {
        *out = QF(identity)();
        return LQ_ERR_ZERO_NORM;
    }
    h = angle * RC(0.5); /* exact */
    s = RSIN(h);
    *out = QF(make)(RCOS(h), n.x * s, n.y * s, n.z * s);
    return LQ_OK;
}

Q QF(from_axis_angle)(V3 axis, R angle)
{
    Q q;
    (void)QF(from_axis_angle_checked)(axis, angle, &q);
    return q;
}

void QF(to_axis_angle)(Q q, V3 *axis, R *angle)
{
    V3 v = QF(vec)(q);
    V3 n = LOCAL(v3_make)(RC(1.0), RC(0.0), RC(0.0));
    R theta = RC(0.0);
    if (!LOCAL(q_finite)(q)) {
        R nan = (R)NAN;
        n = LOCAL(v3_make)(nan, nan, nan);
        theta = nan;
    } else {
        R vn = LOCAL(v3_norm)(v);
        if (vn >= R_MIN_NORMAL && LOCAL(v3_unit)(v, &n)) {
            /* atan2 of the (scale-free) pair: accurate at 0 and at π. The
             * sign of w decides the axis direction so that (n, θ) with
             * θ in [0, π] is the same rotation as q. */
            theta = RC(2.0) * RATAN2(vn, RFABS(q.w));
            if (q.w < RC(0.0))
                n = LOCAL(v3_make)(-n.x, -n.y, -n.z);
        }
    }
    if (axis)
        *axis = n;
    if (angle)
        *angle = theta;
}

/* sin(θ/2)/θ, with its Taylor series 1/2 − θ²/48 + θ⁴/3840 for small θ
 * (truncation error θ⁶/322560 < 4e-18 below 0.01, far under 1 ulp). */
static R LOCAL(half_sinc)(R theta)
{
    if (theta < RC(0.01)) {
        R t2 = theta * theta;
        return RC(0.5) - t2 / RC(48.0) + t2 * t2 / RC(3840.0);
    }
    return RSIN(theta * RC(0.5)) / theta;
}

Q QF(from_rotvec)(V3 r)
{
    R theta = LOCAL(v3_norm)(r);
    R k = LOCAL(half_sinc)(theta);
    return QF(make)(RCOS(theta * RC(0.5)), r.x * k, r.y * k, r.z * k);
}

V3 QF(to_rotvec)(Q q)
{
    V3 v = QF(vec)(q);
    R vn, k;
    if (!LOCAL(q_finite)(q)) {
        R nan = (R)NAN;
        return LOCAL(v3_make)(nan, nan, nan);
    }
    vn = LOCAL(v3_norm)(v);
    if (vn == RC(0.0))
        return LOCAL(v3_make)(RC(0.0), RC(0.0), RC(0.0));
    if (vn < R_MIN_NORMAL) {
        /* θ ≈ 2|v|/|w| to first order; the quotient θ/|v| of two
         * subnormals would have lost most of its bits. */
        k = RC(2.0) / RFABS(q.w);
    } else {
        k = RC(2.0) * RATAN2(vn, RFABS(q.w)) / vn;
    }
    if (q.w < RC(0.0))
        k = -k;
    return LOCAL(v3_make)(v.x * k, v.y * k, v.z * k);
}

/* ---- quaternion → matrix ------------------------------------------------ */

M3 QF(to_mat3)(Q q)
{
    M3 m;
    R n2, s;
    R xx, yy, zz, xy, xz, yz, wx, wy, wz;
    if (!LOCAL(q_finite)(q)) {
        int i, j;
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j)
                m.m[i][j] = (R)NAN;
        return m;
    }
    n2 = QF(norm2)(q);
    if (!(n2 >= R_MIN_NORMAL && n2 <= R_MAX)) {
        /* |q|² over- or underflows: rotate with q / max|q_i| instead (the
         * matrix does not depend on the scale of q). */
        R a = RFMAX(RFMAX(RFABS(q.w), RFABS(q.x)), RFMAX(RFABS(q.y), RFABS(q.z)));
        if (a == RC(0.0))
            return M3F(identity)();
        q = QF(make)(q.w / a, q.x / a, q.y / a, q.z / a);
        n2 = QF(norm2)(q);
    }
    /* 2/|q|², not 2/|q|: the matrix of a non-unit q stays orthonormal. */
    s = RC(2.0) / n2;
    xx = s * q.x * q.x;
    yy = s * q.y * q.y;
    zz = s * q.z * q.z;
    xy = s * q.x * q.y;
    xz = s * q.x * q.z;
    yz = s * q.y * q.z;
    wx = s * q.w * q.x;
    wy = s * q.w * q.y;
    wz = s * q.w * q.z;
    m.m[0][0] = RC(1.0) - (yy + zz);
    m.m[0][1] = xy - wz;
    m.m[0][2] = xz + wy;
    m.m[1][0] = xy + wz;
    m.m[1][1] = RC(1.0) - (xx + zz);
    m.m[1][2] = yz - wx;
    m.m[2][0] = xz - wy;
    m.m[2][1] = yz + wx;
    m.m[2][2] = RC(1.0) - (xx + yy);
    return m;
}

M4 QF(to_mat4)(Q q)
{
    M3 r = QF(to_mat3)(q);
    M4 m;
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j)
            m.m[i][j] = r.m[i][j];
        m.m[i][3] = RC(0.0);
        m.m[3][i] = RC(0.0);
    }
    m.m[3][3] = RC(1.0);
    return m;
}

/* ---- matrix → quaternion ------------------------------------------------ */

static int LOCAL(finite_m3)(const M3 *m)
{
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            if (!(RFABS(m->m[i][j]) <= R_MAX))
                return 0;
    return 1;
}

/*
 * Shepperd 1978. The four candidates c_k = 4 q_k² (for a rotation) are
 *   4w² = 1 + m00 + m11 + m22      4x² = 1 + m00 − m11 − m22
 *   4y² = 1 − m00 + m11 − m22      4z² = 1 − m00 − m11 + m22
 * and the off-diagonal sums give the products
 *   4wx = m21 − m12   4wy = m02 − m20   4wz = m10 − m01
 *   4xy = m01 + m10   4xz = m02 + m20   4yz = m12 + m21.
 * The four c_k sum to 4 for every matrix, so the largest is >= 1 and the
 * division below is always by at least 2: well conditioned everywhere.
 */
static Q LOCAL(shepperd)(M3 m)
{
    R c[4], r, d;
    int k = 0, i;
    Q q;
    c[0] = RC(1.0) + m.m[0][0] + m.m[1][1] + m.m[2][2];
    c[1] = RC(1.0) + m.m[0][0] - m.m[1][1] - m.m[2][2];
    c[2] = RC(1.0) - m.m[0][0] + m.m[1][1] - m.m[2][2];
    c[3] = RC(1.0) - m.m[0][0] - m.m[1][1] + m.m[2][2];
    for (i = 1; i < 4; ++i)
        if (c[i] > c[k])
            k = i;
    r = RSQRT(c[k]); /* = 2 |q_k| */
    d = RC(0.5) / r; /* q_j = (4 q_k q_j) / (4 q_k) = sum · 1/(2r) */
    switch (k) {
    case 0:
        q = QF(make)(RC(0.5) * r, (m.m[2][1] - m.m[1][2]) * d, (m.m[0][2] - m.m[2][0]) * d,
                     (m.m[1][0] - m.m[0][1]) * d);
        break;
    case 1:
        q = QF(make)((m.m[2][1] - m.m[1][2]) * d, RC(0.5) * r, (m.m[0][1] + m.m[1][0]) * d,
                     (m.m[0][2] + m.m[2][0]) * d);
        break;
    case 2:
        q = QF(make)((m.m[0][2] - m.m[2][0]) * d, (m.m[0][1] + m.m[1][0]) * d, RC(0.5) * r,
                     (m.m[1][2] + m.m[2][1]) * d);
        break;
    default:
        q = QF(make)((m.m[1][0] - m.m[0][1]) * d, (m.m[0][2] + m.m[2][0]) * d,
                     (m.m[1][2] + m.m[2][1]) * d, RC(0.5) * r);
        break;
    }
    return q;
}

/* The largest |entry| of m. */
static R LOCAL(m3_max_abs)(const M3 *m)
{
    R big = RC(0.0);
    int i, j;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            big = RFMAX(big, RFABS(m->m[i][j]));
    return big;
}

Q M3F(to_quat)(M3 m)
{
    R big;
    int i, j;
    if (!LOCAL(finite_m3)(&m))
        return LOCAL(q_nan)();
    /* A rotation has entries in [−1, 1]. Far larger ones (not a rotation:
     * any nearby rotation will do, as documented) are scaled down first
     * so that the trace and the off-diagonal sums cannot overflow; a
     * rotation keeps its bits. */
    big = LOCAL(m3_max_abs)(&m);
    if (big > RC(4.0))
        for (i = 0; i < 3; ++i)
            for (j = 0; j < 3; ++j)
                m.m[i][j] /= big;
    return LOCAL(q_canonical_sign)(LOCAL(q_normalize)(LOCAL(shepperd)(m)));
}

/*
 * Bar-Itzhack 2000 (J. Guidance, Control and Dynamics 23(6)), written for
 * libquat's active row-major convention in w, x, y, z order:
 *
 *        [ m00+m11+m22  m21−m12      m02−m20      m10−m01     ]
 *   3K = [ m21−m12      m00−m11−m22  m01+m10      m02+m20     ]
 *        [ m02−m20      m01+m10      m11−m00−m22  m12+m21     ]
 *        [ m10−m01      m02+m20      m12+m21      m22−m00−m11 ]
 *
 * For a rotation R(q), 3K = 4 q qᵀ − I (eigenvalue 1 at q, −1/3 thrice);
 * for any m, qᵀ(3K)q = 2 tr(R(q)ᵀ m) − tr m, so the dominant eigenvector
 * maximises tr(R(q)ᵀ m), i.e. minimises |R(q) − m|_F over rotations. The
 * factor 1/3 does not change the eigenvectors and is left out.
 */
Q M3F(to_quat_orthonormalize)(M3 m)
{
    double a[3][3], k[4][4], v[4], big;
    int i, j, conv;
    Q q;
    if (!LOCAL(finite_m3)(&m))
        return LOCAL(q_nan)();
    /* K is linear in m, so its eigenvectors are those of m/|m|max: the
     * scaling keeps the sums below from overflowing for huge double input. */
    big = (double)LOCAL(m3_max_abs)(&m);
    if (!(big > 1.0))
        big = 1.0;
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j)
            a[i][j] = (double)m.m[i][j] / big;
    k[0][0] = a[0][0] + a[1][1] + a[2][2];
    k[1][1] = a[0][0] - a[1][1] - a[2][2];
    k[2][2] = a[1][1] - a[0][0] - a[2][2];
    k[3][3] = a[2][2] - a[0][0] - a[1][1];
    k[0][1] = k[1][0] = a[2][1] - a[1][2];
    k[0][2] = k[2][0] = a[0][2] - a[2][0];
    k[0][3] = k[3][0] = a[1][0] - a[0][1];
    k[1][2] = k[2][1] = a[0][1] + a[1][0];
    k[1][3] = k[3][1] = a[0][2] + a[2][0];
    k[2][3] = k[3][2] = a[1][2] + a[2][1];
    (void)lq_internal_sym4_max_eigen((const double(*)[4])k, v, &conv);
    /* A zero matrix gives K = 0: every vector is an eigenvector and the
     * solver returns e0, the identity, as documented. */
    q = QF(make)((R)v[0], (R)v[1], (R)v[2], (R)v[3]);
    return LOCAL(q_canonical_sign)(LOCAL(q_normalize)(q));
}

lq_status M3F(to_quat_checked)(M3 m, R tol, Q *out)
{
    if (!out)
        return LQ_ERR_NULL_POINTER;
    if (!LOCAL(finite_m3)(&m)) {
        *out = LOCAL(q_nan)();
        return LQ_ERR_NOT_FINITE;
    }
    if (!(tol > RC(0.0)))
        tol = R_IS_FLOAT ? RC(1e-4) : RC(1e-9);
    if (!(LOCAL(m3_ortho_error)(&m) <= tol) || !(M3F(det)(m) > RC(0.0))) {
        *out = M3F(to_quat_orthonormalize)(m);
        return LQ_ERR_NOT_ROTATION;
    }
    *out = M3F(to_quat)(m);
    return LQ_OK;
}

Q M4F(to_quat)(M4 m)
{
    return M3F(to_quat)(M4F(get_mat3)(m));
}

/* ---- from two vectors --------------------------------------------------- */

/*
 * Shortest arc from u to v (both normalised): axis n = u × v / |u × v|,
 * cos(θ/2) = |u + v| / 2, sin(θ/2) = |v − u| / 2. All three are computed
 * from differences that are exact or nearly so where they matter:
 * u × v = u × (v − u) near parallel and u × (v + u) near antiparallel, so
 * the axis keeps full relative accuracy in both limits (the textbook
 * (1 + u·v, u × v) loses the axis near antiparallel).
 */
Q QF(from_two_vectors)(V3 u, V3 v)
{
    V3 uu, vv, sum, diff, axis;
    /* Initialised only for gcc -O3, which cannot see that v3_unit writes
     * it on every path that reads it. */
    V3 n = {RC(0.0), RC(0.0), RC(0.0)};
    R c, hc, hs;
    if (!LOCAL(v3_finite)(u) || !LOCAL(v3_finite)(v))
        return LOCAL(q_nan)();
    if (LOCAL(v3_norm)(u) < R_MIN_NORMAL || LOCAL(v3_norm)(v) < R_MIN_NORMAL ||
        !LOCAL(v3_unit)(u, &uu) || !LOCAL(v3_unit)(v, &vv))
        return QF(identity)();
    c = LOCAL(v3_dot)(uu, vv);
    sum = LOCAL(v3_make)(vv.x + uu.x, vv.y + uu.y, vv.z + uu.z);
    diff = LOCAL(v3_make)(vv.x - uu.x, vv.y - uu.y, vv.z - uu.z);
    axis = LOCAL(v3_cross)(uu, c >= RC(0.0) ? diff : sum);
    hc = RC(0.5) * LOCAL(v3_norm)(sum);
    hs = RC(0.5) * LOCAL(v3_norm)(diff);
    if (!LOCAL(v3_unit)(axis, &n)) {
        V3 e;
        R ax, ay, az;
        if (c >= RC(0.0))
            return QF(identity)();
        /* Exactly antiparallel: any axis ⟂ u is a shortest arc. Take u ×
         * (the coordinate axis of u's smallest component), which is at
         * least √(2/3) long, so the choice is well conditioned and depends
         * on u alone. */
        ax = RFABS(uu.x);
        ay = RFABS(uu.y);
        az = RFABS(uu.z);
        if (ax <= ay && ax <= az)
            e = LOCAL(v3_make)(RC(1.0), RC(0.0), RC(0.0));
        else if (ay <= az)
            e = LOCAL(v3_make)(RC(0.0), RC(1.0), RC(0.0));
        else
            e = LOCAL(v3_make)(RC(0.0), RC(0.0), RC(1.0));
        (void)LOCAL(v3_unit)(LOCAL(v3_cross)(uu, e), &n);
        return QF(make)(RC(0.0), n.x, n.y, n.z);
    }
    return LOCAL(q_normalize)(QF(make)(hc, n.x * hs, n.y * hs, n.z * hs));
}

/* ---- adapters ----------------------------------------------------------- */

Q QF(load_xyzw)(const R xyzw[4])
{
    return QF(make)(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

void QF(store_xyzw)(Q q, R xyzw[4])
{
    xyzw[0] = q.x;
    xyzw[1] = q.y;
    xyzw[2] = q.z;
    xyzw[3] = q.w;
}

Q QF(load_wxyz)(const R wxyz[4])
{
    return QF(make)(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

void QF(store_wxyz)(Q q, R wxyz[4])
{
    wxyz[0] = q.w;
    wxyz[1] = q.x;
    wxyz[2] = q.y;
    wxyz[3] = q.z;
}

/* JPL (x, y, z, w) ↔ Hamilton (w, −x, −y, −z); the map is its own inverse
 * up to the reordering (Sommer et al. 2018, "Why and how to avoid the
 * flipped quaternion multiplication", eq. 11). */
Q QF(from_jpl)(const R jpl_xyzw[4])
{
    return QF(make)(jpl_xyzw[3], -jpl_xyzw[0], -jpl_xyzw[1], -jpl_xyzw[2]);
}

void QF(to_jpl)(Q q, R jpl_xyzw[4])
{
    jpl_xyzw[0] = -q.x;
    jpl_xyzw[1] = -q.y;
    jpl_xyzw[2] = -q.z;
    jpl_xyzw[3] = q.w;
}

M3 M3F(from_colmajor)(const R a[9])
{
    M3 m;
    int r, c;
    for (r = 0; r < 3; ++r)
        for (c = 0; c < 3; ++c)
            m.m[r][c] = a[c * 3 + r];
    return m;
}

void M3F(to_colmajor)(M3 m, R a[9])
{
    int r, c;
    for (r = 0; r < 3; ++r)
        for (c = 0; c < 3; ++c)
            a[c * 3 + r] = m.m[r][c];
}

M4 M4F(from_colmajor)(const R a[16])
{
    M4 m;
    int r, c;
    for (r = 0; r < 4; ++r)
        for (c = 0; c < 4; ++c)
            m.m[r][c] = a[c * 4 + r];
    return m;
}

void M4F(to_colmajor)(M4 m, R a[16])
{
    int r, c;
    for (r = 0; r < 4; ++r)
        for (c = 0; c < 4; ++c)
            a[c * 4 + r] = m.m[r][c];
}

M3 M3F(from_rowmajor)(const R a[9])
{
    M3 m;
    int r, c;
    for (r = 0; r < 3; ++r)
        for (c = 0; c < 3; ++c)
            m.m[r][c] = a[r * 3 + c];
    return m;
}

void M3F(to_rowmajor)(M3 m, R a[9])
{
    int r, c;
    for (r = 0; r < 3; ++r)
        for (c = 0; c < 3; ++c)
            a[r * 3 + c] = m.m[r][c];
}

M4 M4F(from_rowmajor)(const R a[16])
{
    M4 m;
    int r, c;
    for (r = 0; r < 4; ++r)
        for (c = 0; c < 4; ++c)
            m.m[r][c] = a[r * 4 + c];
    return m;
}

void M4F(to_rowmajor)(M4 m, R a[16])
{
    int r, c;
    for (r = 0; r < 4; ++r)
        for (c = 0; c < 4; ++c)
            a[r * 4 + c] = m.m[r][c];
}
