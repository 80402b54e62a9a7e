// OFF pre-scan. Accepts ASCII OFF only: a header keyword [ST][C][N]OFF
// ("OFF BINARY" and 4OFF are refused), then the three counts "vertices
// faces edges" alone on their line, then one line per vertex starting
// with three coordinates (parse_float; colours or normals after them are
// the header's business and not checked) and one line per face starting
// with a corner count n >= 3 and n indices of declared vertices; '#'
// comments anywhere (mesh_io blanks them out, OpenMesh would read them as
// data). Why: OpenMesh allocates what the counts declare (so they are
// checked against the file's size and the limits first), reads the body
// as one token stream (so a stray token on the counts line shifted every
// later number, and a face's corner count read from the wrong token made
// it loop for billions of corners), and takes a missing value as
// whatever its variable held.
#include "common/mesh_prescan_formats.h"
#include "common/mesh_prescan_text.h"

#include <algorithm>

namespace lqapp::prescan {

namespace {

void check_off_body(const std::string& path, const std::string& bytes, std::size_t start, const Declared& d,
                    std::size_t& corners_out)
{
    std::size_t pos = bytes.find('\n', start);
    pos = pos == std::string::npos ? bytes.size() : pos + 1;
    std::size_t vertex = 0, face = 0, corners = 0;
    while (pos < bytes.size() && face < d.faces) {
        const std::size_t end = std::min(bytes.find('\n', pos), bytes.size());
        Tokens t(std::string_view(bytes.data() + pos, end - pos), true);
        pos = end + 1;
        std::string_view first = t.next();
        if (first.empty())
            continue;  // blank or comment line
        if (vertex < d.vertices) {
            for (int k = 0; k < 3; ++k, first = t.next()) {
                float v = 0;
                if (!parse_float(first, v))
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
        corners += n;
        ++face;
    }
    if (vertex < d.vertices || face < d.faces)
        fail(path, "truncated: header declares " + str(d.vertices) + " vertices and " + str(d.faces) +
                       " faces, the file holds " + str(vertex) + " and " + str(face));
    corners_out = corners;
}

}  // namespace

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
    check_off_body(path, bytes, tokens.position(), d, d.corners);
    return d;
}

}  // namespace lqapp::prescan
