#include "common/mesh_prescan_memory.h"

#include "common/mesh_prescan_text.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#if defined(__linux__)
#include <sys/resource.h>
#endif

namespace lqapp::prescan {

namespace {

constexpr std::size_t kUnknown = SIZE_MAX;

// "Key:   1234 kB" from a /proc file, in bytes; kUnknown when absent.
std::size_t proc_kib_field(const char* file, const std::string& key)
{
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.compare(0, key.size(), key) != 0)
            continue;
        std::istringstream fields(line.substr(key.size()));
        unsigned long long kib = 0;
        if (fields >> kib)
            return kib > SIZE_MAX / 1024 ? kUnknown : static_cast<std::size_t>(kib * 1024);
    }
    return kUnknown;
}

// A cgroup v2 interface file holding a number or "max"; kUnknown for "max"
// or when unreadable.
std::size_t cgroup_value(const std::string& file)
{
    std::ifstream in(file);
    std::string word;
    if (!(in >> word) || word == "max")
        return kUnknown;
    std::size_t v = 0;
    return parse_count(word, v) ? v : kUnknown;
}

// The least headroom (memory.max − memory.current) of this process's
// cgroup v2 and its ancestors: a limit set on any of them applies.
std::size_t cgroup_headroom()
{
    std::ifstream in("/proc/self/cgroup");
    std::string line, group;
    while (std::getline(in, line))
        if (line.compare(0, 3, "0::") == 0)
            group = line.substr(3);
    if (group.empty())
        return kUnknown;
    std::size_t least = kUnknown;
    for (;;) {
        const std::string dir = "/sys/fs/cgroup" + (group == "/" ? std::string() : group);
        const std::size_t max = cgroup_value(dir + "/memory.max");
        if (max != kUnknown) {
            const std::size_t current = cgroup_value(dir + "/memory.current");
            const std::size_t room = current == kUnknown ? max : (current >= max ? 0 : max - current);
            least = std::min(least, room);
        }
        if (group == "/" || group.empty())
            break;
        const std::size_t slash = group.find_last_of('/');
        group = slash == 0 || slash == std::string::npos ? "/" : group.substr(0, slash);
    }
    return least;
}

#if defined(__linux__)
// What is left under a resource limit, given the amount in use.
std::size_t rlimit_headroom(int resource, std::size_t in_use)
{
    struct rlimit rl;
    if (getrlimit(resource, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY || in_use == kUnknown)
        return kUnknown;
    const auto limit = static_cast<unsigned long long>(rl.rlim_cur);
    return limit <= in_use ? 0 : static_cast<std::size_t>(std::min<unsigned long long>(limit - in_use, SIZE_MAX));
}
#endif

std::size_t mul_add(std::size_t count, std::size_t cost, std::size_t total)
{
    if (cost != 0 && count > (SIZE_MAX - total) / cost)
        return SIZE_MAX;
    return total + count * cost;
}

std::string mib(std::size_t bytes)
{
    char text[32];
    const double m = static_cast<double>(bytes) / (1024.0 * 1024.0);
    std::snprintf(text, sizeof text, m < 10 ? "%.1f" : "%.0f", m);
    return text;
}

}  // namespace

std::size_t available_memory()
{
    std::size_t least = proc_kib_field("/proc/meminfo", "MemAvailable:");
#if defined(__linux__)
    least = std::min(least, rlimit_headroom(RLIMIT_AS, proc_kib_field("/proc/self/status", "VmSize:")));
    least = std::min(least, rlimit_headroom(RLIMIT_DATA, proc_kib_field("/proc/self/status", "VmData:")));
#endif
    return std::min(least, cgroup_headroom());
}

// The costs below were measured, not guessed: test_mesh_memory.cpp
// (MeshMemory.EstimateBoundsTheMeasuredPeak, which re-checks them on every
// run) replaces the global operator new/delete to track the peak of live
// heap bytes, saves closed meshes (built-in spheres and a torus, V ≈ C/6
// for C face corners) and triangle soups (no shared corner, V = C, twice
// the halfedges of a closed mesh) of 2 000 to 20 000 triangles in every
// format, and records the peak during load_mesh above the heap in use
// before it. Peaks seen (gcc 12, OpenMesh 9.0, 64-bit), beyond the file's
// own bytes held twice (the file as read and OpenMesh's input stream's
// copy; three times for OFF, whose comments are blanked in a further copy,
// and, as measured, for ASCII STL):
//   OBJ, OFF, PLY: up to 131 bytes per corner of a soup (V = C) and 39
//                  per corner of a closed mesh (V = C/6): PolyMesh
//                  vertices, halfedges and edges (a soup has twice the
//                  halfedges, all its edges being boundary), OpenMesh's
//                  reader state, the returned Mesh's positions, normals
//                  and triangles. 132 per vertex + 16 per corner (20 for
//                  OBJ, whose closed meshes reach 37 per corner) bounds
//                  both ends (148 and 38 per corner) and, being linear,
//                  the meshes between, within 1.1-1.7 times the peak;
//   STL:           up to 175 per corner of a soup (each corner a vertex,
//                  with a node in the reader's position map).
// The constants keep some 10 % above those (vector growth makes the
// ratios saw-toothed), plus 64 KiB for fixed overheads. STL counts a
// vertex per corner, as if none were shared, since merging happens inside
// OpenMesh: for a closed STL mesh the estimate is about three times the
// peak.
std::size_t estimate_load_bytes(const Declared& declared, MeshFormat format, std::size_t file_bytes)
{
    std::size_t per_file = 2, per_vertex = 132, per_corner = 16;
    if (format == MeshFormat::Off)
        per_file = 3;
    if (format == MeshFormat::Obj)
        per_corner = 20;  // its reader keeps more per face: 37 per corner closed
    if (format == MeshFormat::Stl) {
        per_file = declared.binary ? 2 : 3;
        per_vertex = 152;
        per_corner = 40;
    }
    const std::size_t vertices = format == MeshFormat::Stl ? declared.corners : declared.vertices;
    std::size_t total = mul_add(file_bytes, per_file, 0);
    total = mul_add(vertices, per_vertex, total);
    total = mul_add(declared.corners, per_corner, total);
    return mul_add(1, 64 * 1024, total);
}

std::size_t memory_budget(const LoadOptions& options)
{
    return options.memory_budget != 0 ? options.memory_budget : available_memory();
}

void check_memory(const std::string& path, std::size_t needed, std::size_t budget, const char* what)
{
    if (needed > budget)
        fail(path, std::string(what) + " needs about " + mib(needed) + " MiB, " + mib(budget) + " MiB available");
}

}  // namespace lqapp::prescan
