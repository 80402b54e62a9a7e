#include "viewer_process.h"

#include <QCoreApplication>
#include <QDir>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>


namespace viewer_test {
namespace {

// QProcess wants an application object for its event dispatcher. It lives
// until the process ends: destroying it among the static destructors, after
// Qt's own globals are gone, crashes.
void ensure_app()
{
    static int argc = 1;
    static char name[] = "viewer_test";
    static char* argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) new QCoreApplication(argc, argv);
}

}  // namespace

RunResult run_viewer(const QStringList& args, bool unset_display, int timeout_ms)
{
    ensure_app();
    RunResult r;
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (unset_display) env.remove("DISPLAY");
    // Settings written by the window go to a throwaway place.
    env.insert("XDG_CONFIG_HOME", QDir::temp().filePath("quat-viewer-test-config"));
    p.setProcessEnvironment(env);
    p.start(QUAT_VIEWER_EXE, args);
    if (!p.waitForStarted(10000)) return r;
    r.started = true;
    if (!p.waitForFinished(timeout_ms)) {
        p.kill();
        p.waitForFinished(5000);
        r.crashed = true;
    }
    if (p.exitStatus() == QProcess::CrashExit) r.crashed = true;
    r.exit_code = p.exitCode();
    r.out = p.readAllStandardOutput().toStdString();
    r.err = p.readAllStandardError().toStdString();
    return r;
}

ScratchDir::ScratchDir()
{
    ensure_app();
    QTemporaryDir dir(QDir::temp().filePath("quat-viewer-test-XXXXXX"));
    dir.setAutoRemove(false);
    root_ = dir.path();
}

ScratchDir::~ScratchDir()
{
    if (!root_.isEmpty()) QDir(root_).removeRecursively();
}

QString ScratchDir::path(const QString& name) const
{
    return QDir(root_).filePath(name);
}

}  // namespace viewer_test
