// Fuzz target: mesh loading of every format through app/common. The
// first byte picks the file extension (.obj .off .ply .stl), the rest is
// the file. The contract (mesh_io.h): load_mesh either returns a mesh that
// passes validate(), or throws MeshError naming the file — never another
// exception, never a crash, never a partial mesh.
#include "common/mesh_io.h"

#include "fuzz_input.h"

#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

const std::string& scratch_dir() {
    static const std::string dir = [] {
        const char* tmp = std::getenv("TMPDIR");
        return std::string(tmp && *tmp ? tmp : "/tmp");
    }();
    return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const char* const kExtensions[] = {".obj", ".off", ".ply", ".stl", ".OBJ", ".PLY"};
    const std::size_t pick = size > 0 ? data[0] % 6 : 0;
    const std::string path = scratch_dir() + "/lqfuzz-" + std::to_string(getpid()) + kExtensions[pick];
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        if (size > 1) out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    }
    lqapp::LoadOptions options;
    // Small limits so a header that claims a lot is rejected before any
    // allocation, as a user's limits would.
    options.max_vertices = 1u << 16;
    options.max_triangles = 1u << 17;
    try {
        const lqapp::Mesh mesh = lqapp::load_mesh(path, options);
        const std::string problem = lqapp::validate(mesh);
        if (!problem.empty()) {
            std::fprintf(stderr, "load_mesh returned an invalid mesh: %s\n", problem.c_str());
            std::abort();
        }
        LQFUZZ_CHECK(mesh.vertex_count() <= options.max_vertices, "load_mesh: vertex limit respected");
        LQFUZZ_CHECK(mesh.triangle_count() <= options.max_triangles, "load_mesh: triangle limit respected");
    } catch (const lqapp::MeshError& e) {
        const std::string what = e.what();
        LQFUZZ_CHECK(what.find("lqfuzz-") != std::string::npos, "MeshError names the file");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "load_mesh let through %s\n", e.what());
        std::abort();
    }
    std::remove(path.c_str());
    return 0;
}
