// Scene files (QtCore only): a valid file round-trips; every malformed case
// is rejected with a message that names the problem.
#include "scene_file.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using quatviewer::parse_scene;
using quatviewer::read_scene_file;
using quatviewer::SceneFile;
using quatviewer::SceneParseResult;
using quatviewer::write_scene;

namespace {

const char* kValid = R"({
  "format": "quat-viewer-scene",
  "version": 1,
  "mesh": "book",
  "keys": [
    {"time": 0, "quat": [1, 0, 0, 0]},
    {"time": 1.5, "euler": {"convention": "xyz", "degrees": [90, 60, 90]}},
    {"time": 3, "quat": [0, 0, 0, 2]}
  ],
  "schemes": ["slerp", "euler:xyz"],
  "camera": {"position": [5, -6, 4], "focal_point": [0, 0, 0], "view_up": [0, 0, 1], "view_angle": 25}
})";

// kValid with `from` replaced by `to` (which must occur exactly once).
std::string edited(const std::string& from, const std::string& to)
{
    std::string s = kValid;
    const auto pos = s.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    EXPECT_EQ(s.find(from, pos + 1), std::string::npos) << from << " occurs twice";
    return s.replace(pos, from.size(), to);
}

void expect_rejected(const std::string& json, const std::string& in_message)
{
    const SceneParseResult r = parse_scene(QByteArray::fromStdString(json));
    EXPECT_FALSE(r.ok) << json;
    EXPECT_NE(r.error.find(in_message), std::string::npos) << "expected \"" << in_message << "\" in: " << r.error;
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST(SceneFile, ValidFileParses)
{
    const SceneParseResult r = parse_scene(kValid);
    ASSERT_TRUE(r.ok) << r.error;
    const SceneFile& s = r.scene;
    EXPECT_EQ(s.mesh, "book");
    ASSERT_EQ(s.track.keys.size(), 3u);
    EXPECT_EQ(s.track.keys[1].time, 1.5);
    EXPECT_TRUE(s.track.keys[1].has_euler);
    EXPECT_EQ(s.track.keys[1].euler_convention, LQ_EULER_EXTRINSIC_XYZ);
    EXPECT_NEAR(s.track.keys[1].euler[1], kPi / 3, 1e-15);
    // [0, 0, 0, 2] is normalised: 180° about z.
    EXPECT_DOUBLE_EQ(s.track.keys[2].q.z, 1.0);
    EXPECT_FALSE(s.track.keys[0].has_euler);
    ASSERT_EQ(s.schemes.size(), 2u);
    EXPECT_EQ(s.schemes[0].scheme, lqapp::Scheme::Slerp);
    EXPECT_EQ(s.schemes[1].scheme, lqapp::Scheme::EulerLerp);
    EXPECT_TRUE(s.camera.valid);
    EXPECT_EQ(s.camera.position[1], -6);
    EXPECT_EQ(s.camera.view_angle_deg, 25);
}

TEST(SceneFile, EulerKeyMatchesLibquat)
{
    const SceneParseResult r = parse_scene(kValid);
    ASSERT_TRUE(r.ok) << r.error;
    const double a[3] = {kPi / 2, kPi / 3, kPi / 2};
    const lq_quatd expect = lq_quatd_from_euler(a, LQ_EULER_EXTRINSIC_XYZ);
    EXPECT_LT(lq_quatd_angular_distance(r.scene.track.keys[1].q, expect), 1e-12);
}

TEST(SceneFile, RoundTripKeepsEverything)
{
    const SceneParseResult first = parse_scene(kValid);
    ASSERT_TRUE(first.ok) << first.error;
    const SceneParseResult again = parse_scene(write_scene(first.scene));
    ASSERT_TRUE(again.ok) << again.error;
    const SceneFile &a = first.scene, &b = again.scene;
    EXPECT_EQ(a.mesh, b.mesh);
    ASSERT_EQ(a.track.keys.size(), b.track.keys.size());
    for (std::size_t i = 0; i < a.track.keys.size(); ++i) {
        const lqapp::Key &ka = a.track.keys[i], &kb = b.track.keys[i];
        EXPECT_EQ(ka.time, kb.time);
        EXPECT_NEAR(ka.q.w, kb.q.w, 4e-16);
        EXPECT_NEAR(ka.q.x, kb.q.x, 4e-16);
        EXPECT_NEAR(ka.q.y, kb.q.y, 4e-16);
        EXPECT_NEAR(ka.q.z, kb.q.z, 4e-16);
        EXPECT_EQ(ka.has_euler, kb.has_euler);
        EXPECT_EQ(ka.euler_convention, kb.euler_convention);
        EXPECT_EQ(ka.euler, kb.euler);  // radians are written exactly
    }
    ASSERT_EQ(a.schemes.size(), b.schemes.size());
    for (std::size_t i = 0; i < a.schemes.size(); ++i) {
        EXPECT_EQ(a.schemes[i].scheme, b.schemes[i].scheme);
        EXPECT_EQ(a.schemes[i].convention, b.schemes[i].convention);
    }
    EXPECT_EQ(a.camera.position, b.camera.position);
    EXPECT_EQ(a.camera.focal_point, b.camera.focal_point);
    EXPECT_EQ(a.camera.view_up, b.camera.view_up);
    EXPECT_EQ(a.camera.view_angle_deg, b.camera.view_angle_deg);
}

TEST(SceneFile, CameraIsOptional)
{
    const std::string s = edited(R"(,
  "camera": {"position": [5, -6, 4], "focal_point": [0, 0, 0], "view_up": [0, 0, 1], "view_angle": 25})", "");
    const SceneParseResult r = parse_scene(QByteArray::fromStdString(s));
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.scene.camera.valid);
    EXPECT_EQ(parse_scene(write_scene(r.scene)).scene.camera.valid, false);
}

TEST(SceneFile, MalformedFilesAreRejectedWithAReason)
{
    expect_rejected("", "not valid JSON");
    expect_rejected("{\"format\": ", "not valid JSON");
    expect_rejected("[1, 2]", "top level must be a JSON object");
    expect_rejected(edited(R"("format": "quat-viewer-scene",)", ""), "missing \"format\"");
    expect_rejected(edited("quat-viewer-scene", "blender-scene"), "format");
    expect_rejected(edited(R"("version": 1)", R"("version": 2)"), "unsupported version");
    expect_rejected(edited(R"("version": 1)", R"("version": "1")"), "version: expected a number, got a string");
    expect_rejected(edited(R"("mesh": "book",)", ""), "missing \"mesh\"");
    expect_rejected(edited(R"("mesh": "book")", R"("mesh": "")"), "mesh: is empty");
    expect_rejected(edited(R"("mesh": "book")", R"("mesh": 7)"), "mesh: expected a string");
    expect_rejected(edited(R"("mesh": "book")", R"("mesh": "book", "kyes": [])"), "unknown member \"kyes\"");
    expect_rejected(edited(R"("schemes": ["slerp", "euler:xyz"])", R"("schemes": "slerp")"), "schemes: expected an array");
    expect_rejected(edited(R"(["slerp", "euler:xyz"])", "[]"), "schemes: need at least one view");
    expect_rejected(edited(R"("euler:xyz")", R"("euler:abc")"), "schemes[1]");
    expect_rejected(edited(R"("euler:xyz")", "3"), "schemes[1]: expected a string");
    expect_rejected(edited(R"(["slerp", "euler:xyz"])", R"(["slerp","slerp","slerp","slerp","slerp","slerp","slerp","slerp","slerp"])"),
                    "at most 8");
}

TEST(SceneFile, MalformedKeysAreRejectedWithTheirIndex)
{
    expect_rejected(edited(R"("time": 1.5, )", ""), "keys[1]: missing \"time\"");
    expect_rejected(edited(R"("time": 1.5)", R"("time": "soon")"), "keys[1].time: expected a number");
    expect_rejected(edited(R"("time": 3)", R"("time": 1.5)"), "keys[2].time: times must increase");
    // Qt's JSON reader refuses numbers beyond double range itself.
    expect_rejected(edited(R"("time": 3)", R"("time": 1e999)"), "not valid JSON");
    expect_rejected(edited(R"([0, 0, 0, 2])", "[0, 0, 0, 0]"), "keys[2].quat: the zero quaternion");
    expect_rejected(edited(R"([0, 0, 0, 2])", "[0, 0, 2]"), "keys[2].quat: expected 4 numbers, got 3");
    expect_rejected(edited(R"([0, 0, 0, 2])", R"([0, 0, "z", 2])"), "keys[2].quat[2]: expected a number");
    expect_rejected(edited(R"({"time": 3, "quat": [0, 0, 0, 2]})", R"({"time": 3})"), "keys[2]: give the orientation");
    expect_rejected(edited(R"({"time": 3, "quat": [0, 0, 0, 2]})", "42"), "keys[2]: expected an object");
    expect_rejected(edited(R"("convention": "xyz")", R"("convention": "xyq")"), "keys[1].euler.convention");
    expect_rejected(edited(R"("convention": "xyz", )", ""), "keys[1].euler: missing \"convention\"");
    expect_rejected(edited(R"("degrees": [90, 60, 90])", R"("degrees": [90, 60])"), "keys[1].euler.degrees");
    expect_rejected(edited(R"("degrees": [90, 60, 90])", R"("degrees": [90, 60, 90], "radians": [1, 1, 1])"),
                    "exactly one of");
    expect_rejected(edited(R"({"time": 0, "quat": [1, 0, 0, 0]})",
                           R"({"time": 0, "quat": [1, 0, 0, 0], "euler": {"convention": "XYZ", "degrees": [0, 0, 10]}})"),
                    "keys[0]: \"quat\" and \"euler\" are different rotations");
    expect_rejected(edited(R"({"time": 0, "quat": [1, 0, 0, 0]})", R"({"time": 0, "quat": [1, 0, 0, 0], "spin": 1})"),
                    "keys[0]: unknown member \"spin\"");
    // Fewer than two keys.
    expect_rejected(R"({"format": "quat-viewer-scene", "version": 1, "mesh": "book",
                       "keys": [{"time": 0, "quat": [1, 0, 0, 0]}], "schemes": ["slerp"]})",
                    "need at least 2 keys, got 1");
    expect_rejected(R"({"format": "quat-viewer-scene", "version": 1, "mesh": "book", "keys": 5, "schemes": ["slerp"]})",
                    "keys: expected an array, got a number");
    expect_rejected(R"({"format": "quat-viewer-scene", "version": 1, "mesh": "book", "schemes": ["slerp"]})",
                    "missing \"keys\"");
}

TEST(SceneFile, MalformedCamerasAreRejected)
{
    expect_rejected(edited(R"("position": [5, -6, 4])", R"("position": [0, 0, 0])"), "position and focal_point are the same");
    expect_rejected(edited(R"("view_up": [0, 0, 1])", R"("view_up": [0, 0, 0])"), "camera.view_up: is the zero vector");
    expect_rejected(edited(R"("view_up": [0, 0, 1])", R"("view_up": [5, -6, 4])"), "parallel to the viewing direction");
    expect_rejected(edited(R"("view_angle": 25)", R"("view_angle": 180)"), "camera.view_angle");
    expect_rejected(edited(R"("focal_point": [0, 0, 0], )", ""), "camera: missing \"focal_point\"");
    expect_rejected(edited(R"("camera": {)", R"("camera": {"zoom": 2, )"), "camera: unknown member \"zoom\"");
}

TEST(SceneFile, ReadingFilesResolvesRelativeMeshPaths)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString scene = QDir(dir.path()).filePath("s.json");
    QFile f(scene);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(edited(R"("mesh": "book")", R"("mesh": "models/cube.obj")")));
    f.close();
    const SceneParseResult r = read_scene_file(scene);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(QString::fromStdString(r.scene.mesh), QDir(dir.path()).filePath("models/cube.obj"));
    // A missing file is named in the message.
    const SceneParseResult missing = read_scene_file(QDir(dir.path()).filePath("absent.json"));
    EXPECT_FALSE(missing.ok);
    EXPECT_NE(missing.error.find("absent.json: no such file"), std::string::npos) << missing.error;
}

TEST(SceneFile, WriteFileReportsUnwritablePaths)
{
    SceneFile s = parse_scene(kValid).scene;
    const std::string problem = quatviewer::write_scene_file("/nonexistent-dir-for-test/s.json", s);
    EXPECT_NE(problem.find("cannot write"), std::string::npos) << problem;
}
