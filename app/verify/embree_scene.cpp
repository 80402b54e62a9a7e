#include "verify/embree_scene.h"

#include <limits>

namespace lqverify {

namespace {

const char* error_name(RTCError code)
{
    switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
    }
    return "unrecognised error code";
}

}  // namespace

EmbreeDevice::EmbreeDevice(const std::string& config)
{
    device_ = rtcNewDevice(config.empty() ? nullptr : config.c_str());
    if (!device_) {
        // Without a device there is no callback; the error is kept for the
        // null device.
        throw EmbreeError(std::string("Embree: cannot create a device: ") +
                          error_name(rtcGetDeviceError(nullptr)));
    }
    rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
}

EmbreeDevice::~EmbreeDevice()
{
    if (device_)
        rtcReleaseDevice(device_);
}

void EmbreeDevice::on_error(void* self, RTCError code, const char* message)
{
    auto* device = static_cast<EmbreeDevice*>(self);
    std::lock_guard<std::mutex> lock(device->mutex_);
    if (device->first_error_.empty()) {
        device->first_error_ = error_name(code);
        if (message && *message)
            device->first_error_ += std::string(" (") + message + ")";
    }
}

void EmbreeDevice::check(const char* what)
{
    std::string error;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        error.swap(first_error_);
    }
    if (!error.empty())
        throw EmbreeError(std::string("Embree: ") + what + ": " + error);
}

EmbreeScene::EmbreeScene(EmbreeDevice& device, const std::vector<float>& positions,
                         const std::vector<std::uint32_t>& triangles)
    : EmbreeScene(device, positions.data(), positions.size() / 3, triangles.data(), triangles.size() / 3)
{
}

EmbreeScene::EmbreeScene(EmbreeDevice& device, const float* positions, std::size_t vertex_count,
                         const std::uint32_t* triangles, std::size_t triangle_count)
{
    constexpr std::size_t id_limit = std::numeric_limits<std::uint32_t>::max() - 1;
    if (triangle_count == 0)
        throw std::invalid_argument("the mesh has no triangles to trace");
    if (vertex_count > id_limit || triangle_count > id_limit)
        throw std::invalid_argument("the mesh has more vertices or triangles than Embree can index");
    for (std::size_t i = 0; i < 3 * triangle_count; ++i)
        if (triangles[i] >= vertex_count)
            throw std::invalid_argument("triangle " + std::to_string(i / 3) + " uses vertex " +
                                        std::to_string(triangles[i]) + " of " +
                                        std::to_string(vertex_count));

    vertices_.assign(positions, positions + 3 * vertex_count);
    vertices_.push_back(0.0f);  // the padding for a 16-byte load of the last vertex
    indices_.assign(triangles, triangles + 3 * triangle_count);

    RTCDevice dev = device.get();
    scene_ = rtcNewScene(dev);
    device.check("rtcNewScene");
    RTCGeometry geometry = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    try {
        device.check("rtcNewGeometry");
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, vertices_.data(), 0,
                                   3 * sizeof(float), vertex_count);
        rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, indices_.data(), 0,
                                   3 * sizeof(std::uint32_t), triangle_count);
        device.check("rtcSetSharedGeometryBuffer");
        rtcCommitGeometry(geometry);
        rtcAttachGeometry(scene_, geometry);
        rtcReleaseGeometry(geometry);  // the scene holds it now
        geometry = nullptr;
        device.check("rtcAttachGeometry");
        rtcCommitScene(scene_);
        device.check("rtcCommitScene");
    } catch (...) {
        if (geometry)
            rtcReleaseGeometry(geometry);
        if (scene_)
            rtcReleaseScene(scene_);
        scene_ = nullptr;
        throw;
    }
}

EmbreeScene::~EmbreeScene()
{
    if (scene_)
        rtcReleaseScene(scene_);
}

}  // namespace lqverify
