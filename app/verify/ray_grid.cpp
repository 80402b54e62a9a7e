#include "verify/ray_grid.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lqverify {

namespace {

lq_vec3d cross(lq_vec3d a, lq_vec3d b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

lq_vec3d normalized(lq_vec3d v)
{
    const double n = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return {v.x / n, v.y / n, v.z / n};
}

}  // namespace

View make_view(lq_vec3d dir)
{
    View view;
    view.dir = normalized(dir);
    // Any helper not parallel to dir works; z unless dir is close to it.
    const lq_vec3d helper = std::fabs(view.dir.z) < 0.9 ? lq_vec3d{0, 0, 1} : lq_vec3d{1, 0, 0};
    view.right = normalized(cross(helper, view.dir));
    view.up = cross(view.dir, view.right);
    return view;
}

std::vector<View> make_views(int count)
{
    if (count < 1)
        throw std::invalid_argument("the number of views must be at least 1");
    static const lq_vec3d axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<View> views;
    for (int i = 0; i < count && i < 6; ++i)
        views.push_back(make_view(axes[i]));
    // Spherical Fibonacci points (González 2010, "Measurement of areas on a
    // sphere using Fibonacci and latitude–longitude lattices").
    const int n = count - 6;
    const double golden_angle = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / n;
        const double rho = std::sqrt(std::fmax(0.0, 1.0 - z * z));
        const double phi = golden_angle * i;
        views.push_back(make_view({rho * std::cos(phi), rho * std::sin(phi), z}));
    }
    return views;
}

void RayGrid::ray_d(std::size_t index, lq_vec3d& origin, lq_vec3d& direction) const
{
    const std::size_t per_view = rays_per_view();
    const View& view = views[index / per_view];
    const std::size_t in_view = index % per_view;
    const double row = double(in_view / std::size_t(resolution));
    const double col = double(in_view % std::size_t(resolution));
    const double su = radius * (-1.0 + 2.0 * (col + kOffsetRight) / resolution);
    const double sv = radius * (-1.0 + 2.0 * (row + kOffsetUp) / resolution);
    const double back = -kStartDistance * radius;
    origin = {center.x + back * view.dir.x + su * view.right.x + sv * view.up.x,
              center.y + back * view.dir.y + su * view.right.y + sv * view.up.y,
              center.z + back * view.dir.z + su * view.right.z + sv * view.up.z};
    direction = view.dir;
}

void RayGrid::ray(std::size_t index, float origin[3], float direction[3]) const
{
    lq_vec3d o, d;
    ray_d(index, o, d);
    origin[0] = float(o.x);
    origin[1] = float(o.y);
    origin[2] = float(o.z);
    direction[0] = float(d.x);
    direction[1] = float(d.y);
    direction[2] = float(d.z);
}

RayGrid make_ray_grid(lq_vec3d center, double radius, int resolution, int views)
{
    if (resolution < 1 || resolution > kMaxResolution)
        throw std::invalid_argument("the resolution must be between 1 and " + std::to_string(kMaxResolution) +
                                    " rays per side, not " + std::to_string(resolution));
    if (views < 1 || views > kMaxViews)
        throw std::invalid_argument("the number of views must be between 1 and " + std::to_string(kMaxViews) +
                                    ", not " + std::to_string(views));
    if (std::size_t(views) * std::size_t(resolution) * std::size_t(resolution) > kMaxRays)
        throw std::invalid_argument("views x resolution^2 exceeds " + std::to_string(kMaxRays) + " rays");
    if (!std::isfinite(radius) || !(radius > 0.0))
        throw std::invalid_argument("the mesh has zero extent (bounding radius " + std::to_string(radius) +
                                    "): there is nothing to ray-cast");
    if (!std::isfinite(center.x) || !std::isfinite(center.y) || !std::isfinite(center.z))
        throw std::invalid_argument("the mesh centre is not finite");
    RayGrid grid;
    grid.center = center;
    grid.radius = radius;
    grid.resolution = resolution;
    grid.views = make_views(views);
    return grid;
}

}  // namespace lqverify
