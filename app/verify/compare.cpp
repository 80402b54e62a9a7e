#include "verify/compare.h"

#include <cmath>
#include <stdexcept>

namespace lqverify {

CompareStats compare_hits(const Hits& a, const Hits& b, double radius, double tolerance)
{
    if (a.t.size() != a.prim.size() || b.t.size() != b.prim.size() || a.size() != b.size())
        throw std::invalid_argument("the two traces have different ray counts");
    if (!std::isfinite(radius) || !(radius > 0.0))
        throw std::invalid_argument("the comparison radius must be finite and positive");
    if (!std::isfinite(tolerance) || !(tolerance >= 0.0))
        throw std::invalid_argument("the tolerance must be finite and non-negative");

    CompareStats s;
    s.rays = a.size();
    s.tolerance = tolerance;
    const double limit = tolerance * radius;
    double max_diff = 0.0;
    for (std::size_t i = 0; i < s.rays; ++i) {
        const bool ha = a.prim[i] != kNoHit, hb = b.prim[i] != kNoHit;
        s.hits_a += ha;
        s.hits_b += hb;
        if (ha != hb) {
            ++s.hit_miss;
            continue;
        }
        if (!ha)
            continue;
        const double diff = std::fabs(double(a.t[i]) - double(b.t[i]));
        if (diff > max_diff || std::isnan(diff))
            max_diff = std::isnan(diff) ? INFINITY : diff;
        if (a.prim[i] != b.prim[i])
            ++s.primitive;
        else if (!(diff <= limit))
            ++s.distance;
    }
    s.max_distance_difference = max_diff / radius;
    return s;
}

}  // namespace lqverify
