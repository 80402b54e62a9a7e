#include "common/mesh_build.h"

#include <cmath>
#include <map>

namespace lqapp::build {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint32_t add_vertex(Mesh& mesh, const Vec3& p)
{
    const auto index = static_cast<std::uint32_t>(mesh.vertex_count());
    for (double c : p)
        mesh.positions.push_back(static_cast<float>(c));
    return index;
}

void add_triangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                  std::uint16_t part)
{
    mesh.triangles.push_back(a);
    mesh.triangles.push_back(b);
    mesh.triangles.push_back(c);
    mesh.parts.push_back(part);
}

// Grid coordinate i of n along [lo, hi], exact at both ends so that faces
// meeting at an edge compute bit-identical positions there.
double lattice(double lo, double hi, int i, int n)
{
    if (i == 0)
        return lo;
    if (i == n)
        return hi;
    return lo + (hi - lo) * i / n;
}

// cos and sin of 2πj/slices for every slice j, computed once per surface.
struct Circle {
    std::vector<double> cos, sin;
    explicit Circle(int slices)
    {
        for (int j = 0; j < slices; ++j) {
            cos.push_back(std::cos(2 * kPi * j / slices));
            sin.push_back(std::sin(2 * kPi * j / slices));
        }
    }
};

Vec3 frame_point(const Frame& f, double along, double radius, const Circle& circle, int j)
{
    const auto k = static_cast<std::size_t>(j);
    const double c = radius * circle.cos[k], s = radius * circle.sin[k];
    Vec3 p;
    for (int k = 0; k < 3; ++k)
        p[k] = along * f.axis[k] + c * f.u[k] + s * f.v[k];
    return p;
}

}  // namespace

void add_box(Mesh& mesh, const Vec3& lo, const Vec3& hi, const std::array<int, 3>& cells,
             std::uint16_t part)
{
    // Lattice points on the surface, keyed by their integer coordinates so
    // that faces meeting at an edge share the vertex.
    std::map<std::array<int, 3>, std::uint32_t> index_of;
    auto vertex = [&](const std::array<int, 3>& g) {
        auto it = index_of.find(g);
        if (it != index_of.end())
            return it->second;
        Vec3 p;
        for (int k = 0; k < 3; ++k)
            p[k] = lattice(lo[k], hi[k], g[k], cells[k]);
        const std::uint32_t v = add_vertex(mesh, p);
        index_of.emplace(g, v);
        return v;
    };
    // For each axis a, the faces at g[a] = 0 (normal −a) and g[a] = cells[a]
    // (normal +a), spanned by the next two axes b, c (cyclic, so b × c = a).
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int side = 0; side < 2; ++side) {
            for (int i = 0; i < cells[b]; ++i)
                for (int j = 0; j < cells[c]; ++j) {
                    std::array<int, 3> g00{}, g10{}, g11{}, g01{};
                    for (auto* g : {&g00, &g10, &g11, &g01})
                        (*g)[a] = side ? cells[a] : 0;
                    g00[b] = i, g00[c] = j;
                    g10[b] = i + 1, g10[c] = j;
                    g11[b] = i + 1, g11[c] = j + 1;
                    g01[b] = i, g01[c] = j + 1;
                    const std::uint32_t v00 = vertex(g00), v10 = vertex(g10),
                                        v11 = vertex(g11), v01 = vertex(g01);
                    // Going b then c is counter-clockwise seen from +a.
                    if (side) {
                        add_triangle(mesh, v00, v10, v11, part);
                        add_triangle(mesh, v00, v11, v01, part);
                    } else {
                        add_triangle(mesh, v00, v11, v10, part);
                        add_triangle(mesh, v00, v01, v11, part);
                    }
                }
        }
    }
}

void add_revolved_open(Mesh& mesh, const std::vector<ProfilePoint>& profile, int slices,
                       const Frame& frame, const std::vector<std::uint16_t>& part_of_slice)
{
    const std::size_t n = profile.size();
    const auto s = static_cast<std::size_t>(slices);
    mesh.positions.reserve(mesh.positions.size() + 3 * (s * (n - 2) + 2));
    mesh.triangles.reserve(mesh.triangles.size() + 6 * s * (n - 2));
    mesh.parts.reserve(mesh.parts.size() + 2 * s * (n - 2));
    // ring[i][j]: vertex of profile point i at slice j; poles have one.
    std::vector<std::vector<std::uint32_t>> ring(n);
    const Circle circle(slices);
    for (std::size_t i = 0; i < n; ++i) {
        const bool pole = (i == 0 || i == n - 1);
        const int count = pole ? 1 : slices;
        for (int j = 0; j < count; ++j)
            ring[i].push_back(
                add_vertex(mesh, frame_point(frame, profile[i].along, pole ? 0.0 : profile[i].radius, circle, j)));
    }
    auto at = [&](std::size_t i, int j) { return ring[i].size() == 1 ? ring[i][0] : ring[i][j % slices]; };
    for (std::size_t i = 0; i + 1 < n; ++i)
        for (int j = 0; j < slices; ++j) {
            const std::uint16_t part = part_of_slice[static_cast<std::size_t>(j)];
            // The angle direction crossed with the profile direction points
            // outwards (see the header), hence this winding.
            if (i != 0)
                add_triangle(mesh, at(i, j), at(i, j + 1), at(i + 1, j + 1), part);
            if (i + 1 != n - 1)
                add_triangle(mesh, at(i, j), at(i + 1, j + 1), at(i + 1, j), part);
        }
}

void add_revolved_loop(Mesh& mesh, const std::vector<ProfilePoint>& loop, int slices,
                       const Frame& frame, std::uint16_t part)
{
    const std::size_t n = loop.size();
    const auto s = static_cast<std::size_t>(slices);
    mesh.positions.reserve(mesh.positions.size() + 3 * s * n);
    mesh.triangles.reserve(mesh.triangles.size() + 6 * s * n);
    mesh.parts.reserve(mesh.parts.size() + 2 * s * n);
    const auto base = static_cast<std::uint32_t>(mesh.vertex_count());
    const Circle circle(slices);
    for (std::size_t i = 0; i < n; ++i)
        for (int j = 0; j < slices; ++j)
            add_vertex(mesh, frame_point(frame, loop[i].along, loop[i].radius, circle, j));
    auto at = [&](std::size_t i, int j) {
        return base + static_cast<std::uint32_t>((i % n) * slices + (j % slices));
    };
    for (std::size_t i = 0; i < n; ++i)
        for (int j = 0; j < slices; ++j) {
            add_triangle(mesh, at(i, j), at(i, j + 1), at(i + 1, j + 1), part);
            add_triangle(mesh, at(i, j), at(i + 1, j + 1), at(i + 1, j), part);
        }
}

}  // namespace lqapp::build
