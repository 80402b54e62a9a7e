// The result of a run, written as text (for people) or as one JSON object
// (for the viewer and scripts; the schema is in quat-verify.1, JSON).
#pragma once

#include "verify/checks.h"

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace lqverify {

struct RunReport {
    std::string mode;  // "compare" (--a/--b) or "checks"
    std::string mesh_name;
    std::size_t triangles = 0;
    double radius = 0;
    int resolution = 0;
    int views = 0;
    double tolerance = 0;
    // Compare mode holds one CheckResult named "compare" with one comparison.
    std::vector<CheckResult> checks;
    double seconds = 0;        // wall time of the whole run
    std::size_t rays = 0;      // rays cast (both sides of every comparison)
    double trace_seconds = 0;  // time spent casting them
    std::string isa;           // lq_isa_name(lq_isa_active()) at the end of the run

    bool passed() const;             // every check passed
    double rays_per_second() const;  // rays / trace_seconds (0 when nothing was traced)
};

void write_text(std::ostream& out, const RunReport& report);
void write_json(std::ostream& out, const RunReport& report);

// JSON string literal (with the quotes) of UTF-8 text.
std::string json_string(const std::string& text);
// JSON number: shortest round-trip form; null for NaN and infinities.
std::string json_number(double x);

}  // namespace lqverify
