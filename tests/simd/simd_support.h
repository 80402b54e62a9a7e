// simd_support.h — helpers of the simd tier: run a check once per ISA the
// host supports (forcing it and asserting it is really active), buffers
// with deliberate misalignment and padding, input generators with special
// lanes, and the scalar core in overloads so that one template serves
// float and double.
#ifndef LQ_SIMD_SUPPORT_H
#define LQ_SIMD_SUPPORT_H

#include <libquat/libquat.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "lq_test.h"

namespace lq::simd {

// Widest lane count of any ISA (AVX-512 float): n runs to 3·16 + 3.
constexpr std::size_t kMaxWidth = 16;
constexpr std::size_t kMaxN = 3 * kMaxWidth + 3;

// Every ISA in lq_isa_supported(), each forced and checked to be active
// while fn runs. Restores the ISA that was active before. Fails the test
// on an x86-64 or AArch64 host if no SIMD ISA was exercised.
inline void for_each_isa(const std::function<void(lq_isa)> &fn)
{
    const lq_isa before = lq_isa_active();
    const unsigned mask = lq_isa_supported();
    int simd_runs = 0;
    for (int i = 0; i < LQ_ISA_COUNT; ++i) {
        if (!(mask & (1u << i)))
            continue;
        const lq_isa isa = static_cast<lq_isa>(i);
        ASSERT_EQ(lq_isa_force(isa), LQ_OK) << lq_isa_name(isa);
        ASSERT_EQ(lq_isa_active(), isa) << "forced " << lq_isa_name(isa) << " is not the active ISA";
        SCOPED_TRACE(std::string("ISA ") + lq_isa_name(isa));
        fn(isa);
        if (isa != LQ_ISA_SCALAR)
            ++simd_runs;
    }
    ASSERT_EQ(lq_isa_force(before), LQ_OK);
#if (defined(__x86_64__) || defined(__aarch64__)) && !defined(LQ_TEST_SCALAR_ONLY)
    EXPECT_GT(simd_runs, 0) << "no SIMD ISA was exercised on an x86-64 or AArch64 host";
#else
    (void)simd_runs;
#endif
}

// Same bits, or both NaN (NaN payloads are not part of any contract).
template <class T> bool same_value(T a, T b)
{
    if (std::isnan(a) && std::isnan(b))
        return true;
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// A buffer whose data() starts `mis` numbers after a 64-byte boundary, so
// mis = 1 gives a pointer misaligned for every vector width.
template <class T> class Buffer {
public:
    Buffer(std::size_t count, std::size_t mis, T fill)
        : raw_(count + mis + 64 / sizeof(T) + 1, fill)
    {
        auto addr = reinterpret_cast<std::uintptr_t>(raw_.data());
        std::size_t skip = ((64 - addr % 64) % 64) / sizeof(T);
        data_ = raw_.data() + skip + mis;
        count_ = count;
    }
    T *data() { return data_; }
    const T *data() const { return data_; }
    std::size_t size() const { return count_; }
    T &operator[](std::size_t i) { return data_[i]; }

private:
    std::vector<T> raw_;
    T *data_;
    std::size_t count_;
};

// A value that no kernel produces from the inputs below: written between
// strided elements, it must survive every call.
template <class T> constexpr T sentinel() { return static_cast<T>(-12345.25); }

// Kinds of special lane. kClean has none; the others put their value into
// a few lanes (every 23rd element from 5 on), leaving whole clean blocks.
enum Special { kClean, kNaN, kPosInf, kNegInf, kZero, kNegZero, kDenormal, kHuge, kSpecialCount };

inline const char *special_name(int s)
{
    static const char *names[] = {"clean", "NaN", "+Inf", "-Inf", "+0", "-0", "denormal", "huge"};
    return names[s];
}

inline bool is_special_lane(std::size_t i) { return i % 23 == 5; }

template <class T> T special_value(int kind)
{
    switch (kind) {
    case kNaN: return std::numeric_limits<T>::quiet_NaN();
    case kPosInf: return std::numeric_limits<T>::infinity();
    case kNegInf: return -std::numeric_limits<T>::infinity();
    case kZero: return T(0);
    case kNegZero: return -T(0);
    case kDenormal: return std::numeric_limits<T>::denorm_min() * T(3);
    default: return std::numeric_limits<T>::max() / T(4);
    }
}

// Fills element i (count numbers at p). Quaternions are random rotations
// scaled off unit; a special lane gets the special value in component
// (i / 23) % count, or in all components for ±0 and denormal (zero and
// underflowing norms).
template <class T> void gen_numbers(std::mt19937_64 &g, std::size_t i, int kind, T *p, std::size_t count, bool quat)
{
    if (quat) {
        lq_quatd q = lq::test::random_unit_quatd(g);
        double s = lq::test::uniform(g, 0.5, 2.0);
        double c[4] = {q.w * s, q.x * s, q.y * s, q.z * s};
        for (std::size_t k = 0; k < count; ++k)
            p[k] = static_cast<T>(c[k % 4]);
    } else {
        for (std::size_t k = 0; k < count; ++k)
            p[k] = static_cast<T>(lq::test::uniform(g, -4.0, 4.0));
    }
    if (kind != kClean && is_special_lane(i)) {
        T v = special_value<T>(kind);
        if (kind == kZero || kind == kNegZero || kind == kDenormal) {
            for (std::size_t k = 0; k < count; ++k)
                p[k] = v;
        } else {
            p[(i / 23) % count] = v;
        }
    }
}

// ---- the scalar core, overloaded on precision -----------------------------

template <class T> struct Types;
template <> struct Types<float> {
    using Q = lq_quatf;
    using V3 = lq_vec3f;
    using M3 = lq_mat3f;
    using M4 = lq_mat4f;
};
template <> struct Types<double> {
    using Q = lq_quatd;
    using V3 = lq_vec3d;
    using M3 = lq_mat3d;
    using M4 = lq_mat4d;
};

template <class T> typename Types<T>::Q ldq(const T *p) { return {p[0], p[1], p[2], p[3]}; }
template <class T> typename Types<T>::V3 ldv(const T *p) { return {p[0], p[1], p[2]}; }
template <class Q, class T> void stq(T *p, Q q) { p[0] = q.w, p[1] = q.x, p[2] = q.y, p[3] = q.z; }
template <class V, class T> void stv(T *p, V v) { p[0] = v.x, p[1] = v.y, p[2] = v.z; }

inline lq_vec3f core_rotate(lq_quatf q, lq_vec3f v) { return lq_quatf_rotate(q, v); }
inline lq_vec3d core_rotate(lq_quatd q, lq_vec3d v) { return lq_quatd_rotate(q, v); }
// What rotating many vectors by one q computes (batch.h): the matrix path.
inline lq_vec3f core_rotate_by_matrix(lq_quatf q, lq_vec3f v) { return lq_mat3f_mul_vec3(lq_quatf_to_mat3(q), v); }
inline lq_vec3d core_rotate_by_matrix(lq_quatd q, lq_vec3d v) { return lq_mat3d_mul_vec3(lq_quatd_to_mat3(q), v); }
inline lq_quatf core_mul(lq_quatf a, lq_quatf b) { return lq_quatf_mul(a, b); }
inline lq_quatd core_mul(lq_quatd a, lq_quatd b) { return lq_quatd_mul(a, b); }
inline lq_quatf core_conj(lq_quatf q) { return lq_quatf_conj(q); }
inline lq_quatd core_conj(lq_quatd q) { return lq_quatd_conj(q); }
inline lq_quatf core_inverse(lq_quatf q) { return lq_quatf_inverse(q); }
inline lq_quatd core_inverse(lq_quatd q) { return lq_quatd_inverse(q); }
inline lq_quatf core_normalize(lq_quatf q) { return lq_quatf_normalize(q); }
inline lq_quatd core_normalize(lq_quatd q) { return lq_quatd_normalize(q); }
inline lq_quatf core_slerp(lq_quatf a, lq_quatf b, float t) { return lq_quatf_slerp(a, b, t); }
inline lq_quatd core_slerp(lq_quatd a, lq_quatd b, double t) { return lq_quatd_slerp(a, b, t); }
inline lq_quatf core_nlerp(lq_quatf a, lq_quatf b, float t) { return lq_quatf_nlerp(a, b, t); }
inline lq_quatd core_nlerp(lq_quatd a, lq_quatd b, double t) { return lq_quatd_nlerp(a, b, t); }
inline lq_mat3f core_to_mat3(lq_quatf q) { return lq_quatf_to_mat3(q); }
inline lq_mat3d core_to_mat3(lq_quatd q) { return lq_quatd_to_mat3(q); }
inline lq_mat4f core_to_mat4(lq_quatf q) { return lq_quatf_to_mat4(q); }
inline lq_mat4d core_to_mat4(lq_quatd q) { return lq_quatd_to_mat4(q); }
inline lq_quatf core_mat3_to_quat(lq_mat3f m) { return lq_mat3f_to_quat(m); }
inline lq_quatd core_mat3_to_quat(lq_mat3d m) { return lq_mat3d_to_quat(m); }
inline lq_quatf core_from_euler(const float *a, lq_euler c) { return lq_quatf_from_euler(a, c); }
inline lq_quatd core_from_euler(const double *a, lq_euler c) { return lq_quatd_from_euler(a, c); }
inline lq_status core_to_euler(lq_quatf q, lq_euler c, float *a, int *g) { return lq_quatf_to_euler(q, c, a, g); }
inline lq_status core_to_euler(lq_quatd q, lq_euler c, double *a, int *g) { return lq_quatd_to_euler(q, c, a, g); }
inline float core_angdist(lq_quatf a, lq_quatf b) { return lq_quatf_angular_distance(a, b); }
inline double core_angdist(lq_quatd a, lq_quatd b) { return lq_quatd_angular_distance(a, b); }
inline lq_vec3f core_point(const lq_mat4f &m, lq_vec3f p) { return lq_mat4f_transform_point(m, p); }
inline lq_vec3d core_point(const lq_mat4d &m, lq_vec3d p) { return lq_mat4d_transform_point(m, p); }
inline lq_vec3f core_dir(const lq_mat4f &m, lq_vec3f p) { return lq_mat4f_transform_dir(m, p); }
inline lq_vec3d core_dir(const lq_mat4d &m, lq_vec3d p) { return lq_mat4d_transform_dir(m, p); }

}  // namespace lq::simd

#endif  // LQ_SIMD_SUPPORT_H
