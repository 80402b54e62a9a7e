#include "verify/trace.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace lqverify {

std::size_t Hits::hit_count() const
{
    return std::size_t(std::count_if(prim.begin(), prim.end(), [](std::uint32_t p) { return p != kNoHit; }));
}

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

void trace_single(RTCScene scene, const RayGrid& grid, std::size_t first, std::size_t count, Hits& out)
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (std::size_t i = first; i < first + count; ++i) {
        RTCRayHit rh;
        float o[3], d[3];
        grid.ray(i, o, d);
        rh.ray.org_x = o[0];
        rh.ray.org_y = o[1];
        rh.ray.org_z = o[2];
        rh.ray.dir_x = d[0];
        rh.ray.dir_y = d[1];
        rh.ray.dir_z = d[2];
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = kInf;
        rh.ray.time = 0.0f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene, &context, &rh);
        const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        out.t[i] = hit ? rh.ray.tfar : kInf;
        out.prim[i] = hit ? rh.hit.primID : kNoHit;
    }
}

void trace_eight(RTCScene scene, const RayGrid& grid, std::size_t first, std::size_t count, Hits& out)
{
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring parallel rays
    for (std::size_t base = first; base < first + count; base += 8) {
        // RTCRayHit8 is declared 32-byte aligned; the valid mask must be too.
        RTCRayHit8 rh;
        alignas(32) int valid[8];
        for (int k = 0; k < 8; ++k) {
            const std::size_t i = base + std::size_t(k);
            const bool active = i < first + count;
            valid[k] = active ? -1 : 0;
            float o[3] = {0, 0, 0}, d[3] = {0, 0, 1};
            if (active)
                grid.ray(i, o, d);
            rh.ray.org_x[k] = o[0];
            rh.ray.org_y[k] = o[1];
            rh.ray.org_z[k] = o[2];
            rh.ray.dir_x[k] = d[0];
            rh.ray.dir_y[k] = d[1];
            rh.ray.dir_z[k] = d[2];
            rh.ray.tnear[k] = 0.0f;
            rh.ray.tfar[k] = kInf;
            rh.ray.time[k] = 0.0f;
            rh.ray.mask[k] = 0xFFFFFFFFu;
            rh.ray.id[k] = unsigned(k);
            rh.ray.flags[k] = 0;
            rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect8(valid, scene, &context, &rh);
        for (int k = 0; k < 8; ++k) {
            const std::size_t i = base + std::size_t(k);
            if (i >= first + count)
                break;
            const bool hit = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
            out.t[i] = hit ? rh.ray.tfar[k] : kInf;
            out.prim[i] = hit ? rh.hit.primID[k] : kNoHit;
        }
    }
}

}  // namespace

Hits trace(EmbreeDevice& device, const EmbreeScene& scene, const RayGrid& grid, Packet packet)
{
    Hits hits;
    const std::size_t n = grid.ray_count();
    hits.t.assign(n, kInf);
    hits.prim.assign(n, kNoHit);
    const std::size_t row = std::size_t(grid.resolution);
    const std::size_t rows = n / row;
    RTCScene handle = scene.get();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows), [&](const tbb::blocked_range<std::size_t>& r) {
        const std::size_t first = r.begin() * row;
        const std::size_t count = (r.end() - r.begin()) * row;
        if (packet == Packet::Eight)
            trace_eight(handle, grid, first, count, hits);
        else
            trace_single(handle, grid, first, count, hits);
    });
    device.check("rtcIntersect");
    return hits;
}

}  // namespace lqverify
