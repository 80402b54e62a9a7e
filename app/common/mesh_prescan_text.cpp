#include "common/mesh_prescan_text.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <system_error>

namespace lqapp::prescan {

void fail(const std::string& path, const std::string& problem) { throw MeshError(path + ": " + problem); }

std::string str(std::size_t n) { return std::to_string(n); }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

std::string at_line(std::size_t line_no) { return "line " + str(line_no) + ": "; }

std::string_view Tokens::next()
{
    skip();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && !(comments_ && text_[pos_] == '#'))
        ++pos_;
    return text_.substr(start, pos_ - start);
}

bool Tokens::line_has_more()
{
    while (pos_ < text_.size() && text_[pos_] != '\n' && is_space(text_[pos_]))
        ++pos_;
    return pos_ < text_.size() && text_[pos_] != '\n' && !(comments_ && text_[pos_] == '#');
}

void Tokens::skip()
{
    while (pos_ < text_.size()) {
        if (is_space(text_[pos_]))
            ++pos_;
        else if (comments_ && text_[pos_] == '#')
            while (pos_ < text_.size() && text_[pos_] != '\n')
                ++pos_;
        else
            break;
    }
}

bool parse_count(std::string_view token, std::size_t& out)
{
    unsigned long long v = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if (token.empty() || r.ec != std::errc() || r.ptr != token.data() + token.size())
        return false;
    if (v > static_cast<unsigned long long>(SIZE_MAX))
        return false;
    out = static_cast<std::size_t>(v);
    return true;
}

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The token without its sign character ('+' or '-'), and whether it was '-'.
std::string_view unsigned_part(std::string_view token, bool& negative)
{
    negative = !token.empty() && token[0] == '-';
    if (!token.empty() && (token[0] == '+' || token[0] == '-'))
        token.remove_prefix(1);
    return token;
}

}  // namespace

bool is_decimal_number(std::string_view token)
{
    bool negative = false;
    const std::string_view t = unsigned_part(token, negative);
    std::size_t i = 0, mantissa_digits = 0;
    while (i < t.size() && is_digit(t[i]))
        ++i, ++mantissa_digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (i < t.size() && is_digit(t[i]))
            ++i, ++mantissa_digits;
    }
    if (mantissa_digits == 0)
        return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-'))
            ++i;
        std::size_t exponent_digits = 0;
        while (i < t.size() && is_digit(t[i]))
            ++i, ++exponent_digits;
        if (exponent_digits == 0)
            return false;
    }
    return i == t.size();
}

bool parse_double(std::string_view token, double& out)
{
    if (!is_decimal_number(token))
        return false;
    // from_chars takes '-' but not '+'.
    if (token[0] == '+')
        token.remove_prefix(1);
    const auto r = std::from_chars(token.data(), token.data() + token.size(), out, std::chars_format::general);
    if (r.ec == std::errc::result_out_of_range) {
        // Too large, or too small: from_chars does not say which, the
        // exponent does (a mantissa of a few hundred digits aside).
        const std::size_t e = token.find_first_of("eE");
        if (e != std::string_view::npos && e + 1 < token.size() && token[e + 1] == '-') {
            out = token[0] == '-' ? -0.0 : 0.0;
            return true;
        }
        return false;
    }
    return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

bool parse_float(std::string_view token, float& out)
{
    if (!is_decimal_number(token))
        return false;
    std::string_view t = token[0] == '+' ? token.substr(1) : token;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), out, std::chars_format::general);
    if (r.ec == std::errc())
        return r.ptr == t.data() + t.size() && std::isfinite(out);
    if (r.ec != std::errc::result_out_of_range)
        return false;
    // from_chars reports both overflow and underflow as out of range; the
    // value as a double tells them apart (below 1 in magnitude: underflow,
    // which num_get reads as 0 or a subnormal without failing).
    double d = 0;
    if (!parse_double(token, d) || !(std::fabs(d) < 1.0))
        return false;
    out = static_cast<float>(d);
    return true;
}

bool parse_integer(std::string_view token, long long& out)
{
    bool negative = false;
    const std::string_view t = unsigned_part(token, negative);
    if (t.empty())
        return false;
    for (char c : t)
        if (!is_digit(c))
            return false;
    unsigned long long magnitude = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), magnitude);
    if (r.ec != std::errc() || magnitude > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
        return false;
    out = negative ? -static_cast<long long>(magnitude) : static_cast<long long>(magnitude);
    return true;
}

bool has_nul(const std::string& bytes) { return bytes.find('\0') != std::string::npos; }

void check_limits(const std::string& path, std::size_t vertices, std::size_t faces, const LoadOptions& limits,
                  const char* what)
{
    if (limits.max_vertices != 0 && vertices > limits.max_vertices)
        fail(path, std::string(what) + " " + str(vertices) + " vertices, more than the limit of " +
                       str(limits.max_vertices));
    if (limits.max_triangles != 0 && faces > limits.max_triangles)
        fail(path, std::string(what) + " " + str(faces) +
                       " faces (at least as many triangles), more than the limit of " + str(limits.max_triangles));
}

std::size_t need(const std::string& path, std::size_t count, std::size_t min_bytes, std::size_t available,
                 const std::string& element)
{
    if (min_bytes != 0 && count > available / min_bytes)
        fail(path, "header declares " + str(count) + " " + element + " but the file holds only " + str(available) +
                       " bytes after the header (truncated, or the count is wrong)");
    return available - count * min_bytes;
}

}  // namespace lqapp::prescan
