// A verification session: one mesh, one ray grid over its bounding sphere,
// one Embree device; compares pairs of rotated copies of the mesh.
#pragma once

#include "common/mesh.h"
#include "verify/compare.h"
#include "verify/embree_scene.h"
#include "verify/images.h"
#include "verify/ray_grid.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lqverify {

struct VerifyOptions {
    int resolution = 256;  // rays per side per view
    int views = 6;
    double tolerance = kDefaultTolerance;  // relative to the mesh radius
    std::string images_dir;                // "" = no images
    int threads = 0;                       // Embree's "threads=" (0 = its default)
};

// One side of a comparison: vertex positions for the session's triangles
// (or for `triangles` when given, e.g. a second mesh) and a label.
struct Pose {
    std::string label;
    std::vector<float> positions;
    const std::vector<std::uint32_t>* triangles = nullptr;
};

enum class Verdict { Equal, Different };
const char* verdict_name(Verdict v);  // "equal" / "different"

struct Comparison {
    std::string name;   // unique within a run; used as the image sub-directory
    std::string a, b;   // the pose labels
    CompareStats stats;
    Verdict verdict = Verdict::Equal;   // measured
    Verdict expected = Verdict::Equal;  // what the check predicts
    ImagePaths images;                  // empty unless images were asked for
    bool passed() const { return verdict == expected; }
};

class Verifier {
public:
    // Throws std::invalid_argument for an invalid mesh (lqapp::validate) or
    // bad grid options (make_ray_grid), EmbreeError when Embree fails.
    Verifier(const lqapp::Mesh& mesh, const VerifyOptions& options);

    const lqapp::Mesh& mesh() const { return mesh_; }
    const RayGrid& grid() const { return grid_; }
    const VerifyOptions& options() const { return options_; }
    lq_vec3d center() const { return grid_.center; }
    double radius() const { return grid_.radius; }

    // Grows the grid's sphere (before any comparison) so that it also
    // holds `positions`, for a second mesh compared against the first.
    void include_in_bounds(const std::vector<float>& positions);

    // Traces both poses and compares. Images go to
    // <images_dir>/<image_subdir> when images were asked for (image_subdir
    // "" writes into images_dir itself).
    Comparison compare(const std::string& name, const Pose& a, const Pose& b, Verdict expected,
                       const std::string& image_subdir);

    // Totals over every compare() so far.
    std::size_t rays_cast() const { return rays_cast_; }
    double trace_seconds() const { return trace_seconds_; }

private:
    Hits trace_pose(const Pose& pose);

    lqapp::Mesh mesh_;
    VerifyOptions options_;
    RayGrid grid_;
    EmbreeDevice device_;
    std::size_t rays_cast_ = 0;
    double trace_seconds_ = 0;
};

}  // namespace lqverify
