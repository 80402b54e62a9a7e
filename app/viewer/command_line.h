// quat-viewer's command line (QCommandLineParser), checked completely before
// any window, display or GL context exists, so a mistake is reported the
// same way with and without an X server. QtCore only.
#pragma once

#include "scene_model.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <string>
#include <vector>

namespace quatviewer {

// Exit statuses (also in the man page).
enum ExitStatus : int {
    kExitOk = 0,
    kExitFailure = 1,    // a render or export that was asked for failed
    kExitBadUsage = 2,   // bad arguments, unreadable mesh or scene file
    kExitNoDisplay = 3,  // a window or render was needed and no X display is reachable
};

struct Options {
    QString mesh;                 // positional MESH (file or built-in); empty = the scene's
    QString preset;               // --preset; empty = the first preset
    std::vector<std::string> schemes;  // --scheme, one per view
    QString scene_file;           // --scene
    std::optional<double> time;   // --time (default: the track's start)
    QString screenshot;           // --screenshot OUT.png
    QString export_frames_dir;    // --export-frames DIR
    QString export_video;         // --export-video OUT.ogv
    double fps = 30;              // --fps
    std::optional<double> duration;  // --duration (default: the track's)
    std::optional<double> quit_after;  // --quit-after SECONDS (window mode)
    QString grab_window;               // --grab-window OUT.png (with --quit-after)
    int width = 1280, height = 720;    // --size WxH
    // --trail: -1 = the default vertex (farthest from the centre),
    // -2 = none, else a vertex index (checked against the mesh later).
    long long trail_vertex = -1;
    bool list = false;  // --list: print presets, meshes and schemes

    bool headless() const
    {
        return !screenshot.isEmpty() || !export_frames_dir.isEmpty() || !export_video.isEmpty();
    }
};

struct ParseOutcome {
    enum Action { Run, ExitNow } action = Run;
    int exit_status = kExitOk;  // for ExitNow
    QString output;             // printed to stdout (help, version, list) for ExitNow
    QString error;              // printed to stderr, prefixed "quat-viewer: ", for ExitNow
    Options options;
};

// `arguments` includes the program name first, as QCoreApplication gives it.
ParseOutcome parse_command_line(const QStringList& arguments);

// Builds the scene the options ask for: the preset (or --scene file), then
// MESH and --scheme override its mesh and views. Returns "" on success,
// else the message (naming the file for a missing or bad mesh or scene).
std::string build_scene(const Options& options, SceneModel& model);

// "WxH" with both in [64, 8192]; false for anything else.
bool parse_size(const QString& text, int& width, int& height);

}  // namespace quatviewer
