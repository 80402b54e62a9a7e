// peer_calls.h — one peer call per operation over the inputs of
// inputs.h, in the peer's own layout (peer_api.h).
//
// with_peer_call(op, peer, in, body) hands `body` a callable making the
// peer's loop over all n elements, or returns false without calling
// `body` when the peer has no such operation.
#ifndef LQ_BENCH_PEER_CALLS_H
#define LQ_BENCH_PEER_CALLS_H

#include "../peers/peer_api.h"
#include "inputs.h"
#include "ops.h"

namespace lqbench {

template <typename T> struct PeerOf;
template <> struct PeerOf<float> { using type = lq_peer_f; };
template <> struct PeerOf<double> { using type = lq_peer_d; };
template <typename T> using Peer = typename PeerOf<T>::type;

// The peers in benchmark order: the plain C loop first (libquat's layout),
// then the x, y, z, w / column-major ones (see inputs.h), then the same
// four built with the vectorisers off ("-scalar", peer_api.h), then those
// at the baseline instruction set ("-base"). A peer without precision T is
// left out.
constexpr int kMaxPeers = 12;
template <typename T> int peers(const Peer<T> *out[kMaxPeers]);

template <typename P> QuatLayout quat_layout(const P &p)
{
    return p.quat_xyzw ? QuatLayout::xyzw : QuatLayout::wxyz;
}

template <typename P> MatLayout mat_layout(const P &p)
{
    return p.mat_colmajor ? MatLayout::col_major : MatLayout::row_major;
}

// Whether the peer has `op` (Euler only in the convention benchmarked).
template <typename P> bool has_peer_op(Op op, const P &p)
{
    switch (op) {
    case Op::rotate: return p.rotate != nullptr;
    case Op::rotate_soa: return p.rotate_soa != nullptr;
    case Op::rotate_each: return p.rotate_each != nullptr;
    case Op::mul: return p.mul != nullptr;
    case Op::mul_soa: return p.mul_soa != nullptr;
    case Op::normalize: return p.normalize != nullptr;
    case Op::slerp: return p.slerp != nullptr;
    case Op::nlerp: return p.nlerp != nullptr;
    case Op::sample_track: return p.sample_track != nullptr;
    case Op::to_mat3: return p.to_mat3 != nullptr;
    case Op::mat3_to_quat: return p.mat3_to_quat != nullptr;
    case Op::from_euler: return p.from_euler != nullptr && p.from_euler_conv == kEulerConv;
    case Op::to_euler: return p.to_euler != nullptr;
    case Op::transform_points: return p.transform_points != nullptr;
    }
    return false;
}

// Where the peer writes for `op`: in.out(reals_out), or in.out_soa(...).
template <typename T, typename Body> bool with_peer_call(Op op, const Peer<T> &p, Inputs<T> &in, Body &&body)
{
    const std::size_t n = in.n();
    const QuatLayout ql = quat_layout(p);
    switch (op) {
    case Op::rotate:
        if (!p.rotate)
            return false;
        {
            auto f = p.rotate;
            const T *q = in.one_quat(ql), *v = in.vecs();
            T *o = in.out(3);
            body([=] { f(q, v, o, n); });
        }
        return true;
    case Op::rotate_soa:
        if (!p.rotate_soa)
            return false;
        {
            auto f = p.rotate_soa;
            const T *q = in.one_quat(ql);
            T *const *vs = in.vecs_soa();
            const T *v[3] = {vs[0], vs[1], vs[2]};
            T *const *os = in.out_soa(3);
            T *o[3] = {os[0], os[1], os[2]};
            body([=] { f(q, v, o, n); });
        }
        return true;
    case Op::rotate_each:
        if (!p.rotate_each)
            return false;
        {
            auto f = p.rotate_each;
            const T *q = in.quats_a(ql), *v = in.vecs();
            T *o = in.out(3);
            body([=] { f(q, v, o, n); });
        }
        return true;
    case Op::mul:
        if (!p.mul)
            return false;
        {
            auto f = p.mul;
            const T *a = in.quats_a(ql), *b = in.quats_b(ql);
            T *o = in.out(4);
            body([=] { f(a, b, o, n); });
        }
        return true;
    case Op::mul_soa:
        if (!p.mul_soa)
            return false;
        {
            auto f = p.mul_soa;
            T *const *as = in.quats_a_soa();
            T *const *bs = in.quats_b_soa();
            T *const *os = in.out_soa(4);
            const T *a[4] = {as[0], as[1], as[2], as[3]}, *b[4] = {bs[0], bs[1], bs[2], bs[3]};
            T *o[4] = {os[0], os[1], os[2], os[3]};
            body([=] { f(a, b, o, n); });
        }
        return true;
    case Op::normalize:
        if (!p.normalize)
            return false;
        {
            auto f = p.normalize;
            const T *q = in.quats_a(ql);
            T *o = in.out(4);
            body([=] { f(q, o, n); });
        }
        return true;
    case Op::slerp:
    case Op::nlerp: {
        auto f = op == Op::slerp ? p.slerp : p.nlerp;
        if (!f)
            return false;
        const T *a = in.quats_a(ql), *b = in.quats_b(ql), *t = in.t();
        T *o = in.out(4);
        body([=] { f(a, b, t, o, n); });
        return true;
    }
    case Op::sample_track:
        if (!p.sample_track)
            return false;
        {
            auto f = p.sample_track;
            const T *kt = in.key_times(), *keys = in.keys(ql), *times = in.times();
            T *o = in.out(4);
            body([=] { f(kt, keys, kTrackKeys, times, o, n); });
        }
        return true;
    case Op::to_mat3:
        if (!p.to_mat3)
            return false;
        {
            auto f = p.to_mat3;
            const T *q = in.quats_a(ql);
            T *o = in.out(9);
            body([=] { f(q, o, n); });
        }
        return true;
    case Op::mat3_to_quat:
        if (!p.mat3_to_quat)
            return false;
        {
            auto f = p.mat3_to_quat;
            const T *m = in.mats(mat_layout(p));
            T *o = in.out(4);
            body([=] { f(m, o, n); });
        }
        return true;
    case Op::from_euler:
        if (!p.from_euler || p.from_euler_conv != kEulerConv)
            return false;
        {
            auto f = p.from_euler;
            const T *e = in.euler();
            T *o = in.out(4);
            body([=] { f(e, o, n); });
        }
        return true;
    case Op::to_euler:
        if (!p.to_euler)
            return false;
        {
            auto f = p.to_euler;
            const T *q = in.quats_a(ql);
            T *o = in.out(3);
            body([=] { f(q, o, n); });
        }
        return true;
    case Op::transform_points:
        if (!p.transform_points)
            return false;
        {
            auto f = p.transform_points;
            const T *m = in.transform(mat_layout(p)), *v = in.vecs();
            T *o = in.out(3);
            body([=] { f(m, v, o, n); });
        }
        return true;
    }
    return false;
}

} // namespace lqbench

#endif
