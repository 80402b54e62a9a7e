// Fuzz target: the scalar conversions and interpolation fed arbitrary bit
// patterns. Beyond "no crash, no undefined behaviour" (the sanitizers see
// to that), it checks what the headers promise: finite input gives finite,
// unit results where the contract says so, NaN input gives NaN, zero input
// gives the documented identity, ranges hold (angles, |log|, rotvec).
#include "core_api.h"
#include "fuzz_input.h"

#include <cfloat>
#include <cmath>
#include <limits>

namespace {

using lqfuzz::Api;
using lqfuzz::Input;
using ld = long double;

template <class T>
constexpr ld eps() {
    return std::numeric_limits<T>::epsilon();
}

template <class Q>
bool finite4(const Q& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}
template <class Q>
bool all_nan4(const Q& q) {
    return std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z);
}
template <class Q>
bool any_nan4(const Q& q) {
    return std::isnan(q.w) || std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z);
}
template <class V>
bool finite3(const V& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
template <class M>
bool finite9(const M& m) {
    for (const auto& row : m.m)
        for (auto e : row)
            if (!std::isfinite(e)) return false;
    return true;
}
template <class Q>
ld norm4(const Q& q) {
    return std::sqrt(ld(q.w) * q.w + ld(q.x) * q.x + ld(q.y) * q.y + ld(q.z) * q.z);
}
template <class V>
ld norm3(const V& v) {
    return std::sqrt(ld(v.x) * v.x + ld(v.y) * v.y + ld(v.z) * v.z);
}
template <class Q>
bool is_identity(const Q& q) {
    return q.w == 1 && q.x == 0 && q.y == 0 && q.z == 0;
}
// Unit within `ulps` machine epsilons of the precision T.
template <class T, class Q>
bool unit(const Q& q, ld ulps = 8) {
    return finite4(q) && std::fabs(norm4(q) - 1) <= ulps * eps<T>();
}
// The conversions' sign convention: w >= 0, and for w == 0 the first
// non-zero of x, y, z positive.
template <class Q>
bool canonical_sign(const Q& q) {
    if (q.w != 0) return q.w > 0;
    if (q.x != 0) return q.x > 0;
    if (q.y != 0) return q.y > 0;
    return q.z >= 0;
}

template <class T>
typename Api<T>::quat any_quat(Input& in) {
    return {in.number<T>(), in.number<T>(), in.number<T>(), in.number<T>()};
}
template <class T>
typename Api<T>::vec3 any_vec3(Input& in) {
    return {in.number<T>(), in.number<T>(), in.number<T>()};
}
template <class T>
typename Api<T>::mat3 any_mat3(Input& in) {
    typename Api<T>::mat3 m;
    for (auto& row : m.m)
        for (auto& e : row) e = in.number<T>();
    return m;
}
// Scale-free length test: is the largest component a normal number?
template <class T, class... C>
bool largest_is_normal(C... c) {
    ld big = 0;
    ((big = std::fmax(big, std::fabs(ld(c)))), ...);
    return big >= ld(std::numeric_limits<T>::min());
}

template <class T>
void axis_angle(Input& in) {
    using A = Api<T>;
    const auto axis = any_vec3<T>(in);
    const T angle = in.number<T>();
    const auto q = A::from_axis_angle(axis, angle);
    if (!finite3(axis) || !std::isfinite(angle)) {
        LQFUZZ_CHECK(all_nan4(q), "from_axis_angle: non-finite input must give NaN in all four");
    } else if (!largest_is_normal<T>(axis.x, axis.y, axis.z) || norm3(axis) < ld(std::numeric_limits<T>::min())) {
        LQFUZZ_CHECK(unit<T>(q), "from_axis_angle: tiny axis gives a unit result");
    } else {
        LQFUZZ_CHECK(unit<T>(q, 4), "from_axis_angle: finite input gives unit q");
    }
    if (finite4(q)) {
        typename A::vec3 back{};
        T theta = 0;
        A::to_axis_angle(q, &back, &theta);
        LQFUZZ_CHECK(std::isfinite(theta) && theta >= 0 && ld(theta) <= ld(M_PI) * (1 + 4 * eps<T>()),
                     "to_axis_angle: angle in [0, pi]");
        LQFUZZ_CHECK(std::fabs(norm3(back) - 1) <= 8 * eps<T>(), "to_axis_angle: unit axis");
    }
}

template <class T>
void rotvec(Input& in) {
    using A = Api<T>;
    const auto r = any_vec3<T>(in);
    const auto q = A::from_rotvec(r);
    if (!finite3(r)) {
        LQFUZZ_CHECK(any_nan4(q), "from_rotvec: non-finite input gives NaN");
        return;
    }
    // Near the overflow of |r| either answer is allowed (NaN beyond it).
    if (norm3(r) > ld(std::numeric_limits<T>::max()) / 2) return;
    LQFUZZ_CHECK(unit<T>(q), "from_rotvec: finite input gives unit q");
    const auto back = A::to_rotvec(q);
    LQFUZZ_CHECK(finite3(back) && norm3(back) <= ld(M_PI) * (1 + 8 * eps<T>()), "to_rotvec: |r| <= pi");
}

template <class T>
void to_matrix(Input& in) {
    using A = Api<T>;
    const auto q = any_quat<T>(in);
    const auto m = A::to_mat3(q);
    if (!finite4(q)) {
        for (const auto& row : m.m)
            for (auto e : row) LQFUZZ_CHECK(std::isnan(e), "to_mat3: non-finite q gives all-NaN");
        return;
    }
    LQFUZZ_CHECK(finite9(m), "to_mat3: finite q gives a finite matrix");
    if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                LQFUZZ_CHECK(m.m[r][c] == (r == c ? 1 : 0), "to_mat3: zero q gives identity");
        return;
    }
    // Orthonormal with det +1, for any non-zero q however large or small.
    ld worst = 0;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            ld dot = 0;
            for (int k = 0; k < 3; ++k) dot += ld(m.m[k][a]) * m.m[k][b];
            worst = std::fmax(worst, std::fabs(dot - (a == b ? 1 : 0)));
        }
    LQFUZZ_CHECK(worst <= 24 * eps<T>(), "to_mat3: orthonormal for any non-zero q");
    const ld det = ld(m.m[0][0]) * (ld(m.m[1][1]) * m.m[2][2] - ld(m.m[1][2]) * m.m[2][1]) -
                   ld(m.m[0][1]) * (ld(m.m[1][0]) * m.m[2][2] - ld(m.m[1][2]) * m.m[2][0]) +
                   ld(m.m[0][2]) * (ld(m.m[1][0]) * m.m[2][1] - ld(m.m[1][1]) * m.m[2][0]);
    LQFUZZ_CHECK(std::fabs(det - 1) <= 48 * eps<T>(), "to_mat3: det +1");
    // And back: the matrix of a rotation gives the rotation of q/|q|.
    const auto back = A::mat3_to_quat(m);
    LQFUZZ_CHECK(unit<T>(back) && canonical_sign(back), "mat3_to_quat of a rotation: unit, w >= 0");
}

template <class T>
void from_matrix(Input& in) {
    using A = Api<T>;
    const auto m = any_mat3<T>(in);
    const auto q = A::mat3_to_quat(m);
    const auto p = A::mat3_to_quat_orthonormalize(m);
    typename A::quat c{};
    const lq_status st = A::mat3_to_quat_checked(m, in.number<T>(), &c);
    if (!finite9(m)) {
        LQFUZZ_CHECK(all_nan4(q) && all_nan4(p) && all_nan4(c), "matrix to quat: non-finite gives NaN");
        LQFUZZ_CHECK(st == LQ_ERR_NOT_FINITE, "to_quat_checked: non-finite gives LQ_ERR_NOT_FINITE");
        return;
    }
    // Any finite matrix: some nearby rotation, unit and canonically signed.
    LQFUZZ_CHECK(unit<T>(q) && canonical_sign(q), "mat3_to_quat: finite matrix gives unit q, w >= 0");
    LQFUZZ_CHECK(unit<T>(p) && canonical_sign(p), "mat3_to_quat_orthonormalize: unit q, w >= 0");
    LQFUZZ_CHECK(st == LQ_OK || st == LQ_ERR_NOT_ROTATION, "to_quat_checked: status for finite input");
    LQFUZZ_CHECK(unit<T>(c), "to_quat_checked: a unit best effort is written");
}

template <class T>
void euler(Input& in) {
    using A = Api<T>;
    // 24..31 are invalid conventions yet inside the enum's value range in C++.
    const auto conv = static_cast<lq_euler>(in.byte() % 32);
    const T angles[3] = {in.number<T>(), in.number<T>(), in.number<T>()};
    const auto q = A::from_euler(angles, conv);
    const bool valid = lq_euler_is_valid(conv) != 0;
    const bool finite = std::isfinite(angles[0]) && std::isfinite(angles[1]) && std::isfinite(angles[2]);
    if (!valid || !finite) {
        LQFUZZ_CHECK(all_nan4(q), "from_euler: bad convention or non-finite angle gives NaN");
    } else {
        LQFUZZ_CHECK(unit<T>(q) && canonical_sign(q), "from_euler: unit, w >= 0");
    }

    const auto r = any_quat<T>(in);
    T out[3] = {7, 7, 7};
    int lock = 7;
    const lq_status st = A::to_euler(r, conv, out, &lock);
    if (!valid) {
        LQFUZZ_CHECK(st == LQ_ERR_BAD_CONVENTION && out[0] == 7 && lock == 7,
                     "to_euler: bad convention reported, outputs untouched");
        return;
    }
    if (!finite4(r)) {
        LQFUZZ_CHECK(st == LQ_ERR_NOT_FINITE && std::isnan(out[0]) && lock == 0, "to_euler: NaN input");
        return;
    }
    if (norm4(r) < ld(std::numeric_limits<T>::min())) {
        LQFUZZ_CHECK(st == LQ_ERR_ZERO_NORM && out[0] == 0 && out[1] == 0 && out[2] == 0,
                     "to_euler: |q| below the smallest normal number gives the identity's angles");
        return;
    }
    LQFUZZ_CHECK(st == LQ_OK && (lock == 0 || lock == 1), "to_euler: finite non-zero q is accepted");
    const ld pi = ld(M_PI) * (1 + 4 * eps<T>());
    LQFUZZ_CHECK(std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]), "to_euler: finite");
    LQFUZZ_CHECK(std::fabs(ld(out[0])) <= pi && std::fabs(ld(out[2])) <= pi, "to_euler: outer angles in [-pi, pi]");
    if (lq_euler_is_proper(conv)) {
        LQFUZZ_CHECK(out[1] >= 0 && ld(out[1]) <= pi, "to_euler: proper middle angle in [0, pi]");
    } else {
        LQFUZZ_CHECK(std::fabs(ld(out[1])) <= pi / 2, "to_euler: Tait-Bryan middle angle in [-pi/2, pi/2]");
    }
    if (lock) LQFUZZ_CHECK(out[2] == 0, "to_euler: at gimbal lock angles[2] = 0");
    // The triple is the same orientation as r: compare on S^3 (|dot| of
    // unit quaternions), allowing the lock band's width.
    const auto back = A::from_euler(out, conv);
    const ld n = norm4(r);
    const ld dot = std::fabs((ld(r.w) * back.w + ld(r.x) * back.x + ld(r.y) * back.y + ld(r.z) * back.z) / n);
    const ld band = sizeof(T) == 4 ? LQ_EULER_GIMBAL_TOL_F : LQ_EULER_GIMBAL_TOL_D;
    const ld half_angle = std::acos(std::fmin(dot, ld(1)));
    LQFUZZ_CHECK(half_angle <= band + 64 * eps<T>(), "to_euler: the triple reproduces the orientation");
}

template <class T>
void interpolate(Input& in) {
    using A = Api<T>;
    const auto a = any_quat<T>(in);
    const auto b = any_quat<T>(in);
    const T t = in.number<T>();
    const auto s = A::slerp(a, b, t);
    const auto n = A::nlerp(a, b, t);
    if (std::isnan(t) || std::isinf(t)) {
        LQFUZZ_CHECK(any_nan4(s), "slerp: non-finite t gives NaN");
        return;
    }
    // At t = 0 and t = 1 exactly the result depends only on that endpoint.
    if ((t == 0 && any_nan4(a)) || (t == 1 && any_nan4(b)) || (t != 0 && t != 1 && (any_nan4(a) || any_nan4(b)))) {
        LQFUZZ_CHECK(any_nan4(s), "slerp: NaN input gives NaN");
        return;
    }
    if (any_nan4(a) || any_nan4(b)) return;
    if (!finite4(a) || !finite4(b)) return;  // infinite components: not specified
    // Documented limit: beyond |t| = max/π the phase t·Ω may overflow.
    if (std::fabs(ld(t)) > ld(std::numeric_limits<T>::max()) / 4) return;
    LQFUZZ_CHECK(unit<T>(s, 8), "slerp: finite input gives a unit result");
    // nlerp may legitimately meet a + t(b - a) = 0 only for t outside
    // [0, 1] or exactly opposite inputs; inside [0, 1] it is unit.
    if (t >= 0 && t <= 1 && finite4(n)) LQFUZZ_CHECK(unit<T>(n, 8) || is_identity(n), "nlerp: unit in [0, 1]");
}

template <class T>
void exp_log(Input& in) {
    using A = Api<T>;
    const auto q = any_quat<T>(in);
    const auto e = A::exp({0, q.x, q.y, q.z});
    const ld vlen = norm3(typename A::vec3{q.x, q.y, q.z});
    if (!finite3(typename A::vec3{q.x, q.y, q.z})) {
        LQFUZZ_CHECK(any_nan4(e), "exp: non-finite v gives NaN");
    } else if (vlen <= ld(std::numeric_limits<T>::max()) / 2) {
        LQFUZZ_CHECK(unit<T>(e), "exp of a finite pure quaternion is unit");
    }
    (void)A::exp(q);  // any q: only no crash, no UB
    const auto l = A::log(q);
    if (finite4(q) && largest_is_normal<T>(q.w, q.x, q.y, q.z)) {
        LQFUZZ_CHECK(std::isfinite(l.x) && std::isfinite(l.y) && std::isfinite(l.z),
                     "log: finite vector part for finite q");
        LQFUZZ_CHECK(norm3(typename A::vec3{l.x, l.y, l.z}) <= ld(M_PI) * (1 + 8 * eps<T>()),
                     "log: |vector part| <= pi");
    }
    const T t = in.number<T>();
    const auto p = A::pow(q, t);
    if (t == 0) LQFUZZ_CHECK(is_identity(p), "pow(q, 0) is the identity for every q");
}

template <class T>
void two_vectors(Input& in) {
    using A = Api<T>;
    const auto u = any_vec3<T>(in);
    const auto v = any_vec3<T>(in);
    const auto q = A::from_two_vectors(u, v);
    if (!finite3(u) || !finite3(v)) {
        LQFUZZ_CHECK(any_nan4(q), "from_two_vectors: non-finite input gives NaN");
        return;
    }
    LQFUZZ_CHECK(unit<T>(q) && q.w >= 0, "from_two_vectors: finite input gives unit q, w >= 0");
}

template <class T>
void normalize(Input& in) {
    using A = Api<T>;
    const auto q = any_quat<T>(in);
    const auto n = A::normalize(q);
    if (!finite4(q)) {
        LQFUZZ_CHECK(all_nan4(n), "normalize: non-finite gives NaN");
    } else if (norm4(q) < ld(std::numeric_limits<T>::min())) {
        LQFUZZ_CHECK(is_identity(n), "normalize: zero or tiny gives the identity");
    } else {
        LQFUZZ_CHECK(unit<T>(n, 4) || is_identity(n), "normalize: unit");
    }
    // Composition and rotation of unit inputs stay finite.
    const auto m = A::mul(n, A::normalize(any_quat<T>(in)));
    if (finite4(n)) LQFUZZ_CHECK(finite4(m) || any_nan4(m), "mul: no infinities from unit inputs");
    (void)A::rotate(n, any_vec3<T>(in));
}

template <class T>
void dispatch(Input& in) {
    switch (in.byte() % 8) {
        case 0: axis_angle<T>(in); break;
        case 1: rotvec<T>(in); break;
        case 2: to_matrix<T>(in); break;
        case 3: from_matrix<T>(in); break;
        case 4: euler<T>(in); break;
        case 5: interpolate<T>(in); break;
        case 6: exp_log<T>(in); break;
        default:
            if (in.byte() & 1) two_vectors<T>(in);
            else normalize<T>(in);
            break;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Input in(data, size);
    if (in.byte() & 1) dispatch<double>(in);
    else dispatch<float>(in);
    return 0;
}
