// Comparing the hits of two traces of the same ray grid, ray by ray.
#pragma once

#include "verify/trace.h"

#include <cstddef>

namespace lqverify {

// Default tolerance on hit distances, relative to the mesh radius.
constexpr double kDefaultTolerance = 1e-4;

struct CompareStats {
    std::size_t rays = 0;
    std::size_t hits_a = 0;
    std::size_t hits_b = 0;
    // Each ray counts in at most one kind, checked in this order:
    std::size_t hit_miss = 0;   // one side hit, the other missed
    std::size_t primitive = 0;  // both hit, different triangles
    std::size_t distance = 0;   // same triangle, |t_a − t_b| > tolerance·radius
    // max |t_a − t_b| / radius over rays that hit on both sides (whatever
    // triangle); 0 when no ray hit on both.
    double max_distance_difference = 0;
    double tolerance = kDefaultTolerance;  // relative to the radius, as given

    std::size_t mismatches() const { return hit_miss + primitive + distance; }
    bool equal() const { return mismatches() == 0; }
};

// Compares a and b (the same grid traced twice). Throws
// std::invalid_argument when the sizes differ, the radius is not finite
// and > 0, or the tolerance is not finite and ≥ 0. A NaN distance on a
// ray that hit on both sides counts as a distance mismatch.
CompareStats compare_hits(const Hits& a, const Hits& b, double radius, double tolerance = kDefaultTolerance);

}  // namespace lqverify
