#include "common/rotation_input.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace lqapp {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string trim(const std::string& s)
{
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
        return "";
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

std::string lower(std::string s)
{
    for (char& c : s)
        if (c >= 'A' && c <= 'Z')
            c = static_cast<char>(c - 'A' + 'a');
    return s;
}

bool ends_with(const std::string& s, const std::string& suffix)
{
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> split(const std::string& s, char sep)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const auto pos = s.find(sep, start);
        parts.push_back(trim(s.substr(start, pos == std::string::npos ? std::string::npos : pos - start)));
        if (pos == std::string::npos)
            return parts;
        start = pos + 1;
    }
}

// A plain decimal number, the whole token, finite. std::from_chars does
// not depend on the locale (a Qt application sets LC_NUMERIC from the
// environment, where strtod would want "1,5").
double parse_number(const std::string& token)
{
    if (token.empty())
        throw RotationSyntaxError("a number is missing");
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (*first == '+')
        ++first;
    double value = 0;
    const auto result = std::from_chars(first, last, value, std::chars_format::general);
    if (first == last || result.ec == std::errc::invalid_argument || result.ptr != last)
        throw RotationSyntaxError("\"" + token + "\" is not a number");
    if (result.ec == std::errc::result_out_of_range || !std::isfinite(value))
        throw RotationSyntaxError("\"" + token + "\" is not a finite number");
    return value;
}

std::vector<double> parse_numbers(const std::string& list, bool angles)
{
    std::vector<double> values;
    for (const auto& token : split(list, ','))
        values.push_back(angles ? parse_angle(token) : parse_number(token));
    return values;
}

void expect_count(const std::vector<double>& v, std::size_t n, const std::string& form)
{
    if (v.size() != n)
        throw RotationSyntaxError(form + " takes " + std::to_string(n) + " numbers, not " +
                                  std::to_string(v.size()));
}

// w >= 0, and for w == 0 the first non-zero of x, y, z positive (as
// libquat's conversions do), so equal rotations print alike.
lq_quatd canonical_sign(lq_quatd q)
{
    const double lead = q.w != 0 ? q.w : q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
    return lead < 0 ? lq_quatd_neg(q) : q;
}

lq_quatd from_quat(const std::vector<double>& v)
{
    expect_count(v, 4, "quat:");
    lq_quatd q = lq_quatd_make(v[0], v[1], v[2], v[3]);
    const double n2 = lq_quatd_norm2(q);
    if (lq_quatd_norm(q) == 0)
        throw RotationSyntaxError("the zero quaternion is not a rotation");
    // Already unit to rounding: kept as typed, so the text of
    // format_rotation reads back bit for bit.
    if (!(std::fabs(n2 - 1) <= 4 * std::numeric_limits<double>::epsilon())) {
        if (lq_quatd_normalize_checked(q, &q) != LQ_OK)
            throw RotationSyntaxError("the quaternion cannot be normalised");
    }
    return canonical_sign(q);
}

lq_quatd from_axis(const std::string& list)
{
    const auto parts = split(list, ',');
    if (parts.size() != 4)
        throw RotationSyntaxError("axis: takes 4 numbers (x, y, z, angle), not " + std::to_string(parts.size()));
    const lq_vec3d axis{parse_number(parts[0]), parse_number(parts[1]), parse_number(parts[2])};
    const double angle = parse_angle(parts[3]);
    lq_quatd q;
    const lq_status st = lq_quatd_from_axis_angle_checked(axis, angle, &q);
    if (st == LQ_ERR_ZERO_NORM)
        throw RotationSyntaxError("the rotation axis is zero");
    if (st != LQ_OK)
        throw RotationSyntaxError(std::string("axis: ") + lq_status_message(st));
    return canonical_sign(q);
}

lq_quatd from_rotvec(const std::vector<double>& v)
{
    expect_count(v, 3, "rotvec:");
    return canonical_sign(lq_quatd_from_rotvec(lq_vec3d{v[0], v[1], v[2]}));
}

lq_quatd from_euler(const std::string& rest)
{
    const auto colon = rest.find(':');
    if (colon == std::string::npos)
        throw RotationSyntaxError("euler: needs a convention and three angles, e.g. euler:xyz:90deg,0,0");
    const lq_euler conv = parse_euler_convention(trim(rest.substr(0, colon)));
    const auto a = parse_numbers(rest.substr(colon + 1), true);
    expect_count(a, 3, "euler:");
    const double angles[3] = {a[0], a[1], a[2]};
    return canonical_sign(lq_quatd_from_euler(angles, conv));
}

std::string number_text(double v)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 17);
    return std::string(buf, r.ptr);
}

lq_quatd from_matrix(const std::vector<double>& v)
{
    expect_count(v, 9, "matrix:");
    lq_mat3d m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m.m[r][c] = v[static_cast<std::size_t>(3 * r + c)];
    double err = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            double dot = 0;
            for (int k = 0; k < 3; ++k)
                dot += m.m[k][r] * m.m[k][c];
            err = std::max(err, std::fabs(dot - (r == c ? 1.0 : 0.0)));
        }
    const double det = m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
                       m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
                       m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
    if (!(err <= 1e-6) || !(det > 0))
        throw RotationSyntaxError("the matrix is not a rotation: max |M^T M - I| = " + number_text(err) +
                                  " (at most 1e-6 allowed), det = " + number_text(det) + " (must be > 0)");
    return canonical_sign(lq_mat3d_to_quat_orthonormalize(m));
}

lq_quatd parse_bare_list(const std::string& text)
{
    const auto count = split(text, ',').size();
    if (count == 4)
        return from_quat(parse_numbers(text, false));
    if (count == 3)
        return from_rotvec(parse_numbers(text, true));
    if (count == 9)
        return from_matrix(parse_numbers(text, false));
    throw RotationSyntaxError("a bare list needs 4 (quaternion), 3 (rotation vector) or 9 (matrix) numbers, not " +
                              std::to_string(count));
}

lq_quatd parse_rotation_body(const std::string& text)
{
    if (text.empty())
        throw RotationSyntaxError("the text is empty");
    const auto colon = text.find(':');
    if (colon == std::string::npos) {
        if (lower(text) == "identity")
            return lq_quatd_identity();
        const char c = text[0];
        const bool numeric = (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
        if (!numeric)
            throw RotationSyntaxError("unknown form \"" + text +
                                      "\" (expected quat:, axis:, rotvec:, euler:, matrix:, identity or a list of numbers)");
        return parse_bare_list(text);
    }
    const std::string keyword = lower(trim(text.substr(0, colon)));
    const std::string rest = text.substr(colon + 1);
    if (keyword == "quat")
        return from_quat(parse_numbers(rest, false));
    if (keyword == "axis")
        return from_axis(rest);
    if (keyword == "rotvec")
        return from_rotvec(parse_numbers(rest, true));
    if (keyword == "euler")
        return from_euler(rest);
    if (keyword == "matrix")
        return from_matrix(parse_numbers(rest, false));
    if (keyword == "identity") {
        if (!trim(rest).empty())
            throw RotationSyntaxError("identity takes no numbers");
        return lq_quatd_identity();
    }
    throw RotationSyntaxError("unknown keyword \"" + keyword +
                              "\" (expected quat, axis, rotvec, euler, matrix or identity)");
}

}  // namespace

lq_quatd parse_rotation(const std::string& text)
{
    try {
        return parse_rotation_body(trim(text));
    } catch (const RotationSyntaxError& e) {
        throw RotationSyntaxError("cannot read rotation \"" + text + "\": " + e.what());
    }
}

lq_euler parse_euler_convention(const std::string& name)
{
    lq_euler conv;
    if (lq_euler_parse(name.c_str(), &conv) == LQ_OK && name.size() == 3)
        return conv;
    std::string known;
    for (int i = 0; i < LQ_EULER_COUNT; ++i)
        known += std::string(i ? " " : "") + lq_euler_name(static_cast<lq_euler>(i));
    throw RotationSyntaxError("unknown Euler convention \"" + name + "\" (lower case is extrinsic, upper case intrinsic: " +
                              known + ")");
}

double parse_angle(const std::string& text)
{
    const std::string t = trim(text);
    const std::string l = lower(t);
    // The degree sign in UTF-8.
    static const std::string degree_sign = "\xC2\xB0";
    if (ends_with(l, "deg"))
        return parse_number(trim(t.substr(0, t.size() - 3))) / 180.0 * kPi;
    if (ends_with(t, degree_sign))
        return parse_number(trim(t.substr(0, t.size() - degree_sign.size()))) / 180.0 * kPi;
    if (ends_with(l, "rad"))
        return parse_number(trim(t.substr(0, t.size() - 3)));
    return parse_number(t);
}

std::string format_rotation(lq_quatd q)
{
    return "quat:" + number_text(q.w) + "," + number_text(q.x) + "," + number_text(q.y) + "," + number_text(q.z);
}

}  // namespace lqapp
