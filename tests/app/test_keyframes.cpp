// Keyframe tracks: each scheme at and between keys against hand-checked
// values, squad's C1 continuity, Euler lerp of authored and derived
// triples, clamping, degenerate tracks and validate()'s messages.
#include "common/keyframes.h"

#include "lq_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using lqapp::Key;
using lqapp::Scheme;
using lqapp::SchemeSpec;
using lqapp::Track;
using lqapp::sample;

namespace {

const double kPi = 3.14159265358979323846;

double rad(double deg) { return deg / 180.0 * kPi; }

lq_quatd about(double x, double y, double z, double deg)
{
    return lq_quatd_from_axis_angle(lq_vec3d{x, y, z}, rad(deg));
}

Key key(double time, lq_quatd q)
{
    Key k;
    k.time = time;
    k.q = q;
    return k;
}

Key euler_key(double time, double a, double b, double c, lq_euler conv = LQ_EULER_EXTRINSIC_XYZ)
{
    Key k;
    k.time = time;
    k.has_euler = true;
    k.euler_convention = conv;
    k.euler = {rad(a), rad(b), rad(c)};
    k.q = lq_quatd_from_euler(k.euler.data(), conv);
    return k;
}

const SchemeSpec kSlerp{Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ};
const SchemeSpec kSquad{Scheme::Squad, LQ_EULER_EXTRINSIC_XYZ};
const SchemeSpec kNlerp{Scheme::Nlerp, LQ_EULER_EXTRINSIC_XYZ};
const SchemeSpec kEulerXyz{Scheme::EulerLerp, LQ_EULER_EXTRINSIC_XYZ};

double angle_between(lq_quatd a, lq_quatd b) { return lq::test::rotation_angle_between(a, b); }

Track tour_track()
{
    Track t;
    t.keys = {key(0, about(1, 0, 0, 0)),   key(1, about(1, 0, 0, 90)), key(2, about(0, 1, 1, 120)),
              key(3, about(1, -1, 0, 60)), key(4, about(0, 0, 1, 170)), key(5, about(1, 2, 3, 45))};
    return t;
}

}  // namespace

TEST(Keyframes, SchemesParseAndPrint)
{
    EXPECT_EQ(lqapp::parse_scheme("slerp").scheme, Scheme::Slerp);
    EXPECT_EQ(lqapp::parse_scheme("SQUAD").scheme, Scheme::Squad);
    EXPECT_EQ(lqapp::parse_scheme("nlerp").scheme, Scheme::Nlerp);
    const SchemeSpec e = lqapp::parse_scheme("euler:XYZ");
    EXPECT_EQ(e.scheme, Scheme::EulerLerp);
    EXPECT_EQ(e.convention, LQ_EULER_INTRINSIC_XYZ);
    EXPECT_EQ(lqapp::parse_scheme("Euler:zxz").convention, LQ_EULER_EXTRINSIC_ZXZ);
    EXPECT_EQ(lqapp::scheme_name(e), "euler:XYZ");
    EXPECT_EQ(lqapp::scheme_label(e), "Euler lerp (XYZ)");
    EXPECT_EQ(lqapp::scheme_label(kSlerp), "SLERP");
    EXPECT_EQ(lqapp::scheme_name(kSquad), "squad");
    for (int i = 0; i < LQ_EULER_COUNT; ++i) {
        const SchemeSpec s{Scheme::EulerLerp, static_cast<lq_euler>(i)};
        const SchemeSpec back = lqapp::parse_scheme(lqapp::scheme_name(s));
        EXPECT_EQ(back.scheme, Scheme::EulerLerp);
        EXPECT_EQ(back.convention, s.convention);
    }
    for (const SchemeSpec& s : {kSlerp, kSquad, kNlerp})
        EXPECT_EQ(lqapp::parse_scheme(lqapp::scheme_name(s)).scheme, s.scheme);
    EXPECT_THROW(lqapp::parse_scheme("lerp"), std::invalid_argument);
    EXPECT_THROW(lqapp::parse_scheme(""), std::invalid_argument);
    try {
        lqapp::parse_scheme("euler:xyy");
        ADD_FAILURE();
    } catch (const std::invalid_argument& ex) {
        EXPECT_NE(std::string(ex.what()).find("unknown Euler convention \"xyy\""), std::string::npos) << ex.what();
    }
}

TEST(Keyframes, AtAKeyEveryQuaternionSchemeGivesTheKey)
{
    const Track t = tour_track();
    for (const SchemeSpec& s : {kSlerp, kSquad, kNlerp, kEulerXyz})
        for (const Key& k : t.keys)
            EXPECT_LT(angle_between(sample(t, s, k.time), k.q), 1e-9)
                << lqapp::scheme_name(s) << " at t = " << k.time;
}

TEST(Keyframes, SlerpMidpointOfAHandCheckedPair)
{
    Track t;
    t.keys = {key(0, lq_quatd_identity()), key(2, about(0, 0, 1, 90))};
    // Half-way in time: 45 deg about z.
    LQ_EXPECT_SAME_ROTATION(sample(t, kSlerp, 1.0), about(0, 0, 1, 45), 1e-12);
    LQ_EXPECT_SAME_ROTATION(sample(t, kSlerp, 0.5), about(0, 0, 1, 22.5), 1e-12);
    LQ_EXPECT_SAME_ROTATION(sample(t, kNlerp, 1.0), about(0, 0, 1, 45), 1e-12);
    LQ_EXPECT_SAME_ROTATION(sample(t, kSquad, 1.0), about(0, 0, 1, 45), 1e-12);
    LQ_EXPECT_SAME_ROTATION(sample(t, kEulerXyz, 1.0), about(0, 0, 1, 45), 1e-12);
    // Nlerp is not constant speed: a quarter of the way it is the
    // normalised blend 0.75·1 + 0.25·q, which is not 22.5 deg.
    const lq_quatd q = about(0, 0, 1, 90);
    const lq_quatd blend = lq_quatd_normalize(lq_quatd_make(0.75 + 0.25 * q.w, 0, 0, 0.25 * q.z));
    LQ_EXPECT_SAME_ROTATION(sample(t, kNlerp, 0.5), blend, 1e-12);
    EXPECT_GT(std::fabs(angle_between(blend, about(0, 0, 1, 22.5))), 1e-4);
}

TEST(Keyframes, ShorterArcWithANegatedKey)
{
    Track t;
    t.keys = {key(0, lq_quatd_identity()), key(1, lq_quatd_neg(about(0, 0, 1, 90)))};
    for (const SchemeSpec& s : {kSlerp, kNlerp, kSquad})
        LQ_EXPECT_SAME_ROTATION(sample(t, s, 0.5), about(0, 0, 1, 45), 1e-12);
}

TEST(Keyframes, SquadPassesThroughKeysAndIsC1AtInteriorKeys)
{
    const Track t = tour_track();
    // Angular velocity as a finite difference on each side of a key: the
    // relative rotation over a step h, as a rotation vector divided by h.
    auto velocity = [&](double t0, double t1) {
        const lq_quatd a = sample(t, kSquad, t0), b = sample(t, kSquad, t1);
        const lq_vec3d r = lq_quatd_to_rotvec(lq_quatd_mul(b, lq_quatd_conj(a)));
        const double h = t1 - t0;
        return lq_vec3d{r.x / h, r.y / h, r.z / h};
    };
    const double h = 1e-5;
    for (std::size_t i = 1; i + 1 < t.keys.size(); ++i) {
        const double tk = t.keys[i].time;
        const lq_vec3d left = velocity(tk - h, tk), right = velocity(tk, tk + h);
        const double jump = std::hypot(left.x - right.x, left.y - right.y, left.z - right.z);
        const double speed = std::hypot(left.x, left.y, left.z);
        EXPECT_LT(jump, 1e-3 * std::max(1.0, speed)) << "key " << i << ": |w-| " << speed << " jump " << jump;
        // SLERP by contrast turns a corner there.
        const lq_quatd a = sample(t, kSlerp, tk - h), b = sample(t, kSlerp, tk), c = sample(t, kSlerp, tk + h);
        const lq_vec3d l = lq_quatd_to_rotvec(lq_quatd_mul(b, lq_quatd_conj(a)));
        const lq_vec3d r = lq_quatd_to_rotvec(lq_quatd_mul(c, lq_quatd_conj(b)));
        EXPECT_GT(std::hypot(l.x - r.x, l.y - r.y, l.z - r.z) / h, 0.1) << "slerp is smooth at key " << i;
    }
}

TEST(Keyframes, SquadIsFineWithAntipodalKeySigns)
{
    Track a = tour_track(), b = tour_track();
    for (std::size_t i = 1; i < b.keys.size(); i += 2)
        b.keys[i].q = lq_quatd_neg(b.keys[i].q);
    for (double time = 0; time <= 5; time += 0.125)
        LQ_EXPECT_SAME_ROTATION(sample(a, kSquad, time), sample(b, kSquad, time), 1e-12);
}

TEST(Keyframes, EulerLerpOfDerivedTriples)
{
    // Keys (0, 0, 0) and (0, 90, 0) deg in xyz given as quaternions only: at
    // t = 0.5 the lerped triple is (0, 45, 0): 45 deg about y.
    Track t;
    t.keys = {key(0, lq_quatd_identity()), key(1, about(0, 1, 0, 90))};
    LQ_EXPECT_SAME_ROTATION(sample(t, kEulerXyz, 0.5), about(0, 1, 0, 45), 1e-9);
    // The same keys authored as triples.
    Track authored;
    authored.keys = {euler_key(0, 0, 0, 0), euler_key(1, 0, 90, 0)};
    LQ_EXPECT_SAME_ROTATION(sample(authored, kEulerXyz, 0.5), about(0, 1, 0, 45), 1e-12);
    const auto e = lqapp::euler_keys(t, LQ_EULER_EXTRINSIC_XYZ);
    ASSERT_EQ(e.size(), 2u);
    EXPECT_NEAR(e[1][0], 0.0, 1e-12);
    EXPECT_NEAR(e[1][1], kPi / 2, 1e-12);
    EXPECT_NEAR(e[1][2], 0.0, 1e-12);
}

TEST(Keyframes, EulerLerpDiffersFromSlerpForAGeneralPair)
{
    // (0, 0, 0) to (90, 0, 90) deg xyz: the mid triple (45, 0, 45) is not
    // on the great arc (hand check: SLERP's midpoint is the half-angle
    // rotation about the pair's axis).
    Track t;
    t.keys = {euler_key(0, 0, 0, 0), euler_key(1, 90, 0, 90)};
    const lq_quatd mid_euler = sample(t, kEulerXyz, 0.5);
    const double half[3] = {rad(45), 0, rad(45)};
    LQ_EXPECT_SAME_ROTATION(mid_euler, lq_quatd_from_euler(half, LQ_EULER_EXTRINSIC_XYZ), 1e-12);
    EXPECT_GT(angle_between(mid_euler, sample(t, kSlerp, 0.5)), 0.01);
}

TEST(Keyframes, AuthoredTriplesAreUsedVerbatim)
{
    // 0 -> 360 deg about z: both keys are the identity, yet Euler lerp
    // spins through 180 deg at the midpoint; SLERP stays put.
    Track t;
    t.keys = {euler_key(0, 0, 0, 0), euler_key(1, 0, 0, 360)};
    LQ_EXPECT_SAME_ROTATION(sample(t, kEulerXyz, 0.5), about(0, 0, 1, 180), 1e-12);
    LQ_EXPECT_SAME_ROTATION(sample(t, kEulerXyz, 0.25), about(0, 0, 1, 90), 1e-12);
    LQ_EXPECT_SAME_ROTATION(sample(t, kSlerp, 0.5), lq_quatd_identity(), 1e-12);
    const auto e = lqapp::euler_keys(t, LQ_EULER_EXTRINSIC_XYZ);
    EXPECT_EQ(e[1][2], rad(360));
    // A triple authored in another convention is not used for this one:
    // the triple is derived from q instead (continuous with the previous).
    Track u;
    u.keys = {euler_key(0, 0, 0, 0), euler_key(1, 0, 0, 360, LQ_EULER_INTRINSIC_ZYX)};
    LQ_EXPECT_SAME_ROTATION(sample(u, kEulerXyz, 0.5), lq_quatd_identity(), 1e-12);
}

TEST(Keyframes, ClampingOutsideTheRange)
{
    const Track t = tour_track();
    for (const SchemeSpec& s : {kSlerp, kSquad, kNlerp, kEulerXyz}) {
        LQ_EXPECT_SAME_ROTATION(sample(t, s, -10), t.keys.front().q, 1e-12);
        LQ_EXPECT_SAME_ROTATION(sample(t, s, 1e9), t.keys.back().q, 1e-12);
        LQ_EXPECT_SAME_ROTATION(sample(t, s, std::numeric_limits<double>::infinity()), t.keys.back().q, 1e-12);
        LQ_EXPECT_SAME_ROTATION(sample(t, s, -std::numeric_limits<double>::infinity()), t.keys.front().q, 1e-12);
        // NaN time: the start of the track.
        LQ_EXPECT_SAME_ROTATION(sample(t, s, std::nan("")), t.keys.front().q, 1e-12);
    }
    EXPECT_EQ(t.start_time(), 0.0);
    EXPECT_EQ(t.end_time(), 5.0);
}

TEST(Keyframes, NoKeysAndOneKey)
{
    const Track none;
    EXPECT_EQ(none.start_time(), 0.0);
    EXPECT_EQ(none.end_time(), 0.0);
    const Track one{{key(3, about(1, 0, 0, 30))}};
    EXPECT_EQ(one.start_time(), 3.0);
    EXPECT_EQ(one.end_time(), 3.0);
    for (const SchemeSpec& s : {kSlerp, kSquad, kNlerp, kEulerXyz}) {
        LQ_EXPECT_QUAT_NEAR(sample(none, s, 0.5), lq_quatd_identity(), 0.0);
        LQ_EXPECT_SAME_ROTATION(sample(one, s, -1), about(1, 0, 0, 30), 1e-15);
        LQ_EXPECT_SAME_ROTATION(sample(one, s, 7), about(1, 0, 0, 30), 1e-15);
    }
    EXPECT_TRUE(lqapp::euler_keys(none, LQ_EULER_EXTRINSIC_XYZ).empty());
}

TEST(Keyframes, InvalidTracksDoNotCrash)
{
    // Equal times: sampling between them takes the later key.
    Track t;
    t.keys = {key(0, lq_quatd_identity()), key(1, about(0, 0, 1, 90)), key(1, about(1, 0, 0, 90))};
    EXPECT_NE(t.validate(), "");
    for (const SchemeSpec& s : {kSlerp, kSquad, kNlerp, kEulerXyz}) {
        const lq_quatd q = sample(t, s, 1);
        EXPECT_TRUE(std::isfinite(q.w) && std::isfinite(q.x));
    }
}

TEST(Keyframes, ValidateMessages)
{
    Track t;
    EXPECT_EQ(t.validate(), "a track needs at least 2 keys, this one has 0");
    t.keys = {key(0, lq_quatd_identity())};
    EXPECT_EQ(t.validate(), "a track needs at least 2 keys, this one has 1");
    t.keys = {key(0, lq_quatd_identity()), key(1, about(0, 0, 1, 90))};
    EXPECT_EQ(t.validate(), "");
    t.keys[1].time = 0;
    EXPECT_EQ(t.validate(), "key 1 at time 0 is not after key 0 at time 0");
    t.keys[1].time = -1;
    EXPECT_EQ(t.validate(), "key 1 at time -1 is not after key 0 at time 0");
    t.keys[1].time = std::nan("");
    EXPECT_EQ(t.validate(), "key 1 has a non-finite time");
    t.keys[1].time = 1;
    t.keys[1].q = lq_quatd_make(2, 0, 0, 0);
    EXPECT_EQ(t.validate(), "key 1 has a quaternion of length 2, not 1");
    t.keys[1].q = lq_quatd_make(0, 0, 0, 0);
    EXPECT_EQ(t.validate(), "key 1 has a quaternion of length 0, not 1");
    t.keys[1].q = lq_quatd_make(std::nan(""), 0, 0, 0);
    EXPECT_NE(t.validate(), "");
    t.keys[1] = euler_key(1, 0, 0, 90);
    EXPECT_EQ(t.validate(), "");
    t.keys[1].euler_convention = static_cast<lq_euler>(31);  // invalid, yet inside the enum's range (C++)
    EXPECT_EQ(t.validate(), "key 1 has an invalid Euler convention (31)");
    t.keys[1].euler_convention = LQ_EULER_EXTRINSIC_XYZ;
    t.keys[1].euler[2] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(t.validate(), "key 1 has a non-finite Euler angle");
}
