/*
 * track_common.inc — what the scalar and the SIMD track-sampling kernels
 * share: the segment search and squad's control points, so both pick the
 * same segment, parameter and control points for every sample. Compiled
 * once per precision; the guard keeps one copy per precision pass.
 */
#if R_IS_FLOAT && !defined(LQ_TRACK_COMMON_INC_F_)
#  define LQ_TRACK_COMMON_INC_F_
#  define LQ_TRACK_COMMON_INC_BODY_
#elif !R_IS_FLOAT && !defined(LQ_TRACK_COMMON_INC_D_)
#  define LQ_TRACK_COMMON_INC_D_
#  define LQ_TRACK_COMMON_INC_BODY_
#endif
#ifdef LQ_TRACK_COMMON_INC_BODY_
#undef LQ_TRACK_COMMON_INC_BODY_
/* Shoemake's control point of key j, the end key standing in for a
 * missing neighbour. */
static Q LOCAL(track_control)(const R *keys, size_t nk, size_t j)
{
    size_t jp = j > 0 ? j - 1 : 0;
    size_t jn = j + 1 < nk ? j + 1 : nk - 1;
    return QF(squad_control)(LOCAL(ld_q)(keys + 4 * jp), LOCAL(ld_q)(keys + 4 * j), LOCAL(ld_q)(keys + 4 * jn));
}

/* Squad's control points of segment k (those of keys k and k + 1) in
 * *ca and *cb, for the segment *ctrl_k they hold ((size_t)−1: none yet):
 * kept when k is that segment, and when k is the next one the second
 * becomes the first, so samples in time order compute one control point
 * per segment instead of two. */
static void LOCAL(track_controls)(const R *keys, size_t nk, size_t k, size_t *ctrl_k, Q *ca, Q *cb)
{
    if (k == *ctrl_k)
        return;
    if (*ctrl_k != (size_t)-1 && k == *ctrl_k + 1)
        *ca = *cb;
    else
        *ca = LOCAL(track_control)(keys, nk, k);
    *cb = LOCAL(track_control)(keys, nk, k + 1);
    *ctrl_k = k;
}

/* Segment k (key_times[k] <= t < key_times[k+1]) by bisection, and the
 * local parameter u; clamped to u = 0 / u = 1 outside the track. */
static size_t LOCAL(track_segment)(const R *kt, size_t nk, R t, R *u)
{
    size_t lo = 0, hi = nk - 1;
    if (!(t > kt[0])) {
        *u = RC(0.0);
        return 0;
    }
    if (t >= kt[nk - 1]) {
        *u = RC(1.0);
        return nk - 2;
    }
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (kt[mid] <= t)
            lo = mid;
        else
            hi = mid;
    }
    *u = (t - kt[lo]) / (kt[lo + 1] - kt[lo]);
    return lo;
}

/* track_segment with a hint: samples usually come in time order, so the
 * segment of the previous sample is tried first (same segment and u as
 * track_segment: for strictly increasing key times the segment holding t
 * is unique, and u is computed from it the same way). */
static size_t LOCAL(track_segment_hint)(const R *kt, size_t nk, R t, R *u, size_t hint)
{
    if (hint + 1 < nk && t > kt[0] && t < kt[nk - 1] && kt[hint] <= t && t < kt[hint + 1]) {
        *u = (t - kt[hint]) / (kt[hint + 1] - kt[hint]);
        return hint;
    }
    return LOCAL(track_segment)(kt, nk, t, u);
}
#endif /* LQ_TRACK_COMMON_INC_BODY_ */
