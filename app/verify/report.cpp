#include "verify/report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lqverify {

bool RunReport::passed() const
{
    for (const CheckResult& c : checks)
        if (!c.passed())
            return false;
    return !checks.empty();
}

double RunReport::rays_per_second() const { return trace_seconds > 0 ? double(rays) / trace_seconds : 0.0; }

std::string json_string(const std::string& text)
{
    std::string out = "\"";
    for (unsigned char ch : text) {
        switch (ch) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (ch < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(ch));
                out += buf;
            } else {
                out += char(ch);
            }
        }
    }
    return out + "\"";
}

std::string json_number(double x)
{
    if (!std::isfinite(x))
        return "null";
    char buf[40];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, x);
        if (std::strtod(buf, nullptr) == x)
            break;
    }
    return buf;
}

namespace {

void json_comparison(std::ostream& out, const std::string& check, const Comparison& c)
{
    const CompareStats& s = c.stats;
    out << "{\"name\":" << json_string(c.name) << ",\"check\":" << json_string(check)
        << ",\"a\":" << json_string(c.a) << ",\"b\":" << json_string(c.b) << ",\"rays\":" << s.rays
        << ",\"hits_a\":" << s.hits_a << ",\"hits_b\":" << s.hits_b << ",\"mismatches\":{\"hit_miss\":" << s.hit_miss
        << ",\"primitive\":" << s.primitive << ",\"distance\":" << s.distance << "}"
        << ",\"max_distance_difference\":" << json_number(s.max_distance_difference)
        << ",\"tolerance\":" << json_number(s.tolerance) << ",\"verdict\":" << json_string(verdict_name(c.verdict))
        << ",\"expected\":" << json_string(verdict_name(c.expected)) << ",\"images\":{";
    if (!c.images.empty())
        out << "\"a\":" << json_string(c.images.a) << ",\"b\":" << json_string(c.images.b)
            << ",\"diff\":" << json_string(c.images.diff);
    out << "}}";
}

}  // namespace

void write_json(std::ostream& out, const RunReport& r)
{
    out << "{\"verdict\":" << json_string(r.passed() ? "equal" : "different") << ",\"mode\":" << json_string(r.mode)
        << ",\"mesh\":{\"name\":" << json_string(r.mesh_name) << ",\"triangles\":" << r.triangles
        << ",\"radius\":" << json_number(r.radius) << "},\"resolution\":" << r.resolution << ",\"views\":" << r.views
        << ",\"comparisons\":[";
    bool first = true;
    for (const CheckResult& check : r.checks)
        for (const Comparison& c : check.comparisons) {
            if (!first)
                out << ",";
            first = false;
            json_comparison(out, check.name, c);
        }
    out << "],\"checks\":[";
    for (std::size_t i = 0; i < r.checks.size(); ++i) {
        const CheckResult& check = r.checks[i];
        out << (i ? "," : "") << "{\"name\":" << json_string(check.name)
            << ",\"passed\":" << (check.passed() ? "true" : "false") << ",\"comparisons\":[";
        for (std::size_t k = 0; k < check.comparisons.size(); ++k)
            out << (k ? "," : "") << json_string(check.comparisons[k].name);
        out << "],\"notes\":[";
        for (std::size_t k = 0; k < check.notes.size(); ++k)
            out << (k ? "," : "") << json_string(check.notes[k]);
        out << "],\"failures\":[";
        for (std::size_t k = 0; k < check.failures.size(); ++k)
            out << (k ? "," : "") << json_string(check.failures[k]);
        out << "]}";
    }
    out << "],\"rays\":" << r.rays << ",\"rays_per_second\":" << json_number(r.rays_per_second())
        << ",\"seconds\":" << json_number(r.seconds) << ",\"isa\":" << json_string(r.isa) << "}\n";
}

void write_text(std::ostream& out, const RunReport& r)
{
    char line[512];
    std::snprintf(line, sizeof line,
                  "quat-verify: mesh %s (%zu triangles, radius %.6g), %d views x %d x %d rays, tolerance %.3g x "
                  "radius, ISA %s\n",
                  r.mesh_name.c_str(), r.triangles, r.radius, r.views, r.resolution, r.resolution, r.tolerance,
                  r.isa.c_str());
    out << line;
    std::size_t passed = 0;
    for (const CheckResult& check : r.checks) {
        passed += check.passed();
        if (r.mode == "checks")
            out << "\ncheck " << check.name << ": " << (check.passed() ? "PASS" : "FAIL") << "\n";
        for (const Comparison& c : check.comparisons) {
            const CompareStats& s = c.stats;
            std::snprintf(line, sizeof line,
                          "  %-34s %-9s (expected %s)%s\n"
                          "      rays %zu, hits %zu / %zu, mismatches: hit/miss %zu, triangle %zu, distance %zu; "
                          "max |t_a - t_b| = %.3g x radius\n",
                          c.name.c_str(), verdict_name(c.verdict), verdict_name(c.expected),
                          c.passed() ? "" : "  <-- FAILED", s.rays, s.hits_a, s.hits_b, s.hit_miss, s.primitive,
                          s.distance, s.max_distance_difference);
            out << line << "      a: " << c.a << "\n      b: " << c.b << "\n";
            if (!c.images.empty())
                out << "      images: " << c.images.a << ", " << c.images.b << ", " << c.images.diff << "\n";
        }
        for (const std::string& note : check.notes)
            out << "  note: " << note << "\n";
        for (const std::string& failure : check.failures)
            out << "  FAILED: " << failure << "\n";
    }
    std::snprintf(line, sizeof line, "\nverdict: %s", r.passed() ? "equal" : "different");
    out << line;
    if (r.mode == "checks")
        out << " (" << passed << " of " << r.checks.size() << " checks pass)";
    std::snprintf(line, sizeof line, "; %zu rays in %.3f s (%.3g rays/s), total %.3f s\n", r.rays, r.trace_seconds,
                  r.rays_per_second(), r.seconds);
    out << line;
}

}  // namespace lqverify
