/*
 * batch_api.inc — the batch entry points (batch.h) for one precision:
 * check the arguments once, in the documented order (n, enums, NULL,
 * strides, overlap), then hand the call to the active kernel table.
 * Compiled once per precision by batch_api.c.
 */
#undef BF
#undef KTAB
#if R_IS_FLOAT
#  define BF(name) lq_batchf_##name
#  define KTAB lq_kernels_f
#else
#  define BF(name) lq_batchd_##name
#  define KTAB lq_kernels_d
#endif

/* n elements of `count` numbers, `stride` numbers apart. */
static lq_array_ LOCAL(arr)(const R *p, size_t count, size_t stride, size_t n)
{
    lq_array_ a;
    a.p = p;
    a.elem = count * sizeof(R);
    a.stride = stride * sizeof(R);
    a.n = n;
    return a;
}

static const KTAB *LOCAL(kt)(void)
{
    return &lq_dispatch_table()->KSUB;
}

/* Each SoA output against every input (exact in-place allowed) and
 * against the other outputs (never allowed). Every component array is n
 * packed numbers, one layout, so two of them share a number exactly when
 * their byte ranges overlap (lq_arrays_conflict's same-layout case with
 * stride = element size); tested inline, as the 38 pairs of mul_soa cost
 * more than the kernel itself at n = 1000 through the general test. */
static int LOCAL(soa_conflict)(R *const *outs, int n_out, const R *const *ins, int n_in, size_t n)
{
    const uintptr_t len = (uintptr_t)(n * sizeof(R));
    int i, j;
    for (i = 0; i < n_out; ++i) {
        const uintptr_t a = (uintptr_t)outs[i];
        for (j = 0; j < n_in; ++j) {
            const uintptr_t b = (uintptr_t)ins[j];
            if (a != b && a < b + len && b < a + len)
                return 1;
        }
        for (j = i + 1; j < n_out; ++j) {
            const uintptr_t b = (uintptr_t)outs[j];
            if (a < b + len && b < a + len)
                return 1;
        }
    }
    return 0;
}

#define LQ_STRIDE_(s, count)                                                         \
    do {                                                                             \
        lq_status st_ = lq_check_stride(&(s), (count), n, sizeof(R));                \
        if (st_ != LQ_OK)                                                            \
            return st_;                                                              \
    } while (0)

/* out (count oc, stride os) against in (count ic, stride is). */
#define LQ_CONFLICT_(o, oc, os, i, ic, is, exact) \
    lq_arrays_conflict(LOCAL(arr)((o), (oc), (os), n), LOCAL(arr)((i), (ic), (is), n), (exact))

/* ---- rotating vectors ---------------------------------------------------- */

lq_status BF(rotate)(Q q, const R *v, size_t vs, R *o, size_t os, size_t n)
{
    if (n == 0)
        return LQ_OK;
    if (!v || !o)
        return LQ_ERR_NULL_POINTER;
    LQ_STRIDE_(vs, 3);
    LQ_STRIDE_(os, 3);
    if (LQ_CONFLICT_(o, 3, os, v, 3, vs, 1))
        return LQ_ERR_OVERLAP;
    LOCAL(kt)()->rotate(q, v, vs, o, os, n);
    return LQ_OK;
}

lq_status BF(rotate_each)(const R *q, size_t qs, const R *v, size_t vs, R *o, size_t os, size_t n)
{
    if (n == 0)
        return LQ_OK;
    if (!q || !v || !o)
        return LQ_ERR_NULL_POINTER;
    LQ_STRIDE_(qs, 4);
    LQ_STRIDE_(vs, 3);
    LQ_STRIDE_(os, 3);
    if (LQ_CONFLICT_(o, 3, os, v, 3, vs, 1) || LQ_CONFLICT_(o, 3, os, q, 4, qs, 0))
        return LQ_ERR_OVERLAP;
    LOCAL(kt)()->rotate_each(q, qs, v, vs, o, os, n);
    return LQ_OK;
}

lq_status BF(rotate_soa)(Q q, CS3 v, S3 o, size_t n)
{
    if (n == 0)
        return LQ_OK;
    if (!v.x || !v.y || !v.z || !o.x || !o.y || !o.z)
        return LQ_ERR_NULL_POINTER;
    {
        R *outs[3];
        const R *ins[3];
        outs[0] = o.x, outs[1] = o.y, outs[2] = o.z;
        ins[0] = v.x, ins[1] = v.y, ins[2] = v.z;
        if (LOCAL(soa_conflict)(outs, 3, ins, 3, n))
            return LQ_ERR_OVERLAP;
    }
    LOCAL(kt)()->rotate_soa(q, v, o, n);
    return LQ_OK;
}

lq_status BF(rotate_each_soa)(CS4 q, CS3 v, S3 o, size_t n)
{
    if (n == 0)
        return LQ_OK;
    if (!q.w || !q.x || !q.y || !q.z || !v.x || !v.y || !v.z || !o.x || !o.y || !o.z)
        return LQ_ERR_NULL_POINTER;
    {
        R *outs[3];
        const R *ins[7];
        outs[0] = o.x, outs[1] = o.y, outs[2] = o.z;
        ins[0] = v.x, ins[1] = v.y, ins[2] = v.z;
        ins[3] = q.w, ins[4] = q.x, ins[5] = q.y, ins[6] = q.z;
        if (LOCAL(soa_conflict)(outs, 3, ins, 7, n))
            return LQ_ERR_OVERLAP;
    }
    LOCAL(kt)()->rotate_each_soa(q, v, o, n);
    return LQ_OK;
}

static lq_status LOCAL(transform)(M4 t, const R *p, size_t ps, R *o, size_t os, size_t n, int points)
{
    if (n == 0)
        return LQ_OK;
    if (!p || !o)
        return LQ_ERR_NULL_POINTER;
    LQ_STRIDE_(ps, 3);
    LQ_STRIDE_(os, 3);
    if (LQ_CONFLICT_(o, 3, os, p, 3, ps, 1))
        return LQ_ERR_OVERLAP;
    if (points)
        LOCAL(kt)()->transform_points(&t, p, ps, o, os, n);
    else
        LOCAL(kt)()->transform_dirs(&t, p, ps, o, os, n);
    return LQ_OK;
}

lq_status BF(transform_points)(M4 t, const R *p, size_t ps, R *o, size_t os, size_t n)
{
    return LOCAL(transform)(t, p, ps, o, os, n, 1);
}

lq_status BF(transform_dirs)(M4 t, const R *d, size_t ds, R *o, size_t os, size_t n)
{
    return LOCAL(transform)(t, d, ds, o, os, n, 0);
}

/* ---- algebra ------------------------------------------------------------- */

lq_status BF(mul)(const R *a, size_t as, const R *b, size_t bs, R *o, size_t os, size_t n)
{
    if (n == 0)
        return LQ_OK;
    if (!a || !b || !o)
        return LQ_ERR_NULL_POINTER;
    LQ_STRIDE_(as, 4);
    LQ_STRIDE_(bs, 4);
    LQ_STRIDE_(os, 4);
    if (LQ_CONFLICT_(o, 4, os, a, 4, as, 1) || LQ_CONFLICT_(o, 4, os, b, 4, bs, 1))
        return LQ_ERR_OVERLAP;
    LOCAL(kt)()->mul(a, as, b, bs, o, os, n);
    return LQ_OK;
}

lq_status BF(mul_soa)(CS4 a, CS4 b, S4 o, size_t n)
{
    if (n == 0)
        return LQ_OK;
    if (!a.w || !a.x || !a.y || !a.z || !b.w || !b.x || !b.y || !b.z || !o.w || !o.x || !o.y || !o.z)
        return LQ_ERR_NULL_POINTER;
    {
        R *outs[4];
        const R *ins[8];
        outs[0] = o.w, outs[1] = o.x, outs[2] = o.y, outs[3] = o.z;
        ins[0] = a.w, ins[1] = a.x, ins[2] = a.y, ins[3] = a.z;
        ins[4] = b.w, ins[5] = b.x, ins[6] = b.y, ins[7] = b.z;
        if (LOCAL(soa_conflict)(outs, 4, ins, 8, n))
            return LQ_ERR_OVERLAP;
    }
    LOCAL(kt)()->mul_soa(a, b, o, n);
    return LQ_OK;
}

/* Checks shared by the quaternion → quaternion maps. */
static lq_status LOCAL(check_qq)(const R *q, size_t *qs, const R *o, size_t *os, size_t n)
{
    lq_status s;
    if (!q || !o)
        return LQ_ERR_NULL_POINTER;
    if ((s = lq_check_stride(qs, 4, n, sizeof(R))) != LQ_OK || (s = lq_check_stride(os, 4, n, sizeof(R))) != LQ_OK)
        return s;
    if (LQ_CONFLICT_(o, 4, *os, q, 4, *qs, 1))
        return LQ_ERR_OVERLAP;
    return LQ_OK;
}

lq_status BF(conj)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_qq)(q, &qs, o, &os, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->conj(q, qs, o, os, n);
    return LQ_OK;
}

lq_status BF(inverse)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_qq)(q, &qs, o, &os, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->inverse(q, qs, o, os, n);
    return LQ_OK;
}

lq_status BF(normalize)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_qq)(q, &qs, o, &os, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->normalize(q, qs, o, os, n);
    return LQ_OK;
}

/* ---- interpolation ------------------------------------------------------- */

static lq_status LOCAL(check_pair_t)(const R *a, size_t *as, const R *b, size_t *bs, const R *t, const R *o,
                                     size_t *os, size_t n)
{
    lq_status s;
    if (!a || !b || !t || !o)
        return LQ_ERR_NULL_POINTER;
    if ((s = lq_check_stride(as, 4, n, sizeof(R))) != LQ_OK || (s = lq_check_stride(bs, 4, n, sizeof(R))) != LQ_OK ||
        (s = lq_check_stride(os, 4, n, sizeof(R))) != LQ_OK)
        return s;
    if (LQ_CONFLICT_(o, 4, *os, a, 4, *as, 1) || LQ_CONFLICT_(o, 4, *os, b, 4, *bs, 1) ||
        LQ_CONFLICT_(o, 4, *os, t, 1, 1, 0))
        return LQ_ERR_OVERLAP;
    return LQ_OK;
}

lq_status BF(slerp)(const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_pair_t)(a, &as, b, &bs, t, o, &os, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->slerp(a, as, b, bs, t, o, os, n);
    return LQ_OK;
}

lq_status BF(nlerp)(const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_pair_t)(a, &as, b, &bs, t, o, &os, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->nlerp(a, as, b, bs, t, o, os, n);
    return LQ_OK;
}

lq_status BF(sample_track)(const R *kt, const R *keys, size_t nk, lq_track_interp method, const R *times, R *o,
                           size_t os, size_t n)
{
    size_t k;
    unsigned m = (unsigned)method;
    if (n == 0)
        return LQ_OK;
    if (m > (unsigned)LQ_TRACK_SQUAD)
        return LQ_ERR_BAD_ARGUMENT;
    if (!kt || !keys || !times || !o)
        return LQ_ERR_NULL_POINTER;
    if (nk == 0)
        return LQ_ERR_BAD_ARGUMENT;
    LQ_STRIDE_(os, 4);
    for (k = 0; k < nk; ++k) {
        if (!(RFABS(kt[k]) <= R_MAX))
            return LQ_ERR_BAD_ARGUMENT;
        if (k > 0 && !(kt[k] > kt[k - 1]))
            return LQ_ERR_BAD_ARGUMENT;
    }
    if (nk > (SIZE_MAX / sizeof(R)) / 4)
        return LQ_ERR_BAD_ARGUMENT;
    if (lq_arrays_conflict(LOCAL(arr)(o, 4, os, n), LOCAL(arr)(keys, 4, 4, nk), 0) ||
        lq_arrays_conflict(LOCAL(arr)(o, 4, os, n), LOCAL(arr)(kt, 1, 1, nk), 0) ||
        LQ_CONFLICT_(o, 4, os, times, 1, 1, 0))
        return LQ_ERR_OVERLAP;
    LOCAL(kt)()->sample_track(kt, keys, nk, method, times, o, os, n);
    return LQ_OK;
}

/* ---- conversions --------------------------------------------------------- */

/* Checks shared by the element-type-changing maps: in (ic numbers per
 * element) → out (oc numbers); in-place is impossible, any overlap is
 * rejected. */
static lq_status LOCAL(check_map)(const R *in, size_t *is, size_t ic, const R *o, size_t *os, size_t oc, size_t n)
{
    lq_status s;
    if (!in || !o)
        return LQ_ERR_NULL_POINTER;
    if ((s = lq_check_stride(is, ic, n, sizeof(R))) != LQ_OK || (s = lq_check_stride(os, oc, n, sizeof(R))) != LQ_OK)
        return s;
    if (LQ_CONFLICT_(o, oc, *os, in, ic, *is, 0))
        return LQ_ERR_OVERLAP;
    return LQ_OK;
}

lq_status BF(to_mat3)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_map)(q, &qs, 4, o, &os, 9, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->to_mat3(q, qs, o, os, n);
    return LQ_OK;
}

lq_status BF(to_mat4)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_map)(q, &qs, 4, o, &os, 16, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->to_mat4(q, qs, o, os, n);
    return LQ_OK;
}

lq_status BF(mat3_to_quat)(const R *m, size_t ms, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if ((s = LOCAL(check_map)(m, &ms, 9, o, &os, 4, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->mat3_to_quat(m, ms, o, os, n);
    return LQ_OK;
}

lq_status BF(from_euler)(const R *a, size_t as, lq_euler conv, R *o, size_t os, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if (!lq_euler_is_valid(conv))
        return LQ_ERR_BAD_CONVENTION;
    if ((s = LOCAL(check_map)(a, &as, 3, o, &os, 4, n)) != LQ_OK)
        return s;
    LOCAL(kt)()->from_euler(a, as, conv, o, os, n);
    return LQ_OK;
}

lq_status BF(to_euler)(const R *q, size_t qs, lq_euler conv, R *ang, size_t as, int *gimbal, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if (!lq_euler_is_valid(conv))
        return LQ_ERR_BAD_CONVENTION;
    if ((s = LOCAL(check_map)(q, &qs, 4, ang, &as, 3, n)) != LQ_OK)
        return s;
    if (gimbal) {
        lq_array_ g;
        g.p = gimbal;
        g.elem = sizeof(int);
        g.stride = sizeof(int);
        g.n = n;
        if (lq_arrays_conflict(g, LOCAL(arr)(q, 4, qs, n), 0) || lq_arrays_conflict(g, LOCAL(arr)(ang, 3, as, n), 0))
            return LQ_ERR_OVERLAP;
    }
    return LOCAL(kt)()->to_euler(q, qs, conv, ang, as, gimbal, n);
}

/* ---- comparing and sequences -------------------------------------------- */

lq_status BF(angular_distance)(const R *a, size_t as, const R *b, size_t bs, R *o, size_t n)
{
    lq_status s;
    if (n == 0)
        return LQ_OK;
    if (!a || !b || !o)
        return LQ_ERR_NULL_POINTER;
    if ((s = lq_check_stride(&as, 4, n, sizeof(R))) != LQ_OK || (s = lq_check_stride(&bs, 4, n, sizeof(R))) != LQ_OK)
        return s;
    if (LQ_CONFLICT_(o, 1, 1, a, 4, as, 0) || LQ_CONFLICT_(o, 1, 1, b, 4, bs, 0))
        return LQ_ERR_OVERLAP;
    LOCAL(kt)()->angular_distance(a, as, b, bs, o, n);
    return LQ_OK;
}

lq_status BF(make_continuous)(R *q, size_t qs, size_t n)
{
    if (n == 0)
        return LQ_OK;
    if (!q)
        return LQ_ERR_NULL_POINTER;
    LQ_STRIDE_(qs, 4);
    LOCAL(kt)()->make_continuous(q, qs, n);
    return LQ_OK;
}

#undef LQ_STRIDE_
#undef LQ_CONFLICT_
