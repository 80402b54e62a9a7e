// The ray grid: counts, directions, origins outside the sphere, coverage.
#include "verify/ray_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace {

using lqverify::make_ray_grid;
using lqverify::make_views;
using lqverify::RayGrid;

double dot(lq_vec3d a, lq_vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(lq_vec3d a) { return std::sqrt(dot(a, a)); }
lq_vec3d sub(lq_vec3d a, lq_vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
lq_vec3d cross(lq_vec3d a, lq_vec3d b)
{
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

TEST(RayGrid, CountIsViewsTimesResolutionSquared)
{
    EXPECT_EQ(make_ray_grid({0, 0, 0}, 1, 16, 6).ray_count(), 6u * 16 * 16);
    EXPECT_EQ(make_ray_grid({0, 0, 0}, 1, 7, 10).ray_count(), 10u * 7 * 7);
    EXPECT_EQ(make_ray_grid({0, 0, 0}, 1, 1, 1).ray_count(), 1u);
}

TEST(RayGrid, FirstSixViewsAreTheAxes)
{
    const auto views = make_views(6);
    const lq_vec3d axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    ASSERT_EQ(views.size(), 6u);
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(views[i].dir.x, axes[i].x);
        EXPECT_EQ(views[i].dir.y, axes[i].y);
        EXPECT_EQ(views[i].dir.z, axes[i].z);
    }
    EXPECT_EQ(make_views(2).size(), 2u);
    EXPECT_THROW(make_views(0), std::invalid_argument);
}

TEST(RayGrid, ViewBasesAreOrthonormalAndRightHanded)
{
    for (const auto& v : make_views(40)) {
        EXPECT_NEAR(norm(v.dir), 1, 1e-12);
        EXPECT_NEAR(norm(v.right), 1, 1e-12);
        EXPECT_NEAR(norm(v.up), 1, 1e-12);
        EXPECT_NEAR(dot(v.dir, v.right), 0, 1e-12);
        EXPECT_NEAR(dot(v.dir, v.up), 0, 1e-12);
        EXPECT_NEAR(dot(v.right, v.up), 0, 1e-12);
        const lq_vec3d c = cross(v.right, v.up);
        EXPECT_NEAR(norm(sub(c, v.dir)), 0, 1e-12);
    }
}

TEST(RayGrid, FibonacciViewsAreDistinctAndSpreadOut)
{
    const auto views = make_views(6 + 200);
    lq_vec3d mean{0, 0, 0};
    for (std::size_t i = 6; i < views.size(); ++i) {
        mean.x += views[i].dir.x / 200;
        mean.y += views[i].dir.y / 200;
        mean.z += views[i].dir.z / 200;
        for (std::size_t j = 6; j < i; ++j)
            EXPECT_LT(dot(views[i].dir, views[j].dir), 1 - 1e-6) << i << " " << j;
    }
    // An even spread over the sphere averages to the centre.
    EXPECT_LT(norm(mean), 0.02);
}

TEST(RayGrid, RaysAreUnitAndStartOutsideTheSphere)
{
    const lq_vec3d c{1, -2, 3};
    const double r = 2.5;
    const RayGrid g = make_ray_grid(c, r, 9, 14);
    for (std::size_t i = 0; i < g.ray_count(); ++i) {
        lq_vec3d o, d;
        g.ray_d(i, o, d);
        EXPECT_NEAR(norm(d), 1, 1e-12);
        EXPECT_GT(norm(sub(o, c)), r * 1.99);
        // The origin lies 2 radii behind the centre, along the view direction.
        EXPECT_NEAR(dot(sub(c, o), d), 2 * r, 1e-9);
        float of[3], df[3];
        g.ray(i, of, df);
        EXPECT_FLOAT_EQ(of[0], float(o.x));
        EXPECT_FLOAT_EQ(df[2], float(d.z));
    }
}

TEST(RayGrid, CoversTheSphereInEveryView)
{
    // Every point of the ball projects, in every view, within one cell of a
    // ray of that view (half a cell diagonal plus the nudge).
    const lq_vec3d c{0.5, 0, -1};
    const double r = 3;
    const int res = 12;
    const RayGrid g = make_ray_grid(c, r, res, 8);
    const double cell = 2 * r / res;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int n = 0; n < 200; ++n) {
        lq_vec3d p;
        do {
            p = {u(rng), u(rng), u(rng)};
        } while (dot(p, p) > 1);
        p = {c.x + r * p.x, c.y + r * p.y, c.z + r * p.z};
        for (std::size_t v = 0; v < g.views.size(); ++v) {
            double best = 1e300;
            for (std::size_t k = 0; k < g.rays_per_view(); ++k) {
                lq_vec3d o, d;
                g.ray_d(v * g.rays_per_view() + k, o, d);
                const lq_vec3d w = sub(p, o);
                const double along = dot(w, d);
                const lq_vec3d perp{w.x - along * d.x, w.y - along * d.y, w.z - along * d.z};
                best = std::fmin(best, norm(perp));
                EXPECT_GT(along, 0);  // the point lies ahead of every ray origin
            }
            EXPECT_LE(best, cell * 0.75) << "view " << v;
        }
    }
}

TEST(RayGrid, RejectsBadParameters)
{
    EXPECT_THROW(make_ray_grid({0, 0, 0}, 1, 0, 6), std::invalid_argument);
    EXPECT_THROW(make_ray_grid({0, 0, 0}, 1, lqverify::kMaxResolution + 1, 6), std::invalid_argument);
    EXPECT_THROW(make_ray_grid({0, 0, 0}, 1, 16, 0), std::invalid_argument);
    EXPECT_THROW(make_ray_grid({0, 0, 0}, 1, 8192, 1024), std::invalid_argument);  // too many rays
    EXPECT_THROW(make_ray_grid({0, 0, 0}, 0, 16, 6), std::invalid_argument);       // zero extent
    EXPECT_THROW(make_ray_grid({0, 0, 0}, std::nan(""), 16, 6), std::invalid_argument);
    EXPECT_THROW(make_ray_grid({0, 0, 0}, INFINITY, 16, 6), std::invalid_argument);
    EXPECT_THROW(make_ray_grid({NAN, 0, 0}, 1, 16, 6), std::invalid_argument);
}

}  // namespace
