// STL pre-scan.
//
// Binary or ASCII: decided as OpenMesh 9's own check does when it opens an
// .stl file (its check_stl_type): binary exactly when the file's size is
// 84 + 50·n for the signed 32-bit count n at byte 80 (so a count of 2^31
// or more is never binary), whatever the header says ("solid" starts many
// binary headers); anything else is ASCII. Binary: every coordinate
// finite (OpenMesh merges corners by position, and a NaN corner would be
// merged into some other vertex rather than reported).
//
// ASCII: OpenMesh's reader works line by line: it ignores every line
// except one containing "facet normal" (whose three normal components it
// reads) and one containing "outer" or "OUTER", after which it takes the
// NEXT THREE LINES, whatever they are, as "<word> x y z" read with
// >> float. A vertex line that is missing, blank, short or malformed (a
// bad number, a float beyond FLT_MAX, "1.5.3") leaves coordinates as the
// previous vertex had them or uninitialised (valgrind saw OpenMesh use
// them on a flipped byte that turned "   vertex 0 0 0" into " 9 vertex 0 0
// 0"), and the word "outer" inside a solid's name starts a facet of its
// own. So this accepts exactly the grammar that reader gets right:
//
//   solid [NAME]
//   { facet normal N N N
//     outer loop
//     vertex X Y Z        three times, on the three lines right after
//     endloop
//     endfacet }          at least once
//   endsolid [NAME]
//
// one statement per line, blank lines allowed except inside a loop, only
// blanks after endsolid; every number a whole-token decimal that is a
// finite float (mesh_prescan_text.h); keywords all lower case or all upper
// case (OpenMesh looks for "outer" and "OUTER" only); NAME free text
// without "outer", "OUTER" or "facet normal" and without control bytes;
// lines end with "\n" or "\r\n" (a lone "\r" would hide every line from
// getline). A facet with two corners at the same position (within
// FLT_MIN, OpenMesh's merge tolerance) is refused too: OpenMesh drops it.
#include "common/mesh_prescan_formats.h"
#include "common/mesh_prescan_text.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace lqapp::prescan {

namespace {

std::uint32_t read_u32_le(const std::string& bytes, std::size_t at)
{
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
    return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

Declared scan_binary(const std::string& path, const std::string& bytes, std::size_t count, const LoadOptions& limits)
{
    Declared d;
    d.binary = true;
    d.faces = count;
    d.corners = 3 * count;
    if (d.faces == 0)
        fail(path, "the binary STL header declares no triangles");
    check_limits(path, 0, d.faces, limits, "header declares");
    for (std::size_t t = 0; t < d.faces; ++t)
        for (std::size_t k = 0; k < 9; ++k) {
            const std::uint32_t u = read_u32_le(bytes, 84 + 50 * t + 12 + 4 * k);
            float f;
            std::memcpy(&f, &u, 4);
            if (!std::isfinite(f))
                fail(path, "triangle " + str(t) + " has a non-finite coordinate");
        }
    return d;
}

// One line of an ASCII STL, split into tokens.
struct Line {
    std::size_t number = 0;  // 1-based
    std::string_view text;   // without the line end
    std::vector<std::string_view> tokens;
    bool cut = false;        // ended by the end of the file, not a line end
};

class AsciiStl {
public:
    AsciiStl(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

    Declared scan(const LoadOptions& limits)
    {
        Line line;
        if (!next_nonblank(line) || !is_keyword(line.tokens[0], "solid"))
            fail(path_, first_line_problem());
        check_name(line);
        Declared d;
        for (;;) {
            if (!next_nonblank(line))
                fail(path_, d.faces == 0 ? std::string("the ASCII STL holds no facets (and no \"endsolid\" line)")
                                         : "truncated: the ASCII STL ends after " + str(d.faces) +
                                               " facets without an \"endsolid\" line");
            if (is_keyword(line.tokens[0], "endsolid")) {
                check_name(line);
                break;
            }
            facet(line);
            ++d.faces;
            if (limits.max_triangles != 0 && d.faces > limits.max_triangles)
                check_limits(path_, 0, d.faces, limits, "the file holds");
        }
        if (next_nonblank(line))
            fail(path_, at_line(line.number) + "expected nothing after \"endsolid\", found \"" +
                            std::string(line.text) + "\" (one solid per file)");
        if (d.faces == 0)
            fail(path_, "the ASCII STL holds no facets");
        d.corners = 3 * d.faces;
        return d;
    }

private:
    // "facet normal N N N" (already read into `line`) through "endfacet".
    void facet(const Line& first)
    {
        expect(first, {"facet", "normal"}, 3, "\"facet normal nx ny nz\" or \"endsolid\"");
        Line line;
        if (!next_nonblank(line))
            fail(path_, "truncated: the file ends inside a facet (expected \"outer loop\")");
        expect(line, {"outer", "loop"}, 0, "\"outer loop\"");
        float corner[3][3];
        std::size_t corner_line[3] = {0, 0, 0};
        for (int k = 0; k < 3; ++k) {
            // OpenMesh takes the three lines right after "outer loop".
            if (!next_line(line) || line.tokens.empty())
                fail(path_, at_line(line.number) + "expected \"vertex x y z\" (corner " + str(k + 1) +
                                " of 3) right after \"outer loop\"" +
                                (line.tokens.empty() && !at_end() ? ", found a blank line" : ", found the end of the file"));
            expect(line, {"vertex"}, 3, "\"vertex x y z\" (corner " + str(k + 1) + " of 3)", corner[k]);
            corner_line[k] = line.number;
        }
        for (int a = 0; a < 3; ++a)
            for (int b = a + 1; b < 3; ++b)
                if (same_position(corner[a], corner[b]))
                    fail(path_, at_line(corner_line[b]) + "the facet's corners " + str(a + 1) + " and " + str(b + 1) +
                                    " are at the same position (a degenerate triangle, which OpenMesh drops)");
        if (!next_nonblank(line))
            fail(path_, "truncated: the file ends inside a facet (expected \"endloop\")");
        expect(line, {"endloop"}, 0, "\"endloop\"");
        if (!next_nonblank(line))
            fail(path_, "truncated: the file ends inside a facet (expected \"endfacet\")");
        expect(line, {"endfacet"}, 0, "\"endfacet\"");
    }

    // The line must be exactly `words` followed by `numbers` finite floats
    // (stored in `values` when given).
    void expect(const Line& line, std::initializer_list<const char*> words, std::size_t numbers,
                const std::string& expected, float* values = nullptr) const
    {
        const std::size_t n = words.size();
        bool ok = line.tokens.size() == n + numbers;
        std::size_t i = 0;
        for (const char* w : words) {
            ok = ok && is_keyword(line.tokens[i], w);
            ++i;
        }
        if (!ok)
            fail(path_, at_line(line.number) + (line.cut ? "truncated inside the line: " : "") + "expected " +
                            expected + ", found \"" + std::string(line.text) + "\"");
        for (std::size_t k = 0; k < numbers; ++k) {
            float v = 0;
            if (!parse_float(line.tokens[n + k], v))
                fail(path_, at_line(line.number) + (line.cut ? "truncated inside the line: " : "") + "\"" +
                                std::string(line.tokens[n + k]) +
                                "\" is not a finite number (expected " + expected + ")");
            if (values)
                values[k] = v;
        }
    }

    // Everything after the keyword of a solid or endsolid line is a name
    // OpenMesh ignores, unless it holds a word that starts a facet there.
    void check_name(const Line& line) const
    {
        for (const char* word : {"outer", "OUTER", "facet normal"})
            if (line.text.find(word) != std::string_view::npos)
                fail(path_, at_line(line.number) + "the solid's name contains \"" + word +
                                "\", which OpenMesh takes for the start of a facet");
    }

    static bool is_keyword(std::string_view token, const char* lower)
    {
        const std::size_t n = std::strlen(lower);
        if (token.size() != n)
            return false;
        bool all_lower = true, all_upper = true;
        for (std::size_t i = 0; i < n; ++i) {
            all_lower = all_lower && token[i] == lower[i];
            all_upper = all_upper && token[i] == static_cast<char>(lower[i] - 'a' + 'A');
        }
        return all_lower || all_upper;
    }

    // OpenMesh's merge test (CmpVec): every coordinate within FLT_MIN.
    static bool same_position(const float* a, const float* b)
    {
        for (int k = 0; k < 3; ++k)
            if (!(std::fabs(a[k] - b[k]) <= FLT_MIN))
                return false;
        return true;
    }

    bool at_end() const { return pos_ >= bytes_.size(); }

    // The next line, tokenised; false at the end of the file.
    bool next_line(Line& line)
    {
        line.tokens.clear();
        line.text = std::string_view();
        line.cut = false;
        line.number = line_no_ + 1;
        if (at_end())
            return false;
        const std::size_t end = std::min(bytes_.find('\n', pos_), bytes_.size());
        std::string_view text(bytes_.data() + pos_, end - pos_);
        line.cut = end == bytes_.size();
        pos_ = end + 1;
        line.number = ++line_no_;
        if (!text.empty() && text.back() == '\r')
            text.remove_suffix(1);
        for (char c : text) {
            if (c == '\r')
                fail(path_, at_line(line_no_) + "a carriage return not followed by a line feed "
                                                "(only \"\\n\" and \"\\r\\n\" line ends are read)");
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
                fail(path_, at_line(line_no_) + "holds a control byte (" +
                                std::to_string(static_cast<unsigned char>(c)) + "), not ASCII STL text");
        }
        line.text = text;
        Tokens t(text, false);
        for (std::string_view tok = t.next(); !tok.empty(); tok = t.next())
            line.tokens.push_back(tok);
        return true;
    }

    bool next_nonblank(Line& line)
    {
        while (next_line(line))
            if (!line.tokens.empty())
                return true;
        return false;
    }

    std::string first_line_problem() const
    {
        const std::size_t size = bytes_.size();
        std::string why = "not an ASCII STL (it does not start with \"solid\")";
        if (size < 84)
            return why + ", and too short for a binary STL (" + str(size) + " bytes, at least 84 needed)";
        const std::uint64_t n = read_u32_le(bytes_, 80);
        return why + ", and not a binary STL: its header declares " + std::to_string(n) + " triangles, needing " +
               std::to_string(84 + 50 * n) + " bytes, but the file holds " + str(size) + " bytes";
    }

    const std::string& path_;
    const std::string& bytes_;
    std::size_t pos_ = 0;
    std::size_t line_no_ = 0;
};

}  // namespace

Declared scan_stl(const std::string& path, const std::string& bytes, const LoadOptions& limits)
{
    const std::size_t size = bytes.size();
    if (size >= 84) {
        const std::uint32_t count = read_u32_le(bytes, 80);
        if (count < 0x80000000u && size == 84 + 50 * std::uint64_t(count))
            return scan_binary(path, bytes, count, limits);
    }
    if (has_nul(bytes)) {
        const std::string why = size < 84 ? "too short for a binary STL (" + str(size) + " bytes, at least 84 needed)"
                                          : "not a binary STL: its header declares " +
                                                std::to_string(read_u32_le(bytes, 80)) + " triangles, needing " +
                                                std::to_string(84 + 50 * std::uint64_t(read_u32_le(bytes, 80))) +
                                                " bytes, but the file holds " + str(size) + " bytes";
        fail(path, "holds binary data (a NUL byte), so it is not an ASCII STL, and it is " + why);
    }
    return AsciiStl(path, bytes).scan(limits);
}

}  // namespace lqapp::prescan
