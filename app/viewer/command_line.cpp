#include "command_line.h"

#include "scene_file.h"

#include "common/builtin_meshes.h"
#include "common/mesh_io.h"
#include "common/presets.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QRegularExpression>

#include <cmath>
#include <stdexcept>

namespace quatviewer {
namespace {

ParseOutcome exit_with(int status, const QString& error, const QString& output = QString())
{
    ParseOutcome out;
    out.action = ParseOutcome::ExitNow;
    out.exit_status = status;
    out.error = error;
    out.output = output;
    return out;
}

// A finite number in [lo, hi]; the message names the option.
bool parse_number(const QString& text, double lo, double hi, double& value)
{
    bool ok = false;
    value = text.trimmed().toDouble(&ok);
    return ok && std::isfinite(value) && value >= lo && value <= hi;
}

QString list_text()
{
    QString s = "Presets (--preset NAME):\n";
    for (const lqapp::Preset& p : lqapp::presets())
        s += QString("  %1  %2\n").arg(QString::fromStdString(p.name), -12).arg(QString::fromStdString(p.title));
    s += "Built-in meshes (MESH):\n";
    for (const std::string& m : lqapp::builtin_mesh_names()) s += "  " + QString::fromStdString(m) + "\n";
    s += "Schemes (--scheme S): slerp, squad, nlerp, euler:CONV with CONV one of\n ";
    for (int c = 0; c < LQ_EULER_COUNT; ++c) s += QString(" ") + lq_euler_name(static_cast<lq_euler>(c));
    s += "\n  (lower case extrinsic, upper case intrinsic)\n";
    return s;
}

}  // namespace

bool parse_size(const QString& text, int& width, int& height)
{
    static const QRegularExpression re("^\\s*(\\d{1,5})\\s*[xX]\\s*(\\d{1,5})\\s*$");
    const QRegularExpressionMatch m = re.match(text);
    if (!m.hasMatch()) return false;
    const int w = m.captured(1).toInt(), h = m.captured(2).toInt();
    if (w < 64 || h < 64 || w > 8192 || h > 8192) return false;
    width = w;
    height = h;
    return true;
}

namespace {
ParseOutcome parse_with_app(const QStringList& arguments);
}

ParseOutcome parse_command_line(const QStringList& arguments)
{
    // QCommandLineParser reads the program name from QCoreApplication (and
    // crashes in helpText() without one). No window may exist yet, so lend
    // it a core application for the duration of the parse.
    if (QCoreApplication::instance()) return parse_with_app(arguments);
    int argc = 1;
    char name[] = "quat-viewer";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    return parse_with_app(arguments);
}

namespace {
ParseOutcome parse_with_app(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Animates a mesh with several rotation interpolation schemes side by side (SLERP against "
        "Euler-angle lerp by default); every frame the mesh is rotated by libquat's batch path.");
    const QCommandLineOption help({"h", "help"}, "Show this help and exit.");
    const QCommandLineOption version("version", "Show the version and exit.");
    const QCommandLineOption list("list", "List presets, built-in meshes and schemes, and exit.");
    const QCommandLineOption preset("preset", "Start from preset NAME (default: the first; see --list).", "NAME");
    const QCommandLineOption scheme("scheme",
                                    "A view's scheme: slerp, squad, nlerp or euler:CONV (e.g. euler:XYZ). "
                                    "Repeat for several views, left to right.",
                                    "S");
    const QCommandLineOption scene("scene", "Load a scene file (JSON, see SCENE_FORMAT.md).", "FILE.json");
    const QCommandLineOption time("time", "Time shown at start / rendered by --screenshot (seconds).", "T");
    const QCommandLineOption screenshot("screenshot", "Render time T to a PNG and exit.", "OUT.png");
    const QCommandLineOption frames("export-frames", "Write DIR/frame_0000.png ... over the duration and exit.",
                                    "DIR");
    const QCommandLineOption fps("fps", "Frames per second for the exports (default 30).", "N");
    const QCommandLineOption video("export-video", "Write an Ogg Theora video and exit.", "OUT.ogv");
    const QCommandLineOption duration("duration", "Seconds to export (default: the track's length).", "S");
    const QCommandLineOption quit_after("quit-after", "Close the window after SECONDS (for smoke tests).",
                                        "SECONDS");
    const QCommandLineOption grab("grab-window", "With --quit-after: save a picture of the whole window just "
                                  "before it closes.", "OUT.png");
    const QCommandLineOption size("size", "Window or image size (default 1280x720).", "WxH");
    const QCommandLineOption trail("trail", "Trail vertex index, 'auto' (default) or 'none'.", "VERTEX");
    for (const auto* o : {&help, &version, &list, &preset, &scheme, &scene, &time, &screenshot, &frames, &fps,
                          &video, &duration, &quit_after, &grab, &size, &trail})
        p.addOption(*o);
    p.addPositionalArgument("MESH", "A mesh file (OBJ, OFF, PLY, STL) or a built-in name (book, gimbal, ...).",
                            "[MESH]");

    if (!p.parse(arguments)) return exit_with(kExitBadUsage, p.errorText() + "\n(see quat-viewer --help)");
    if (p.isSet(help)) {
        return exit_with(kExitOk, QString(), p.helpText());
    }
    if (p.isSet(version)) return exit_with(kExitOk, QString(), QString("quat-viewer ") + lq_version_string() + "\n");
    if (p.isSet(list)) return exit_with(kExitOk, QString(), list_text());

    ParseOutcome out;
    Options& o = out.options;
    const QStringList pos = p.positionalArguments();
    if (pos.size() > 1) return exit_with(kExitBadUsage, "more than one MESH given: " + pos.join(" "));
    if (!pos.isEmpty()) o.mesh = pos.front();
    o.preset = p.value(preset);
    if (p.isSet(preset) && o.preset.isEmpty()) return exit_with(kExitBadUsage, "--preset needs a name");
    if (p.isSet(preset) && p.isSet(scene)) return exit_with(kExitBadUsage, "give --preset or --scene, not both");
    for (const QString& s : p.values(scheme)) {
        try {
            (void)lqapp::parse_scheme(s.toStdString());
        } catch (const std::exception& e) {
            return exit_with(kExitBadUsage, "--scheme " + s + ": " + e.what());
        }
        o.schemes.push_back(s.toStdString());
    }
    if (o.schemes.size() > 8) return exit_with(kExitBadUsage, "at most 8 --scheme views");
    o.scene_file = p.value(scene);
    double v = 0;
    if (p.isSet(time)) {
        if (!parse_number(p.value(time), -1e9, 1e9, v))
            return exit_with(kExitBadUsage, "--time " + p.value(time) + ": not a finite number of seconds");
        o.time = v;
    }
    o.screenshot = p.value(screenshot);
    o.export_frames_dir = p.value(frames);
    o.export_video = p.value(video);
    if (p.isSet(screenshot) && o.screenshot.isEmpty()) return exit_with(kExitBadUsage, "--screenshot needs a file name");
    if (p.isSet(frames) && o.export_frames_dir.isEmpty()) return exit_with(kExitBadUsage, "--export-frames needs a folder");
    if (p.isSet(video) && o.export_video.isEmpty()) return exit_with(kExitBadUsage, "--export-video needs a file name");
    if (p.isSet(fps)) {
        if (!parse_number(p.value(fps), 1, 240, v))
            return exit_with(kExitBadUsage, "--fps " + p.value(fps) + ": expected a number from 1 to 240");
        o.fps = v;
    }
    if (p.isSet(duration)) {
        if (!parse_number(p.value(duration), 0, 3600, v) || v <= 0)
            return exit_with(kExitBadUsage, "--duration " + p.value(duration) + ": expected seconds in (0, 3600]");
        o.duration = v;
    }
    if (p.isSet(quit_after)) {
        if (!parse_number(p.value(quit_after), 0, 1e6, v))
            return exit_with(kExitBadUsage, "--quit-after " + p.value(quit_after) + ": expected seconds >= 0");
        o.quit_after = v;
    }
    o.grab_window = p.value(grab);
    if (p.isSet(grab) && (o.grab_window.isEmpty() || !o.quit_after))
        return exit_with(kExitBadUsage, "--grab-window needs a file name and --quit-after");
    if (p.isSet(size) && !parse_size(p.value(size), o.width, o.height))
        return exit_with(kExitBadUsage, "--size " + p.value(size) + ": expected WxH, each from 64 to 8192");
    if (p.isSet(trail)) {
        const QString t = p.value(trail).trimmed().toLower();
        bool ok = true;
        if (t == "auto") o.trail_vertex = -1;
        else if (t == "none") o.trail_vertex = -2;
        else {
            o.trail_vertex = t.toLongLong(&ok);
            if (!ok || o.trail_vertex < 0)
                return exit_with(kExitBadUsage, "--trail " + p.value(trail) + ": expected a vertex index, auto or none");
        }
    }
    if (!o.headless() && (p.isSet(fps) || p.isSet(duration)))
        return exit_with(kExitBadUsage, "--fps and --duration apply to --export-frames and --export-video only");
    if (o.headless() && (p.isSet(quit_after) || p.isSet(grab)))
        return exit_with(kExitBadUsage, "--quit-after and --grab-window apply to the window only, not to exports");
    return out;
}
}  // namespace

std::string build_scene(const Options& o, SceneModel& model)
{
    SceneModel m;
    if (!o.scene_file.isEmpty()) {
        const SceneParseResult r = read_scene_file(o.scene_file);
        if (!r.ok) return r.error;
        m.mesh_source = r.scene.mesh;
        m.track = r.scene.track;
        m.schemes = r.scene.schemes;
        m.camera = r.scene.camera;
    } else {
        const lqapp::Preset* pr = &lqapp::presets().front();
        if (!o.preset.isEmpty()) {
            try {
                pr = &lqapp::preset(o.preset.toStdString());
            } catch (const std::exception& e) {
                return std::string("--preset: ") + e.what();
            }
        }
        m.mesh_source = pr->mesh;
        m.track = pr->track;
        m.schemes = pr->schemes;
    }
    if (!o.mesh.isEmpty()) m.mesh_source = o.mesh.toStdString();
    if (!o.schemes.empty()) {
        m.schemes.clear();
        for (const std::string& s : o.schemes) m.schemes.push_back(lqapp::parse_scheme(s));
    }
    try {
        m.mesh = load_mesh_source(m.mesh_source);
    } catch (const lqapp::MeshError& e) {
        return e.what();
    } catch (const std::exception& e) {
        return m.mesh_source + ": " + e.what();
    }
    const std::string problem = validate_model(m);
    if (!problem.empty()) return problem;
    if (o.trail_vertex >= 0 && static_cast<unsigned long long>(o.trail_vertex) >= m.mesh.vertex_count())
        return "--trail " + std::to_string(o.trail_vertex) + ": the mesh has " +
               std::to_string(m.mesh.vertex_count()) + " vertices";
    model = std::move(m);
    return "";
}

}  // namespace quatviewer
