/*
 * scalar_kernels.inc — loops that call the scalar core function on each
 * element, for the ops whose kernels hand whole calls or blocks to the
 * core (a block with a lane outside the kernel's range, an invalid Euler
 * convention, a track of one key) and for the scalar table's
 * from_euler. Compiled once per precision by scalar_loops.c, in one unit
 * with the core.
 */
#include "elem.inc"
#include "track_common.inc"

void KS(sample_track)(const R *kt, const R *keys, size_t nk, lq_track_interp method, const R *times, R *o,
                      size_t os, size_t n)
{
    size_t i;
    /* Squad's control points of the segment last used: samples usually
     * come in time order, so each pair is computed once per segment run
     * instead of per sample. */
    size_t ctrl_k = (size_t)-1, hint = 0;
    Q ctrl_a = QF(identity)(), ctrl_b = QF(identity)();
    for (i = 0; i < n; ++i) {
        R t = times[i];
        Q r;
        if (t != t) {
            R nan = (R)NAN;
            r = QF(make)(nan, nan, nan, nan);
        } else if (nk == 1) {
            r = QF(normalize)(LOCAL(ld_q)(keys));
        } else {
            R u;
            size_t k = hint = LOCAL(track_segment_hint)(kt, nk, t, &u, hint);
            Q a = LOCAL(ld_q)(keys + 4 * k);
            Q b = LOCAL(ld_q)(keys + 4 * (k + 1));
            if (method == LQ_TRACK_NLERP) {
                r = QF(nlerp)(a, b, u);
            } else if (method == LQ_TRACK_SQUAD) {
                LOCAL(track_controls)(keys, nk, k, &ctrl_k, &ctrl_a, &ctrl_b);
                r = QF(squad)(a, ctrl_a, ctrl_b, b, u);
            } else {
                r = QF(slerp)(a, b, u);
            }
        }
        LOCAL(st_q)(o + i * os, r);
    }
}

void KS(to_mat3)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    size_t i;
    int r, c;
    for (i = 0; i < n; ++i) {
        M3 m = QF(to_mat3)(LOCAL(ld_q)(q + i * qs));
        for (r = 0; r < 3; ++r)
            for (c = 0; c < 3; ++c)
                o[i * os + (size_t)(3 * r + c)] = m.m[r][c];
    }
}

void KS(to_mat4)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    size_t i;
    int r, c;
    for (i = 0; i < n; ++i) {
        M4 m = QF(to_mat4)(LOCAL(ld_q)(q + i * qs));
        for (r = 0; r < 4; ++r)
            for (c = 0; c < 4; ++c)
                o[i * os + (size_t)(4 * r + c)] = m.m[r][c];
    }
}

void KS(mat3_to_quat)(const R *m, size_t ms, R *o, size_t os, size_t n)
{
    size_t i;
    int r, c;
    for (i = 0; i < n; ++i) {
        M3 a;
        for (r = 0; r < 3; ++r)
            for (c = 0; c < 3; ++c)
                a.m[r][c] = m[i * ms + (size_t)(3 * r + c)];
        LOCAL(st_q)(o + i * os, M3F(to_quat)(a));
    }
}

/* The core's from_euler with the convention decoded once per call, for
 * the scalar table: the axes and the placement of the vector part are
 * loop constants, and σ and the proper/Tait–Bryan choice are compile-time
 * constants of four copies of the loop, so each element is its three
 * sine-cosine pairs, the product and the sign, in the fewest
 * instructions (at width 1 the loop is bound by how many it issues, so
 * every one counts). The same operations as lq_quat?_from_euler, so the
 * same bits. The finiteness check is not on the common path: a
 * non-finite angle makes every component NaN (each one has a factor of
 * each pair), and so does the result test below, whose other path then
 * returns the core's NaN; so such an angle reaches libm's sin and cos,
 * which return NaN and may set errno, as C allows any call to. */
LQ_ALWAYS_INLINE void LOCAL(fe_loop)(const R *a, size_t as, const int ax[3], int rev, R sigma, int proper, R *o,
                                     size_t os, size_t n)
{
    const size_t in0 = rev ? 2 : 0, in2 = rev ? 0 : 2;
    const size_t slot_i = (size_t)(1 + ax[0]), slot_j = (size_t)(1 + ax[1]);
    const size_t slot_k = (size_t)(1 + (3 - ax[0] - ax[1]));
    size_t i;
    for (i = 0; i < n; ++i) {
        const R *ai = a + i * as;
        R *oi = o + i * os;
        R e[3], v[4];
        Q t;
        e[0] = ai[in0];
        e[1] = ai[1];
        e[2] = ai[in2];
        t = LOCAL(axis_product3_ijk)(sigma, proper, e);
        /* All four components non-zero and none NaN, in one test: the
         * product is 0 only if a factor is (or it underflows, which the
         * other path also handles) and NaN if one is. */
        if (RFABS(t.w * t.x * t.y * t.z) > RC(0.0)) {
            /* q_canonical_sign_finite's fast case (euler.inc), placed */
            oi[0] = RFABS(t.w);
            oi[slot_i] = LOCAL(flip_sign)(t.x, t.w);
            oi[slot_j] = LOCAL(flip_sign)(t.y, t.w);
            oi[slot_k] = LOCAL(flip_sign)(t.z, t.w);
            continue;
        }
        if (!(LOCAL(finite)(e[0]) && LOCAL(finite)(e[1]) && LOCAL(finite)(e[2]))) {
            LOCAL(st_q)(oi, LOCAL(q_nan)());
            continue;
        }
        v[0] = t.w;
        v[slot_i] = t.x;
        v[slot_j] = t.y;
        v[slot_k] = t.z;
        LOCAL(st_q)(oi, LOCAL(q_canonical_sign)(QF(make)(v[0], v[1], v[2], v[3])));
    }
}

void KS(from_euler)(const R *a, size_t as, lq_euler conv, R *o, size_t os, size_t n)
{
    size_t i;
    int ax[3], rev;
    if (lq_euler_axes(conv, ax) != LQ_OK) {
        for (i = 0; i < n; ++i)
            LOCAL(st_q)(o + i * os, LOCAL(q_nan)());
        return;
    }
    /* An extrinsic sequence is the intrinsic one with axes and angles
     * reversed (euler.inc). */
    rev = !lq_euler_is_intrinsic(conv);
    if (rev) {
        int t = ax[0];
        ax[0] = ax[2];
        ax[2] = t;
    }
    if (LOCAL(axis_sigma)(ax) > RC(0.0)) {
        if (ax[2] == ax[0])
            LOCAL(fe_loop)(a, as, ax, rev, RC(1.0), 1, o, os, n);
        else
            LOCAL(fe_loop)(a, as, ax, rev, RC(1.0), 0, o, os, n);
    } else {
        if (ax[2] == ax[0])
            LOCAL(fe_loop)(a, as, ax, rev, RC(-1.0), 1, o, os, n);
        else
            LOCAL(fe_loop)(a, as, ax, rev, RC(-1.0), 0, o, os, n);
    }
}

lq_status KS(to_euler)(const R *q, size_t qs, lq_euler conv, R *ang, size_t as, int *gimbal, size_t n)
{
    size_t i;
    lq_status first = LQ_OK;
    for (i = 0; i < n; ++i) {
        R e[3] = {RC(0.0), RC(0.0), RC(0.0)};
        int g = 0;
        lq_status s = QF(to_euler)(LOCAL(ld_q)(q + i * qs), conv, e, &g);
        if (s != LQ_OK && first == LQ_OK)
            first = s;
        ang[i * as] = e[0];
        ang[i * as + 1] = e[1];
        ang[i * as + 2] = e[2];
        if (gimbal)
            gimbal[i] = g;
    }
    return first;
}

void KS(angular_distance)(const R *a, size_t as, const R *b, size_t bs, R *o, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        o[i] = QF(angular_distance)(LOCAL(ld_q)(a + i * as), LOCAL(ld_q)(b + i * bs));
}
