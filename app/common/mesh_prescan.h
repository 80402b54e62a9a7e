// Checks of a mesh file's bytes made before OpenMesh sees them (internal
// to lqapp_common): OpenMesh allocates whatever a header declares and
// reports truncation and garbage as success, so the counts a file
// declares are read here, checked against the file's size and the load
// limits, and kept so that what OpenMesh returns can be checked against
// them.
#pragma once

#include "common/mesh_io.h"

#include <cstddef>
#include <string>

namespace lqapp::prescan {

struct Declared {
    bool binary = false;         // PLY and STL: the binary variant
    std::size_t vertices = 0;    // OFF, PLY, OBJ ("v" lines); 0 for STL
    std::size_t faces = 0;       // OFF, PLY, OBJ ("f" lines), STL (triangles)
};

// Throws a MeshError "<path>: <problem>" when `bytes` (the whole file)
// cannot be a valid file of `format` within `limits` (max_vertices,
// max_triangles; a polygon counts as at least one triangle).
Declared scan(const std::string& path, const std::string& bytes, MeshFormat format,
              const LoadOptions& limits);

}  // namespace lqapp::prescan
