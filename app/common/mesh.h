// A triangle mesh as flat arrays, the form libquat's batch functions and
// Embree both take without copying. No OpenMesh, Qt or Embree types here.
#pragma once

#include <libquat/libquat.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lqapp {

struct Mesh {
    std::string name;                 // file name or built-in name, for messages
    std::vector<float> positions;     // x,y,z per vertex
    std::vector<float> normals;       // x,y,z per vertex, unit (area-weighted average
                                      // of the incident faces; (0,0,0) for an isolated vertex)
    std::vector<std::uint32_t> triangles;  // 3 vertex indices per triangle, counter-clockwise
    std::vector<std::uint16_t> parts;      // per triangle: a part id for colouring
                                           // (empty = one part); built-ins document theirs

    std::size_t vertex_count() const { return positions.size() / 3; }
    std::size_t triangle_count() const { return triangles.size() / 3; }
};

// Axis-aligned box and a bounding sphere (centre of the box, radius to the
// farthest vertex). An empty mesh gives centre 0 and radius 0.
struct Bounds {
    lq_vec3d min{0, 0, 0};
    lq_vec3d max{0, 0, 0};
    lq_vec3d center{0, 0, 0};
    double radius = 0;
};
Bounds bounds_of(const Mesh& mesh);

// Recomputes mesh.normals from positions and triangles (area-weighted,
// accumulated in double). Degenerate (zero-area) triangles contribute
// nothing; a vertex no triangle with area touches gets (0, 0, 0);
// triangles with an index out of range are skipped (validate reports them).
void recompute_normals(Mesh& mesh);

// Checks the invariants every consumer relies on: sizes are multiples of 3,
// normals empty or one per vertex, at least one triangle, every coordinate
// and normal finite, every index < vertex_count(), parts empty or one per
// triangle (checked in that order). Returns "" when valid, otherwise a
// sentence naming the first problem (e.g. "triangle 12 uses vertex 900 of 512").
// Degenerate triangles and unused vertices are valid.
std::string validate(const Mesh& mesh);

}  // namespace lqapp
