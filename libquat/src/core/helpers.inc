/*
 * helpers.inc — small file-static helpers shared by the core modules,
 * compiled once per precision with each module (see real.h). Included at
 * the top of a module's body; static inline so that a module that does
 * not use one of them gets no warning and no copy. Guarded per precision:
 * the core is compiled as one translation unit (src/scalar_unit.c), where
 * every module includes this file.
 */
#include <stdint.h>
#include <string.h>

#if (R_IS_FLOAT && !defined(LQ_HELPERS_FLOAT)) || (!R_IS_FLOAT && !defined(LQ_HELPERS_DOUBLE))
#if R_IS_FLOAT
#define LQ_HELPERS_FLOAT
#else
#define LQ_HELPERS_DOUBLE
#endif

/* fmax(a, b) (RFMAX) without the call into libm, which compilers keep on
 * x86 because no instruction has fmax's rule for NaN: the larger of a and
 * b, and the other one when one of them is NaN. */
static inline R LOCAL(fmax)(R a, R b)
{
    return (a > b || b != b) ? a : b;
}

/* false for NaN and ±∞ */
static inline int LOCAL(finite)(R x)
{
    return RFABS(x) <= R_MAX;
}

static inline int LOCAL(v3_finite)(V3 v)
{
    return LOCAL(finite)(v.x) && LOCAL(finite)(v.y) && LOCAL(finite)(v.z);
}

static inline int LOCAL(q_finite)(Q q)
{
    return LOCAL(finite)(q.w) && LOCAL(finite)(q.x) && LOCAL(finite)(q.y) && LOCAL(finite)(q.z);
}

/* The all-NaN quaternion: the documented result of non-finite input. */
static inline Q LOCAL(q_nan)(void)
{
    R nan = (R)NAN;
    return QF(make)(nan, nan, nan, nan);
}

/* x with its sign bit flipped where s's is set: x·sign(s) for
 * non-NaN x, as one logical operation on the bits. */
static inline R LOCAL(flip_sign)(R x, R s)
{
#if R_IS_FLOAT
    uint32_t a, b;
    const uint32_t sign_bit = (uint32_t)1 << 31;
#else
    uint64_t a, b;
    const uint64_t sign_bit = (uint64_t)1 << 63;
#endif
    memcpy(&a, &x, sizeof a);
    memcpy(&b, &s, sizeof b);
    a ^= b & sign_bit;
    memcpy(&x, &a, sizeof x);
    return x;
}

/* Canonical sign of a quaternion with no natural sign (DESIGN.md §3.7):
 * w >= 0, and for w == 0 the first non-zero of x, y, z positive. Adding
 * +0 turns the −0s that a negation produces into +0, so the rule also
 * holds bitwise. The negation is a multiply by ±1 (exact, the same bits),
 * not a branch: the sign of w is a coin toss for random rotations. For
 * the usual non-zero, non-NaN w that factor is w's sign, copied (two bit
 * operations, where a compare and a table look-up took a longer chain). */
static inline Q LOCAL(q_canonical_sign)(Q q)
{
    static const R sign[2] = {RC(1.0), RC(-1.0)};
    R s;
    if (q.w != q.w) /* NaN: no flip */
        s = RC(1.0);
    else if (q.w != RC(0.0))
        s = RCOPYSIGN(RC(1.0), q.w);
    else if (q.x != RC(0.0))
        s = sign[q.x < RC(0.0)];
    else if (q.y != RC(0.0))
        s = sign[q.y < RC(0.0)];
    else
        s = sign[q.z < RC(0.0)];
    return QF(make)(q.w * s + RC(0.0), q.x * s + RC(0.0), q.y * s + RC(0.0), q.z * s + RC(0.0));
}

/* |q| and q/|q| on their common path, where no square over- or
 * underflows, and lq_quat?_norm / _normalize otherwise: the same operations
 * as those functions, so the same results, but inlined where a module
 * calls them per element (slerp calls them five times). */
static inline R LOCAL(q_norm)(Q q)
{
    R n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (n2 >= R_MIN_NORMAL && n2 <= R_MAX)
        return RSQRT(n2);
    return QF(norm)(q);
}

static inline Q LOCAL(q_normalize)(Q q)
{
    R n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (n2 >= R_MIN_NORMAL && n2 <= R_MAX) {
        R n = RSQRT(n2);
        return QF(make)(q.w / n, q.x / n, q.y / n, q.z / n);
    }
    return QF(normalize)(q);
}

static inline V3 LOCAL(v3_make)(R x, R y, R z)
{
    V3 v;
    v.x = x;
    v.y = y;
    v.z = z;
    return v;
}

static inline V3 LOCAL(v3_cross)(V3 a, V3 b)
{
    return LOCAL(v3_make)(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

static inline R LOCAL(v3_dot)(V3 a, V3 b)
{
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/* max |mᵀm − I|; NaN when m holds a NaN or an infinity (fmax would drop
 * a NaN, so it is kept explicitly and the caller's `<= tol` test fails). */
static inline R LOCAL(m3_ortho_error)(const M3 *m)
{
    R err = RC(0.0);
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            R s = (i == j) ? -RC(1.0) : RC(0.0);
            for (k = 0; k < 3; ++k)
                s += m->m[k][i] * m->m[k][j];
            s = RFABS(s);
            err = (s > err || s != s) ? s : err;
        }
    }
    return err;
}

#endif /* once per precision */
