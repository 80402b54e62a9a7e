#include "export_options_dialog.h"

#include "command_line.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <cmath>

namespace quatviewer {
namespace {

// The command line's limits (command_line.cpp: --fps, --duration).
constexpr double kMinFps = 1, kMaxFps = 240;
constexpr double kMaxDuration = 3600;

bool parse_finite(const QString& text, double& value)
{
    bool ok = false;
    value = text.trimmed().toDouble(&ok);
    return ok && std::isfinite(value);
}

bool parse_fps(const QString& text, double& fps)
{
    return parse_finite(text, fps) && fps >= kMinFps && fps <= kMaxFps;
}

bool parse_duration(const QString& text, double& seconds)
{
    return parse_finite(text, seconds) && seconds > 0 && seconds <= kMaxDuration;
}

QString size_text(int w, int h)
{
    return QString("%1x%2").arg(w).arg(h);
}

QString kind_key(ExportKind kind)
{
    return kind == ExportKind::Frames ? "frames" : "video";
}

}  // namespace

std::string parse_export_options(ExportKind kind, const QString& fps_text, bool whole_track,
                                 const QString& duration_text, const QString& size_text_in, const QString& output,
                                 ExportOptions& out)
{
    ExportOptions o;
    if (!parse_fps(fps_text, o.fps))
        return "Frames per second: \"" + fps_text.toStdString() + "\" is not a number from 1 to 240";
    o.whole_track = whole_track;
    if (!whole_track) {
        if (!parse_duration(duration_text, o.duration))
            return "Duration: \"" + duration_text.toStdString() + "\" is not a number of seconds in (0, 3600]";
    }
    if (!parse_size(size_text_in, o.width, o.height))
        return "Size: \"" + size_text_in.toStdString() + "\" is not WxH with each side from 64 to 8192";
    o.output = output.trimmed();
    if (o.output.isEmpty())
        return kind == ExportKind::Frames ? "Output: choose a folder for the frames"
                                          : "Output: choose a file for the video";
    if (kind == ExportKind::Video) {
        const QFileInfo info(o.output);
        if (info.isDir()) return "Output: " + o.output.toStdString() + " is a folder, not a video file";
        if (!QFileInfo(info.absolutePath()).isDir())
            return "Output: the folder " + info.absolutePath().toStdString() + " does not exist";
    } else if (QFileInfo(o.output).exists() && !QFileInfo(o.output).isDir()) {
        return "Output: " + o.output.toStdString() + " is a file, not a folder";
    }
    out = o;
    return "";
}

ExportOptions load_export_options(QSettings& s, ExportKind kind, const ExportOptions& fallback)
{
    const QString k = kind_key(kind);
    const QString fps = s.value("export/fps", fallback.fps).toString();
    const bool whole = s.value("export/whole_track", fallback.whole_track).toBool();
    const QString duration = s.value("export/" + k + "_duration", fallback.duration).toString();
    const QString size = s.value("export/size", size_text(fallback.width, fallback.height)).toString();
    const QString output = s.value("export/" + k + "_output", fallback.output).toString();
    ExportOptions o = fallback;
    // Field by field, so one stale value does not discard the others.
    double v = 0;
    if (parse_fps(fps, v)) o.fps = v;
    o.whole_track = whole;
    if (parse_duration(duration, v)) o.duration = v;
    int w = 0, h = 0;
    if (parse_size(size, w, h)) {
        o.width = w;
        o.height = h;
    }
    if (!output.trimmed().isEmpty()) o.output = output.trimmed();
    return o;
}

void save_export_options(QSettings& s, ExportKind kind, const ExportOptions& o)
{
    const QString k = kind_key(kind);
    s.setValue("export/fps", o.fps);
    s.setValue("export/whole_track", o.whole_track);
    s.setValue("export/" + k + "_duration", o.duration);
    s.setValue("export/size", size_text(o.width, o.height));
    s.setValue("export/" + k + "_output", o.output);
}

ExportOptionsDialog::ExportOptionsDialog(ExportKind kind, const ExportOptions& initial, double track_duration,
                                         QWidget* parent)
    : QDialog(parent), kind_(kind), options_(initial)
{
    setWindowTitle(kind == ExportKind::Frames ? "Export frames" : "Export video");
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;

    fps_ = new QLineEdit(QString::number(initial.fps));
    fps_->setObjectName("export_fps");
    fps_->setToolTip("Frames per second, 1 to 240 (--fps)");
    form->addRow("Frames per second", fps_);

    whole_track_ = new QCheckBox(QString::asprintf("Whole track (%.3f s)", track_duration));
    whole_track_->setObjectName("export_whole_track");
    whole_track_->setChecked(initial.whole_track);
    form->addRow("Time range", whole_track_);
    duration_ = new QLineEdit(QString::number(initial.duration > 0 ? initial.duration : track_duration));
    duration_->setObjectName("export_duration");
    duration_->setToolTip("Seconds from the track's start, up to 3600 (--duration)");
    duration_->setEnabled(!initial.whole_track);
    form->addRow("Duration (s)", duration_);
    connect(whole_track_, &QCheckBox::toggled, duration_, [this](bool on) { duration_->setEnabled(!on); });

    size_ = new QLineEdit(size_text(initial.width, initial.height));
    size_->setObjectName("export_size");
    size_->setToolTip("Image size WxH, each side 64 to 8192 (--size)");
    form->addRow("Size", size_);

    auto* out_row = new QHBoxLayout;
    output_ = new QLineEdit(initial.output);
    output_->setObjectName("export_output");
    auto* browse_button = new QPushButton("Browse…");
    browse_button->setObjectName("export_browse");
    out_row->addWidget(output_, 1);
    out_row->addWidget(browse_button);
    form->addRow(kind == ExportKind::Frames ? "Folder" : "Video file", out_row);
    connect(browse_button, &QPushButton::clicked, this, &ExportOptionsDialog::browse);
    layout->addLayout(form);

    error_ = new QLabel;
    error_->setObjectName("export_error");
    error_->setWordWrap(true);
    error_->setStyleSheet("color: #c0392b");
    layout->addWidget(error_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText("Export");
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportOptionsDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportOptionsDialog::reject);
    layout->addWidget(buttons);
}

void ExportOptionsDialog::accept()
{
    const std::string problem = parse_export_options(kind_, fps_->text(), whole_track_->isChecked(), duration_->text(),
                                                     size_->text(), output_->text(), options_);
    if (!problem.empty()) {
        error_->setText(QString::fromStdString(problem));
        return;
    }
    error_->clear();
    QDialog::accept();
}

void ExportOptionsDialog::browse()
{
    const QString start = output_->text().trimmed();
    const QString path = kind_ == ExportKind::Frames
                             ? QFileDialog::getExistingDirectory(this, "Export frames into folder", start)
                             : QFileDialog::getSaveFileName(this, "Export video", start, "Ogg Theora (*.ogv)");
    if (!path.isEmpty()) output_->setText(kind_ == ExportKind::Video && !path.endsWith(".ogv", Qt::CaseInsensitive)
                                              ? path + ".ogv"
                                              : path);
}

}  // namespace quatviewer
