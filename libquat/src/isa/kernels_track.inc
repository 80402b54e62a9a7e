/*
 * kernels_track.inc — sampling a keyframe track at n times
 * (lq_batch?_sample_track) with this ISA's interpolation kernels. Part of
 * kernels.inc's polynomial kernels; compiled once per precision.
 *
 * The samples go in chunks: for each sample the segment and its local
 * parameter u come from the scalar kernel's own search (track_common.inc,
 * so segment and u are those of the scalar path bit for bit; the previous
 * sample's segment is tried first), the
 * segment's keys are copied into packed chunk arrays, and the chunk is
 * interpolated by the block kernels: k_nlerp (bit-identical to the core),
 * k_slerp, or for squad Shoemake's three slerps
 *   squad(a, s_a, s_b, b; u) = slerp_long(slerp_long(a, b, u),
 *                                         slerp_long(s_a, s_b, u), 2u(1 − u))
 * (lq_quat?_squad, in its order). Control points are computed once per
 * segment run, as in the scalar kernel. For slerp the keys are not
 * copied: a block whose samples all lie in one segment takes slerp's
 * per-pair part from that segment's k_arc_pair, computed once per
 * segment run (the same numbers k_slerp computes, so the same result bit
 * for bit, with most of the work gone: n = 1000 sorted samples over 16
 * keys, ns per sample, float / double: scalar 41.8 -> 14.2 / 58 -> 29,
 * SSE2 13.5 -> 7.0 / 34.6 -> 20.2, AVX2 7.4 -> 4.7 / 15.6 -> 8.3,
 * AVX-512 5.5 -> 4.2 / 10.4 -> 6.9); other blocks copy their keys and
 * go through k_slerp. A NaN time gives the NaN
 * quaternion; a track of one key gives that key normalised, both as in
 * the scalar kernel. Bounds: those of the interpolation kernels used
 * (batch.h).
 */
#include "track_common.inc"

/* Samples per chunk: the squad buffers take 16·LQ_TRACK_CHUNK + 2·LQ_TRACK_CHUNK reals. */
#define LQ_TRACK_CHUNK 64

static void LOCAL(k_sample_track)(const R *kt, const R *keys, size_t nk, lq_track_interp method, const R *times,
                                  R *o, size_t os, size_t n)
{
    R qa[4 * LQ_TRACK_CHUNK], qb[4 * LQ_TRACK_CHUNK], u[LQ_TRACK_CHUNK];
    R ca[4 * LQ_TRACK_CHUNK], cb[4 * LQ_TRACK_CHUNK], pa[4 * LQ_TRACK_CHUNK], pb[4 * LQ_TRACK_CHUNK];
    R w[LQ_TRACK_CHUNK];
    size_t seg[LQ_TRACK_CHUNK];
    size_t ctrl_k = (size_t)-1, pair_k = (size_t)-1, i = 0, hint = 0;
    Q ctrl_a = QF(identity)(), ctrl_b = QF(identity)();
    LOCAL(k_arc_pair) pair;
    memset(&pair, 0, sizeof pair); /* computed before its first use (pair_k) */
    if (nk == 1) {
        KS(sample_track)(kt, keys, nk, method, times, o, os, n);
        return;
    }
    while (i < n) {
        const size_t m = n - i < LQ_TRACK_CHUNK ? n - i : LQ_TRACK_CHUNK;
        size_t j;
        for (j = 0; j < m; ++j) {
            const R t = times[i + j];
            /* A NaN time samples the first key here and is overwritten below. */
            size_t k = 0;
            if (t != t)
                u[j] = RC(0.0);
            else
                k = hint = LOCAL(track_segment_hint)(kt, nk, t, &u[j], hint);
            seg[j] = k;
            if (method == LQ_TRACK_SLERP)
                continue;
            LOCAL(st_q)(qa + 4 * j, LOCAL(ld_q)(keys + 4 * k));
            LOCAL(st_q)(qb + 4 * j, LOCAL(ld_q)(keys + 4 * (k + 1)));
            if (method == LQ_TRACK_SQUAD) {
                if (k != ctrl_k) {
                    ctrl_a = LOCAL(track_control)(keys, nk, k);
                    ctrl_b = LOCAL(track_control)(keys, nk, k + 1);
                    ctrl_k = k;
                }
                LOCAL(st_q)(ca + 4 * j, ctrl_a);
                LOCAL(st_q)(cb + 4 * j, ctrl_b);
                w[j] = RC(2.0) * u[j] * (RC(1.0) - u[j]);
            }
        }
        if (method == LQ_TRACK_NLERP) {
            LOCAL(k_nlerp)(qa, 4, qb, 4, u, o + i * os, os, m);
        } else if (method == LQ_TRACK_SQUAD) {
            LOCAL(k_slerp_long)(qa, 4, qb, 4, u, pa, 4, m);
            LOCAL(k_slerp_long)(ca, 4, cb, 4, u, pb, 4, m);
            LOCAL(k_slerp_long)(pa, 4, pb, 4, w, o + i * os, os, m);
        } else if (m < VW) {
            for (j = 0; j < m; ++j) {
                LOCAL(st_q)(qa + 4 * j, LOCAL(ld_q)(keys + 4 * seg[j]));
                LOCAL(st_q)(qb + 4 * j, LOCAL(ld_q)(keys + 4 * (seg[j] + 1)));
            }
            LOCAL(k_slerp)(qa, 4, qb, 4, u, o + i * os, os, m);
        } else {
            /* k_slerp's blocks (the last one the chunk's last VW samples),
             * each with the pair's part computed once per segment where
             * all its samples share one, else k_slerp on the block. */
            size_t b0 = 0;
            for (;;) {
                const size_t k = seg[b0];
                size_t l = 1;
                while (l < VW && seg[b0 + l] == k)
                    ++l;
                if (l == VW && k != pair_k) {
                    LOCAL(k_arc_pair_of)(LOCAL(ld_q)(keys + 4 * k), LOCAL(ld_q)(keys + 4 * (k + 1)), &pair);
                    pair_k = k;
                }
                if (l < VW || !LOCAL(k_arc_pair_block)(&pair, u + b0, o + (i + b0) * os, os)) {
                    for (l = 0; l < VW; ++l) {
                        LOCAL(st_q)(qa + 4 * l, LOCAL(ld_q)(keys + 4 * seg[b0 + l]));
                        LOCAL(st_q)(qb + 4 * l, LOCAL(ld_q)(keys + 4 * (seg[b0 + l] + 1)));
                    }
                    LOCAL(k_slerp)(qa, 4, qb, 4, u + b0, o + (i + b0) * os, os, VW);
                }
                if (b0 + VW == m)
                    break;
                b0 = b0 + 2 * VW <= m ? b0 + VW : m - VW;
            }
        }
        for (j = 0; j < m; ++j)
            if (times[i + j] != times[i + j]) {
                const R nan = (R)NAN;
                LOCAL(st_q)(o + (i + j) * os, QF(make)(nan, nan, nan, nan));
            }
        i += m;
    }
}

#undef LQ_TRACK_CHUNK
