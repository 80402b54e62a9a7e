// OBJ pre-scan. Accepts text (no NUL byte) of lines; '#' starts a comment.
// Checked: every "v" line has three coordinates (parse_float: OpenMesh
// reads them with >> float, and a malformed one leaves the vertex with
// the previous line's values); every "f" line has at least three corners
// whose first index (before any '/') is a non-zero integer naming an
// existing vertex (negative = relative to the vertices read so far), so
// that OpenMesh never indexes outside its vertex array; at least one "f".
// Every other statement (vn, vt, o, g, usemtl, ...) is OpenMesh's to
// ignore, as OBJ readers do. OBJ declares no counts, so a file cut at a
// line end (or whose "f" keyword is damaged) reads as the smaller mesh it
// holds.
#include "common/mesh_prescan_formats.h"
#include "common/mesh_prescan_text.h"

#include <algorithm>
#include <charconv>

namespace lqapp::prescan {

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
        if (word == "v") {
            for (int k = 0; k < 3; ++k) {
                float v = 0;
                const std::string_view c = t.next();
                if (!parse_float(c, v))
                    fail(path, at_line(line_no) + "vertex coordinate \"" + std::string(c) +
                                   "\" is missing or not a finite number");
            }
            ++d.vertices;
        } else if (word == "f") {
            std::size_t corners = 0;
            for (std::string_view c = t.next(); !c.empty(); c = t.next()) {
                const std::string_view index = c.substr(0, c.find('/'));
                long long i = 0;
                if (!parse_integer(index, i) || i == 0)
                    fail(path, at_line(line_no) + "face index \"" + std::string(c) + "\" is not a non-zero integer");
                if (i < 0) {
                    // Relative to the vertices read so far.
                    if (static_cast<unsigned long long>(-(i + 1)) >= d.vertices)
                        fail(path, at_line(line_no) + "face index " + std::to_string(i) +
                                       " reaches before the first vertex (" + str(d.vertices) + " so far)");
                } else if (static_cast<unsigned long long>(i) > max_index) {
                    max_index = static_cast<std::size_t>(i);
                    max_index_line = line_no;
                }
                ++corners;
            }
            if (corners < 3)
                fail(path, at_line(line_no) + "a face needs at least 3 vertices, this one has " + str(corners));
            ++d.faces;
            d.corners += corners;
            // Fails early on a huge file rather than after reading it all.
            if (limits.max_triangles != 0 && d.faces > limits.max_triangles)
                check_limits(path, d.vertices, d.faces, limits, "the file holds");
        }
    }
    if (max_index > d.vertices)
        fail(path, at_line(max_index_line) + "face uses vertex " + str(max_index) + " but the file has only " +
                       str(d.vertices) + " vertices");
    if (d.faces == 0)
        fail(path, "holds no faces (" + str(d.vertices) + " vertices, no \"f\" lines)");
    check_limits(path, d.vertices, d.faces, limits, "the file holds");
    return d;
}

}  // namespace lqapp::prescan
