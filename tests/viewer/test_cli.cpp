// quat-viewer's command line, run as a process with no display at all:
// everything here must work on a build machine without X.
#include "viewer_process.h"

#include <QFile>

#include <gtest/gtest.h>

using viewer_test::run_viewer;
using viewer_test::RunResult;
using viewer_test::ScratchDir;

namespace {

bool contains(const std::string& s, const std::string& part)
{
    return s.find(part) != std::string::npos;
}

void expect_bad_usage(const QStringList& args, const std::string& in_message)
{
    const RunResult r = run_viewer(args, /*unset_display=*/true);
    ASSERT_TRUE(r.started);
    EXPECT_FALSE(r.crashed) << args.join(' ').toStdString();
    EXPECT_EQ(r.exit_code, 2) << args.join(' ').toStdString() << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "quat-viewer: ")) << r.err;
    EXPECT_TRUE(contains(r.err, in_message)) << "expected \"" << in_message << "\" in: " << r.err;
}

}  // namespace

TEST(ViewerCli, HelpAndListExitZero)
{
    RunResult r = run_viewer({"--help"}, true);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(contains(r.out, "--screenshot")) << r.out;
    EXPECT_TRUE(contains(r.out, "--export-video")) << r.out;
    r = run_viewer({"--list"}, true);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(contains(r.out, "book")) << r.out;
    EXPECT_TRUE(contains(r.out, "gimbal-lock")) << r.out;
    r = run_viewer({"--version"}, true);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(contains(r.out, "quat-viewer 1.")) << r.out;
}

TEST(ViewerCli, BadArgumentsExitTwoWithAMessage)
{
    expect_bad_usage({"--no-such-flag"}, "no-such-flag");
    expect_bad_usage({"--size", "10x10"}, "--size");
    expect_bad_usage({"--size", "wide"}, "--size");
    expect_bad_usage({"--screenshot", "a.png", "--fps", "0"}, "--fps");
    expect_bad_usage({"--screenshot", "a.png", "--fps", "many"}, "--fps");
    expect_bad_usage({"--screenshot", "a.png", "--duration", "-1"}, "--duration");
    expect_bad_usage({"--time", "nan", "--screenshot", "a.png"}, "--time");
    expect_bad_usage({"--scheme", "euler:QQQ"}, "euler:QQQ");
    expect_bad_usage({"--scheme", "lerp-ish"}, "lerp-ish");
    expect_bad_usage({"--preset", "no-such-preset"}, "no-such-preset");
    expect_bad_usage({"--preset", "book", "--scene", "x.json"}, "not both");
    expect_bad_usage({"book", "torus"}, "more than one MESH");
    expect_bad_usage({"--fps", "10"}, "--fps");                       // no export asked for
    expect_bad_usage({"--screenshot", "a.png", "--quit-after", "1"}, "--quit-after");
    expect_bad_usage({"--trail", "-5"}, "--trail");
    expect_bad_usage({"--trail", "99999999", "--screenshot", "a.png"}, "vertices");
    expect_bad_usage({"--quit-after"}, "quit-after");                // value missing
    expect_bad_usage({"--grab-window", "w.png"}, "--grab-window");   // needs --quit-after
}

TEST(ViewerCli, MissingMeshFileExitsTwoNamingTheFile)
{
    ScratchDir dir;
    const QString missing = dir.path("missing_mesh_4711.obj");
    expect_bad_usage({missing}, "missing_mesh_4711.obj");
    expect_bad_usage({missing, "--screenshot", dir.path("x.png")}, "missing_mesh_4711.obj");
}

TEST(ViewerCli, BadMeshFileExitsTwoNamingTheFile)
{
    ScratchDir dir;
    const QString path = dir.path("garbage_mesh.off");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("this is not an OFF file\n");
    f.close();
    expect_bad_usage({path}, "garbage_mesh.off");
}

TEST(ViewerCli, MalformedSceneFileExitsTwoNamingTheProblem)
{
    ScratchDir dir;
    const QString path = dir.path("broken_scene.json");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "quat-viewer-scene", "version": 1, "mesh": "book",
               "keys": [{"time": 0, "quat": [1, 0, 0, 0]}, {"time": 1, "quat": [0, 0, 0, 0]}],
               "schemes": ["slerp"]})");
    f.close();
    expect_bad_usage({"--scene", path}, "keys[1].quat");
    expect_bad_usage({"--scene", dir.path("no_such_scene.json")}, "no_such_scene.json");
}

TEST(ViewerCli, NoDisplayGivesTheClearMessage)
{
    for (const QStringList& args : {QStringList{}, QStringList{"--screenshot", "never-written.png"}}) {
        const RunResult r = run_viewer(args, /*unset_display=*/true);
        ASSERT_TRUE(r.started);
        EXPECT_FALSE(r.crashed);
        EXPECT_EQ(r.exit_code, 3) << r.err;
        EXPECT_TRUE(contains(r.err, "quat-viewer: no display")) << r.err;
        EXPECT_TRUE(contains(r.err, "xvfb-run -a")) << r.err;
    }
    EXPECT_FALSE(QFile::exists("never-written.png"));
}
