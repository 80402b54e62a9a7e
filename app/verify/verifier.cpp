#include "verify/verifier.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace lqverify {

const char* verdict_name(Verdict v) { return v == Verdict::Equal ? "equal" : "different"; }

namespace {

RayGrid grid_for(const lqapp::Mesh& mesh, const VerifyOptions& options)
{
    const std::string problem = lqapp::validate(mesh);
    if (!problem.empty())
        throw std::invalid_argument("mesh " + mesh.name + ": " + problem);
    const lqapp::Bounds b = lqapp::bounds_of(mesh);
    return make_ray_grid(b.center, b.radius, options.resolution, options.views);
}

}  // namespace

Verifier::Verifier(const lqapp::Mesh& mesh, const VerifyOptions& options)
    : mesh_(mesh),
      options_(options),
      grid_(grid_for(mesh, options)),
      device_(options.threads > 0 ? "threads=" + std::to_string(options.threads) : std::string())
{
    if (!std::isfinite(options.tolerance) || !(options.tolerance >= 0.0))
        throw std::invalid_argument("the tolerance must be a finite number >= 0");
}

void Verifier::include_in_bounds(const std::vector<float>& positions)
{
    double r2 = grid_.radius * grid_.radius;
    for (std::size_t i = 0; i + 2 < positions.size(); i += 3) {
        const double dx = positions[i] - grid_.center.x, dy = positions[i + 1] - grid_.center.y,
                     dz = positions[i + 2] - grid_.center.z;
        r2 = std::fmax(r2, dx * dx + dy * dy + dz * dz);
    }
    grid_.radius = std::sqrt(r2);
}

Hits Verifier::trace_pose(const Pose& pose)
{
    const std::vector<std::uint32_t>& tris = pose.triangles ? *pose.triangles : mesh_.triangles;
    EmbreeScene scene(device_, pose.positions, tris);
    const auto start = std::chrono::steady_clock::now();
    Hits hits = trace(device_, scene, grid_);
    trace_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rays_cast_ += grid_.ray_count();
    return hits;
}

Comparison Verifier::compare(const std::string& name, const Pose& a, const Pose& b, Verdict expected,
                             const std::string& image_subdir)
{
    Comparison c;
    c.name = name;
    c.a = a.label;
    c.b = b.label;
    c.expected = expected;
    const Hits ha = trace_pose(a);
    const Hits hb = trace_pose(b);
    c.stats = compare_hits(ha, hb, grid_.radius, options_.tolerance);
    c.verdict = c.stats.equal() ? Verdict::Equal : Verdict::Different;
    if (!options_.images_dir.empty()) {
        std::filesystem::path dir(options_.images_dir);
        if (!image_subdir.empty())
            dir /= image_subdir;
        c.images = write_comparison_images(dir.string(), grid_, ha, hb, options_.tolerance * grid_.radius);
    }
    return c;
}

}  // namespace lqverify
