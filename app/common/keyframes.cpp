#include "common/keyframes.h"

#include "common/rotation_input.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lqapp {

namespace {

std::string lower(std::string s)
{
    for (char& c : s)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    return s;
}

// The segment [keys[i], keys[i+1]] holding t and the fraction u in [0, 1]
// along it. Needs at least two keys.
void locate(const Track& track, double t, std::size_t& i, double& u)
{
    const auto& k = track.keys;
    const auto after = std::upper_bound(k.begin() + 1, k.end() - 1, t,
                                        [](double value, const Key& key) { return value < key.time; });
    i = static_cast<std::size_t>(after - k.begin()) - 1;
    const double dt = k[i + 1].time - k[i].time;
    // A zero or negative interval only occurs in a track that fails
    // validate(); take the later key rather than divide by zero.
    u = dt > 0 ? (t - k[i].time) / dt : 1.0;
    u = std::clamp(u, 0.0, 1.0);
}

lq_quatd sample_squad(const Track& track, std::size_t i, double u)
{
    std::vector<lq_quatd> q;
    q.reserve(track.keys.size());
    for (const auto& key : track.keys)
        q.push_back(key.q);
    // Squad's inner slerps keep signs, so the keys go into one hemisphere
    // chain first (libquat's interp.h).
    lq_quatd_make_continuous(q.data(), q.size());
    const std::size_t last = q.size() - 1;
    auto control = [&](std::size_t j) {
        return lq_quatd_squad_control(q[j == 0 ? 0 : j - 1], q[j], q[j == last ? last : j + 1]);
    };
    return lq_quatd_squad(q[i], control(i), control(i + 1), q[i + 1], u);
}

}  // namespace

SchemeSpec parse_scheme(const std::string& text)
{
    const std::string l = lower(text);
    if (l == "slerp")
        return {Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ};
    if (l == "squad")
        return {Scheme::Squad, LQ_EULER_EXTRINSIC_XYZ};
    if (l == "nlerp")
        return {Scheme::Nlerp, LQ_EULER_EXTRINSIC_XYZ};
    if (l.rfind("euler:", 0) == 0) {
        try {
            return {Scheme::EulerLerp, parse_euler_convention(text.substr(6))};
        } catch (const RotationSyntaxError& e) {
            throw std::invalid_argument("unknown scheme \"" + text + "\": " + e.what());
        }
    }
    throw std::invalid_argument("unknown scheme \"" + text +
                                "\" (expected slerp, squad, nlerp or euler:<convention>, e.g. euler:xyz)");
}

std::string scheme_name(const SchemeSpec& spec)
{
    switch (spec.scheme) {
    case Scheme::Slerp: return "slerp";
    case Scheme::Squad: return "squad";
    case Scheme::Nlerp: return "nlerp";
    case Scheme::EulerLerp: return std::string("euler:") + lq_euler_name(spec.convention);
    }
    return "slerp";
}

std::string scheme_label(const SchemeSpec& spec)
{
    switch (spec.scheme) {
    case Scheme::Slerp: return "SLERP";
    case Scheme::Squad: return "Squad";
    case Scheme::Nlerp: return "NLERP";
    case Scheme::EulerLerp: return std::string("Euler lerp (") + lq_euler_name(spec.convention) + ")";
    }
    return "SLERP";
}

double Track::start_time() const { return keys.empty() ? 0.0 : keys.front().time; }
double Track::end_time() const { return keys.empty() ? 0.0 : keys.back().time; }

std::string Track::validate() const
{
    std::ostringstream msg;
    if (keys.size() < 2) {
        msg << "a track needs at least 2 keys, this one has " << keys.size();
        return msg.str();
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const Key& k = keys[i];
        if (!std::isfinite(k.time)) {
            msg << "key " << i << " has a non-finite time";
            return msg.str();
        }
        if (i > 0 && !(k.time > keys[i - 1].time)) {
            msg << "key " << i << " at time " << k.time << " is not after key " << i - 1 << " at time "
                << keys[i - 1].time;
            return msg.str();
        }
        if (!lq_quatd_is_unit(k.q, 1e-9)) {
            msg << "key " << i << " has a quaternion of length " << lq_quatd_norm(k.q) << ", not 1";
            return msg.str();
        }
        if (k.has_euler) {
            if (!lq_euler_is_valid(k.euler_convention)) {
                msg << "key " << i << " has an invalid Euler convention (" << static_cast<int>(k.euler_convention)
                    << ")";
                return msg.str();
            }
            for (double a : k.euler)
                if (!std::isfinite(a)) {
                    msg << "key " << i << " has a non-finite Euler angle";
                    return msg.str();
                }
        }
    }
    return "";
}

std::vector<std::array<double, 3>> euler_keys(const Track& track, lq_euler convention)
{
    std::vector<std::array<double, 3>> out;
    out.reserve(track.keys.size());
    for (std::size_t i = 0; i < track.keys.size(); ++i) {
        const Key& key = track.keys[i];
        if (key.has_euler && key.euler_convention == convention) {
            out.push_back(key.euler);
            continue;
        }
        std::array<double, 3> a{0, 0, 0};
        if (i == 0)
            lq_quatd_to_euler(key.q, convention, a.data(), nullptr);
        else
            lq_quatd_to_euler_closest(key.q, convention, out.back().data(), a.data(), nullptr);
        out.push_back(a);
    }
    return out;
}

lq_quatd sample(const Track& track, const SchemeSpec& spec, double t)
{
    const auto& k = track.keys;
    if (k.empty())
        return lq_quatd_identity();
    if (k.size() == 1)
        return k.front().q;
    // Clamp to the track's range; NaN counts as its start.
    if (!(t > k.front().time))
        t = k.front().time;
    if (t > k.back().time)
        t = k.back().time;
    std::size_t i = 0;
    double u = 0;
    locate(track, t, i, u);
    switch (spec.scheme) {
    case Scheme::Slerp: return lq_quatd_slerp(k[i].q, k[i + 1].q, u);
    case Scheme::Nlerp: return lq_quatd_nlerp(k[i].q, k[i + 1].q, u);
    case Scheme::Squad: return sample_squad(track, i, u);
    case Scheme::EulerLerp: {
        const auto e = euler_keys(track, spec.convention);
        double a[3];
        for (int c = 0; c < 3; ++c)
            a[c] = e[i][c] + (e[i + 1][c] - e[i][c]) * u;
        return lq_quatd_from_euler(a, spec.convention);
    }
    }
    return k[i].q;
}

}  // namespace lqapp
