// test_batch_more.cpp — the batch ops that do not fit the AoS harness of
// test_batch_ops.cpp: the SoA entry points, quaternion → Euler with its
// flags and status, keyframe-track sampling and hemisphere continuity;
// each under every supported ISA against the scalar core: bit for bit,
// or within batch.h's bounds where the kernel uses polynomials.
#include "lq_precision.h"
#include "simd_support.h"

namespace {

using lq::simd::Buffer;
using lq::simd::kMaxN;
using lq::simd::same_value;

template <class T> struct Soa;
template <> struct Soa<float> {
    using S3 = lq_vec3f_soa;
    using C3 = lq_vec3f_csoa;
    using S4 = lq_quatf_soa;
    using C4 = lq_quatf_csoa;
    static constexpr auto rotate = lq_batchf_rotate_soa;
    static constexpr auto rotate_each = lq_batchf_rotate_each_soa;
    static constexpr auto mul = lq_batchf_mul_soa;
    static constexpr auto to_euler = lq_batchf_to_euler;
    static constexpr auto track = lq_batchf_sample_track;
    static constexpr auto continuous = lq_batchf_make_continuous;
};
template <> struct Soa<double> {
    using S3 = lq_vec3d_soa;
    using C3 = lq_vec3d_csoa;
    using S4 = lq_quatd_soa;
    using C4 = lq_quatd_csoa;
    static constexpr auto rotate = lq_batchd_rotate_soa;
    static constexpr auto rotate_each = lq_batchd_rotate_each_soa;
    static constexpr auto mul = lq_batchd_mul_soa;
    static constexpr auto to_euler = lq_batchd_to_euler;
    static constexpr auto track = lq_batchd_sample_track;
    static constexpr auto continuous = lq_batchd_make_continuous;
};

// Component c of element i, in a (components × n) SoA block.
template <class T> struct SoaBlock {
    SoaBlock(std::size_t comps, std::size_t n, std::size_t mis) : n_(n)
    {
        for (std::size_t c = 0; c < comps; ++c)
            arrays.emplace_back(n, mis, lq::simd::sentinel<T>());
    }
    T *operator()(std::size_t c) { return arrays[c].data(); }
    std::vector<Buffer<T>> arrays;
    std::size_t n_;
};

template <class T> void fill(SoaBlock<T> &b, std::size_t comps, bool quat, std::mt19937_64 &g, int kind, std::size_t n)
{
    for (std::size_t i = 0; i < n; ++i) {
        T e[4];
        lq::simd::gen_numbers<T>(g, i, kind, e, comps, quat);
        for (std::size_t c = 0; c < comps; ++c)
            b(c)[i] = e[c];
    }
}

template <class T> void check_soa_ops()
{
    using S = Soa<T>;
    using Q = typename lq::simd::Types<T>::Q;
    using V3 = typename lq::simd::Types<T>::V3;
    lq::simd::for_each_isa([&](lq_isa) {
        for (int kind = 0; kind < lq::simd::kSpecialCount; ++kind) {
            for (std::size_t n = 0; n <= kMaxN; ++n) {
                for (std::size_t mis = 0; mis < 2; ++mis) {
                    for (int inplace = 0; inplace < 2; ++inplace) {
                        SCOPED_TRACE("n=" + std::to_string(n) + " mis=" + std::to_string(mis) + " in-place=" +
                                     std::to_string(inplace) + " lanes=" + lq::simd::special_name(kind));
                        std::mt19937_64 g = lq::test::rng(77u + 100u * static_cast<unsigned>(kind) + n);
                        SoaBlock<T> qa(4, n, mis), qb(4, n, mis), v(3, n, mis), o3(3, n, mis), o4(4, n, mis);
                        fill(qa, 4, true, g, kind, n);
                        fill(qb, 4, true, g, kind, n);
                        fill(v, 3, false, g, kind, n);
                        const Q q1 = {T(0.5), T(0.5), T(-0.5), T(0.5)};
                        std::vector<V3> want_r(n), want_re(n);
                        std::vector<Q> want_m(n);
                        for (std::size_t i = 0; i < n; ++i) {
                            V3 a = {v(0)[i], v(1)[i], v(2)[i]};
                            Q p = {qa(0)[i], qa(1)[i], qa(2)[i], qa(3)[i]};
                            Q b = {qb(0)[i], qb(1)[i], qb(2)[i], qb(3)[i]};
                            want_r[i] = lq::simd::core_rotate_by_matrix(q1, a);
                            want_re[i] = lq::simd::core_rotate(p, a);
                            want_m[i] = lq::simd::core_mul(p, b);
                        }
                        typename S::C3 cv = {v(0), v(1), v(2)};
                        typename S::C4 ca = {qa(0), qa(1), qa(2), qa(3)}, cb = {qb(0), qb(1), qb(2), qb(3)};
                        // rotate_soa (in place: out == v), rotate_each_soa, mul_soa (in place: out == a).
                        SoaBlock<T> vcopy(3, n, mis);
                        for (std::size_t c = 0; c < 3; ++c)
                            std::memcpy(vcopy(c), v(c), n * sizeof(T));
                        typename S::S3 out3 = inplace ? typename S::S3{vcopy(0), vcopy(1), vcopy(2)}
                                                      : typename S::S3{o3(0), o3(1), o3(2)};
                        typename S::C3 cvc = {vcopy(0), vcopy(1), vcopy(2)};
                        ASSERT_EQ(S::rotate(q1, inplace ? cvc : cv, out3, n), LQ_OK);
                        for (std::size_t i = 0; i < n; ++i) {
                            ASSERT_TRUE(same_value(out3.x[i], want_r[i].x) && same_value(out3.y[i], want_r[i].y) &&
                                        same_value(out3.z[i], want_r[i].z))
                                << "rotate_soa element " << i;
                        }
                        typename S::S3 out3b = {o3(0), o3(1), o3(2)};
                        ASSERT_EQ(S::rotate_each(ca, cv, out3b, n), LQ_OK);
                        for (std::size_t i = 0; i < n; ++i) {
                            ASSERT_TRUE(same_value(out3b.x[i], want_re[i].x) && same_value(out3b.y[i], want_re[i].y) &&
                                        same_value(out3b.z[i], want_re[i].z))
                                << "rotate_each_soa element " << i;
                        }
                        typename S::S4 out4 = inplace ? typename S::S4{qa(0), qa(1), qa(2), qa(3)}
                                                      : typename S::S4{o4(0), o4(1), o4(2), o4(3)};
                        ASSERT_EQ(S::mul(ca, cb, out4, n), LQ_OK);
                        for (std::size_t i = 0; i < n; ++i) {
                            ASSERT_TRUE(same_value(out4.w[i], want_m[i].w) && same_value(out4.x[i], want_m[i].x) &&
                                        same_value(out4.y[i], want_m[i].y) && same_value(out4.z[i], want_m[i].z))
                                << "mul_soa element " << i;
                        }
                    }
                }
            }
        }
    });
}

TEST(BatchSoa, Float) { check_soa_ops<float>(); }
TEST(BatchSoa, Double) { check_soa_ops<double>(); }

// Under every ISA (the scalar one runs the same kernel one lane wide)
// each angle may differ from the scalar function's by
// kEulerTol·ε·π, modulo 2π (batch.h: an angle at ±π may come out on the
// other side); flags and statuses are exact everywhere.
constexpr double kEulerTol = 8;

template <class T> bool angle_close(T got, T want, double *worst)
{
    if (same_value(got, want))
        return true;
    if (!std::isfinite(got) || !std::isfinite(want))
        return false;
    const double d = std::fabs(std::remainder(static_cast<double>(got) - static_cast<double>(want), 2 * M_PI)) /
                     (std::numeric_limits<T>::epsilon() * M_PI);
    *worst = std::max(*worst, d);
    return d <= kEulerTol;
}

template <class T> void check_to_euler()
{
    using Q = typename lq::simd::Types<T>::Q;
    double worst = 0;
    lq::simd::for_each_isa([&](lq_isa) {
        for (int c = 0; c < LQ_EULER_COUNT; ++c) {
            const lq_euler conv = static_cast<lq_euler>(c);
            for (int kind = 0; kind < lq::simd::kSpecialCount; ++kind) {
                const std::size_t n = kMaxN;
                std::mt19937_64 g = lq::test::rng(500u + static_cast<unsigned>(kind));
                Buffer<T> q(4 * n, 1, T(0)), ang(3 * n, 1, lq::simd::sentinel<T>());
                std::vector<int> flags(n, -7);
                for (std::size_t i = 0; i < n; ++i)
                    lq::simd::gen_numbers<T>(g, i, kind, q.data() + 4 * i, 4, true);
                // A pole of the convention in lane 7: the gimbal flag must be set.
                {
                    T pole[3] = {T(0.3), lq_euler_is_proper(conv) ? T(0) : static_cast<T>(M_PI / 2), T(0)};
                    lq::simd::stq(q.data() + 4 * 7, lq::simd::core_from_euler(pole, conv));
                }
                lq_status first = LQ_OK;
                std::vector<T> want(3 * n);
                std::vector<int> want_flag(n);
                for (std::size_t i = 0; i < n; ++i) {
                    lq_status s = lq::simd::core_to_euler(lq::simd::ldq(q.data() + 4 * i), conv, &want[3 * i], &want_flag[i]);
                    if (s != LQ_OK && first == LQ_OK)
                        first = s;
                }
                EXPECT_EQ(Soa<T>::to_euler(q.data(), 0, conv, ang.data(), 0, flags.data(), n), first);
                for (std::size_t i = 0; i < n; ++i) {
                    for (int k = 0; k < 3; ++k)
                        ASSERT_TRUE(angle_close(ang[3 * i + static_cast<std::size_t>(k)], want[3 * i + static_cast<std::size_t>(k)], &worst))
                            << lq_euler_name(conv) << " element " << i << " angle " << k << ": "
                            << ang[3 * i + static_cast<std::size_t>(k)] << " vs " << want[3 * i + static_cast<std::size_t>(k)];
                    ASSERT_EQ(flags[i], want_flag[i]) << lq_euler_name(conv) << " element " << i;
                }
                EXPECT_EQ(flags[7], 1) << lq_euler_name(conv);
                // gimbal_lock may be NULL.
                EXPECT_EQ(Soa<T>::to_euler(q.data(), 0, conv, ang.data(), 0, nullptr, n), first);
                (void)sizeof(Q);
            }
        }
    });
    std::printf("to_euler (%s): largest angle difference to the scalar core %.2f eps*pi (bound %.0f)\n",
                sizeof(T) == 4 ? "float" : "double", worst, kEulerTol);
}

// Near the gimbal-lock thresholds: the middle angle at its singular
// values ± multiples of the threshold just inside and outside it. The
// SIMD kernels must give the scalar function's flag on every one (they
// hand lanes that close to a threshold to the scalar core).
template <class T> void check_to_euler_thresholds()
{
    const double tol = std::is_same<T, float>::value ? LQ_EULER_GIMBAL_TOL_F : LQ_EULER_GIMBAL_TOL_D;
    const double offsets[] = {0.0, 0.5, 0.999, 0.99999, 1.0, 1.00001, 1.001, 2.0, 100.0};
    double worst = 0;
    lq::simd::for_each_isa([&](lq_isa) {
        for (int c = 0; c < LQ_EULER_COUNT; ++c) {
            const lq_euler conv = static_cast<lq_euler>(c);
            const bool proper = lq_euler_is_proper(conv);
            std::mt19937_64 g = lq::test::rng(700u + static_cast<unsigned>(c));
            std::vector<T> q;
            for (double pole : proper ? std::vector<double>{0.0, M_PI} : std::vector<double>{M_PI / 2, -M_PI / 2})
                for (double f : offsets)
                    for (double side : {-1.0, 1.0}) {
                        // A proper convention's middle angle lies in [0, π].
                        const double mid = pole + side * f * tol;
                        if (proper && (mid < 0 || mid > M_PI))
                            continue;
                        T e[3] = {static_cast<T>(lq::test::uniform(g, -3.0, 3.0)), static_cast<T>(mid),
                                  static_cast<T>(lq::test::uniform(g, -3.0, 3.0))};
                        const auto r = lq::simd::core_from_euler(e, conv);
                        q.insert(q.end(), {r.w, r.x, r.y, r.z});
                    }
            const std::size_t n = q.size() / 4;
            std::vector<T> ang(3 * n), want(3);
            std::vector<int> flags(n, -1);
            ASSERT_EQ(Soa<T>::to_euler(q.data(), 0, conv, ang.data(), 0, flags.data(), n), LQ_OK);
            for (std::size_t i = 0; i < n; ++i) {
                int want_flag = -1;
                ASSERT_EQ(lq::simd::core_to_euler(lq::simd::ldq(q.data() + 4 * i), conv, want.data(), &want_flag), LQ_OK);
                ASSERT_EQ(flags[i], want_flag) << lq_euler_name(conv) << " element " << i;
                for (int k = 0; k < 3; ++k)
                    ASSERT_TRUE(angle_close(ang[3 * i + static_cast<std::size_t>(k)], want[static_cast<std::size_t>(k)], &worst))
                        << lq_euler_name(conv) << " element " << i << " angle " << k;
            }
        }
    });
}

TEST(BatchEuler, ToEulerThresholdsFloat) { check_to_euler_thresholds<float>(); }
TEST(BatchEuler, ToEulerThresholdsDouble) { check_to_euler_thresholds<double>(); }
TEST(BatchEuler, ToEulerFloat) { check_to_euler<float>(); }
TEST(BatchEuler, ToEulerDouble) { check_to_euler<double>(); }

// The expected track value, computed here from the scalar interpolation
// functions and an independent linear search for the segment.
template <class T>
typename lq::test::P<T>::Q track_oracle(const std::vector<T> &kt, const std::vector<T> &keys, lq_track_interp m, T t)
{
    using P = lq::test::P<T>;
    const std::size_t nk = kt.size();
    auto key = [&](std::size_t j) { return lq::simd::ldq(&keys[4 * j]); };
    if (std::isnan(t))
        return {T(NAN), T(NAN), T(NAN), T(NAN)};
    if (nk == 1)
        return P::q_normalize(key(0));
    std::size_t k = 0;
    T u = 0;
    if (t <= kt[0]) {
        k = 0, u = 0;
    } else if (t >= kt[nk - 1]) {
        k = nk - 2, u = 1;
    } else {
        while (!(kt[k + 1] > t))
            ++k;
        u = (t - kt[k]) / (kt[k + 1] - kt[k]);
    }
    auto ctrl = [&](std::size_t j) {
        return P::q_squad_control(key(j > 0 ? j - 1 : 0), key(j), key(j + 1 < nk ? j + 1 : nk - 1));
    };
    if (m == LQ_TRACK_NLERP)
        return P::q_nlerp(key(k), key(k + 1), u);
    if (m == LQ_TRACK_SQUAD)
        return P::q_squad(key(k), ctrl(k), ctrl(k + 1), key(k + 1), u);
    return P::q_slerp(key(k), key(k + 1), u);
}

// Under a SIMD ISA, slerp and squad samples come from the polynomial slerp
// kernel: each component within tol·ε of the scalar value (absolute; unit
// results), tol = 8 for slerp (its bound at u in [0, 1]) and kSquadTol for
// squad's three nested slerps; nlerp is exact everywhere.
constexpr double kSquadTol = 24;

template <class T> bool track_close(T got, T want, double tol, double *worst)
{
    if (same_value(got, want))
        return true;
    if (tol == 0 || !std::isfinite(got) || !std::isfinite(want))
        return false;
    const double d = std::fabs(static_cast<double>(got) - static_cast<double>(want)) / std::numeric_limits<T>::epsilon();
    *worst = std::max(*worst, d);
    return d <= tol;
}

template <class T> void check_track()
{
    double worst[3] = {0, 0, 0};
    lq::simd::for_each_isa([&](lq_isa) {
        for (std::size_t nk : {1u, 2u, 3u, 7u}) {
            std::mt19937_64 g = lq::test::rng(900u + nk);
            std::vector<T> kt(nk), keys(4 * nk);
            T time = T(-1);
            for (std::size_t j = 0; j < nk; ++j) {
                time += static_cast<T>(lq::test::uniform(g, 0.25, 1.5));
                kt[j] = time;
                lq::simd::gen_numbers<T>(g, j, lq::simd::kClean, &keys[4 * j], 4, true);
                lq::simd::stq(&keys[4 * j], lq::simd::core_normalize(lq::simd::ldq(&keys[4 * j])));
            }
            ASSERT_EQ(Soa<T>::continuous(keys.data(), 0, nk), LQ_OK);
            const std::size_t n = kMaxN;
            std::vector<T> times(n);
            for (std::size_t i = 0; i < n; ++i)
                times[i] = static_cast<T>(lq::test::uniform(g, -2.0, static_cast<double>(time) + 1.0));
            times[0] = kt[0];
            times[1] = kt[nk - 1];
            times[2] = std::numeric_limits<T>::quiet_NaN();
            times[3] = std::numeric_limits<T>::infinity();
            times[4] = -std::numeric_limits<T>::infinity();
            if (nk > 2)
                times[5] = kt[1];
            for (lq_track_interp m : {LQ_TRACK_SLERP, LQ_TRACK_NLERP, LQ_TRACK_SQUAD}) {
                Buffer<T> out(4 * n, 1, T(0));
                ASSERT_EQ(Soa<T>::track(kt.data(), keys.data(), nk, m, times.data(), out.data(), 0, n), LQ_OK);
                for (std::size_t i = 0; i < n; ++i) {
                    auto want = track_oracle<T>(kt, keys, m, times[i]);
                    auto got = lq::simd::ldq(out.data() + 4 * i);
                    const double tol = m == LQ_TRACK_NLERP ? 0 : m == LQ_TRACK_SQUAD ? kSquadTol : 8;
                    double *w = &worst[m];
                    ASSERT_TRUE(track_close(got.w, want.w, tol, w) && track_close(got.x, want.x, tol, w) &&
                                track_close(got.y, want.y, tol, w) && track_close(got.z, want.z, tol, w))
                        << "keys=" << nk << " method=" << m << " t=" << times[i] << ": " << lq::test::to_string(lq::test::widen_any(got))
                        << " vs " << lq::test::to_string(lq::test::widen_any(want));
                }
                // At a key time the sample is that key (exact endpoints of
                // every scheme for unit keys).
                if (nk > 2 && m != LQ_TRACK_NLERP) {
                    auto at = lq::simd::ldq(out.data() + 4 * 5);
                    EXPECT_EQ(at.w, keys[4]);
                    EXPECT_EQ(at.x, keys[5]);
                }
            }
        }
    });
    std::printf("sample_track (%s): largest component difference to the scalar core: slerp %.2f eps, squad %.2f "
                "eps (bounds 8, %.0f), nlerp exact\n",
                sizeof(T) == 4 ? "float" : "double", worst[LQ_TRACK_SLERP], worst[LQ_TRACK_SQUAD], kSquadTol);
}

TEST(BatchTrack, Float) { check_track<float>(); }
TEST(BatchTrack, Double) { check_track<double>(); }

template <class T> void check_continuous()
{
    lq::simd::for_each_isa([&](lq_isa) {
        for (std::size_t n = 0; n <= kMaxN; ++n) {
            for (int kind = 0; kind < lq::simd::kSpecialCount; ++kind) {
                std::mt19937_64 g = lq::test::rng(1300u + n * 10u + static_cast<unsigned>(kind));
                // Strided (stride 6) so that the gaps must survive.
                Buffer<T> q(6 * n, 1, lq::simd::sentinel<T>());
                std::vector<typename lq::simd::Types<T>::Q> want(n);
                for (std::size_t i = 0; i < n; ++i) {
                    lq::simd::gen_numbers<T>(g, i, kind, q.data() + 6 * i, 4, true);
                    want[i] = lq::simd::ldq(q.data() + 6 * i);
                }
                if (n > 0) {
                    if constexpr (std::is_same_v<T, float>)
                        ASSERT_EQ(lq_quatf_make_continuous(want.data(), n), LQ_OK);
                    else
                        ASSERT_EQ(lq_quatd_make_continuous(want.data(), n), LQ_OK);
                }
                ASSERT_EQ(Soa<T>::continuous(q.data(), 6, n), LQ_OK);
                for (std::size_t i = 0; i < n; ++i) {
                    auto got = lq::simd::ldq(q.data() + 6 * i);
                    ASSERT_TRUE(same_value(got.w, want[i].w) && same_value(got.x, want[i].x) &&
                                same_value(got.y, want[i].y) && same_value(got.z, want[i].z))
                        << "element " << i;
                    ASSERT_EQ(q[6 * i + 4], lq::simd::sentinel<T>());
                    ASSERT_EQ(q[6 * i + 5], lq::simd::sentinel<T>());
                }
            }
        }
    });
}

TEST(BatchContinuity, Float) { check_continuous<float>(); }
TEST(BatchContinuity, Double) { check_continuous<double>(); }

}  // namespace
