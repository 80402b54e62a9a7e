// The viewer's pure helpers behind the widgets (no window is created):
// gimbal pose, plot curves, scheme list, readout text, keyframe edits,
// quat-verify output parsing and export frame times.
#include "export_run.h"
#include "gimbal_view.h"
#include "keyframe_editor.h"
#include "plots.h"
#include "readouts.h"
#include "verify_runner.h"

#include "common/presets.h"
#include "common/rotation_input.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_between(lq_quatd a, lq_quatd b)
{
    return lq_quatd_angular_distance(a, b);
}

quatviewer::SceneModel default_scene()
{
    return quatviewer::scene_from_preset(lqapp::presets().front());
}

}  // namespace

TEST(Gimbal, ArrowIsTheEulerRotationInEveryConvention)
{
    const std::array<double, 3> e{0.3, -0.7, 1.1};
    for (int c = 0; c < LQ_EULER_COUNT; ++c) {
        const auto conv = static_cast<lq_euler>(c);
        const quatviewer::GimbalPose pose = quatviewer::gimbal_pose(e, conv, 1e-3);
        EXPECT_LT(angle_between(pose.part[3], lq_quatd_from_euler(e.data(), conv)), 1e-12) << lq_euler_name(conv);
        EXPECT_FALSE(pose.locked) << lq_euler_name(conv);
    }
}

TEST(Gimbal, LockWhenTheMiddleAngleIsSingular)
{
    // Tait–Bryan: middle angle ±90°; proper Euler: 0 or 180°.
    const quatviewer::GimbalPose tb = quatviewer::gimbal_pose({0.4, kPi / 2, -0.2}, LQ_EULER_INTRINSIC_XYZ, 1e-6);
    EXPECT_TRUE(tb.locked);
    EXPECT_NEAR(tb.pivot_angle_rad, 0, 1e-7);
    const quatviewer::GimbalPose ext = quatviewer::gimbal_pose({0.4, -kPi / 2, -0.2}, LQ_EULER_EXTRINSIC_ZYX, 1e-6);
    EXPECT_TRUE(ext.locked);
    const quatviewer::GimbalPose proper = quatviewer::gimbal_pose({0.4, 0, 0.9}, LQ_EULER_INTRINSIC_ZXZ, 1e-6);
    EXPECT_TRUE(proper.locked);
    // The home pose of XYZ: inner pivot z is perpendicular to outer pivot x.
    const quatviewer::GimbalPose home = quatviewer::gimbal_pose({0, 0, 0}, LQ_EULER_INTRINSIC_XYZ, 1e-6);
    EXPECT_FALSE(home.locked);
    EXPECT_NEAR(home.pivot_angle_rad, kPi / 2, 1e-12);
    // 5° from the lock is outside a 1° band and inside a 10° band.
    const double near = kPi / 2 - 5 * kPi / 180;
    EXPECT_FALSE(quatviewer::gimbal_pose({0, near, 0}, LQ_EULER_INTRINSIC_XYZ, kPi / 180).locked);
    EXPECT_TRUE(quatviewer::gimbal_pose({0, near, 0}, LQ_EULER_INTRINSIC_XYZ, 10 * kPi / 180).locked);
    // An invalid convention gives identity parts, no lock, no crash.
    const quatviewer::GimbalPose bad = quatviewer::gimbal_pose({1, 2, 3}, static_cast<lq_euler>(31), 1e-3);
    EXPECT_FALSE(bad.locked);
    EXPECT_EQ(bad.part[3].w, 0);  // value-initialised: not a rotation, never drawn as one
}

TEST(Gimbal, LerpedEulerMatchesTheEulerLerpScheme)
{
    const quatviewer::SceneModel m = default_scene();
    const lqapp::SchemeSpec euler = m.schemes[1];
    ASSERT_EQ(euler.scheme, lqapp::Scheme::EulerLerp);
    for (int i = -1; i <= 21; ++i) {
        const double t = m.start_time() + m.duration() * i / 20.0;
        const auto e = quatviewer::lerped_euler(m.track, euler.convention, t);
        const lq_quatd q = lq_quatd_from_euler(e.data(), euler.convention);
        EXPECT_LT(angle_between(q, lqapp::sample(m.track, euler, t)), 1e-9) << t;
    }
    EXPECT_EQ(quatviewer::lerped_euler(lqapp::Track{}, LQ_EULER_EXTRINSIC_XYZ, 1.0), (std::array<double, 3>{0, 0, 0}));
}

TEST(Plots, CurvesOfTheDefaultScene)
{
    const quatviewer::SceneModel m = default_scene();
    const quatviewer::PlotCurves c = quatviewer::compute_curves(m, 301);
    ASSERT_EQ(c.time.size(), 301u);
    ASSERT_EQ(c.speed.size(), 2u);
    ASSERT_EQ(c.separation.size(), 301u);
    // 301 samples over 4.5 s put a sample on every key (every 100th).
    for (std::size_t i : {0u, 100u, 200u, 300u}) EXPECT_LT(c.separation[i], 1e-6) << i;
    EXPECT_GT(*std::max_element(c.separation.begin(), c.separation.end()), 3.0);
    // SLERP turns at constant speed within a segment: the key-to-key angle
    // over the segment's duration.
    const double seg = angle_between(m.track.keys[0].q, m.track.keys[1].q) * 180 / kPi /
                       (m.track.keys[1].time - m.track.keys[0].time);
    for (std::size_t i = 5; i < 95; ++i) EXPECT_NEAR(c.speed[0][i], seg, 1e-6 * seg) << i;
    // One view: no separation curve; fewer than 2 samples are raised to 2.
    quatviewer::SceneModel one = m;
    one.schemes.resize(1);
    const auto c1 = quatviewer::compute_curves(one, 0);
    EXPECT_EQ(c1.time.size(), 2u);
    EXPECT_TRUE(c1.separation.empty());
}

TEST(Readouts, SchemeListHasAll27AndRoundTrips)
{
    const auto all = quatviewer::selectable_schemes();
    ASSERT_EQ(all.size(), 27u);
    for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(quatviewer::scheme_index(all[i]), static_cast<int>(i));
    EXPECT_EQ(quatviewer::scheme_index({lqapp::Scheme::EulerLerp, static_cast<lq_euler>(30)}), -1);
}

TEST(Readouts, TextShowsEveryForm)
{
    const double h = std::sqrt(0.5);
    const QString s = quatviewer::orientation_text({h, 0, 0, h}, LQ_EULER_INTRINSIC_XYZ);
    EXPECT_TRUE(s.contains("w +0.70711")) << s.toStdString();
    EXPECT_TRUE(s.contains("+90.000°")) << s.toStdString();      // Euler z and the axis angle
    EXPECT_TRUE(s.contains("angle 90.000°")) << s.toStdString();
    EXPECT_TRUE(s.contains("[+0.0000 -1.0000 +0.0000]")) << s.toStdString();  // first matrix row
    const QString lock = quatviewer::orientation_text(lq_quatd_from_axis_angle({0, 1, 0}, kPi / 2), LQ_EULER_INTRINSIC_XYZ);
    EXPECT_TRUE(lock.contains("gimbal lock")) << lock.toStdString();
    // The zero quaternion is shown, not crashed on.
    EXPECT_FALSE(quatviewer::orientation_text({0, 0, 0, 0}, LQ_EULER_INTRINSIC_XYZ).isEmpty());
}

TEST(KeyframeEdits, AddRemoveMoveAndRetime)
{
    lqapp::Track t = lqapp::presets().front().track;
    const std::size_t n = t.keys.size();
    ASSERT_EQ(quatviewer::add_key_after(t, 0), "");
    ASSERT_EQ(t.keys.size(), n + 1);
    EXPECT_EQ(t.keys[1].time, 0.75);
    EXPECT_LT(angle_between(t.keys[1].q, lq_quatd_slerp(t.keys[0].q, t.keys[2].q, 0.5)), 1e-12);
    EXPECT_EQ(t.validate(), "");
    ASSERT_EQ(quatviewer::add_key_after(t, t.keys.size() - 1), "");
    EXPECT_EQ(t.keys.back().time, t.keys[t.keys.size() - 2].time + 1.0);
    EXPECT_EQ(t.validate(), "");

    const lq_quatd q1 = t.keys[1].q, q2 = t.keys[2].q;
    const double t1 = t.keys[1].time, t2 = t.keys[2].time;
    ASSERT_EQ(quatviewer::move_key(t, 1, +1), "");
    EXPECT_EQ(t.keys[1].q.x, q2.x);
    EXPECT_EQ(t.keys[2].q.x, q1.x);
    EXPECT_EQ(t.keys[1].time, t1);  // times stay in order
    EXPECT_EQ(t.keys[2].time, t2);
    EXPECT_NE(quatviewer::move_key(t, 0, -1), "");
    EXPECT_NE(quatviewer::move_key(t, t.keys.size() - 1, +1), "");

    EXPECT_NE(quatviewer::set_key_time(t, 1, t.keys[0].time), "");
    EXPECT_NE(quatviewer::set_key_time(t, 1, t.keys[2].time), "");
    EXPECT_NE(quatviewer::set_key_time(t, 1, std::nan("")), "");
    EXPECT_EQ(quatviewer::set_key_time(t, 1, 0.5 * (t.keys[0].time + t.keys[2].time)), "");
    EXPECT_EQ(t.validate(), "");

    ASSERT_EQ(quatviewer::remove_key(t, 1), "");
    while (t.keys.size() > 2) ASSERT_EQ(quatviewer::remove_key(t, 0), "");
    EXPECT_NE(quatviewer::remove_key(t, 0), "") << "a track keeps two keys";
    EXPECT_NE(quatviewer::remove_key(t, 7), "");
    EXPECT_NE(quatviewer::add_key_after(t, 7), "");
    EXPECT_EQ(t.validate(), "");
}

TEST(Verify, ArgumentsFollowTheCli)
{
    const double h = std::sqrt(0.5);
    const QStringList a = quatviewer::verify_arguments("book", {1, 0, 0, 0}, {h, 0, 0, h}, "imgs");
    ASSERT_EQ(a.size(), 9);
    EXPECT_EQ(a[0], "--mesh");
    EXPECT_EQ(a[1], "book");
    EXPECT_EQ(a[2], "--a");
    EXPECT_TRUE(a[3].startsWith("quat:1,0,0,0") || a[3].startsWith("quat:1,")) << a[3].toStdString();
    EXPECT_EQ(a[4], "--b");
    const lq_quatd back = lqapp::parse_rotation(a[5].toStdString());
    EXPECT_EQ(back.w, h);
    EXPECT_EQ(back.z, h);
    EXPECT_EQ(a[6], "--json");
    EXPECT_EQ(a[7], "--images");
    EXPECT_EQ(a[8], "imgs");
}

TEST(Verify, OutputIsParsedAndCrossChecked)
{
    const QByteArray equal = R"({"verdict": "equal", "comparisons": [{"name": "a-b", "images": {"a": "a.png", "b": "b.png", "diff": "d.png"}}]})";
    auto o = quatviewer::parse_verify_output("now", 0, equal, "");
    EXPECT_EQ(o.verdict, "equal");
    EXPECT_EQ(o.diff_png, "d.png");
    EXPECT_TRUE(o.ran);
    const QByteArray diff = R"({"verdict": "different", "comparisons": []})";
    EXPECT_EQ(quatviewer::parse_verify_output("now", 1, diff, "").verdict, "different");
    // Exit code and verdict disagree: not trusted.
    o = quatviewer::parse_verify_output("now", 0, diff, "");
    EXPECT_EQ(o.verdict, "");
    EXPECT_TRUE(o.report.contains("do not agree"));
    // An error run (exit 2, message on stderr, no JSON).
    o = quatviewer::parse_verify_output("now", 2, "", "quat-verify: --mesh: no such file");
    EXPECT_EQ(o.verdict, "");
    EXPECT_TRUE(o.report.contains("no such file"));
    EXPECT_EQ(quatviewer::parse_verify_output("now", 0, "[1,2]", "").verdict, "");
}

TEST(Verify, FindsNothingInAnEmptyPlace)
{
    // A folder with no quat-verify and a PATH without one.
    const QByteArray old = qgetenv("PATH");
    qputenv("PATH", "");
    EXPECT_EQ(quatviewer::find_quat_verify("/nonexistent-folder-for-test"), "");
    qputenv("PATH", old);
}

TEST(Export, FrameTimes)
{
    const auto t = quatviewer::frame_times(1.0, 1.0, 4);
    ASSERT_EQ(t.size(), 5u);
    EXPECT_EQ(t.front(), 1.0);
    EXPECT_EQ(t.back(), 2.0);
    EXPECT_EQ(quatviewer::frame_times(0, 0.3, 10).size(), 4u);  // 0, 0.1, 0.2, 0.3 (rounding-safe)
    EXPECT_EQ(quatviewer::frame_times(0, 0, 30).size(), 1u);
    EXPECT_TRUE(quatviewer::frame_times(0, 1, 0).empty());
    EXPECT_TRUE(quatviewer::frame_times(0, -1, 30).empty());
    EXPECT_TRUE(quatviewer::frame_times(0, std::nan(""), 30).empty());
}
