// The Embree scene and the tracer: a single triangle against an analytic
// oracle, the padded vertex storage, error reporting, packets vs singles.
#include "verify/embree_scene.h"
#include "verify/trace.h"

#include "common/builtin_meshes.h"
#include "common/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace lqverify;

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};  // in the plane z = 0
const std::vector<std::uint32_t> kIndices = {0, 1, 2};

RTCRayHit make_ray(float ox, float oy, float oz, float dx, float dy, float dz)
{
    RTCRayHit rh{};
    rh.ray.org_x = ox;
    rh.ray.org_y = oy;
    rh.ray.org_z = oz;
    rh.ray.dir_x = dx;
    rh.ray.dir_y = dy;
    rh.ray.dir_z = dz;
    rh.ray.tnear = 0;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

TEST(EmbreeScene, SingleTriangleHitAtKnownDistanceAndMissOutside)
{
    EmbreeDevice device;
    EmbreeScene scene(device, kTriangle, kIndices);
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);

    RTCRayHit hit = make_ray(0.25f, 0.25f, 5.0f, 0, 0, -1);
    rtcIntersect1(scene.get(), &ctx, &hit);
    ASSERT_EQ(hit.hit.geomID, 0u);
    EXPECT_EQ(hit.hit.primID, 0u);
    EXPECT_FLOAT_EQ(hit.ray.tfar, 5.0f);

    // Reaches z = 0 after 3 / 0.8 = 3.75, at x = −2 + 0.6·3.75 = 0.25.
    RTCRayHit slanted = make_ray(-2.0f, 0.25f, 3.0f, 0.6f, 0, -0.8f);
    rtcIntersect1(scene.get(), &ctx, &slanted);
    ASSERT_EQ(slanted.hit.geomID, 0u);
    EXPECT_NEAR(slanted.ray.tfar, 3.75f, 1e-5f);

    RTCRayHit miss = make_ray(0.75f, 0.75f, 5.0f, 0, 0, -1);  // x + y > 1: outside
    rtcIntersect1(scene.get(), &ctx, &miss);
    EXPECT_EQ(miss.hit.geomID, RTC_INVALID_GEOMETRY_ID);
    EXPECT_TRUE(std::isinf(miss.ray.tfar));

    RTCRayHit away = make_ray(0.25f, 0.25f, 5.0f, 0, 0, 1);  // pointing away
    rtcIntersect1(scene.get(), &ctx, &away);
    EXPECT_EQ(away.hit.geomID, RTC_INVALID_GEOMETRY_ID);
    device.check("single triangle");
}

TEST(EmbreeScene, VertexStorageIsPaddedForA16ByteLoad)
{
    EmbreeDevice device;
    EmbreeScene scene(device, kTriangle, kIndices);
    EXPECT_EQ(scene.vertex_storage_floats(), 3u * 3 + 1);
    EXPECT_EQ(scene.triangle_count(), 1u);
}

TEST(EmbreeScene, RejectsMeshesEmbreeCannotTake)
{
    EmbreeDevice device;
    EXPECT_THROW(EmbreeScene(device, kTriangle, {}), std::invalid_argument);
    EXPECT_THROW(EmbreeScene(device, kTriangle, {0, 1, 3}), std::invalid_argument);
}

TEST(EmbreeScene, DeviceErrorsBecomeExceptions)
{
    // An invalid geometry type makes Embree call the device's error
    // callback; check() turns the recorded error into an EmbreeError once.
    EmbreeDevice device;
    RTCGeometry g = rtcNewGeometry(device.get(), RTCGeometryType(12345));
    if (g)
        rtcReleaseGeometry(g);
    EXPECT_THROW(device.check("rtcNewGeometry"), EmbreeError);
    EXPECT_NO_THROW(device.check("again"));
}

TEST(Trace, GridAgainstAnAnalyticTriangle)
{
    // The grid over the unit sphere: the ±z views see the triangle face on
    // (hit at distance 2 for rays inside it); the other views see it edge
    // on (no ray lies in its plane, so none hits).
    EmbreeDevice device;
    EmbreeScene scene(device, kTriangle, kIndices);
    const RayGrid grid = make_ray_grid({0, 0, 0}, 1.0, 24, 6);
    const Hits hits = trace(device, scene, grid);
    ASSERT_EQ(hits.size(), grid.ray_count());
    std::size_t expected_hits = 0;
    for (std::size_t i = 0; i < grid.ray_count(); ++i) {
        lq_vec3d o, d;
        grid.ray_d(i, o, d);
        const bool inside = std::fabs(d.z) == 1 && o.x > 0 && o.y > 0 && o.x + o.y < 1;
        // Rays within a float's rounding of an edge are not asserted either way.
        const double edge = std::fmin(std::fmin(std::fabs(o.x), std::fabs(o.y)), std::fabs(o.x + o.y - 1));
        if (edge < 1e-5)
            continue;
        expected_hits += inside;
        EXPECT_EQ(hits.prim[i] != kNoHit, inside) << "ray " << i;
        if (inside) {
            EXPECT_EQ(hits.prim[i], 0u);
            EXPECT_NEAR(hits.t[i], 2.0f, 1e-6f);
        } else {
            EXPECT_TRUE(std::isinf(hits.t[i]));
        }
    }
    EXPECT_GT(expected_hits, 100u);
    EXPECT_EQ(hits.hit_count(), expected_hits);
}

TEST(Trace, PacketsOfEightMatchSingleRays)
{
    const lqapp::Mesh book = lqapp::builtin_mesh("book");
    const lqapp::Bounds b = lqapp::bounds_of(book);
    EmbreeDevice device;
    EmbreeScene scene(device, book.positions, book.triangles);
    // 13 rays a row: the packets straddle rows and the last one is partial.
    const RayGrid grid = make_ray_grid(b.center, b.radius, 13, 9);
    const Hits eight = trace(device, scene, grid, Packet::Eight);
    const Hits single = trace(device, scene, grid, Packet::Single);
    EXPECT_EQ(eight.prim, single.prim);
    for (std::size_t i = 0; i < eight.size(); ++i)
        EXPECT_EQ(eight.t[i], single.t[i]) << i;
    EXPECT_GT(eight.hit_count(), grid.ray_count() / 10);
}

}  // namespace
