// The rays quat-verify casts: orthographic grids over the bounding sphere
// of the mesh, one per view direction.
//
// View k looks along dir (unit). Its image plane is spanned by the unit
// vectors right and up (orthonormal, right × up = dir; see make_view).
// Ray (row, col) of view k starts at
//   center − start_distance·radius·dir + s(col)·right + s(row)·up,
//   s(i) = radius·(−1 + 2·(i + offset)/resolution),
// runs along dir, and hits everything inside the sphere (origins lie
// start_distance = 2 radii behind the centre, so outside the sphere; the
// hit distance of a point inside is in [radius, 3·radius]). The cell
// offsets are 0.5 nudged by irrational fractions of a cell, so no ray runs
// exactly along an axis-aligned face or edge of a box mesh (where hit or
// miss would depend on the last bit of a vertex).
//
// Ray index = (view·resolution + row)·resolution + col.
#pragma once

#include <libquat/libquat.h>

#include <cstddef>
#include <vector>

namespace lqverify {

struct View {
    lq_vec3d dir;
    lq_vec3d right;
    lq_vec3d up;
};

// The first min(count, 6) views look along +x, −x, +y, −y, +z, −z; views
// beyond 6 come from a spherical Fibonacci set of count − 6 directions
// (z_i = 1 − (2i + 1)/n, longitude i·golden angle), deterministic.
// Throws std::invalid_argument for count < 1.
std::vector<View> make_views(int count);

// The image-plane basis for a unit direction (deterministic).
View make_view(lq_vec3d dir);

struct RayGrid {
    static constexpr double kStartDistance = 2.0;  // radii behind the centre
    static constexpr double kOffsetRight = 0.5 + 0.0173205080756887;  // √3/100
    static constexpr double kOffsetUp = 0.5 + 0.0141421356237310;     // √2/100

    lq_vec3d center{0, 0, 0};
    double radius = 1;
    int resolution = 1;
    std::vector<View> views;

    std::size_t rays_per_view() const { return std::size_t(resolution) * std::size_t(resolution); }
    std::size_t ray_count() const { return views.size() * rays_per_view(); }
    // Origin and (unit) direction of ray `index` < ray_count().
    void ray(std::size_t index, float origin[3], float direction[3]) const;
    // The same in double, for tests.
    void ray_d(std::size_t index, lq_vec3d& origin, lq_vec3d& direction) const;
};

// Limits the command line enforces (so a typo cannot ask for terabytes).
constexpr int kMaxResolution = 8192;
constexpr int kMaxViews = 1024;
constexpr std::size_t kMaxRays = std::size_t(1) << 26;  // 512 MiB of hits per side

// Throws std::invalid_argument naming the problem for resolution outside
// [1, kMaxResolution], views outside [1, kMaxViews], more than kMaxRays
// rays, or a radius that is not finite and > 0 (a mesh of zero extent).
RayGrid make_ray_grid(lq_vec3d center, double radius, int resolution, int views);

}  // namespace lqverify
