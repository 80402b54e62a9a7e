// Memory checks made before OpenMesh allocates (internal to
// lqapp_common): how many bytes a load will need, from the counts the
// pre-scan found, and how many the process can still get.
#pragma once

#include "common/mesh_io.h"
#include "common/mesh_prescan.h"

#include <cstddef>
#include <string>

namespace lqapp::prescan {

// Bytes the process can still allocate: the least of /proc/meminfo's
// MemAvailable, what is left under RLIMIT_AS (against the address space in
// use) and RLIMIT_DATA (against the data segment in use), and, under a
// cgroup v2 memory limit, memory.max − memory.current. SIZE_MAX when none
// of them is known (not Linux, /proc not mounted, no limits).
std::size_t available_memory();

// An upper estimate of the peak heap bytes load_mesh needs for a file of
// `file_bytes` bytes holding `declared` (an STL's vertices counted as 3
// per triangle, as if no corner were shared), OpenMesh's PolyMesh and
// reader state and the returned Mesh included.
std::size_t estimate_load_bytes(const Declared& declared, MeshFormat format, std::size_t file_bytes);

// The budget a load is held to: options.memory_budget when set, else
// available_memory().
std::size_t memory_budget(const LoadOptions& options);

// Throws MeshError "<path>: needs about X MiB to load, Y MiB available"
// when `needed` exceeds `budget`.
void check_memory(const std::string& path, std::size_t needed, std::size_t budget, const char* what);

}  // namespace lqapp::prescan
