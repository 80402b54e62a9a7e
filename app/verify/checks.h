// The named checks: each reproduces one claim of the paper (Miller 2006)
// as ray-cast comparisons with an expected verdict. A check passes when
// every comparison's measured verdict is the expected one.
//
//   six-triples     the book's six Euler triples (0, 0, ±180°), (±180°, ±180°, 0)
//                   (extrinsic "xyz") against 180° about z → all equal
//   quat-vs-matrix  seeded random rotations: lq_batchd_rotate against
//                   lq_quatd_to_mat3 then M·v → equal
//   q-vs-minus-q    q against −q → equal
//   paper-matrices  the paper's printed Rx(α), Ry(β), Rz(γ) multiplied out
//                   against from_euler("xyz", α, −β, γ) → equal (and the naive
//                   from_euler("xyz", α, β, γ) → different: the paper's sign)
//   slerp-vs-euler  the "book" preset track: SLERP and Euler lerp at every
//                   key → equal; at the widest point of every segment → different
//   simd-vs-scalar  every supported ISA (lq_isa_force): batch rotate (float and
//                   double) against the scalar core's matrix path → equal
//   sensitivity     one moved vertex, a rotation off by 0.01°, "xyz" against
//                   "XYZ" for one triple → different
#pragma once

#include "verify/verifier.h"

#include <string>
#include <vector>

namespace lqverify {

struct CheckResult {
    std::string name;
    std::vector<Comparison> comparisons;
    std::vector<std::string> notes;  // measured facts beyond the comparisons
    // Claims that failed before any ray was cast (e.g. lq_isa_force did not
    // activate a supported ISA); each fails the check.
    std::vector<std::string> failures;

    // Every comparison as expected, no failure, and at least one comparison.
    bool passed() const
    {
        for (const Comparison& c : comparisons)
            if (!c.passed())
                return false;
        return failures.empty() && !comparisons.empty();
    }
};

struct CheckInfo {
    std::string name;
    std::string summary;  // one line for --list-checks
    CheckResult (*run)(Verifier&);
};

// In the order --paper runs them.
const std::vector<CheckInfo>& check_list();

// nullptr for an unknown name.
const CheckInfo* find_check(const std::string& name);

// Seed of the random rotations (fixed, so every run is the same).
constexpr unsigned long long kCheckSeed = 20061231ULL;

}  // namespace lqverify
