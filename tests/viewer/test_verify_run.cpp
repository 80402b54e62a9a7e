// The Verify action against the real quat-verify: the arguments the viewer
// builds are accepted, and the report parses into the right verdict.
#include "scene_model.h"
#include "verify_runner.h"

#include "common/presets.h"

#include <QCoreApplication>
#include <QDir>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

quatviewer::VerifyOutcome run_verify(const std::string& mesh, lq_quatd a, lq_quatd b, const QString& dir)
{
    static int argc = 1;
    static char name[] = "viewer_test";
    static char* argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) new QCoreApplication(argc, argv);  // lives until exit
    QProcess p;
    p.start(QUAT_VERIFY_EXE, quatviewer::verify_arguments(mesh, a, b, dir));
    EXPECT_TRUE(p.waitForFinished(60000));
    return quatviewer::parse_verify_output("test", p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError());
}

}  // namespace

TEST(VerifyRun, ViewsAgreeAtAKeyAndDifferBetweenKeys)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const quatviewer::SceneModel m = quatviewer::scene_from_preset(lqapp::presets().front());
    const double key = m.track.keys[1].time;
    const double mid = 0.5 * (m.track.keys[0].time + m.track.keys[1].time);

    const auto at_key = run_verify(m.mesh_source, m.orientation(0, key), m.orientation(1, key), QDir(dir.path()).filePath("key"));
    EXPECT_EQ(at_key.verdict, "equal") << at_key.report.toStdString();

    const auto between = run_verify(m.mesh_source, m.orientation(0, mid), m.orientation(1, mid), QDir(dir.path()).filePath("mid"));
    EXPECT_EQ(between.verdict, "different") << between.report.toStdString();
    EXPECT_FALSE(between.diff_png.isEmpty());
    EXPECT_TRUE(QFile::exists(between.diff_png)) << between.diff_png.toStdString();
}

TEST(VerifyRun, ABadMeshIsAnErrorWithoutAVerdict)
{
    QTemporaryDir dir;
    const auto o = run_verify("no-such-mesh-file.obj", {1, 0, 0, 0}, {1, 0, 0, 0}, dir.path());
    EXPECT_EQ(o.verdict, "");
    EXPECT_NE(o.exit_code, 0);
}
