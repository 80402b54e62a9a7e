#include "scene_file.h"

#include "common/builtin_meshes.h"
#include "common/rotation_input.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSaveFile>

#include <cmath>
#include <set>
#include <stdexcept>

namespace quatviewer {
namespace {

constexpr const char* kFormatTag = "quat-viewer-scene";
constexpr int kVersion = 1;
// Two forms of one key (quat and euler) must name the same rotation to
// this many radians: well above double rounding, far below anything visible.
constexpr double kFormsAgreeRad = 1e-6;
constexpr std::size_t kMaxKeys = 10000;
constexpr std::size_t kMaxViews = 8;
constexpr double kPi = 3.14159265358979323846;

// Thrown inside the parser only; parse_scene turns it into an error result.
struct SceneError {
    std::string message;
};

[[noreturn]] void fail(const std::string& where, const std::string& what)
{
    throw SceneError{where + ": " + what};
}

std::string json_type_name(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return "a boolean";
    case QJsonValue::Double: return "a number";
    case QJsonValue::String: return "a string";
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "missing";
}

void reject_unknown_members(const QJsonObject& obj, const std::string& where, const std::set<QString>& known)
{
    for (auto it = obj.begin(); it != obj.end(); ++it)
        if (!known.count(it.key()))
            fail(where, "unknown member \"" + it.key().toStdString() + "\"");
}

double number(const QJsonValue& v, const std::string& where)
{
    if (!v.isDouble()) fail(where, "expected a number, got " + json_type_name(v));
    const double d = v.toDouble();
    if (!std::isfinite(d)) fail(where, "number is not finite");
    return d;
}

std::string string(const QJsonValue& v, const std::string& where)
{
    if (!v.isString()) fail(where, "expected a string, got " + json_type_name(v));
    return v.toString().toStdString();
}

template <std::size_t N>
std::array<double, N> numbers(const QJsonValue& v, const std::string& where)
{
    if (!v.isArray()) fail(where, "expected an array of " + std::to_string(N) + " numbers, got " + json_type_name(v));
    const QJsonArray a = v.toArray();
    if (static_cast<std::size_t>(a.size()) != N)
        fail(where, "expected " + std::to_string(N) + " numbers, got " + std::to_string(a.size()));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i)
        out[i] = number(a[static_cast<int>(i)], where + "[" + std::to_string(i) + "]");
    return out;
}

lq_quatd parse_quat(const QJsonValue& v, const std::string& where)
{
    const auto c = numbers<4>(v, where);
    const lq_quatd q{c[0], c[1], c[2], c[3]};
    lq_quatd unit;
    const lq_status s = lq_quatd_normalize_checked(q, &unit);
    if (s == LQ_ERR_ZERO_NORM) fail(where, "the zero quaternion is not a rotation");
    if (s != LQ_OK) fail(where, lq_status_message(s));
    return unit;
}

void parse_euler(const QJsonValue& v, const std::string& where, lqapp::Key& key)
{
    if (!v.isObject()) fail(where, "expected an object {\"convention\", \"radians\" or \"degrees\"}, got " + json_type_name(v));
    const QJsonObject obj = v.toObject();
    reject_unknown_members(obj, where, {"convention", "radians", "degrees"});
    if (!obj.contains("convention")) fail(where, "missing \"convention\" (one of the 24 names, e.g. \"XYZ\")");
    const std::string conv_name = string(obj["convention"], where + ".convention");
    try {
        key.euler_convention = lqapp::parse_euler_convention(conv_name);
    } catch (const std::exception& e) {
        fail(where + ".convention", e.what());
    }
    const bool rad = obj.contains("radians"), deg = obj.contains("degrees");
    if (rad == deg) fail(where, "give exactly one of \"radians\" and \"degrees\"");
    const auto a = numbers<3>(rad ? obj["radians"] : obj["degrees"], where + (rad ? ".radians" : ".degrees"));
    for (std::size_t i = 0; i < 3; ++i) key.euler[i] = rad ? a[i] : a[i] * (kPi / 180.0);
    key.has_euler = true;
}

lqapp::Key parse_key(const QJsonValue& v, const std::string& where)
{
    if (!v.isObject()) fail(where, "expected an object, got " + json_type_name(v));
    const QJsonObject obj = v.toObject();
    reject_unknown_members(obj, where, {"time", "quat", "euler"});
    if (!obj.contains("time")) fail(where, "missing \"time\" (seconds)");
    lqapp::Key key;
    key.time = number(obj["time"], where + ".time");
    const bool has_quat = obj.contains("quat"), has_euler = obj.contains("euler");
    if (!has_quat && !has_euler) fail(where, "give the orientation as \"quat\" [w,x,y,z] or \"euler\"");
    if (has_euler) {
        parse_euler(obj["euler"], where + ".euler", key);
        const double a[3] = {key.euler[0], key.euler[1], key.euler[2]};
        key.q = lq_quatd_from_euler(a, key.euler_convention);
    }
    if (has_quat) {
        const lq_quatd q = parse_quat(obj["quat"], where + ".quat");
        if (has_euler) {
            const double d = lq_quatd_angular_distance(q, key.q);
            if (!(d <= kFormsAgreeRad))
                fail(where, "\"quat\" and \"euler\" are different rotations (" + std::to_string(d) + " rad apart)");
        }
        key.q = q;
    }
    return key;
}

std::array<double, 3> sub(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

CameraPose parse_camera(const QJsonValue& v, const std::string& where)
{
    if (!v.isObject()) fail(where, "expected an object, got " + json_type_name(v));
    const QJsonObject obj = v.toObject();
    reject_unknown_members(obj, where, {"position", "focal_point", "view_up", "view_angle"});
    for (const char* m : {"position", "focal_point", "view_up"})
        if (!obj.contains(m)) fail(where, std::string("missing \"") + m + "\"");
    CameraPose cam;
    cam.position = numbers<3>(obj["position"], where + ".position");
    cam.focal_point = numbers<3>(obj["focal_point"], where + ".focal_point");
    cam.view_up = numbers<3>(obj["view_up"], where + ".view_up");
    if (obj.contains("view_angle")) {
        cam.view_angle_deg = number(obj["view_angle"], where + ".view_angle");
        if (!(cam.view_angle_deg > 0 && cam.view_angle_deg < 180))
            fail(where + ".view_angle", "must be between 0 and 180 degrees (exclusive)");
    }
    const auto d = sub(cam.focal_point, cam.position);
    const double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(dn > 0)) fail(where, "position and focal_point are the same point");
    const auto& u = cam.view_up;
    const double un = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    if (!(un > 0)) fail(where + ".view_up", "is the zero vector");
    const std::array<double, 3> c{d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]};
    const double cn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (!(cn > 1e-9 * dn * un)) fail(where + ".view_up", "is parallel to the viewing direction");
    cam.valid = true;
    return cam;
}

SceneFile parse_root(const QJsonObject& root)
{
    const std::string where = "scene";
    reject_unknown_members(root, where, {"format", "version", "mesh", "keys", "schemes", "camera"});
    if (!root.contains("format")) fail(where, "missing \"format\": \"quat-viewer-scene\"");
    if (string(root["format"], "format") != kFormatTag)
        fail("format", "expected \"quat-viewer-scene\", got \"" + root["format"].toString().toStdString() + "\"");
    if (!root.contains("version")) fail(where, "missing \"version\"");
    const double version = number(root["version"], "version");
    if (version != kVersion) fail("version", "unsupported version " + std::to_string(version) + " (this viewer reads 1)");

    SceneFile scene;
    if (!root.contains("mesh")) fail(where, "missing \"mesh\" (a built-in name or a file path)");
    scene.mesh = string(root["mesh"], "mesh");
    if (scene.mesh.empty()) fail("mesh", "is empty");

    if (!root.contains("keys")) fail(where, "missing \"keys\"");
    if (!root["keys"].isArray()) fail("keys", "expected an array, got " + json_type_name(root["keys"]));
    const QJsonArray keys = root["keys"].toArray();
    if (keys.size() < 2) fail("keys", "need at least 2 keys, got " + std::to_string(keys.size()));
    if (static_cast<std::size_t>(keys.size()) > kMaxKeys) fail("keys", "more than " + std::to_string(kMaxKeys) + " keys");
    for (int i = 0; i < keys.size(); ++i) {
        const std::string kw = "keys[" + std::to_string(i) + "]";
        lqapp::Key key = parse_key(keys[i], kw);
        if (!scene.track.keys.empty() && !(key.time > scene.track.keys.back().time))
            fail(kw + ".time", "times must increase strictly (" + std::to_string(key.time) + " after " +
                                   std::to_string(scene.track.keys.back().time) + ")");
        scene.track.keys.push_back(key);
    }
    const std::string problem = scene.track.validate();
    if (!problem.empty()) fail("keys", problem);

    if (!root.contains("schemes")) fail(where, "missing \"schemes\" (e.g. [\"slerp\", \"euler:XYZ\"])");
    if (!root["schemes"].isArray()) fail("schemes", "expected an array, got " + json_type_name(root["schemes"]));
    const QJsonArray schemes = root["schemes"].toArray();
    if (schemes.isEmpty()) fail("schemes", "need at least one view");
    if (static_cast<std::size_t>(schemes.size()) > kMaxViews) fail("schemes", "at most 8 views");
    for (int i = 0; i < schemes.size(); ++i) {
        const std::string sw = "schemes[" + std::to_string(i) + "]";
        const std::string text = string(schemes[i], sw);
        try {
            scene.schemes.push_back(lqapp::parse_scheme(text));
        } catch (const std::exception& e) {
            fail(sw, e.what());
        }
    }

    if (root.contains("camera")) scene.camera = parse_camera(root["camera"], "camera");
    return scene;
}

QJsonArray to_array(const double* v, int n)
{
    QJsonArray a;
    for (int i = 0; i < n; ++i) a.append(v[i]);
    return a;
}

}  // namespace

SceneParseResult parse_scene(const QByteArray& json)
{
    SceneParseResult result;
    QJsonParseError err;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError) {
        result.error = "not valid JSON: " + err.errorString().toStdString() + " at offset " + std::to_string(err.offset);
        return result;
    }
    if (!doc.isObject()) {
        result.error = "scene: the top level must be a JSON object";
        return result;
    }
    try {
        result.scene = parse_root(doc.object());
        result.ok = true;
    } catch (const SceneError& e) {
        result.error = e.message;
    } catch (const std::exception& e) {
        result.error = std::string("scene: ") + e.what();
    }
    return result;
}

SceneParseResult read_scene_file(const QString& path)
{
    SceneParseResult result;
    const std::string name = path.toStdString();
    QFile f(path);
    if (!f.exists()) {
        result.error = name + ": no such file";
        return result;
    }
    if (!f.open(QIODevice::ReadOnly)) {
        result.error = name + ": cannot open: " + f.errorString().toStdString();
        return result;
    }
    if (f.size() > kMaxSceneFileBytes) {
        result.error = name + ": larger than " + std::to_string(kMaxSceneFileBytes) + " bytes; not a scene file";
        return result;
    }
    result = parse_scene(f.read(kMaxSceneFileBytes + 1));
    if (!result.ok) {
        result.error = name + ": " + result.error;
        return result;
    }
    std::string& mesh = result.scene.mesh;
    if (!lqapp::is_builtin_mesh(mesh) && QFileInfo(QString::fromStdString(mesh)).isRelative())
        mesh = QFileInfo(path).absoluteDir().absoluteFilePath(QString::fromStdString(mesh)).toStdString();
    return result;
}

QByteArray write_scene(const SceneFile& scene)
{
    QJsonObject root;
    root["format"] = kFormatTag;
    root["version"] = kVersion;
    root["mesh"] = QString::fromStdString(scene.mesh);
    QJsonArray keys;
    for (const lqapp::Key& k : scene.track.keys) {
        QJsonObject key;
        key["time"] = k.time;
        const double q[4] = {k.q.w, k.q.x, k.q.y, k.q.z};
        key["quat"] = to_array(q, 4);
        if (k.has_euler) {
            QJsonObject e;
            e["convention"] = lq_euler_name(k.euler_convention);
            e["radians"] = to_array(k.euler.data(), 3);
            key["euler"] = e;
        }
        keys.append(key);
    }
    root["keys"] = keys;
    QJsonArray schemes;
    for (const lqapp::SchemeSpec& s : scene.schemes) schemes.append(QString::fromStdString(lqapp::scheme_name(s)));
    root["schemes"] = schemes;
    if (scene.camera.valid) {
        QJsonObject cam;
        cam["position"] = to_array(scene.camera.position.data(), 3);
        cam["focal_point"] = to_array(scene.camera.focal_point.data(), 3);
        cam["view_up"] = to_array(scene.camera.view_up.data(), 3);
        cam["view_angle"] = scene.camera.view_angle_deg;
        root["camera"] = cam;
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::string write_scene_file(const QString& path, const SceneFile& scene)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) return path.toStdString() + ": cannot write: " + f.errorString().toStdString();
    const QByteArray bytes = write_scene(scene);
    if (f.write(bytes) != bytes.size() || !f.commit())
        return path.toStdString() + ": cannot write: " + f.errorString().toStdString();
    return "";
}

}  // namespace quatviewer
