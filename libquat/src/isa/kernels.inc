/*
 * kernels.inc — the SIMD kernel body shared by every ISA, written against
 * the lane shim (lanes_*.h through lanes_bind.h) and compiled once per
 * precision by each isa_<name>.c (isa_scalar.c too, over the width-1
 * shim lanes_scalar.h).
 *
 * Layout: arrays are AoS (or SoA) in memory and SoA in registers. A block
 * of VW elements is loaded with the shim's shuffle transposes (ld3 for
 * packed vectors, ld4 for quaternions at any stride), or component by
 * component with its gather for other strides and plain loads for SoA,
 * computed lane-wise and stored back the same way (packed arrays may
 * instead use the shim's record order, k_ld4o, or its products of whole
 * records, VQREC); the n % VW tail runs
 * as one more block on padded copies (k_tail_in). Rotating a large packed array into a separate
 * one streams its stores past the cache (LQ_NT_MIN_BYTES), and so, where
 * the shim streams whole lines, do the outputs of the other ops with
 * packed per-element records (k_to_mat3, k_streamed).
 *
 * Results are bit-identical to the scalar core (rotating by one q: to
 * its lq_mat3?_mul_vec3(lq_quat?_to_mat3(q), v), batch.h), except those of the
 * kernels after "polynomial kernels" below (slerp, from_euler,
 * double angular_distance, and in kernels_track.inc and
 * kernels_to_euler.inc sample_track and to_euler: polynomials for libm,
 * bounds in batch.h): every other kernel repeats the
 * scalar function's operations in its order and rounding (plain multiply
 * and add, no fused multiply-add; the ISA files are compiled without
 * floating-point contraction; SSE/AVX/NEON sqrt and divide are correctly
 * rounded like the scalar ones), and every lane that would take another
 * branch of the scalar function (a norm outside [smallest normal, max],
 * a non-finite input, t exactly 0 or 1 in nlerp) sends its whole block to
 * the scalar core. A branch-free scalar function (rotate, mul, conj) needs
 * no such test: IEEE arithmetic gives the same NaN and infinity in every
 * lane as in the scalar code.
 *
 * Aliasing: all loads of a block happen before its stores, and a block's
 * scalar fallback reads each element before writing it, so exact in-place
 * calls are safe; partial overlap was rejected by the entry point.
 */
#include <stdint.h>
#include <string.h>

#include "elem.inc"

#ifndef LQ_NT_MIN_BYTES
/* Outputs at least this large are written with streaming stores: well
 * beyond the last-level cache share of one core, where the stores would
 * otherwise read every line before writing it. */
#  define LQ_NT_MIN_BYTES ((size_t)8 << 20)
#endif

#define KADD VOP(add)
#define KSUB_ VOP(sub)
#define KMUL VOP(mul)

/* −x in the lanes of m, x elsewhere: the hemisphere and sign flips. One
 * lane wide a select is a branch, and these signs are coin tosses for
 * random input, so the width-1 shim multiplies by ±1 instead (VNEGIF;
 * the same bits: the product by −1 is exact). */
#ifdef VNEGIF
#  define KNEGIF(m, x) VOP(negif)(m, x)
#else
#  define KNEGIF(m, x) VOP(sel)(m, VOP(neg)(x), x)
#endif

/* All lanes set in a mask of VW lanes. */
#define KFULL ((VW) >= 32 ? ~0u : ((1u << (VW)) - 1u))

/* Blocks per group for kernels whose loop runs in two passes over a
 * group (to_mat3/4, mat3_to_quat): a first pass to the end of the long
 * chain of dependent operations each block begins with (a division, a
 * square root), a second pass for the rest. Done one block after the
 * other, the scheduler fills with the operations of the few blocks
 * waiting on that chain and its latency shows, most one lane wide. */
#define KGROUP 8

/* One lane wide, transform_points' loop runs four elements per pass:
 * each element's work is short enough that the loop's own instructions
 * count (n = 1000, ns per point, float / double: 1.96 -> 1.64 /
 * 1.67 -> 1.63). Two blocks per pass made the SIMD loops no faster. */
#undef KUNROLL_W1
#if VW == 1
#  define KUNROLL_W1 _Pragma("GCC unroll 4")
#else
#  define KUNROLL_W1
#endif

/* VW vectors (3 numbers each, s apart) from AoS p: the shuffle transpose
 * when packed, else three gathers. Always inlined, as k_st3: GCC's
 * growth limit for the whole ISA file left them out of line in the
 * AVX-512 table once it held more kernels, a call per block in the
 * transform loops (double: 0.67 -> 1.0 ns per point). */
LQ_ALWAYS_INLINE void LOCAL(k_ld3)(const R *p, size_t s, V *x, V *y, V *z)
{
    if (s == 3) {
        VOP(ld3)(p, x, y, z);
    } else {
        *x = VOP(gather)(p, s);
        *y = VOP(gather)(p + 1, s);
        *z = VOP(gather)(p + 2, s);
    }
}

LQ_ALWAYS_INLINE void LOCAL(k_st3)(R *p, size_t s, V x, V y, V z)
{
    if (s == 3) {
        VOP(st3)(p, x, y, z);
    } else {
        VOP(scatter)(p, s, x);
        VOP(scatter)(p + 1, s, y);
        VOP(scatter)(p + 2, s, z);
    }
}

/* ---- the tail: the last n % VW elements as one more block --------------
 * They are copied to packed stack buffers whose unused lanes repeat the
 * last element, so those lanes take its branch (they cannot send the
 * block to the scalar core, nor add a status), the block kernel runs on
 * the buffers, and the real elements are copied back. One block costs a
 * few ns; the scalar core per element costs 5–25 ns, slerp's libm path
 * over 100 ns. All reads happen before the writes: exact in-place calls
 * stay safe. Never reached one lane wide (n % 1 == 0). */

/* r < VW elements of cnt numbers, s apart, into buf (packed, VW elements). */
static inline void LOCAL(k_tail_in)(R *buf, const R *p, size_t s, size_t cnt, size_t r)
{
    size_t j, c;
    for (j = 0; j < (size_t)VW; ++j) {
        const R *e = p + (j < r ? j : r - 1) * s;
        for (c = 0; c < cnt; ++c)
            buf[j * cnt + c] = e[c];
    }
}

/* The first r elements of buf (packed) to p (cnt numbers, s apart). */
static inline void LOCAL(k_tail_out)(R *p, size_t s, size_t cnt, const R *buf, size_t r)
{
    size_t j, c;
    for (j = 0; j < r; ++j)
        for (c = 0; c < cnt; ++c)
            p[j * s + c] = buf[j * cnt + c];
}

/* When n >= VW and no output is also an input, the tail is instead the
 * block of the last VW elements, recomputing up to VW − 1 of them with the
 * same result (the same inputs through the same block; where a lane's
 * result depends on its block taking the scalar core, both are within the
 * op's bound): no copies. Exact in-place calls take the copies, as the
 * recomputed elements' inputs were overwritten. */
static inline int LOCAL(k_soa_apart)(R *const *outs, int n_out, const R *const *ins, int n_in)
{
    int i, j;
    for (i = 0; i < n_out; ++i)
        for (j = 0; j < n_in; ++j)
            if (outs[i] == ins[j])
                return 0;
    return 1;
}

/* SoA views advanced by k elements. */
static inline CS3 LOCAL(k_cs3_at)(CS3 v, size_t k)
{
    v.x += k, v.y += k, v.z += k;
    return v;
}
static inline S3 LOCAL(k_s3_at)(S3 v, size_t k)
{
    v.x += k, v.y += k, v.z += k;
    return v;
}
static inline CS4 LOCAL(k_cs4_at)(CS4 q, size_t k)
{
    q.w += k, q.x += k, q.y += k, q.z += k;
    return q;
}
static inline S4 LOCAL(k_s4_at)(S4 q, size_t k)
{
    q.w += k, q.x += k, q.y += k, q.z += k;
    return q;
}

/* SoA tails through the copies: elements i .. i + r − 1 of each component
 * into b (k_tail_in per component) as a view, a view of output buffers,
 * and their first r elements back to o. */
static inline CS3 LOCAL(k_cs3_tail)(CS3 v, size_t i, size_t r, R b[3][VW])
{
    LOCAL(k_tail_in)(b[0], v.x + i, 1, 1, r);
    LOCAL(k_tail_in)(b[1], v.y + i, 1, 1, r);
    LOCAL(k_tail_in)(b[2], v.z + i, 1, 1, r);
    v.x = b[0], v.y = b[1], v.z = b[2];
    return v;
}
static inline CS4 LOCAL(k_cs4_tail)(CS4 q, size_t i, size_t r, R b[4][VW])
{
    LOCAL(k_tail_in)(b[0], q.w + i, 1, 1, r);
    LOCAL(k_tail_in)(b[1], q.x + i, 1, 1, r);
    LOCAL(k_tail_in)(b[2], q.y + i, 1, 1, r);
    LOCAL(k_tail_in)(b[3], q.z + i, 1, 1, r);
    q.w = b[0], q.x = b[1], q.y = b[2], q.z = b[3];
    return q;
}
static inline S3 LOCAL(k_s3_buf)(R b[3][VW])
{
    S3 o;
    o.x = b[0], o.y = b[1], o.z = b[2];
    return o;
}
static inline S4 LOCAL(k_s4_buf)(R b[4][VW])
{
    S4 o;
    o.w = b[0], o.x = b[1], o.y = b[2], o.z = b[3];
    return o;
}
static inline void LOCAL(k_s3_tail_out)(S3 o, size_t i, size_t r, R b[3][VW])
{
    LOCAL(k_tail_out)(o.x + i, 1, 1, b[0], r);
    LOCAL(k_tail_out)(o.y + i, 1, 1, b[1], r);
    LOCAL(k_tail_out)(o.z + i, 1, 1, b[2], r);
}
static inline void LOCAL(k_s4_tail_out)(S4 o, size_t i, size_t r, R b[4][VW])
{
    LOCAL(k_tail_out)(o.w + i, 1, 1, b[0], r);
    LOCAL(k_tail_out)(o.x + i, 1, 1, b[1], r);
    LOCAL(k_tail_out)(o.y + i, 1, 1, b[2], r);
    LOCAL(k_tail_out)(o.z + i, 1, 1, b[3], r);
}

/* ---- rotate_each: t = 2 (u × v), v' = v + w t + u × t (lq_quat?_rotate) */

static inline void LOCAL(k_rot)(V qw, V ux, V uy, V uz, V x, V y, V z, V *rx, V *ry, V *rz)
{
    V tx = KSUB_(KMUL(uy, z), KMUL(uz, y));
    V ty = KSUB_(KMUL(uz, x), KMUL(ux, z));
    V tz = KSUB_(KMUL(ux, y), KMUL(uy, x));
    V cx, cy, cz;
    tx = KADD(tx, tx);
    ty = KADD(ty, ty);
    tz = KADD(tz, tz);
    cx = KSUB_(KMUL(uy, tz), KMUL(uz, ty));
    cy = KSUB_(KMUL(uz, tx), KMUL(ux, tz));
    cz = KSUB_(KMUL(ux, ty), KMUL(uy, tx));
    *rx = KADD(KADD(x, KMUL(qw, tx)), cx);
    *ry = KADD(KADD(y, KMUL(qw, ty)), cy);
    *rz = KADD(KADD(z, KMUL(qw, tz)), cz);
}

/* ---- shared lane helpers: |q|² and the rotation matrix ---------------- */

/* |q|² in lq_quat?_dot's order, and the mask of lanes where it lies in
 * [smallest normal, max] — the only lanes whose scalar branch is the
 * plain formula. NaN and infinite components fall outside. */
static inline V LOCAL(k_norm2)(V w, V x, V y, V z, M *in_range)
{
    V n2 = KADD(KADD(KADD(KMUL(w, w), KMUL(x, x)), KMUL(y, y)), KMUL(z, z));
    *in_range = VOP(mand)(VOP(le)(VOP(set1)(R_MIN_NORMAL), n2), VOP(le)(n2, VOP(set1)(R_MAX)));
    return n2;
}

#ifdef VM9
/* VW packed 3×3 matrices (9 numbers each, row-major) from / to SoA
 * registers, by the shim's 3-record transposes twice: the block's 3·VW
 * rows are 3-number records, row j of matrix k the record 3k + j, and the
 * sequence of the records' first numbers is the 3-record interleave of
 * column 0 (m[0][0], m[1][0], m[2][0] of each matrix), and so on. Six
 * ld3/st3 and a 3·3·VW-number buffer instead of 4-number records at
 * stride 9 and a gather or scatter for the ninth number: faster only where
 * the shim's 3-record transposes are a few whole-register permutes
 * (VM9: AVX-512's two-source permutes, NEON's ld3/st3). Under SSE2 and
 * AVX2 the 4-number route measured 2–36 % faster (most for float
 * to_mat3); one lane wide both are the same nine stores and loads. */
static inline void LOCAL(k_st9)(R *p, V e[3][3], int nt, int rec)
{
    R col[3][3 * VW];
    int c, b;
    for (c = 0; c < 3; ++c) {
#if defined(VREC4) && defined(VREC3)
        /* Lanes in the shim's record order (k_ld4o): the first transposes
         * take them back, by their own index vectors. */
        if (rec) {
            VOP(st3r)(col[c], e[0][c], e[1][c], e[2][c]);
            continue;
        }
#endif
        VOP(st3)(col[c], e[0][c], e[1][c], e[2][c]);
    }
    (void)rec;
    for (b = 0; b < 3; ++b) {
        const V x = VOP(loadu)(col[0] + VW * b), y = VOP(loadu)(col[1] + VW * b), z = VOP(loadu)(col[2] + VW * b);
        if (nt)
            VOP(st3_nt)(p + 3 * VW * b, x, y, z);
        else
            VOP(st3)(p + 3 * VW * b, x, y, z);
    }
}

/* a[3 row + col] = m[row][col] of the VW matrices at p. */
static inline void LOCAL(k_ld9)(const R *p, V a[9])
{
    R col[3][3 * VW];
    int c, b;
    for (b = 0; b < 3; ++b) {
        V x, y, z;
        VOP(ld3)(p + 3 * VW * b, &x, &y, &z);
        VOP(storeu)(col[0] + VW * b, x);
        VOP(storeu)(col[1] + VW * b, y);
        VOP(storeu)(col[2] + VW * b, z);
    }
    for (c = 0; c < 3; ++c)
        VOP(ld3)(col[c], &a[c], &a[3 + c], &a[6 + c]);
}

#endif /* VM9 */

/* The rotation matrix of (w, x, y, z), lane-wise, in the core's main
 * branch of lq_quat?_to_mat3: s = 2/|q|², the products (s·a)·b in its
 * grouping. *ok: the lanes where |q|² lies in [smallest normal, max], the
 * only ones where that is the core's branch. Split in two for
 * k_to_mat_gen, which takes the scales of several blocks first. */
static inline V LOCAL(k_quat_m3_scale)(V w, V x, V y, V z, M *ok)
{
    return VOP(div)(VOP(set1)(RC(2.0)), LOCAL(k_norm2)(w, x, y, z, ok));
}

static inline void LOCAL(k_quat_m3_of_scale)(V s, V w, V x, V y, V z, V e[3][3])
{
    const V one = VOP(set1)(RC(1.0));
    const V sw = KMUL(s, w), sx = KMUL(s, x), sy = KMUL(s, y);
    const V xx = KMUL(sx, x), yy = KMUL(sy, y), zz = KMUL(KMUL(s, z), z);
    const V xy = KMUL(sx, y), xz = KMUL(sx, z), yz = KMUL(sy, z);
    const V wx = KMUL(sw, x), wy = KMUL(sw, y), wz = KMUL(sw, z);
    e[0][0] = KSUB_(one, KADD(yy, zz));
    e[0][1] = KSUB_(xy, wz);
    e[0][2] = KADD(xz, wy);
    e[1][0] = KADD(xy, wz);
    e[1][1] = KSUB_(one, KADD(xx, zz));
    e[1][2] = KSUB_(yz, wx);
    e[2][0] = KSUB_(xz, wy);
    e[2][1] = KADD(yz, wx);
    e[2][2] = KSUB_(one, KADD(xx, yy));
}

static inline void LOCAL(k_quat_m3)(V w, V x, V y, V z, V e[3][3], M *ok)
{
    LOCAL(k_quat_m3_of_scale)(LOCAL(k_quat_m3_scale)(w, x, y, z, ok), w, x, y, z, e);
}

/* ---- rotate by one q: the matrix path ----------------------------------
 * lq_mat3?_mul_vec3(lq_quat?_to_mat3(q), v): the matrix is made once per
 * call and each vector costs 9 multiplications and 6 additions, half the
 * per-vector formula's 30 (Miller 2006, the operation counts of rotating
 * many vectors; bench/opcount counts both). m[r] x + m[r] y + m[r] z,
 * left to right, as the core's sum. */
typedef struct LOCAL(k_m3) { V m[3][3]; } LOCAL(k_m3);

static inline LOCAL(k_m3) LOCAL(k_m3_set)(const M3 *m)
{
    LOCAL(k_m3) r;
    int a, b;
    for (a = 0; a < 3; ++a)
        for (b = 0; b < 3; ++b)
            r.m[a][b] = VOP(set1)(m->m[a][b]);
    return r;
}

static inline void LOCAL(k_m3v)(const LOCAL(k_m3) *m, V x, V y, V z, V *rx, V *ry, V *rz)
{
    *rx = KADD(KADD(KMUL(m->m[0][0], x), KMUL(m->m[0][1], y)), KMUL(m->m[0][2], z));
    *ry = KADD(KADD(KMUL(m->m[1][0], x), KMUL(m->m[1][1], y)), KMUL(m->m[1][2], z));
    *rz = KADD(KADD(KMUL(m->m[2][0], x), KMUL(m->m[2][1], y)), KMUL(m->m[2][2], z));
}

/* The matrix of q, each entry broadcast: computed in the lanes (no call
 * into the core, whose struct passing cost about 12 ns, a third of a
 * 16-vector call), or by the core where |q|² needs its other branches. */
static inline LOCAL(k_m3) LOCAL(k_m3_of)(Q q)
{
    LOCAL(k_m3) r;
    M ok;
    LOCAL(k_quat_m3)(VOP(set1)(q.w), VOP(set1)(q.x), VOP(set1)(q.y), VOP(set1)(q.z), r.m, &ok);
    if (VOP(bits)(ok) != KFULL) {
        const M3 mat = QF(to_mat3)(q);
        r = LOCAL(k_m3_set)(&mat);
    }
    return r;
}

/* The first of the packed records at o (cnt numbers each) that starts on
 * a VNT_ALIGN boundary, where streaming stores can begin; VNT_ALIGN /
 * sizeof(R) when none of the first that many does (o not aligned to a
 * number, or records of a multiple of VNT_ALIGN bytes at a misaligned o). */
static inline size_t LOCAL(k_nt_first)(const R *o, size_t cnt)
{
    size_t i = 0;
    while (i < VNT_ALIGN / sizeof(R) && (uintptr_t)(o + cnt * i) % VNT_ALIGN != 0)
        ++i;
    return i;
}

static void LOCAL(k_rotate)(Q q, const R *v, size_t vs, R *o, size_t os, size_t n)
{
    size_t i = 0;
    const LOCAL(k_m3) m = LOCAL(k_m3_of)(q);
    size_t first = VNT_ALIGN / sizeof(R);
    if (vs == 3 && os == 3 && o != v && n >= LQ_NT_MIN_BYTES / (3 * sizeof(R)))
        first = LOCAL(k_nt_first)(o, 3);
    if (first < VNT_ALIGN / sizeof(R)) {
        /* Streaming stores need an aligned block start: the records
         * before it through the core. */
        const M3 mat = QF(to_mat3)(q);
        for (; i < first; ++i)
            LOCAL(st_v3)(o + 3 * i, M3F(mul_vec3)(mat, LOCAL(ld_v3)(v + 3 * i)));
        for (; i + VW <= n; i += VW) {
            V x, y, z, rx, ry, rz;
            VOP(ld3)(v + 3 * i, &x, &y, &z);
            LOCAL(k_m3v)(&m, x, y, z, &rx, &ry, &rz);
            VOP(st3_nt)(o + 3 * i, rx, ry, rz);
        }
        VOP(fence)();
    }
    if (vs == 3 && os == 3) {
        /* Packed: a loop of its own, without the layout tests, two blocks
         * per iteration (both loaded before either is stored, so exact
         * in-place calls stay safe): 3–8 % faster than one. */
        for (; i + 2 * VW <= n; i += 2 * VW) {
            V x, y, z, rx, ry, rz, x2, y2, z2, rx2, ry2, rz2;
            VOP(ld3)(v + 3 * i, &x, &y, &z);
            VOP(ld3)(v + 3 * (i + VW), &x2, &y2, &z2);
            LOCAL(k_m3v)(&m, x, y, z, &rx, &ry, &rz);
            LOCAL(k_m3v)(&m, x2, y2, z2, &rx2, &ry2, &rz2);
            VOP(st3)(o + 3 * i, rx, ry, rz);
            VOP(st3)(o + 3 * (i + VW), rx2, ry2, rz2);
        }
        for (; i + VW <= n; i += VW) {
            V x, y, z, rx, ry, rz;
            VOP(ld3)(v + 3 * i, &x, &y, &z);
            LOCAL(k_m3v)(&m, x, y, z, &rx, &ry, &rz);
            VOP(st3)(o + 3 * i, rx, ry, rz);
        }
    }
    for (; i + VW <= n; i += VW) {
        V x, y, z, rx, ry, rz;
        LOCAL(k_ld3)(v + i * vs, vs, &x, &y, &z);
        LOCAL(k_m3v)(&m, x, y, z, &rx, &ry, &rz);
        LOCAL(k_st3)(o + i * os, os, rx, ry, rz);
    }
    if (i < n && n >= VW && o != v) {
        LOCAL(k_rotate)(q, v + (n - VW) * vs, vs, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R vb[3 * VW], ob[3 * VW];
        LOCAL(k_tail_in)(vb, v + i * vs, vs, 3, n - i);
        LOCAL(k_rotate)(q, vb, 3, ob, 3, VW);
        LOCAL(k_tail_out)(o + i * os, os, 3, ob, n - i);
    }
}

static void LOCAL(k_rotate_soa)(Q q, CS3 v, S3 o, size_t n)
{
    size_t i = 0;
    const LOCAL(k_m3) m = LOCAL(k_m3_of)(q);
    for (; i + VW <= n; i += VW) {
        V rx, ry, rz;
        LOCAL(k_m3v)(&m, VOP(loadu)(v.x + i), VOP(loadu)(v.y + i), VOP(loadu)(v.z + i), &rx, &ry, &rz);
        VOP(storeu)(o.x + i, rx);
        VOP(storeu)(o.y + i, ry);
        VOP(storeu)(o.z + i, rz);
    }
    if (i < n && n >= VW &&
        LOCAL(k_soa_apart)((R *const[]){o.x, o.y, o.z}, 3, (const R *const[]){v.x, v.y, v.z}, 3)) {
        LOCAL(k_rotate_soa)(q, LOCAL(k_cs3_at)(v, n - VW), LOCAL(k_s3_at)(o, n - VW), VW);
    } else if (i < n) {
        R vb[3][VW], ob[3][VW];
        LOCAL(k_rotate_soa)(q, LOCAL(k_cs3_tail)(v, i, n - i, vb), LOCAL(k_s3_buf)(ob), VW);
        LOCAL(k_s3_tail_out)(o, i, n - i, ob);
    }
}

/* ---- streamed output of large packed arrays --------------------------
 * A call writing at least LQ_NT_MIN_BYTES of packed records (cnt numbers
 * each) to an array that is none of its inputs streams its stores past
 * the cache: the kernel fills a stack chunk of KCHUNK records, which stays
 * in L1, and the chunk is copied out by streaming stores, so no output
 * line is read before it is written. The same kernel computes every
 * record, so results are unchanged. Only where the shim has full-line
 * streaming stores (VSTREAM: AVX-512). At n = 1e7 on a Zen 5, float, ns
 * per element: normalize 0.89 -> 0.60, to_mat4 4.6 -> 2.1 (its plain
 * stores write each line in four 16-byte pieces, one per row). AVX2's
 * 32-byte streaming stores made mul and to_mat4 faster but nlerp,
 * rotate_each and normalize slower (bench/README), SSE2's 16-byte ones
 * normalize slower (1.34 against 1.17). Small chunks keep the streaming
 * stores interleaved with the kernel's work: one chunk per group of
 * blocks (KGROUP) took 0.66. to_mat3 streams from its registers instead
 * (k_to_mat3). */

/* Records [i, i + n) of the call `call` into out (packed). */
typedef void (*LOCAL(k_range_fn))(const void *call, size_t i, R *out, size_t n);

/* Whether a call writing n records of cnt numbers, os apart, to an array
 * that is none of its inputs streams its output. */
static inline int LOCAL(k_streams)(size_t os, size_t cnt, size_t n)
{
#ifdef VSTREAM
    return os == cnt && cnt <= 16 && n >= LQ_NT_MIN_BYTES / (cnt * sizeof(R));
#else
    (void)os, (void)cnt, (void)n;
    return 0;
#endif
}

#ifdef VSTREAM
/* Records per streamed chunk. */
#  define KCHUNK (4 * VW)

/* count numbers from src to dst: plain stores up to dst's first aligned
 * vector (VNT_ALIGN) and after its last, streaming stores between. */
static inline void LOCAL(k_stream_out)(R *dst, const R *src, size_t count)
{
    size_t j = 0;
    while (j < count && (uintptr_t)(dst + j) % VNT_ALIGN != 0) {
        dst[j] = src[j];
        ++j;
    }
    for (; j + VW <= count; j += VW)
        VOP(stream)(dst + j, VOP(loadu)(src + j));
    for (; j < count; ++j)
        dst[j] = src[j];
}
#endif

/* The n records of `call` (cnt numbers each) to o, streamed where
 * k_streams said so. */
static void LOCAL(k_streamed)(LOCAL(k_range_fn) f, const void *call, R *o, size_t cnt, size_t n)
{
#ifdef VSTREAM
    R chunk[16 * KCHUNK];
    /* The chunks start at the first record that begins a line, where one
     * does within the first line (the records before it stored as usual):
     * else every line two chunks share takes plain stores after
     * streaming ones. */
    size_t i = LOCAL(k_nt_first)(o, cnt);
    if (i == VNT_ALIGN / sizeof(R))
        i = 0;
    f(call, 0, o, i);
    for (; i + KCHUNK <= n; i += KCHUNK) {
        f(call, i, chunk, KCHUNK);
        LOCAL(k_stream_out)(o + cnt * i, chunk, cnt * KCHUNK);
    }
    f(call, i, o + cnt * i, n - i);
    VOP(fence)();
#else
    f(call, 0, o, n);
    (void)cnt;
#endif
}

/* The calls of one-input kernels (quaternion in, cnt numbers out) and of
 * two- or three-input ones (a, b and t per element). */
typedef void (*LOCAL(k_unary_fn))(const R *q, size_t qs, R *o, size_t os, size_t n);
typedef struct {
    LOCAL(k_unary_fn) f;
    const R *q;
    size_t qs, cnt;
} LOCAL(k_unary_call);
typedef struct {
    const R *a, *b, *t;
    size_t as, bs;
} LOCAL(k_pair_call);

static void LOCAL(k_unary_range)(const void *call, size_t i, R *out, size_t n)
{
    const LOCAL(k_unary_call) *c = (const LOCAL(k_unary_call) *)call;
    c->f(c->q + i * c->qs, c->qs, out, c->cnt, n);
}

/* f over the n quaternions at q (qs apart) into o (os apart, cnt numbers
 * each), streamed when large (k_streams). */
static void LOCAL(k_unary_streamed)(LOCAL(k_unary_fn) f, const R *q, size_t qs, R *o, size_t os, size_t cnt,
                                     size_t n)
{
    if ((const R *)o != q && LOCAL(k_streams)(os, cnt, n)) {
        const LOCAL(k_unary_call) c = {f, q, qs, cnt};
        LOCAL(k_streamed)(LOCAL(k_unary_range), &c, o, cnt, n);
    } else {
        f(q, qs, o, os, n);
    }
}

static void LOCAL(k_rotate_each_all)(const R *q, size_t qs, const R *v, size_t vs, R *o, size_t os, size_t n)
{
    size_t i = 0;
#ifdef VREC3
    if (qs == 4 && vs == 3 && os == 3) {
        /* Packed: all three arrays in the shim's record order (k_ld4o). */
        for (; i + VW <= n; i += VW) {
            V w, ux, uy, uz, x, y, z, rx, ry, rz;
            VOP(ld4r)(q + 4 * i, &w, &ux, &uy, &uz);
            VOP(ld3r)(v + 3 * i, &x, &y, &z);
            LOCAL(k_rot)(w, ux, uy, uz, x, y, z, &rx, &ry, &rz);
            VOP(st3r)(o + 3 * i, rx, ry, rz);
        }
    }
#endif
    for (; i + VW <= n; i += VW) {
        V w, ux, uy, uz, x, y, z, rx, ry, rz;
        VOP(ld4)(q + i * qs, qs, &w, &ux, &uy, &uz);
        LOCAL(k_ld3)(v + i * vs, vs, &x, &y, &z);
        LOCAL(k_rot)(w, ux, uy, uz, x, y, z, &rx, &ry, &rz);
        LOCAL(k_st3)(o + i * os, os, rx, ry, rz);
    }
    if (i < n && n >= VW && o != v && o != q) {
        LOCAL(k_rotate_each_all)(q + (n - VW) * qs, qs, v + (n - VW) * vs, vs, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R qb[4 * VW], vb[3 * VW], ob[3 * VW];
        LOCAL(k_tail_in)(qb, q + i * qs, qs, 4, n - i);
        LOCAL(k_tail_in)(vb, v + i * vs, vs, 3, n - i);
        LOCAL(k_rotate_each_all)(qb, 4, vb, 3, ob, 3, VW);
        LOCAL(k_tail_out)(o + i * os, os, 3, ob, n - i);
    }
}

static void LOCAL(k_rotate_each_range)(const void *call, size_t i, R *out, size_t n)
{
    const LOCAL(k_pair_call) *c = (const LOCAL(k_pair_call) *)call;
    LOCAL(k_rotate_each_all)(c->a + i * c->as, c->as, c->b + i * c->bs, c->bs, out, 3, n);
}

static void LOCAL(k_rotate_each)(const R *q, size_t qs, const R *v, size_t vs, R *o, size_t os, size_t n)
{
    if ((const R *)o != q && (const R *)o != v && LOCAL(k_streams)(os, 3, n)) {
        const LOCAL(k_pair_call) c = {q, v, NULL, qs, vs};
        LOCAL(k_streamed)(LOCAL(k_rotate_each_range), &c, o, 3, n);
    } else {
        LOCAL(k_rotate_each_all)(q, qs, v, vs, o, os, n);
    }
}

static void LOCAL(k_rotate_each_soa)(CS4 q, CS3 v, S3 o, size_t n)
{
    size_t i = 0;
    for (; i + VW <= n; i += VW) {
        V rx, ry, rz;
        LOCAL(k_rot)(VOP(loadu)(q.w + i), VOP(loadu)(q.x + i), VOP(loadu)(q.y + i), VOP(loadu)(q.z + i),
                     VOP(loadu)(v.x + i), VOP(loadu)(v.y + i), VOP(loadu)(v.z + i), &rx, &ry, &rz);
        VOP(storeu)(o.x + i, rx);
        VOP(storeu)(o.y + i, ry);
        VOP(storeu)(o.z + i, rz);
    }
    if (i < n && n >= VW &&
        LOCAL(k_soa_apart)((R *const[]){o.x, o.y, o.z}, 3,
                           (const R *const[]){q.w, q.x, q.y, q.z, v.x, v.y, v.z}, 7)) {
        LOCAL(k_rotate_each_soa)(LOCAL(k_cs4_at)(q, n - VW), LOCAL(k_cs3_at)(v, n - VW), LOCAL(k_s3_at)(o, n - VW),
                                 VW);
    } else if (i < n) {
        R qb[4][VW], vb[3][VW], ob[3][VW];
        LOCAL(k_rotate_each_soa)(LOCAL(k_cs4_tail)(q, i, n - i, qb), LOCAL(k_cs3_tail)(v, i, n - i, vb),
                                 LOCAL(k_s3_buf)(ob), VW);
        LOCAL(k_s3_tail_out)(o, i, n - i, ob);
    }
}

/* ---- the record order of packed quaternions ----------------------------
 * Packed quaternion arrays (rec: every quaternion stride 4) go through the
 * shim's record order where it has one (VREC4: ld4r, st4r and loadr agree
 * on an order of the block's elements over the lanes that is cheaper to
 * transpose); other strides, and shims without one, in element order. Only
 * kernels whose every input and output is per element use these, so the
 * order of the lanes changes nothing but the transposes. */
static inline void LOCAL(k_ld4o)(int rec, const R *p, size_t s, V *w, V *x, V *y, V *z)
{
#ifdef VREC4
    if (rec) {
        VOP(ld4r)(p, w, x, y, z);
        return;
    }
#endif
    (void)rec;
    VOP(ld4)(p, s, w, x, y, z);
}

static inline void LOCAL(k_st4o)(int rec, R *p, size_t s, V w, V x, V y, V z)
{
#ifdef VREC4
    if (rec) {
        VOP(st4r)(p, w, x, y, z);
        return;
    }
#endif
    (void)rec;
    VOP(st4)(p, s, w, x, y, z);
}

/* One number per element (t), in the order k_ld4o gives the block. */
static inline V LOCAL(k_ldo)(int rec, const R *p)
{
#ifdef VREC4
    if (rec)
        return VOP(loadr)(p);
#endif
    (void)rec;
    return VOP(loadu)(p);
}

/* ---- Hamilton product, in lq_quat?_mul's order ------------------------- */

static inline void LOCAL(k_qmul)(V aw, V ax, V ay, V az, V bw, V bx, V by, V bz, V *rw, V *rx, V *ry, V *rz)
{
    *rw = KSUB_(KSUB_(KSUB_(KMUL(aw, bw), KMUL(ax, bx)), KMUL(ay, by)), KMUL(az, bz));
    *rx = KSUB_(KADD(KADD(KMUL(aw, bx), KMUL(ax, bw)), KMUL(ay, bz)), KMUL(az, by));
    *ry = KADD(KADD(KSUB_(KMUL(aw, by), KMUL(ax, bz)), KMUL(ay, bw)), KMUL(az, bx));
    *rz = KADD(KSUB_(KADD(KMUL(aw, bz), KMUL(ax, by)), KMUL(ay, bx)), KMUL(az, bw));
}

static void LOCAL(k_mul_all)(const R *a, size_t as, const R *b, size_t bs, R *o, size_t os, size_t n)
{
    size_t i = 0;
    const int rec = as == 4 && bs == 4 && os == 4;
#ifdef VQREC
    if (rec) {
        /* Packed, where the shim has no record order: it multiplies whole
         * records in their registers (VQREC at a time, each read before
         * it is written), with no transposes; the same operations, so the
         * same bits. Whole blocks, so that the tail below is the usual
         * one. */
        for (; i + VW <= n; i += VW) {
            size_t j;
            for (j = i; j < i + VW; j += VQREC)
                VOP(qmul_rec)(a + 4 * j, b + 4 * j, o + 4 * j);
        }
    }
#endif
    /* Packed arrays in the record order (k_ld4o) where the shim has one:
     * its in-lane transposes cost fewer shuffles than the products of
     * whole records (AVX2 float 22 %, AVX-512 float 8 % faster). */
    for (; i + VW <= n; i += VW) {
        V aw, ax, ay, az, bw, bx, by, bz, rw, rx, ry, rz;
        LOCAL(k_ld4o)(rec, a + i * as, as, &aw, &ax, &ay, &az);
        LOCAL(k_ld4o)(rec, b + i * bs, bs, &bw, &bx, &by, &bz);
        LOCAL(k_qmul)(aw, ax, ay, az, bw, bx, by, bz, &rw, &rx, &ry, &rz);
        LOCAL(k_st4o)(rec, o + i * os, os, rw, rx, ry, rz);
    }
    if (i < n && n >= VW && o != a && o != b) {
        LOCAL(k_mul_all)(a + (n - VW) * as, as, b + (n - VW) * bs, bs, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R ab[4 * VW], bb[4 * VW], ob[4 * VW];
        LOCAL(k_tail_in)(ab, a + i * as, as, 4, n - i);
        LOCAL(k_tail_in)(bb, b + i * bs, bs, 4, n - i);
        LOCAL(k_mul_all)(ab, 4, bb, 4, ob, 4, VW);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}

static void LOCAL(k_mul_range)(const void *call, size_t i, R *out, size_t n)
{
    const LOCAL(k_pair_call) *c = (const LOCAL(k_pair_call) *)call;
    LOCAL(k_mul_all)(c->a + i * c->as, c->as, c->b + i * c->bs, c->bs, out, 4, n);
}

static void LOCAL(k_mul)(const R *a, size_t as, const R *b, size_t bs, R *o, size_t os, size_t n)
{
    if ((const R *)o != a && (const R *)o != b && LOCAL(k_streams)(os, 4, n)) {
        const LOCAL(k_pair_call) c = {a, b, NULL, as, bs};
        LOCAL(k_streamed)(LOCAL(k_mul_range), &c, o, 4, n);
    } else {
        LOCAL(k_mul_all)(a, as, b, bs, o, os, n);
    }
}

static void LOCAL(k_mul_soa)(CS4 a, CS4 b, S4 o, size_t n)
{
    size_t i = 0;
    for (; i + VW <= n; i += VW) {
        V rw, rx, ry, rz;
        LOCAL(k_qmul)(VOP(loadu)(a.w + i), VOP(loadu)(a.x + i), VOP(loadu)(a.y + i), VOP(loadu)(a.z + i),
                      VOP(loadu)(b.w + i), VOP(loadu)(b.x + i), VOP(loadu)(b.y + i), VOP(loadu)(b.z + i), &rw, &rx,
                      &ry, &rz);
        VOP(storeu)(o.w + i, rw);
        VOP(storeu)(o.x + i, rx);
        VOP(storeu)(o.y + i, ry);
        VOP(storeu)(o.z + i, rz);
    }
    if (i < n && n >= VW &&
        LOCAL(k_soa_apart)((R *const[]){o.w, o.x, o.y, o.z}, 4,
                           (const R *const[]){a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z}, 8)) {
        LOCAL(k_mul_soa)(LOCAL(k_cs4_at)(a, n - VW), LOCAL(k_cs4_at)(b, n - VW), LOCAL(k_s4_at)(o, n - VW), VW);
    } else if (i < n) {
        R ab[4][VW], bb[4][VW], ob[4][VW];
        LOCAL(k_mul_soa)(LOCAL(k_cs4_tail)(a, i, n - i, ab), LOCAL(k_cs4_tail)(b, i, n - i, bb), LOCAL(k_s4_buf)(ob),
                         VW);
        LOCAL(k_s4_tail_out)(o, i, n - i, ob);
    }
}

/* ---- conjugate, inverse, normalize ------------------------------------ */

static void LOCAL(k_conj_all)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    size_t i = 0;
    const int rec = qs == 4 && os == 4;
    for (; i + VW <= n; i += VW) {
        const R *p = q + i * qs;
        R *d = o + i * os;
        V w, x, y, z;
        LOCAL(k_ld4o)(rec, p, qs, &w, &x, &y, &z);
        LOCAL(k_st4o)(rec, d, os, w, VOP(neg)(x), VOP(neg)(y), VOP(neg)(z));
    }
    if (i < n && n >= VW && o != q) {
        LOCAL(k_conj_all)(q + (n - VW) * qs, qs, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R qb[4 * VW], ob[4 * VW];
        LOCAL(k_tail_in)(qb, q + i * qs, qs, 4, n - i);
        LOCAL(k_conj_all)(qb, 4, ob, 4, VW);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}

static void LOCAL(k_conj)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    LOCAL(k_unary_streamed)(LOCAL(k_conj_all), q, qs, o, os, 4, n);
}

static void LOCAL(k_inverse_all)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    size_t i = 0;
    const int rec = qs == 4 && os == 4;
    for (; i + VW <= n; i += VW) {
        const R *p = q + i * qs;
        R *d = o + i * os;
        V w, x, y, z, n2;
        M ok;
        LOCAL(k_ld4o)(rec, p, qs, &w, &x, &y, &z);
        n2 = LOCAL(k_norm2)(w, x, y, z, &ok);
        if (VOP(bits)(ok) != KFULL) {
            size_t j;
            for (j = i; j < i + VW; ++j)
                LOCAL(st_q)(o + j * os, QF(inverse)(LOCAL(ld_q)(q + j * qs)));
            continue;
        }
        LOCAL(k_st4o)(rec, d, os, VOP(div)(w, n2), VOP(div)(VOP(neg)(x), n2), VOP(div)(VOP(neg)(y), n2),
                      VOP(div)(VOP(neg)(z), n2));
    }
    if (i < n && n >= VW && o != q) {
        LOCAL(k_inverse_all)(q + (n - VW) * qs, qs, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R qb[4 * VW], ob[4 * VW];
        LOCAL(k_tail_in)(qb, q + i * qs, qs, 4, n - i);
        LOCAL(k_inverse_all)(qb, 4, ob, 4, VW);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}

static void LOCAL(k_inverse)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    LOCAL(k_unary_streamed)(LOCAL(k_inverse_all), q, qs, o, os, 4, n);
}

#if VW == 1 && R_IS_FLOAT
/* One float quaternion's c / n (n = |q|, in range) by one division: c
 * times 1/n in double, rounded to float, is the correctly rounded c / n
 * that the core's division gives wherever that quotient is normal or
 * zero. The double product lies within 2^-51.9 (relative) of c / n, and
 * a normal quotient of two floats lies at least 2^-49 from the nearest
 * float midpoint (it cannot be one: the midpoint's 25-bit significand
 * times n's would need more than c's 24 bits). A subnormal quotient can
 * be a midpoint (c = 0x1.26p-113, n = 0x1.88p+35: c / n is halfway
 * between 2^-149 and 2^-148, and the product rounds to the wrong one).
 * In range, n < 2^64, so every quotient is normal or zero when no
 * component is non-zero and below 2^-62 in magnitude: k_tiny1 tests that
 * on the bits (integer units, beside the floating-point work); such
 * quaternions are divided. The scalar ISA's normalize took 4.04 ns per
 * quaternion with four divisions, 2.97 this way (a float compare per
 * component instead: 4.45). */
static inline int LOCAL(k_tiny1)(V c)
{
    uint32_t u;
    memcpy(&u, &c, sizeof u);
    return (u & 0x7fffffffu) - 1u < 0x20800000u - 1u; /* 0 < |c| < 2^-62 */
}
#endif

/* Lane-wise q / sqrt(|q|²) into d; returns 0 (nothing written) when a
 * lane needs the scalar core's scaled or degenerate branch. recip (a
 * constant at each call): one float quaternion by the reciprocal in
 * double (k_tiny1), which normalize takes; in nlerp, whose quaternion is
 * computed in registers, the bit tests made it slower (5.62 -> 7.40 ns). */
static inline int LOCAL(k_normalize_block)(int rec, V w, V x, V y, V z, R *d, size_t os, int recip)
{
    M ok;
    V nrm = VOP(sqrt)(LOCAL(k_norm2)(w, x, y, z, &ok));
    (void)recip;
    if (VOP(bits)(ok) != KFULL)
        return 0;
#if VW == 1 && R_IS_FLOAT
    if (recip && !(LOCAL(k_tiny1)(w) | LOCAL(k_tiny1)(x) | LOCAL(k_tiny1)(y) | LOCAL(k_tiny1)(z))) {
        const double rn = 1.0 / (double)nrm;
        LOCAL(k_st4o)(rec, d, os, (float)((double)w * rn), (float)((double)x * rn), (float)((double)y * rn),
                      (float)((double)z * rn));
        return 1;
    }
#endif
    LOCAL(k_st4o)(rec, d, os, VOP(div)(w, nrm), VOP(div)(x, nrm), VOP(div)(y, nrm), VOP(div)(z, nrm));
    return 1;
}

static void LOCAL(k_normalize_all)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    size_t i = 0;
    const int rec = qs == 4 && os == 4;
    for (; i + VW <= n; i += VW) {
        V w, x, y, z;
        LOCAL(k_ld4o)(rec, q + i * qs, qs, &w, &x, &y, &z);
        if (!LOCAL(k_normalize_block)(rec, w, x, y, z, o + i * os, os, 1)) {
            size_t j;
            for (j = i; j < i + VW; ++j)
                LOCAL(st_q)(o + j * os, QF(normalize)(LOCAL(ld_q)(q + j * qs)));
        }
    }
    if (i < n && n >= VW && o != q) {
        LOCAL(k_normalize_all)(q + (n - VW) * qs, qs, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R qb[4 * VW], ob[4 * VW];
        LOCAL(k_tail_in)(qb, q + i * qs, qs, 4, n - i);
        LOCAL(k_normalize_all)(qb, 4, ob, 4, VW);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}

static void LOCAL(k_normalize)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    LOCAL(k_unary_streamed)(LOCAL(k_normalize_all), q, qs, o, os, 4, n);
}

/* ---- nlerp: normalize((1 − t) a + t b'), b' = ±b (lq_quat?_nlerp) ------ */

static void LOCAL(k_nlerp_all)(const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n)
{
    size_t i = 0;
    const V zero = VOP(set1)(RC(0.0)), one = VOP(set1)(RC(1.0));
    const int rec = as == 4 && bs == 4 && os == 4;
    for (; i + VW <= n; i += VW) {
        V aw, ax, ay, az, bw, bx, by, bz, tt = LOCAL(k_ldo)(rec, t + i);
        LOCAL(k_ld4o)(rec, a + i * as, as, &aw, &ax, &ay, &az);
        LOCAL(k_ld4o)(rec, b + i * bs, bs, &bw, &bx, &by, &bz);
        /* The hemisphere test rounds exactly as lq_quat?_dot does, so a dot
         * product near zero picks the same sign as the scalar core. */
        V dot = KADD(KADD(KADD(KMUL(aw, bw), KMUL(ax, bx)), KMUL(ay, by)), KMUL(az, bz));
        M flip = VOP(lt)(dot, zero);
        M endpoint = VOP(mor)(VOP(eq)(tt, zero), VOP(eq)(tt, one));
        V u = KSUB_(one, tt);
        /* t·(−b) is (−t)·b bit for bit: flip t, one lane op instead of four. */
        V tf = KNEGIF(flip, tt);
        if (VOP(bits)(endpoint) != 0 ||
            !LOCAL(k_normalize_block)(rec, KADD(KMUL(u, aw), KMUL(tf, bw)), KADD(KMUL(u, ax), KMUL(tf, bx)),
                                      KADD(KMUL(u, ay), KMUL(tf, by)), KADD(KMUL(u, az), KMUL(tf, bz)),
                                      o + i * os, os, 0)) {
            size_t j;
            for (j = i; j < i + VW; ++j)
                LOCAL(st_q)(o + j * os, QF(nlerp)(LOCAL(ld_q)(a + j * as), LOCAL(ld_q)(b + j * bs), t[j]));
        }
    }
    if (i < n && n >= VW && o != a && o != b) {
        LOCAL(k_nlerp_all)(a + (n - VW) * as, as, b + (n - VW) * bs, bs, t + (n - VW), o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R ab[4 * VW], bb[4 * VW], tb[VW], ob[4 * VW];
        LOCAL(k_tail_in)(ab, a + i * as, as, 4, n - i);
        LOCAL(k_tail_in)(bb, b + i * bs, bs, 4, n - i);
        LOCAL(k_tail_in)(tb, t + i, 1, 1, n - i);
        LOCAL(k_nlerp_all)(ab, 4, bb, 4, tb, ob, 4, VW);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}

static void LOCAL(k_nlerp_range)(const void *call, size_t i, R *out, size_t n)
{
    const LOCAL(k_pair_call) *c = (const LOCAL(k_pair_call) *)call;
    LOCAL(k_nlerp_all)(c->a + i * c->as, c->as, c->b + i * c->bs, c->bs, c->t + i, out, 4, n);
}

/* Float only: double nlerp at n = 1e7 took longer streamed (AVX-512, ns
 * per element in three A/B rounds: 3.62-3.76 against 2.95-3.06). */
static void LOCAL(k_nlerp)(const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n)
{
    if (R_IS_FLOAT && (const R *)o != a && (const R *)o != b && LOCAL(k_streams)(os, 4, n)) {
        const LOCAL(k_pair_call) c = {a, b, t, as, bs};
        LOCAL(k_streamed)(LOCAL(k_nlerp_range), &c, o, 4, n);
    } else {
        LOCAL(k_nlerp_all)(a, as, b, bs, t, o, os, n);
    }
}

/* ---- quaternion → matrix, 2/|q|² scaling (lq_quat?_to_mat3) ------------- */

/* One block's matrices e at m: numbers 0..3 and 4..7 of each 3×3 matrix
 * as 4-number records (the shim's transpose at stride os), number 8 by
 * itself; to_mat4's rows are 4-number records. */
static inline void LOCAL(k_st_mat)(R *m, size_t os, int dim, V e[3][3])
{
    if (dim == 3) {
        VOP(scatter)(m + 8, os, e[2][2]);
        VOP(st4)(m, os, e[0][0], e[0][1], e[0][2], e[1][0]);
        VOP(st4)(m + 4, os, e[1][1], e[1][2], e[2][0], e[2][1]);
    } else {
        const V zero = VOP(set1)(RC(0.0)), one = VOP(set1)(RC(1.0));
        VOP(st4)(m, os, e[0][0], e[0][1], e[0][2], zero);
        VOP(st4)(m + 4, os, e[1][0], e[1][1], e[1][2], zero);
        VOP(st4)(m + 8, os, e[2][0], e[2][1], e[2][2], zero);
        VOP(st4)(m + 12, os, zero, zero, zero, one);
    }
}

/* A block with a lane outside the core's main branch: the core. */
static inline void LOCAL(k_to_mat_core)(const R *q, size_t qs, R *o, size_t os, int dim)
{
    if (dim == 3)
        KS(to_mat3)(q, qs, o, os, VW);
    else
        KS(to_mat4)(q, qs, o, os, VW);
}

#ifdef VM9
/* Whole blocks of packed 3×3 outputs through k_st9 (its streaming stores
 * where nt) until a block has a lane outside the core's main branch;
 * returns the number of matrices written. Each pass loads the next block
 * and takes its scale 2/|q|² before making this block's matrices, so the
 * division's latency is off the path from load to store (AVX-512, n =
 * 1000, ns per matrix: float 0.79 -> 0.64, double 1.77 -> 1.30). The
 * block for the core is left to the caller, so that no call sits in this
 * loop: with one there GCC kept the next block's registers on the stack
 * and the gain was gone. */
static size_t LOCAL(k_to_mat3_st9_run)(const R *q, size_t qs, R *o, size_t n, int nt)
{
    const size_t nb = n / VW;
#if defined(VREC4) && defined(VREC3)
    const int rec = qs == 4;
#else
    const int rec = 0;
#endif
    size_t b;
    V w = VOP(set1)(RC(0.0)), x = w, y = w, z = w, s = w;
    M ok = VOP(eq)(w, w);
    for (b = 0; b <= nb; ++b) {
        V nw = w, nx = x, ny = y, nz = z, ns = s;
        M nok = ok;
        if (b < nb) {
            LOCAL(k_ld4o)(rec, q + b * VW * qs, qs, &nw, &nx, &ny, &nz);
            ns = LOCAL(k_quat_m3_scale)(nw, nx, ny, nz, &nok);
        }
        if (b > 0) {
            V e[3][3];
            if (VOP(bits)(ok) != KFULL)
                return (b - 1) * VW;
            LOCAL(k_quat_m3_of_scale)(s, w, x, y, z, e);
            LOCAL(k_st9)(o + 9 * (b - 1) * VW, e, nt, rec);
        }
        w = nw, x = nx, y = ny, z = nz, s = ns, ok = nok;
    }
    return nb * VW;
}

/* The whole blocks of n packed 3×3 outputs: k_to_mat3_st9_run, and the
 * core for each block it stops at. Returns the number of matrices
 * written. */
static size_t LOCAL(k_to_mat3_st9)(const R *q, size_t qs, R *o, size_t n, int nt)
{
    size_t i = 0;
    while (i + VW <= n) {
        i += LOCAL(k_to_mat3_st9_run)(q + i * qs, qs, o + 9 * i, n - i, nt);
        if (i + VW <= n) {
            LOCAL(k_to_mat_core)(q + i * qs, qs, o + 9 * i, 9, 3);
            i += VW;
        }
    }
    return i;
}
#endif

/* dim 3: 9 entries per matrix; dim 4: [R 0; 0ᵀ 1], 16 entries. In groups
 * (KGROUP): the scales 2/|q|² of the group's blocks, then their matrices
 * (n = 1000, ns per matrix, float / double to_mat3: scalar 4.71 -> 3.93 /
 * 4.76 -> 3.88, SSE2 2.06 -> 1.71 / 3.41 -> 2.63, AVX2 1.37 -> 1.06 /
 * 2.35 -> 1.79). Always inlined, its tail block run by `tail` (the
 * caller, as for k_transform_gen), so that dim is a constant in each
 * caller: GCC stopped specialising it itself in the AVX-512 table once
 * that held more code (to_mat4 float, n = 1000: 1.26 -> 1.52 ns). */
LQ_ALWAYS_INLINE void LOCAL(k_to_mat_gen)(const R *q, size_t qs, R *o, size_t os, size_t n, int dim,
                                           LOCAL(k_unary_fn) tail)
{
    size_t i = 0;
#ifdef VM9
    if (dim == 3 && os == 9)
        i = LOCAL(k_to_mat3_st9)(q, qs, o, n, 0);
#endif
    while (i + VW <= n) {
        const size_t nb = (n - i) / VW < KGROUP ? (n - i) / VW : KGROUP;
        V s[KGROUP], qw[KGROUP], qx[KGROUP], qy[KGROUP], qz[KGROUP];
        unsigned okb[KGROUP];
        size_t b;
        for (b = 0; b < nb; ++b) {
            M ok;
            VOP(ld4)(q + (i + b * VW) * qs, qs, &qw[b], &qx[b], &qy[b], &qz[b]);
            s[b] = LOCAL(k_quat_m3_scale)(qw[b], qx[b], qy[b], qz[b], &ok);
            okb[b] = VOP(bits)(ok);
        }
        for (b = 0; b < nb; ++b, i += VW) {
            V e[3][3];
            if (okb[b] != KFULL) {
                LOCAL(k_to_mat_core)(q + i * qs, qs, o + i * os, os, dim);
                continue;
            }
            LOCAL(k_quat_m3_of_scale)(s[b], qw[b], qx[b], qy[b], qz[b], e);
            LOCAL(k_st_mat)(o + i * os, os, dim, e);
        }
    }
    if (i < n && n >= VW && o != q) {
        tail(q + (n - VW) * qs, qs, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        const size_t cnt = dim == 3 ? 9 : 16;
        R qb[4 * VW], ob[16 * VW];
        LOCAL(k_tail_in)(qb, q + i * qs, qs, 4, n - i);
        tail(qb, 4, ob, cnt, VW);
        LOCAL(k_tail_out)(o + i * os, os, cnt, ob, n - i);
    }
}

static void LOCAL(k_to_mat3_all)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    LOCAL(k_to_mat_gen)(q, qs, o, os, n, 3, LOCAL(k_to_mat3_all));
}

static void LOCAL(k_to_mat4_all)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    LOCAL(k_to_mat_gen)(q, qs, o, os, n, 4, LOCAL(k_to_mat4_all));
}

/* Large packed 3×3 outputs stream from the registers: where k_st9 stores
 * whole lines (VM9), its last transposes write them by streaming stores
 * (VSTREAM), interleaved with the work of the next blocks. Float, n = 1e7,
 * AVX-512 on a Zen 5: 1.47 -> 1.24 ns per matrix; through a chunk
 * (k_unary_streamed) 1.63, and with AVX2 and SSE2 (no VM9) k_st9's
 * 16- and 32-byte streaming stores took longer than their plain 4-number
 * records (2.1 and 3.7 against 1.4 and 1.8). Float only: double 3×3
 * matrices took longer streamed (4.1-4.6 against 3.3-3.6 ns per matrix in
 * three A/B rounds). */
static void LOCAL(k_to_mat3)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
#if defined(VSTREAM) && defined(VM9) && R_IS_FLOAT
    if ((const R *)o != q && LOCAL(k_streams)(os, 9, n)) {
        const size_t first = LOCAL(k_nt_first)(o, 9);
        if (first < VNT_ALIGN / sizeof(R)) {
            LOCAL(k_to_mat3_all)(q, qs, o, os, first);
            const size_t done = first + LOCAL(k_to_mat3_st9)(q + first * qs, qs, o + 9 * first, n - first, 1);
            VOP(fence)();
            LOCAL(k_to_mat3_all)(q + done * qs, qs, o + 9 * done, os, n - done);
            return;
        }
    }
#endif
    LOCAL(k_to_mat3_all)(q, qs, o, os, n);
}

static void LOCAL(k_to_mat4)(const R *q, size_t qs, R *o, size_t os, size_t n)
{
    LOCAL(k_unary_streamed)(LOCAL(k_to_mat4_all), q, qs, o, os, 16, n);
}

/* ---- 4×4 transforms of points and directions (lq_mat4?_transform_*) ---- */

/* The scalar core's sums, left to right: m[r][0] x + m[r][1] y + m[r][2] z
 * (+ m[r][3] for points); a projective bottom row (proj: tested once per
 * call, as the scalar function does per element) divides by its own sum.
 * points and proj are constants at each call, so the loops over rows
 * unroll and the matrix stays in registers. */
typedef void (*LOCAL(k_transform_fn))(const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n);

/* The tail is one more block, run by `tail` (the caller's own wrapper,
 * the same body with the same flags): the last VW elements again when
 * out of place, else padded copies. Through the wrapper, not a call to
 * itself, because an always-inlined function may not recurse (GCC
 * refuses it unoptimised). Always inlined so that points and proj are
 * constants and the row loops unroll: GCC stopped inlining it in the
 * scalar table, which holds every kernel (measured 1.18 -> 2.67 ns per
 * point). */
LQ_ALWAYS_INLINE void LOCAL(k_transform_gen)(const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n,
                                              int points, int proj, LOCAL(k_transform_fn) tail)
{
    size_t i = 0;
    const int rows = proj ? 4 : 3;
    V m[4][4];
    int r, c;
    for (r = 0; r < 4; ++r)
        for (c = 0; c < 4; ++c)
            m[r][c] = VOP(set1)(t->m[r][c]);
    KUNROLL_W1
    for (; i + VW <= n; i += VW) {
        V x, y, z, res[4];
        LOCAL(k_ld3)(p + i * ps, ps, &x, &y, &z);
        for (r = 0; r < rows; ++r) {
            res[r] = KADD(KADD(KMUL(m[r][0], x), KMUL(m[r][1], y)), KMUL(m[r][2], z));
            if (points)
                res[r] = KADD(res[r], m[r][3]);
        }
        if (proj) {
            res[0] = VOP(div)(res[0], res[3]);
            res[1] = VOP(div)(res[1], res[3]);
            res[2] = VOP(div)(res[2], res[3]);
        }
        LOCAL(k_st3)(o + i * os, os, res[0], res[1], res[2]);
    }
    if (i < n && n >= VW && o != p) {
        tail(t, p + (n - VW) * ps, ps, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R pb[3 * VW], ob[3 * VW];
        LOCAL(k_tail_in)(pb, p + i * ps, ps, 3, n - i);
        tail(t, pb, 3, ob, 3, VW);
        LOCAL(k_tail_out)(o + i * os, os, 3, ob, n - i);
    }
}

static void LOCAL(k_transform_affine)(const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n)
{
    LOCAL(k_transform_gen)(t, p, ps, o, os, n, 1, 0, LOCAL(k_transform_affine));
}

static void LOCAL(k_transform_proj)(const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n)
{
    LOCAL(k_transform_gen)(t, p, ps, o, os, n, 1, 1, LOCAL(k_transform_proj));
}

static void LOCAL(k_transform_points)(const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n)
{
    if (t->m[3][0] == RC(0.0) && t->m[3][1] == RC(0.0) && t->m[3][2] == RC(0.0) && t->m[3][3] == RC(1.0))
        LOCAL(k_transform_affine)(t, p, ps, o, os, n);
    else
        LOCAL(k_transform_proj)(t, p, ps, o, os, n);
}

static void LOCAL(k_transform_dirs)(const M4 *t, const R *p, size_t ps, R *o, size_t os, size_t n)
{
    LOCAL(k_transform_gen)(t, p, ps, o, os, n, 0, 0, LOCAL(k_transform_dirs));
}

/* ---- matrix → quaternion, Shepperd's pivot per lane (lq_mat3?_to_quat) -- */

/* The core's canonical sign: the first non-zero of w, x, y, z positive;
 * + 0 turns the −0s of the negation into +0. */
static inline void LOCAL(k_canonical_sign)(V *w, V *x, V *y, V *z)
{
    const V zero = VOP(set1)(RC(0.0));
    const M flip = VOP(mor)(
        VOP(lt)(*w, zero),
        VOP(mand)(VOP(eq)(*w, zero),
                  VOP(mor)(VOP(lt)(*x, zero),
                           VOP(mand)(VOP(eq)(*x, zero),
                                     VOP(mor)(VOP(lt)(*y, zero), VOP(mand)(VOP(eq)(*y, zero), VOP(lt)(*z, zero)))))));
    *w = KADD(KNEGIF(flip, *w), zero);
    *x = KADD(KNEGIF(flip, *x), zero);
    *y = KADD(KNEGIF(flip, *y), zero);
    *z = KADD(KNEGIF(flip, *z), zero);
}

/* Whether every entry of the block's matrices lies in [−4, 4] (false
 * for NaN and infinity): the core's condition for Shepperd's step without
 * rescaling. p is the first matrix, a the block's entries (a[3 row + col]
 * = m[row][col], lane by lane). */
#if VW == 1
/* One matrix: on the magnitudes' bits, which order as the numbers do:
 * 4 − |m| as integers is negative exactly where |m| > 4 or m is NaN, and
 * the sign bits of the nine differences are or-ed. Integer operations
 * leave the floating-point units to the formula (the sum of squares
 * below took 17 % of the element's time at width 1, measured). */
static inline int LOCAL(k_within4)(const R *p, const V a[9])
{
#if R_IS_FLOAT
    typedef uint32_t U;
    const U magnitude = 0x7fffffffu, four = 0x40800000u;
#else
    typedef uint64_t U;
    const U magnitude = 0x7fffffffffffffffu, four = 0x4010000000000000u;
#endif
    U bad = 0, u;
    int e;
    (void)a;
    for (e = 0; e < 9; ++e) {
        memcpy(&u, p + e, sizeof u);
        bad |= four - (u & magnitude);
    }
    return !(bad >> (8 * sizeof(U) - 1));
}
#else
/* Every entry lies in [−4, 4] where the computed Σ a² <= 16: each rounded
 * partial sum (fused or not) is at least the rounded square of every
 * entry in it, and the square of a number beyond 4 rounds above 16; NaN
 * and infinity fail. A rotation has Σ a² = 3. Other matrices with entries
 * in [−4, 4] go to the core as well, which gives the same result. One
 * multiply-add per entry instead of two compares and two ands. */
static inline int LOCAL(k_within4)(const R *p, const V a[9])
{
    V sq = KMUL(a[0], a[0]);
    int e;
    (void)p;
    for (e = 1; e < 9; ++e)
        sq = VOP(fma)(a[e], a[e], sq);
    return VOP(bits)(VOP(le)(sq, VOP(set1)(RC(16.0)))) == KFULL;
}
#endif

/* Shepperd's step of the core (lq_mat3?_to_quat) on a block of matrices
 * with entries in [−4, 4], before normalization: the four candidates,
 * the pivot chosen as the core chooses it (a later candidate wins only
 * when strictly greater), and the pivot's formula, lane by lane.
 * a[3 row + col] = m[row][col]. */
#if VW == 1
/* One matrix: the pivot as an index, each component picked by it from
 * the products, so that no branch depends on which diagonal is largest
 * (a coin toss for random rotations; the selects were branches here).
 * Float / double, ns per matrix, n = 1000: 14.0 -> 12.3 / 15.7 -> 14.2;
 * n = 100 000: 16.9 -> 16.4 / 18.8 -> 18.0. */
static inline void LOCAL(k_shepperd)(const V a[9], V *w, V *x, V *y, V *z)
{
    static const unsigned char pick[4][4] = {{0, 1, 2, 3}, {1, 0, 4, 5}, {2, 4, 0, 6}, {3, 5, 6, 0}};
    R c[4], val[7], r, d;
    unsigned k = 0;
    c[0] = RC(1.0) + a[0] + a[4] + a[8];
    c[1] = RC(1.0) + a[0] - a[4] - a[8];
    c[2] = RC(1.0) - a[0] + a[4] - a[8];
    c[3] = RC(1.0) - a[0] - a[4] + a[8];
    k = c[k] < c[1] ? 1u : k;
    k = c[k] < c[2] ? 2u : k;
    k = c[k] < c[3] ? 3u : k;
    r = VOP(sqrt)(c[k]);
    d = RC(0.5) / r;
    val[0] = RC(0.5) * r;
    val[1] = (a[7] - a[5]) * d;
    val[2] = (a[2] - a[6]) * d;
    val[3] = (a[3] - a[1]) * d;
    val[4] = (a[1] + a[3]) * d;
    val[5] = (a[2] + a[6]) * d;
    val[6] = (a[5] + a[7]) * d;
    *w = val[pick[k][0]];
    *x = val[pick[k][1]];
    *y = val[pick[k][2]];
    *z = val[pick[k][3]];
}
#else
static inline void LOCAL(k_shepperd)(const V a[9], V *qw, V *qx, V *qy, V *qz)
{
    const V one = VOP(set1)(RC(1.0)), half = VOP(set1)(RC(0.5));
    V ck = KADD(KADD(KADD(one, a[0]), a[4]), a[8]);
    const V c1 = KSUB_(KSUB_(KADD(one, a[0]), a[4]), a[8]);
    const V c2 = KSUB_(KADD(KSUB_(one, a[0]), a[4]), a[8]);
    const V c3 = KADD(KSUB_(KSUB_(one, a[0]), a[4]), a[8]);
    V r, d, hr, swx, swy, swz, sxy, sxz, syz, w, x, y, z;
    M p1, p2, p3;
    p1 = VOP(lt)(ck, c1);
    ck = VOP(sel)(p1, c1, ck);
    p2 = VOP(lt)(ck, c2);
    ck = VOP(sel)(p2, c2, ck);
    p3 = VOP(lt)(ck, c3);
    ck = VOP(sel)(p3, c3, ck);
    r = VOP(sqrt)(ck);
    d = VOP(div)(half, r);
    hr = KMUL(half, r);
    swx = KMUL(KSUB_(a[7], a[5]), d);
    swy = KMUL(KSUB_(a[2], a[6]), d);
    swz = KMUL(KSUB_(a[3], a[1]), d);
    sxy = KMUL(KADD(a[1], a[3]), d);
    sxz = KMUL(KADD(a[2], a[6]), d);
    syz = KMUL(KADD(a[5], a[7]), d);
    /* Pivot 0, then overwritten where a later pivot won (last wins). */
    w = VOP(sel)(p1, swx, hr);
    x = VOP(sel)(p1, hr, swx);
    y = VOP(sel)(p1, sxy, swy);
    z = VOP(sel)(p1, sxz, swz);
    w = VOP(sel)(p2, swy, w);
    x = VOP(sel)(p2, sxy, x);
    y = VOP(sel)(p2, hr, y);
    z = VOP(sel)(p2, syz, z);
    *qw = VOP(sel)(p3, swz, w);
    *qx = VOP(sel)(p3, sxz, x);
    *qy = VOP(sel)(p3, syz, y);
    *qz = VOP(sel)(p3, hr, z);
}
#endif

/* The scalar function's main path, for blocks whose squared entries sum
 * to at most 16 (so all lie in [−4, 4]: no rescaling): Shepperd's step
 * (k_shepperd), then normalize and the canonical sign, in the core's
 * operations. Other blocks go through the scalar core. In groups
 * (KGROUP): the group's unnormalised quaternions, then their
 * normalization (n = 1000, ns per matrix, float / double: scalar
 * 17.6 -> 13.9 / 20.1 -> 15.6, SSE2
 * 6.6 -> 5.8 / 13.7 -> 11.8, AVX2 2.8 -> 2.3 / 6.3 -> 4.7, AVX-512
 * 1.8 -> 1.5 / 3.7 -> 3.1). */
static void LOCAL(k_mat3_to_quat)(const R *mp, size_t ms, R *o, size_t os, size_t n)
{
    size_t i = 0;
    while (i + VW <= n) {
        const size_t nb = (n - i) / VW < KGROUP ? (n - i) / VW : KGROUP;
        V qw[KGROUP], qx[KGROUP], qy[KGROUP], qz[KGROUP];
        int main_path[KGROUP];
        size_t b;
        for (b = 0; b < nb; ++b) {
            const R *p = mp + (i + b * VW) * ms;
            V a[9];
#ifdef VM9
            if (ms == 9) {
                LOCAL(k_ld9)(p, a);
            } else
#endif
            {
                VOP(ld4)(p, ms, &a[0], &a[1], &a[2], &a[3]);
                VOP(ld4)(p + 4, ms, &a[4], &a[5], &a[6], &a[7]);
                a[8] = VOP(gather)(p + 8, ms);
            }
            main_path[b] = LOCAL(k_within4)(p, a);
            if (!main_path[b])
                continue;
            LOCAL(k_shepperd)(a, &qw[b], &qx[b], &qy[b], &qz[b]);
        }
        for (b = 0; b < nb; ++b, i += VW) {
            const R *p = mp + i * ms;
            V w = qw[b], x = qx[b], y = qy[b], z = qz[b], nrm;
            M ok;
            if (!main_path[b]) {
                KS(mat3_to_quat)(p, ms, o + i * os, os, VW);
                continue;
            }
            /* normalize: |q|² >= 1/4 here (the pivot component is r/2 >=
             * 1/2), so the core takes its plain branch; checked anyway. */
            nrm = VOP(sqrt)(LOCAL(k_norm2)(w, x, y, z, &ok));
            if (VOP(bits)(ok) != KFULL) {
                KS(mat3_to_quat)(p, ms, o + i * os, os, VW);
                continue;
            }
            w = VOP(div)(w, nrm);
            x = VOP(div)(x, nrm);
            y = VOP(div)(y, nrm);
            z = VOP(div)(z, nrm);
            LOCAL(k_canonical_sign)(&w, &x, &y, &z);
            VOP(st4)(o + i * os, os, w, x, y, z);
        }
    }
    if (i < n && n >= VW && o != mp) {
        LOCAL(k_mat3_to_quat)(mp + (n - VW) * ms, ms, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R mb[9 * VW], ob[4 * VW];
        LOCAL(k_tail_in)(mb, mp + i * ms, ms, 9, n - i);
        LOCAL(k_mat3_to_quat)(mb, 9, ob, 4, VW);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}

/* ---- make_continuous (lq_quat?_make_continuous) -------------------------
 * q[i] is negated when q[i] · q[i−1] < 0 with q[i−1] already processed.
 * Negating q[i−1] negates the rounded dot product exactly, so with d the
 * dot products of the stored neighbours the decisions are a scan over
 * signs: q[i] flips when d < 0 after an unflipped q[i−1], when d > 0 after
 * a flipped one (never for NaN or zero). A block's dot products are
 * computed lane-wise (lane 0 against the already written q[i−1]), the
 * scan runs over the sign bits, and the block is rewritten only where
 * something flips (multiplying by −1 is exact negation). */
static void LOCAL(k_make_continuous)(R *q, size_t qs, size_t n)
{
    size_t i = 1;
    const V zero = VOP(set1)(RC(0.0));
    R sign[VW];
    for (; i + VW <= n; i += VW) {
        V w, x, y, z, pw, px, py, pz, d;
        unsigned neg, pos, flips = 0, l;
        int prev_flipped = 0;
        VOP(ld4)(q + i * qs, qs, &w, &x, &y, &z);
        VOP(ld4)(q + (i - 1) * qs, qs, &pw, &px, &py, &pz);
        d = KADD(KADD(KADD(KMUL(w, pw), KMUL(x, px)), KMUL(y, py)), KMUL(z, pz));
        neg = VOP(bits)(VOP(lt)(d, zero));
        if (neg == 0) /* nothing flips until a negative product */
            continue;
        pos = VOP(bits)(VOP(lt)(zero, d));
        for (l = 0; l < (unsigned)VW; ++l) {
            /* lane 0's neighbour is already processed: its d is final */
            const int flip = (l == 0 || !prev_flipped) ? (int)((neg >> l) & 1u) : (int)((pos >> l) & 1u);
            sign[l] = flip ? RC(-1.0) : RC(1.0);
            flips |= (unsigned)flip << l;
            prev_flipped = flip;
        }
        if (flips) {
            const V sg = VOP(loadu)(sign);
            VOP(st4)(q + i * qs, qs, KMUL(w, sg), KMUL(x, sg), KMUL(y, sg), KMUL(z, sg));
        }
    }
    for (; i < n; ++i) {
        Q cur = LOCAL(ld_q)(q + i * qs);
        if (QF(dot)(cur, LOCAL(ld_q)(q + (i - 1) * qs)) < RC(0.0))
            LOCAL(st_q)(q + i * qs, QF(neg)(cur));
    }
}

/* ==== polynomial kernels (not bit-identical; bounds in batch.h) ==== */

/* ---- slerp: the core's midpoint arc with polynomial atan and sin/cos -----
 *
 * Not bit-identical (batch.h states the bound, tests/simd checks it): the
 * scalar core's libm atan2, sin and cos are replaced by Cephes' minimax
 * polynomials (Moshier, Cephes Math Library, atan.c/atanf.c and
 * sin.c/sinf.c: within 1 ε on their ranges), with Cody–Waite reduction
 * by π/2 (skipped when every phase is within π/4 already), and a few
 * divisions by multiplications with a reciprocal. A block whose t are
 * all in [0, 1] (the usual call) takes the series path instead: the
 * arc's two coefficients as power series in cos α − 1 (k_arc_series), no
 * angle at all. Every guard of lq_quat?_slerp stays and rounds as in the
 * core: unitize (pass through within 4ε of unit, else divide by the
 * norm), the hemisphere test on the rounded dot product, t exactly 0 or 1
 * returning the unitized endpoint bit for bit. Lanes the polynomial path
 * does not cover send their block to the scalar core: a norm outside
 * [smallest normal, max] (zero, subnormal, non-finite input; b − a that
 * small, i.e. a == b to rounding), |φ| = |t − ½|·Ω above 8192 (huge or
 * non-finite t), and the rounding-level cases the core treats apart
 * (|b − a| > |a + b|; on the atan path also a vanishing orthogonal
 * component, which the series path never divides by: there d' that small
 * means b = a to within rounding, and the arc is a at every t).
 */

/* atan(n/d) for 0 <= n <= d, d > 0, with one division: below the switch
 * point (n/d <= tan π/8 in float, 0.66 in double) the polynomial of n/d,
 * above it π/4 + atan((n − d)/(n + d)), the quotient taken from n and d
 * directly rather than from a rounded n/d (Cephes atanf / atan, with the
 * reduction folded into the one division). */
static inline V LOCAL(k_atan_div)(V n, V d)
{
#if R_IS_FLOAT
    const M big = VOP(lt)(KMUL(VOP(set1)(0.41421356237309505f), d), n);
    const V x = VOP(div)(VOP(sel)(big, KSUB_(n, d), n), VOP(sel)(big, KADD(n, d), d));
    const V z = KMUL(x, x);
    V p = VOP(fma)(VOP(set1)(8.05374449538e-2f), z, VOP(set1)(-1.38776856032e-1f));
    V y;
    p = VOP(fma)(p, z, VOP(set1)(1.99777106478e-1f));
    p = VOP(fma)(p, z, VOP(set1)(-3.33329491539e-1f));
    y = VOP(fma)(KMUL(p, z), x, x);
    return VOP(sel)(big, KADD(y, VOP(set1)(0.78539816339744830962f)), y);
#else
    const M big = VOP(lt)(KMUL(VOP(set1)(0.66), d), n);
    const V x = VOP(div)(VOP(sel)(big, KSUB_(n, d), n), VOP(sel)(big, KADD(n, d), d));
    const V z = KMUL(x, x);
    V p = VOP(fma)(VOP(set1)(-8.750608600031904122785e-1), z, VOP(set1)(-1.615753718733365076637e1));
    V q = KADD(z, VOP(set1)(2.485846490142306297962e1));
    V y;
    p = VOP(fma)(p, z, VOP(set1)(-7.500855792314704667340e1));
    p = VOP(fma)(p, z, VOP(set1)(-1.228866684490136173410e2));
    p = VOP(fma)(p, z, VOP(set1)(-6.485021904942025371773e1));
    q = VOP(fma)(q, z, VOP(set1)(1.650270098316988542046e2));
    q = VOP(fma)(q, z, VOP(set1)(4.328810604912902668951e2));
    q = VOP(fma)(q, z, VOP(set1)(4.853903996359136964868e2));
    q = VOP(fma)(q, z, VOP(set1)(1.945506571482613964425e2));
    y = VOP(fma)(KMUL(x, z), VOP(div)(p, q), x);
    /* π/4 in two parts: 0.785398163397448309616 + 3.06e-17. */
    return VOP(sel)(big, KADD(KADD(VOP(set1)(0.785398163397448309616), y), VOP(set1)(3.061616997868382943065e-17)),
                    y);
#endif
}

/* atan2(y, x) for y, x >= 0: the octant reduction (the smaller over the
 * larger) to k_atan_div, then π/2 − r above the diagonal, π/2 in two
 * parts. Both zero gives 0 where zero_ok (a constant), else NaN. */
static inline V LOCAL(k_atan2_pos)(V y, V x, int zero_ok)
{
#if R_IS_FLOAT
    const V half_pi = VOP(set1)(1.57079637f), half_pi_lo = VOP(set1)(-4.37113883e-8f);
#else
    const V half_pi = VOP(set1)(1.57079632679489661923), half_pi_lo = VOP(set1)(6.123233995736766036e-17);
#endif
    V hi = VOP(max)(y, x), r;
    if (zero_ok) /* atan(0/1) */
        hi = VOP(sel)(VOP(eq)(hi, VOP(set1)(RC(0.0))), VOP(set1)(RC(1.0)), hi);
    r = LOCAL(k_atan_div)(VOP(min)(y, x), hi);
    return VOP(sel)(VOP(le)(y, x), r, KADD(KSUB_(half_pi, r), half_pi_lo));
}

/* The sin and cos polynomials (Cephes) of r in [−π/4, π/4]. */
static inline void LOCAL(k_sincos_poly)(V r, V *sp, V *cp)
{
    const V z = KMUL(r, r);
    V ps, pc;
#if R_IS_FLOAT
    ps = VOP(fma)(VOP(set1)(-1.9515295891e-4f), z, VOP(set1)(8.3321608736e-3f));
    ps = VOP(fma)(ps, z, VOP(set1)(-1.6666654611e-1f));
    pc = VOP(fma)(VOP(set1)(2.443315711809948e-5f), z, VOP(set1)(-1.388731625493765e-3f));
    pc = VOP(fma)(pc, z, VOP(set1)(4.166664568298827e-2f));
#else
    ps = VOP(fma)(VOP(set1)(1.58962301576546568060e-10), z, VOP(set1)(-2.50507477628578072866e-8));
    ps = VOP(fma)(ps, z, VOP(set1)(2.75573136213857245213e-6));
    ps = VOP(fma)(ps, z, VOP(set1)(-1.98412698295895385996e-4));
    ps = VOP(fma)(ps, z, VOP(set1)(8.33333333332211858878e-3));
    ps = VOP(fma)(ps, z, VOP(set1)(-1.66666666666666307295e-1));
    pc = VOP(fma)(VOP(set1)(-1.13585365213876817300e-11), z, VOP(set1)(2.08757008419747316778e-9));
    pc = VOP(fma)(pc, z, VOP(set1)(-2.75573141792967388112e-7));
    pc = VOP(fma)(pc, z, VOP(set1)(2.48015872888517045348e-5));
    pc = VOP(fma)(pc, z, VOP(set1)(-1.38888888888730564116e-3));
    pc = VOP(fma)(pc, z, VOP(set1)(4.16666666666665929218e-2));
#endif
    *sp = VOP(fma)(KMUL(r, z), ps, r);
    *cp = VOP(fma)(KMUL(z, z), pc, VOP(fnma)(VOP(set1)(RC(0.5)), z, VOP(set1)(RC(1.0))));
}

/* sin and cos of x, |x| <= 8192: k = nearest integer to x·2/π (by the
 * add-and-subtract of 1.5·2^(mantissa bits)), r = x − k·π/2 in three parts
 * (each product exact), the polynomials on [−π/4, π/4], and the quadrant
 * k mod 4 as k − 4·round(k/4) in {−2, −1, 0, 1, 2}. */
static inline void LOCAL(k_sincos)(V x, V *s, V *c)
{
#if R_IS_FLOAT
    const V magic = VOP(set1)(12582912.0f);
    const V p1 = VOP(set1)(1.5703125f), p2 = VOP(set1)(4.837512969970703125e-4f);
    const V p3 = VOP(set1)(7.54978995489188216e-8f);
#else
    const V magic = VOP(set1)(6755399441055744.0);
    const V p1 = VOP(set1)(1.57079625129699707031e0), p2 = VOP(set1)(7.54978941586159635335e-8);
    const V p3 = VOP(set1)(5.39030285815811905290e-15);
#endif
    const V k = KSUB_(KADD(KMUL(x, VOP(set1)(RC(0.63661977236758134308))), magic), magic);
    const V r = KSUB_(KSUB_(KSUB_(x, KMUL(k, p1)), KMUL(k, p2)), KMUL(k, p3));
    const V f = KSUB_(k, KMUL(VOP(set1)(RC(4.0)), KSUB_(KADD(KMUL(k, VOP(set1)(RC(0.25))), magic), magic)));
    V sp, cp;
    M q1, q2, q3;
    LOCAL(k_sincos_poly)(r, &sp, &cp);
    q1 = VOP(eq)(f, VOP(set1)(RC(1.0)));
    q3 = VOP(eq)(f, VOP(set1)(RC(-1.0)));
    q2 = VOP(mor)(VOP(eq)(f, VOP(set1)(RC(2.0))), VOP(eq)(f, VOP(set1)(RC(-2.0))));
    *s = VOP(sel)(q1, cp, VOP(sel)(q2, VOP(neg)(sp), VOP(sel)(q3, VOP(neg)(cp), sp)));
    *c = VOP(sel)(q1, VOP(neg)(sp), VOP(sel)(q2, VOP(neg)(cp), VOP(sel)(q3, sp, cp)));
}

/* k_sincos with the reduction skipped when every |x| <= 0.785: there k
 * rounds to 0 (|x|·2/π < 1/2), r = x and the quadrant is 0, so the
 * result is k_sincos's bit for bit, without the reduction's dependent
 * steps. slerp's phase, |t − ½|·Ω with Ω <= π/2, is always there for t in
 * [0, 1]. */
static inline void LOCAL(k_sincos_near)(V x, V *s, V *c)
{
    const V lim = VOP(set1)(RC(0.785));
    if (VOP(bits)(VOP(mand)(VOP(le)(VOP(neg)(lim), x), VOP(le)(x, lim))) == KFULL)
        LOCAL(k_sincos_poly)(x, s, c);
    else
        LOCAL(k_sincos)(x, s, c);
}

/* The core's unitize: q when |q|² is within 4ε of 1, else q / |q|
 * (divided, as normalize does). *ok: |q|² in [smallest normal, max].
 * Returns |q|² for the lanes kept as they are, 1 for the divided ones. */
static inline V LOCAL(k_unitize)(V *w, V *x, V *y, V *z, M *ok)
{
    const V n2 = LOCAL(k_norm2)(*w, *x, *y, *z, ok), one = VOP(set1)(RC(1.0));
    const V dev = KSUB_(n2, one), tol = VOP(set1)(RC(4.0) * R_EPS);
    const M keep = VOP(mand)(VOP(le)(dev, tol), VOP(le)(VOP(neg)(tol), dev));
    V nrm;
    if (VOP(bits)(keep) == KFULL) /* all unit already: the usual input */
        return n2;
    nrm = VOP(sqrt)(n2);
    *w = VOP(sel)(keep, *w, VOP(div)(*w, nrm));
    *x = VOP(sel)(keep, *x, VOP(div)(*x, nrm));
    *y = VOP(sel)(keep, *y, VOP(div)(*y, nrm));
    *z = VOP(sel)(keep, *z, VOP(div)(*z, nrm));
    return VOP(sel)(keep, n2, one);
}

/* The arc's two coefficients for the half angle α (0 <= α <= π/4) and a
 * phase u in [−1, 1], from w = cos α − 1 alone, with no angle, atan or sin:
 *   F = sin(uα) / sin α = u · Σ b_i w^i,  b_i = b_{i−1} (u² − i²) / (i(2i+1)),
 *   G = cos(uα)         =     Σ c_i w^i,  c_i = c_{i−1} (u² − (i−1)²) / (i(2i−1)),
 * b_0 = c_0 = 1: the series of sin(uα)/sin α and cos(uα) about α = 0 in
 * powers of cos α − 1 (the hypergeometric series behind Eberly, "A Fast
 * and Accurate Algorithm for Computing SLERP", J. Graphics, GPU and Game
 * Tools 15(3), 2011, taken here at the half angle, where |w| <= 1 − √½
 * and each term is at most 0.15 of the one before). The last term is
 * scaled by 1 + μ for the tail (μ fitted to the worst case over u and α).
 * Float: six terms of F and five of G, within 0.07ε and 0.013ε of the
 * true values; double: sixteen and fifteen, within 0.044ε and 0.024ε.
 * Evaluated in Horner form, each step one fma on the dependent chain. */
#define K_SER_F(i, mu)                                                                                         \
    VOP(fma)(KMUL(w, VOP(fma)(u2, VOP(set1)(RC(mu) / ((R)(i) * (RC(2.0) * (i) + RC(1.0)))),                   \
                              VOP(set1)(-RC(mu) * (R)(i) / (RC(2.0) * (i) + RC(1.0))))),                      \
             f, one)
#define K_SER_G(i, mu)                                                                                         \
    VOP(fma)(KMUL(w, VOP(fma)(u2, VOP(set1)(RC(mu) / ((R)(i) * (RC(2.0) * (i) - RC(1.0)))),                   \
                              VOP(set1)(-RC(mu) * (R)((i) - 1) * (R)((i) - 1) / ((R)(i) * (RC(2.0) * (i) - RC(1.0)))))), \
             g, one)
/* One Horner step of each: term i + 1 of F, term i of G. */
#define K_SER_STEP(i) (f = K_SER_F((i) + 1, 1.0), g = K_SER_G(i, 1.0))
static inline void LOCAL(k_arc_series)(V u, V w, V *sin_ratio, V *cos_u)
{
    const V one = VOP(set1)(RC(1.0)), u2 = KMUL(u, u);
    V f = one, g = one;
#if R_IS_FLOAT
    f = K_SER_F(6, 1.150210);
    g = K_SER_G(5, 1.116615);
#else
    f = K_SER_F(16, 1.162600);
    g = K_SER_G(15, 1.150020);
    K_SER_STEP(14), K_SER_STEP(13), K_SER_STEP(12), K_SER_STEP(11), K_SER_STEP(10);
    K_SER_STEP(9), K_SER_STEP(8), K_SER_STEP(7), K_SER_STEP(6), K_SER_STEP(5);
#endif
    K_SER_STEP(4), K_SER_STEP(3), K_SER_STEP(2), K_SER_STEP(1);
    f = K_SER_F(1, 1.0);
    *sin_ratio = KMUL(u, f);
    *cos_u = g;
}
#undef K_SER_F
#undef K_SER_G
#undef K_SER_STEP

/* slerp's start on a block of pairs (a, b): both unitized (*ok: both
 * |q|² in range; *nab2: the two |q|² as k_unitize returns them), b
 * negated where shortest and a·b < 0 (*cf: the rounded a·b with the same
 * sign), s = a + b and d = b − a with their squared norms (*arc_ok: both
 * in range). Shared by k_slerp_gen and k_arc_pair_of, which must agree
 * bit for bit. */
static inline void LOCAL(k_arc_start)(V *aw, V *ax, V *ay, V *az, V *bw, V *bx, V *by, V *bz, int shortest, M *ok,
                                      V *nab2, V *cf, V s[4], V d[4], V *sn2, V *dn2, M *arc_ok)
{
    const V zero = VOP(set1)(RC(0.0)), one = VOP(set1)(RC(1.0));
    M ok2, flip;
    V c;
    *nab2 = KADD(LOCAL(k_unitize)(aw, ax, ay, az, ok), LOCAL(k_unitize)(bw, bx, by, bz, &ok2));
    *ok = VOP(mand)(*ok, ok2);
    c = KADD(KADD(KADD(KMUL(*aw, *bw), KMUL(*ax, *bx)), KMUL(*ay, *by)), KMUL(*az, *bz));
    flip = shortest ? VOP(lt)(c, zero) : VOP(lt)(one, zero);
    *bw = KNEGIF(flip, *bw);
    *bx = KNEGIF(flip, *bx);
    *by = KNEGIF(flip, *by);
    *bz = KNEGIF(flip, *bz);
    *cf = KNEGIF(flip, c);
    s[0] = KADD(*aw, *bw), s[1] = KADD(*ax, *bx), s[2] = KADD(*ay, *by), s[3] = KADD(*az, *bz);
    d[0] = KSUB_(*bw, *aw), d[1] = KSUB_(*bx, *ax), d[2] = KSUB_(*by, *ay), d[3] = KSUB_(*bz, *az);
    *sn2 = LOCAL(k_norm2)(s[0], s[1], s[2], s[3], arc_ok);
    *dn2 = LOCAL(k_norm2)(d[0], d[1], d[2], d[3], &ok2);
    *arc_ok = VOP(mand)(*arc_ok, ok2);
}

/* The series branch's part that depends on the pair alone: its check
 * |d|² <= |s|² (added to *arc_ok), cos α of the half angle (returned) and
 * d made orthogonal to s (d' = d − (d·s/|s|²) s, in place). cf, nab2,
 * sn2 and dn2 as k_arc_start gives them. */
static inline V LOCAL(k_arc_cos_orth)(V cf, V nab2, V sn2, V dn2, const V s[4], V d[4], M *arc_ok)
{
    const V half = VOP(set1)(RC(0.5));
    const V cn = KMUL(cf, VOP(fnma)(half, nab2, VOP(set1)(RC(2.0))));
    const V e = VOP(div)(KADD(KADD(KADD(KMUL(d[0], s[0]), KMUL(d[1], s[1])), KMUL(d[2], s[2])), KMUL(d[3], s[3])), sn2);
    int c;
    *arc_ok = VOP(mand)(*arc_ok, VOP(le)(dn2, sn2));
    for (c = 0; c < 4; ++c)
        d[c] = VOP(fnma)(e, s[c], d[c]);
    return VOP(sqrt)(VOP(fma)(half, cn, half));
}

/* The series branch at t (every t of the block in [0, 1]), from the
 * pair's part: r = G s + cos α F d' (k_arc_series at the phase 2t − 1),
 * and 1/|r| returned. |r|² is about |s|², in [2, 4] when the pair's
 * checks pass. */
static inline V LOCAL(k_arc_at)(V tt, V cosa, const V s[4], const V d[4], V r[4])
{
    const V one = VOP(set1)(RC(1.0));
    V f, g, xf;
    M ok2;
    int c;
    LOCAL(k_arc_series)(KSUB_(KADD(tt, tt), one), KSUB_(cosa, one), &f, &g);
    xf = KMUL(cosa, f);
    for (c = 0; c < 4; ++c)
        r[c] = VOP(fma)(g, s[c], KMUL(xf, d[c]));
    return VOP(div)(one, VOP(sqrt)(LOCAL(k_norm2)(r[0], r[1], r[2], r[3], &ok2)));
}

/* One element through the scalar core. */
static inline Q LOCAL(k_slerp1)(Q a, Q b, R t, int shortest)
{
    return shortest ? QF(slerp)(a, b, t) : QF(slerp_long)(a, b, t);
}

/* shortest: slerp (b negated when a·b < 0); else slerp_long (the arc as
 * given: squad's inner interpolations). Inlined into both with the flag
 * constant. */
static inline void LOCAL(k_slerp_gen)(const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os,
                                      size_t n, int shortest)
{
    size_t i = 0;
    const V zero = VOP(set1)(RC(0.0)), one = VOP(set1)(RC(1.0)), half = VOP(set1)(RC(0.5));
    const V phi_max = VOP(set1)(RC(8192.0));
    const int rec = as == 4 && bs == 4 && os == 4;
    for (; i + VW <= n; i += VW) {
        V aw, ax, ay, az, bw, bx, by, bz, tt = LOCAL(k_ldo)(rec, t + i);
        V sw, sx, sy, sz, dw, dx, dy, dz, sn2, dn2, sn, dn, omega, phi, sp, cp, rs, rd, k, rn2, rr, rw, rx, ry, rz, cf, nab2;
        V sv[4], dv[4];
        M ok, ok2, at0, at1, arc_ok;
        LOCAL(k_ld4o)(rec, a + i * as, as, &aw, &ax, &ay, &az);
        LOCAL(k_ld4o)(rec, b + i * bs, bs, &bw, &bx, &by, &bz);
        /* arc(a, b, t) */
        LOCAL(k_arc_start)(&aw, &ax, &ay, &az, &bw, &bx, &by, &bz, shortest, &ok, &nab2, &cf, sv, dv, &sn2, &dn2, &arc_ok);
        at0 = VOP(eq)(tt, zero);
        at1 = VOP(eq)(tt, one);
        if (VOP(bits)(VOP(mand)(VOP(le)(zero, tt), VOP(le)(tt, one))) == KFULL) {
            /* Every t in [0, 1], so the phase u = 2t − 1 is in [−1, 1]. With
             * α the half angle, cos α = √((1 + a·b)/2) (a·b divided by
             * |a||b|, to first order by (|a|² + |b|²)/2), m = s/|s| and n =
             * d'/|d'| (d' the part of d orthogonal to s), the core's arc
             * cos(uα) m + sin(uα) n is, as |s| = 2 cos α and |d'| = 2 sin α
             * for unit a and b, proportional to cos(uα)·s + cos α·(sin(uα)
             * / sin α)·d': the two coefficients of k_arc_series, with no
             * atan, sin or cos on the way. Renormalised as in the core. */
            V r[4];
            rr = LOCAL(k_arc_at)(tt, LOCAL(k_arc_cos_orth)(cf, nab2, sn2, dn2, sv, dv, &arc_ok), sv, dv, r);
            rw = r[0], rx = r[1], ry = r[2], rz = r[3];
        } else {
            sw = sv[0], sx = sv[1], sy = sv[2], sz = sv[3];
            dw = dv[0], dx = dv[1], dy = dv[2], dz = dv[3];
            sn = VOP(sqrt)(sn2);
            dn = VOP(sqrt)(dn2);
            arc_ok = VOP(mand)(arc_ok, VOP(le)(dn, sn));
            omega = KMUL(VOP(set1)(RC(2.0)), LOCAL(k_atan_div)(dn, sn));
            phi = KMUL(KSUB_(tt, half), omega);
            arc_ok = VOP(mand)(arc_ok, VOP(mand)(VOP(le)(VOP(neg)(phi_max), phi), VOP(le)(phi, phi_max)));
            LOCAL(k_sincos_near)(phi, &sp, &cp);
            /* m = s/|s|, n = d/|d| made orthogonal to m and renormalised. */
            rs = VOP(div)(one, sn);
            rd = VOP(div)(one, dn);
            sw = KMUL(sw, rs), sx = KMUL(sx, rs), sy = KMUL(sy, rs), sz = KMUL(sz, rs);
            dw = KMUL(dw, rd), dx = KMUL(dx, rd), dy = KMUL(dy, rd), dz = KMUL(dz, rd);
            k = KADD(KADD(KADD(KMUL(dw, sw), KMUL(dx, sx)), KMUL(dy, sy)), KMUL(dz, sz));
            dw = VOP(fnma)(k, sw, dw), dx = VOP(fnma)(k, sx, dx), dy = VOP(fnma)(k, sy, dy), dz = VOP(fnma)(k, sz, dz);
            rn2 = LOCAL(k_norm2)(dw, dx, dy, dz, &ok2);
            arc_ok = VOP(mand)(arc_ok, ok2);
            rr = VOP(div)(one, VOP(sqrt)(rn2));
            rw = VOP(fma)(cp, sw, KMUL(KMUL(sp, rr), dw));
            rx = VOP(fma)(cp, sx, KMUL(KMUL(sp, rr), dx));
            ry = VOP(fma)(cp, sy, KMUL(KMUL(sp, rr), dy));
            rz = VOP(fma)(cp, sz, KMUL(KMUL(sp, rr), dz));
            rr = VOP(div)(one, VOP(sqrt)(LOCAL(k_norm2)(rw, rx, ry, rz, &ok2)));
            arc_ok = VOP(mand)(arc_ok, ok2);
        }
        ok = VOP(mand)(ok, VOP(mor)(VOP(mor)(at0, at1), arc_ok));
        if (VOP(bits)(ok) != KFULL) {
            size_t j;
            for (j = i; j < i + VW; ++j)
                LOCAL(st_q)(o + j * os, LOCAL(k_slerp1)(LOCAL(ld_q)(a + j * as), LOCAL(ld_q)(b + j * bs), t[j], shortest));
            continue;
        }
        rw = KMUL(rw, rr), rx = KMUL(rx, rr), ry = KMUL(ry, rr), rz = KMUL(rz, rr);
        if (VOP(bits)(VOP(mor)(at0, at1)) != 0) { /* endpoints: rare in a block */
            rw = VOP(sel)(at0, aw, VOP(sel)(at1, bw, rw));
            rx = VOP(sel)(at0, ax, VOP(sel)(at1, bx, rx));
            ry = VOP(sel)(at0, ay, VOP(sel)(at1, by, ry));
            rz = VOP(sel)(at0, az, VOP(sel)(at1, bz, rz));
        }
        LOCAL(k_st4o)(rec, o + i * os, os, rw, rx, ry, rz);
    }
    if (i < n && n >= VW && o != a && o != b) {
        LOCAL(k_slerp_gen)(a + (n - VW) * as, as, b + (n - VW) * bs, bs, t + (n - VW), o + (n - VW) * os, os, VW, shortest);
    } else if (i < n) {
        R ab[4 * VW], bb[4 * VW], tb[VW], ob[4 * VW];
        LOCAL(k_tail_in)(ab, a + i * as, as, 4, n - i);
        LOCAL(k_tail_in)(bb, b + i * bs, bs, 4, n - i);
        LOCAL(k_tail_in)(tb, t + i, 1, 1, n - i);
        LOCAL(k_slerp_gen)(ab, 4, bb, 4, tb, ob, 4, VW, shortest);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}

static void LOCAL(k_slerp)(const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n)
{
    LOCAL(k_slerp_gen)(a, as, b, bs, t, o, os, n, 1);
}

static void LOCAL(k_slerp_long)(const R *a, size_t as, const R *b, size_t bs, const R *t, R *o, size_t os, size_t n)
{
    LOCAL(k_slerp_gen)(a, as, b, bs, t, o, os, n, 0);
}

/* ---- slerp of one pair at many t (the track's segments) -----------------
 * k_slerp_gen's series branch split where its operands stop depending on
 * t: the pair's part once per pair, the rest per block of VW parameters
 * in [0, 1] with the pair's numbers broadcast. The same operations on the
 * same numbers, so each element is k_slerp's (shortest) or
 * k_slerp_long's bit for bit (where every t of its block lies in [0, 1],
 * as u does on a track). */
typedef struct LOCAL(k_arc_pair) {
    R a[4], b[4]; /* unitized a; unitized b, negated when shortest and a·b < 0 */
    R s[4], d[4]; /* a + b; b − a made orthogonal to s */
    R cosa;       /* cos α of the half angle α */
    int unit_ok;  /* both |q|² in [smallest normal, max] */
    int arc_ok;   /* |s|², |d|² in range and |d| <= |s| */
} LOCAL(k_arc_pair);

static inline R LOCAL(k_lane0)(V v)
{
    R b[VW];
    VOP(storeu)(b, v);
    return b[0];
}

static void LOCAL(k_arc_pair_of)(Q qa, Q qb, int shortest, LOCAL(k_arc_pair) *p)
{
    V aw = VOP(set1)(qa.w), ax = VOP(set1)(qa.x), ay = VOP(set1)(qa.y), az = VOP(set1)(qa.z);
    V bw = VOP(set1)(qb.w), bx = VOP(set1)(qb.x), by = VOP(set1)(qb.y), bz = VOP(set1)(qb.z);
    V nab2, cf, sv[4], dv[4], sn2, dn2, cosa;
    M ok, arc_ok;
    int c;
    LOCAL(k_arc_start)(&aw, &ax, &ay, &az, &bw, &bx, &by, &bz, shortest, &ok, &nab2, &cf, sv, dv, &sn2, &dn2, &arc_ok);
    cosa = LOCAL(k_arc_cos_orth)(cf, nab2, sn2, dn2, sv, dv, &arc_ok);
    p->a[0] = LOCAL(k_lane0)(aw), p->a[1] = LOCAL(k_lane0)(ax);
    p->a[2] = LOCAL(k_lane0)(ay), p->a[3] = LOCAL(k_lane0)(az);
    p->b[0] = LOCAL(k_lane0)(bw), p->b[1] = LOCAL(k_lane0)(bx);
    p->b[2] = LOCAL(k_lane0)(by), p->b[3] = LOCAL(k_lane0)(bz);
    for (c = 0; c < 4; ++c) {
        p->s[c] = LOCAL(k_lane0)(sv[c]);
        p->d[c] = LOCAL(k_lane0)(dv[c]);
    }
    p->cosa = LOCAL(k_lane0)(cosa);
    p->unit_ok = (int)(VOP(bits)(ok) & 1u);
    p->arc_ok = (int)(VOP(bits)(arc_ok) & 1u);
}

/* One block: slerp(a, b, t[0..VW)) for the pair p, every t in [0, 1],
 * stored at o (stride os). Returns 0 (nothing written) where k_slerp
 * would hand the block to the scalar core. */
static inline int LOCAL(k_arc_pair_block)(const LOCAL(k_arc_pair) *p, const R *t, R *o, size_t os)
{
    const V zero = VOP(set1)(RC(0.0)), one = VOP(set1)(RC(1.0));
    const int rec = os == 4; /* t in the order k_st4o stores (k_ldo) */
    const V tt = LOCAL(k_ldo)(rec, t);
    const M at0 = VOP(eq)(tt, zero), at1 = VOP(eq)(tt, one);
    V sv[4], dv[4], r[4], rr, rw, rx, ry, rz;
    int c;
    if (!p->unit_ok || (!p->arc_ok && VOP(bits)(VOP(mor)(at0, at1)) != KFULL))
        return 0;
    for (c = 0; c < 4; ++c) {
        sv[c] = VOP(set1)(p->s[c]);
        dv[c] = VOP(set1)(p->d[c]);
    }
    rr = LOCAL(k_arc_at)(tt, VOP(set1)(p->cosa), sv, dv, r);
    rw = KMUL(r[0], rr), rx = KMUL(r[1], rr), ry = KMUL(r[2], rr), rz = KMUL(r[3], rr);
    if (VOP(bits)(VOP(mor)(at0, at1)) != 0) {
        rw = VOP(sel)(at0, VOP(set1)(p->a[0]), VOP(sel)(at1, VOP(set1)(p->b[0]), rw));
        rx = VOP(sel)(at0, VOP(set1)(p->a[1]), VOP(sel)(at1, VOP(set1)(p->b[1]), rx));
        ry = VOP(sel)(at0, VOP(set1)(p->a[2]), VOP(sel)(at1, VOP(set1)(p->b[2]), ry));
        rz = VOP(sel)(at0, VOP(set1)(p->a[3]), VOP(sel)(at1, VOP(set1)(p->b[3]), rz));
    }
    LOCAL(k_st4o)(rec, o, os, rw, rx, ry, rz);
    return 1;
}

/* ---- Euler angles → quaternion (lq_quat?_from_euler) --------------------
 * The core's product of the three axis rotations (cos h, sin h e_axis),
 * h = angle/2, in its order and rounding, with k_sincos for libm's sin and
 * cos (batch.h states the bound), then the canonical sign. Blocks with a
 * non-finite angle or |h| > 8192 go through the scalar core. */
static inline void LOCAL(k_axis_q)(int axis, V c, V s, V *w, V *x, V *y, V *z)
{
    const V zero = VOP(set1)(RC(0.0));
    *w = c;
    *x = axis == 0 ? s : zero;
    *y = axis == 1 ? s : zero;
    *z = axis == 2 ? s : zero;
}

#ifndef LQ_KERNELS_FROM_EULER_CORE
static void LOCAL(k_from_euler)(const R *ang, size_t as, lq_euler conv, R *o, size_t os, size_t n)
{
    size_t i = 0;
    int ax[3];
    const int intrinsic = lq_euler_is_intrinsic(conv);
    const V half = VOP(set1)(RC(0.5)), hmax = VOP(set1)(RC(8192.0));
    if (lq_euler_axes(conv, ax) != LQ_OK) {
        KS(from_euler)(ang, as, conv, o, os, n);
        return;
    }
    for (; i + VW <= n; i += VW) {
        V e[3], c[3], sn[3], qw[3], qx[3], qy[3], qz[3], tw, tx, ty, tz, rw, rx, ry, rz;
        M ok = VOP(eq)(half, half);
        int k;
        LOCAL(k_ld3)(ang + i * as, as, &e[0], &e[1], &e[2]);
        for (k = 0; k < 3; ++k) {
            const V h = KMUL(half, e[k]);
            /* also false for NaN */
            ok = VOP(mand)(ok, VOP(mand)(VOP(le)(VOP(neg)(hmax), h), VOP(le)(h, hmax)));
            LOCAL(k_sincos)(h, &sn[k], &c[k]);
            LOCAL(k_axis_q)(ax[k], c[k], sn[k], &qw[k], &qx[k], &qy[k], &qz[k]);
        }
        if (VOP(bits)(ok) != KFULL) {
            KS(from_euler)(ang + i * as, as, conv, o + i * os, os, VW);
            continue;
        }
        if (intrinsic) {
            LOCAL(k_qmul)(qw[0], qx[0], qy[0], qz[0], qw[1], qx[1], qy[1], qz[1], &tw, &tx, &ty, &tz);
            LOCAL(k_qmul)(tw, tx, ty, tz, qw[2], qx[2], qy[2], qz[2], &rw, &rx, &ry, &rz);
        } else {
            LOCAL(k_qmul)(qw[2], qx[2], qy[2], qz[2], qw[1], qx[1], qy[1], qz[1], &tw, &tx, &ty, &tz);
            LOCAL(k_qmul)(tw, tx, ty, tz, qw[0], qx[0], qy[0], qz[0], &rw, &rx, &ry, &rz);
        }
        LOCAL(k_canonical_sign)(&rw, &rx, &ry, &rz);
        VOP(st4)(o + i * os, os, rw, rx, ry, rz);
    }
    if (i < n && n >= VW && o != ang) {
        LOCAL(k_from_euler)(ang + (n - VW) * as, as, conv, o + (n - VW) * os, os, VW);
    } else if (i < n) {
        R eb[3 * VW], ob[4 * VW];
        LOCAL(k_tail_in)(eb, ang + i * as, as, 3, n - i);
        LOCAL(k_from_euler)(eb, 3, conv, ob, 4, VW);
        LOCAL(k_tail_out)(o + i * os, os, 4, ob, n - i);
    }
}
#endif /* LQ_KERNELS_FROM_EULER_CORE */
#if !R_IS_FLOAT
/* ---- angular distance, double (lq_quatd_angular_distance) ---------------
 * The core's formula, 2·atan2(|vec((a − b) ⊗ b̄)|, |a·b|) with a, b
 * normalised (a + b when a·b < 0), with the polynomial atan for libm's
 * atan2 and a square root for the nested hypot (batch.h states the
 * bound). Blocks with a norm outside [smallest normal, max] go through the
 * scalar core. The float function runs in double in the core to keep its
 * small-angle accuracy, so the float entry widens its inputs and runs
 * this kernel (kernels_widened.inc). */
static void LOCAL(k_angular_distance)(const R *a, size_t as, const R *b, size_t bs, R *o, size_t n)
{
    size_t i = 0;
    const V zero = VOP(set1)(RC(0.0)), two = VOP(set1)(RC(2.0));
    for (; i + VW <= n; i += VW) {
        V aw, ax, ay, az, bw, bx, by, bz, na, nb, c, dw, dx, dy, dz, px, py, pz, vn, r;
        M ok, ok2, plus;
        VOP(ld4)(a + i * as, as, &aw, &ax, &ay, &az);
        VOP(ld4)(b + i * bs, bs, &bw, &bx, &by, &bz);
        na = VOP(sqrt)(LOCAL(k_norm2)(aw, ax, ay, az, &ok));
        nb = VOP(sqrt)(LOCAL(k_norm2)(bw, bx, by, bz, &ok2));
        if (VOP(bits)(VOP(mand)(ok, ok2)) != KFULL) {
            KS(angular_distance)(a + i * as, as, b + i * bs, bs, o + i, VW);
            continue;
        }
        aw = VOP(div)(aw, na), ax = VOP(div)(ax, na), ay = VOP(div)(ay, na), az = VOP(div)(az, na);
        bw = VOP(div)(bw, nb), bx = VOP(div)(bx, nb), by = VOP(div)(by, nb), bz = VOP(div)(bz, nb);
        c = KADD(KADD(KADD(KMUL(aw, bw), KMUL(ax, bx)), KMUL(ay, by)), KMUL(az, bz));
        plus = VOP(le)(zero, c);
        dw = VOP(sel)(plus, KSUB_(aw, bw), KADD(aw, bw));
        dx = VOP(sel)(plus, KSUB_(ax, bx), KADD(ax, bx));
        dy = VOP(sel)(plus, KSUB_(ay, by), KADD(ay, by));
        dz = VOP(sel)(plus, KSUB_(az, bz), KADD(az, bz));
        /* vec(d ⊗ conj(b)) in the core's product order */
        bx = VOP(neg)(bx), by = VOP(neg)(by), bz = VOP(neg)(bz);
        px = KSUB_(KADD(KADD(KMUL(dw, bx), KMUL(dx, bw)), KMUL(dy, bz)), KMUL(dz, by));
        py = KADD(KADD(KSUB_(KMUL(dw, by), KMUL(dx, bz)), KMUL(dy, bw)), KMUL(dz, bx));
        pz = KADD(KSUB_(KADD(KMUL(dw, bz), KMUL(dx, by)), KMUL(dy, bx)), KMUL(dz, bw));
        vn = VOP(sqrt)(KADD(KADD(KMUL(px, px), KMUL(py, py)), KMUL(pz, pz)));
        r = LOCAL(k_atan2_pos)(vn, VOP(abs)(c), 0);
        VOP(storeu)(o + i, KMUL(two, r));
    }
    if (i < n && n >= VW && o != a && o != b) {
        LOCAL(k_angular_distance)(a + (n - VW) * as, as, b + (n - VW) * bs, bs, o + (n - VW), VW);
    } else if (i < n) {
        R ab[4 * VW], bb[4 * VW], ob[VW];
        LOCAL(k_tail_in)(ab, a + i * as, as, 4, n - i);
        LOCAL(k_tail_in)(bb, b + i * bs, bs, 4, n - i);
        LOCAL(k_angular_distance)(ab, 4, bb, 4, ob, VW);
        LOCAL(k_tail_out)(o + i, 1, 1, ob, n - i);
    }
}
#endif

#include "kernels_track.inc"
#include "kernels_to_euler.inc"

#undef KADD
#undef KSUB_
#undef KMUL
#undef KNEGIF
#undef KFULL
#undef KGROUP
