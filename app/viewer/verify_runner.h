// The Verify action: asks quat-verify (Embree ray casting) whether two
// orientations put the mesh in the same place — view A against view B at
// the current frame and at every keyframe — and shows its verdict and
// difference image.
//
// quat-verify is looked up next to quat-viewer's own executable first (a
// build tree or an installed bin/), then in PATH. Its contract: exit 0
// equal, 1 different, 2 error; with --json, stdout is
// {"verdict": "equal"|"different", "comparisons": [{..., "images":
// {"a": PNG, "b": PNG, "diff": PNG}}]}.
#pragma once

#include <libquat/libquat.h>

#include <QByteArray>
#include <QObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <memory>
#include <string>
#include <vector>

class QTemporaryDir;
class QWidget;

namespace quatviewer {

struct VerifyJob {
    QString label;  // "current frame (t = 1.25 s)", "key 2 (t = 2 s)"
    lq_quatd a{1, 0, 0, 0}, b{1, 0, 0, 0};
};

struct VerifyOutcome {
    QString label;
    bool ran = false;   // the process started and exited normally
    int exit_code = -1;
    QString verdict;    // "equal", "different", or "" when there is none
    QString diff_png;   // path of the difference image, "" when none
    QString report;     // the JSON (indented) or the error text
};

// The quat-verify executable, or "" when neither place has one.
QString find_quat_verify(const QString& own_dir);

// --mesh MESH --a quat:w,x,y,z --b quat:w,x,y,z --json --images DIR
QStringList verify_arguments(const std::string& mesh, lq_quatd a, lq_quatd b, const QString& image_dir);

// Reads quat-verify's exit code and output into an outcome (ran = true).
// Output that is not the documented JSON is reported as such, never
// trusted: the verdict stays "".
VerifyOutcome parse_verify_output(const QString& label, int exit_code, const QByteArray& out, const QByteArray& err);

// Runs the jobs one after another without blocking the window.
class VerifyRunner : public QObject {
    Q_OBJECT
public:
    explicit VerifyRunner(QObject* parent = nullptr);
    ~VerifyRunner() override;
    // False (with `error`) when quat-verify cannot be found or a run is
    // already going.
    bool start(const QString& executable, const std::string& mesh, std::vector<VerifyJob> jobs, QString& error);
    bool busy() const { return busy_; }

signals:
    void finished(const std::vector<quatviewer::VerifyOutcome>& outcomes);

private:
    void run_next();
    void on_finished(int exit_code, QProcess::ExitStatus status);
    void on_error(QProcess::ProcessError error);

    QString executable_;
    std::string mesh_;
    std::vector<VerifyJob> jobs_;
    std::vector<VerifyOutcome> outcomes_;
    std::unique_ptr<QTemporaryDir> images_;
    QProcess* process_ = nullptr;
    bool busy_ = false;
};

// A dialog listing each outcome with its verdict and difference image.
void show_verify_dialog(QWidget* parent, const std::vector<VerifyOutcome>& outcomes);

}  // namespace quatviewer
