#include "common/mesh_prescan.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace lqapp::prescan {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& problem)
{
    throw MeshError(path + ": " + problem);
}

std::string str(std::size_t n) { return std::to_string(n); }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Whitespace-separated tokens of a text; '#' starts a comment to the end of
// the line when `comments` is set.
class Tokens {
public:
    Tokens(std::string_view text, bool comments) : text_(text), comments_(comments) {}

    // The next token, or an empty view at the end.
    std::string_view next()
    {
        skip();
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_]) && !(comments_ && text_[pos_] == '#'))
            ++pos_;
        return text_.substr(start, pos_ - start);
    }
    // Whether a token follows on the current line (skips blanks only).
    bool line_has_more()
    {
        while (pos_ < text_.size() && text_[pos_] != '\n' && is_space(text_[pos_]))
            ++pos_;
        return pos_ < text_.size() && text_[pos_] != '\n' && !(comments_ && text_[pos_] == '#');
    }
    std::size_t position() const { return pos_; }

private:
    void skip()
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

    std::string_view text_;
    bool comments_;
    std::size_t pos_ = 0;
};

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

bool parse_finite(std::string_view token, double& out)
{
    const char* first = token.data();
    const char* last = first + token.size();
    if (first != last && *first == '+')
        ++first;
    const auto r = std::from_chars(first, last, out, std::chars_format::general);
    return first != last && r.ec == std::errc() && r.ptr == last && std::isfinite(out);
}

bool has_nul(const std::string& bytes) { return bytes.find('\0') != std::string::npos; }

void check_limits(const std::string& path, std::size_t vertices, std::size_t faces, const LoadOptions& limits,
                  const char* what)
{
    if (limits.max_vertices != 0 && vertices > limits.max_vertices)
        fail(path, std::string(what) + " " + str(vertices) + " vertices, more than the limit of " +
                       str(limits.max_vertices));
    if (limits.max_triangles != 0 && faces > limits.max_triangles)
        fail(path, std::string(what) + " " + str(faces) + " faces (at least as many triangles), more than the limit of " +
                       str(limits.max_triangles));
}

// Each element needs at least `min_bytes` bytes; checks by division so that
// a count near 2^64 cannot overflow. Returns the bytes left after them.
std::size_t need(const std::string& path, std::size_t count, std::size_t min_bytes, std::size_t available,
                 const std::string& element)
{
    if (min_bytes != 0 && count > available / min_bytes)
        fail(path, "header declares " + str(count) + " " + element + " but the file holds only " + str(available) +
                       " bytes after the header (truncated, or the count is wrong)");
    return available - count * min_bytes;
}

// ---- OFF ------------------------------------------------------------------

// The lines after the counts: each vertex line starts with three finite
// coordinates, each face line with a corner count n >= 3 and n indices of
// declared vertices. OFF's optional colours after them are not checked.
void check_off_body(const std::string& path, const std::string& bytes, std::size_t start, const Declared& d)
{
    std::size_t pos = bytes.find('\n', start);
    pos = pos == std::string::npos ? bytes.size() : pos + 1;
    std::size_t vertex = 0, face = 0;
    while (pos < bytes.size() && face < d.faces) {
        const std::size_t end = std::min(bytes.find('\n', pos), bytes.size());
        Tokens t(std::string_view(bytes.data() + pos, end - pos), true);
        pos = end + 1;
        std::string_view first = t.next();
        if (first.empty())
            continue;  // blank or comment line
        if (vertex < d.vertices) {
            for (int k = 0; k < 3; ++k, first = t.next()) {
                double v = 0;
                if (!parse_finite(first, v))
                    fail(path, "vertex " + str(vertex) + ": coordinate \"" + std::string(first) +
                                   "\" is missing or not a finite number");
            }
            ++vertex;
            continue;
        }
        std::size_t n = 0;
        if (!parse_count(first, n) || n < 3)
            fail(path, "face " + str(face) + ": corner count \"" + std::string(first) + "\" is not an integer >= 3");
        for (std::size_t k = 0; k < n; ++k) {
            const std::string_view c = t.next();
            std::size_t index = 0;
            if (!parse_count(c, index))
                fail(path, "face " + str(face) + ": vertex index \"" + std::string(c) +
                               "\" is missing or not a non-negative integer (truncated?)");
            if (index >= d.vertices)
                fail(path, "face " + str(face) + " uses vertex " + str(index) + " of " + str(d.vertices));
        }
        ++face;
    }
    if (vertex < d.vertices || face < d.faces)
        fail(path, "truncated: header declares " + str(d.vertices) + " vertices and " + str(d.faces) +
                       " faces, the file holds " + str(vertex) + " and " + str(face));
}

Declared scan_off(const std::string& path, const std::string& bytes, const LoadOptions& limits)
{
    Tokens tokens(bytes, true);
    const std::string_view keyword = tokens.next();
    const bool off_suffix = keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF";
    if (!off_suffix || keyword.find_first_not_of("STCN4OFF") != std::string_view::npos ||
        keyword.find('4') != std::string_view::npos)
        fail(path, "does not start with an OFF header (\"OFF\", \"COFF\", \"NOFF\", \"STOFF\", ...)");
    if (tokens.line_has_more()) {
        Tokens probe = tokens;
        if (probe.next() == "BINARY")
            fail(path, "binary OFF is not supported; write it as ASCII OFF, PLY or STL");
    }
    std::size_t counts[3] = {0, 0, 0};
    const char* names[3] = {"vertex", "face", "edge"};
    for (int i = 0; i < 3; ++i) {
        const std::string_view t = tokens.next();
        if (!parse_count(t, counts[i]))
            fail(path, "the OFF header's " + std::string(names[i]) + " count \"" + std::string(t) +
                           "\" is not a non-negative integer");
    }
    // OpenMesh reads the body as a token stream after the three counts, so
    // anything more on the counts line shifts every later number (a face's
    // corner count read from the wrong token made it loop for billions of
    // corners); the line is checked here line by line, so it must end.
    if (tokens.line_has_more())
        fail(path, "the OFF header's counts line has more than the three counts (vertices faces edges)");
    Declared d;
    d.vertices = counts[0];
    d.faces = counts[1];
    if (d.vertices == 0 || d.faces == 0)
        fail(path, "header declares " + str(d.vertices) + " vertices and " + str(d.faces) +
                       " faces: a mesh needs at least one face");
    check_limits(path, d.vertices, d.faces, limits, "header declares");
    // Every number takes at least one digit and one separator: a vertex at
    // least 6 bytes ("0 0 0\n"), a face at least 8 ("3 0 1 2\n").
    std::size_t left = bytes.size() - tokens.position();
    left = need(path, d.vertices, 6, left, "vertices");
    need(path, d.faces, 8, left, "faces (after the vertices)");
    check_off_body(path, bytes, tokens.position(), d);
    return d;
}

// ---- PLY ------------------------------------------------------------------

std::size_t ply_type_size(std::string_view type)
{
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
        return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
        return 2;
    if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
        type == "float32")
        return 4;
    if (type == "double" || type == "float64")
        return 8;
    return 0;
}

struct PlyProperty {
    std::string name;
    bool list = false;
    std::string count_type;  // lists only
    std::string type;        // the scalar's type, or the list items' type
};

struct PlyElement {
    std::string name;
    std::size_t count = 0;
    std::size_t min_bytes = 0;
    std::vector<PlyProperty> properties;
};

// Reads the body value by value (ASCII tokens, or binary in either byte
// order), so that truncation, non-finite coordinates and face indices out
// of range are reported precisely before OpenMesh reads it.
class PlyBody {
public:
    PlyBody(const std::string& path, const std::string& bytes, std::size_t start, int format, bool big_endian)
        : path_(path), bytes_(bytes), pos_(start), format_(format), big_endian_(big_endian),
          tokens_(std::string_view(bytes).substr(start), false)
    {
    }

    // The next value of `type`, as a double (exact for every PLY integer).
    double value(const std::string& type, const std::string& what)
    {
        if (format_ == 0) {
            const std::string_view t = tokens_.next();
            double v = 0;
            if (t.empty())
                fail(path_, "truncated: the file ends before " + what);
            const char* first = t.data();
            if (*first == '+')
                ++first;
            const auto r = std::from_chars(first, t.data() + t.size(), v, std::chars_format::general);
            if (r.ec != std::errc() || r.ptr != t.data() + t.size())
                fail(path_, what + ": \"" + std::string(t) + "\" is not a number");
            return v;
        }
        const std::size_t size = ply_type_size(type);
        if (bytes_.size() - pos_ < size)
            fail(path_, "truncated: the file ends before " + what);
        unsigned char b[8];
        for (std::size_t i = 0; i < size; ++i)
            b[i] = static_cast<unsigned char>(bytes_[pos_ + (big_endian_ ? size - 1 - i : i)]);
        pos_ += size;
        std::uint64_t u = 0;
        for (std::size_t i = 0; i < size; ++i)
            u |= std::uint64_t(b[i]) << (8 * i);
        if (type == "float" || type == "float32") {
            float f;
            const auto u32 = static_cast<std::uint32_t>(u);
            std::memcpy(&f, &u32, 4);
            return f;
        }
        if (type == "double" || type == "float64") {
            double f;
            std::memcpy(&f, &u, 8);
            return f;
        }
        const bool is_signed = type == "char" || type == "int8" || type == "short" || type == "int16" ||
                               type == "int" || type == "int32";
        if (is_signed && size < 8 && (u >> (8 * size - 1)) != 0)
            return static_cast<double>(static_cast<std::int64_t>(u | (~std::uint64_t(0) << (8 * size))));
        return static_cast<double>(u);
    }

private:
    const std::string& path_;
    const std::string& bytes_;
    std::size_t pos_;
    int format_;
    bool big_endian_;
    Tokens tokens_;
};

void check_ply_body(const std::string& path, const std::string& bytes, std::size_t start, int format,
                    bool big_endian, const std::vector<PlyElement>& elements, std::size_t vertex_count)
{
    PlyBody body(path, bytes, start, format, big_endian);
    for (const auto& e : elements) {
        const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
        for (std::size_t item = 0; item < e.count; ++item) {
            const std::string where = e.name + " " + str(item);
            for (const auto& p : e.properties) {
                if (!p.list) {
                    const double v = body.value(p.type, where);
                    if (is_vertex && (p.name == "x" || p.name == "y" || p.name == "z") && !std::isfinite(v))
                        fail(path, where + ": coordinate " + p.name + " is not a finite number");
                    // OpenMesh's text reader stops at "nan" or "inf" in any
                    // property, so they cannot be read back at all.
                    if (format == 0 && !std::isfinite(v))
                        fail(path, where + ": property " + p.name + " is not a finite number");
                    continue;
                }
                const double n = body.value(p.count_type, where + " (list length)");
                const bool corners = is_face && (p.name == "vertex_indices" || p.name == "vertex_index");
                if (!(n >= 0) || n != std::floor(n) || (corners && n < 3))
                    fail(path, where + ": list length " + std::to_string(n) +
                                   (corners ? " (a face needs at least 3 corners)" : " is invalid"));
                for (double k = 0; k < n; ++k) {
                    const double index = body.value(p.type, where);
                    if (corners && !(index >= 0 && index < static_cast<double>(vertex_count)))
                        fail(path, where + " uses vertex " + std::to_string(static_cast<long long>(index)) + " of " +
                                       str(vertex_count));
                }
            }
        }
    }
}

Declared scan_ply(const std::string& path, const std::string& bytes, const LoadOptions& limits)
{
    std::size_t pos = 0;
    auto next_line = [&](std::string& line) {
        if (pos >= bytes.size())
            return false;
        const std::size_t end = bytes.find('\n', pos);
        line = bytes.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
        pos = end == std::string::npos ? bytes.size() : end + 1;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        return true;
    };
    std::string line;
    if (!next_line(line) || line != "ply")
        fail(path, "does not start with a PLY header (\"ply\")");
    // Without end_header the lines below would be misread as a cut header.
    if (bytes.find("end_header") == std::string::npos)
        fail(path, "the PLY header has no end_header line (truncated, or not a PLY file)");
    int format = -1;  // 0 ascii, 1 binary
    bool big_endian = false;
    std::vector<PlyElement> elements;
    bool ended = false;
    while (next_line(line)) {
        // OpenMesh's header parser can loop forever on unexpected bytes, so
        // the header is held to the grammar exactly: printable text, and
        // each line with the token count its keyword takes.
        for (char c : line)
            if (static_cast<unsigned char>(c) < 0x20 && c != '\t')
                fail(path, "the PLY header holds a control or binary byte (not a PLY file, or damaged)");
        std::size_t count = 0;
        for (Tokens all(line, false); !all.next().empty();)
            ++count;
        Tokens t(line, false);
        const std::string_view word = t.next();
        Tokens second(line, false);
        second.next();
        const bool is_list = word == "property" && second.next() == "list";
        const std::size_t expected = word == "end_header" ? 1
                                     : word == "format" || word == "element" ? 3
                                     : word == "property" ? (is_list ? 5 : 3)
                                                          : 0;
        if (expected != 0 && count != expected)
            fail(path, "PLY header line \"" + line + "\" is malformed");
        if (word == "end_header") {
            ended = true;
            break;
        }
        if (word == "format") {
            const std::string_view f = t.next();
            if (t.next() != "1.0")
                fail(path, "PLY header line \"" + line + "\" names a version other than 1.0");
            if (f == "ascii")
                format = 0;
            else if (f == "binary_little_endian" || f == "binary_big_endian") {
                format = 1;
                big_endian = f == "binary_big_endian";
            }
            else
                fail(path, "unknown PLY format \"" + std::string(f) + "\"");
        } else if (word == "element") {
            PlyElement e;
            e.name = std::string(t.next());
            const std::string_view c = t.next();
            if (e.name.empty() || !parse_count(c, e.count))
                fail(path, "PLY element line \"" + line + "\" has no valid count");
            elements.push_back(e);
        } else if (word == "property") {
            if (elements.empty())
                fail(path, "PLY property before any element");
            PlyElement& e = elements.back();
            const std::string_view type = t.next();
            if (type == "list") {
                const std::string count_type(t.next()), item_type(t.next());
                const std::size_t count_size = ply_type_size(count_type);
                const std::size_t item_size = ply_type_size(item_type);
                const std::string_view name = t.next();
                if (count_size == 0 || item_size == 0 || name.empty())
                    fail(path, "PLY property line \"" + line + "\" is malformed");
                // A face's vertex list has at least three entries.
                const std::size_t items = (e.name == "face" && (name == "vertex_indices" || name == "vertex_index")) ? 3 : 0;
                e.min_bytes += format == 1 ? count_size + items * item_size : 2 + 2 * items;
                e.properties.push_back({std::string(name), true, count_type, item_type});
            } else {
                const std::size_t size = ply_type_size(type);
                const std::string_view name = t.next();
                if (size == 0 || name.empty())
                    fail(path, "PLY property line \"" + line + "\" is malformed");
                e.min_bytes += format == 1 ? size : 2;
                e.properties.push_back({std::string(name), false, "", std::string(type)});
            }
        } else if (word != "comment" && word != "obj_info" && !word.empty()) {
            fail(path, "unexpected PLY header line \"" + line + "\"");
        }
    }
    if (!ended)
        fail(path, "the PLY header has no end_header line (truncated, or not a PLY file)");
    if (format < 0)
        fail(path, "the PLY header has no format line");
    Declared d;
    d.binary = format == 1;
    bool has_vertex = false, has_face = false;
    for (const auto& e : elements) {
        if (e.name == "vertex")
            d.vertices = e.count, has_vertex = true;
        if (e.name == "face")
            d.faces = e.count, has_face = true;
    }
    if (!has_vertex || !has_face || d.vertices == 0 || d.faces == 0)
        fail(path, "header declares " + str(d.vertices) + " vertices and " + str(d.faces) +
                       " faces: a mesh needs at least one face");
    check_limits(path, d.vertices, d.faces, limits, "header declares");
    std::size_t left = bytes.size() - pos;
    for (const auto& e : elements)
        left = need(path, e.count, e.min_bytes, left, e.name == "vertex" ? "vertices" : e.name == "face" ? "faces" : e.name + " elements");
    check_ply_body(path, bytes, pos, format, big_endian, elements, d.vertices);
    return d;
}

// ---- STL ------------------------------------------------------------------

bool starts_with_solid(const std::string& bytes)
{
    std::size_t i = 0;
    while (i < bytes.size() && is_space(bytes[i]))
        ++i;
    return bytes.compare(i, 5, "solid") == 0;
}

Declared scan_stl(const std::string& path, const std::string& bytes, const LoadOptions& limits)
{
    Declared d;
    const std::size_t size = bytes.size();
    std::uint64_t declared = 0;
    std::uint64_t binary_size = 0;
    if (size >= 84) {
        const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + 80;
        declared = std::uint64_t(b[0]) | std::uint64_t(b[1]) << 8 | std::uint64_t(b[2]) << 16 |
                   std::uint64_t(b[3]) << 24;
        binary_size = 84 + 50 * declared;
    }
    if (size >= 84 && size == binary_size) {
        d.binary = true;
        d.faces = static_cast<std::size_t>(declared);
        if (d.faces == 0)
            fail(path, "the binary STL header declares no triangles");
        // OpenMesh merges corners by position, and a NaN corner would be
        // merged into some other vertex rather than reported.
        for (std::size_t t = 0; t < d.faces; ++t)
            for (std::size_t k = 0; k < 9; ++k) {
                std::uint32_t u = 0;
                const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + 84 + 50 * t + 12 + 4 * k;
                u = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
                float f;
                std::memcpy(&f, &u, 4);
                if (!std::isfinite(f))
                    fail(path, "triangle " + str(t) + " has a non-finite coordinate");
            }
        check_limits(path, 0, d.faces, limits, "header declares");
        return d;
    }
    const std::string as_binary =
        size >= 84 ? "as a binary STL its header declares " + std::to_string(declared) + " triangles, needing " +
                         std::to_string(binary_size) + " bytes, but the file holds " + str(size) + " bytes"
                   : "too short for a binary STL (" + str(size) + " bytes, at least 84 needed)";
    if (!starts_with_solid(bytes))
        fail(path, as_binary);
    if (has_nul(bytes))
        fail(path, "starts with \"solid\" like an ASCII STL but holds binary data; " + as_binary);
    Tokens tokens(bytes, false);
    std::size_t facets = 0, ended = 0, vertices = 0;
    bool endsolid = false;
    for (std::string_view t = tokens.next(); !t.empty(); t = tokens.next()) {
        if (t == "facet")
            ++facets;
        else if (t == "endfacet")
            ++ended;
        else if (t == "vertex") {
            ++vertices;
            for (int k = 0; k < 3; ++k) {
                double v = 0;
                const std::string_view c = tokens.next();
                if (!parse_finite(c, v))
                    fail(path, "STL vertex coordinate \"" + std::string(c) + "\" is not a finite number");
            }
        } else if (t == "endsolid") {
            endsolid = true;
            break;
        }
    }
    if (facets == 0)
        fail(path, "the ASCII STL holds no facets");
    if (ended != facets || vertices != 3 * facets)
        fail(path, "the ASCII STL is truncated or malformed: " + str(facets) + " facets begun, " + str(ended) +
                       " ended, " + str(vertices) + " vertices (3 per facet expected)");
    if (!endsolid)
        fail(path, "the ASCII STL is truncated: no endsolid line");
    d.faces = facets;
    check_limits(path, 0, d.faces, limits, "the file holds");
    return d;
}

// ---- OBJ ------------------------------------------------------------------

Declared scan_obj(const std::string& path, const std::string& bytes, const LoadOptions& limits)
{
    if (has_nul(bytes))
        fail(path, "is not a text file (OBJ files are text)");
    Declared d;
    std::size_t pos = 0, line_no = 0;
    // Face indices are checked once all vertices are known (positive ones
    // may in principle refer forward).
    std::size_t max_index = 0, max_index_line = 0;
    while (pos < bytes.size()) {
        const std::size_t end = std::min(bytes.find('\n', pos), bytes.size());
        const std::string_view line(bytes.data() + pos, end - pos);
        pos = end + 1;
        ++line_no;
        Tokens t(line, true);
        const std::string_view word = t.next();
        const std::string where = "line " + str(line_no) + ": ";
        if (word == "v") {
            for (int k = 0; k < 3; ++k) {
                double v = 0;
                const std::string_view c = t.next();
                if (!parse_finite(c, v))
                    fail(path, where + "vertex coordinate \"" + std::string(c) +
                                   "\" is missing or not a finite number");
            }
            ++d.vertices;
        } else if (word == "f") {
            std::size_t corners = 0;
            for (std::string_view c = t.next(); !c.empty(); c = t.next()) {
                const std::string_view index = c.substr(0, c.find('/'));
                long long i = 0;
                const auto r = std::from_chars(index.data(), index.data() + index.size(), i);
                if (index.empty() || r.ec != std::errc() || r.ptr != index.data() + index.size() || i == 0)
                    fail(path, where + "face index \"" + std::string(c) + "\" is not a non-zero integer");
                if (i < 0) {
                    // Relative to the vertices read so far.
                    if (static_cast<unsigned long long>(-(i + 1)) >= d.vertices)
                        fail(path, where + "face index " + std::to_string(i) + " reaches before the first vertex (" +
                                       str(d.vertices) + " so far)");
                } else if (static_cast<unsigned long long>(i) > max_index) {
                    max_index = static_cast<std::size_t>(i);
                    max_index_line = line_no;
                }
                ++corners;
            }
            if (corners < 3)
                fail(path, where + "a face needs at least 3 vertices, this one has " + str(corners));
            ++d.faces;
        }
    }
    if (max_index > d.vertices)
        fail(path, "line " + str(max_index_line) + ": face uses vertex " + str(max_index) + " but the file has only " +
                       str(d.vertices) + " vertices");
    if (d.faces == 0)
        fail(path, "holds no faces (" + str(d.vertices) + " vertices, no \"f\" lines)");
    check_limits(path, d.vertices, d.faces, limits, "the file holds");
    return d;
}

}  // namespace

Declared scan(const std::string& path, const std::string& bytes, MeshFormat format, const LoadOptions& limits)
{
    switch (format) {
    case MeshFormat::Off: return scan_off(path, bytes, limits);
    case MeshFormat::Ply: return scan_ply(path, bytes, limits);
    case MeshFormat::Stl: return scan_stl(path, bytes, limits);
    case MeshFormat::Obj: return scan_obj(path, bytes, limits);
    case MeshFormat::Auto: break;
    }
    fail(path, "unknown mesh format");
}

}  // namespace lqapp::prescan
