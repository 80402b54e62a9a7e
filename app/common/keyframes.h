// Keyframe tracks and the interpolation schemes the viewer compares and the
// verifier checks: SLERP, squad, nlerp (all through libquat) and linear
// interpolation of Euler angles in any of the 24 conventions (what an
// animator's Euler curves do).
#pragma once

#include <libquat/libquat.h>

#include <array>
#include <string>
#include <vector>

namespace lqapp {

struct Key {
    double time = 0;          // seconds; keys are sorted by strictly increasing time
    lq_quatd q{1, 0, 0, 0};   // the orientation (unit)
    // The Euler triple an animator typed, if any. Euler lerp uses it as is
    // (so a key authored as (0, 0, 360°) spins); otherwise the triple is
    // derived from q with lq_quatd_to_euler_closest to the previous key's.
    bool has_euler = false;
    lq_euler euler_convention = LQ_EULER_EXTRINSIC_XYZ;
    std::array<double, 3> euler{0, 0, 0};  // radians
};

enum class Scheme { Slerp, Squad, Nlerp, EulerLerp };

struct SchemeSpec {
    Scheme scheme = Scheme::Slerp;
    lq_euler convention = LQ_EULER_EXTRINSIC_XYZ;  // EulerLerp only
};

// "slerp", "squad", "nlerp", "euler:<conv>" (e.g. "euler:XYZ"); keywords
// case-insensitive, the convention case-sensitive (lower case extrinsic).
// Unknown text throws std::invalid_argument naming the valid forms. label
// is the text a view shows: "SLERP", "Squad", "NLERP", "Euler lerp (XYZ)".
SchemeSpec parse_scheme(const std::string& text);  // throws std::invalid_argument
std::string scheme_name(const SchemeSpec& spec);   // parse_scheme reads it back
std::string scheme_label(const SchemeSpec& spec);

struct Track {
    std::vector<Key> keys;

    double start_time() const;  // keys.front().time (0 for no keys)
    double end_time() const;
    // "" when usable (≥ 2 keys, strictly increasing finite times, unit
    // quaternions within 1e-9, and for keys with has_euler a valid
    // convention and finite angles), else a sentence naming the first
    // problem, e.g. "key 1 at time 0 is not after key 0 at time 0".
    std::string validate() const;
};

// The orientation of `track` at time t under `spec` (t clamped to the
// track's range; NaN counts as the start). Within the segment between keys
// i and i+1, u = (t − tᵢ)/(tᵢ₊₁ − tᵢ). Slerp/nlerp take the shorter arc
// between neighbouring keys; squad makes the keys hemisphere-continuous,
// then uses Shoemake's control points over the whole track
// (lq_quatd_squad_control, the end keys as their own missing neighbours):
// it passes through every key and is C¹ at keys evenly spaced in time.
// EulerLerp lerps the triples of euler_keys() and converts. At a key every
// scheme gives that key's rotation (possibly as −q). A track with one key
// is constant; with none, the identity. A track that fails validate() is
// sampled without crashing (equal times take the later key) but the
// result is unspecified; an invalid EulerLerp convention gives NaN.
lq_quatd sample(const Track& track, const SchemeSpec& spec, double t);

// The Euler triples used by EulerLerp for each key: the authored triple
// when the key has one in `convention` (used verbatim, so 0 → 360° spins a
// full turn), otherwise derived from q — the canonical triple for the first
// key, lq_quatd_to_euler_closest to the previous key's triple after that
// (so derived curves have no ±2π jumps). A triple authored in another
// convention is ignored for this one.
std::vector<std::array<double, 3>> euler_keys(const Track& track, lq_euler convention);

}  // namespace lqapp
