// File → Export frames / video: the options the command line takes as
// --fps, --duration, --size and the output path, typed into a dialog,
// checked before anything is rendered, and remembered in QSettings.
//
// The limits are the command line's (command_line.cpp): fps from 1 to 240,
// duration in (0, 3600] seconds, size WxH with each side from 64 to 8192
// (parse_size). The frames written follow export_run.h's one rule:
// frame_times(start, duration, fps), i.e. floor(duration · fps) + 1 frames.
#pragma once

#include <QDialog>
#include <QString>

#include <string>

class QCheckBox;
class QLabel;
class QLineEdit;
class QSettings;

namespace quatviewer {

enum class ExportKind { Frames, Video };

struct ExportOptions {
    double fps = 30;
    bool whole_track = true;  // duration = the track's length when set
    double duration = 0;      // seconds, used when !whole_track
    int width = 1280, height = 720;
    QString output;           // Frames: a folder (created if missing); Video: an .ogv file
};

// The options as typed: each field's text parsed with the command line's
// rules. Returns "" and fills `out` when every field is valid, else one
// sentence naming the first bad field ("Frames per second: ..."), and `out`
// is left unchanged. `duration_text` is ignored when whole_track is set.
// An empty output is an error; for Video the output's folder must exist.
std::string parse_export_options(ExportKind kind, const QString& fps_text, bool whole_track,
                                 const QString& duration_text, const QString& size_text, const QString& output,
                                 ExportOptions& out);

// The options remembered under "export/" for `kind` (fps, size and whole
// track shared by both kinds; duration and output per kind); `fallback`
// supplies what was never stored. Values that no longer parse are replaced
// by the fallback's.
ExportOptions load_export_options(QSettings& settings, ExportKind kind, const ExportOptions& fallback);
void save_export_options(QSettings& settings, ExportKind kind, const ExportOptions& options);

// The dialog. OK is accepted only when parse_export_options accepts the
// fields; otherwise the reason is shown in the dialog (object name
// "export_error") and it stays open. Fields have the object names
// export_fps, export_whole_track, export_duration, export_size,
// export_output (and export_browse, which opens a file dialog).
class ExportOptionsDialog : public QDialog {
    Q_OBJECT
public:
    // `track_duration` is shown as the whole-track length.
    ExportOptionsDialog(ExportKind kind, const ExportOptions& initial, double track_duration,
                        QWidget* parent = nullptr);

    // The accepted options (meaningful after exec() returned Accepted).
    const ExportOptions& options() const { return options_; }

    void accept() override;

private:
    void browse();

    ExportKind kind_;
    ExportOptions options_;
    QLineEdit* fps_;
    QCheckBox* whole_track_;
    QLineEdit* duration_;
    QLineEdit* size_;
    QLineEdit* output_;
    QLabel* error_;
};

}  // namespace quatviewer
