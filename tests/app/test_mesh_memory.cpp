// Mesh loading against memory (mesh_io.h, "Memory"): a file whose load
// would need more than the budget fails with a MeshError before OpenMesh
// allocates, the estimate behind that check bounds the heap a load really
// uses, and a process under RLIMIT_AS gets a MeshError, not a kill.
//
// This executable replaces the global operator new/delete to count live
// heap bytes (heap_counter.cpp), so it is a program of its own.
#include "common/builtin_meshes.h"
#include "common/mesh_io.h"
#include "common/mesh_prescan.h"
#include "common/mesh_prescan_memory.h"
#include "heap_counter.h"
#include "temp_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#if defined(__has_include)
#if __has_include(<valgrind/valgrind.h>)
#include <valgrind/valgrind.h>
#define LQ_HAVE_VALGRIND_H 1
#endif
#endif

#if defined(__SANITIZE_ADDRESS__)
#define LQ_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LQ_UNDER_ASAN 1
#endif
#endif

using lqapp::LoadOptions;
using lqapp::Mesh;
using lqapp::MeshError;
using lqapp::MeshFormat;
using lqapp::load_mesh;
using lqapp::save_mesh;
using lqapp::test::TempDir;

namespace {

// This process's address-space size (VmSize), in KiB; 0 if unknown.
unsigned long long vm_size_kib()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    unsigned long long kib = 0;
    while (std::getline(status, line))
        if (line.rfind("VmSize:", 0) == 0)
            kib = std::strtoull(line.c_str() + 7, nullptr, 10);
    return kib;
}

bool under_valgrind()
{
#ifdef LQ_HAVE_VALGRIND_H
    if (RUNNING_ON_VALGRIND)
        return true;
#endif
    const char* env = std::getenv("LQ_TEST_UNDER_VALGRIND");
    return env && *env && std::strcmp(env, "0") != 0;
}

bool under_asan()
{
#ifdef LQ_UNDER_ASAN
    return true;
#else
    return false;
#endif
}

// `triangles` triangles that share no corner (a triangle soup): every
// corner is a vertex of its own, the worst case for STL's merging.
Mesh soup(std::size_t triangles)
{
    Mesh m;
    for (std::size_t t = 0; t < triangles; ++t) {
        const float x = static_cast<float>(t % 1000), y = static_cast<float>(t / 1000);
        const float corners[9] = {x, y, 0, x + 0.5f, y, 0, x, y + 0.5f, 0};
        m.positions.insert(m.positions.end(), corners, corners + 9);
        for (std::uint32_t k = 0; k < 3; ++k)
            m.triangles.push_back(static_cast<std::uint32_t>(3 * t) + k);
    }
    lqapp::recompute_normals(m);
    return m;
}

std::string expect_mesh_error(const std::string& path, const LoadOptions& options)
{
    try {
        const Mesh m = load_mesh(path, options);
        ADD_FAILURE() << path << " loaded (" << m.triangle_count() << " triangles) but should not have";
    } catch (const MeshError& e) {
        return e.what();
    }
    return "";
}

std::string read_bytes(const std::string& path) { return lqapp::test::read_file(path); }

}  // namespace

TEST(MeshMemory, EstimateOverTheBudgetFailsBeforeReading)
{
    TempDir dir;
    const Mesh sphere = lqapp::builtin_mesh("sphere", 1);
    for (const char* name : {"s.obj", "s.off", "s.ply", "s.stl"}) {
        SCOPED_TRACE(name);
        const std::string path = dir.path(name);
        save_mesh(sphere, path, false);
        const std::size_t file = read_bytes(path).size();
        // Counts plausible for the size, a budget that holds the file twice
        // over but not the mesh.
        LoadOptions small;
        small.memory_budget = 2 * file + 1;
        const std::string msg = expect_mesh_error(path, small);
        EXPECT_EQ(msg.rfind(path + ": loading it needs about ", 0), 0u) << msg;
        EXPECT_NE(msg.find(" MiB, "), std::string::npos) << msg;
        EXPECT_NE(msg.find(" MiB available"), std::string::npos) << msg;
        // A budget below the file itself fails before reading it.
        LoadOptions tiny;
        tiny.memory_budget = 1000;
        const std::string early = expect_mesh_error(path, tiny);
        EXPECT_EQ(early.rfind(path + ": reading it needs about ", 0), 0u) << early;
        EXPECT_NE(early.find("0.0 MiB available"), std::string::npos) << early;
        // The estimate is the threshold: at it the load goes through.
        const auto declared = lqapp::prescan::scan(path, read_bytes(path), lqapp::format_from_path(path), {});
        LoadOptions exact;
        exact.memory_budget = lqapp::prescan::estimate_load_bytes(declared, lqapp::format_from_path(path), file);
        EXPECT_EQ(load_mesh(path, exact).triangle_count(), sphere.triangle_count());
        exact.memory_budget -= 1;
        EXPECT_NE(expect_mesh_error(path, exact).find("loading it needs about"), std::string::npos);
    }
}

TEST(MeshMemory, AvailableMemoryIsPlausible)
{
    // Some memory is available (this test is running), and no more than the
    // machine's total or the address space.
    const std::size_t avail = lqapp::prescan::available_memory();
    EXPECT_GT(avail, std::size_t(1) << 20);
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    unsigned long long kib = 0;
    if (meminfo >> key >> kib && key == "MemTotal:") {
        EXPECT_LE(avail, kib * 1024);
    }
    // An address-space limit below what is free is honoured.
    struct rlimit old;
    ASSERT_EQ(getrlimit(RLIMIT_AS, &old), 0);
    if (old.rlim_cur == RLIM_INFINITY && !under_asan() && !under_valgrind()) {
        const pid_t child = fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            const unsigned long long vm_kib = vm_size_kib();
            struct rlimit rl;
            rl.rlim_cur = rl.rlim_max = vm_kib * 1024 + (std::size_t(64) << 20);
            if (setrlimit(RLIMIT_AS, &rl) != 0)
                _exit(3);
            const std::size_t a = lqapp::prescan::available_memory();
            // At most the headroom, and not nothing (MemAvailable may be
            // lower still on a busy machine).
            _exit(a <= (std::size_t(64) << 20) && a >= (std::size_t(1) << 20) ? 0 : 1);
        }
        int status = 0;
        ASSERT_EQ(waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 0) << "available_memory() ignored a 64 MiB RLIMIT_AS headroom";
    }
}

TEST(MeshMemory, EstimateBoundsTheMeasuredPeak)
{
    if (under_valgrind())
        GTEST_SKIP() << "valgrind replaces operator new, so the heap cannot be counted here";
    TempDir dir;
    struct Case {
        std::string name;
        Mesh mesh;
    };
    std::vector<Case> cases;
    cases.push_back({"sphere", lqapp::builtin_mesh("sphere", 1)});
    cases.push_back({"torus", lqapp::builtin_mesh("torus", 2)});
    for (std::size_t n : {3000u, 20000u})
        cases.push_back({"soup" + std::to_string(n), soup(n)});
    const char* formats[][2] = {{".obj", "0"}, {".off", "0"}, {".ply", "0"}, {".ply", "1"}, {".stl", "0"}, {".stl", "1"}};
    for (const auto& c : cases)
        for (const auto& f : formats) {
            const std::string path = dir.path(c.name + (f[1][0] == '1' ? "_b" : "") + f[0]);
            save_mesh(c.mesh, path, f[1][0] == '1');
            const std::string bytes = read_bytes(path);
            const MeshFormat format = lqapp::format_from_path(path);
            const auto declared = lqapp::prescan::scan(path, bytes, format, {});
            const std::size_t estimate = lqapp::prescan::estimate_load_bytes(declared, format, bytes.size());
            const std::size_t before = lqapp::test::heap_live();
            lqapp::test::reset_heap_peak();
            std::size_t triangles = 0;
            {
                const Mesh m = load_mesh(path);
                triangles = m.triangle_count();
            }
            const std::size_t peak = lqapp::test::heap_peak() - before;
            ASSERT_GT(peak, bytes.size()) << path << ": the heap counter saw nothing";
            const std::size_t vertices = format == MeshFormat::Stl ? declared.corners : declared.vertices;
            std::printf("  %-16s %8zu bytes %7zu v %7zu c  peak %9zu  estimate %9zu  (%.2f)\n",
                        (c.name + (f[1][0] == '1' ? "_b" : "") + f[0]).c_str(), bytes.size(), vertices,
                        declared.corners, peak, estimate, static_cast<double>(estimate) / static_cast<double>(peak));
            EXPECT_EQ(triangles, c.mesh.triangle_count()) << path;
            EXPECT_GE(estimate, peak) << path << ": the estimate is below the heap the load used";
            // And not so loose that it refuses loads that would fit (STL
            // counts every corner as a vertex: up to 4 times for a closed
            // mesh, whose vertices are shared by six corners).
            EXPECT_LE(estimate, (format == MeshFormat::Stl ? 4 : 3) * peak + (std::size_t(64) << 10)) << path;
        }
}

namespace {

// A binary STL of `triangles` unshared triangles, written directly (no
// mesh in memory).
void write_binary_stl_soup(const std::string& path, std::size_t triangles)
{
    std::string s(80, ' ');
    const auto n = static_cast<std::uint32_t>(triangles);
    for (int i = 0; i < 4; ++i)
        s.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
    s.reserve(84 + 50 * triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        const float x = static_cast<float>(t % 4096), y = static_cast<float>(t / 4096);
        const float v[12] = {0, 0, 1, x, y, 0, x + 0.5f, y, 0, x, y + 0.5f, 0};
        s.append(reinterpret_cast<const char*>(v), sizeof v);
        s.append(2, '\0');
    }
    std::ofstream(path, std::ios::binary) << s;
}

// Runs `load` in a child whose address space may grow `headroom` bytes
// beyond what it uses; returns the child's wait status. The child exits 0
// when the load threw a MeshError containing `fragment`, 1 when it loaded,
// 2 for a MeshError without it (printed), 3 for any other exception, 4
// when the limit could not be set.
int load_in_limited_child(const std::string& path, const LoadOptions& options, std::size_t headroom,
                          const std::string& fragment)
{
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t child = fork();
    if (child == 0) {
        const unsigned long long vm_kib = vm_size_kib();
        struct rlimit rl;
        rl.rlim_cur = rl.rlim_max = vm_kib * 1024 + headroom;
        if (vm_kib == 0 || setrlimit(RLIMIT_AS, &rl) != 0)
            _exit(4);
        try {
            const Mesh m = load_mesh(path, options);
            (void)m;
            _exit(1);
        } catch (const MeshError& e) {
            if (std::string(e.what()).find(fragment) != std::string::npos)
                _exit(0);
            std::fprintf(stderr, "child: %s\n", e.what());
            _exit(2);
        } catch (...) {
            _exit(3);
        }
    }
    int status = -1;
    if (child > 0)
        waitpid(child, &status, 0);
    return status;
}

}  // namespace

TEST(MeshMemory, ChildUnderAnAddressSpaceLimitGetsAMeshError)
{
    if (under_asan())
        GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space, RLIMIT_AS would stop it first";
    if (under_valgrind())
        GTEST_SKIP() << "valgrind manages the address space itself";
    struct rlimit current;
    if (getrlimit(RLIMIT_AS, &current) != 0 || current.rlim_cur != RLIM_INFINITY)
        GTEST_SKIP() << "an address-space limit is already set";
    TempDir dir;
    // 500 000 unshared triangles: a 25 MB file whose load needs about
    // 225 MB (about 150 bytes per corner measured), well over the 128 MiB
    // the child may add, and whose estimate says so (about 340 MB).
    const std::string path = dir.path("big.stl");
    write_binary_stl_soup(path, 500000);
    const std::size_t headroom = std::size_t(128) << 20;
    // The estimate sees it coming.
    int status = load_in_limited_child(path, {}, headroom, "loading it needs about");
    ASSERT_TRUE(WIFEXITED(status)) << "the child was killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "exit code: 1 loaded, 2 other MeshError, 3 other exception, 4 no limit";
    // With the estimate switched off (a budget of everything), the load
    // runs out for real: the failed allocation is a MeshError too.
    LoadOptions unchecked;
    unchecked.memory_budget = SIZE_MAX;
    status = load_in_limited_child(path, unchecked, headroom, "out of memory while loading");
    ASSERT_TRUE(WIFEXITED(status)) << "the child was killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "exit code: 1 loaded, 2 other MeshError, 3 other exception, 4 no limit";
}
