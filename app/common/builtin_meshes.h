// Meshes that need no file, so every tool runs out of the box.
//
// Every built-in is centred at the origin, closed (each edge shared by
// exactly two triangles of the same part), wound counter-clockwise seen
// from outside, with unit area-weighted normals and a part id per triangle
// (the torus: parts empty, one part). Its name is the built-in's name.
#pragma once

#include "common/mesh.h"

#include <cstddef>
#include <string>
#include <vector>

namespace lqapp {

// Names accepted by builtin_mesh, in the order --help lists them:
//   "book"   the paper's book: a box 2 (x) × 3 (y) × 0.5 (z) with the spine
//            along the -x edge and a raised title block on the +z cover, so
//            every one of its 24 axis-aligned orientations looks different.
//            parts: 0 pages, 1 cover, 2 spine, 3 title block.
//            Made of five closed boxes that touch: pages [-0.9, 0.96] ×
//            [-1.44, 1.44] × [-0.2, 0.2]; front and back covers [-0.9, 1] ×
//            [-1.5, 1.5] × ±[0.2, 0.25]; spine [-1, -0.9] × [-1.5, 1.5] ×
//            [-0.25, 0.25]; title block [-0.55, 0.65] × [0.35, 1.15] ×
//            [0.25, 0.3] (towards +y: the book's top edge is +y).
//            1644·detail² triangles.
//   "gimbal" the three nested rings of the paper's Figure 2 in their home
//            pose (outer ring about x, middle about y, inner about z) with
//            an arrow at the centre. parts: 0 outer, 1 middle, 2 inner, 3 arrow.
//            Each ring is a torus of tube radius 0.035 whose pivot axis lies
//            in its plane: outer radius 1 in the xz plane (pivot x), middle
//            radius 0.85 in the xy plane (pivot y), inner radius 0.7 in the
//            yz plane (pivot z) — three mutually perpendicular rings. The
//            arrow runs from the centre to (0.6, 0, 0): a shaft of radius
//            0.03 and a cone of radius 0.08 from x = 0.42.
//            Triangles: 1024·detail² per ring, 128·detail² − 32·detail for
//            the arrow, 3200·detail² − 32·detail in all.
//   "sphere" a UV sphere of radius 1 with a marked meridian (parts 0 and 1).
//            Poles on ±z, 24·detail stacks × 48·detail slices; part 1 is the
//            first 7.5° sector, from +x towards +y.
//            2304·detail² − 96·detail triangles (2208 at detail 1, about
//            2.4 M at 32, 9.4 M at 64).
//   "torus"  a torus, radii 1 and 0.35, one part, about the z axis.
//            2304·detail² triangles.
const std::vector<std::string>& builtin_mesh_names();

// Whether `name` is a built-in (exact, lower case).
bool is_builtin_mesh(const std::string& name);

// Largest accepted `detail` (the sphere has 37.7 M triangles there).
constexpr int kMaxBuiltinDetail = 128;

// The built-in mesh `name`; `detail` in [1, kMaxBuiltinDetail] scales the
// tessellation (1 gives a few thousand triangles; triangle count grows as
// detail², exactly as listed above). Throws std::invalid_argument naming
// the known meshes for an unknown name, and for a detail out of range.
Mesh builtin_mesh(const std::string& name, int detail = 1);

// The triangle count builtin_mesh(name, detail) will have, without
// building it (the formulas above). Throws as builtin_mesh does.
std::size_t builtin_triangle_count(const std::string& name, int detail = 1);

// One ring of the gimbal alone (0 outer, 1 middle, 2 inner, 3 arrow), in
// its home pose, so the viewer can drive each ring by its own angle. Its
// parts hold the part number given; names "gimbal-outer", "gimbal-middle",
// "gimbal-inner", "gimbal-arrow". Throws std::invalid_argument for a part
// outside 0..3 or a detail out of range.
Mesh gimbal_part(int part, int detail = 1);

}  // namespace lqapp
