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
                if (k != ctrl_k) {
                    ctrl_a = LOCAL(track_control)(keys, nk, k);
                    ctrl_b = LOCAL(track_control)(keys, nk, k + 1);
                    ctrl_k = k;
                }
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

void KS(from_euler)(const R *a, size_t as, lq_euler conv, R *o, size_t os, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        R ang[3];
        ang[0] = a[i * as];
        ang[1] = a[i * as + 1];
        ang[2] = a[i * as + 2];
        LOCAL(st_q)(o + i * os, QF(from_euler)(ang, conv));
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
