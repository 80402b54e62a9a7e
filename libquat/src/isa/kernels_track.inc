/*
 * kernels_track.inc — sampling a keyframe track at n times
 * (lq_batch?_sample_track) with this ISA's interpolation kernels. Part of
 * kernels.inc's polynomial kernels; compiled once per precision.
 *
 * The samples go in chunks: for each sample the segment and its local
 * parameter u come from the scalar kernel's own search (track_common.inc,
 * so segment and u are those of the scalar path bit for bit; the previous
 * sample's segment is tried first), for nlerp and squad the segment's
 * keys are copied into packed chunk arrays, and the chunk is
 * interpolated by the block kernels: k_nlerp (bit-identical to the core),
 * k_slerp, or for squad Shoemake's three slerps
 *   squad(a, s_a, s_b, b; u) = slerp_long(slerp_long(a, b, u),
 *                                         slerp_long(s_a, s_b, u), 2u(1 − u))
 * (lq_quat?_squad, in its order). Control points are computed once per
 * segment run, as in the scalar kernel. The slerps between a segment's
 * ends (slerp's keys; squad's keys and its control points) go through
 * track_arc: a block whose samples all lie in one segment takes slerp's
 * per-pair part from that segment's k_arc_pair, computed once per
 * segment run (the same numbers k_slerp computes, so the same result bit
 * for bit, with most of the work gone); other blocks go through k_slerp.
 * n = 1000 sorted samples over 16 keys, ns per sample, float / double:
 * slerp, random keys: scalar 41.8 -> 14.2 / 58 -> 29, SSE2 13.5 -> 7.0 /
 * 34.6 -> 20.2, AVX2 7.4 -> 4.7 / 15.6 -> 8.3, AVX-512 5.5 -> 4.2 / 10.4
 * -> 6.9; squad, keys 20° apart: scalar 82.6 -> 56.6 / 132 -> 106, SSE2
 * 29.3 -> 23.1 / 82 -> 68, AVX2 15.5 -> 13.5 / 35.9 -> 29.6, AVX-512
 * 12.0 -> 11.3 / 23.7 -> 20.6 (squad's outer slerp, between per-sample
 * ends, is k_slerp_long's). A NaN time gives the NaN
 * quaternion; a track of one key gives that key normalised, both as in
 * the scalar kernel. Bounds: those of the interpolation kernels used
 * (batch.h).
 */
#include "track_common.inc"

/* Samples per chunk: the squad buffers take 16·LQ_TRACK_CHUNK + 2·LQ_TRACK_CHUNK reals. */
#define LQ_TRACK_CHUNK 64

/* The cached pair part of one segment's arc (k_arc_pair), for segment k. */
typedef struct LOCAL(track_pair) {
    size_t k;
    LOCAL(k_arc_pair) p;
} LOCAL(track_pair);

/* slerp (shortest) or slerp_long of the chunk's m samples, sample j
 * between the ends of its segment seg[j] at u[j], into o (stride os),
 * exactly as k_slerp_gen(a, 4, b, 4, u, o, os, m) computes it: its
 * blocks, the last one the last VW samples. A block whose samples share
 * one segment takes the pair's part from *cache (recomputed when the
 * segment changes); other blocks, and chunks shorter than VW, go through
 * k_slerp_gen on the samples' ends in a and b. filled: a and b hold every
 * sample's ends already; else the ends are keys k and k + 1, and a and b
 * are scratch filled where needed. */
/* Samples [from, from + count) of a and b: the ends of their segments. */
static void LOCAL(track_fill_ends)(const size_t *seg, const R *keys, R *a, R *b, size_t from, size_t count)
{
    size_t l;
    for (l = from; l < from + count; ++l) {
        LOCAL(st_q)(a + 4 * l, LOCAL(ld_q)(keys + 4 * seg[l]));
        LOCAL(st_q)(b + 4 * l, LOCAL(ld_q)(keys + 4 * (seg[l] + 1)));
    }
}

static void LOCAL(track_arc)(const size_t *seg, size_t m, const R *u, const R *keys, R *a, R *b, int filled,
                             int shortest, R *o, size_t os, LOCAL(track_pair) *cache)
{
    size_t b0 = 0, l;
    if (m < VW) {
        if (!filled)
            LOCAL(track_fill_ends)(seg, keys, a, b, 0, m);
        if (shortest)
            LOCAL(k_slerp)(a, 4, b, 4, u, o, os, m);
        else
            LOCAL(k_slerp_long)(a, 4, b, 4, u, o, os, m);
        return;
    }
    for (;;) {
        const size_t k = seg[b0];
        for (l = 1; l < VW && seg[b0 + l] == k; ++l)
            ;
        if (l == VW && k != cache->k) {
            const R *ea = filled ? a + 4 * b0 : keys + 4 * k, *eb = filled ? b + 4 * b0 : keys + 4 * (k + 1);
            LOCAL(k_arc_pair_of)(LOCAL(ld_q)(ea), LOCAL(ld_q)(eb), shortest, &cache->p);
            cache->k = k;
        }
        if (l < VW || !LOCAL(k_arc_pair_block)(&cache->p, u + b0, o + b0 * os, os)) {
            if (!filled)
                LOCAL(track_fill_ends)(seg, keys, a, b, b0, VW);
            if (shortest)
                LOCAL(k_slerp)(a + 4 * b0, 4, b + 4 * b0, 4, u + b0, o + b0 * os, os, VW);
            else
                LOCAL(k_slerp_long)(a + 4 * b0, 4, b + 4 * b0, 4, u + b0, o + b0 * os, os, VW);
        }
        if (b0 + VW == m)
            return;
        b0 = b0 + 2 * VW <= m ? b0 + VW : m - VW;
    }
}

static void LOCAL(k_sample_track)(const R *kt, const R *keys, size_t nk, lq_track_interp method, const R *times,
                                  R *o, size_t os, size_t n)
{
    R qa[4 * LQ_TRACK_CHUNK], qb[4 * LQ_TRACK_CHUNK], u[LQ_TRACK_CHUNK];
    R ca[4 * LQ_TRACK_CHUNK], cb[4 * LQ_TRACK_CHUNK], pa[4 * LQ_TRACK_CHUNK], pb[4 * LQ_TRACK_CHUNK];
    R w[LQ_TRACK_CHUNK];
    size_t seg[LQ_TRACK_CHUNK];
    size_t ctrl_k = (size_t)-1, i = 0, hint = 0;
    Q ctrl_a = QF(identity)(), ctrl_b = QF(identity)();
    /* The arcs between keys and, for squad, between control points. */
    LOCAL(track_pair) key_arc, ctrl_arc;
    memset(&key_arc, 0, sizeof key_arc);
    memset(&ctrl_arc, 0, sizeof ctrl_arc);
    key_arc.k = ctrl_arc.k = (size_t)-1;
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
                LOCAL(track_controls)(keys, nk, k, &ctrl_k, &ctrl_a, &ctrl_b);
                LOCAL(st_q)(ca + 4 * j, ctrl_a);
                LOCAL(st_q)(cb + 4 * j, ctrl_b);
                w[j] = RC(2.0) * u[j] * (RC(1.0) - u[j]);
            }
        }
        if (method == LQ_TRACK_NLERP) {
            LOCAL(k_nlerp)(qa, 4, qb, 4, u, o + i * os, os, m);
        } else if (method == LQ_TRACK_SQUAD) {
            LOCAL(track_arc)(seg, m, u, keys, qa, qb, 1, 0, pa, 4, &key_arc);
            LOCAL(track_arc)(seg, m, u, keys, ca, cb, 1, 0, pb, 4, &ctrl_arc);
            LOCAL(k_slerp_long)(pa, 4, pb, 4, w, o + i * os, os, m);
        } else {
            LOCAL(track_arc)(seg, m, u, keys, qa, qb, 0, 1, o + i * os, os, &key_arc);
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
