// Inputs at the edges of the floating-point range, each one a case the
// fuzzer (tests/fuzz) found outside a documented contract before the fix:
// hand-checked expected values, float and double.
#include <libquat/libquat.h>

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(ExtremeInputs, LogOfMinusOneWithSubnormalVectorPart) {
    // q = (−1, v) with |v| subnormal: the rotation by almost 2π. The log
    // is π v/|v| (the long way round), not inf/NaN from π/|v|.
    const double tiny = std::ldexp(1.0, -1070);
    const lq_quatd l = lq_quatd_log({-1.0, 184 * tiny, 0.0, 2 * tiny});
    const double vn = std::hypot(184.0, 2.0);
    EXPECT_DOUBLE_EQ(l.w, 0.0);
    EXPECT_NEAR(l.x, kPi * 184.0 / vn, 4e-16);
    EXPECT_EQ(l.y, 0.0);
    EXPECT_NEAR(l.z, kPi * 2.0 / vn, 4e-16);
    EXPECT_LE(std::sqrt(l.x * l.x + l.z * l.z), kPi * (1 + 4 * DBL_EPSILON));

    const float tf = std::ldexp(1.0f, -140);
    const lq_quatf lf = lq_quatf_log({-1.0f, 0.0f, 3 * tf, 0.0f});
    EXPECT_FLOAT_EQ(lf.y, static_cast<float>(kPi));
    EXPECT_EQ(lf.x, 0.0f);
    EXPECT_EQ(lf.z, 0.0f);
}

TEST(ExtremeInputs, LogOfSubnormalQuaternion) {
    // All of q subnormal, w <= |v|: the angle is atan2(|v|, w), finite.
    const float t = std::ldexp(1.0f, -140);
    const lq_quatf l = lq_quatf_log({t, 0.0f, 0.0f, 2 * t});
    EXPECT_NEAR(l.z, std::atan2(2.0, 1.0), 1e-6);
    EXPECT_TRUE(std::isinf(l.w) || l.w < -90.0f);  // ln|q| of a subnormal
}

TEST(ExtremeInputs, MatrixToQuatWithHugeEntriesIsUnit) {
    // Not a rotation: the result is some nearby rotation, but unit and
    // finite rather than NaN from an overflowing trace.
    lq_mat3f m;
    for (auto& row : m.m)
        for (auto& e : row) e = 3.0e38f;
    m.m[0][0] = 3.7e19f;
    const lq_quatf q = lq_mat3f_to_quat(m);
    EXPECT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1.0, 4e-7);
    EXPECT_GE(q.w, 0.0f);

    // A rotation scaled by 1e308 still gives the rotation's quaternion
    // through the orthonormalising conversion (its sums would overflow).
    const lq_quatd r = lq_quatd_from_axis_angle({0, 0, 1}, 0.5);
    lq_mat3d big = lq_quatd_to_mat3(r);
    for (auto& row : big.m)
        for (auto& e : row) e *= 1e308;
    const lq_quatd p = lq_mat3d_to_quat_orthonormalize(big);
    EXPECT_NEAR(p.w, r.w, 1e-15);
    EXPECT_NEAR(p.z, r.z, 1e-15);
}

TEST(ExtremeInputs, MatrixToQuatKeepsRotationBits) {
    // The rescaling only applies beyond |entry| 4: rotations are untouched.
    const lq_quatf q = lq_quatf_from_axis_angle({1, 2, 3}, 2.5f);
    const lq_mat3f m = lq_quatf_to_mat3(q);
    lq_mat3f scaled = m;
    for (auto& row : scaled.m)
        for (auto& e : row) e *= 4.0f;  // at the threshold: not rescaled
    const lq_quatf a = lq_mat3f_to_quat(m);
    EXPECT_NEAR(std::fabs(a.w * q.w + a.x * q.x + a.y * q.y + a.z * q.z), 1.0, 1e-6);
    const lq_quatf b = lq_mat3f_to_quat(scaled);
    EXPECT_TRUE(std::isfinite(b.w));
}

TEST(ExtremeInputs, EulerOfQuaternionWhoseNormOverflows) {
    // Components near FLT_MAX: |q| overflows, yet the rotation is that of
    // q/|q|. The xzy triple of (−0.778, −0.444, 0, −0.444) has a finite,
    // non-locked answer equal to that of the scaled-down quaternion.
    const lq_quatf huge = {-0x1.bffe54p+127f, -0x1.0002p+127f, 0.0f, -0x1p+127f};
    const lq_quatf small = {-0x1.bffe54p+0f, -0x1.0002p+0f, 0.0f, -0x1p+0f};
    float a[3], b[3];
    int la = -1, lb = -1;
    ASSERT_EQ(lq_quatf_to_euler(huge, LQ_EULER_EXTRINSIC_XZY, a, &la), LQ_OK);
    ASSERT_EQ(lq_quatf_to_euler(small, LQ_EULER_EXTRINSIC_XZY, b, &lb), LQ_OK);
    EXPECT_EQ(la, lb);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 2e-6f) << i;
}

TEST(ExtremeInputs, SlerpEndpointsIgnoreTheOtherInput) {
    // t = 0 and t = 1 return that endpoint whatever the other holds.
    const lq_quatf nan = {1.0f, NAN, 0.0f, 0.0f};
    const lq_quatf b = {0.0f, 1.0f, 0.0f, 0.0f};
    const lq_quatf r1 = lq_quatf_slerp(nan, b, 1.0f);
    EXPECT_EQ(r1.w, 0.0f);
    EXPECT_EQ(r1.x, 1.0f);
    const lq_quatf r0 = lq_quatf_slerp(b, nan, 0.0f);
    EXPECT_EQ(r0.x, 1.0f);
    // In between, NaN propagates.
    EXPECT_TRUE(std::isnan(lq_quatf_slerp(nan, b, 0.5f).w));
    EXPECT_TRUE(std::isnan(lq_quatf_slerp(b, b, NAN).w));
    // Huge finite t: the phase (t − ½)·Ω overflows (Ω = π/2 here),
    // documented NaN; a smaller huge t is still unit.
    const lq_quatf c = {0.0f, 1.0f, 0.0f, 0.0f};
    EXPECT_TRUE(std::isnan(lq_quatf_slerp({1, 0, 0, 0}, c, -3e38f).w));
    const lq_quatf d = lq_quatf_slerp({1, 0, 0, 0}, c, -1e37f);
    EXPECT_NEAR(std::sqrt(d.w * d.w + d.x * d.x + d.y * d.y + d.z * d.z), 1.0, 1e-6);
    // nlerp shares the endpoint rule.
    const lq_quatf n1 = lq_quatf_nlerp(nan, b, 1.0f);
    EXPECT_EQ(n1.x, 1.0f);
}

TEST(ExtremeInputs, ExpAndRotvecBeyondTheRange) {
    // Finite components whose length overflows: the angle is not
    // representable, NaN as documented (not a silently wrong rotation).
    const lq_quatf e = lq_quatf_exp({0.0f, 3e38f, 3e38f, 3e38f});
    EXPECT_TRUE(std::isnan(e.w) || std::isnan(e.x));
    const lq_quatf r = lq_quatf_from_rotvec({3e38f, 3e38f, 3e38f});
    EXPECT_TRUE(std::isnan(r.w) || std::isnan(r.x));
    // Just inside the range they are still unit.
    const lq_quatf ok = lq_quatf_from_rotvec({1e38f, 1e38f, 1e38f});
    EXPECT_NEAR(std::sqrt(ok.w * ok.w + ok.x * ok.x + ok.y * ok.y + ok.z * ok.z), 1.0, 1e-6);
}

}  // namespace
