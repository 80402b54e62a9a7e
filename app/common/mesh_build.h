// Building blocks for the built-in meshes (internal to lqapp_common):
// closed, subdivided boxes and surfaces of revolution, appended to a Mesh
// with a part id. Every generated piece is closed (each edge shared by
// exactly two of its triangles) and wound counter-clockwise seen from
// outside.
#pragma once

#include "common/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace lqapp::build {

using Vec3 = std::array<double, 3>;

// Appends the axis-aligned box [lo, hi] with cells[a] grid cells along
// axis a on each face: 4·(c0·c1 + c1·c2 + c0·c2) triangles. Vertices on
// shared face edges are shared, so the box is closed by index.
void add_box(Mesh& mesh, const Vec3& lo, const Vec3& hi, const std::array<int, 3>& cells,
             std::uint16_t part);

// A right-handed orthonormal frame: the surface of revolution turns about
// `axis`; angle 0 points along `u`, angle 90° along `v` (u × v = axis).
struct Frame {
    Vec3 u{1, 0, 0};
    Vec3 v{0, 1, 0};
    Vec3 axis{0, 0, 1};
};

// One point of a profile: `along` the axis and at `radius` from it.
struct ProfilePoint {
    double along;
    double radius;
};

// Revolves an open profile whose first and last points lie on the axis
// (radius 0; each becomes one pole vertex) into `slices` sectors:
// 2·slices·(n − 2) triangles for n profile points. The profile must run so
// that the outside is on its right when the axis points up and the profile
// is drawn in the (radius, along) half-plane (e.g. a sphere from the south
// pole to the north pole). part_of_slice gives each sector's part id.
void add_revolved_open(Mesh& mesh, const std::vector<ProfilePoint>& profile, int slices,
                       const Frame& frame, const std::vector<std::uint16_t>& part_of_slice);

// Revolves a closed profile loop (no point on the axis; the last point
// joins the first) into `slices` sectors: 2·slices·n triangles.
void add_revolved_loop(Mesh& mesh, const std::vector<ProfilePoint>& loop, int slices,
                       const Frame& frame, std::uint16_t part);

}  // namespace lqapp::build
