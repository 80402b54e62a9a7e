// Rays per second of quat-verify's tracer on a sphere of ≥ 1 M triangles
// (built-in "sphere" at detail 21: 24·21 stacks × 48·21 slices), the time
// to build its Embree scene, and the wall time of every named check (what
// `quat-verify --paper` does) at the default resolution 256 on the book.
#include "verify/checks.h"
#include "verify/embree_scene.h"
#include "verify/trace.h"

#include "common/builtin_meshes.h"

#include <benchmark/benchmark.h>

namespace {

constexpr int kSphereDetail = 21;

const lqapp::Mesh& big_sphere()
{
    static const lqapp::Mesh mesh = lqapp::builtin_mesh("sphere", kSphereDetail);
    return mesh;
}

void BM_SceneBuild(benchmark::State& state)
{
    const lqapp::Mesh& mesh = big_sphere();
    lqverify::EmbreeDevice device;
    for (auto _ : state) {
        lqverify::EmbreeScene scene(device, mesh.positions, mesh.triangles);
        benchmark::DoNotOptimize(scene.get());
    }
    state.counters["triangles"] = double(mesh.triangle_count());
}

// Arg 0: rays per side; 6 views; Arg 1: 8 = rtcIntersect8 packets, 1 = single rays.
void BM_TraceSphere(benchmark::State& state)
{
    const lqapp::Mesh& mesh = big_sphere();
    const lqapp::Bounds b = lqapp::bounds_of(mesh);
    lqverify::EmbreeDevice device;
    lqverify::EmbreeScene scene(device, mesh.positions, mesh.triangles);
    const lqverify::RayGrid grid = lqverify::make_ray_grid(b.center, b.radius, int(state.range(0)), 6);
    const auto packet = state.range(1) == 8 ? lqverify::Packet::Eight : lqverify::Packet::Single;
    std::size_t hits = 0;
    for (auto _ : state) {
        const lqverify::Hits h = lqverify::trace(device, scene, grid, packet);
        hits = h.hit_count();
        benchmark::DoNotOptimize(hits);
    }
    state.counters["triangles"] = double(mesh.triangle_count());
    state.counters["rays_per_second"] =
        benchmark::Counter(double(grid.ray_count()) * double(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["hit_fraction"] = double(hits) / double(grid.ray_count());
}

void BM_PaperChecks(benchmark::State& state)
{
    lqverify::VerifyOptions options;  // resolution 256, 6 views: the CLI defaults
    lqverify::Verifier verifier(lqapp::builtin_mesh("book"), options);
    bool all_passed = true;
    for (auto _ : state)
        for (const lqverify::CheckInfo& check : lqverify::check_list())
            all_passed = check.run(verifier).passed() && all_passed;
    if (!all_passed)
        state.SkipWithError("a check failed");
    state.counters["rays_per_second"] = benchmark::Counter(double(verifier.rays_cast()) / verifier.trace_seconds());
}

BENCHMARK(BM_SceneBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TraceSphere)->Args({256, 8})->Args({256, 1})->Args({1024, 8})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PaperChecks)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
