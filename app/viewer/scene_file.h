// Scene files: the mesh, keyframes, views and camera of a viewer session
// as JSON (format: SCENE_FORMAT.md next to this file). QtCore only, so the
// parser can be unit tested and fuzzed without a display.
//
// The parser is strict: every problem — not JSON, a wrong type, a missing
// or unknown member, a number out of range, a zero quaternion, keys out of
// order — rejects the whole file with one sentence that names the member
// ("keys[2].quat: ..."). It never throws and never returns a partial scene.
#pragma once

#include "scene_model.h"

#include <QByteArray>
#include <QString>

#include <string>

namespace quatviewer {

struct SceneFile {
    // A built-in mesh name or a path. read_scene_file makes a relative path
    // absolute against the scene file's folder; parse_scene keeps it as is.
    std::string mesh = "book";
    lqapp::Track track;
    std::vector<lqapp::SchemeSpec> schemes;
    CameraPose camera;  // camera.valid is false when the file has none
};

struct SceneParseResult {
    bool ok = false;
    SceneFile scene;    // meaningful only when ok
    std::string error;  // "" when ok, else the reason
};

// The largest scene file read_scene_file accepts (bytes).
constexpr qint64 kMaxSceneFileBytes = 4 * 1024 * 1024;

SceneParseResult parse_scene(const QByteArray& json);
SceneParseResult read_scene_file(const QString& path);

// Indented JSON that parse_scene reads back to the same scene (quaternions
// to within rounding of one normalisation; everything else exactly).
QByteArray write_scene(const SceneFile& scene);
// Writes atomically (QSaveFile). Returns "" on success, else the reason.
std::string write_scene_file(const QString& path, const SceneFile& scene);

}  // namespace quatviewer
