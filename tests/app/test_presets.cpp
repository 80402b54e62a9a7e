// Presets: each validates and tells the story it claims, with numbers.
#include "common/presets.h"

#include "common/builtin_meshes.h"
#include "lq_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

using lqapp::Scheme;
using lqapp::SchemeSpec;

namespace {

const double kPi = 3.14159265358979323846;

lq_quatd about(double x, double y, double z, double deg)
{
    return lq_quatd_from_axis_angle(lq_vec3d{x, y, z}, deg / 180.0 * kPi);
}

const SchemeSpec kSlerp{Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ};
const SchemeSpec kEulerXyz{Scheme::EulerLerp, LQ_EULER_EXTRINSIC_XYZ};

// Largest angle between the scheme's orientation and `fixed` over the track.
double max_distance_from(const lqapp::Track& t, const SchemeSpec& s, lq_quatd fixed)
{
    double worst = 0;
    for (double time = t.start_time(); time <= t.end_time(); time += 0.01)
        worst = std::max(worst, lq::test::rotation_angle_between(lqapp::sample(t, s, time), fixed));
    return worst;
}

}  // namespace

TEST(Presets, NamesOrderAndLookup)
{
    const auto& all = lqapp::presets();
    ASSERT_EQ(all.size(), 5u);
    EXPECT_EQ(all[0].name, "book");
    std::set<std::string> names;
    for (const auto& p : all)
        names.insert(p.name);
    EXPECT_EQ(names, (std::set<std::string>{"book", "gimbal-lock", "flip180", "six-triples", "tour"}));
    EXPECT_EQ(&lqapp::preset("tour"), &all[4]);
    try {
        lqapp::preset("nope");
        ADD_FAILURE();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "unknown preset \"nope\" (known: book, gimbal-lock, flip180, six-triples, tour)");
    }
}

TEST(Presets, EachValidatesAndIsComplete)
{
    for (const auto& p : lqapp::presets()) {
        SCOPED_TRACE(p.name);
        EXPECT_EQ(p.track.validate(), "");
        EXPECT_FALSE(p.title.empty());
        EXPECT_FALSE(p.description.empty());
        EXPECT_TRUE(lqapp::is_builtin_mesh(p.mesh)) << p.mesh;
        ASSERT_GE(p.schemes.size(), 2u);
        for (const SchemeSpec& s : p.schemes) {
            const SchemeSpec back = lqapp::parse_scheme(lqapp::scheme_name(s));
            EXPECT_EQ(back.scheme, s.scheme);
            if (s.scheme == Scheme::EulerLerp) {
                EXPECT_EQ(back.convention, s.convention);
            }
        }
        // An authored triple and its quaternion agree.
        for (const auto& k : p.track.keys) {
            if (k.has_euler) {
                LQ_EXPECT_SAME_ROTATION(lq_quatd_from_euler(k.euler.data(), k.euler_convention), k.q, 1e-12);
            }
        }
    }
}

TEST(Presets, BookGoesHomeToFinishNearGimbalLock)
{
    const auto& p = lqapp::preset("book");
    EXPECT_EQ(p.mesh, "book");
    EXPECT_EQ(p.schemes.front().scheme, Scheme::Slerp);
    EXPECT_EQ(p.schemes.back().scheme, Scheme::EulerLerp);
    EXPECT_EQ(p.schemes.back().convention, LQ_EULER_EXTRINSIC_XYZ);
    LQ_EXPECT_SAME_ROTATION(p.track.keys.front().q, lq_quatd_identity(), 0.0);
    LQ_EXPECT_SAME_ROTATION(p.track.keys.back().q, about(0, 0, 1, 180), 1e-12);
    // The paper's general key (90, 60, 90) deg is one of the keys, and one
    // key is within 10 deg of the lock (beta = 90 deg).
    bool general = false, near_lock = false;
    for (const auto& k : p.track.keys) {
        general |= std::fabs(k.euler[0] - kPi / 2) < 1e-12 && std::fabs(k.euler[1] - kPi / 3) < 1e-12 &&
                   std::fabs(k.euler[2] - kPi / 2) < 1e-12;
        near_lock |= std::fabs(std::fabs(k.euler[1]) - kPi / 2) < 10 * kPi / 180;
    }
    EXPECT_TRUE(general);
    EXPECT_TRUE(near_lock);
}

TEST(Presets, GimbalLockEndsAtNinetyDegreesMiddleAngle)
{
    const auto& p = lqapp::preset("gimbal-lock");
    EXPECT_EQ(p.mesh, "gimbal");
    const auto& last = p.track.keys.back();
    EXPECT_EQ(last.euler[1], kPi / 2);
    // At the lock alpha and gamma cancel: the final orientation is 90 deg about y.
    LQ_EXPECT_SAME_ROTATION(last.q, about(0, 1, 0, 90), 1e-12);
}

TEST(Presets, Flip180IsAHalfTurn)
{
    const auto& p = lqapp::preset("flip180");
    const auto& k = p.track.keys;
    EXPECT_NEAR(lq::test::rotation_angle_between(k.front().q, k.back().q), kPi, 1e-12);
    // SLERP and Euler lerp really differ half-way.
    const double mid = (p.track.start_time() + p.track.end_time()) / 2;
    EXPECT_GT(lq::test::rotation_angle_between(lqapp::sample(p.track, kSlerp, mid),
                                               lqapp::sample(p.track, kEulerXyz, mid)),
              0.1);
}

TEST(Presets, SixTriplesAreOneOrientationSlerpStaysEulerWanders)
{
    const auto& p = lqapp::preset("six-triples");
    ASSERT_EQ(p.track.keys.size(), 6u);
    const lq_quatd z180 = about(0, 0, 1, 180);
    for (const auto& k : p.track.keys) {
        EXPECT_TRUE(k.has_euler);
        EXPECT_EQ(k.euler_convention, LQ_EULER_EXTRINSIC_XYZ);
        LQ_EXPECT_SAME_ROTATION(k.q, z180, 1e-12);
    }
    EXPECT_LT(max_distance_from(p.track, kSlerp, z180), 1e-12);
    EXPECT_GT(max_distance_from(p.track, kEulerXyz, z180), 1.0);
}

TEST(Presets, TourHasSixOrMoreKeysAndThreeSchemes)
{
    const auto& p = lqapp::preset("tour");
    EXPECT_GE(p.track.keys.size(), 6u);
    ASSERT_EQ(p.schemes.size(), 3u);
    EXPECT_EQ(p.schemes[0].scheme, Scheme::Squad);
    EXPECT_EQ(p.schemes[1].scheme, Scheme::Slerp);
    EXPECT_EQ(p.schemes[2].scheme, Scheme::EulerLerp);
    // Evenly spaced keys, so squad is C1 across them.
    for (std::size_t i = 1; i < p.track.keys.size(); ++i)
        EXPECT_EQ(p.track.keys[i].time - p.track.keys[i - 1].time, 1.0);
}
