// Mesh helpers: bounds, normals and validation on hand-built meshes.
#include "common/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using lqapp::Mesh;

namespace {

// A unit right triangle in the xy plane, counter-clockwise from +z.
Mesh triangle()
{
    Mesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    m.triangles = {0, 1, 2};
    return m;
}

}  // namespace

TEST(Mesh, BoundsOfATriangle)
{
    const auto b = lqapp::bounds_of(triangle());
    EXPECT_EQ(b.min.x, 0.0);
    EXPECT_EQ(b.max.x, 1.0);
    EXPECT_EQ(b.max.y, 1.0);
    EXPECT_EQ(b.max.z, 0.0);
    EXPECT_EQ(b.center.x, 0.5);
    EXPECT_EQ(b.center.y, 0.5);
    // Farthest vertex from (0.5, 0.5, 0) is any corner: sqrt(0.5).
    EXPECT_DOUBLE_EQ(b.radius, std::sqrt(0.5));
}

TEST(Mesh, BoundsOfAnEmptyMeshAreZero)
{
    const auto b = lqapp::bounds_of(Mesh{});
    EXPECT_EQ(b.radius, 0.0);
    EXPECT_EQ(b.center.x, 0.0);
    EXPECT_EQ(b.min.z, 0.0);
}

TEST(Mesh, NormalsAreAreaWeighted)
{
    // Two triangles sharing vertex 0: one in the xy plane (area 0.5, normal
    // +z), one in the xz plane (area 2, normal -y). Vertex 0 gets
    // normalize(0.5 (0, 0, 1) + 2 (0, -1, 0)).
    Mesh m;
    m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 0, 0, 2};
    m.triangles = {0, 1, 2, 0, 3, 4};
    lqapp::recompute_normals(m);
    ASSERT_EQ(m.normals.size(), 15u);
    const double len = std::sqrt(0.25 + 4.0);
    EXPECT_NEAR(m.normals[0], 0.0, 1e-7);
    EXPECT_NEAR(m.normals[1], -2.0 / len, 1e-7);
    EXPECT_NEAR(m.normals[2], 0.5 / len, 1e-7);
    EXPECT_FLOAT_EQ(m.normals[3 * 1 + 2], 1.0f);   // only in the xy triangle
    EXPECT_FLOAT_EQ(m.normals[3 * 3 + 1], -1.0f);  // only in the xz triangle
}

TEST(Mesh, DegenerateTrianglesAndIsolatedVerticesGiveZeroNormals)
{
    Mesh m;
    m.positions = {0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 5, 5};  // collinear, plus an unused vertex
    m.triangles = {0, 1, 2};
    lqapp::recompute_normals(m);
    for (float n : m.normals)
        EXPECT_EQ(n, 0.0f);
}

TEST(Mesh, NormalsSkipOutOfRangeIndices)
{
    Mesh m = triangle();
    m.triangles = {0, 1, 7};
    lqapp::recompute_normals(m);  // must not read out of bounds
    EXPECT_EQ(m.normals.size(), 9u);
    EXPECT_NE(lqapp::validate(m), "");
}

TEST(Mesh, ValidateAcceptsAGoodMesh)
{
    Mesh m = triangle();
    EXPECT_EQ(lqapp::validate(m), "");
    lqapp::recompute_normals(m);
    m.parts = {3};
    EXPECT_EQ(lqapp::validate(m), "");
}

TEST(Mesh, ValidateNamesEachProblem)
{
    Mesh m = triangle();
    m.positions.push_back(1);
    EXPECT_EQ(lqapp::validate(m), "positions hold 10 numbers, not a multiple of 3");

    m = triangle();
    m.triangles.push_back(0);
    EXPECT_EQ(lqapp::validate(m), "triangles hold 4 indices, not a multiple of 3");

    m = triangle();
    m.triangles.clear();
    EXPECT_EQ(lqapp::validate(m), "the mesh has no triangles");
    EXPECT_EQ(lqapp::validate(Mesh{}), "the mesh has no triangles");

    m = triangle();
    m.triangles = {0, 1, 2, 0, 2, 900};
    EXPECT_EQ(lqapp::validate(m), "triangle 1 uses vertex 900 of 3");

    m = triangle();
    m.positions[4] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(lqapp::validate(m), "vertex 1 has a non-finite coordinate");
    m.positions[4] = std::numeric_limits<float>::infinity();
    EXPECT_EQ(lqapp::validate(m), "vertex 1 has a non-finite coordinate");

    m = triangle();
    m.parts = {0, 1};
    EXPECT_EQ(lqapp::validate(m), "there are 2 part ids for 1 triangles");

    m = triangle();
    m.normals = {0, 0, 1};
    EXPECT_EQ(lqapp::validate(m), "there are 1 normals for 3 vertices");
    m.normals = {0, 0, 1, 0, 0, 1, 0, 0, std::numeric_limits<float>::quiet_NaN()};
    EXPECT_EQ(lqapp::validate(m), "vertex 2 has a non-finite normal");
}
