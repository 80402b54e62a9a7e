// Named keyframe tracks that tell the paper's story; shared by the viewer
// (its Presets menu and default scene) and the verifier's named checks.
#pragma once

#include "common/keyframes.h"

#include <string>
#include <vector>

namespace lqapp {

struct Preset {
    std::string name;         // "book", "gimbal-lock", "flip180", "six-triples", "tour"
    std::string title;        // one line for menus
    std::string description;  // what to look at
    std::string mesh;         // built-in mesh to show it on
    Track track;
    std::vector<SchemeSpec> schemes;  // the views, left to right
};

// In menu order; the first is the default scene: the book from its home to
// its finish orientation (paper §4.3) along keys that pass near gimbal lock,
// SLERP against Euler lerp (XYZ).
//
// Keys given as Euler triples are extrinsic "xyz" (the paper's α about x,
// β about y, γ about z, about the fixed axes), in degrees here, authored
// (has_euler) so Euler lerp uses them as typed:
//   "book"        mesh book; t = 0, 1.5, 3, 4.5 s: (0, 0, 0) home, the
//                 paper's general key (90, 60, 90), (90, 85, 135) 5° from
//                 the lock, (0, 0, 180) the finish (180° about z, as in
//                 paper_tour). Schemes: slerp, euler:xyz.
//   "gimbal-lock" mesh gimbal; t = 0, 1.5, 3: (0, 0, 0), (30, 45, 30),
//                 (60, 90, 60) — β reaches 90°, where α and γ cancel and
//                 the last key is 90° about y alone. Schemes: slerp,
//                 euler:xyz.
//   "flip180"     mesh book; t = 0, 3: identity → 180° about (1, 1, 0),
//                 given as quaternions (Euler triples derived). Schemes:
//                 slerp, nlerp, euler:xyz.
//   "six-triples" mesh book; t = 0..5 s: (0, 0, 180), (0, 0, −180),
//                 (180, 180, 0), (180, −180, 0), (−180, 180, 0),
//                 (−180, −180, 0) — one orientation six times: SLERP stays
//                 put, Euler lerp tumbles. Schemes: slerp, euler:xyz.
//   "tour"        mesh book; seven keys one second apart: (0, 0, 0),
//                 (90, 0, 0), (90, 60, 90), (0, 45, 180), (−60, 30, 90),
//                 (−90, −40, 0), (0, 0, 0). Schemes: squad, slerp, euler:xyz.
const std::vector<Preset>& presets();

// The preset called `name`; throws std::invalid_argument naming the known ones.
const Preset& preset(const std::string& name);

}  // namespace lqapp
