// peer_glm.cpp — GLM 0.9.9 as its users write it: glm::qua and glm::mat
// objects in a plain loop. No GLM_FORCE_* macro: a typical user keeps the
// defaults, so quaternions are x, y, z, w in memory and matrices
// column-major.
#include "peer_api.h"

#ifdef LQ_PEER_SCALAR_BUILD
#  define GLM_FORCE_PURE /* GLM's scalar code (peer_api.h) */
#endif
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>

namespace {

template <typename T> struct GlmPeer {
    using Quat = glm::qua<T, glm::defaultp>;
    using Vec3 = glm::vec<3, T, glm::defaultp>;
    using Vec4 = glm::vec<4, T, glm::defaultp>;
    using Mat3 = glm::mat<3, 3, T, glm::defaultp>;
    using Mat4 = glm::mat<4, 4, T, glm::defaultp>;

    // Element-wise loads and stores between the benchmark's arrays and
    // GLM's value types, as a loop over a float buffer is written (the
    // compiler keeps the values in registers).
    static Vec3 vec3(const T *p) { return Vec3(p[0], p[1], p[2]); }
    static Quat quat(const T *xyzw) { return Quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]); } // qua(w, x, y, z)
    static Mat3 mat3(const T *c)
    {
        return Mat3(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]); // column by column
    }
    static void store(T *p, const Vec3 &v) { p[0] = v.x, p[1] = v.y, p[2] = v.z; }
    static void store(T *p, const Quat &q) { p[0] = q.x, p[1] = q.y, p[2] = q.z, p[3] = q.w; }
    static void store(T *p, const Mat3 &m)
    {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                p[3 * c + r] = m[c][r];
    }

    static void rotate(const T *q, const T *v, T *out, size_t n)
    {
        const Quat r = quat(q);
        for (size_t i = 0; i < n; ++i)
            store(out + 3 * i, r * vec3(v + 3 * i));
    }

    static void rotate_each(const T *q, const T *v, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(out + 3 * i, quat(q + 4 * i) * vec3(v + 3 * i));
    }

    static void mul(const T *a, const T *b, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(out + 4 * i, quat(a + 4 * i) * quat(b + 4 * i));
    }

    static void normalize(const T *q, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(out + 4 * i, glm::normalize(quat(q + 4 * i)));
    }

    static void slerp(const T *a, const T *b, const T *t, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(out + 4 * i, glm::slerp(quat(a + 4 * i), quat(b + 4 * i), t[i]));
    }

    static void sample_track(const T *key_times, const T *keys, size_t n_keys, const T *times, T *out,
                             size_t n)
    {
        const T *end = key_times + n_keys;
        for (size_t i = 0; i < n; ++i) {
            size_t hi = size_t(std::upper_bound(key_times, end, times[i]) - key_times);
            hi = std::min(std::max(hi, size_t(1)), n_keys - 1);
            size_t lo = hi - 1;
            T u = glm::clamp((times[i] - key_times[lo]) / (key_times[hi] - key_times[lo]), T(0), T(1));
            store(out + 4 * i, glm::slerp(quat(keys + 4 * lo), quat(keys + 4 * hi), u));
        }
    }

    static void to_mat3(const T *q, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(out + 9 * i, glm::mat3_cast(quat(q + 4 * i)));
    }

    static void mat3_to_quat(const T *m, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(out + 4 * i, glm::quat_cast(mat3(m + 9 * i)));
    }

    // qua(vec3 eulerAngles): pitch (x), yaw (y), roll (z), q = qz qy qx.
    static void from_euler(const T *angles, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(out + 4 * i, Quat(vec3(angles + 3 * i)));
    }

    static void to_euler(const T *q, T *angles, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            store(angles + 3 * i, glm::eulerAngles(quat(q + 4 * i)));
    }

    static void transform_points(const T *m, const T *p, T *out, size_t n)
    {
        Mat4 tf;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                tf[c][r] = m[4 * c + r];
        for (size_t i = 0; i < n; ++i)
            store(out + 3 * i, Vec3(tf * Vec4(vec3(p + 3 * i), T(1))));
    }
};

template <typename Table, typename T> Table make_table()
{
    using G = GlmPeer<T>;
    Table t{};
    t.name = LQ_PEER_NAME("glm");
    t.quat_xyzw = 1;
    t.mat_colmajor = 1;
    t.from_euler_conv = LQ_BENCH_EULER_EXTRINSIC_XYZ;
    t.to_euler_conv = LQ_BENCH_EULER_EXTRINSIC_XYZ;
    t.rotate = G::rotate;
    t.rotate_each = G::rotate_each;
    t.mul = G::mul;
    t.normalize = G::normalize;
    t.slerp = G::slerp;
    t.sample_track = G::sample_track;
    t.to_mat3 = G::to_mat3;
    t.mat3_to_quat = G::mat3_to_quat;
    t.from_euler = G::from_euler;
    t.to_euler = G::to_euler;
    t.transform_points = G::transform_points;
    // glm::lerp of quaternions neither normalises nor takes the short
    // path, so GLM has no nlerp; no SoA forms either.
    return t;
}

const lq_peer_f glm_f = make_table<lq_peer_f, float>();
const lq_peer_d glm_d = make_table<lq_peer_d, double>();

} // namespace

LQ_PEER_API const lq_peer_f *LQ_PEER_ENTRY(glm, f)(void)
{
    return &glm_f;
}

LQ_PEER_API const lq_peer_d *LQ_PEER_ENTRY(glm, d)(void)
{
    return &glm_d;
}
