// The comparator on hand-made hit arrays.
#include "verify/compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

using lqverify::compare_hits;
using lqverify::Hits;
using lqverify::kNoHit;

constexpr float kInf = std::numeric_limits<float>::infinity();

Hits make(std::vector<float> t, std::vector<std::uint32_t> prim) { return Hits{std::move(t), std::move(prim)}; }

TEST(Compare, IdenticalTracesAreEqual)
{
    const Hits a = make({1.0f, kInf, 2.5f}, {3, kNoHit, 7});
    const auto s = compare_hits(a, a, 1.0);
    EXPECT_TRUE(s.equal());
    EXPECT_EQ(s.rays, 3u);
    EXPECT_EQ(s.hits_a, 2u);
    EXPECT_EQ(s.hits_b, 2u);
    EXPECT_EQ(s.max_distance_difference, 0.0);
    EXPECT_EQ(s.tolerance, 1e-4);
}

TEST(Compare, CountsEachKindOfMismatchOnce)
{
    //            hit/miss      triangle      distance       fine           both miss
    const Hits a = make({1.0f, 2.0f, 3.0f, 4.0f, kInf}, {1, 2, 3, 4, kNoHit});
    const Hits b = make({kInf, 2.0f, 3.001f, 4.0f, kInf}, {kNoHit, 9, 3, 4, kNoHit});
    const auto s = compare_hits(a, b, 2.0, 1e-4);
    EXPECT_FALSE(s.equal());
    EXPECT_EQ(s.hit_miss, 1u);
    EXPECT_EQ(s.primitive, 1u);
    EXPECT_EQ(s.distance, 1u);
    EXPECT_EQ(s.mismatches(), 3u);
    EXPECT_EQ(s.hits_a, 4u);
    EXPECT_EQ(s.hits_b, 3u);
    // |3.001f − 3.0f| / radius 2, computed from the stored floats.
    EXPECT_DOUBLE_EQ(s.max_distance_difference, (double(3.001f) - 3.0) / 2.0);
}

TEST(Compare, ToleranceIsRelativeToTheRadiusAndInclusive)
{
    // 0.25 and 0.5 are exact in float, so the boundary is exact too.
    const Hits a = make({10.0f}, {0});
    const Hits b = make({10.25f}, {0});
    EXPECT_TRUE(compare_hits(a, b, 2.5, 0.1).equal());    // limit 0.25: equal at the boundary
    EXPECT_FALSE(compare_hits(a, b, 2.0, 0.1).equal());   // limit 0.2
    EXPECT_TRUE(compare_hits(a, b, 100.0, 0.01).equal()); // limit 1
    EXPECT_FALSE(compare_hits(a, b, 1.0, 0.0).equal());   // exact comparison
    EXPECT_DOUBLE_EQ(compare_hits(a, b, 2.0, 0.1).max_distance_difference, 0.125);
}

TEST(Compare, NanDistanceIsAMismatch)
{
    const Hits a = make({std::nanf("")}, {0});
    const Hits b = make({1.0f}, {0});
    const auto s = compare_hits(a, b, 1.0);
    EXPECT_EQ(s.distance, 1u);
    EXPECT_TRUE(std::isinf(s.max_distance_difference));
}

TEST(Compare, EmptyTracesAreEqual)
{
    const auto s = compare_hits(Hits{}, Hits{}, 1.0);
    EXPECT_TRUE(s.equal());
    EXPECT_EQ(s.rays, 0u);
}

TEST(Compare, RejectsMismatchedOrBadInput)
{
    const Hits a = make({1.0f}, {0});
    const Hits two = make({1.0f, 1.0f}, {0, 0});
    EXPECT_THROW(compare_hits(a, two, 1.0), std::invalid_argument);
    EXPECT_THROW(compare_hits(a, a, 0.0), std::invalid_argument);
    EXPECT_THROW(compare_hits(a, a, NAN), std::invalid_argument);
    EXPECT_THROW(compare_hits(a, a, 1.0, -1e-4), std::invalid_argument);
    EXPECT_THROW(compare_hits(a, a, 1.0, INFINITY), std::invalid_argument);
    const Hits ragged = make({1.0f, 2.0f}, {0});
    EXPECT_THROW(compare_hits(ragged, ragged, 1.0), std::invalid_argument);
}

}  // namespace
