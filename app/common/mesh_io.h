// Reading meshes from files through OpenMesh 9 (OBJ, OFF, PLY ascii and
// binary, STL ascii and binary), into the flat lqapp::Mesh.
//
// OpenMesh's own status is not trusted: an empty or garbage file comes back
// "ok" with no faces, a truncated file as a partial mesh, and a header that
// claims a huge element count throws std::bad_alloc (and a damaged PLY
// header can make its parser loop forever). load_mesh checks the bytes
// itself first (below) and turns each of these into a MeshError whose
// message names the file and the problem; it never returns a partial mesh
// and never lets an exception other than MeshError escape. The whole file
// is read into memory once and OpenMesh reads that copy, so the bytes
// checked are the bytes read.
#pragma once

#include "common/mesh.h"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace lqapp {

class MeshError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class MeshFormat { Auto, Obj, Off, Ply, Stl };

struct LoadOptions {
    // Auto: from the extension (case-insensitive); otherwise the file is read
    // as this format whatever its extension.
    MeshFormat format = MeshFormat::Auto;
    // Resource limits, checked against the counts a header declares before
    // anything is allocated and against what was read (a polygon counts as
    // its fan triangles; a declared face as at least one). 0 = no limit.
    std::size_t max_vertices = 0;
    std::size_t max_triangles = 0;
    // Memory the load may need, in bytes; 0 = what the process can still
    // get (the least of MemAvailable, the room left under RLIMIT_AS and
    // RLIMIT_DATA, and a cgroup v2 memory.max − memory.current). Set it to
    // hold a load to a budget of its own (tests use a small one); SIZE_MAX
    // turns the check off (a failed allocation is still a MeshError).
    std::size_t memory_budget = 0;
};

// Loads `path`, triangulates polygons (fan from the first corner, keeping
// the winding), drops nothing silently, recomputes normals, sets name to
// the file's base name; parts stay empty (one part). Throws MeshError for:
// a missing or unreadable file, a directory, an unknown extension, an empty
// file, a file that is not the format it claims, a header count that does
// not match the file's size or exceeds a limit, a truncated body, indices
// out of range, non-finite coordinates, a mesh with no triangles. Messages
// read "<path>: <problem>", e.g. "bunny.ply: header declares 4000000000
// faces but the file holds only 1234 bytes after the header (...)".
//
// What is checked before OpenMesh reads the file (it allocates whatever a
// header declares):
// Numbers in text formats must be whole decimal tokens that OpenMesh's
// >> float reads in full, finite as floats ("1.5.3", "+-1", "0x10", "inf"
// and 1e39 are refused).
//   OBJ  text only; every "v" has three finite coordinates; every "f" has
//        at least three non-zero indices of existing vertices (negative =
//        relative); at least one "f". OBJ declares no counts and its
//        unknown statements are ignored, so a file cut at a line end (or
//        whose "f" keyword is damaged) reads as the smaller mesh it holds.
//   OFF  ASCII only ("OFF BINARY" is refused), header keyword [ST][C][N]OFF,
//        '#' comments anywhere; counts against the file size (6 bytes per
//        vertex, 8 per face at least), then every vertex line's first three
//        coordinates finite and every face's corner count >= 3 and indices
//        in range.
//   PLY  ascii, binary_little_endian or binary_big_endian, version 1.0;
//        the header must be printable text, every line with the token
//        count of its keyword (OpenMesh's header parser can loop forever
//        otherwise), ending with end_header; each element's count against the bytes its
//        properties need at least; then the body value by value: x, y, z
//        finite, face lists of >= 3 indices in range.
//   STL  binary when the size is exactly 84 + 50·(declared count), the
//        count below 2^31 (even if the header starts with "solid"; the
//        rule of OpenMesh's own check), otherwise ASCII in exactly the
//        grammar OpenMesh's line reader gets right: "solid [name]", then
//        facets of "facet normal n n n" / "outer loop" / three "vertex x y
//        z" lines right after it / "endloop" / "endfacet", one statement
//        per line, then "endsolid [name]" and nothing else; numbers are
//        finite floats, keywords all lower or all upper case, names free
//        of "outer" and "facet normal", no facet with two corners at one
//        position. Each violation is a MeshError naming the line and what
//        was expected; binary coordinates must be finite.
// Memory: a file that claims or holds more than the memory allows fails
// cleanly. Before the file is read its size is checked against the budget
// (options.memory_budget, or what is available); after the pre-scan, an
// upper estimate of the bytes the whole load needs (from the counts: the
// file's bytes, OpenMesh's mesh and reader state, the returned Mesh;
// measured per format, see mesh_prescan_memory.cpp) must fit too, else a
// MeshError "<path>: loading it needs about X MiB, Y MiB available"
// ("reading it needs about ..." when twice the file alone is over). An
// allocation that fails anyway (std::bad_alloc, std::length_error) becomes
// a MeshError "<path>: out of memory while loading", never an abort.
// After reading, the counts must match: every declared face is there and
// no declared vertex is missing. STL corners are merged by position (so
// vertex_count() is the number of distinct corners). A face OpenMesh
// cannot join to the others (a non-manifold edge or vertex) is kept with
// its own copies of its vertices, so vertex_count() may then exceed the
// file's count; nothing is dropped.
// OpenMesh's messages on std::cerr are muted while it works (its global
// omerr/omlog/omout streams are switched off and back, so two threads must
// not load or save at the same time).
Mesh load_mesh(const std::string& path, const LoadOptions& options = {});

// Writes `mesh` in the format of the extension of `path` (binary
// little-endian for PLY and STL when `binary`; OBJ and OFF are always
// text), through OpenMesh: positions and triangles only. OFF and PLY text
// keep every float bit for bit; OBJ coordinates are written in fixed
// notation with 9 decimals (so values below 5e-10 become 0). Throws
// MeshError for an unknown extension, a mesh that fails validate(),
// triangles OpenMesh cannot represent (non-manifold or with a repeated
// vertex), or a file that cannot be written.
void save_mesh(const Mesh& mesh, const std::string& path, bool binary = false);

// Format of a path's extension (.obj, .off, .ply, .stl, any case), or Auto
// when it is not one we read.
MeshFormat format_from_path(const std::string& path);

}  // namespace lqapp
