// The command line parsed in-process, and the scene it builds.
#include "command_line.h"

#include "common/mesh.h"
#include "common/presets.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using quatviewer::build_scene;
using quatviewer::parse_command_line;
using quatviewer::ParseOutcome;

namespace {

ParseOutcome parse(QStringList args)
{
    args.prepend("quat-viewer");
    return parse_command_line(args);
}

}  // namespace

TEST(CommandLine, DefaultsRunTheWindow)
{
    const ParseOutcome o = parse({});
    ASSERT_EQ(o.action, ParseOutcome::Run) << o.error.toStdString();
    EXPECT_FALSE(o.options.headless());
    EXPECT_EQ(o.options.width, 1280);
    EXPECT_EQ(o.options.height, 720);
    EXPECT_EQ(o.options.fps, 30);
    EXPECT_FALSE(o.options.time.has_value());
    EXPECT_EQ(o.options.trail_vertex, -1);
}

TEST(CommandLine, AllOptionsAreRead)
{
    const ParseOutcome o = parse({"torus", "--preset", "tour", "--scheme", "slerp", "--scheme", "euler:ZYX", "--time",
                                  "1.25", "--screenshot", "a.png", "--export-frames", "dir", "--fps", "12",
                                  "--export-video", "v.ogv", "--duration", "2", "--size", "640x480", "--trail", "7"});
    ASSERT_EQ(o.action, ParseOutcome::Run) << o.error.toStdString();
    const auto& op = o.options;
    EXPECT_EQ(op.mesh, "torus");
    EXPECT_EQ(op.preset, "tour");
    ASSERT_EQ(op.schemes.size(), 2u);
    EXPECT_EQ(op.schemes[1], "euler:ZYX");
    EXPECT_EQ(*op.time, 1.25);
    EXPECT_EQ(op.screenshot, "a.png");
    EXPECT_EQ(op.export_frames_dir, "dir");
    EXPECT_EQ(op.export_video, "v.ogv");
    EXPECT_EQ(op.fps, 12);
    EXPECT_EQ(*op.duration, 2);
    EXPECT_EQ(op.width, 640);
    EXPECT_EQ(op.height, 480);
    EXPECT_EQ(op.trail_vertex, 7);
    EXPECT_TRUE(op.headless());
    EXPECT_EQ(parse({"--trail", "none"}).options.trail_vertex, -2);
}

TEST(CommandLine, BadArgumentsExitTwo)
{
    for (const QStringList& args :
         {QStringList{"--what"}, QStringList{"--size", "0x0"}, QStringList{"--size", "100x99999"},
          QStringList{"--scheme", "euler:XYZZ"}, QStringList{"--time", "inf", "--screenshot", "a.png"},
          QStringList{"--screenshot", "a.png", "--fps", "1000"}, QStringList{"--quit-after", "-1"},
          QStringList{"a.obj", "b.obj"}, QStringList{"--trail", "x"}}) {
        const ParseOutcome o = parse(args);
        EXPECT_EQ(o.action, ParseOutcome::ExitNow) << args.join(' ').toStdString();
        EXPECT_EQ(o.exit_status, quatviewer::kExitBadUsage) << args.join(' ').toStdString();
        EXPECT_FALSE(o.error.isEmpty());
    }
}

TEST(CommandLine, SizeGrammar)
{
    int w = 0, h = 0;
    EXPECT_TRUE(quatviewer::parse_size("800x600", w, h));
    EXPECT_EQ(w, 800);
    EXPECT_EQ(h, 600);
    EXPECT_TRUE(quatviewer::parse_size(" 64 X 8192 ", w, h));
    EXPECT_FALSE(quatviewer::parse_size("63x100", w, h));
    EXPECT_FALSE(quatviewer::parse_size("800x", w, h));
    EXPECT_FALSE(quatviewer::parse_size("-800x600", w, h));
    EXPECT_FALSE(quatviewer::parse_size("800*600", w, h));
}

TEST(CommandLine, BuildSceneAppliesPresetMeshAndSchemes)
{
    quatviewer::SceneModel m;
    ASSERT_EQ(build_scene(parse({}).options, m), "");
    EXPECT_EQ(m.mesh_source, lqapp::presets().front().mesh);
    EXPECT_EQ(m.schemes.size(), lqapp::presets().front().schemes.size());

    ASSERT_EQ(build_scene(parse({"torus", "--preset", "flip180", "--scheme", "squad"}).options, m), "");
    EXPECT_EQ(m.mesh_source, "torus");
    EXPECT_EQ(m.track.keys.size(), lqapp::preset("flip180").track.keys.size());
    ASSERT_EQ(m.schemes.size(), 1u);
    EXPECT_EQ(m.schemes[0].scheme, lqapp::Scheme::Squad);

    const std::string missing = build_scene(parse({"missing-mesh-0815.stl"}).options, m);
    EXPECT_NE(missing.find("missing-mesh-0815.stl"), std::string::npos) << missing;
    EXPECT_EQ(m.mesh_source, "torus") << "a failed build leaves the model alone";
    EXPECT_NE(build_scene(parse({"--preset", "nope"}).options, m).find("nope"), std::string::npos);
    EXPECT_NE(build_scene(parse({"--trail", "100000000"}).options, m).find("vertices"), std::string::npos);
}

TEST(CommandLine, FileMeshesAreCentred)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = QDir(dir.path()).filePath("tetra.off");
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("OFF\n4 4 0\n10 10 10\n12 10 10\n10 12 10\n10 10 12\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    f.close();
    quatviewer::SceneModel m;
    ASSERT_EQ(build_scene(parse({path}).options, m), "");
    const lqapp::Bounds b = lqapp::bounds_of(m.mesh);
    EXPECT_NEAR(b.center.x, 0, 1e-6);
    EXPECT_NEAR(b.center.y, 0, 1e-6);
    EXPECT_NEAR(b.center.z, 0, 1e-6);
    EXPECT_NEAR(b.min.x, -1, 1e-6);
}
