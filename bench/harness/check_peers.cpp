// check_peers.cpp — every peer operation against libquat on one small
// input, so that the table compares the same work.
#include "benchmarks.h"

#include "inputs.h"
#include "lq_calls.h"
#include "peer_calls.h"

#include <libquat/libquat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace lqbench {

namespace {

// An odd size, so that SIMD tails are part of the check.
constexpr std::size_t kCheckN = 257;

enum class Kind { vec3, quat, mat3, euler };

Kind kind_of(Op op)
{
    switch (op) {
    case Op::rotate:
    case Op::rotate_soa:
    case Op::rotate_each:
    case Op::transform_points:
        return Kind::vec3;
    case Op::to_mat3:
        return Kind::mat3;
    case Op::to_euler:
        return Kind::euler;
    default:
        return Kind::quat;
    }
}

template <typename T> void clear_out(Op op, Inputs<T> &in)
{
    const int r = op_info(op).reals_out;
    T *o = in.out(r);
    std::fill(o, o + std::size_t(r) * in.n(), T(0));
    if (op == Op::rotate_soa || op == Op::mul_soa) {
        T *const *s = in.out_soa(r);
        for (int c = 0; c < r; ++c)
            std::fill(s[c], s[c] + in.n(), T(0));
    }
}

// The output as libquat lays it out (w, x, y, z; row-major), in double;
// Euler angles become the quaternion they mean in convention `conv`.
template <typename T>
std::vector<double> canonical(Op op, Inputs<T> &in, QuatLayout ql, MatLayout ml, int conv)
{
    const std::size_t n = in.n();
    const int r = op_info(op).reals_out;
    std::vector<double> v;
    if (op == Op::rotate_soa || op == Op::mul_soa) {
        T *const *s = in.out_soa(r);
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < r; ++c)
                v.push_back(double(s[c][i]));
        return v;
    }
    const T *o = in.out(r);
    for (std::size_t i = 0; i < n; ++i) {
        const T *e = o + std::size_t(r) * i;
        switch (kind_of(op)) {
        case Kind::vec3:
            v.insert(v.end(), {double(e[0]), double(e[1]), double(e[2])});
            break;
        case Kind::quat:
            if (ql == QuatLayout::xyzw)
                v.insert(v.end(), {double(e[3]), double(e[0]), double(e[1]), double(e[2])});
            else
                v.insert(v.end(), {double(e[0]), double(e[1]), double(e[2]), double(e[3])});
            break;
        case Kind::mat3:
            for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                    v.push_back(double(ml == MatLayout::row_major ? e[3 * a + b] : e[3 * b + a]));
            break;
        case Kind::euler: {
            const double ang[3] = {double(e[0]), double(e[1]), double(e[2])};
            lq_quatd q = lq_quatd_from_euler(ang, static_cast<lq_euler>(conv));
            v.insert(v.end(), {q.w, q.x, q.y, q.z});
            break;
        }
        }
    }
    return v;
}

// Largest difference; quaternions (and Euler angles, as quaternions)
// compared up to sign, as q and −q are the same rotation.
double max_error(Op op, const std::vector<double> &a, const std::vector<double> &b)
{
    double err = 0;
    const bool signless = kind_of(op) == Kind::quat || kind_of(op) == Kind::euler;
    const std::size_t step = signless ? 4 : 1;
    for (std::size_t i = 0; i + step <= a.size() && i + step <= b.size(); i += step) {
        double same = 0, flip = 0;
        for (std::size_t k = i; k < i + step; ++k) {
            same = std::max(same, std::fabs(a[k] - b[k]));
            flip = std::max(flip, std::fabs(a[k] + b[k]));
        }
        double e = signless ? std::min(same, flip) : same;
        if (!(e <= err)) // NaN counts as the largest error
            err = e;
    }
    return a.size() == b.size() ? err : INFINITY;
}

template <typename T> void check_precision(const char *prec, double tol, std::string &report, int &checked)
{
    const Peer<T> *list[kMaxPeers];
    int count = peers<T>(list);
    for (const OpInfo &info : kOps) {
        Op op = info.op;
        Inputs<T> &in = inputs_for<T>(op, kCheckN);
        clear_out(op, in);
        bool ok = true;
        with_lq_call(op, in, [&](auto call) { ok = call() == LQ_OK; });
        std::vector<double> ref = canonical(op, in, QuatLayout::wxyz, MatLayout::row_major, kEulerConv);
        if (!ok) {
            report += std::string(" libquat ") + info.name + "/" + prec + " failed;";
            continue;
        }
        for (int k = 0; k < count; ++k) {
            const Peer<T> &p = *list[k];
            if (!has_peer_op(op, p))
                continue;
            clear_out(op, in);
            with_peer_call(op, p, in, [](auto call) { call(); });
            double err = max_error(op, ref, canonical(op, in, quat_layout(p), mat_layout(p), p.to_euler_conv));
            ++checked;
            if (!(err <= tol)) {
                char buf[160];
                std::snprintf(buf, sizeof buf, " %s %s/%s differs by %.3g;", p.name, info.name, prec, err);
                report += buf;
            }
        }
    }
    release_inputs();
}

} // namespace

std::string check_peers()
{
    std::string report;
    int checked = 0;
    // Peers round differently (fused multiply-adds, other formulas); the
    // bound only has to catch a different operation, not a rounding.
    check_precision<float>("f", 2e-4, report, checked);
    check_precision<double>("d", 1e-9, report, checked);
    if (report.empty())
        return "ok (" + std::to_string(checked) + " peer operations agree with libquat on " +
               std::to_string(kCheckN) + " elements)";
    return "MISMATCH:" + report;
}

} // namespace lqbench
