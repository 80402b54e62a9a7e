// The per-frame CPU work quat-viewer does to rotate its mesh: for each view,
// rotate_into (scene_view.cpp → mesh_to_vtk.cpp), i.e. rotate_mesh's two
// lq_batchf_rotate calls (positions, then normals) writing straight into
// the vtkPolyData's float arrays, plus the Modified() marks. Measured on a
// built-in torus of about one million vertices, for each ISA the CPU
// supports (forced with lq_isa_force), for one view and for the default
// scene's two views. Report: median of the repetitions (Google Benchmark's
// *_median rows), in ms per frame.
#include "mesh_to_vtk.h"
#include "scene_model.h"

#include "common/builtin_meshes.h"

#include <libquat/libquat.h>

#include <vtkPolyData.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

// 2304·30² triangles, 1152·30² ≈ 1.04 M vertices.
constexpr int kTorusDetail = 30;

// The ISA run-time dispatch chose, restored after each forced run.
lq_isa g_best = LQ_ISA_SCALAR;

const lqapp::Mesh& mesh()
{
    static const lqapp::Mesh m = lqapp::builtin_mesh("torus", kTorusDetail);
    return m;
}

// One frame of `views` views at animation time t: each view rotates the
// mesh by its own orientation into its own polydata, as the strip does.
void rotate_frame(benchmark::State& state, lq_isa isa, int views)
{
    if (lq_isa_force(isa) != LQ_OK || lq_isa_active() != isa) {
        state.SkipWithError("ISA not available");
        return;
    }
    const lqapp::Mesh& m = mesh();
    // Built once: each repetition reuses them, as the window reuses its views'.
    static std::vector<vtkSmartPointer<vtkPolyData>> polys;
    while (static_cast<int>(polys.size()) < views) polys.push_back(quatviewer::make_polydata(m));
    double t = 0;
    for (auto _ : state) {
        for (int v = 0; v < views; ++v) {
            // A different orientation every frame, as playback gives.
            const lq_quatd q = lq_quatd_from_axis_angle({0.3, -0.5, 0.8}, t + v);
            if (quatviewer::rotate_into(m, q, polys[static_cast<std::size_t>(v)], nullptr) != LQ_OK) {
                state.SkipWithError("rotate_into failed");
                return;
            }
        }
        t += 0.01;
        benchmark::ClobberMemory();
    }
    const double bytes = 2.0 * 2.0 * 12.0 * static_cast<double>(m.vertex_count()) * views;  // read + write, pos + normals
    state.SetBytesProcessed(static_cast<int64_t>(bytes) * state.iterations());
    state.counters["vertices"] = static_cast<double>(m.vertex_count());
    state.counters["views"] = views;
    lq_isa_force(g_best);
}

}  // namespace

int main(int argc, char** argv)
{
    g_best = lq_isa_active();
    std::printf("libquat %s, ISA chosen at run time: %s; mesh: torus detail %d, %zu vertices, %zu triangles\n",
                lq_version_string(), lq_isa_name(g_best), kTorusDetail, mesh().vertex_count(), mesh().triangle_count());
    for (int isa = 0; isa < LQ_ISA_COUNT; ++isa) {
        const auto i = static_cast<lq_isa>(isa);
        if (!(lq_isa_supported() & (1u << isa))) continue;
        for (int views : {1, 2}) {
            const std::string name = std::string("viewer_rotate_frame/") + lq_isa_name(i) + "/views:" + std::to_string(views);
            benchmark::RegisterBenchmark(name.c_str(), rotate_frame, i, views)
                ->Unit(benchmark::kMillisecond)
                ->Repetitions(20)
                ->ReportAggregatesOnly(true)
                ->MinTime(0.05)
                ->UseRealTime();
        }
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
