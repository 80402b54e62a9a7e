// Pieces shared by the per-format pre-scans (internal to lqapp_common):
// failing with a message that names the file, whitespace tokens, and
// reading numbers exactly as OpenMesh's text readers will.
//
// OpenMesh reads every text number with std::istream >> float (or int),
// whose grammar (libstdc++'s num_get) differs from std::from_chars: it
// takes a leading '+', stops inside a token ("1.5.3" reads as 1.5 and then
// .3, "0x10" as 0 and then garbage), refuses "inf" and "nan", and on a
// float that overflows stores FLT_MAX and sets failbit, after which every
// later read of the line leaves its variable untouched (uninitialised, or
// the previous vertex's value). So a number is accepted here only when the
// whole token is one decimal number that num_get reads completely and
// without failure: [+-]? (digits [. digits*] | . digits) ([eE] [+-]? digits)?
// and, for coordinates, finite once rounded to float (a value too small
// for float reads as 0 or a subnormal, which num_get accepts too).
#pragma once

#include "common/mesh_io.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace lqapp::prescan {

[[noreturn]] void fail(const std::string& path, const std::string& problem);

std::string str(std::size_t n);

// The blanks of a C++ stream in the classic locale (what >> skips).
bool is_space(char c);

// "line 12: " (1-based), the prefix of every line-numbered message.
std::string at_line(std::size_t line_no);

// Whitespace-separated tokens of a text; '#' starts a comment to the end of
// the line when `comments` is set.
class Tokens {
public:
    Tokens(std::string_view text, bool comments) : text_(text), comments_(comments) {}

    // The next token, or an empty view at the end.
    std::string_view next();
    // Whether a token follows on the current line (skips blanks only).
    bool line_has_more();
    std::size_t position() const { return pos_; }

private:
    void skip();

    std::string_view text_;
    bool comments_;
    std::size_t pos_ = 0;
};

// A non-negative decimal integer (digits only) that fits in size_t.
bool parse_count(std::string_view token, std::size_t& out);

// Whether the whole token has the shape of a number num_get reads in full
// (see the top of this file); says nothing about its range.
bool is_decimal_number(std::string_view token);

// A coordinate: is_decimal_number and finite as a float (rounded to
// nearest). Out-of-range-small values are accepted and read as 0 or a
// subnormal, as num_get does.
bool parse_float(std::string_view token, float& out);

// Any decimal number, read as a double (PLY's double properties and
// integer-valued properties); false for a token that is not
// is_decimal_number or overflows a double.
bool parse_double(std::string_view token, double& out);

// An optionally signed decimal integer (no point, no exponent), as
// num_get reads an int.
bool parse_integer(std::string_view token, long long& out);

bool has_nul(const std::string& bytes);

// Throws when a count exceeds the options' max_vertices / max_triangles;
// `what` is "header declares" or "the file holds".
void check_limits(const std::string& path, std::size_t vertices, std::size_t faces, const LoadOptions& limits,
                  const char* what);

// Each of `count` elements needs at least `min_bytes` bytes; checked by
// division so that a count near 2^64 cannot overflow. Returns the bytes
// left after them.
std::size_t need(const std::string& path, std::size_t count, std::size_t min_bytes, std::size_t available,
                 const std::string& element);

}  // namespace lqapp::prescan
