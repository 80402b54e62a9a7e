// Casting a RayGrid into an EmbreeScene, in parallel over grid rows (TBB).
#pragma once

#include "verify/embree_scene.h"
#include "verify/ray_grid.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lqverify {

// Primitive id of a ray that hit nothing (Embree's invalid id).
constexpr std::uint32_t kNoHit = RTC_INVALID_GEOMETRY_ID;

// Per ray of a grid: the hit distance (+inf for a miss) and the triangle
// index hit first (kNoHit for a miss).
struct Hits {
    std::vector<float> t;
    std::vector<std::uint32_t> prim;

    std::size_t size() const { return t.size(); }
    std::size_t hit_count() const;
};

// Packets of 8 rays (rtcIntersect8, the default) or single rays
// (rtcIntersect1); both give the same hits, which a test checks.
enum class Packet { Single, Eight };

// Casts every ray of `grid` (tnear 0, tfar +inf, mask 0xFFFFFFFF). Throws
// EmbreeError when Embree reports an error during the traversal.
Hits trace(EmbreeDevice& device, const EmbreeScene& scene, const RayGrid& grid, Packet packet = Packet::Eight);

}  // namespace lqverify
