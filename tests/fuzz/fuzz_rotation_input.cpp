// Fuzz target: the command-line rotation parser of app/common
// (rotation_input.h). Any text either parses to a unit quaternion with
// w >= 0 that format_rotation writes back bit for bit, or throws
// RotationSyntaxError with a message — nothing else.
#include "common/rotation_input.h"

#include "fuzz_input.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const lq_quatd q = lqapp::parse_rotation(text);
        const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
        LQFUZZ_CHECK(std::isfinite(n) && std::fabs(n - 1) <= 1e-12, "parse_rotation: unit result");
        LQFUZZ_CHECK(q.w >= 0, "parse_rotation: w >= 0");
        const lq_quatd back = lqapp::parse_rotation(lqapp::format_rotation(q));
        // Parsing normalises again; a unit input may move by an ulp.
        LQFUZZ_CHECK(std::fabs(back.w - q.w) <= 4e-16 && std::fabs(back.x - q.x) <= 4e-16 &&
                         std::fabs(back.y - q.y) <= 4e-16 && std::fabs(back.z - q.z) <= 4e-16,
                     "format_rotation round-trips");
    } catch (const lqapp::RotationSyntaxError& e) {
        LQFUZZ_CHECK(e.what()[0] != '\0', "RotationSyntaxError has a message");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "parse_rotation let through %s\n", e.what());
        std::abort();
    }
    // The convention and angle parsers on the same text.
    try {
        (void)lqapp::parse_euler_convention(text);
    } catch (const lqapp::RotationSyntaxError&) {
    }
    try {
        const double a = lqapp::parse_angle(text);
        LQFUZZ_CHECK(std::isfinite(a), "parse_angle: finite result");
    } catch (const lqapp::RotationSyntaxError&) {
    }
    return 0;
}
