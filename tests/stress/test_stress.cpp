// Numerical stress at the sizes users reach: million-step composition
// chains, a million slerps per ISA with the singular cases mixed in, all 24
// Euler conventions swept densely through their poles, and a million
// matrix → quaternion conversions within 0.06° of 180°. Each test prints
// its figures (RecordProperty and stdout) so they can be quoted.
#include "lq_test.h"

#include <libquat/libquat.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMillion = 1000000;

double norm4(double w, double x, double y, double z) { return std::sqrt(w * w + x * x + y * y + z * z); }

// Rotation angle between two quaternions, computed in double from the
// components (independent of libquat): 2·atan2(|a − b|, |a + b|) after
// choosing the sign of b closer to a, divided by the lengths.
double angle_between(double aw, double ax, double ay, double az, double bw, double bx, double by, double bz) {
    const double na = norm4(aw, ax, ay, az), nb = norm4(bw, bx, by, bz);
    aw /= na; ax /= na; ay /= na; az /= na;
    bw /= nb; bx /= nb; by /= nb; bz /= nb;
    if (aw * bw + ax * bx + ay * by + az * bz < 0) { bw = -bw; bx = -bx; by = -by; bz = -bz; }
    const double d = norm4(aw - bw, ax - bx, ay - by, az - bz);
    const double s = norm4(aw + bw, ax + bx, ay + by, az + bz);
    return 4 * std::atan2(d, s);
}

void report(const char* key, double value) {
    ::testing::Test::RecordProperty(key, std::to_string(value));
    std::printf("[ figure ] %s = %.3e\n", key, value);
}

TEST(Stress, CompositionChainDriftFloat) {
    LQ_SEED_TRACE();
    auto g = lq::test::rng(701);
    lq_quatf raw = lq_quatf_identity(), renorm = raw;
    lq_quatd exact = lq_quatd_identity();
    double drift_raw = 0, drift_renorm = 0;
    for (int i = 0; i < kMillion; ++i) {
        // A fresh step every time: a cycled set would multiply in the
        // same rounding of the steps' own lengths again and again.
        const lq_quatf s = lq::test::random_unit_quatf(g);
        raw = lq_quatf_mul(raw, s);
        renorm = lq_quatf_renormalize_fast(lq_quatf_mul(renorm, s));
        exact = lq_quatd_normalize(lq_quatd_mul(exact, {s.w, s.x, s.y, s.z}));
        drift_raw = std::max(drift_raw, std::fabs(norm4(raw.w, raw.x, raw.y, raw.z) - 1));
        drift_renorm = std::max(drift_renorm, std::fabs(norm4(renorm.w, renorm.x, renorm.y, renorm.z) - 1));
    }
    const double orient = angle_between(renorm.w, renorm.x, renorm.y, renorm.z, exact.w, exact.x, exact.y, exact.z);
    report("float_chain_1e6_max_norm_drift_raw", drift_raw);
    report("float_chain_1e6_max_norm_drift_renormalize_fast", drift_renorm);
    report("float_chain_1e6_orientation_error_rad", orient);
    // Unrenormalised drift is a random walk of a few ε per step; it must
    // stay far below 1 but is large compared with ε.
    EXPECT_LT(drift_raw, 1e-3);
    // One Newton step per composition holds the length at a few ε.
    EXPECT_LE(drift_renorm, 4 * FLT_EPSILON);
    // Orientation error also random-walks: bounded by √n · 10 ε.
    EXPECT_LT(orient, 1e3 * 10 * FLT_EPSILON);
}

TEST(Stress, CompositionChainDriftDouble) {
    LQ_SEED_TRACE();
    auto g = lq::test::rng(702);
    lq_quatd raw = lq_quatd_identity(), renorm = raw;
    double drift_raw = 0, drift_renorm = 0;
    for (int i = 0; i < kMillion; ++i) {
        // Normalised in long double and rounded once, so the steps'
        // lengths carry no bias of their own.
        const lq_quatd r = lq::test::random_unit_quatd(g);
        const long double n = std::sqrt((long double)r.w * r.w + (long double)r.x * r.x +
                                        (long double)r.y * r.y + (long double)r.z * r.z);
        const lq_quatd s = {double(r.w / n), double(r.x / n), double(r.y / n), double(r.z / n)};
        raw = lq_quatd_mul(raw, s);
        renorm = lq_quatd_renormalize_fast(lq_quatd_mul(renorm, s));
        drift_raw = std::max(drift_raw, std::fabs(norm4(raw.w, raw.x, raw.y, raw.z) - 1));
        drift_renorm = std::max(drift_renorm, std::fabs(norm4(renorm.w, renorm.x, renorm.y, renorm.z) - 1));
    }
    report("double_chain_1e6_max_norm_drift_raw", drift_raw);
    report("double_chain_1e6_max_norm_drift_renormalize_fast", drift_renorm);
    EXPECT_LT(drift_raw, 5e-12);
    EXPECT_LE(drift_renorm, 4 * DBL_EPSILON);
}

// A million slerp pairs per ISA: a quarter random, a quarter nearly
// identical, a quarter opposite in sign (b ≈ −a), an eighth identical and
// an eighth nearly 180° apart as rotations; t in [−1, 2] with the exact
// endpoints mixed in.
TEST(Stress, MillionSlerpsEveryIsa) {
    LQ_SEED_TRACE();
    auto g = lq::test::rng(703);
    const size_t n = kMillion;
    std::vector<float> a(4 * n), b(4 * n), t(n), out(4 * n);
    for (size_t i = 0; i < n; ++i) {
        const lq_quatf qa = lq::test::random_unit_quatf(g);
        lq_quatf qb = lq::test::random_unit_quatf(g);
        const double eps = lq::test::uniform(g, -1e-6, 1e-6);
        switch (i % 8) {
            case 0: case 1: break;
            case 2: case 3: qb = lq_quatf_normalize({qa.w + float(eps), qa.x, qa.y - float(eps), qa.z}); break;
            case 4: case 5: qb = lq_quatf_normalize({-qa.w, -qa.x + float(eps), -qa.y, -qa.z}); break;
            case 6: qb = qa; break;
            default: {
                // Rotation angle near 180°: b ≈ a ⊗ (small w, unit axis).
                const lq_vec3f ax = lq::test::random_vec3f(g);
                qb = lq_quatf_normalize(lq_quatf_mul(qa, {float(eps), ax.x, ax.y, ax.z}));
                break;
            }
        }
        const float ti = (i % 97 == 0) ? 0.0f : (i % 89 == 0) ? 1.0f : float(lq::test::uniform(g, -1, 2));
        const float* pa = &qa.w;
        const float* pb = &qb.w;
        for (int k = 0; k < 4; ++k) { a[4 * i + k] = pa[k]; b[4 * i + k] = pb[k]; }
        t[i] = ti;
    }
    const unsigned supported = lq_isa_supported();
    const lq_isa before = lq_isa_active();
    for (int isa = LQ_ISA_SCALAR; isa <= LQ_ISA_NEON; ++isa) {
        if (!(supported & (1u << isa))) continue;
        ASSERT_EQ(lq_isa_force(static_cast<lq_isa>(isa)), LQ_OK);
        ASSERT_EQ(lq_isa_active(), isa);
        ASSERT_EQ(lq_batchf_slerp(a.data(), 0, b.data(), 0, t.data(), out.data(), 0, n), LQ_OK);
        double worst = 0;
        size_t nans = 0;
        for (size_t i = 0; i < n; ++i) {
            const float* r = &out[4 * i];
            if (!(std::isfinite(r[0]) && std::isfinite(r[1]) && std::isfinite(r[2]) && std::isfinite(r[3]))) {
                ++nans;
                continue;
            }
            worst = std::max(worst, std::fabs(norm4(r[0], r[1], r[2], r[3]) - 1));
        }
        const std::string name = lq_isa_name(static_cast<lq_isa>(isa));
        report(("slerp_1e6_" + name + "_max_unit_error_eps").c_str(), worst / FLT_EPSILON);
        EXPECT_EQ(nans, 0u) << name;
        EXPECT_LE(worst, 4 * FLT_EPSILON) << name;
    }
    lq_isa_force(before);
}

// Every convention, the middle angle swept through each pole in 4001
// steps of a tenth of the lock tolerance (and outer angles varied), float
// and double: the extracted triple reproduces the orientation within the
// lock band plus rounding, and never NaN.
template <class T>
void pole_sweep(const char* label) {
    const bool is_float = sizeof(T) == 4;
    const double tol = is_float ? LQ_EULER_GIMBAL_TOL_F : LQ_EULER_GIMBAL_TOL_D;
    const double ulp = is_float ? FLT_EPSILON : DBL_EPSILON;
    double worst = 0, worst_outside = 0;
    long cases = 0;
    for (int c = 0; c < 24; ++c) {
        const auto conv = static_cast<lq_euler>(c);
        const bool proper = lq_euler_is_proper(conv) != 0;
        const double poles[2] = {proper ? 0.0 : -kPi / 2, proper ? kPi : kPi / 2};
        for (double pole : poles) {
            for (int k = -2000; k <= 2000; ++k) {
                const double beta = pole + k * tol / 10;
                const double alpha = 0.3 + 0.001 * k, gamma = -1.1 + 0.0007 * k;
                const T in[3] = {T(alpha), T(beta), T(gamma)};
                T outv[3];
                int lock = 0;
                if constexpr (sizeof(T) == 4) {
                    const lq_quatf q = lq_quatf_from_euler(in, conv);
                    ASSERT_EQ(lq_quatf_to_euler(q, conv, outv, &lock), LQ_OK);
                    const lq_quatf r = lq_quatf_from_euler(outv, conv);
                    const double e = angle_between(q.w, q.x, q.y, q.z, r.w, r.x, r.y, r.z);
                    worst = std::max(worst, e);
                    if (!lock) worst_outside = std::max(worst_outside, e);
                } else {
                    const lq_quatd q = lq_quatd_from_euler(in, conv);
                    ASSERT_EQ(lq_quatd_to_euler(q, conv, outv, &lock), LQ_OK);
                    const lq_quatd r = lq_quatd_from_euler(outv, conv);
                    const double e = angle_between(q.w, q.x, q.y, q.z, r.w, r.x, r.y, r.z);
                    worst = std::max(worst, e);
                    if (!lock) worst_outside = std::max(worst_outside, e);
                }
                ASSERT_TRUE(std::isfinite(outv[0]) && std::isfinite(outv[1]) && std::isfinite(outv[2]));
                ++cases;
            }
        }
    }
    report((std::string(label) + "_pole_sweep_cases").c_str(), double(cases));
    report((std::string(label) + "_pole_sweep_max_error_rad").c_str(), worst);
    report((std::string(label) + "_pole_sweep_max_error_outside_band_rad").c_str(), worst_outside);
    // Inside the band the orientation may move by the band's width (the
    // documented collapse of angles[2] into angles[0]); outside it the
    // round trip is at rounding level.
    EXPECT_LE(worst, 2 * tol + 64 * ulp);
    EXPECT_LE(worst_outside, 64 * ulp);
}

TEST(Stress, EulerPoleSweepFloat) { pole_sweep<float>("float"); }
TEST(Stress, EulerPoleSweepDouble) { pole_sweep<double>("double"); }

// A million rotations within 0.06° of 180°: the float matrix is built in
// double by Rodrigues' formula (not by libquat) and rounded; Shepperd's
// pivot must recover the rotation to rounding level.
TEST(Stress, MatrixToQuatNear180) {
    LQ_SEED_TRACE();
    auto g = lq::test::rng(704);
    const double window = 0.06 * kPi / 180;
    double worst = 0;
    for (int i = 0; i < kMillion; ++i) {
        const lq_vec3d n = lq::test::random_vec3d(g);
        const double th = kPi - lq::test::uniform(g, 0, window);
        const double c = std::cos(th), s = std::sin(th), C = 1 - c;
        const double R[3][3] = {
            {c + n.x * n.x * C, n.x * n.y * C - n.z * s, n.x * n.z * C + n.y * s},
            {n.y * n.x * C + n.z * s, c + n.y * n.y * C, n.y * n.z * C - n.x * s},
            {n.z * n.x * C - n.y * s, n.z * n.y * C + n.x * s, c + n.z * n.z * C}};
        lq_mat3f m;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) m.m[r][k] = float(R[r][k]);
        const lq_quatf q = lq_mat3f_to_quat(m);
        const double h = std::sin(th / 2);
        worst = std::max(worst, angle_between(q.w, q.x, q.y, q.z, std::cos(th / 2), n.x * h, n.y * h, n.z * h));
    }
    report("mat3f_to_quat_1e6_within_0.06deg_of_180_max_error_rad", worst);
    // Rounding the matrix to float moves the rotation by ~ε; the
    // conversion adds a few ε (BOUNDS.md: 3.5 u).
    EXPECT_LE(worst, 16 * FLT_EPSILON);
}

}  // namespace
