// Built-in meshes: every name builds, validates, is closed and outward
// facing, has unit normals and the documented parts and triangle counts.
#include "common/builtin_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

using lqapp::Mesh;

namespace {

// Each undirected edge must be used by exactly two triangles, once in each
// direction (closed and consistently wound). Returns "" or the problem.
std::string closedness(const Mesh& m)
{
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
        for (int k = 0; k < 3; ++k) {
            const auto a = m.triangles[3 * t + static_cast<std::size_t>(k)];
            const auto b = m.triangles[3 * t + static_cast<std::size_t>((k + 1) % 3)];
            if (a == b)
                return "triangle " + std::to_string(t) + " repeats a vertex";
            ++directed[{a, b}];
        }
    for (const auto& [edge, count] : directed) {
        if (count != 1)
            return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " used " +
                   std::to_string(count) + " times in one direction";
        if (directed.find({edge.second, edge.first}) == directed.end())
            return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " is a boundary";
    }
    return "";
}

// Signed volume by the divergence theorem: positive when the triangles face
// outwards (counter-clockwise seen from outside).
double signed_volume(const Mesh& m)
{
    double v = 0;
    const float* p = m.positions.data();
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const float* a = p + 3 * m.triangles[3 * t];
        const float* b = p + 3 * m.triangles[3 * t + 1];
        const float* c = p + 3 * m.triangles[3 * t + 2];
        v += (double(a[0]) * (double(b[1]) * c[2] - double(b[2]) * c[1]) -
              double(a[1]) * (double(b[0]) * c[2] - double(b[2]) * c[0]) +
              double(a[2]) * (double(b[0]) * c[1] - double(b[1]) * c[0])) / 6.0;
    }
    return v;
}

std::set<int> parts_of(const Mesh& m)
{
    std::set<int> s(m.parts.begin(), m.parts.end());
    return s;
}

}  // namespace

TEST(BuiltinMeshes, NamesInHelpOrder)
{
    EXPECT_EQ(lqapp::builtin_mesh_names(), (std::vector<std::string>{"book", "gimbal", "sphere", "torus"}));
    EXPECT_TRUE(lqapp::is_builtin_mesh("gimbal"));
    EXPECT_FALSE(lqapp::is_builtin_mesh("Book"));
    EXPECT_FALSE(lqapp::is_builtin_mesh(""));
}

TEST(BuiltinMeshes, EveryOneIsValidClosedOutwardWithUnitNormals)
{
    for (const auto& name : lqapp::builtin_mesh_names())
        for (int detail : {1, 2}) {
            SCOPED_TRACE(name + " detail " + std::to_string(detail));
            const Mesh m = lqapp::builtin_mesh(name, detail);
            EXPECT_EQ(m.name, name);
            EXPECT_EQ(lqapp::validate(m), "");
            EXPECT_EQ(m.triangle_count(), lqapp::builtin_triangle_count(name, detail));
            EXPECT_EQ(closedness(m), "");
            EXPECT_GT(signed_volume(m), 0.0);
            ASSERT_EQ(m.normals.size(), m.positions.size());
            for (std::size_t v = 0; v < m.vertex_count(); ++v) {
                const double len = std::hypot(m.normals[3 * v], m.normals[3 * v + 1], m.normals[3 * v + 2]);
                ASSERT_NEAR(len, 1.0, 1e-6) << "vertex " << v;
            }
        }
}

TEST(BuiltinMeshes, TriangleCountFormulas)
{
    // Hand-evaluated from the formulas in builtin_meshes.h.
    EXPECT_EQ(lqapp::builtin_triangle_count("book", 1), 1644u);
    EXPECT_EQ(lqapp::builtin_triangle_count("gimbal", 1), 3168u);
    EXPECT_EQ(lqapp::builtin_triangle_count("sphere", 1), 2208u);
    EXPECT_EQ(lqapp::builtin_triangle_count("torus", 3), 20736u);
    EXPECT_EQ(lqapp::builtin_triangle_count("sphere", 64), 9431040u);
    EXPECT_GT(lqapp::builtin_triangle_count("sphere", 32), 1000000u);
}

TEST(BuiltinMeshes, SphereAtDetail64HasMillionsOfTriangles)
{
    const Mesh m = lqapp::builtin_mesh("sphere", 64);
    EXPECT_EQ(m.triangle_count(), 9431040u);
    EXPECT_EQ(lqapp::validate(m), "");
    const auto b = lqapp::bounds_of(m);
    EXPECT_NEAR(b.radius, 1.0, 1e-6);
}

TEST(BuiltinMeshes, BookShapeAndParts)
{
    const Mesh m = lqapp::builtin_mesh("book");
    const auto b = lqapp::bounds_of(m);
    EXPECT_FLOAT_EQ(static_cast<float>(b.min.x), -1.0f);
    EXPECT_FLOAT_EQ(static_cast<float>(b.max.x), 1.0f);
    EXPECT_FLOAT_EQ(static_cast<float>(b.min.y), -1.5f);
    EXPECT_FLOAT_EQ(static_cast<float>(b.max.y), 1.5f);
    EXPECT_FLOAT_EQ(static_cast<float>(b.min.z), -0.25f);
    EXPECT_FLOAT_EQ(static_cast<float>(b.max.z), 0.3f);  // the raised title block
    EXPECT_EQ(parts_of(m), (std::set<int>{0, 1, 2, 3}));
    // The spine is on -x, the title block on +z towards +y.
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
        const auto v = m.triangles[3 * t];
        const float x = m.positions[3 * v], y = m.positions[3 * v + 1], z = m.positions[3 * v + 2];
        if (m.parts[t] == 2) {
            ASSERT_LE(x, -0.9f + 1e-6f);
        }
        if (m.parts[t] == 3) {
            ASSERT_GE(z, 0.25f - 1e-6f);
            ASSERT_GE(y, 0.35f - 1e-6f);
        }
    }
}

TEST(BuiltinMeshes, BookLooksDifferentInEveryAxisAlignedOrientation)
{
    // The title block's centroid moves under each of the 23 non-identity
    // axis-aligned rotations (signed permutation matrices of det +1), so no
    // two of the 24 orientations of the book look alike.
    const Mesh m = lqapp::builtin_mesh("book");
    double c[3] = {0, 0, 0};
    std::size_t n = 0;
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
        if (m.parts[t] == 3) {
            for (int k = 0; k < 3; ++k)
                c[k] += m.positions[3 * m.triangles[3 * t] + static_cast<std::size_t>(k)];
            ++n;
        }
    ASSERT_GT(n, 0u);
    for (double& v : c)
        v /= static_cast<double>(n);
    int perm[3] = {0, 1, 2};
    int rotations = 0;
    do {
        for (int signs = 0; signs < 8; ++signs) {
            double r[3][3] = {};
            for (int row = 0; row < 3; ++row)
                r[row][perm[row]] = (signs >> row & 1) ? -1.0 : 1.0;
            const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                               r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                               r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
            if (det < 0)
                continue;
            ++rotations;
            const bool identity = perm[0] == 0 && perm[1] == 1 && signs == 0;
            double moved = 0;
            for (int row = 0; row < 3; ++row) {
                double rc = 0;
                for (int k = 0; k < 3; ++k)
                    rc += r[row][k] * c[k];
                moved = std::max(moved, std::fabs(rc - c[row]));
            }
            if (identity)
                EXPECT_EQ(moved, 0.0);
            else
                EXPECT_GT(moved, 0.04) << "rotation " << rotations << " leaves the title block in place";
        }
    } while (std::next_permutation(perm, perm + 3));
    EXPECT_EQ(rotations, 24);
}

TEST(BuiltinMeshes, GimbalRingsAndArrow)
{
    const Mesh m = lqapp::builtin_mesh("gimbal");
    EXPECT_EQ(parts_of(m), (std::set<int>{0, 1, 2, 3}));
    // Each ring lies in its plane at its radius; the arrow along +x.
    const double radius[3] = {1.0, 0.85, 0.7};
    const int normal_axis[3] = {1, 2, 0};  // outer: xz plane, middle: xy, inner: yz
    for (int part = 0; part < 4; ++part) {
        SCOPED_TRACE("part " + std::to_string(part));
        const Mesh p = lqapp::gimbal_part(part);
        EXPECT_EQ(lqapp::validate(p), "");
        EXPECT_EQ(closedness(p), "");
        EXPECT_EQ(parts_of(p), (std::set<int>{part}));
        for (std::size_t v = 0; v < p.vertex_count(); ++v) {
            const double x = p.positions[3 * v], y = p.positions[3 * v + 1], z = p.positions[3 * v + 2];
            if (part == 3) {
                ASSERT_GE(x, -1e-6);
                ASSERT_LE(x, 0.6 + 1e-6);
                ASSERT_LE(std::hypot(y, z), 0.08 + 1e-6);
                continue;
            }
            const double c[3] = {x, y, z};
            const double off_plane = c[normal_axis[part]];
            const double in_plane = std::sqrt(x * x + y * y + z * z - off_plane * off_plane);
            // Distance from the ring's centre circle is the tube radius.
            ASSERT_NEAR(std::hypot(in_plane - radius[part], off_plane), 0.035, 1e-6);
        }
    }
    EXPECT_EQ(lqapp::gimbal_part(0).name, "gimbal-outer");
    EXPECT_EQ(lqapp::gimbal_part(3).name, "gimbal-arrow");
    // The whole gimbal is the four parts together.
    std::size_t total = 0;
    for (int part = 0; part < 4; ++part)
        total += lqapp::gimbal_part(part).triangle_count();
    EXPECT_EQ(total, m.triangle_count());
}

TEST(BuiltinMeshes, SphereMeridianAndTorusRadii)
{
    const Mesh s = lqapp::builtin_mesh("sphere");
    EXPECT_EQ(parts_of(s), (std::set<int>{0, 1}));
    for (std::size_t v = 0; v < s.vertex_count(); ++v)
        ASSERT_NEAR(std::hypot(s.positions[3 * v], s.positions[3 * v + 1], s.positions[3 * v + 2]), 1.0, 1e-6);
    // Part 1 lies in the sector from +x towards +y (angle 0 to 7.5 deg).
    for (std::size_t t = 0; t < s.triangle_count(); ++t)
        if (s.parts[t] == 1)
            for (int k = 0; k < 3; ++k) {
                const auto v = s.triangles[3 * t + static_cast<std::size_t>(k)];
                const double x = s.positions[3 * v], y = s.positions[3 * v + 1];
                if (std::hypot(x, y) > 1e-6) {
                    ASSERT_LE(std::atan2(y, x), 7.5 * 3.14159265358979323846 / 180 + 1e-6);
                }
            }
    const Mesh t = lqapp::builtin_mesh("torus");
    EXPECT_TRUE(t.parts.empty());
    for (std::size_t v = 0; v < t.vertex_count(); ++v) {
        const double x = t.positions[3 * v], y = t.positions[3 * v + 1], z = t.positions[3 * v + 2];
        ASSERT_NEAR(std::hypot(std::hypot(x, y) - 1.0, z), 0.35, 1e-6);
    }
}

TEST(BuiltinMeshes, BadNamesPartsAndDetails)
{
    try {
        lqapp::builtin_mesh("teapot");
        ADD_FAILURE() << "teapot built";
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()), "unknown built-in mesh \"teapot\" (known: book, gimbal, sphere, torus)");
    }
    EXPECT_THROW(lqapp::builtin_mesh("book", 0), std::invalid_argument);
    EXPECT_THROW(lqapp::builtin_mesh("book", -3), std::invalid_argument);
    EXPECT_THROW(lqapp::builtin_mesh("sphere", lqapp::kMaxBuiltinDetail + 1), std::invalid_argument);
    EXPECT_THROW(lqapp::builtin_triangle_count("teapot"), std::invalid_argument);
    EXPECT_THROW(lqapp::gimbal_part(4), std::invalid_argument);
    EXPECT_THROW(lqapp::gimbal_part(-1), std::invalid_argument);
    EXPECT_THROW(lqapp::gimbal_part(0, 0), std::invalid_argument);
}
