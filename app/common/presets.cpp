#include "common/presets.h"

#include <cmath>
#include <stdexcept>

namespace lqapp {

namespace {

constexpr double kPi = 3.14159265358979323846;

double rad(double degrees) { return degrees / 180.0 * kPi; }

// A key authored as an extrinsic "xyz" triple in degrees (the paper's
// α about x, β about y, γ about z, all about the fixed axes), so Euler
// lerp uses exactly what was typed.
Key euler_key(double time, double alpha, double beta, double gamma)
{
    Key k;
    k.time = time;
    k.has_euler = true;
    k.euler_convention = LQ_EULER_EXTRINSIC_XYZ;
    k.euler = {rad(alpha), rad(beta), rad(gamma)};
    k.q = lq_quatd_from_euler(k.euler.data(), k.euler_convention);
    return k;
}

// A key given only as a rotation: Euler lerp derives its triple.
Key axis_key(double time, lq_vec3d axis, double degrees)
{
    Key k;
    k.time = time;
    k.q = lq_quatd_from_axis_angle(axis, rad(degrees));
    return k;
}

const SchemeSpec kSlerp{Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ};
const SchemeSpec kSquad{Scheme::Squad, LQ_EULER_EXTRINSIC_XYZ};
const SchemeSpec kNlerp{Scheme::Nlerp, LQ_EULER_EXTRINSIC_XYZ};
const SchemeSpec kEulerXyz{Scheme::EulerLerp, LQ_EULER_EXTRINSIC_XYZ};

Preset book()
{
    Preset p;
    p.name = "book";
    p.title = "The book: home to finish, SLERP against Euler lerp";
    p.description =
        "The paper's book from its home orientation to its finish, 180 degrees about z, through the "
        "paper's general key (90, 60, 90) deg and a key 5 degrees from gimbal lock (90, 85, 135) deg, "
        "extrinsic xyz. SLERP turns along great arcs at constant speed; Euler lerp of the same keys "
        "swerves, most of all near the lock.";
    p.mesh = "book";
    p.track.keys = {euler_key(0, 0, 0, 0), euler_key(1.5, 90, 60, 90), euler_key(3, 90, 85, 135),
                    euler_key(4.5, 0, 0, 180)};
    p.schemes = {kSlerp, kEulerXyz};
    return p;
}

Preset gimbal_lock()
{
    Preset p;
    p.name = "gimbal-lock";
    p.title = "Gimbal lock: the middle angle goes to 90 degrees";
    p.description =
        "beta goes from 0 to 90 deg while alpha and gamma both go to 60 deg (extrinsic xyz). At beta = 90 "
        "deg alpha and gamma act about the same axis and cancel: the last key is just 90 deg about y. "
        "SLERP turns about y alone; Euler lerp spins about x and z on the way.";
    p.mesh = "gimbal";
    p.track.keys = {euler_key(0, 0, 0, 0), euler_key(1.5, 30, 45, 30), euler_key(3, 60, 90, 60)};
    p.schemes = {kSlerp, kEulerXyz};
    return p;
}

Preset flip180()
{
    Preset p;
    p.name = "flip180";
    p.title = "A 180 degree flip about a diagonal axis";
    p.description =
        "The book turns 180 deg about (1, 1, 0). SLERP and NLERP follow the same great arc (NLERP "
        "slower at the ends, faster in the middle); Euler lerp between the derived xyz triples takes "
        "another path.";
    p.mesh = "book";
    p.track.keys = {axis_key(0, {0, 0, 1}, 0), axis_key(3, {1, 1, 0}, 180)};
    p.schemes = {kSlerp, kNlerp, kEulerXyz};
    return p;
}

Preset six_triples()
{
    Preset p;
    p.name = "six-triples";
    p.title = "Six Euler triples, one orientation";
    p.description =
        "Keys at the six xyz triples of the book turned 180 deg about z: (0, 0, 180), (0, 0, -180), "
        "(180, 180, 0), (180, -180, 0), (-180, 180, 0), (-180, -180, 0) deg. They are one orientation: "
        "SLERP stays put, Euler lerp tumbles between them.";
    p.mesh = "book";
    p.track.keys = {euler_key(0, 0, 0, 180),    euler_key(1, 0, 0, -180),   euler_key(2, 180, 180, 0),
                    euler_key(3, 180, -180, 0), euler_key(4, -180, 180, 0), euler_key(5, -180, -180, 0)};
    p.schemes = {kSlerp, kEulerXyz};
    return p;
}

Preset tour()
{
    Preset p;
    p.name = "tour";
    p.title = "A tour: squad against SLERP against Euler lerp";
    p.description =
        "Seven keys one second apart. Squad is smooth through the keys (C1); SLERP turns sharply at "
        "each key; Euler lerp of the xyz triples wanders between them.";
    p.mesh = "book";
    p.track.keys = {euler_key(0, 0, 0, 0),     euler_key(1, 90, 0, 0),   euler_key(2, 90, 60, 90),
                    euler_key(3, 0, 45, 180),  euler_key(4, -60, 30, 90), euler_key(5, -90, -40, 0),
                    euler_key(6, 0, 0, 0)};
    p.schemes = {kSquad, kSlerp, kEulerXyz};
    return p;
}

}  // namespace

const std::vector<Preset>& presets()
{
    static const std::vector<Preset> all{book(), gimbal_lock(), flip180(), six_triples(), tour()};
    return all;
}

const Preset& preset(const std::string& name)
{
    std::string known;
    for (const auto& p : presets()) {
        if (p.name == name)
            return p;
        known += (known.empty() ? "" : ", ") + p.name;
    }
    throw std::invalid_argument("unknown preset \"" + name + "\" (known: " + known + ")");
}

}  // namespace lqapp
