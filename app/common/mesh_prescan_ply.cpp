// PLY pre-scan. Accepts "ply", then "format ascii|binary_little_endian|
// binary_big_endian 1.0", "element NAME COUNT", "property TYPE NAME",
// "property list COUNT_TYPE ITEM_TYPE NAME", "comment ..." and "obj_info
// ..." lines, each with exactly the token count of its keyword and only
// printable text, ending with "end_header"; a "vertex" and a "face"
// element with non-zero counts. Then the body value by value in the
// declared types (ASCII: integers for integer types, parse_float /
// parse_double for float / double; binary: either byte order): x, y, z
// finite as floats, face lists of >= 3 indices of declared vertices.
// Why: OpenMesh's header parser can loop forever on a line with an
// unexpected token count or bytes, it allocates what the element counts
// declare (checked first against the bytes the properties need at
// least, and the limits), and it reports a truncated or garbled body as
// success.
#include "common/mesh_prescan_formats.h"
#include "common/mesh_prescan_text.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace lqapp::prescan {

namespace {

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
            if (t.empty())
                fail(path_, "truncated: the file ends before " + what);
            return ascii_value(t, type, what);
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
    // OpenMesh reads an integer property with >> int and a float one with
    // >> float: "3.5" as a list length would read as 3 and leave ".5" for
    // the next value, and a float beyond FLT_MAX fails the stream.
    double ascii_value(std::string_view t, const std::string& type, const std::string& what) const
    {
        const bool is_float = type == "float" || type == "float32";
        const bool is_double = type == "double" || type == "float64";
        if (!is_float && !is_double) {
            long long i = 0;
            if (!parse_integer(t, i))
                fail(path_, what + ": \"" + std::string(t) + "\" is not an integer (the property is " + type + ")");
            return static_cast<double>(i);
        }
        float f = 0;
        double v = 0;
        if (is_float ? !parse_float(t, f) : !parse_double(t, v))
            fail(path_, what + ": \"" + std::string(t) + "\" is not a finite " + type);
        return is_float ? f : v;
    }

    const std::string& path_;
    const std::string& bytes_;
    std::size_t pos_;
    int format_;
    bool big_endian_;
    Tokens tokens_;
};

void check_ply_body(const std::string& path, const std::string& bytes, std::size_t start, int format,
                    bool big_endian, const std::vector<PlyElement>& elements, std::size_t vertex_count,
                    std::size_t& corner_count)
{
    PlyBody body(path, bytes, start, format, big_endian);
    for (const auto& e : elements) {
        const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
        for (std::size_t item = 0; item < e.count; ++item) {
            const std::string where = e.name + " " + str(item);
            for (const auto& p : e.properties) {
                if (!p.list) {
                    const double v = body.value(p.type, where + ": property " + p.name);
                    // OpenMesh keeps positions as floats.
                    if (is_vertex && (p.name == "x" || p.name == "y" || p.name == "z") &&
                        !std::isfinite(static_cast<float>(v)))
                        fail(path, where + ": coordinate " + p.name + " is not a finite number");
                    continue;
                }
                const double n = body.value(p.count_type, where + " (list length)");
                const bool corners = is_face && (p.name == "vertex_indices" || p.name == "vertex_index");
                if (!(n >= 0) || n != std::floor(n) || (corners && n < 3))
                    fail(path, where + ": list length " + std::to_string(n) +
                                   (corners ? " (a face needs at least 3 corners)" : " is invalid"));
                if (corners)
                    corner_count += static_cast<std::size_t>(n);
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

}  // namespace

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
    check_ply_body(path, bytes, pos, format, big_endian, elements, d.vertices, d.corners);
    return d;
}

}  // namespace lqapp::prescan
