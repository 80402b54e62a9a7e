// A very large mesh end to end, the way a user's file goes: the built-in
// sphere at a detail giving more than 10 M triangles is written to a
// binary PLY file, loaded back through lqapp::load_mesh (pre-scan, OpenMesh,
// flattening, normals, validation), rotated with libquat's batch path
// (lq_batchd_rotate, through the verifier's rotate_positions) and ray-cast
// by the verifier: q against the same rotation written as the negated axis
// and the complementary angle (−q) must be equal with no mismatch, and a
// rotation 0.01° further must be different. Prints its figures (sizes,
// times, peak memory) and bounds the peak resident memory.
//
// Binary PLY because OpenMesh reads it fastest of the formats load_mesh
// takes: at this size binary STL took about 6 times as long (its reader
// merges the 30 M corners by position through an ordered map) and
// needed half as much memory again.
#include "common/builtin_meshes.h"
#include "common/mesh.h"
#include "common/mesh_io.h"
#include "verify/rotate.h"
#include "verify/verifier.h"

#include <libquat/libquat.h>

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// Sphere detail 66: 2304·66² − 96·66 = 10,029,888 triangles, 5,014,946
// vertices — the smallest detail above 10 M.
constexpr int kDetail = 66;
constexpr std::size_t kMinTriangles = 10000000;

// Peak resident memory allowed for the whole test. Measured: 1.0 GiB
// after loading (OpenMesh's half-edge copy of the mesh, ~0.6 GiB, next to
// the file's bytes and the flat mesh) and 1.5 GiB at the end (the
// verifier's copy of the mesh, three poses and Embree's BVH of one pose).
// 3 GiB is twice that: a change that doubles the working set (a second
// OpenMesh mesh, the file read twice, BVHs of both poses kept) fails, while
// allocator and Embree variation do not. Embree is held to 2 threads so its
// per-thread build memory does not grow with the machine's core count.
// Far below 24 GiB, so two such processes fit with room to spare.
constexpr double kPeakRssBoundGiB = 3.0;
constexpr int kEmbreeThreads = 2;

// The verifier's grid: 6 views of 128 × 128 rays (98,304 rays), enough
// to see triangles of this size change (0.002 rad wide) without making
// tracing the cost.
constexpr int kResolution = 128;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

void figure(const char* key, double value, const char* unit) {
    ::testing::Test::RecordProperty(key, std::to_string(value));
    // Counts print in full, measurements to 4 significant digits.
    if (value == std::floor(value) && std::fabs(value) < 1e15)
        std::printf("[ figure ] %s = %.0f %s\n", key, value, unit);
    else
        std::printf("[ figure ] %s = %.4g %s\n", key, value, unit);
    std::fflush(stdout);
}

double peak_rss_gib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_maxrss) / (1024.0 * 1024.0);  // ru_maxrss is in KiB on Linux
}

// VmHWM ("high water mark") of /proc/self/status in GiB, or -1 when the
// file or the line is missing (not Linux, restricted /proc).
double vm_hwm_gib() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("VmHWM:", 0) == 0) {
            const long long kib = std::atoll(line.c_str() + 6);
            return double(kib) / (1024.0 * 1024.0);
        }
    }
    return -1;
}

// FNV-1a over raw bytes: a fingerprint of the arrays written, so the
// original mesh need not be kept in memory while the file is loaded.
std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t h = 1469598103934665603ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;
    }
    return h;
}

// A binary little-endian PLY file (Turk's format as documented by Paul
// Bourke: header lines, then each element's properties packed in order),
// written here rather than by lqapp::save_mesh so that what load_mesh reads
// is a file from an independent writer. Returns "" or the problem.
std::string write_binary_ply(const lqapp::Mesh& mesh, const std::string& path) {
    static_assert(sizeof(float) == 4 && sizeof(std::uint32_t) == 4, "PLY float and int are 4 bytes");
    const std::uint32_t one = 1;
    unsigned char first = 0;
    std::memcpy(&first, &one, 1);
    if (first != 1) return "this writer assumes a little-endian host";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return "cannot create " + path;
    out << "ply\nformat binary_little_endian 1.0\ncomment libquat large-mesh stress test\n"
        << "element vertex " << mesh.vertex_count() << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "element face " << mesh.triangle_count() << "\nproperty list uchar int vertex_indices\nend_header\n";
    out.write(reinterpret_cast<const char*>(mesh.positions.data()),
              static_cast<std::streamsize>(mesh.positions.size() * sizeof(float)));
    // Faces in chunks: a count byte (3) and three indices each.
    constexpr std::size_t kChunk = 1 << 16;
    std::vector<char> buf(kChunk * 13);
    for (std::size_t t0 = 0; t0 < mesh.triangle_count(); t0 += kChunk) {
        const std::size_t n = std::min(kChunk, mesh.triangle_count() - t0);
        char* b = buf.data();
        for (std::size_t t = t0; t < t0 + n; ++t) {
            *b++ = 3;
            std::memcpy(b, &mesh.triangles[3 * t], 12);
            b += 12;
        }
        out.write(buf.data(), static_cast<std::streamsize>(n * 13));
    }
    out.close();
    if (!out) return "could not write " + path + " (disk full?)";
    return "";
}

// Removes the file when the test ends, passed or failed (a failed ASSERT
// returns from the test body, an exception unwinds through here).
class TempFile {
public:
    explicit TempFile(std::string path) : path_(std::move(path)) { remove(); }
    ~TempFile() { remove(); }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    const std::string& path() const { return path_; }

private:
    void remove() {
        std::error_code ec;
        std::filesystem::remove(path_, ec);
    }
    std::string path_;
};

std::string scratch_path() {
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
    if (ec) dir = ".";
    return (dir / ("lq-large-mesh-" + std::to_string(getpid()) + ".ply")).string();
}

TEST(LargeMesh, LoadsRotatesAndVerifiesTenMillionTriangles) {
    const auto total_start = Clock::now();
    std::printf("[ figure ] ISA = %s\n", lq_isa_name(lq_isa_active()));

    // 1. Build and write.
    auto start = Clock::now();
    const std::size_t expected_triangles = lqapp::builtin_triangle_count("sphere", kDetail);
    ASSERT_GE(expected_triangles, kMinTriangles);
    std::size_t vertices = 0;
    std::uint64_t position_hash = 0, triangle_hash = 0;
    TempFile file(scratch_path());
    {
        const lqapp::Mesh sphere = lqapp::builtin_mesh("sphere", kDetail);
        ASSERT_EQ(sphere.triangle_count(), expected_triangles);
        vertices = sphere.vertex_count();
        position_hash = fnv1a(sphere.positions.data(), sphere.positions.size() * sizeof(float));
        triangle_hash = fnv1a(sphere.triangles.data(), sphere.triangles.size() * sizeof(std::uint32_t));
        figure("build_seconds", seconds_since(start), "s");
        start = Clock::now();
        const std::string problem = write_binary_ply(sphere, file.path());
        ASSERT_EQ(problem, "");
        figure("write_seconds", seconds_since(start), "s");
    }  // the original is freed before loading, so the peak is the loader's
    std::error_code ec;
    const double file_bytes = double(std::filesystem::file_size(file.path(), ec));
    ASSERT_FALSE(ec) << ec.message();
    figure("triangles", double(expected_triangles), "");
    figure("vertices", double(vertices), "");
    figure("file_MiB", file_bytes / (1024.0 * 1024.0), "MiB");
    // The header plus 12 bytes per vertex and 13 per face: nothing lost.
    EXPECT_GT(file_bytes, 12.0 * double(vertices) + 13.0 * double(expected_triangles));
    EXPECT_LT(file_bytes, 12.0 * double(vertices) + 13.0 * double(expected_triangles) + 512);

    // 2. Load through the path users take.
    start = Clock::now();
    lqapp::Mesh mesh;
    try {
        mesh = lqapp::load_mesh(file.path());
    } catch (const std::exception& e) {
        FAIL() << "load_mesh: " << e.what();
    }
    const double load_seconds = seconds_since(start);
    figure("load_seconds", load_seconds, "s");
    figure("load_million_triangles_per_second", double(expected_triangles) / 1e6 / load_seconds, "M/s");
    figure("peak_rss_after_load_GiB", peak_rss_gib(), "GiB");
    ASSERT_EQ(mesh.triangle_count(), expected_triangles);
    ASSERT_EQ(mesh.vertex_count(), vertices);
    // Binary PLY keeps every float bit and the face order.
    EXPECT_EQ(fnv1a(mesh.positions.data(), mesh.positions.size() * sizeof(float)), position_hash);
    EXPECT_EQ(fnv1a(mesh.triangles.data(), mesh.triangles.size() * sizeof(std::uint32_t)), triangle_hash);
    EXPECT_EQ(mesh.normals.size(), mesh.positions.size());
    EXPECT_EQ(lqapp::validate(mesh), "");

    // 3. Rotate: q from an axis and angle, and the same rotation as the
    // negated axis with the complementary angle 2π − θ, which is −q
    // (cos(π − θ/2) = −cos(θ/2), −n·sin(π − θ/2) = −n·sin(θ/2)) computed
    // by a different rounding path; and a rotation 0.01° further.
    lqverify::VerifyOptions options;
    options.resolution = kResolution;
    options.threads = kEmbreeThreads;
    std::unique_ptr<lqverify::Verifier> verifier;
    start = Clock::now();
    try {
        verifier = std::make_unique<lqverify::Verifier>(mesh, options);
    } catch (const std::exception& e) {
        FAIL() << "Verifier: " << e.what();
    }
    const lq_vec3d centre = verifier->center();
    // The verifier keeps its own copy; this one is no longer needed.
    std::vector<float> positions = std::move(mesh.positions);
    mesh = lqapp::Mesh{};
    figure("verifier_setup_seconds", seconds_since(start), "s");

    const lq_vec3d axis{0.267, -0.534, 0.802};  // from_axis_angle normalises it
    const double theta = 2.0;  // radians
    const lq_quatd q = lq_quatd_from_axis_angle(axis, theta);
    const lq_quatd q_neg = lq_quatd_from_axis_angle(lq_vec3d{-axis.x, -axis.y, -axis.z}, 2 * kPi - theta);
    const lq_quatd q_off = lq_quatd_from_axis_angle(axis, theta + 0.01 * kPi / 180);
    ASSERT_LT(q.w * q_neg.w + q.x * q_neg.x + q.y * q_neg.y + q.z * q_neg.z, -0.999999) << "not −q";

    lqverify::Pose a, b, c;
    start = Clock::now();
    try {
        a = {"q", lqverify::rotate_positions(positions, centre, q, lqverify::RotationPath::BatchDouble), nullptr};
        b = {"-q", lqverify::rotate_positions(positions, centre, q_neg, lqverify::RotationPath::BatchDouble),
             nullptr};
        c = {"q+0.01deg",
             lqverify::rotate_positions(positions, centre, q_off, lqverify::RotationPath::BatchDouble), nullptr};
    } catch (const std::exception& e) {
        FAIL() << "rotate_positions: " << e.what();
    }
    const double rotate_seconds = seconds_since(start);
    figure("rotate_seconds_3_poses", rotate_seconds, "s");
    figure("rotate_million_vertices_per_second", 3.0 * double(vertices) / 1e6 / rotate_seconds, "M/s");
    // The float batch kernel alone, as the viewer runs it every frame.
    {
        std::vector<float> out(positions.size());
        const lq_quatf qf{float(q.w), float(q.x), float(q.y), float(q.z)};
        start = Clock::now();
        const lq_status status = lq_batchf_rotate(qf, positions.data(), 0, out.data(), 0, vertices);
        const double kernel_seconds = seconds_since(start);
        ASSERT_EQ(status, LQ_OK) << lq_status_message(status);
        figure("lq_batchf_rotate_seconds", kernel_seconds, "s");
        figure("lq_batchf_rotate_million_vertices_per_second", double(vertices) / 1e6 / kernel_seconds, "M/s");
        // A rotation keeps every vertex's distance from the origin.
        double worst = 0;
        for (std::size_t i = 0; i < positions.size(); i += 3) {
            const double r0 = std::sqrt(double(positions[i]) * positions[i] + double(positions[i + 1]) * positions[i + 1] +
                                        double(positions[i + 2]) * positions[i + 2]);
            const double r1 = std::sqrt(double(out[i]) * out[i] + double(out[i + 1]) * out[i + 1] +
                                        double(out[i + 2]) * out[i + 2]);
            worst = std::max(worst, std::fabs(r1 - r0));
        }
        EXPECT_LT(worst, 1e-6) << "lq_batchf_rotate changed a vertex's length";
    }
    positions = {};

    // 4. Verify.
    start = Clock::now();
    lqverify::Comparison same, different;
    try {
        same = verifier->compare("q-vs-minus-q", a, b, lqverify::Verdict::Equal, "");
        different = verifier->compare("q-vs-off-by-0.01deg", a, c, lqverify::Verdict::Different, "");
    } catch (const std::exception& e) {
        FAIL() << "compare: " << e.what();
    }
    figure("verify_seconds_2_comparisons", seconds_since(start), "s");
    figure("rays_per_comparison", double(same.stats.rays), "");
    figure("hits_q", double(same.stats.hits_a), "");
    figure("mismatches_q_vs_minus_q", double(same.stats.mismatches()), "");
    figure("mismatches_q_vs_off", double(different.stats.mismatches()), "");
    EXPECT_EQ(same.verdict, lqverify::Verdict::Equal);
    EXPECT_EQ(same.stats.mismatches(), 0u);
    EXPECT_EQ(same.stats.rays, std::size_t(6) * kResolution * kResolution);
    // The sphere fills most of the grid's square (π/4 of it).
    EXPECT_GT(same.stats.hits_a, same.stats.rays / 2);
    EXPECT_EQ(different.verdict, lqverify::Verdict::Different);
    // A sphere rotated about its centre keeps its silhouette and distances:
    // only the triangles under the rays change.
    EXPECT_GT(different.stats.primitive, 0u);

    // 5. Memory.
    const double peak = peak_rss_gib(), hwm = vm_hwm_gib();
    figure("peak_rss_GiB", peak, "GiB");
    figure("vm_hwm_GiB", hwm, "GiB");
    figure("total_seconds", seconds_since(total_start), "s");
    EXPECT_LT(peak, kPeakRssBoundGiB);
    if (hwm >= 0) {
        EXPECT_LT(hwm, kPeakRssBoundGiB);
    }
}

// Runs after the test above (same process, same scratch name): its file
// is gone, whatever its outcome.
TEST(LargeMesh, LeavesNoTemporaryFile) {
    std::error_code ec;
    EXPECT_FALSE(std::filesystem::exists(scratch_path(), ec)) << scratch_path();
}

}  // namespace
