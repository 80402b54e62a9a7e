// The rotation paths: hand values, agreement, the centre.
#include "verify/rotate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using lqverify::RotationPath;

const RotationPath kPaths[] = {RotationPath::BatchDouble,      RotationPath::BatchFloat,
                               RotationPath::ScalarDouble,     RotationPath::ScalarFloat,
                               RotationPath::CoreMatrixDouble, RotationPath::CoreMatrixFloat,
                               RotationPath::Matrix};

TEST(Rotate, QuarterTurnAboutZAboutTheCentre)
{
    // 90° about z about (1, 1, 1): (2, 1, 1) → (1, 2, 1), (1, 1, 5) stays.
    const double h = std::sqrt(0.5);
    const lq_quatd q{h, 0, 0, h};
    const std::vector<float> p = {2, 1, 1, 1, 1, 5};
    for (RotationPath path : kPaths) {
        const auto r = lqverify::rotate_positions(p, {1, 1, 1}, q, path);
        ASSERT_EQ(r.size(), 6u);
        SCOPED_TRACE(lqverify::rotation_path_name(path));
        EXPECT_NEAR(r[0], 1, 1e-6);
        EXPECT_NEAR(r[1], 2, 1e-6);
        EXPECT_NEAR(r[2], 1, 1e-6);
        EXPECT_NEAR(r[3], 1, 1e-6);
        EXPECT_NEAR(r[4], 1, 1e-6);
        EXPECT_NEAR(r[5], 5, 1e-6);
    }
}

TEST(Rotate, PathsAgree)
{
    lq_quatd q = lq_quatd_normalize(lq_quatd{0.3, -0.5, 0.7, 0.1});
    std::vector<float> p;
    for (int i = 0; i < 301; ++i)  // not a multiple of any SIMD width
        p.push_back(float(std::sin(i * 0.37) * 3));
    const auto ref = lqverify::rotate_positions(p, {0.1, 0.2, 0.3}, q, RotationPath::ScalarDouble);
    for (RotationPath path : kPaths)
        EXPECT_LE(lqverify::max_abs_difference(ref, lqverify::rotate_positions(p, {0.1, 0.2, 0.3}, q, path)), 2e-6)
            << lqverify::rotation_path_name(path);
}

TEST(Rotate, BatchIsTheCoreMatrixPathBitForBit)
{
    const lq_quatd q = lq_quatd_normalize(lq_quatd{0.3, -0.5, 0.7, 0.1});
    std::vector<float> p;
    for (int i = 0; i < 301; ++i)
        p.push_back(float(std::cos(i * 0.41) * 2));
    const lq_vec3d c{0.1, 0.2, 0.3};
    EXPECT_EQ(lqverify::rotate_positions(p, c, q, RotationPath::BatchFloat),
              lqverify::rotate_positions(p, c, q, RotationPath::CoreMatrixFloat));
    EXPECT_EQ(lqverify::rotate_positions(p, c, q, RotationPath::BatchDouble),
              lqverify::rotate_positions(p, c, q, RotationPath::CoreMatrixDouble));
}

TEST(Rotate, IdentityMatrixAndEmptyInput)
{
    const std::vector<float> p = {1.5f, -2.25f, 3};
    const lq_mat3d id{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    EXPECT_EQ(lqverify::transform_positions(p, {0, 0, 0}, id), p);
    for (RotationPath path : kPaths)
        EXPECT_TRUE(lqverify::rotate_positions({}, {0, 0, 0}, lq_quatd{1, 0, 0, 0}, path).empty());
}

TEST(Rotate, MaxAbsDifference)
{
    EXPECT_EQ(lqverify::max_abs_difference({1, 2, 3}, {1, 2.5f, 3}), 0.5);
    EXPECT_TRUE(std::isinf(lqverify::max_abs_difference({1, 2, 3}, {1, 2})));
    EXPECT_TRUE(std::isinf(lqverify::max_abs_difference({NAN}, {1})));
}

}  // namespace
