// Running the quat-viewer binary from a test: arguments, environment
// changes, captured output and exit code.
#pragma once

#include <QString>
#include <QStringList>

#include <string>

namespace viewer_test {

struct RunResult {
    bool started = false;
    bool crashed = false;  // killed by a signal (a crash, or the timeout)
    int exit_code = -1;
    std::string out, err;
};

// Runs QUAT_VIEWER_EXE with `args`. `unset_display` removes DISPLAY from
// its environment. Waits at most `timeout_ms`.
RunResult run_viewer(const QStringList& args, bool unset_display = false, int timeout_ms = 60000);

// A fresh empty folder for one test, removed when the object goes.
class ScratchDir {
public:
    ScratchDir();
    ~ScratchDir();
    QString path(const QString& name) const;
    const QString& root() const { return root_; }

private:
    QString root_;
};

}  // namespace viewer_test
