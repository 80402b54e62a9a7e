// test_batch_args.cpp — the argument contract of the batch entry points
// (batch.h): n = 0, NULL, bad strides, bad enums, partial overlap
// rejected, exact in-place and interleaved-but-disjoint arrays accepted;
// plus hand-checked values through every ISA, so the batch paths are
// tied to known answers and not only to the scalar core.
#include "simd_support.h"

namespace {

TEST(BatchArgs, ZeroCountIsOkEvenWithNull)
{
    EXPECT_EQ(lq_batchf_rotate(lq_quatf_identity(), nullptr, 0, nullptr, 0, 0), LQ_OK);
    EXPECT_EQ(lq_batchd_mul(nullptr, 0, nullptr, 0, nullptr, 0, 0), LQ_OK);
    EXPECT_EQ(lq_batchf_nlerp(nullptr, 0, nullptr, 0, nullptr, nullptr, 0, 0), LQ_OK);
    EXPECT_EQ(lq_batchf_to_euler(nullptr, 0, static_cast<lq_euler>(99), nullptr, 0, nullptr, 0), LQ_OK);
    EXPECT_EQ(lq_batchd_sample_track(nullptr, nullptr, 0, LQ_TRACK_SLERP, nullptr, nullptr, 0, 0), LQ_OK);
    lq_vec3f_csoa cv = {nullptr, nullptr, nullptr};
    lq_vec3f_soa sv = {nullptr, nullptr, nullptr};
    EXPECT_EQ(lq_batchf_rotate_soa(lq_quatf_identity(), cv, sv, 0), LQ_OK);
}

TEST(BatchArgs, NullPointers)
{
    float v[6] = {1, 0, 0, 0, 1, 0}, o[6];
    float q[8] = {1, 0, 0, 0, 1, 0, 0, 0}, t[2] = {0.5f, 0.5f};
    EXPECT_EQ(lq_batchf_rotate(lq_quatf_identity(), nullptr, 0, o, 0, 2), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_rotate(lq_quatf_identity(), v, 0, nullptr, 0, 2), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_rotate_each(nullptr, 0, v, 0, o, 0, 2), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_mul(q, 0, nullptr, 0, q, 0, 2), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_nlerp(q, 0, q, 0, nullptr, o, 0, 1), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_normalize(q, 0, nullptr, 0, 2), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_to_mat3(nullptr, 0, o, 0, 1), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_to_euler(q, 0, LQ_EULER_INTRINSIC_ZYX, nullptr, 0, nullptr, 1), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_angular_distance(q, 0, q, 0, nullptr, 1), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_make_continuous(nullptr, 0, 2), LQ_ERR_NULL_POINTER);
    EXPECT_EQ(lq_batchf_sample_track(t, nullptr, 1, LQ_TRACK_SLERP, t, o, 0, 1), LQ_ERR_NULL_POINTER);
    lq_vec3f_csoa cv = {v, v + 1, nullptr};
    lq_vec3f_soa sv = {o, o + 2, o + 4};
    EXPECT_EQ(lq_batchf_rotate_soa(lq_quatf_identity(), cv, sv, 1), LQ_ERR_NULL_POINTER);
}

TEST(BatchArgs, BadStrides)
{
    double v[12] = {0}, o[12];
    EXPECT_EQ(lq_batchd_rotate(lq_quatd_identity(), v, 2, o, 0, 2), LQ_ERR_BAD_ARGUMENT);
    EXPECT_EQ(lq_batchd_rotate(lq_quatd_identity(), v, 0, o, 1, 2), LQ_ERR_BAD_ARGUMENT);
    EXPECT_EQ(lq_batchd_normalize(v, 3, o, 0, 2), LQ_ERR_BAD_ARGUMENT);
    EXPECT_EQ(lq_batchd_to_mat3(v, 0, o, 8, 1), LQ_ERR_BAD_ARGUMENT);
    // A span that overflows size_t.
    EXPECT_EQ(lq_batchd_rotate(lq_quatd_identity(), v, SIZE_MAX / 4, o, 0, 3), LQ_ERR_BAD_ARGUMENT);
    // Exactly the element size is fine (packed, written explicitly).
    EXPECT_EQ(lq_batchd_rotate(lq_quatd_identity(), v, 3, o, 3, 4), LQ_OK);
}

TEST(BatchArgs, BadEnumsAndTracks)
{
    float q[8] = {1, 0, 0, 0, 1, 0, 0, 0}, a[6] = {0}, o[8];
    EXPECT_EQ(lq_batchf_from_euler(a, 0, static_cast<lq_euler>(24), o, 0, 2), LQ_ERR_BAD_CONVENTION);
    EXPECT_EQ(lq_batchf_from_euler(a, 0, static_cast<lq_euler>(-1), o, 0, 2), LQ_ERR_BAD_CONVENTION);
    // Bad convention is reported before the NULL pointer.
    EXPECT_EQ(lq_batchf_to_euler(nullptr, 0, static_cast<lq_euler>(30), nullptr, 0, nullptr, 2), LQ_ERR_BAD_CONVENTION);
    float kt[3] = {0, 1, 1}, times[2] = {0.5f, 1.5f};
    float keys[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    EXPECT_EQ(lq_batchf_sample_track(kt, keys, 2, static_cast<lq_track_interp>(3), times, o, 0, 2), LQ_ERR_BAD_ARGUMENT);
    EXPECT_EQ(lq_batchf_sample_track(kt, keys, 0, LQ_TRACK_SLERP, times, o, 0, 2), LQ_ERR_BAD_ARGUMENT);
    EXPECT_EQ(lq_batchf_sample_track(kt, keys, 3, LQ_TRACK_SLERP, times, o, 0, 2), LQ_ERR_BAD_ARGUMENT); // not increasing
    float ktn[2] = {0, NAN};
    EXPECT_EQ(lq_batchf_sample_track(ktn, keys, 2, LQ_TRACK_SLERP, times, o, 0, 2), LQ_ERR_BAD_ARGUMENT);
    EXPECT_EQ(lq_batchf_sample_track(kt, keys, 2, LQ_TRACK_SQUAD, times, o, 0, 2), LQ_OK);
    (void)q;
}

TEST(BatchArgs, Overlap)
{
    float buf[64] = {0};
    for (int i = 0; i < 64; i += 4)
        buf[i] = 1.0f;
    // Output shifted by one number / one element against the input.
    EXPECT_EQ(lq_batchf_normalize(buf, 0, buf + 1, 0, 4), LQ_ERR_OVERLAP);
    EXPECT_EQ(lq_batchf_normalize(buf, 0, buf + 4, 0, 4), LQ_ERR_OVERLAP);
    EXPECT_EQ(lq_batchf_rotate(lq_quatf_identity(), buf, 0, buf + 2, 0, 3), LQ_ERR_OVERLAP);
    // Same address, different stride: not the exact in-place form.
    EXPECT_EQ(lq_batchf_normalize(buf, 4, buf, 8, 4), LQ_ERR_OVERLAP);
    // Element-type-changing maps never run in place.
    EXPECT_EQ(lq_batchf_to_mat3(buf, 0, buf, 0, 2), LQ_ERR_OVERLAP);
    EXPECT_EQ(lq_batchf_mat3_to_quat(buf, 0, buf + 9, 0, 2), LQ_ERR_OVERLAP);
    EXPECT_EQ(lq_batchf_rotate_each(buf, 0, buf + 32, 0, buf, 0, 2), LQ_ERR_OVERLAP); // out over q
    // t overlapping the output.
    EXPECT_EQ(lq_batchf_nlerp(buf, 0, buf, 0, buf + 9, buf + 8, 0, 2), LQ_ERR_OVERLAP);
    // Euler flags overlapping the angles.
    int *flags = reinterpret_cast<int *>(buf + 40);
    EXPECT_EQ(lq_batchf_to_euler(buf, 0, LQ_EULER_EXTRINSIC_XYZ, buf + 40, 0, flags, 2), LQ_ERR_OVERLAP);
    // SoA: an output array shifted against an input, two equal outputs.
    lq_vec3f_csoa cv = {buf, buf + 16, buf + 32};
    lq_vec3f_soa shifted = {buf + 1, buf + 48, buf + 56};
    EXPECT_EQ(lq_batchf_rotate_soa(lq_quatf_identity(), cv, shifted, 4), LQ_ERR_OVERLAP);
    lq_vec3f_soa twice = {buf + 48, buf + 48, buf + 56};
    EXPECT_EQ(lq_batchf_rotate_soa(lq_quatf_identity(), cv, twice, 4), LQ_ERR_OVERLAP);
}

TEST(BatchArgs, InPlaceAndInterleavedAreAccepted)
{
    // A vertex array {position xyz, normal xyz}: rotate the positions into
    // the normals' slots (same stride, disjoint numbers) and in place.
    float vtx[6 * 5];
    for (int i = 0; i < 30; ++i)
        vtx[i] = static_cast<float>(i % 6 < 3 ? i : -1);
    const lq_quatf z90 = lq_quatf_from_axis_angle(lq_vec3f{0, 0, 1}, static_cast<float>(M_PI / 2));
    ASSERT_EQ(lq_batchf_rotate(z90, vtx, 6, vtx + 3, 6, 5), LQ_OK);
    for (int i = 0; i < 5; ++i) {
        lq_vec3f r = lq_mat3f_mul_vec3(lq_quatf_to_mat3(z90), lq_vec3f{vtx[6 * i], vtx[6 * i + 1], vtx[6 * i + 2]});
        EXPECT_EQ(vtx[6 * i + 3], r.x);
        EXPECT_EQ(vtx[6 * i + 4], r.y);
        EXPECT_EQ(vtx[6 * i + 5], r.z);
    }
    ASSERT_EQ(lq_batchf_rotate(z90, vtx, 6, vtx, 6, 5), LQ_OK);
    // But the normals' slots shifted by one number do collide.
    EXPECT_EQ(lq_batchf_rotate(z90, vtx, 6, vtx + 2, 6, 5), LQ_ERR_OVERLAP);
    EXPECT_EQ(lq_batchf_rotate(z90, vtx, 6, vtx + 4, 6, 5), LQ_ERR_OVERLAP);
    // Shifted by whole records: the arrays share elements.
    EXPECT_EQ(lq_batchf_rotate(z90, vtx, 6, vtx + 6, 6, 4), LQ_ERR_OVERLAP);
    // ...unless n is small enough that they do not.
    EXPECT_EQ(lq_batchf_rotate(z90, vtx, 6, vtx + 6, 6, 1), LQ_OK);
    // mul in place on either operand.
    double q[8] = {0.5, 0.5, 0.5, 0.5, 0, 1, 0, 0};
    double b[8] = {0, 0, 0, 1, 1, 0, 0, 0};
    EXPECT_EQ(lq_batchd_mul(q, 0, b, 0, q, 0, 2), LQ_OK);
    EXPECT_EQ(lq_batchd_mul(q, 0, b, 0, b, 0, 2), LQ_OK);
}

// Hand-checked results: 90° about z takes x to y; i ⊗ j = k; the zero
// quaternion normalises to the identity and inverts to zero; t = 0.5
// between identity and 90° about z is 45° about z.
template <class T> void check_known_values()
{
    using Q = typename lq::simd::Types<T>::Q;
    const T h = static_cast<T>(std::sqrt(0.5));
    const Q z90 = {h, 0, 0, h};
    lq::simd::for_each_isa([&](lq_isa) {
        constexpr std::size_t n = 37; // several blocks of every width plus a tail
        std::vector<T> v(3 * n), o(3 * n), qa(4 * n), qb(4 * n), qo(4 * n), t(n, T(0.5));
        for (std::size_t i = 0; i < n; ++i) {
            v[3 * i] = T(1), v[3 * i + 1] = T(0), v[3 * i + 2] = T(0);
            qa[4 * i] = 0, qa[4 * i + 1] = 1, qa[4 * i + 2] = 0, qa[4 * i + 3] = 0; // i
            qb[4 * i] = 0, qb[4 * i + 1] = 0, qb[4 * i + 2] = 1, qb[4 * i + 3] = 0; // j
        }
        if constexpr (std::is_same_v<T, float>) {
            ASSERT_EQ(lq_batchf_rotate(z90, v.data(), 0, o.data(), 0, n), LQ_OK);
            ASSERT_EQ(lq_batchf_mul(qa.data(), 0, qb.data(), 0, qo.data(), 0, n), LQ_OK);
        } else {
            ASSERT_EQ(lq_batchd_rotate(z90, v.data(), 0, o.data(), 0, n), LQ_OK);
            ASSERT_EQ(lq_batchd_mul(qa.data(), 0, qb.data(), 0, qo.data(), 0, n), LQ_OK);
        }
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_NEAR(o[3 * i], 0, 4 * std::numeric_limits<T>::epsilon());
            EXPECT_NEAR(o[3 * i + 1], 1, 4 * std::numeric_limits<T>::epsilon());
            EXPECT_EQ(o[3 * i + 2], 0);
            EXPECT_EQ(qo[4 * i], 0);
            EXPECT_EQ(qo[4 * i + 1], 0);
            EXPECT_EQ(qo[4 * i + 2], 0);
            EXPECT_EQ(qo[4 * i + 3], 1);
        }
        // Zero quaternions among unit ones.
        std::vector<T> z(4 * n, T(0)), zn(4 * n), zi(4 * n), m(9 * n);
        for (std::size_t i = 0; i < n; i += 2)
            z[4 * i] = T(2); // (2, 0, 0, 0) → identity; odd lanes zero
        if constexpr (std::is_same_v<T, float>) {
            ASSERT_EQ(lq_batchf_normalize(z.data(), 0, zn.data(), 0, n), LQ_OK);
            ASSERT_EQ(lq_batchf_inverse(z.data(), 0, zi.data(), 0, n), LQ_OK);
            ASSERT_EQ(lq_batchf_to_mat3(z.data(), 0, m.data(), 0, n), LQ_OK);
        } else {
            ASSERT_EQ(lq_batchd_normalize(z.data(), 0, zn.data(), 0, n), LQ_OK);
            ASSERT_EQ(lq_batchd_inverse(z.data(), 0, zi.data(), 0, n), LQ_OK);
            ASSERT_EQ(lq_batchd_to_mat3(z.data(), 0, m.data(), 0, n), LQ_OK);
        }
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_EQ(zn[4 * i], 1) << i;
            EXPECT_EQ(zn[4 * i + 1], 0) << i;
            EXPECT_EQ(zi[4 * i], i % 2 == 0 ? T(0.5) : T(0)) << i;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    EXPECT_EQ(m[9 * i + static_cast<std::size_t>(3 * r + c)], r == c ? 1 : 0) << i;
        }
        // nlerp(identity, z90, 0.5) = 45° about z; b given as −z90 takes
        // the short way too.
        std::vector<T> ia(4 * n, T(0)), zb(4 * n), r(4 * n);
        for (std::size_t i = 0; i < n; ++i) {
            ia[4 * i] = 1;
            const T s = i % 3 == 0 ? T(-1) : T(1);
            zb[4 * i] = s * h, zb[4 * i + 1] = 0, zb[4 * i + 2] = 0, zb[4 * i + 3] = s * h;
        }
        if constexpr (std::is_same_v<T, float>)
            ASSERT_EQ(lq_batchf_nlerp(ia.data(), 0, zb.data(), 0, t.data(), r.data(), 0, n), LQ_OK);
        else
            ASSERT_EQ(lq_batchd_nlerp(ia.data(), 0, zb.data(), 0, t.data(), r.data(), 0, n), LQ_OK);
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_NEAR(r[4 * i], std::cos(M_PI / 8), 4 * std::numeric_limits<T>::epsilon()) << i;
            EXPECT_NEAR(r[4 * i + 3], std::sin(M_PI / 8), 4 * std::numeric_limits<T>::epsilon()) << i;
        }
    });
}

TEST(BatchKnownValues, Float) { check_known_values<float>(); }
TEST(BatchKnownValues, Double) { check_known_values<double>(); }

}  // namespace
