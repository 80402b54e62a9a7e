// peer_eigen.cpp — Eigen 3.4 as its users write it: Quaternion and
// Matrix objects in a plain loop (Map over the benchmark's arrays, which
// costs nothing and avoids a copy). Quaternions x, y, z, w (coeffs()),
// matrices column-major (Eigen's default).
#include "peer_api.h"

#ifdef LQ_PEER_SCALAR_BUILD
#  define EIGEN_DONT_VECTORIZE 1 /* Eigen's scalar code (peer_api.h) */
#endif
#include <Eigen/Geometry>

#include <algorithm>

namespace {

template <typename T> struct EigenPeer {
    using Quat = Eigen::Quaternion<T>;
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    using Mat3 = Eigen::Matrix<T, 3, 3>;
    using Mat4 = Eigen::Matrix<T, 4, 4>;
    using Affine = Eigen::Transform<T, 3, Eigen::Affine>;
    using AngleAxis = Eigen::AngleAxis<T>;
    using CQ = Eigen::Map<const Quat>;
    using MQ = Eigen::Map<Quat>;
    using CV = Eigen::Map<const Vec3>;
    using MV = Eigen::Map<Vec3>;

    static void rotate(const T *q, const T *v, T *out, size_t n)
    {
        const Quat r = CQ(q);
        for (size_t i = 0; i < n; ++i)
            MV(out + 3 * i) = r * CV(v + 3 * i);
    }

    static void rotate_each(const T *q, const T *v, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            MV(out + 3 * i) = CQ(q + 4 * i) * CV(v + 3 * i);
    }

    static void mul(const T *a, const T *b, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            MQ(out + 4 * i) = CQ(a + 4 * i) * CQ(b + 4 * i);
    }

    static void normalize(const T *q, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            MQ(out + 4 * i) = CQ(q + 4 * i).normalized();
    }

    static void slerp(const T *a, const T *b, const T *t, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            MQ(out + 4 * i) = CQ(a + 4 * i).slerp(t[i], CQ(b + 4 * i));
    }

    static void sample_track(const T *key_times, const T *keys, size_t n_keys, const T *times, T *out,
                             size_t n)
    {
        const T *end = key_times + n_keys;
        for (size_t i = 0; i < n; ++i) {
            size_t hi = size_t(std::upper_bound(key_times, end, times[i]) - key_times);
            hi = std::min(std::max(hi, size_t(1)), n_keys - 1);
            size_t lo = hi - 1;
            T u = (times[i] - key_times[lo]) / (key_times[hi] - key_times[lo]);
            u = std::min(std::max(u, T(0)), T(1));
            MQ(out + 4 * i) = CQ(keys + 4 * lo).slerp(u, CQ(keys + 4 * hi));
        }
    }

    static void to_mat3(const T *q, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            Eigen::Map<Mat3>(out + 9 * i) = CQ(q + 4 * i).toRotationMatrix();
    }

    static void mat3_to_quat(const T *m, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            MQ(out + 4 * i) = Quat(Mat3(Eigen::Map<const Mat3>(m + 9 * i)));
    }

    // Extrinsic x, y, z: rotate about X first, so X is the rightmost factor.
    static void from_euler(const T *angles, T *out, size_t n)
    {
        for (size_t i = 0; i < n; ++i) {
            const T *a = angles + 3 * i;
            MQ(out + 4 * i) = AngleAxis(a[2], Vec3::UnitZ()) * AngleAxis(a[1], Vec3::UnitY()) *
                              AngleAxis(a[0], Vec3::UnitX());
        }
    }

    // eulerAngles(2, 1, 0): R = Rz(a0) Ry(a1) Rx(a2), intrinsic Z, Y, X.
    static void to_euler(const T *q, T *angles, size_t n)
    {
        for (size_t i = 0; i < n; ++i)
            MV(angles + 3 * i) = CQ(q + 4 * i).toRotationMatrix().eulerAngles(2, 1, 0);
    }

    static void transform_points(const T *m, const T *p, T *out, size_t n)
    {
        Affine tf;
        tf.matrix() = Eigen::Map<const Mat4>(m);
        for (size_t i = 0; i < n; ++i)
            MV(out + 3 * i) = tf * CV(p + 3 * i);
    }
};

template <typename Table, typename T> Table make_table()
{
    using E = EigenPeer<T>;
    Table t{};
    t.name = LQ_PEER_NAME("eigen");
    t.quat_xyzw = 1;
    t.mat_colmajor = 1;
    t.from_euler_conv = LQ_BENCH_EULER_EXTRINSIC_XYZ;
    t.to_euler_conv = LQ_BENCH_EULER_INTRINSIC_ZYX;
    t.rotate = E::rotate;
    t.rotate_each = E::rotate_each;
    t.mul = E::mul;
    t.normalize = E::normalize;
    t.slerp = E::slerp;
    t.sample_track = E::sample_track;
    t.to_mat3 = E::to_mat3;
    t.mat3_to_quat = E::mat3_to_quat;
    t.from_euler = E::from_euler;
    t.to_euler = E::to_euler;
    t.transform_points = E::transform_points;
    // No nlerp and no SoA form in Eigen's quaternion API.
    return t;
}

const lq_peer_f eigen_f = make_table<lq_peer_f, float>();
const lq_peer_d eigen_d = make_table<lq_peer_d, double>();

} // namespace

LQ_PEER_API const lq_peer_f *LQ_PEER_ENTRY(eigen, f)(void)
{
    return &eigen_f;
}

LQ_PEER_API const lq_peer_d *LQ_PEER_ENTRY(eigen, d)(void)
{
    return &eigen_d;
}
