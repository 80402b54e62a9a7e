#include "common/builtin_meshes.h"

#include "common/mesh_build.h"

#include <cmath>
#include <stdexcept>

namespace lqapp {

namespace {

using build::Frame;
using build::ProfilePoint;

constexpr double kPi = 3.14159265358979323846;

void check_detail(int detail)
{
    if (detail < 1 || detail > kMaxBuiltinDetail)
        throw std::invalid_argument("mesh detail must be 1 to " + std::to_string(kMaxBuiltinDetail) +
                                    ", not " + std::to_string(detail));
}

Mesh finish(Mesh mesh, const std::string& name)
{
    mesh.name = name;
    recompute_normals(mesh);
    return mesh;
}

Mesh make_book(int d)
{
    Mesh m;
    auto cells = [d](int a, int b, int c) { return std::array<int, 3>{a * d, b * d, c * d}; };
    build::add_box(m, {-0.9, -1.44, -0.2}, {0.96, 1.44, 0.2}, cells(7, 12, 2), 0);   // pages
    build::add_box(m, {-0.9, -1.5, 0.2}, {1.0, 1.5, 0.25}, cells(8, 12, 1), 1);      // front cover
    build::add_box(m, {-0.9, -1.5, -0.25}, {1.0, 1.5, -0.2}, cells(8, 12, 1), 1);    // back cover
    build::add_box(m, {-1.0, -1.5, -0.25}, {-0.9, 1.5, 0.25}, cells(1, 12, 2), 2);   // spine
    build::add_box(m, {-0.55, 0.35, 0.25}, {0.65, 1.15, 0.3}, cells(4, 3, 1), 3);    // title
    return finish(std::move(m), "book");
}

// A ring of the gimbal: a torus of tube radius 0.035 whose centre circle
// has the given radius and lies in the plane normal to frame.axis.
void add_ring(Mesh& m, double radius, const Frame& frame, int d, std::uint16_t part)
{
    const int n = 8 * d;
    std::vector<ProfilePoint> loop;
    for (int i = 0; i < n; ++i) {
        const double th = 2 * kPi * i / n;
        loop.push_back({0.035 * std::sin(th), radius + 0.035 * std::cos(th)});
    }
    build::add_revolved_loop(m, loop, 64 * d, frame, part);
}

void add_arrow(Mesh& m, int d, std::uint16_t part)
{
    // Shaft of radius 0.03 from the centre to x = 0.42, then a cone of
    // radius 0.08 to the tip at x = 0.6; each profile segment split d times.
    const ProfilePoint corners[] = {{0, 0}, {0, 0.03}, {0.42, 0.03}, {0.42, 0.08}, {0.6, 0}};
    std::vector<ProfilePoint> profile{corners[0]};
    for (int s = 0; s < 4; ++s)
        for (int k = 1; k <= d; ++k) {
            const double f = static_cast<double>(k) / d;
            profile.push_back({corners[s].along + (corners[s + 1].along - corners[s].along) * f,
                               corners[s].radius + (corners[s + 1].radius - corners[s].radius) * f});
        }
    profile.back() = corners[4];
    const int slices = 16 * d;
    build::add_revolved_open(m, profile, slices, Frame{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
                             std::vector<std::uint16_t>(static_cast<std::size_t>(slices), part));
}

// part 0: outer ring (pivot x, in the xz plane), 1: middle (pivot y, in the
// xy plane), 2: inner (pivot z, in the yz plane), 3: arrow along +x.
void add_gimbal_part(Mesh& m, int part, int d)
{
    switch (part) {
    case 0: add_ring(m, 1.0, Frame{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, d, 0); break;
    case 1: add_ring(m, 0.85, Frame{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, d, 1); break;
    case 2: add_ring(m, 0.7, Frame{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, d, 2); break;
    default: add_arrow(m, d, 3); break;
    }
}

Mesh make_gimbal(int d)
{
    Mesh m;
    for (int part = 0; part < 4; ++part)
        add_gimbal_part(m, part, d);
    return finish(std::move(m), "gimbal");
}

Mesh make_sphere(int d)
{
    const int stacks = 24 * d, slices = 48 * d;
    std::vector<ProfilePoint> profile;
    for (int i = 0; i <= stacks; ++i) {
        const double th = -kPi / 2 + kPi * i / stacks;
        profile.push_back({std::sin(th), std::cos(th)});
    }
    profile.front() = {-1, 0};
    profile.back() = {1, 0};
    // The marked meridian: the first 1/48 of the turn, from +x towards +y.
    std::vector<std::uint16_t> parts(static_cast<std::size_t>(slices), 0);
    for (int j = 0; j < d; ++j)
        parts[static_cast<std::size_t>(j)] = 1;
    Mesh m;
    build::add_revolved_open(m, profile, slices, Frame{}, parts);
    return finish(std::move(m), "sphere");
}

Mesh make_torus(int d)
{
    const int n = 24 * d;
    std::vector<ProfilePoint> loop;
    for (int i = 0; i < n; ++i) {
        const double th = 2 * kPi * i / n;
        loop.push_back({0.35 * std::sin(th), 1.0 + 0.35 * std::cos(th)});
    }
    Mesh m;
    build::add_revolved_loop(m, loop, 48 * d, Frame{}, 0);
    m.parts.clear();  // one part
    return finish(std::move(m), "torus");
}

}  // namespace

const std::vector<std::string>& builtin_mesh_names()
{
    static const std::vector<std::string> names{"book", "gimbal", "sphere", "torus"};
    return names;
}

bool is_builtin_mesh(const std::string& name)
{
    for (const auto& n : builtin_mesh_names())
        if (n == name)
            return true;
    return false;
}

std::size_t builtin_triangle_count(const std::string& name, int detail)
{
    if (!is_builtin_mesh(name))
        builtin_mesh(name, detail);  // throws the unknown-name message
    check_detail(detail);
    const auto d = static_cast<std::size_t>(detail);
    if (name == "book")
        return 1644 * d * d;
    if (name == "gimbal")
        return 3200 * d * d - 32 * d;
    if (name == "sphere")
        return 2304 * d * d - 96 * d;
    return 2304 * d * d;  // torus
}

Mesh builtin_mesh(const std::string& name, int detail)
{
    if (!is_builtin_mesh(name)) {
        std::string known;
        for (const auto& n : builtin_mesh_names())
            known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument("unknown built-in mesh \"" + name + "\" (known: " + known + ")");
    }
    check_detail(detail);
    if (name == "book")
        return make_book(detail);
    if (name == "gimbal")
        return make_gimbal(detail);
    if (name == "sphere")
        return make_sphere(detail);
    return make_torus(detail);
}

Mesh gimbal_part(int part, int detail)
{
    if (part < 0 || part > 3)
        throw std::invalid_argument("gimbal part must be 0 (outer), 1 (middle), 2 (inner) or 3 (arrow), not " +
                                    std::to_string(part));
    check_detail(detail);
    static const char* const names[] = {"gimbal-outer", "gimbal-middle", "gimbal-inner", "gimbal-arrow"};
    Mesh m;
    add_gimbal_part(m, part, detail);
    return finish(std::move(m), names[part]);
}

}  // namespace lqapp
