// Rendering without a window on screen: screenshots, numbered PNG frames
// and Ogg Theora video, for the command line's headless modes and the
// window's File → Export actions. Needs an X display (see display_check.h)
// because Debian's VTK renders only through GLX; the render window is
// off-screen, so nothing appears on it.
#pragma once

#include "command_line.h"
#include "scene_model.h"

#include <QString>

#include <string>
#include <vector>

namespace quatviewer {

struct ExportSettings {
    int width = 1280, height = 720;
    long long trail_vertex = -1;  // kTrailAuto
    CameraPose camera;            // used when valid, else the default view
};

// The times of an export: start + k / fps for k = 0 .. floor(duration·fps)
// (both ends included when duration·fps is whole).
std::vector<double> frame_times(double start, double duration, double fps);

// Each returns "" on success, else a sentence naming the file and problem.
std::string export_screenshot(const SceneModel& model, const ExportSettings& settings, double t,
                              const QString& path);
std::string export_frames(const SceneModel& model, const ExportSettings& settings, double fps, double duration,
                          const QString& dir, std::size_t* frames_written = nullptr);
std::string export_video(const SceneModel& model, const ExportSettings& settings, double fps, double duration,
                         const QString& path, std::size_t* frames_written = nullptr);

// The command line's headless run: every export the options ask for, in
// the order screenshot, frames, video. Prints what it wrote (stdout) or
// the error (stderr); returns an ExitStatus.
int run_headless(const Options& options, const SceneModel& model);

}  // namespace quatviewer
