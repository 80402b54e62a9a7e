// Checks of a mesh file's bytes made before OpenMesh sees them (internal
// to lqapp_common): OpenMesh allocates whatever a header declares, reports
// truncation and garbage as success, and reads uninitialised values where
// a number is malformed, so the counts a file declares are read here,
// checked against the file's size and the load limits, every value is
// checked in the grammar OpenMesh's reader parses correctly, and the
// counts are kept so that what OpenMesh returns can be checked against
// them (and the memory the load needs estimated from them).
// One file per format holds that format's grammar: mesh_prescan_obj.cpp,
// _off.cpp, _ply.cpp, _stl.cpp; mesh_prescan_text.h has the shared
// tokenizer and number reading.
#pragma once

#include "common/mesh_io.h"

#include <cstddef>
#include <string>

namespace lqapp::prescan {

struct Declared {
    bool binary = false;         // PLY and STL: the binary variant
    std::size_t vertices = 0;    // OFF, PLY, OBJ ("v" lines); 0 for STL
    std::size_t faces = 0;       // OFF, PLY, OBJ ("f" lines), STL (triangles)
    std::size_t corners = 0;     // sum of the faces' corner counts (3 per STL triangle)
};

// Throws a MeshError "<path>: <problem>" when `bytes` (the whole file)
// cannot be a valid file of `format` within `limits` (max_vertices,
// max_triangles; a polygon counts as at least one triangle).
Declared scan(const std::string& path, const std::string& bytes, MeshFormat format,
              const LoadOptions& limits);

}  // namespace lqapp::prescan
