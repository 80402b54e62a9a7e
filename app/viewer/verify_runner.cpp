#include "verify_runner.h"

#include "common/rotation_input.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>

namespace quatviewer {

QString find_quat_verify(const QString& own_dir)
{
    const QFileInfo beside(QDir(own_dir).filePath("quat-verify"));
    if (beside.isFile() && beside.isExecutable()) return beside.absoluteFilePath();
    // A build tree keeps each app in its own folder: app/viewer, app/verify.
    const QFileInfo sibling(QDir(own_dir).filePath("../verify/quat-verify"));
    if (sibling.isFile() && sibling.isExecutable()) return sibling.absoluteFilePath();
    return QStandardPaths::findExecutable("quat-verify");
}

QStringList verify_arguments(const std::string& mesh, lq_quatd a, lq_quatd b, const QString& image_dir)
{
    return {"--mesh", QString::fromStdString(mesh), "--a", QString::fromStdString(lqapp::format_rotation(a)), "--b",
            QString::fromStdString(lqapp::format_rotation(b)), "--json", "--images", image_dir};
}

VerifyOutcome parse_verify_output(const QString& label, int exit_code, const QByteArray& out, const QByteArray& err)
{
    VerifyOutcome o;
    o.label = label;
    o.ran = true;
    o.exit_code = exit_code;
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(out, &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        o.report = QString("quat-verify exited with %1 and did not print its JSON report.\n%2\n%3")
                       .arg(exit_code)
                       .arg(QString::fromLocal8Bit(err).trimmed(), QString::fromLocal8Bit(out).left(2000).trimmed());
        return o;
    }
    const QJsonObject root = doc.object();
    const QString verdict = root["verdict"].toString();
    if ((verdict == "equal" && exit_code == 0) || (verdict == "different" && exit_code == 1)) o.verdict = verdict;
    const QJsonArray comps = root["comparisons"].toArray();
    for (const QJsonValue& c : comps) {
        const QString diff = c.toObject()["images"].toObject()["diff"].toString();
        if (!diff.isEmpty()) {
            o.diff_png = diff;
            break;
        }
    }
    o.report = QString::fromUtf8(doc.toJson(QJsonDocument::Indented));
    if (o.verdict.isEmpty())
        o.report.prepend(QString("The exit code (%1) and the verdict (\"%2\") do not agree; not trusted.\n")
                             .arg(exit_code)
                             .arg(verdict));
    return o;
}

VerifyRunner::VerifyRunner(QObject* parent) : QObject(parent) {}

VerifyRunner::~VerifyRunner()
{
    if (process_) {
        process_->disconnect(this);
        process_->kill();
        process_->waitForFinished(2000);
    }
}

bool VerifyRunner::start(const QString& executable, const std::string& mesh, std::vector<VerifyJob> jobs,
                         QString& error)
{
    if (busy_) {
        error = "a verification is already running";
        return false;
    }
    if (executable.isEmpty()) {
        error = "quat-verify was not found next to quat-viewer or in PATH";
        return false;
    }
    images_ = std::make_unique<QTemporaryDir>();
    if (!images_->isValid()) {
        error = "cannot create a temporary folder for the images";
        return false;
    }
    executable_ = executable;
    mesh_ = mesh;
    jobs_ = std::move(jobs);
    outcomes_.clear();
    busy_ = true;
    run_next();
    return true;
}

void VerifyRunner::run_next()
{
    if (outcomes_.size() == jobs_.size()) {
        busy_ = false;
        emit finished(outcomes_);
        return;
    }
    const VerifyJob& job = jobs_[outcomes_.size()];
    const QString dir = QDir(images_->path()).filePath(QString("job%1").arg(outcomes_.size()));
    QDir().mkpath(dir);
    delete process_;
    process_ = new QProcess(this);
    connect(process_, QOverload<int, QProcess::ExitStatus>::of(&QProcess::finished), this, &VerifyRunner::on_finished);
    connect(process_, &QProcess::errorOccurred, this, &VerifyRunner::on_error);
    process_->start(executable_, verify_arguments(mesh_, job.a, job.b, dir));
}

void VerifyRunner::on_finished(int exit_code, QProcess::ExitStatus status)
{
    const VerifyJob& job = jobs_[outcomes_.size()];
    if (status != QProcess::NormalExit) {
        VerifyOutcome o;
        o.label = job.label;
        o.report = "quat-verify crashed";
        outcomes_.push_back(o);
    } else {
        outcomes_.push_back(parse_verify_output(job.label, exit_code, process_->readAllStandardOutput(),
                                                process_->readAllStandardError()));
    }
    run_next();
}

void VerifyRunner::on_error(QProcess::ProcessError error)
{
    if (error != QProcess::FailedToStart) return;  // the others also end in finished()
    VerifyOutcome o;
    o.label = jobs_[outcomes_.size()].label;
    o.report = "could not start " + executable_ + ": " + process_->errorString();
    outcomes_.push_back(o);
    run_next();
}

void show_verify_dialog(QWidget* parent, const std::vector<VerifyOutcome>& outcomes)
{
    QDialog dialog(parent);
    dialog.setWindowTitle("Verify with quat-verify");
    auto* layout = new QVBoxLayout(&dialog);
    auto* tabs = new QTabWidget;
    for (const VerifyOutcome& o : outcomes) {
        auto* page = new QWidget;
        auto* pl = new QVBoxLayout(page);
        const QString verdict = o.verdict.isEmpty() ? QString("no verdict (error)") : o.verdict;
        auto* head = new QLabel(QString("<b>%1</b>: %2").arg(o.label.toHtmlEscaped(), verdict.toHtmlEscaped()));
        pl->addWidget(head);
        if (!o.diff_png.isEmpty() && QFileInfo(o.diff_png).isFile()) {
            auto* img = new QLabel;
            img->setPixmap(QPixmap(o.diff_png).scaled(480, 360, Qt::KeepAspectRatio, Qt::SmoothTransformation));
            pl->addWidget(img);
        }
        auto* text = new QPlainTextEdit(o.report);
        text->setReadOnly(true);
        pl->addWidget(text);
        tabs->addTab(page, o.verdict.isEmpty() ? QString("%1 ⚠").arg(o.label) : o.label);
    }
    layout->addWidget(tabs);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog.resize(640, 640);
    dialog.exec();
}

}  // namespace quatviewer
