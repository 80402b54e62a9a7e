// Fuzz target: the viewer's scene-file parser (app/viewer/scene_file.h,
// format in app/viewer/SCENE_FORMAT.md). Any bytes either
//   - are rejected: ok is false, the message is non-empty and starts with
//     the member it names ("keys[2].quat: ...") or with "not valid JSON",
//     and the scene is untouched (never a partial scene); or
//   - parse to a scene that keeps every documented rule (2..10000 keys at
//     finite, strictly increasing times, unit quaternions, Euler triples
//     in a valid convention that agree with the quaternion, 1..8 known
//     schemes, a usable camera or none), and write_scene gives text that
//     parse_scene reads back to the same scene.
#include "scene_file.h"

#include "fuzz_input.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace {

using quatviewer::CameraPose;
using quatviewer::SceneFile;
using quatviewer::SceneParseResult;

// Tolerances. The parser normalises every quaternion once (a few ulps off
// unit at most) and accepts quat and euler forms of one key within 1e-6
// rad; re-parsing written text normalises again, moving a component by an
// ulp or two.
constexpr double kUnitTolerance = 1e-12;
constexpr double kFormsAgreeRad = 1e-6;
constexpr double kRoundTripComponent = 4e-16;

// The names an error message may start with: the top-level members (a key
// or scheme path starts with its array's name), "scene" for the file as a
// whole, or the JSON parser's complaint.
bool names_a_member(const std::string& error) {
    if (error.rfind("not valid JSON: ", 0) == 0) return true;
    static const char* const kMembers[] = {"scene", "format", "version", "mesh", "keys", "schemes", "camera"};
    for (const char* m : kMembers) {
        const std::size_t n = std::strlen(m);
        if (error.compare(0, n, m) == 0 && error.size() > n + 2 &&
            (error[n] == ':' || error[n] == '[' || error[n] == '.'))
            return true;
    }
    return false;
}

bool untouched(const SceneFile& s) {
    const SceneFile fresh;
    return s.mesh == fresh.mesh && s.track.keys.empty() && s.schemes.empty() && !s.camera.valid;
}

double norm3(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

bool finite3(const std::array<double, 3>& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void check_camera(const CameraPose& c) {
    LQFUZZ_CHECK(finite3(c.position) && finite3(c.focal_point) && finite3(c.view_up), "camera: finite vectors");
    LQFUZZ_CHECK(std::isfinite(c.view_angle_deg) && c.view_angle_deg > 0 && c.view_angle_deg < 180,
                 "camera: view_angle in (0, 180)");
    const std::array<double, 3> d{c.focal_point[0] - c.position[0], c.focal_point[1] - c.position[1],
                                  c.focal_point[2] - c.position[2]};
    LQFUZZ_CHECK(norm3(d) > 0, "camera: position and focal_point differ");
    LQFUZZ_CHECK(norm3(c.view_up) > 0, "camera: view_up non-zero");
    const auto& u = c.view_up;
    const std::array<double, 3> cross{d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
                                      d[0] * u[1] - d[1] * u[0]};
    LQFUZZ_CHECK(norm3(cross) > 0, "camera: view_up not parallel to the viewing direction");
}

// Every rule SCENE_FORMAT.md states for an accepted file, checked on the
// parsed values (not through the parser's own helpers).
void check_valid(const SceneFile& s, const QJsonObject& root) {
    LQFUZZ_CHECK(!s.mesh.empty(), "scene: mesh non-empty");
    const auto& keys = s.track.keys;
    LQFUZZ_CHECK(keys.size() >= 2 && keys.size() <= 10000, "scene: 2 to 10000 keys");
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const lqapp::Key& k = keys[i];
        LQFUZZ_CHECK(std::isfinite(k.time), "key: finite time");
        if (i > 0) LQFUZZ_CHECK(k.time > keys[i - 1].time, "keys: times strictly increasing");
        const double n = std::sqrt(k.q.w * k.q.w + k.q.x * k.q.x + k.q.y * k.q.y + k.q.z * k.q.z);
        LQFUZZ_CHECK(std::isfinite(n) && std::fabs(n - 1) <= kUnitTolerance, "key: unit quaternion");
        if (k.has_euler) {
            LQFUZZ_CHECK(lq_euler_is_valid(k.euler_convention), "key: valid Euler convention");
            LQFUZZ_CHECK(finite3(k.euler), "key: finite Euler angles");
            const double a[3] = {k.euler[0], k.euler[1], k.euler[2]};
            const lq_quatd from_triple = lq_quatd_from_euler(a, k.euler_convention);
            // The parser checks agreement against the unnormalised input's
            // unit form; allow the rounding of that one normalisation.
            LQFUZZ_CHECK(lq_quatd_angular_distance(k.q, from_triple) <= kFormsAgreeRad + 1e-12,
                         "key: quat and euler name the same rotation");
        }
    }
    LQFUZZ_CHECK(s.track.validate().empty(), "scene: track passes Track::validate");
    LQFUZZ_CHECK(!s.schemes.empty() && s.schemes.size() <= 8, "scene: 1 to 8 schemes");
    for (const lqapp::SchemeSpec& spec : s.schemes) {
        switch (spec.scheme) {
            case lqapp::Scheme::Slerp:
            case lqapp::Scheme::Squad:
            case lqapp::Scheme::Nlerp: break;
            case lqapp::Scheme::EulerLerp:
                LQFUZZ_CHECK(lq_euler_is_valid(spec.convention), "scheme: valid Euler-lerp convention");
                break;
            default: LQFUZZ_CHECK(false, "scheme: a known scheme");
        }
    }
    // The camera is optional: present in the scene exactly when the file has one.
    LQFUZZ_CHECK(s.camera.valid == root.contains("camera"), "camera: valid exactly when given");
    if (s.camera.valid) check_camera(s.camera);
}

bool near(const lq_quatd& a, const lq_quatd& b) {
    return std::fabs(a.w - b.w) <= kRoundTripComponent && std::fabs(a.x - b.x) <= kRoundTripComponent &&
           std::fabs(a.y - b.y) <= kRoundTripComponent && std::fabs(a.z - b.z) <= kRoundTripComponent;
}

// write_scene's contract: quaternions to within one normalisation,
// everything else exactly (doubles survive JSON text bit for bit).
void check_same(const SceneFile& a, const SceneFile& b) {
    LQFUZZ_CHECK(a.mesh == b.mesh, "round trip: mesh");
    LQFUZZ_CHECK(a.track.keys.size() == b.track.keys.size(), "round trip: key count");
    for (std::size_t i = 0; i < a.track.keys.size(); ++i) {
        const lqapp::Key &ka = a.track.keys[i], &kb = b.track.keys[i];
        LQFUZZ_CHECK(ka.time == kb.time, "round trip: key time");
        LQFUZZ_CHECK(near(ka.q, kb.q), "round trip: key quaternion");
        LQFUZZ_CHECK(ka.has_euler == kb.has_euler, "round trip: key has_euler");
        if (ka.has_euler) {
            LQFUZZ_CHECK(ka.euler_convention == kb.euler_convention, "round trip: key Euler convention");
            LQFUZZ_CHECK(ka.euler == kb.euler, "round trip: key Euler angles");
        }
    }
    LQFUZZ_CHECK(a.schemes.size() == b.schemes.size(), "round trip: scheme count");
    for (std::size_t i = 0; i < a.schemes.size(); ++i) {
        LQFUZZ_CHECK(a.schemes[i].scheme == b.schemes[i].scheme, "round trip: scheme");
        if (a.schemes[i].scheme == lqapp::Scheme::EulerLerp)
            LQFUZZ_CHECK(a.schemes[i].convention == b.schemes[i].convention, "round trip: scheme convention");
    }
    const CameraPose &ca = a.camera, &cb = b.camera;
    LQFUZZ_CHECK(ca.valid == cb.valid, "round trip: camera presence");
    if (ca.valid)
        LQFUZZ_CHECK(ca.position == cb.position && ca.focal_point == cb.focal_point && ca.view_up == cb.view_up &&
                         ca.view_angle_deg == cb.view_angle_deg,
                     "round trip: camera");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<int>(size));
    const SceneParseResult r = quatviewer::parse_scene(bytes);
    if (!r.ok) {
        LQFUZZ_CHECK(!r.error.empty(), "rejected: the message is non-empty");
        if (!names_a_member(r.error)) {
            std::fprintf(stderr, "message: %s\n", r.error.c_str());
            LQFUZZ_CHECK(false, "rejected: the message starts with the member it names");
        }
        LQFUZZ_CHECK(untouched(r.scene), "rejected: no partial scene");
        return 0;
    }
    LQFUZZ_CHECK(r.error.empty(), "accepted: no message");
    // Accepted text is a JSON object (else the parser could not have read
    // members from it); its members decide whether a camera is expected.
    const QJsonObject root = QJsonDocument::fromJson(bytes).object();
    check_valid(r.scene, root);

    const QByteArray written = quatviewer::write_scene(r.scene);
    const SceneParseResult back = quatviewer::parse_scene(written);
    if (!back.ok) {
        std::fprintf(stderr, "re-parse: %s\n", back.error.c_str());
        LQFUZZ_CHECK(false, "round trip: write_scene output parses");
    }
    check_same(r.scene, back.scene);
    return 0;
}
