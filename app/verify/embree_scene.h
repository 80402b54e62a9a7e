// Embree 3 device and triangle scene, owned RAII-style.
//
// Every Embree failure becomes an EmbreeError naming the call and Embree's
// own message: the device's error callback is installed immediately after
// rtcNewDevice, before any other call, so no failure goes unreported.
#pragma once

#include <embree3/rtcore.h>

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace lqverify {

class EmbreeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One Embree device. `config` is Embree's configuration string ("" for
// its defaults, e.g. "threads=1"). Throws EmbreeError when the device
// cannot be created (unsupported CPU, bad config).
class EmbreeDevice {
public:
    explicit EmbreeDevice(const std::string& config = "");
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }

    // Throws EmbreeError("<what>: <first error since the last check>") when
    // Embree reported an error, and clears it.
    void check(const char* what);

private:
    static void on_error(void* self, RTCError code, const char* message);

    RTCDevice device_ = nullptr;
    std::mutex mutex_;
    std::string first_error_;  // empty: no error since the last check
};

// A committed scene holding one triangle geometry (geometry id 0;
// primitive id = triangle index). The vertex array is copied into storage
// of 3·vertex_count + 1 floats, because Embree may read the last vertex
// with a 16-byte load. Throws EmbreeError when Embree fails and
// std::invalid_argument for no triangles, an index out of range, or more
// vertices or triangles than Embree's 32-bit ids hold.
class EmbreeScene {
public:
    EmbreeScene(EmbreeDevice& device, const float* positions, std::size_t vertex_count,
                const std::uint32_t* triangles, std::size_t triangle_count);
    EmbreeScene(EmbreeDevice& device, const std::vector<float>& positions,
                const std::vector<std::uint32_t>& triangles);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    RTCScene get() const { return scene_; }
    std::size_t triangle_count() const { return indices_.size() / 3; }
    // Floats allocated for the vertices: 3·vertex_count + 1 (the padding).
    std::size_t vertex_storage_floats() const { return vertices_.size(); }

private:
    std::vector<float> vertices_;
    std::vector<std::uint32_t> indices_;
    RTCScene scene_ = nullptr;
};

}  // namespace lqverify
