/*
 * elem.inc — loading and storing one array element (w x y z quaternion,
 * x y z vector) for the kernels; compiled once per precision. The scalar
 * kernels and the scalar lanes of the SIMD kernels go through these, so
 * both read and write an element exactly once, all reads first: exact
 * in-place calls are safe element by element. Included by both kernel
 * bodies; the guard keeps one copy per precision pass.
 */
#if R_IS_FLOAT && !defined(LQ_ELEM_INC_F_)
#  define LQ_ELEM_INC_F_
#  define LQ_ELEM_INC_BODY_
#elif !R_IS_FLOAT && !defined(LQ_ELEM_INC_D_)
#  define LQ_ELEM_INC_D_
#  define LQ_ELEM_INC_BODY_
#endif
#ifdef LQ_ELEM_INC_BODY_
#undef LQ_ELEM_INC_BODY_
static inline Q LOCAL(ld_q)(const R *p)
{
    Q q;
    q.w = p[0];
    q.x = p[1];
    q.y = p[2];
    q.z = p[3];
    return q;
}

static inline void LOCAL(st_q)(R *p, Q q)
{
    p[0] = q.w;
    p[1] = q.x;
    p[2] = q.y;
    p[3] = q.z;
}

static inline V3 LOCAL(ld_v3)(const R *p)
{
    V3 v;
    v.x = p[0];
    v.y = p[1];
    v.z = p[2];
    return v;
}

static inline void LOCAL(st_v3)(R *p, V3 v)
{
    p[0] = v.x;
    p[1] = v.y;
    p[2] = v.z;
}
#endif /* LQ_ELEM_INC_BODY_ */
