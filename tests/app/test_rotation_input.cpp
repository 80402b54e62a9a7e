// Typed rotations: every form of the grammar, units, bare lists, each error
// with its message, and format_rotation read back bit for bit.
#include "common/rotation_input.h"

#include "lq_test.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstring>
#include <string>

using lqapp::parse_angle;
using lqapp::parse_rotation;
using lqapp::RotationSyntaxError;

namespace {

const double kPi = 3.14159265358979323846;
const double kS = std::sqrt(0.5);

// Expects parse_rotation(text) to throw a RotationSyntaxError naming the
// text and containing `fragment`.
void expect_error(const std::string& text, const std::string& fragment)
{
    try {
        const lq_quatd q = parse_rotation(text);
        ADD_FAILURE() << "\"" << text << "\" parsed as " << lq::test::to_string(q);
    } catch (const RotationSyntaxError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("\"" + text + "\""), std::string::npos) << msg;
        EXPECT_NE(msg.find(fragment), std::string::npos) << "\"" << msg << "\" lacks \"" << fragment << "\"";
    }
}

bool bits_equal(lq_quatd a, lq_quatd b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(RotationInput, Quaternion)
{
    LQ_EXPECT_QUAT_NEAR(parse_rotation("quat:1,0,0,0"), lq_quatd_make(1, 0, 0, 0), 0.0);
    // Normalised, w >= 0, (w, x, y, z) order.
    LQ_EXPECT_QUAT_NEAR(parse_rotation("quat: -2, 0, 0, 2"), lq_quatd_make(kS, 0, 0, -kS), 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("QUAT:0,0,0,-3"), lq_quatd_make(0, 0, 0, 1), 0.0);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("quat:+1e0,0,0,0"), lq_quatd_make(1, 0, 0, 0), 0.0);
}

TEST(RotationInput, AxisAngleWithUnits)
{
    const lq_quatd z90 = lq_quatd_make(kS, 0, 0, kS);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("axis:0,0,1,90deg"), z90, 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("axis: 0, 0, 5, 90 deg"), z90, 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("axis:0,0,1,90\xC2\xB0"), z90, 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("axis:0,0,1,1.5707963267948966"), z90, 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("axis:0,0,1,1.5707963267948966rad"), z90, 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("Axis:0,0,1,90DEG"), z90, 1e-15);
    // 270 deg about z is -90 deg about z: w >= 0 gives (cos45, 0, 0, -sin45).
    LQ_EXPECT_QUAT_NEAR(parse_rotation("axis:0,0,1,270deg"), lq_quatd_make(kS, 0, 0, -kS), 1e-15);
}

TEST(RotationInput, RotationVector)
{
    LQ_EXPECT_QUAT_NEAR(parse_rotation("rotvec:3.141592653589793,0,0"), lq_quatd_make(0, 1, 0, 0), 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("rotvec:0,90deg,0"), lq_quatd_make(kS, 0, kS, 0), 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("rotvec:0,0,0"), lq_quatd_make(1, 0, 0, 0), 0.0);
}

TEST(RotationInput, EulerAngles)
{
    // Extrinsic xyz (90, 0, 0) is 90 deg about x.
    LQ_EXPECT_QUAT_NEAR(parse_rotation("euler:xyz:90deg,0,0"), lq_quatd_make(kS, kS, 0, 0), 1e-15);
    // Extrinsic xyz (90 about x, then 90 about world z) vs intrinsic XYZ
    // (90 about x, then 90 about the new z = old -y): hand-multiplied.
    const lq_quatd qx = lq_quatd_make(kS, kS, 0, 0), qz = lq_quatd_make(kS, 0, 0, kS);
    LQ_EXPECT_SAME_ROTATION(parse_rotation("euler:xyz:90deg,0,90deg"), lq_quatd_mul(qz, qx), 1e-15);
    LQ_EXPECT_SAME_ROTATION(parse_rotation("euler:XYZ:90deg,0,90deg"), lq_quatd_mul(qx, qz), 1e-15);
    LQ_EXPECT_SAME_ROTATION(parse_rotation("euler : ZYX : 0.5, 0.25 rad, 10deg"),
                            lq_quatd_mul(lq_quatd_mul(lq_quatd_make(std::cos(0.25), 0, 0, std::sin(0.25)),
                                                      lq_quatd_make(std::cos(0.125), 0, std::sin(0.125), 0)),
                                         lq_quatd_make(std::cos(kPi / 36), std::sin(kPi / 36), 0, 0)),
                            1e-14);
}

TEST(RotationInput, MatrixAndIdentity)
{
    // 90 deg about z, row-major: columns are the images of x, y, z.
    LQ_EXPECT_QUAT_NEAR(parse_rotation("matrix:0,-1,0, 1,0,0, 0,0,1"), lq_quatd_make(kS, 0, 0, kS), 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("identity"), lq_quatd_make(1, 0, 0, 0), 0.0);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("  Identity  "), lq_quatd_make(1, 0, 0, 0), 0.0);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("identity:"), lq_quatd_make(1, 0, 0, 0), 0.0);
    // Within 1e-6 of orthonormal: accepted, orthonormalised.
    const lq_quatd q = parse_rotation("matrix:1,0,0, 0,1,0.0000004, 0,0,1");
    EXPECT_NEAR(lq_quatd_norm(q), 1.0, 1e-15);
}

TEST(RotationInput, BareLists)
{
    LQ_EXPECT_QUAT_NEAR(parse_rotation("0,0,0,2"), lq_quatd_make(0, 0, 0, 1), 0.0);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("0, 90deg, 0"), lq_quatd_make(kS, 0, kS, 0), 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("1,0,0,0,-1,0,0,0,-1"), lq_quatd_make(0, 1, 0, 0), 1e-15);
    LQ_EXPECT_QUAT_NEAR(parse_rotation("-1,0,0,0"), lq_quatd_make(1, 0, 0, 0), 0.0);
    LQ_EXPECT_QUAT_NEAR(parse_rotation(".5,.5,.5,.5"), lq_quatd_make(0.5, 0.5, 0.5, 0.5), 0.0);
}

TEST(RotationInput, Errors)
{
    expect_error("", "empty");
    expect_error("   ", "empty");
    expect_error("spin:1,2,3", "unknown keyword \"spin\"");
    expect_error("hello", "unknown form");
    expect_error("quat:1,0,0", "quat: takes 4 numbers, not 3");
    expect_error("quat:1,0,0,0,0", "quat: takes 4 numbers, not 5");
    expect_error("quat:0,0,0,0", "zero quaternion");
    expect_error("quat:1,x,0,0", "\"x\" is not a number");
    expect_error("quat:1,,0,0", "a number is missing");
    expect_error("quat:1,0,0,nan", "\"nan\" is not a finite number");
    expect_error("quat:1,0,0,inf", "\"inf\" is not a finite number");
    expect_error("quat:1e999,0,0,0", "not a finite number");
    expect_error("quat:1,0,0,90deg", "\"90deg\" is not a number");
    expect_error("quat:1,0,0,0.5.5", "not a number");
    expect_error("quat:1,0,0,1,5", "takes 4");  // a decimal comma is not a decimal point
    expect_error("axis:0,0,0,1", "axis is zero");
    expect_error("axis:0,0,1", "axis: takes 4 numbers");
    expect_error("axis:0,0,1deg,1", "\"1deg\" is not a number");
    expect_error("axis:0,0,1,90grad", "not a number");
    expect_error("rotvec:1,2", "rotvec: takes 3 numbers, not 2");
    expect_error("euler:xyz:1,2", "euler: takes 3 numbers, not 2");
    expect_error("euler:xyz", "needs a convention and three angles");
    expect_error("euler:xyy:1,2,3", "unknown Euler convention \"xyy\"");
    expect_error("euler:Xyz:1,2,3", "unknown Euler convention \"Xyz\"");
    expect_error("euler:abc:1,2,3", "xyz");  // lists the valid names
    expect_error("matrix:1,0,0,0,1,0,0,0", "matrix: takes 9 numbers, not 8");
    expect_error("identity:1", "identity takes no numbers");
    expect_error("1,2", "a bare list needs 4 (quaternion), 3 (rotation vector) or 9 (matrix) numbers, not 2");
    expect_error("1,2,3,4,5", "not 5");
}

TEST(RotationInput, MatrixThatIsNotARotation)
{
    // A reflection: orthonormal, det -1.
    expect_error("matrix:-1,0,0, 0,1,0, 0,0,1", "det = -1");
    // Scaled by 2: orthonormality error 3, det 8.
    expect_error("matrix:2,0,0, 0,2,0, 0,0,2", "max |M^T M - I| = 3");
    expect_error("matrix:2,0,0, 0,2,0, 0,0,2", "det = 8");
    // Sheared: M^T M has 0.5 off the diagonal.
    expect_error("matrix:1,0.5,0, 0,1,0, 0,0,1", "max |M^T M - I| = 0.5");
    expect_error("matrix:0,0,0, 0,0,0, 0,0,0", "not a rotation");
    // Just beyond the tolerance.
    expect_error("matrix:1,0,0, 0,1,0.00001, 0,0,1", "not a rotation");
}

TEST(RotationInput, ParseAngle)
{
    EXPECT_EQ(parse_angle("90deg"), kPi / 2);
    EXPECT_EQ(parse_angle(" 180 deg "), kPi);
    EXPECT_EQ(parse_angle("-45\xC2\xB0"), -kPi / 4);
    EXPECT_EQ(parse_angle("2rad"), 2.0);
    EXPECT_EQ(parse_angle("2"), 2.0);
    EXPECT_EQ(parse_angle("1e-3"), 1e-3);
    EXPECT_THROW(parse_angle("deg"), RotationSyntaxError);
    EXPECT_THROW(parse_angle(""), RotationSyntaxError);
    EXPECT_THROW(parse_angle("90 degrees"), RotationSyntaxError);
    EXPECT_THROW(parse_angle("nan deg"), RotationSyntaxError);
}

TEST(RotationInput, ParseEulerConvention)
{
    EXPECT_EQ(lqapp::parse_euler_convention("xyz"), LQ_EULER_EXTRINSIC_XYZ);
    EXPECT_EQ(lqapp::parse_euler_convention("ZYX"), LQ_EULER_INTRINSIC_ZYX);
    EXPECT_EQ(lqapp::parse_euler_convention("zxz"), LQ_EULER_EXTRINSIC_ZXZ);
    for (int i = 0; i < LQ_EULER_COUNT; ++i) {
        const auto conv = static_cast<lq_euler>(i);
        EXPECT_EQ(lqapp::parse_euler_convention(lq_euler_name(conv)), conv);
    }
    try {
        lqapp::parse_euler_convention("xyzz");
        ADD_FAILURE();
    } catch (const RotationSyntaxError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("\"xyzz\""), std::string::npos);
        EXPECT_NE(msg.find("ZYZ"), std::string::npos) << msg;
    }
    EXPECT_THROW(lqapp::parse_euler_convention(""), RotationSyntaxError);
}

TEST(RotationInput, FormatRoundTripsBitForBit)
{
    LQ_SEED_TRACE();
    auto g = lq::test::rng(7);
    for (int i = 0; i < 2000 * lq::test::iters(); ++i) {
        lq_quatd q = lq::test::random_unit_quatd(g);
        if (q.w < 0)
            q = lq_quatd_neg(q);
        const std::string text = lqapp::format_rotation(q);
        const lq_quatd back = parse_rotation(text);
        ASSERT_TRUE(bits_equal(back, q)) << text << " read back as " << lq::test::to_string(back);
        // What parse_rotation returns reads back unchanged too.
        const lq_quatd parsed = parse_rotation("axis:" + std::to_string(i % 7 - 3) + ",1,2," + std::to_string(i) + "deg");
        ASSERT_TRUE(bits_equal(parse_rotation(lqapp::format_rotation(parsed)), parsed));
    }
    EXPECT_EQ(lqapp::format_rotation(lq_quatd_make(1, 0, 0, 0)), "quat:1,0,0,0");
    EXPECT_EQ(lqapp::format_rotation(lq_quatd_make(0.5, -0.5, 0.5, -0.5)), "quat:0.5,-0.5,0.5,-0.5");
}

TEST(RotationInput, IndependentOfTheCLocale)
{
    // A German locale would make strtod and printf use ',' for the point.
    const char* set = std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
    const lq_quatd q = parse_rotation("quat:0.5,0.5,0.5,0.5");
    EXPECT_EQ(q.w, 0.5);
    EXPECT_EQ(lqapp::format_rotation(q), "quat:0.5,0.5,0.5,0.5");
    std::setlocale(LC_NUMERIC, "C");
    if (!set)
        GTEST_SKIP() << "de_DE.UTF-8 is not installed; checked in the C locale only";
}
