// test_batch_ops.cpp — every AoS batch op against its scalar core function,
// element by element, under every ISA the host supports: n = 0 .. 3·16+3,
// pointers misaligned by one number, packed and padded strides, exact
// in-place where allowed, and lanes holding NaN, ±Inf, ±0, denormals or
// huge values among normal lanes.
//
// Bound: the batch kernels are bit-identical to the scalar core (same
// operations in the same rounding; kernels.inc), so every number must
// match exactly (NaN matching any NaN), except under a SIMD ISA (polynomial
// atan/sin/cos, batch.h) slerp, each component within 4ε·(1 + 2|t − ½|) of
// the scalar core's, from_euler, within 4ε (of q or, where |w| <= 4ε, of
// −q), and angular_distance, within 4ε relative in double and one ulp
// (relative ε) in float; NaN where the core
// gives NaN. Padding
// between strided output elements must be left untouched.
#include <type_traits>

#include "simd_support.h"

namespace {

using lq::simd::Buffer;
using lq::simd::kMaxN;

template <class T> using Gen = std::function<void(std::mt19937_64 &, std::size_t, int, T *)>;

template <class T> struct AosOp {
    std::string name;
    int n_in = 1;
    std::size_t in_cnt[2] = {4, 4};
    Gen<T> gen[2];
    std::size_t out_cnt = 4;
    bool out_packed = false; // the op has no output stride
    int inplace_with = -1;   // input the output may coincide with, or -1
    bool has_t = false;
    // > 0: the op's kernel may differ from the scalar core by
    // tol·ε·(1 + 2|t − ½|) (absolute; unit results) instead of not at all,
    // under every ISA (the scalar one runs the same kernel one lane wide)
    // unless scalar_exact.
    double tol = 0;
    bool scalar_exact = false;    // LQ_ISA_SCALAR loops over the core (batch.h)
    bool tol_grows_with_t = true; // the (1 + 2|t − ½|) factor applies
    bool sign_free = false;       // q and −q both accepted where |w| <= the bound
    bool tol_relative = false;    // the bound is scaled by |scalar result|
    std::function<lq_status(const T *const *, const std::size_t *, const T *, T *, std::size_t, std::size_t)> batch;
    std::function<void(const T *const *, T, T *)> scalar;
};

template <class T> Gen<T> quat_gen()
{
    return [](std::mt19937_64 &g, std::size_t i, int kind, T *p) { lq::simd::gen_numbers<T>(g, i, kind, p, 4, true); };
}
template <class T> Gen<T> num_gen(std::size_t count)
{
    return [count](std::mt19937_64 &g, std::size_t i, int kind, T *p) {
        lq::simd::gen_numbers<T>(g, i, kind, p, count, false);
    };
}

// t in [−0.5, 1.5], exactly 0 and 1 in some lanes (the endpoint branches),
// NaN or infinite in the special lanes of those kinds.
template <class T> T gen_t(std::mt19937_64 &g, std::size_t i, int kind)
{
    if (i % 17 == 3)
        return T(0);
    if (i % 19 == 4)
        return T(1);
    if (i % 29 == 7) // extrapolation far outside the segment
        return i % 2 ? T(-37.5) : T(41.25);
    if (lq::simd::is_special_lane(i) && (kind == lq::simd::kNaN || kind == lq::simd::kPosInf))
        return lq::simd::special_value<T>(kind);
    return static_cast<T>(lq::test::uniform(g, -0.5, 1.5));
}

template <class T> void run_op(const AosOp<T> &op)
{
    SCOPED_TRACE("op " + op.name);
    lq::simd::for_each_isa([&](lq_isa isa) {
        for (int kind = 0; kind < lq::simd::kSpecialCount; ++kind) {
            for (std::size_t n = 0; n <= kMaxN; ++n) {
                for (std::size_t mis = 0; mis < 2; ++mis) {
                    for (int pad = 0; pad < 2; ++pad) {
                        for (int inplace = 0; inplace < (op.inplace_with >= 0 ? 2 : 1); ++inplace) {
                            std::mt19937_64 g = lq::test::rng(1000u * static_cast<unsigned>(kind) + n);
                            std::size_t st[2], es[2];
                            std::vector<Buffer<T>> in;
                            for (int k = 0; k < op.n_in; ++k) {
                                es[k] = op.in_cnt[k] + (pad ? 3 : 0);
                                st[k] = pad ? es[k] : 0;
                                in.emplace_back(n * es[k], mis, lq::simd::sentinel<T>());
                                for (std::size_t i = 0; i < n; ++i)
                                    op.gen[k](g, i, kind, in.back().data() + i * es[k]);
                            }
                            Buffer<T> t(n, mis, T(0));
                            for (std::size_t i = 0; i < n; ++i)
                                t[i] = gen_t<T>(g, i, kind);
                            const bool ip = inplace != 0;
                            const std::size_t oe = ip ? es[op.inplace_with]
                                                      : (op.out_packed ? op.out_cnt : op.out_cnt + (pad ? 3 : 0));
                            const std::size_t os = ip ? st[op.inplace_with] : (pad && !op.out_packed ? oe : 0);
                            Buffer<T> expect(n * oe, mis, lq::simd::sentinel<T>());
                            if (ip)
                                std::memcpy(expect.data(), in[op.inplace_with].data(), n * oe * sizeof(T));
                            for (std::size_t i = 0; i < n; ++i) {
                                const T *el[2] = {in[0].data() + i * es[0], op.n_in > 1 ? in[1].data() + i * es[1] : nullptr};
                                op.scalar(el, t[i], expect.data() + i * oe);
                            }
                            Buffer<T> fresh(n * oe, mis, lq::simd::sentinel<T>());
                            T *out = ip ? in[op.inplace_with].data() : fresh.data();
                            const T *ptrs[2] = {in[0].data(), op.n_in > 1 ? in[1].data() : nullptr};
                            lq_status s = op.batch(ptrs, st, t.data(), out, os, n);
                            ASSERT_EQ(s, LQ_OK) << "n=" << n;
                            const bool approx = op.tol > 0 && !(op.scalar_exact && isa == LQ_ISA_SCALAR);
                            auto bound_of = [&](std::size_t e) {
                                const double dt = op.tol_grows_with_t ? std::fabs(static_cast<double>(t[e]) - 0.5) : 0.0;
                                return op.tol * std::numeric_limits<T>::epsilon() * (1 + 2 * dt);
                            };
                            if (approx && op.sign_free) {
                                // Near w = 0 the canonical sign is decided by rounding.
                                for (std::size_t e = 0; e < n; ++e) {
                                    T *x = expect.data() + e * oe;
                                    if (std::fabs(static_cast<double>(x[0])) <= bound_of(e) && out[e * oe] * x[0] < 0)
                                        for (std::size_t c = 0; c < oe; ++c)
                                            x[c] = -x[c];
                                }
                            }
                            for (std::size_t k = 0; k < n * oe; ++k) {
                                bool good = lq::simd::same_value(out[k], expect.data()[k]);
                                if (!good && approx) {
                                    const double bound =
                                        bound_of(k / oe) * (op.tol_relative ? std::fabs(static_cast<double>(expect.data()[k])) : 1.0);
                                    good = std::fabs(static_cast<double>(out[k]) - static_cast<double>(expect.data()[k])) <= bound;
                                }
                                if (!good) {
                                    FAIL() << "n=" << n << " misaligned=" << mis << " padded=" << pad
                                           << " in-place=" << ip << " lanes=" << lq::simd::special_name(kind)
                                           << ": number " << k << " (element " << k / oe << ") is " << out[k]
                                           << ", scalar core gives " << expect.data()[k];
                                }
                            }
                        }
                    }
                }
            }
        }
    });
}

template <class T> struct Api;
template <> struct Api<float> {
    static constexpr auto rotate = lq_batchf_rotate;
    static constexpr auto rotate_each = lq_batchf_rotate_each;
    static constexpr auto points = lq_batchf_transform_points;
    static constexpr auto dirs = lq_batchf_transform_dirs;
    static constexpr auto mul = lq_batchf_mul;
    static constexpr auto conj = lq_batchf_conj;
    static constexpr auto inverse = lq_batchf_inverse;
    static constexpr auto normalize = lq_batchf_normalize;
    static constexpr auto slerp = lq_batchf_slerp;
    static constexpr auto nlerp = lq_batchf_nlerp;
    static constexpr auto to_mat3 = lq_batchf_to_mat3;
    static constexpr auto to_mat4 = lq_batchf_to_mat4;
    static constexpr auto mat3_to_quat = lq_batchf_mat3_to_quat;
    static constexpr auto from_euler = lq_batchf_from_euler;
    static constexpr auto angdist = lq_batchf_angular_distance;
};
template <> struct Api<double> {
    static constexpr auto rotate = lq_batchd_rotate;
    static constexpr auto rotate_each = lq_batchd_rotate_each;
    static constexpr auto points = lq_batchd_transform_points;
    static constexpr auto dirs = lq_batchd_transform_dirs;
    static constexpr auto mul = lq_batchd_mul;
    static constexpr auto conj = lq_batchd_conj;
    static constexpr auto inverse = lq_batchd_inverse;
    static constexpr auto normalize = lq_batchd_normalize;
    static constexpr auto slerp = lq_batchd_slerp;
    static constexpr auto nlerp = lq_batchd_nlerp;
    static constexpr auto to_mat3 = lq_batchd_to_mat3;
    static constexpr auto to_mat4 = lq_batchd_to_mat4;
    static constexpr auto mat3_to_quat = lq_batchd_mat3_to_quat;
    static constexpr auto from_euler = lq_batchd_from_euler;
    static constexpr auto angdist = lq_batchd_angular_distance;
};

using lq::simd::ldq;
using lq::simd::ldv;
using lq::simd::stq;
using lq::simd::stv;

template <class T> AosOp<T> rotate_op(const std::string &name, typename lq::simd::Types<T>::Q q)
{
    AosOp<T> op;
    op.name = name;
    op.in_cnt[0] = 3;
    op.gen[0] = num_gen<T>(3);
    op.out_cnt = 3;
    op.inplace_with = 0;
    op.batch = [q](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os, std::size_t n) {
        return Api<T>::rotate(q, in[0], st[0], o, os, n);
    };
    op.scalar = [q](const T *const *in, T, T *o) { stv(o, lq::simd::core_rotate_by_matrix(q, ldv(in[0]))); };
    return op;
}

template <class T> void run_rotate_ops()
{
    using Q = typename lq::simd::Types<T>::Q;
    const T nan = std::numeric_limits<T>::quiet_NaN();
    run_op(rotate_op<T>("rotate (unit q)", Q{T(0.5), T(-0.5), T(0.5), T(0.5)}));
    std::mt19937_64 g = lq::test::rng(7);
    const lq_quatd r = lq::test::random_unit_quatd(g);
    run_op(rotate_op<T>("rotate (random q)", Q{T(r.w), T(r.x), T(r.y), T(r.z)}));
    run_op(rotate_op<T>("rotate (non-unit q)", Q{T(2), T(0.25), T(-1), T(0.5)}));
    run_op(rotate_op<T>("rotate (zero q)", Q{T(0), T(0), T(0), T(0)}));
    // |q|² overflows or underflows: the core's rescaling branch.
    const T big = std::sqrt(std::numeric_limits<T>::max()), tiny = std::numeric_limits<T>::denorm_min();
    run_op(rotate_op<T>("rotate (huge q)", Q{big, T(-0.5) * big, T(0.25) * big, big}));
    run_op(rotate_op<T>("rotate (tiny q)", Q{tiny, T(0), T(3) * tiny, T(0)}));
    run_op(rotate_op<T>("rotate (NaN q)", Q{nan, T(0), T(1), T(0)}));

    AosOp<T> each;
    each.name = "rotate_each";
    each.n_in = 2;
    each.in_cnt[0] = 4;
    each.in_cnt[1] = 3;
    each.gen[0] = quat_gen<T>();
    each.gen[1] = num_gen<T>(3);
    each.out_cnt = 3;
    each.inplace_with = 1;
    each.batch = [](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os, std::size_t n) {
        return Api<T>::rotate_each(in[0], st[0], in[1], st[1], o, os, n);
    };
    each.scalar = [](const T *const *in, T, T *o) { stv(o, lq::simd::core_rotate(ldq(in[0]), ldv(in[1]))); };
    run_op(each);
}

template <class T> void run_transform_ops()
{
    using M4 = typename lq::simd::Types<T>::M4;
    // A rigid transform and a projective one (non-trivial last row).
    M4 rigid = {{{T(0), T(-1), T(0), T(1)}, {T(1), T(0), T(0), T(2)}, {T(0), T(0), T(1), T(-3)}, {T(0), T(0), T(0), T(1)}}};
    M4 proj = {{{T(1), T(0.5), T(0), T(1)}, {T(0), T(2), T(0), T(0)}, {T(0.25), T(0), T(1), T(0)}, {T(0.5), T(0), T(0.125), T(2)}}};
    for (const M4 &m : {rigid, proj}) {
        for (int points = 0; points < 2; ++points) {
            AosOp<T> op;
            op.name = points ? "transform_points" : "transform_dirs";
            op.in_cnt[0] = 3;
            op.gen[0] = num_gen<T>(3);
            op.out_cnt = 3;
            op.inplace_with = 0;
            op.batch = [m, points](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os,
                                   std::size_t n) {
                return points ? Api<T>::points(m, in[0], st[0], o, os, n) : Api<T>::dirs(m, in[0], st[0], o, os, n);
            };
            op.scalar = [m, points](const T *const *in, T, T *o) {
                stv(o, points ? lq::simd::core_point(m, ldv(in[0])) : lq::simd::core_dir(m, ldv(in[0])));
            };
            run_op(op);
        }
    }
}

template <class T> void run_quat_ops()
{
    for (int which = 0; which < 2; ++which) {
        AosOp<T> mul;
        mul.name = which ? "mul (out == b)" : "mul (out == a)";
        mul.n_in = 2;
        mul.gen[0] = quat_gen<T>();
        mul.gen[1] = quat_gen<T>();
        mul.inplace_with = which;
        mul.batch = [](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os, std::size_t n) {
            return Api<T>::mul(in[0], st[0], in[1], st[1], o, os, n);
        };
        mul.scalar = [](const T *const *in, T, T *o) { stq(o, lq::simd::core_mul(ldq(in[0]), ldq(in[1]))); };
        run_op(mul);
    }

    using Unary = std::function<typename lq::simd::Types<T>::Q(typename lq::simd::Types<T>::Q)>;
    using BatchUnary = lq_status (*)(const T *, std::size_t, T *, std::size_t, std::size_t);
    const std::pair<const char *, std::pair<BatchUnary, Unary>> unary[] = {
        {"conj", {Api<T>::conj, [](auto q) { return lq::simd::core_conj(q); }}},
        {"inverse", {Api<T>::inverse, [](auto q) { return lq::simd::core_inverse(q); }}},
        {"normalize", {Api<T>::normalize, [](auto q) { return lq::simd::core_normalize(q); }}},
    };
    for (const auto &u : unary) {
        AosOp<T> op;
        op.name = u.first;
        op.gen[0] = quat_gen<T>();
        op.inplace_with = 0;
        BatchUnary b = u.second.first;
        Unary f = u.second.second;
        op.batch = [b](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os, std::size_t n) {
            return b(in[0], st[0], o, os, n);
        };
        op.scalar = [f](const T *const *in, T, T *o) { stq(o, f(ldq(in[0]))); };
        run_op(op);
    }

    for (int slerp = 0; slerp < 2; ++slerp) {
        AosOp<T> op;
        op.name = slerp ? "slerp" : "nlerp";
        op.n_in = 2;
        op.gen[0] = quat_gen<T>();
        op.gen[1] = quat_gen<T>();
        op.has_t = true;
        op.inplace_with = 1;
        op.tol = slerp ? 4 : 0;
        op.batch = [slerp](const T *const *in, const std::size_t *st, const T *t, T *o, std::size_t os, std::size_t n) {
            return slerp ? Api<T>::slerp(in[0], st[0], in[1], st[1], t, o, os, n)
                         : Api<T>::nlerp(in[0], st[0], in[1], st[1], t, o, os, n);
        };
        op.scalar = [slerp](const T *const *in, T t, T *o) {
            stq(o, slerp ? lq::simd::core_slerp(ldq(in[0]), ldq(in[1]), t)
                         : lq::simd::core_nlerp(ldq(in[0]), ldq(in[1]), t));
        };
        run_op(op);
    }
    // nlerp of nearly opposite pairs: dot products within rounding of 0,
    // where the hemisphere test must pick the scalar core's sign.
    {
        AosOp<T> op;
        op.name = "nlerp (a·b ≈ 0)";
        op.n_in = 2;
        op.gen[0] = quat_gen<T>();
        op.gen[1] = [](std::mt19937_64 &g, std::size_t i, int kind, T *p) {
            lq::simd::gen_numbers<T>(g, i, kind, p, 4, true);
            // Rotate p into the plane orthogonal to a fixed direction, then
            // nudge: b ≈ perpendicular to a = (1, 0, 0, 0) within a few ulps.
            p[0] = static_cast<T>(lq::test::uniform(g, -1e-7, 1e-7));
        };
        op.has_t = true;
        op.batch = [](const T *const *in, const std::size_t *st, const T *t, T *o, std::size_t os, std::size_t n) {
            return Api<T>::nlerp(in[0], st[0], in[1], st[1], t, o, os, n);
        };
        op.scalar = [](const T *const *in, T t, T *o) { stq(o, lq::simd::core_nlerp(ldq(in[0]), ldq(in[1]), t)); };
        op.gen[0] = [](std::mt19937_64 &, std::size_t, int, T *p) { p[0] = T(1), p[1] = T(0), p[2] = T(0), p[3] = T(0); };
        run_op(op);
    }
}

template <class T> void run_conversion_ops()
{
    for (int dim = 3; dim <= 4; ++dim) {
        AosOp<T> op;
        op.name = dim == 3 ? "to_mat3" : "to_mat4";
        op.gen[0] = quat_gen<T>();
        op.out_cnt = dim == 3 ? 9 : 16;
        op.batch = [dim](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os, std::size_t n) {
            return dim == 3 ? Api<T>::to_mat3(in[0], st[0], o, os, n) : Api<T>::to_mat4(in[0], st[0], o, os, n);
        };
        op.scalar = [dim](const T *const *in, T, T *o) {
            if (dim == 3) {
                auto m = lq::simd::core_to_mat3(ldq(in[0]));
                std::memcpy(o, &m, sizeof m);
            } else {
                auto m = lq::simd::core_to_mat4(ldq(in[0]));
                std::memcpy(o, &m, sizeof m);
            }
        };
        run_op(op);
    }
    {
        AosOp<T> op;
        op.name = "mat3_to_quat";
        op.in_cnt[0] = 9;
        // Rotation matrices (with the special values put in like any other
        // input) exercise every Shepperd pivot. Some are not rotations, at
        // the kernels' entry test (Σ m² <= 16, so every entry within ±4):
        // entries of exactly ±4 with Σ m² above 16 (the core's plain
        // branch, taken by the core), and one entry just beyond 4 (the
        // core's rescaling branch).
        op.gen[0] = [](std::mt19937_64 &g, std::size_t i, int kind, T *p) {
            T q[4];
            lq::simd::gen_numbers<T>(g, i, lq::simd::kClean, q, 4, true);
            auto m = lq::simd::core_to_mat3(ldq(q));
            std::memcpy(p, &m, sizeof m);
            if (i % 7 == 3) {
                p[0] = T(4);
                p[4] = T(-4);
            } else if (i % 7 == 5) {
                p[i % 9] = std::nextafter(T(4), T(5));
            }
            if (kind != lq::simd::kClean && lq::simd::is_special_lane(i))
                p[i % 9] = lq::simd::special_value<T>(kind);
        };
        op.batch = [](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os, std::size_t n) {
            return Api<T>::mat3_to_quat(in[0], st[0], o, os, n);
        };
        op.scalar = [](const T *const *in, T, T *o) {
            typename lq::simd::Types<T>::M3 m;
            std::memcpy(&m, in[0], sizeof m);
            stq(o, lq::simd::core_mat3_to_quat(m));
        };
        run_op(op);
    }
    // sigma = -1 and +1 (the scalar table specialises on both), Tait–Bryan and proper
    for (lq_euler conv : {LQ_EULER_EXTRINSIC_XYZ, LQ_EULER_INTRINSIC_XYZ, LQ_EULER_INTRINSIC_ZYX, LQ_EULER_INTRINSIC_ZXZ,
                          LQ_EULER_EXTRINSIC_YXY}) {
        AosOp<T> op;
        op.name = std::string("from_euler ") + lq_euler_name(conv);
        op.in_cnt[0] = 3;
        op.gen[0] = num_gen<T>(3);
        op.batch = [conv](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t os, std::size_t n) {
            return Api<T>::from_euler(in[0], st[0], conv, o, os, n);
        };
        op.tol = 4;
        op.scalar_exact = true;
        op.tol_grows_with_t = false;
        op.sign_free = true;
        op.scalar = [conv](const T *const *in, T, T *o) { stq(o, lq::simd::core_from_euler(in[0], conv)); };
        run_op(op);
    }
    {
        AosOp<T> op;
        op.name = "angular_distance";
        op.n_in = 2;
        op.gen[0] = quat_gen<T>();
        op.gen[1] = quat_gen<T>();
        op.out_cnt = 1;
        op.out_packed = true;
        op.batch = [](const T *const *in, const std::size_t *st, const T *, T *o, std::size_t, std::size_t n) {
            return Api<T>::angdist(in[0], st[0], in[1], st[1], o, n);
        };
        op.scalar = [](const T *const *in, T, T *o) { *o = lq::simd::core_angdist(ldq(in[0]), ldq(in[1])); };
        // Double: 4ε relative; float: widened to the double kernel, one
        // float ulp at most (relative ε).
        op.tol = std::is_same<T, double>::value ? 4 : 1;
        op.tol_grows_with_t = false;
        op.tol_relative = true;
        run_op(op);
    }
}

// Rotating by one q is the matrix path (batch.h); the rest of this file
// checks it bit for bit against lq_mat3?_mul_vec3(lq_quat?_to_mat3(q), v).
// Here its meaning: for unit q it is the rotation of v within 8 u of |v|
// (against a long double evaluation of q v q̄ for q/|q|; lq_quat?_rotate's
// own error is printed beside it), q and −q agree bit for bit, a non-unit q rotates by
// q/|q|, a zero q copies the vectors, a non-finite q gives NaN.
template <class Q, class T> void exact_rotation(Q q, const T *v, long double out[3])
{
    const long double n = std::sqrt((long double)q.w * q.w + (long double)q.x * q.x + (long double)q.y * q.y +
                                    (long double)q.z * q.z);
    const long double w = q.w / n, x = q.x / n, y = q.y / n, z = q.z / n;
    const long double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                                 {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                                 {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    for (int r = 0; r < 3; ++r)
        out[r] = m[r][0] * v[0] + m[r][1] * v[1] + m[r][2] * v[2];
}

template <class T> void check_rotate_is_the_rotation()
{
    using Q = typename lq::simd::Types<T>::Q;
    constexpr std::size_t n = 2000;
    const double u = std::numeric_limits<T>::epsilon() / 2;
    std::mt19937_64 g = lq::test::rng(99);
    std::vector<T> v(3 * n);
    for (auto &x : v)
        x = static_cast<T>(lq::test::uniform(g, -10.0, 10.0));
    lq::simd::for_each_isa([&](lq_isa isa) {
        double worst = 0, worst_3q = 0, worst_core = 0;
        std::mt19937_64 gq = lq::test::rng(5);
        for (int k = 0; k < 50; ++k) {
            const lq_quatd r = lq::test::random_unit_quatd(gq);
            const Q q{T(r.w), T(r.x), T(r.y), T(r.z)}, mq{-q.w, -q.x, -q.y, -q.z};
            const Q scaled{T(3) * q.w, T(3) * q.x, T(3) * q.y, T(3) * q.z};
            std::vector<T> o(3 * n), om(3 * n), os(3 * n);
            ASSERT_EQ(Api<T>::rotate(q, v.data(), 0, o.data(), 0, n), LQ_OK);
            ASSERT_EQ(Api<T>::rotate(mq, v.data(), 0, om.data(), 0, n), LQ_OK);
            ASSERT_EQ(Api<T>::rotate(scaled, v.data(), 0, os.data(), 0, n), LQ_OK);
            for (std::size_t i = 0; i < n; ++i) {
                long double want[3];
                exact_rotation(q, v.data() + 3 * i, want);
                const double len = std::sqrt(double(v[3 * i]) * v[3 * i] + double(v[3 * i + 1]) * v[3 * i + 1] +
                                             double(v[3 * i + 2]) * v[3 * i + 2]);
                for (int c = 0; c < 3; ++c) {
                    ASSERT_EQ(o[3 * i + c], om[3 * i + c]) << lq_isa_name(isa) << ": q and -q differ";
                    worst = std::max(worst, double(std::fabs(o[3 * i + c] - want[c])) / (len * u));
                    worst_3q = std::max(worst_3q, double(std::fabs(os[3 * i + c] - want[c])) / (len * u));
                }
                const auto core = lq::simd::core_rotate(q, ldv(v.data() + 3 * i));
                const T cr[3] = {core.x, core.y, core.z};
                for (int c = 0; c < 3; ++c) {
                    worst_core = std::max(worst_core, double(std::fabs(cr[c] - want[c])) / (len * u));
                }
            }
        }
        EXPECT_LE(worst, 8.0) << lq_isa_name(isa);
        EXPECT_LE(worst_3q, 8.0) << lq_isa_name(isa) << ": 3q rotates as q";
        std::printf("  %s: worst %.2f u of |v| (unit q), %.2f u (3q); lq_quat?_rotate %.2f u\n", lq_isa_name(isa),
                    worst, worst_3q, worst_core);

        std::vector<T> o(3 * n);
        ASSERT_EQ(Api<T>::rotate(Q{0, 0, 0, 0}, v.data(), 0, o.data(), 0, n), LQ_OK);
        EXPECT_EQ(o, v) << "a zero q is the identity";
        const T nan = std::numeric_limits<T>::quiet_NaN();
        ASSERT_EQ(Api<T>::rotate(Q{T(1), nan, 0, 0}, v.data(), 0, o.data(), 0, n), LQ_OK);
        for (const T x : o)
            ASSERT_TRUE(std::isnan(x)) << "a NaN q gives NaN vectors";
    });
}

TEST(BatchOps, RotateByOneQuaternionIsTheRotation)
{
    check_rotate_is_the_rotation<float>();
    check_rotate_is_the_rotation<double>();
}

TEST(BatchOps, RotateFloat) { run_rotate_ops<float>(); }
TEST(BatchOps, RotateDouble) { run_rotate_ops<double>(); }
TEST(BatchOps, TransformFloat) { run_transform_ops<float>(); }
TEST(BatchOps, TransformDouble) { run_transform_ops<double>(); }
TEST(BatchOps, QuaternionFloat) { run_quat_ops<float>(); }
TEST(BatchOps, QuaternionDouble) { run_quat_ops<double>(); }
TEST(BatchOps, ConversionFloat) { run_conversion_ops<float>(); }
TEST(BatchOps, ConversionDouble) { run_conversion_ops<double>(); }

}  // namespace
