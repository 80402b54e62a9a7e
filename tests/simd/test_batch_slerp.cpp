// test_batch_slerp.cpp — the guards of lq_quat?_slerp in the SIMD slerp
// kernels, every ISA against the scalar core (DESIGN.md §4): slerp(q, q),
// slerp(q, −q), slerp(q, −q′) at tiny angles, t outside [0, 1], non-unit
// inputs, pairs about 90° apart (a·b within rounding of 0), b a scaled
// copy of a (no part of b − a orthogonal to a + b), and NaN/zero
// lanes among clean ones (a lane's result never depends on its
// neighbours). Each family runs twice: with t cycling through values
// inside and outside [0, 1] (every block then holds some t outside, the
// kernels' general path), and with every t in [0, 1] (the kernels' series
// path, batch.h), endpoints included.
//
// Bound (batch.h): each component within 4ε·(1 + 2|t − ½|) of the scalar
// core's; the endpoints t = 0 and t = 1 bit for bit; NaN exactly where the
// core gives NaN. The scalar ISA is bit-identical.
#include <algorithm>
#include <cstdio>
#include <type_traits>

#include "simd_support.h"

namespace {

template <class T> struct Api;
template <> struct Api<float> {
    static constexpr auto slerp = lq_batchf_slerp;
    static lq_quatf core(lq_quatf a, lq_quatf b, float t) { return lq_quatf_slerp(a, b, t); }
    static lq_quatf mul(lq_quatf a, lq_quatf b) { return lq_quatf_mul(a, b); }
};
template <> struct Api<double> {
    static constexpr auto slerp = lq_batchd_slerp;
    static lq_quatd core(lq_quatd a, lq_quatd b, double t) { return lq_quatd_slerp(a, b, t); }
    static lq_quatd mul(lq_quatd a, lq_quatd b) { return lq_quatd_mul(a, b); }
};

template <class T> using Q = typename lq::simd::Types<T>::Q;

template <class T> Q<T> to_t(lq_quatd q) { return {T(q.w), T(q.x), T(q.y), T(q.z)}; }

// Runs the pairs (a[i], b[i], t[i]) as one batch under every ISA; *worst
// collects the largest difference in units of ε·(1 + 2|t − ½|).
template <class T>
void check_pairs(const std::string &what, const std::vector<Q<T>> &a, const std::vector<Q<T>> &b,
                 const std::vector<T> &t, double *worst)
{
    SCOPED_TRACE(what);
    const std::size_t n = a.size();
    std::vector<T> pa(4 * n), pb(4 * n), out(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        lq::simd::stq(pa.data() + 4 * i, a[i]);
        lq::simd::stq(pb.data() + 4 * i, b[i]);
    }
    lq::simd::for_each_isa([&](lq_isa) {
        ASSERT_EQ(Api<T>::slerp(pa.data(), 0, pb.data(), 0, t.data(), out.data(), 0, n), LQ_OK);
        for (std::size_t i = 0; i < n; ++i) {
            const Q<T> want = Api<T>::core(a[i], b[i], t[i]);
            const T w[4] = {want.w, want.x, want.y, want.z};
            const bool exact = t[i] == T(0) || t[i] == T(1);
            const double bound =
                exact ? 0.0
                      : 4.0 * std::numeric_limits<T>::epsilon() * (1 + 2 * std::fabs(static_cast<double>(t[i]) - 0.5));
            for (int k = 0; k < 4; ++k) {
                const T got = out[4 * i + k];
                if (std::isnan(w[k])) {
                    EXPECT_TRUE(std::isnan(got)) << "element " << i << " component " << k;
                    continue;
                }
                EXPECT_FALSE(std::isnan(got)) << "element " << i << " component " << k;
                if (exact)
                    EXPECT_TRUE(lq::simd::same_value(got, w[k]))
                        << "element " << i << " t=" << t[i] << " component " << k << ": " << got << " vs " << w[k];
                else {
                    const double diff = std::fabs(static_cast<double>(got) - static_cast<double>(w[k]));
                    EXPECT_LE(diff, bound) << "element " << i << " t=" << t[i] << " component " << k << ": " << got
                                           << " vs " << w[k];
                    *worst = std::max(*worst, diff / (bound / 4.0));
                }
            }
        }
    });
}

const double kTs[] = {0.0, 1.0, 0.5, 0.3, 0.75, -0.5, 1.5, -2.0, 3.0, 100.0, -250.0};
constexpr std::size_t kNt = sizeof kTs / sizeof kTs[0];

// in_segment: every t in [0, 1] (uniform, exactly 0 and 1 in some lanes);
// else t cycles through kTs.
template <class T> double check_guards(bool in_segment)
{
    std::mt19937_64 g = lq::test::rng(in_segment ? 4242 : 31337);
    double worst = 0;
    // 3 blocks of the widest ISA and a tail, for every family below.
    const std::size_t n = lq::simd::kMaxN;
    const double angles[] = {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-9};
    std::vector<Q<T>> a, b;
    std::vector<T> t;
    auto add = [&](Q<T> x, Q<T> y, std::size_t i) {
        a.push_back(x);
        b.push_back(y);
        if (!in_segment)
            t.push_back(static_cast<T>(kTs[i % kNt]));
        else
            t.push_back(i % 13 == 5 ? T(0) : i % 13 == 9 ? T(1) : static_cast<T>(lq::test::uniform(g, 0.0, 1.0)));
    };
    auto flush = [&](const std::string &what) {
        check_pairs<T>(what + (in_segment ? ", t in [0, 1]" : ""), a, b, t, &worst);
        a.clear(), b.clear(), t.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
        const Q<T> q = to_t<T>(lq::test::random_unit_quatd(g));
        add(q, q, i);
    }
    flush("slerp(q, q)");
    for (std::size_t i = 0; i < n; ++i) {
        const Q<T> q = to_t<T>(lq::test::random_unit_quatd(g));
        add(q, Q<T>{-q.w, -q.x, -q.y, -q.z}, i);
    }
    flush("slerp(q, -q)");
    for (std::size_t i = 0; i < n; ++i) {
        const Q<T> q = to_t<T>(lq::test::random_unit_quatd(g));
        const double h = 0.5 * angles[i % (sizeof angles / sizeof angles[0])];
        const Q<T> r{T(std::cos(h)), T(std::sin(h) * 0.6), T(std::sin(h) * -0.8), T(0)};
        const Q<T> qq = Api<T>::mul(q, r);
        add(q, Q<T>{-qq.w, -qq.x, -qq.y, -qq.z}, i + i / kNt);
    }
    flush("slerp(q, -q') at tiny angles");
    for (std::size_t i = 0; i < n; ++i) {
        const Q<T> p = to_t<T>(lq::test::random_unit_quatd(g));
        const Q<T> q = to_t<T>(lq::test::random_unit_quatd(g));
        const T s = i % 3 == 0 ? T(3) : (i % 3 == 1 ? T(1e-3) : T(1));
        add(Q<T>{p.w * s, p.x * s, p.y * s, p.z * s}, Q<T>{q.w / s, q.x / s, q.y / s, q.z / s}, i);
    }
    flush("non-unit inputs");
    for (std::size_t i = 0; i < n; ++i) {
        // b = a rotated by 90° on S³ (a·b = 0 up to rounding) and nudged.
        const Q<T> p = to_t<T>(lq::test::random_unit_quatd(g));
        const double e = i % 2 ? 1e-7 : 1e-3;
        const lq_quatd o{-double(p.x), double(p.w), -double(p.z) + lq::test::uniform(g, -e, e),
                         double(p.y) + lq::test::uniform(g, -e, e)};
        const double l = std::sqrt(o.w * o.w + o.x * o.x + o.y * o.y + o.z * o.z);
        add(p, Q<T>{T(o.w / l), T(o.x / l), T(o.y / l), T(o.z / l)}, i);
    }
    flush("pairs about 90 degrees apart");
    for (std::size_t i = 0; i < n; ++i) {
        // b = a scaled within the unit tolerance: b − a is parallel to a + b,
        // its part orthogonal to a + b vanishes to rounding.
        const Q<T> q = to_t<T>(lq::test::random_unit_quatd(g));
        const T s = T(1) + T(1 + i % 3) * std::numeric_limits<T>::epsilon();
        add(q, Q<T>{q.w * s, q.x * s, q.y * s, q.z * s}, i);
    }
    flush("b = a scaled within the unit tolerance");
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        const Q<T> p = to_t<T>(lq::test::random_unit_quatd(g));
        Q<T> q = to_t<T>(lq::test::random_unit_quatd(g));
        if (i % 7 == 3)
            q.y = nan;
        if (i % 11 == 5)
            q = Q<T>{T(0), T(0), T(0), T(0)};
        add(p, q, i);
        if (i % 13 == 6)
            t.back() = nan;
        if (i % 17 == 8)
            t.back() = std::numeric_limits<T>::infinity();
    }
    flush("NaN, zero and non-finite t lanes among clean ones");
    return worst;
}

// Runs check_guards and prints the largest difference it saw.
template <class T> void check_and_report(bool in_segment)
{
    const double w = check_guards<T>(in_segment);
    std::printf("slerp, %s, %s: largest difference %.2f eps(1 + 2|t - 1/2|)\n",
                std::is_same<T, float>::value ? "float" : "double",
                in_segment ? "t in [0, 1]" : "t inside and outside [0, 1]", w);
}

TEST(BatchSlerp, GuardsFloat) { check_and_report<float>(false); }
TEST(BatchSlerp, GuardsDouble) { check_and_report<double>(false); }
TEST(BatchSlerp, GuardsInSegmentFloat) { check_and_report<float>(true); }
TEST(BatchSlerp, GuardsInSegmentDouble) { check_and_report<double>(true); }

}  // namespace
