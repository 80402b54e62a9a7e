// test_batch_large.cpp — paths the small-n sweep of test_batch_ops does
// not reach: rotate's streaming stores (an output of 8 MiB or more, into
// a separate array, with the output start misaligned so that the kernel's
// scalar prologue runs); the streamed chunks of to_mat3, to_mat4,
// normalize, conjugate, inverse, mul, nlerp and rotate_each (the same
// sizes, misaligned starts, special lanes in the chunks); to_mat3's packed
// stores (numbers written ahead of a matrix are overwritten later and
// never past the last one); squad track sampling with times in order
// (control points reused across a segment); make_continuous on packed
// arrays; double angular_distance at small angles; float normalize and
// nlerp with subnormal quotients. Bound: bit-identical to the scalar core,
// as in test_batch_ops, except, under a SIMD ISA, squad (24ε per
// component) and angular_distance (relative 4ε in double, one float ulp
// in float; batch.h).
#include <functional>
#include <type_traits>

#include "simd_support.h"

namespace {

template <class T> struct Api;
template <> struct Api<float> {
    static constexpr auto rotate = lq_batchf_rotate;
    static constexpr auto to_mat4 = lq_batchf_to_mat4;
    static constexpr auto normalize = lq_batchf_normalize;
    static constexpr auto conj = lq_batchf_conj;
    static constexpr auto inverse = lq_batchf_inverse;
    static constexpr auto mul = lq_batchf_mul;
    static constexpr auto nlerp = lq_batchf_nlerp;
    static constexpr auto rotate_each = lq_batchf_rotate_each;
    static constexpr auto to_mat3 = lq_batchf_to_mat3;
    static constexpr auto track = lq_batchf_sample_track;
};
template <> struct Api<double> {
    static constexpr auto rotate = lq_batchd_rotate;
    static constexpr auto to_mat4 = lq_batchd_to_mat4;
    static constexpr auto normalize = lq_batchd_normalize;
    static constexpr auto conj = lq_batchd_conj;
    static constexpr auto inverse = lq_batchd_inverse;
    static constexpr auto mul = lq_batchd_mul;
    static constexpr auto nlerp = lq_batchd_nlerp;
    static constexpr auto rotate_each = lq_batchd_rotate_each;
    static constexpr auto to_mat3 = lq_batchd_to_mat3;
    static constexpr auto track = lq_batchd_sample_track;
};

// The kernels stream at 8 MiB of output; a little more, with a tail.
template <class T> std::size_t streaming_n() { return (std::size_t(8) << 20) / (3 * sizeof(T)) + 37; }

template <class T> void check_rotate_streaming()
{
    using Q = typename lq::simd::Types<T>::Q;
    const std::size_t n = streaming_n<T>();
    std::mt19937_64 g = lq::test::rng(4242);
    std::vector<T> v(3 * n);
    for (std::size_t i = 0; i < v.size(); ++i)
        v[i] = static_cast<T>(lq::test::uniform(g, -4.0, 4.0));
    v[3 * 1000 + 1] = std::numeric_limits<T>::quiet_NaN();
    v[3 * 2000] = std::numeric_limits<T>::infinity();
    const lq_quatd r = lq::test::random_unit_quatd(g);
    const Q q{T(r.w), T(r.x), T(r.y), T(r.z)};
    std::vector<T> expect(3 * n);
    for (std::size_t i = 0; i < n; ++i)
        lq::simd::stv(expect.data() + 3 * i, lq::simd::core_rotate_by_matrix(q, lq::simd::ldv(v.data() + 3 * i)));
    lq::simd::for_each_isa([&](lq_isa) {
        for (std::size_t mis = 0; mis < 3; ++mis) {
            lq::simd::Buffer<T> out(3 * n + 1, mis, lq::simd::sentinel<T>());
            ASSERT_EQ(Api<T>::rotate(q, v.data(), 0, out.data(), 0, n), LQ_OK);
            for (std::size_t k = 0; k < 3 * n; ++k)
                ASSERT_TRUE(lq::simd::same_value(out[k], expect[k]))
                    << "misaligned by " << mis << ": number " << k << " is " << out[k] << ", scalar core gives "
                    << expect[k];
            EXPECT_EQ(out[3 * n], lq::simd::sentinel<T>()) << "written past the end";
        }
        // Exact in-place at the same size (no streaming: the output is the input).
        std::vector<T> w = v;
        ASSERT_EQ(Api<T>::rotate(q, w.data(), 0, w.data(), 0, n), LQ_OK);
        for (std::size_t k = 0; k < 3 * n; ++k)
            ASSERT_TRUE(lq::simd::same_value(w[k], expect[k])) << "in place: number " << k;
    });
}

// Under every ISA, a streamed op's n records (cnt numbers each, written
// by batch into the given output) at 0 to 3 numbers past a 64-byte
// boundary: bit for bit `expect` (the scalar core), nothing past the end.
template <class T>
void check_streamed(const char *name, std::size_t cnt, std::size_t n, const std::vector<T> &expect,
                    const std::function<lq_status(T *)> &batch)
{
    lq::simd::for_each_isa([&](lq_isa) {
        for (std::size_t mis = 0; mis < 4; ++mis) {
            lq::simd::Buffer<T> out(cnt * n + 1, mis, lq::simd::sentinel<T>());
            ASSERT_EQ(batch(out.data()), LQ_OK) << name;
            for (std::size_t k = 0; k < cnt * n; ++k)
                ASSERT_TRUE(lq::simd::same_value(out[k], expect[k]))
                    << name << ", misaligned by " << mis << ": number " << k << " (element " << k / cnt << ") is "
                    << out[k] << ", scalar core gives " << expect[k];
            EXPECT_EQ(out[cnt * n], lq::simd::sentinel<T>()) << name << ": written past the end";
        }
    });
}

// The quaternion → quaternion / matrix ops stream an output of 8 MiB or
// more in chunks (kernels.inc, k_unary_streamed). n is the smallest count
// that streams a quaternion output, plus a tail that is not a whole chunk;
// the inputs carry NaN, infinite, zero and huge lanes, which send their
// blocks inside a chunk to the scalar core. Each output starts 0 to 3
// numbers past a 64-byte boundary (the records before the first aligned
// one are stored as usual) and must equal the scalar core bit for bit,
// with nothing written past its end.
template <class T> void check_unary_streaming()
{
    const std::size_t n = (std::size_t(8) << 20) / (4 * sizeof(T)) + 37;
    const int kinds[] = {lq::simd::kClean, lq::simd::kNaN, lq::simd::kPosInf, lq::simd::kZero, lq::simd::kHuge};
    std::mt19937_64 g = lq::test::rng(4343);
    std::vector<T> q(4 * n);
    for (std::size_t i = 0; i < n; ++i)
        lq::simd::gen_numbers<T>(g, i, kinds[(i / 1000) % 5], q.data() + 4 * i, 4, true);
    struct Op {
        const char *name;
        std::size_t cnt;
        lq_status (*batch)(const T *, std::size_t, T *, std::size_t, std::size_t);
        void (*core)(const T *, T *);
    };
    const Op ops[] = {
        {"to_mat3", 9, Api<T>::to_mat3,
         [](const T *p, T *o) {
             const auto m = lq::simd::core_to_mat3(lq::simd::ldq(p));
             std::memcpy(o, &m.m[0][0], 9 * sizeof(T));
         }},
        {"to_mat4", 16, Api<T>::to_mat4,
         [](const T *p, T *o) {
             const auto m = lq::simd::core_to_mat4(lq::simd::ldq(p));
             std::memcpy(o, &m.m[0][0], 16 * sizeof(T));
         }},
        {"normalize", 4, Api<T>::normalize,
         [](const T *p, T *o) { lq::simd::stq(o, lq::simd::core_normalize(lq::simd::ldq(p))); }},
        {"conj", 4, Api<T>::conj, [](const T *p, T *o) { lq::simd::stq(o, lq::simd::core_conj(lq::simd::ldq(p))); }},
        {"inverse", 4, Api<T>::inverse,
         [](const T *p, T *o) { lq::simd::stq(o, lq::simd::core_inverse(lq::simd::ldq(p))); }},
    };
    for (const Op &op : ops) {
        std::vector<T> expect(op.cnt * n);
        for (std::size_t i = 0; i < n; ++i)
            op.core(q.data() + 4 * i, expect.data() + op.cnt * i);
        check_streamed<T>(op.name, op.cnt, n, expect,
                          [&](T *o) { return op.batch(q.data(), 0, o, 0, n); });
    }
}

// The same for the streamed ops with two inputs (and nlerp's t): n streams
// rotate_each's 3-number output, so the quaternion outputs too. t has
// the endpoints 0 and 1 (the scalar core's own branch) and NaN in some
// elements.
template <class T> void check_pair_streaming()
{
    const std::size_t n = (std::size_t(8) << 20) / (3 * sizeof(T)) + 37;
    const int kinds[] = {lq::simd::kClean, lq::simd::kNaN, lq::simd::kNegInf, lq::simd::kZero, lq::simd::kHuge};
    std::mt19937_64 g = lq::test::rng(4444);
    std::vector<T> a(4 * n), b(4 * n), v(3 * n), t(n);
    for (std::size_t i = 0; i < n; ++i) {
        const int kind = kinds[(i / 1000) % 5];
        lq::simd::gen_numbers<T>(g, i, kind, a.data() + 4 * i, 4, true);
        lq::simd::gen_numbers<T>(g, i + 7, kind, b.data() + 4 * i, 4, true);
        lq::simd::gen_numbers<T>(g, i, kind, v.data() + 3 * i, 3, false);
        t[i] = i % 97 == 3 ? T(0) : i % 97 == 4 ? T(1) : i % 997 == 5 ? std::numeric_limits<T>::quiet_NaN()
                                                                       : static_cast<T>(lq::test::uniform(g, 0, 1));
    }
    struct Op {
        const char *name;
        std::size_t cnt;
        std::function<lq_status(T *)> batch;
        std::function<void(std::size_t, T *)> core;
    };
    const Op ops[] = {
        {"mul", 4, [&](T *o) { return Api<T>::mul(a.data(), 0, b.data(), 0, o, 0, n); },
         [&](std::size_t i, T *o) {
             lq::simd::stq(o, lq::simd::core_mul(lq::simd::ldq(a.data() + 4 * i), lq::simd::ldq(b.data() + 4 * i)));
         }},
        {"nlerp", 4, [&](T *o) { return Api<T>::nlerp(a.data(), 0, b.data(), 0, t.data(), o, 0, n); },
         [&](std::size_t i, T *o) {
             lq::simd::stq(o, lq::simd::core_nlerp(lq::simd::ldq(a.data() + 4 * i), lq::simd::ldq(b.data() + 4 * i),
                                                   t[i]));
         }},
        {"rotate_each", 3, [&](T *o) { return Api<T>::rotate_each(a.data(), 0, v.data(), 0, o, 0, n); },
         [&](std::size_t i, T *o) {
             lq::simd::stv(o,
                           lq::simd::core_rotate(lq::simd::ldq(a.data() + 4 * i), lq::simd::ldv(v.data() + 3 * i)));
         }},
    };
    for (const Op &op : ops) {
        std::vector<T> expect(op.cnt * n);
        for (std::size_t i = 0; i < n; ++i)
            op.core(i, expect.data() + op.cnt * i);
        check_streamed<T>(op.name, op.cnt, n, expect, op.batch);
    }
}

template <class T> void check_to_mat3_packed_end()
{
    lq::simd::for_each_isa([&](lq_isa) {
        for (std::size_t n = 1; n <= lq::simd::kMaxN; ++n) {
            std::mt19937_64 g = lq::test::rng(77 + n);
            std::vector<T> q(4 * n);
            for (std::size_t i = 0; i < n; ++i)
                lq::simd::gen_numbers<T>(g, i, lq::simd::kClean, q.data() + 4 * i, 4, true);
            lq::simd::Buffer<T> out(9 * n + 4, 1, lq::simd::sentinel<T>());
            ASSERT_EQ(Api<T>::to_mat3(q.data(), 0, out.data(), 0, n), LQ_OK);
            for (std::size_t i = 0; i < n; ++i) {
                auto m = lq::simd::core_to_mat3(lq::simd::ldq(q.data() + 4 * i));
                const T *e = &m.m[0][0];
                for (int k = 0; k < 9; ++k)
                    ASSERT_TRUE(lq::simd::same_value(out[9 * i + k], e[k])) << "n=" << n << " matrix " << i;
            }
            for (std::size_t k = 9 * n; k < 9 * n + 4; ++k)
                ASSERT_EQ(out[k], lq::simd::sentinel<T>()) << "n=" << n << ": written past the end";
        }
    });
}

template <class T> void check_squad_sorted_times()
{
    using Q = typename lq::simd::Types<T>::Q;
    const std::size_t nk = 6, n = 500;
    std::mt19937_64 g = lq::test::rng(99);
    std::vector<T> kt(nk), keys(4 * nk), times(n);
    for (std::size_t j = 0; j < nk; ++j) {
        kt[j] = static_cast<T>(j) * T(0.5);
        lq::simd::gen_numbers<T>(g, j, lq::simd::kClean, keys.data() + 4 * j, 4, true);
    }
    for (std::size_t i = 0; i < n; ++i)
        times[i] = static_cast<T>(-0.25 + 3.0 * static_cast<double>(i) / n); // before, across, after the keys
    auto key = [&](std::size_t j) { return lq::simd::ldq(keys.data() + 4 * j); };
    auto control = [&](std::size_t j) {
        std::size_t jp = j > 0 ? j - 1 : 0, jn = j + 1 < nk ? j + 1 : nk - 1;
        if constexpr (std::is_same<T, float>::value)
            return lq_quatf_squad_control(key(jp), key(j), key(jn));
        else
            return lq_quatd_squad_control(key(jp), key(j), key(jn));
    };
    lq::simd::for_each_isa([&](lq_isa) {
        // The kernels' three nested slerps: 24ε per component (batch.h).
        const double tol = 24 * static_cast<double>(std::numeric_limits<T>::epsilon());
        auto close = [tol](T got, T want) {
            return lq::simd::same_value(got, want) ||
                   std::fabs(static_cast<double>(got) - static_cast<double>(want)) <= tol;
        };
        std::vector<T> out(4 * n);
        ASSERT_EQ(Api<T>::track(kt.data(), keys.data(), nk, LQ_TRACK_SQUAD, times.data(), out.data(), 0, n), LQ_OK);
        for (std::size_t i = 0; i < n; ++i) {
            const T t = times[i];
            std::size_t k = 0;
            T u;
            if (!(t > kt[0])) {
                u = T(0);
            } else if (t >= kt[nk - 1]) {
                k = nk - 2;
                u = T(1);
            } else {
                while (kt[k + 1] <= t)
                    ++k;
                u = (t - kt[k]) / (kt[k + 1] - kt[k]);
            }
            Q want;
            if constexpr (std::is_same<T, float>::value)
                want = lq_quatf_squad(key(k), control(k), control(k + 1), key(k + 1), u);
            else
                want = lq_quatd_squad(key(k), control(k), control(k + 1), key(k + 1), u);
            const T *o = out.data() + 4 * i;
            ASSERT_TRUE(close(o[0], want.w) && close(o[1], want.x) && close(o[2], want.y) && close(o[3], want.z))
                << "sample " << i << " t=" << t;
            // At the keys and outside the track, every ISA gives the key itself.
            if (u == T(0) || u == T(1)) {
                ASSERT_TRUE(lq::simd::same_value(o[0], want.w) && lq::simd::same_value(o[1], want.x) &&
                            lq::simd::same_value(o[2], want.y) && lq::simd::same_value(o[3], want.z))
                    << "sample " << i << " t=" << t;
            }
        }
    });
}

// make_continuous on packed arrays (the strided case is in
// test_batch_more): random signs, so about half the elements flip, runs of
// flips across block boundaries, and NaN / zero elements (never flipped,
// and the next one compared with them).
template <class T> void check_continuous_packed()
{
    lq::simd::for_each_isa([&](lq_isa) {
        for (std::size_t n : {std::size_t(1), std::size_t(17), lq::simd::kMaxN, std::size_t(1000)}) {
            for (int kind : {lq::simd::kClean, lq::simd::kNaN, lq::simd::kZero}) {
                std::mt19937_64 g = lq::test::rng(555 + n + static_cast<unsigned>(kind));
                std::vector<T> q(4 * n);
                for (std::size_t i = 0; i < n; ++i)
                    lq::simd::gen_numbers<T>(g, i, kind, q.data() + 4 * i, 4, true);
                std::vector<typename lq::simd::Types<T>::Q> want(n);
                for (std::size_t i = 0; i < n; ++i)
                    want[i] = lq::simd::ldq(q.data() + 4 * i);
                if constexpr (std::is_same<T, float>::value) {
                    ASSERT_EQ(lq_quatf_make_continuous(want.data(), n), LQ_OK);
                    ASSERT_EQ(lq_batchf_make_continuous(q.data(), 0, n), LQ_OK);
                } else {
                    ASSERT_EQ(lq_quatd_make_continuous(want.data(), n), LQ_OK);
                    ASSERT_EQ(lq_batchd_make_continuous(q.data(), 0, n), LQ_OK);
                }
                for (std::size_t i = 0; i < n; ++i) {
                    const T *p = q.data() + 4 * i;
                    ASSERT_TRUE(lq::simd::same_value(p[0], want[i].w) && lq::simd::same_value(p[1], want[i].x) &&
                                lq::simd::same_value(p[2], want[i].y) && lq::simd::same_value(p[3], want[i].z))
                        << "n=" << n << " lanes=" << lq::simd::special_name(kind) << " element " << i;
                }
            }
        }
    });
}

// Double angular_distance at small angles (and their antipodes), where
// the polynomial atan must keep the core's relative accuracy: within
// 4ε·d of the scalar core (batch.h).
TEST(BatchLarge, AngularDistanceSmallAnglesDouble)
{
    const double angles[] = {1.0, 1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 3.0, 3.14159};
    std::mt19937_64 g = lq::test::rng(2718);
    const std::size_t n = lq::simd::kMaxN;
    std::vector<double> a(4 * n), b(4 * n), out(n), want(n);
    for (std::size_t i = 0; i < n; ++i) {
        const lq_quatd q = lq::test::random_unit_quatd(g);
        const double h = 0.5 * angles[i % (sizeof angles / sizeof angles[0])];
        lq_quatd r = lq_quatd_mul(q, lq_quatd{std::cos(h), 0.0, std::sin(h) * 0.8, std::sin(h) * 0.6});
        if (i % 2)
            r = lq_quatd{-r.w, -r.x, -r.y, -r.z};
        lq::simd::stq(a.data() + 4 * i, q);
        lq::simd::stq(b.data() + 4 * i, r);
        want[i] = lq_quatd_angular_distance(q, r);
    }
    lq::simd::for_each_isa([&](lq_isa) {
        ASSERT_EQ(lq_batchd_angular_distance(a.data(), 0, b.data(), 0, out.data(), n), LQ_OK);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_LE(std::fabs(out[i] - want[i]), 4 * std::numeric_limits<double>::epsilon() * want[i])
                << "element " << i << ": " << out[i] << " vs " << want[i];
    });
}

// Float angular_distance at small angles: the scalar function computes in
// double, so does the SIMD kernel (widened), and the results are the
// scalar ones or one float ulp from them (batch.h). Also more than one
// widening chunk (n > 128), strided input.
TEST(BatchLarge, AngularDistanceSmallAnglesFloat)
{
    const double angles[] = {1.0, 1e-2, 1e-3, 1e-4, 1e-5, 3e-6, 3.0, 3.14159};
    std::mt19937_64 g = lq::test::rng(2719);
    const std::size_t n = 300, stride = 5;
    std::vector<float> a(stride * n), b(4 * n), out(n), want(n);
    for (std::size_t i = 0; i < n; ++i) {
        const lq_quatd q = lq::test::random_unit_quatd(g);
        const double h = 0.5 * angles[i % (sizeof angles / sizeof angles[0])];
        lq_quatd r = lq_quatd_mul(q, lq_quatd{std::cos(h), 0.0, std::sin(h) * 0.8, std::sin(h) * 0.6});
        if (i % 2)
            r = lq_quatd{-r.w, -r.x, -r.y, -r.z};
        const lq_quatf qf{float(q.w), float(q.x), float(q.y), float(q.z)};
        const lq_quatf rf{float(r.w), float(r.x), float(r.y), float(r.z)};
        lq::simd::stq(a.data() + stride * i, qf);
        lq::simd::stq(b.data() + 4 * i, rf);
        want[i] = lq_quatf_angular_distance(qf, rf);
    }
    lq::simd::for_each_isa([&](lq_isa) {
        ASSERT_EQ(lq_batchf_angular_distance(a.data(), stride, b.data(), 0, out.data(), n), LQ_OK);
        for (std::size_t i = 0; i < n; ++i)
            EXPECT_LE(std::fabs(out[i] - want[i]), std::numeric_limits<float>::epsilon() * want[i])
                << "element " << i << ": " << out[i] << " vs " << want[i];
    });
}

// Float normalize and nlerp whose quotients c / |q| are subnormal, half of
// them exactly halfway between two subnormals: (n, c, -c', c'') with n =
// L·2^e (L odd, n² exact), c = (2K + 1)·L·2^(e-150), so c / n =
// (2K + 1)·2^-150, and c' = c·(1 + 2^-20) just off the midpoint. The
// scalar ISA divides quaternions with a component below 2^-62 instead of
// multiplying by 1/n in double, which rounds these midpoints the wrong
// way (kernels.inc, k_tiny1); every ISA must give the core's correctly
// rounded quotients. Also components at 2^-62 and just below it beside a
// large n (quotients just above FLT_MIN: the product's side of the test).
TEST(BatchLarge, SubnormalQuotientsFloat)
{
    std::vector<float> q, t;
    for (int k = 0; k < 24; ++k)
        for (int l = 1; l < 2048; l += 46)
            for (int e = 30; e <= 50; e += 5) {  // n² at most 2^122: in range
                const float n = std::ldexp(float(l), e);
                const float c = std::ldexp(float((2 * k + 1) * l), e - 150);
                q.insert(q.end(), {n, c, -c * (1.0f + 0x1p-20f), std::ldexp(float(l), e - 140)});
                q.insert(q.end(), {0.75f * n, n, c, 0.0f});
                t.insert(t.end(), {0.5f, 0.25f});
            }
    for (const float big : {0x1.6a09e6p+63f, 0x1.fffffep+63f, 0x1.3p+40f})
        for (const float c : {0x1p-62f, 0x1.fffffep-63f, 0x1.000002p-62f}) {
            q.insert(q.end(), {c, big, -c, 0.0f});
            t.push_back(0.5f);
        }
    const std::size_t n = t.size();
    std::vector<float> want_norm(4 * n), want_nlerp(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const lq_quatf a = lq::simd::ldq(q.data() + 4 * i);
        lq::simd::stq(want_norm.data() + 4 * i, lq::simd::core_normalize(a));
        lq::simd::stq(want_nlerp.data() + 4 * i, lq::simd::core_nlerp(a, a, t[i]));
    }
    lq::simd::for_each_isa([&](lq_isa) {
        std::vector<float> out(4 * n);
        ASSERT_EQ(lq_batchf_normalize(q.data(), 0, out.data(), 0, n), LQ_OK);
        for (std::size_t k = 0; k < 4 * n; ++k)
            ASSERT_TRUE(lq::simd::same_value(out[k], want_norm[k]))
                << "normalize, number " << k << ": " << out[k] << ", scalar core gives " << want_norm[k];
        ASSERT_EQ(lq_batchf_nlerp(q.data(), 0, q.data(), 0, t.data(), out.data(), 0, n), LQ_OK);
        for (std::size_t k = 0; k < 4 * n; ++k)
            ASSERT_TRUE(lq::simd::same_value(out[k], want_nlerp[k]))
                << "nlerp, number " << k << ": " << out[k] << ", scalar core gives " << want_nlerp[k];
    });
}

TEST(BatchLarge, ContinuousPackedFloat) { check_continuous_packed<float>(); }
TEST(BatchLarge, ContinuousPackedDouble) { check_continuous_packed<double>(); }
TEST(BatchLarge, RotateStreamingFloat) { check_rotate_streaming<float>(); }
TEST(BatchLarge, RotateStreamingDouble) { check_rotate_streaming<double>(); }
TEST(BatchLarge, UnaryStreamingFloat) { check_unary_streaming<float>(); }
TEST(BatchLarge, UnaryStreamingDouble) { check_unary_streaming<double>(); }
TEST(BatchLarge, PairStreamingFloat) { check_pair_streaming<float>(); }
TEST(BatchLarge, PairStreamingDouble) { check_pair_streaming<double>(); }
TEST(BatchLarge, ToMat3PackedEndFloat) { check_to_mat3_packed_end<float>(); }
TEST(BatchLarge, ToMat3PackedEndDouble) { check_to_mat3_packed_end<double>(); }
TEST(BatchLarge, SquadSortedTimesFloat) { check_squad_sorted_times<float>(); }
TEST(BatchLarge, SquadSortedTimesDouble) { check_squad_sorted_times<double>(); }

}  // namespace
