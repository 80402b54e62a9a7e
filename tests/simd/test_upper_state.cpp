// The AVX register state every batch call leaves behind. A kernel that
// returns with the upper halves of the vector registers still in use
// makes every later legacy-SSE instruction of the process (the scalar
// core, SSE2 kernels, the caller's own code) merge with them: measured
// 2× slower on an AVX-512 core (SSE2 double to_euler 50 → 105 µs per
// 1000) until something executes vzeroupper. So after each call, under
// each ISA, XINUSE (XGETBV with ECX = 1) must show the YMM and ZMM upper
// state components (bits 2 and 6) in their initial state. Skipped where
// the CPU cannot report XINUSE or has no AVX.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "simd_support.h"

namespace {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#  include <cpuid.h>

bool xinuse_available()
{
    unsigned a, b, c, d;
    if (!__get_cpuid(1, &a, &b, &c, &d) || !(c & (1u << 27)) || !(c & (1u << 28)))
        return false; // no OSXSAVE or no AVX
    if (__get_cpuid_max(0, nullptr) < 0xD)
        return false;
    __cpuid_count(0xD, 1, a, b, c, d);
    return (a & (1u << 2)) != 0; // XGETBV with ECX = 1
}

std::uint64_t xinuse()
{
    unsigned lo, hi;
    __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(1));
    return (static_cast<std::uint64_t>(hi) << 32) | lo;
}

// Upper halves of ymm0-15 (bit 2) and of zmm0-15 (bit 6).
constexpr std::uint64_t kUpper = (1u << 2) | (1u << 6);

void clear_upper() { __asm__ volatile("vzeroupper" ::: "memory"); }
#else
void clear_upper() {}
#endif

template <class T> struct Data {
    std::size_t n;
    std::vector<T> q, q2, v, o, t, m, ang, soa[8], osoa[4];
    std::vector<int> gimbal;
    explicit Data(std::size_t count)
        : n(count), q(4 * n), q2(4 * n), v(3 * n), o(16 * n), t(n), m(9 * n), ang(3 * n), gimbal(n)
    {
        // Random unit quaternions, vectors and angles (fixed seed): the
        // kernels' main paths, not only their special-case fallbacks.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        auto unit = [&](T *p) {
            double w = u(rng), x = u(rng), y = u(rng), z = u(rng);
            const double r = std::sqrt(w * w + x * x + y * y + z * z) + 1e-9;
            p[0] = T(w / r), p[1] = T(x / r), p[2] = T(y / r), p[3] = T(z / r);
        };
        for (std::size_t i = 0; i < n; ++i) {
            unit(&q[4 * i]);
            unit(&q2[4 * i]);
            for (int c = 0; c < 3; ++c) {
                v[3 * i + c] = T(u(rng));
                ang[3 * i + c] = T(3 * u(rng));
            }
            t[i] = T(i + 1) / T(n + 1);
        }
        for (auto &c : soa) {
            c.resize(n);
            for (auto &x : c)
                x = T(u(rng));
        }
        for (auto &c : osoa)
            c.assign(n, T(0));
    }
};

// Every batch entry point of one precision, by name: a function of the
// data and n returning (name, call) pairs.
#define LQ_UPPER_CALLS(P, Q, M4, CS3, S3, CS4, S4)                                                              \
    [](auto &d, std::size_t n) {                                                                               \
        using R = std::remove_reference_t<decltype(d.q[0])>;                                                   \
        const Q q = lq_quat##P##_normalize(Q{R(0.5), R(0.1), R(-0.3), R(0.8)});                                \
        const M4 tf = lq_mat4##P##_identity();                                                                 \
        const CS3 cv{d.soa[0].data(), d.soa[1].data(), d.soa[2].data()};                                       \
        const CS4 cq{d.soa[3].data(), d.soa[4].data(), d.soa[5].data(), d.soa[6].data()};                      \
        const S3 ov{d.osoa[0].data(), d.osoa[1].data(), d.osoa[2].data()};                                     \
        const S4 oq{d.osoa[0].data(), d.osoa[1].data(), d.osoa[2].data(), d.osoa[3].data()};                   \
        R *o = d.o.data();                                                                                     \
        std::vector<std::pair<std::string, std::function<lq_status()>>> c = {                                  \
            {"rotate", [=, &d] { return lq_batch##P##_rotate(q, d.v.data(), 3, o, 3, n); }},                 \
            {"rotate_each", [=, &d] { return lq_batch##P##_rotate_each(d.q.data(), 4, d.v.data(), 3, o, 3, n); }}, \
            {"rotate_soa", [=] { return lq_batch##P##_rotate_soa(q, cv, ov, n); }},                            \
            {"rotate_each_soa", [=] { return lq_batch##P##_rotate_each_soa(cq, cv, ov, n); }},                 \
            {"transform_points", [=, &d] { return lq_batch##P##_transform_points(tf, d.v.data(), 3, o, 3, n); }}, \
            {"transform_dirs", [=, &d] { return lq_batch##P##_transform_dirs(tf, d.v.data(), 3, o, 3, n); }}, \
            {"mul", [=, &d] { return lq_batch##P##_mul(d.q.data(), 4, d.q2.data(), 4, o, 4, n); }},          \
            {"mul_soa", [=] { return lq_batch##P##_mul_soa(cq, cq, oq, n); }},                                 \
            {"conj", [=, &d] { return lq_batch##P##_conj(d.q.data(), 4, o, 4, n); }},                        \
            {"inverse", [=, &d] { return lq_batch##P##_inverse(d.q.data(), 4, o, 4, n); }},                  \
            {"normalize", [=, &d] { return lq_batch##P##_normalize(d.q.data(), 4, o, 4, n); }},              \
            {"slerp", [=, &d] { return lq_batch##P##_slerp(d.q.data(), 4, d.q2.data(), 4, d.t.data(), o, 4, n); }}, \
            {"nlerp", [=, &d] { return lq_batch##P##_nlerp(d.q.data(), 4, d.q2.data(), 4, d.t.data(), o, 4, n); }}, \
            {"sample_track", [=, &d] {                                                                         \
                 return lq_batch##P##_sample_track(d.t.data(), d.q.data(), n, LQ_TRACK_SQUAD, d.t.data(), o, 4, n); \
             }},                                                                                               \
            {"to_mat3", [=, &d] { return lq_batch##P##_to_mat3(d.q.data(), 4, o, 9, n); }},                  \
            {"to_mat4", [=, &d] { return lq_batch##P##_to_mat4(d.q.data(), 4, o, 16, n); }},                 \
            {"mat3_to_quat", [=, &d] {                                                                         \
                 lq_batch##P##_to_mat3(d.q.data(), 4, d.m.data(), 9, n);                                       \
                 clear_upper();                                                                                \
                 return lq_batch##P##_mat3_to_quat(d.m.data(), 9, o, 4, n);                                    \
             }},                                                                                               \
            {"from_euler", [=, &d] {                                                                           \
                 return lq_batch##P##_from_euler(d.ang.data(), 3, LQ_EULER_EXTRINSIC_XYZ, o, 4, n);            \
             }},                                                                                               \
            {"to_euler", [=, &d] {                                                                             \
                 return lq_batch##P##_to_euler(d.q.data(), 4, LQ_EULER_EXTRINSIC_XYZ, o, 3, d.gimbal.data(), n); \
             }},                                                                                               \
            {"to_euler (no gimbal flags)", [=, &d] {                                                           \
                 return lq_batch##P##_to_euler(d.q.data(), 4, LQ_EULER_INTRINSIC_ZYX, o, 3, nullptr, n);       \
             }},                                                                                               \
            {"angular_distance", [=, &d] {                                                                     \
                 return lq_batch##P##_angular_distance(d.q.data(), 4, d.q2.data(), 4, o, n);                   \
             }},                                                                                               \
            {"make_continuous", [=, &d] { return lq_batch##P##_make_continuous(d.q2.data(), 4, n); }},       \
        };                                                                                                     \
        return c;                                                                                              \
    }

template <class T, class Fns> void check_all(const char *prec, const Fns &fns)
{
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    if (!xinuse_available())
        GTEST_SKIP() << "the CPU reports no XINUSE (XGETBV with ECX = 1) or has no AVX";
    // 37: whole blocks and a tail at every width; 1000: the long loops.
    for (const std::size_t n : {std::size_t(37), std::size_t(1000)})
    lq::simd::for_each_isa([&](lq_isa isa) {
        Data<T> d(n);
        for (auto &c : fns(d, n)) {
            clear_upper();
            ASSERT_EQ(xinuse() & kUpper, 0u) << "vzeroupper did not clear the upper state";
            EXPECT_EQ(c.second(), LQ_OK) << prec << " " << c.first;
            const std::uint64_t after = xinuse();
            EXPECT_EQ(after & kUpper, 0u) << prec << " " << c.first << " (n = " << n << ") under " << lq_isa_name(isa)
                                          << " returns with the upper register state in use (XINUSE " << std::hex
                                          << after << ")";
        }
    });
#else
    (void)prec;
    (void)fns;
    GTEST_SKIP() << "XINUSE is an x86-64 feature";
#endif
}

TEST(UpperState, EveryFloatCallLeavesTheUpperStateClean)
{
    check_all<float>("float",
                     LQ_UPPER_CALLS(f, lq_quatf, lq_mat4f, lq_vec3f_csoa, lq_vec3f_soa, lq_quatf_csoa, lq_quatf_soa));
}

TEST(UpperState, EveryDoubleCallLeavesTheUpperStateClean)
{
    check_all<double>("double",
                      LQ_UPPER_CALLS(d, lq_quatd, lq_mat4d, lq_vec3d_csoa, lq_vec3d_soa, lq_quatd_csoa, lq_quatd_soa));
}

} // namespace
