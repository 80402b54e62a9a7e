// lq_calls.h — one libquat batch call per operation, over the inputs of
// inputs.h, in float and double.
//
// with_lq_call(op, in, body) builds the call for `op` as a callable
// returning lq_status and hands it to `body` (a generic lambda), so the
// timing loop of the caller is compiled around each call directly (no
// per-iteration switch or indirect call).
#ifndef LQ_BENCH_LQ_CALLS_H
#define LQ_BENCH_LQ_CALLS_H

#include "inputs.h"
#include "ops.h"

#include <libquat/libquat.h>

namespace lqbench {

template <typename T> struct Lq;

#define LQ_BENCH_LQ_TRAITS(T, p)                                                                         \
    template <> struct Lq<T> {                                                                           \
        using Quat = lq_quat##p;                                                                         \
        using Mat4 = lq_mat4##p;                                                                         \
        using Vec3Soa = lq_vec3##p##_soa;                                                                \
        using Vec3CSoa = lq_vec3##p##_csoa;                                                              \
        using QuatSoa = lq_quat##p##_soa;                                                                \
        using QuatCSoa = lq_quat##p##_csoa;                                                              \
        static constexpr auto rotate = &lq_batch##p##_rotate;                                            \
        static constexpr auto rotate_soa = &lq_batch##p##_rotate_soa;                                    \
        static constexpr auto rotate_each = &lq_batch##p##_rotate_each;                                  \
        static constexpr auto mul = &lq_batch##p##_mul;                                                  \
        static constexpr auto mul_soa = &lq_batch##p##_mul_soa;                                          \
        static constexpr auto normalize = &lq_batch##p##_normalize;                                      \
        static constexpr auto slerp = &lq_batch##p##_slerp;                                              \
        static constexpr auto nlerp = &lq_batch##p##_nlerp;                                              \
        static constexpr auto sample_track = &lq_batch##p##_sample_track;                                \
        static constexpr auto to_mat3 = &lq_batch##p##_to_mat3;                                          \
        static constexpr auto mat3_to_quat = &lq_batch##p##_mat3_to_quat;                                \
        static constexpr auto from_euler = &lq_batch##p##_from_euler;                                    \
        static constexpr auto to_euler = &lq_batch##p##_to_euler;                                        \
        static constexpr auto transform_points = &lq_batch##p##_transform_points;                        \
        static Quat quat(const T *wxyz) { return lq_quat##p##_make(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); } \
        static Mat4 mat4(const T *row_major) { return lq_mat4##p##_from_rowmajor(row_major); }            \
    };

LQ_BENCH_LQ_TRAITS(float, f)
LQ_BENCH_LQ_TRAITS(double, d)
#undef LQ_BENCH_LQ_TRAITS

// Output of the libquat call for `op`: in.out(reals_out) (AoS), or
// in.out_soa(...) for the SoA ops.
template <typename T, typename Body> decltype(auto) with_lq_call(Op op, Inputs<T> &in, Body &&body)
{
    using L = Lq<T>;
    const std::size_t n = in.n();
    const auto conv = static_cast<lq_euler>(kEulerConv);
    constexpr auto W = QuatLayout::wxyz;
    switch (op) {
    case Op::rotate: {
        auto q = L::quat(in.one_quat(W));
        const T *v = in.vecs();
        T *o = in.out(3);
        return body([=] { return L::rotate(q, v, 0, o, 0, n); });
    }
    case Op::rotate_soa: {
        auto q = L::quat(in.one_quat(W));
        T *const *v = in.vecs_soa();
        T *const *o = in.out_soa(3);
        typename L::Vec3CSoa cv = {v[0], v[1], v[2]};
        typename L::Vec3Soa so = {o[0], o[1], o[2]};
        return body([=] { return L::rotate_soa(q, cv, so, n); });
    }
    case Op::rotate_each: {
        const T *q = in.quats_a(W), *v = in.vecs();
        T *o = in.out(3);
        return body([=] { return L::rotate_each(q, 0, v, 0, o, 0, n); });
    }
    case Op::mul: {
        const T *a = in.quats_a(W), *b = in.quats_b(W);
        T *o = in.out(4);
        return body([=] { return L::mul(a, 0, b, 0, o, 0, n); });
    }
    case Op::mul_soa: {
        T *const *a = in.quats_a_soa();
        T *const *b = in.quats_b_soa();
        T *const *o = in.out_soa(4);
        typename L::QuatCSoa ca = {a[0], a[1], a[2], a[3]}, cb = {b[0], b[1], b[2], b[3]};
        typename L::QuatSoa so = {o[0], o[1], o[2], o[3]};
        return body([=] { return L::mul_soa(ca, cb, so, n); });
    }
    case Op::normalize: {
        const T *q = in.quats_a(W);
        T *o = in.out(4);
        return body([=] { return L::normalize(q, 0, o, 0, n); });
    }
    case Op::slerp: {
        const T *a = in.quats_a(W), *b = in.quats_b(W), *t = in.t();
        T *o = in.out(4);
        return body([=] { return L::slerp(a, 0, b, 0, t, o, 0, n); });
    }
    case Op::nlerp: {
        const T *a = in.quats_a(W), *b = in.quats_b(W), *t = in.t();
        T *o = in.out(4);
        return body([=] { return L::nlerp(a, 0, b, 0, t, o, 0, n); });
    }
    case Op::sample_track: {
        const T *kt = in.key_times(), *keys = in.keys(W), *times = in.times();
        T *o = in.out(4);
        return body([=] { return L::sample_track(kt, keys, kTrackKeys, LQ_TRACK_SLERP, times, o, 0, n); });
    }
    case Op::to_mat3: {
        const T *q = in.quats_a(W);
        T *o = in.out(9);
        return body([=] { return L::to_mat3(q, 0, o, 0, n); });
    }
    case Op::mat3_to_quat: {
        const T *m = in.mats(MatLayout::row_major);
        T *o = in.out(4);
        return body([=] { return L::mat3_to_quat(m, 0, o, 0, n); });
    }
    case Op::from_euler: {
        const T *e = in.euler();
        T *o = in.out(4);
        return body([=] { return L::from_euler(e, 0, conv, o, 0, n); });
    }
    case Op::to_euler: {
        const T *q = in.quats_a(W);
        T *o = in.out(3);
        return body([=] { return L::to_euler(q, 0, conv, o, 0, nullptr, n); });
    }
    case Op::transform_points:
    default: {
        auto m = L::mat4(in.transform(MatLayout::row_major));
        const T *p = in.vecs();
        T *o = in.out(3);
        return body([=] { return L::transform_points(m, p, 0, o, 0, n); });
    }
    }
}

} // namespace lqbench

#endif
