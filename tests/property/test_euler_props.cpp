// Seeded property tests of the Euler conversions for all 24 conventions in
// float and double: round trips compared as rotations, canonical ranges,
// agreement of the quaternion and matrix paths, dense sweeps through the
// poles, and continuity of the closest-to-previous variant along random
// slow paths. Measured worst errors are printed ("[ measured ]" lines).
// LIBQUAT_TEST_ITERS multiplies the case counts; failures print the seed.
#include "lq_oracle.h"
#include "lq_precision.h"
#include "lq_test.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace {

constexpr double kPi = 3.14159265358979323846264338327950288;

// Textbook matrix of q/|q| (lq_oracle.h, independent of libquat).
lq_mat3d matrix_of(lq_quatd q) { return lq::oracle::lq(lq::oracle::quat_matrix(q)); }

// The rotation of a triple by the product of explicitly written axis
// matrices, in double, from the SciPy name (independent of libquat).
template <typename T> lq_mat3d oracle(lq_euler conv, const T ang[3])
{
    const char *n = lq_euler_name(conv);
    bool intrinsic = n[0] >= 'A' && n[0] <= 'Z';
    int ax[3];
    double d[3];
    for (int i = 0; i < 3; ++i) {
        ax[i] = (n[i] | 0x20) - 'x';
        d[i] = double(ang[i]);
    }
    return lq::oracle::lq(lq::oracle::euler_matrix(ax, intrinsic, d));
}

// The euler.h API of one precision (lq_precision.h), with its gimbal
// tolerance and epsilon widened to double for the error budgets.
template <typename T> struct Api : lq::test::P<T> {
    static constexpr double tol = double(lq::test::P<T>::gimbal_tol);
    static constexpr double eps = double(std::numeric_limits<T>::epsilon());
};

lq_euler conv_at(int c) { return static_cast<lq_euler>(c); }
bool proper(lq_euler c) { return lq_euler_is_proper(c) != 0; }

// Distance of the middle angle m (any real) from the nearest singular
// value of the convention (±π/2 Tait–Bryan; 0, π proper), mod 2π.
double pole_distance(lq_euler c, double m)
{
    double r = std::fmod(std::fabs(proper(c) ? m : m - kPi / 2), kPi);
    return std::fmin(r, kPi - r);
}

template <typename T> bool in_canonical(lq_euler c, const T a[3])
{
    const T pi = T(kPi);
    bool outer = a[0] > -pi && a[0] <= pi && a[2] > -pi && a[2] <= pi;
    bool mid = proper(c) ? (a[1] >= 0 && a[1] <= pi) : (a[1] >= -pi / 2 && a[1] <= pi / 2);
    return outer && mid;
}

// Worst errors per regime, printed at the end of each test.
struct Worst {
    double away = 0, near = 0, lock_excess = 0, lock_total = 0;
    void print(const char *what, const char *prec) const
    {
        std::printf("[ measured ] %s %s: away from poles %.3g rad, near poles (outside lock) %.3g rad, "
                    "at lock %.3g rad (%.3g beyond the distance to the pole)\n",
                    what, prec, away, near, lock_total, lock_excess);
    }
};

template <typename T> class EulerProps : public ::testing::Test {};
using Precisions = ::testing::Types<float, double>;
TYPED_TEST_SUITE(EulerProps, Precisions);

// Random angles: mostly anywhere in [−2π, 2π], some with the middle angle
// within 100 tolerances of a pole, some inside the lock tolerance.
template <typename T> void random_angles(std::mt19937_64 &g, lq_euler c, int n, T a[3])
{
    a[0] = T(lq::test::uniform(g, -2 * kPi, 2 * kPi));
    a[2] = T(lq::test::uniform(g, -2 * kPi, 2 * kPi));
    double pole = proper(c) ? (n % 2 ? kPi : 0.0) : (n % 2 ? kPi / 2 : -kPi / 2);
    switch (n % 5) {
    case 0:
        a[1] = T(pole + lq::test::uniform(g, -100, 100) * Api<T>::tol);
        break;
    case 1:
        a[1] = T(pole + lq::test::uniform(g, -1, 1) * Api<T>::tol);
        break;
    default:
        a[1] = T(lq::test::uniform(g, -2 * kPi, 2 * kPi));
    }
}

}  // namespace

// angles → q → angles → q: both quaternions are the same rotation. Away
// from the poles to round-off; inside the lock tolerance to the distance
// from the pole (the documented cost of zeroing angles[2]).
TYPED_TEST(EulerProps, RoundTripAnglesQuaternionAngles)
{
    using T = TypeParam;
    LQ_SEED_TRACE();
    auto g = lq::test::rng(101 + sizeof(T));
    const int n = 2000 * lq::test::iters();
    Worst w;
    for (int c = 0; c < LQ_EULER_COUNT; ++c) {
        lq_euler conv = conv_at(c);
        SCOPED_TRACE(lq_euler_name(conv));
        for (int k = 0; k < n; ++k) {
            T in[3], out[3];
            random_angles<T>(g, conv, k, in);
            typename Api<T>::Q q1 = Api<T>::q_from_euler(in, conv);
            int lock = -1;
            ASSERT_EQ(Api<T>::q_to_euler(q1, conv, out, &lock), LQ_OK);
            ASSERT_TRUE(in_canonical<T>(conv, out)) << out[0] << " " << out[1] << " " << out[2];
            typename Api<T>::Q q2 = Api<T>::q_from_euler(out, conv);
            double e = lq::test::rotation_angle_between(lq::test::to_d(q1), lq::test::to_d(q2));
            double d = pole_distance(conv, double(in[1]));
            if (lock) {
                ASSERT_LE(d, Api<T>::tol * (1 + 1e-3) + 8 * Api<T>::eps);
                ASSERT_LE(e, d + 16 * Api<T>::eps) << "d " << d;
                w.lock_excess = std::fmax(w.lock_excess, e - d);
                w.lock_total = std::fmax(w.lock_total, e);
            } else {
                ASSERT_GE(d, Api<T>::tol * (1 - 1e-3) - 8 * Api<T>::eps);
                ASSERT_LE(e, 16 * Api<T>::eps) << in[0] << " " << in[1] << " " << in[2];
                if (d < 100 * Api<T>::tol)
                    w.near = std::fmax(w.near, e);
                else
                    w.away = std::fmax(w.away, e);
            }
        }
    }
    w.print("angles->q->angles->q", Api<T>::name);
}

// q → angles: canonical ranges and the same rotation for random unit
// quaternions of either sign, also scaled off unit length.
TYPED_TEST(EulerProps, QuaternionToAnglesCanonical)
{
    using T = TypeParam;
    LQ_SEED_TRACE();
    auto g = lq::test::rng(202 + sizeof(T));
    const int n = 2000 * lq::test::iters();
    const T scales[] = {T(1), T(1 + 4 * Api<T>::eps), T(1 - 4 * Api<T>::eps), T(1e-3), T(1e3)};
    double worst = 0, worst_exact = 0;
    for (int c = 0; c < LQ_EULER_COUNT; ++c) {
        lq_euler conv = conv_at(c);
        SCOPED_TRACE(lq_euler_name(conv));
        for (int k = 0; k < n; ++k) {
            typename Api<T>::Q u = lq::test::random_unit<T>(g);
            if (k % 7 == 0) {
                // A rotation exactly at a pole of this convention.
                T at[3] = {T(lq::test::uniform(g, -kPi, kPi)), T(proper(conv) ? (k % 2 ? kPi : 0.0) : (k % 2 ? kPi / 2 : -kPi / 2)),
                           T(lq::test::uniform(g, -kPi, kPi))};
                u = Api<T>::q_from_euler(at, conv);
            }
            T s = scales[k % 5];
            typename Api<T>::Q q = {u.w * s, u.x * s, u.y * s, u.z * s};
            T a[3];
            int lock = -1;
            ASSERT_EQ(Api<T>::q_to_euler(q, conv, a, &lock), LQ_OK);
            ASSERT_TRUE(in_canonical<T>(conv, a)) << a[0] << " " << a[1] << " " << a[2];
            double e = lq::test::rotation_angle_between(lq::test::to_d(u), lq::test::to_d(Api<T>::q_from_euler(a, conv)));
            double bound = lock ? Api<T>::tol + 16 * Api<T>::eps : 16 * Api<T>::eps;
            ASSERT_LE(e, bound);
            // The triple itself, evaluated exactly (in double), against q.
            double ex = lq::test::rotation_angle_between(matrix_of(lq::test::to_d(u)), oracle<T>(conv, a));
            ASSERT_LE(ex, lock ? Api<T>::tol + 16 * Api<T>::eps : 16 * Api<T>::eps);
            if (!lock) {
                worst = std::fmax(worst, e);
                worst_exact = std::fmax(worst_exact, ex);
            }
        }
    }
    std::printf("[ measured ] q->angles %s, random unit q (scaled): %.3g rad for the exact triple, %.3g rad "
                "through from_euler\n",
                Api<T>::name, worst_exact, worst);
}

// The matrix and quaternion paths agree, both ways.
TYPED_TEST(EulerProps, MatrixAndQuaternionPathsAgree)
{
    using T = TypeParam;
    LQ_SEED_TRACE();
    auto g = lq::test::rng(303 + sizeof(T));
    const int n = 1000 * lq::test::iters();
    double worst_from = 0, worst_to = 0;
    for (int c = 0; c < LQ_EULER_COUNT; ++c) {
        lq_euler conv = conv_at(c);
        SCOPED_TRACE(lq_euler_name(conv));
        for (int k = 0; k < n; ++k) {
            T in[3];
            random_angles<T>(g, conv, k, in);
            typename Api<T>::Q q = Api<T>::q_from_euler(in, conv);
            typename Api<T>::M3 m = Api<T>::m3_from_euler(in, conv);
            double ef = lq::test::rotation_angle_between(lq::test::to_d(m), matrix_of(lq::test::to_d(q)));
            ASSERT_LE(ef, 16 * Api<T>::eps);
            worst_from = std::fmax(worst_from, ef);
            T aq[3], am[3];
            int lq_ = -1, lm = -1;
            ASSERT_EQ(Api<T>::q_to_euler(q, conv, aq, &lq_), LQ_OK);
            ASSERT_EQ(Api<T>::m3_to_euler(m, conv, am, &lm), LQ_OK);
            ASSERT_TRUE(in_canonical<T>(conv, am));
            double et = lq::test::rotation_angle_between(lq::test::to_d(Api<T>::q_from_euler(aq, conv)),
                                                         lq::test::to_d(Api<T>::q_from_euler(am, conv)));
            // Either may be locked where the other is not when the middle
            // angle sits at the tolerance; then the lock error applies.
            double bound = (lq_ || lm) ? Api<T>::tol + 32 * Api<T>::eps : 32 * Api<T>::eps;
            ASSERT_LE(et, bound);
            if (!lq_ && !lm)
                worst_to = std::fmax(worst_to, et);
        }
    }
    std::printf("[ measured ] %s: mat3 vs quat from_euler %.3g rad; mat3 vs quat to_euler %.3g rad\n",
                Api<T>::name, worst_from, worst_to);
}

// Dense sweep of the middle angle through both singular values of every
// convention, in steps of tol/8 over ±25 tolerances, random outer angles:
// never NaN, always in range, error bounded as documented.
TYPED_TEST(EulerProps, DenseSweepThroughThePoles)
{
    using T = TypeParam;
    LQ_SEED_TRACE();
    auto g = lq::test::rng(404 + sizeof(T));
    const double tol = Api<T>::tol, h = tol / 8;
    const int outer_draws = 4 * lq::test::iters();
    Worst w;
    for (int c = 0; c < LQ_EULER_COUNT; ++c) {
        lq_euler conv = conv_at(c);
        SCOPED_TRACE(lq_euler_name(conv));
        for (int p = 0; p < 2; ++p) {
            double pole = proper(conv) ? (p ? kPi : 0.0) : (p ? kPi / 2 : -kPi / 2);
            for (int o = 0; o < outer_draws; ++o) {
                T in[3] = {T(lq::test::uniform(g, -kPi, kPi)), 0, T(lq::test::uniform(g, -kPi, kPi))};
                for (int k = -200; k <= 200; ++k) {
                    in[1] = T(pole + k * h);
                    typename Api<T>::Q q = Api<T>::q_from_euler(in, conv);
                    // A few ulps off unit too: the NaN trap of asin-based methods.
                    typename Api<T>::Q qs = {q.w * T(1 + 4 * Api<T>::eps), q.x * T(1 + 4 * Api<T>::eps),
                                             q.y * T(1 + 4 * Api<T>::eps), q.z * T(1 + 4 * Api<T>::eps)};
                    for (const auto &x : {q, qs}) {
                        T a[3];
                        int lock = -1;
                        ASSERT_EQ(Api<T>::q_to_euler(x, conv, a, &lock), LQ_OK);
                        ASSERT_FALSE(std::isnan(a[0]) || std::isnan(a[1]) || std::isnan(a[2]));
                        ASSERT_TRUE(in_canonical<T>(conv, a)) << a[0] << " " << a[1] << " " << a[2];
                        double e = lq::test::rotation_angle_between(lq::test::to_d(q),
                                                                    lq::test::to_d(Api<T>::q_from_euler(a, conv)));
                        double d = pole_distance(conv, double(in[1]));
                        if (lock) {
                            ASSERT_EQ(a[2], T(0));
                            ASSERT_LE(e, d + 16 * Api<T>::eps) << k;
                            w.lock_excess = std::fmax(w.lock_excess, e - d);
                            w.lock_total = std::fmax(w.lock_total, e);
                        } else {
                            ASSERT_LE(e, 16 * Api<T>::eps) << k;
                            w.near = std::fmax(w.near, e);
                        }
                    }
                }
            }
        }
    }
    std::printf("[ measured ] pole sweep %s: outside lock %.3g rad, at lock %.3g rad (%.3g beyond the distance "
                "to the pole)\n",
                Api<T>::name, w.near, w.lock_total, w.lock_excess);
}

// Random slow rotation paths: the closest-to-previous angles never jump by
// more than the Euler-rate bound allows (the rates of the outer angles are
// at most ω / sin(distance to the pole); frames nearer than 0.2 rad to a
// pole are left to the unit tests, which pass exactly through it), and
// every frame is the path's rotation.
TYPED_TEST(EulerProps, ClosestFollowsSlowPaths)
{
    using T = TypeParam;
    LQ_SEED_TRACE();
    auto g = lq::test::rng(505 + sizeof(T));
    const double step = 2e-3;
    const int paths = 2 * lq::test::iters(), frames = 4000;
    double worst_ratio = 0;
    for (int c = 0; c < LQ_EULER_COUNT; ++c) {
        lq_euler conv = conv_at(c);
        SCOPED_TRACE(lq_euler_name(conv));
        for (int p = 0; p < paths; ++p) {
            lq_quatd q = lq::test::random_unit_quatd(g);
            lq_vec3d ax = lq::test::random_vec3d(g);
            lq_quatd dq = {std::cos(step / 2), ax.x * std::sin(step / 2), ax.y * std::sin(step / 2),
                           ax.z * std::sin(step / 2)};
            T prev[3];
            ASSERT_EQ(Api<T>::q_to_euler(lq::test::q_of<T>(q), conv, prev, nullptr), LQ_OK);
            for (int f = 0; f < frames; ++f) {
                q = lq_quatd_normalize(lq_quatd_mul(q, dq));
                typename Api<T>::Q qt = lq::test::q_of<T>(q);
                T a[3];
                ASSERT_EQ(Api<T>::q_to_euler_closest(qt, conv, prev, a, nullptr), LQ_OK);
                double e = lq::test::rotation_angle_between(lq::test::to_d(qt),
                                                            lq::test::to_d(Api<T>::q_from_euler(a, conv)));
                ASSERT_LE(e, Api<T>::tol + 64 * Api<T>::eps * (1 + std::fabs(a[0]) + std::fabs(a[2])));
                double d = std::fmin(pole_distance(conv, double(prev[1])), pole_distance(conv, double(a[1])));
                if (d > 0.2) {
                    double jump = 0;
                    for (int i = 0; i < 3; ++i)
                        jump = std::fmax(jump, std::fabs(double(a[i]) - double(prev[i])));
                    double bound = step * 1.2 / std::sin(d - step) + 64 * Api<T>::eps;
                    ASSERT_LE(jump, bound) << "frame " << f;
                    worst_ratio = std::fmax(worst_ratio, jump / bound);
                }
                for (int i = 0; i < 3; ++i)
                    prev[i] = a[i];
            }
        }
    }
    std::printf("[ measured ] closest on slow paths %s: worst jump %.3g of the rate bound\n", Api<T>::name,
                worst_ratio);
}

// lq_quat?_from_euler computes q_i ⊗ q_j ⊗ q_k with the zero products of
// the two general products left out (euler.inc): the same bits as
// lq_quat?_mul applied to the three axis quaternions, then the canonical
// sign, for every convention, random angles and exact special ones
// (±0, ±π, ±π/2, 2π, tiny, huge).
TYPED_TEST(EulerProps, FromEulerIsTheProductOfAxisQuaternions)
{
    using T = TypeParam;
    using Q = typename Api<T>::Q;
    LQ_SEED_TRACE();
    auto g = lq::test::rng(404 + sizeof(T));
    const T special[] = {T(0), T(-0.0), T(kPi), T(-kPi), T(kPi / 2), T(-kPi / 2), T(2 * kPi), T(1e-30), T(-3), T(1e4)};
    const int n = 3000 * lq::test::iters();
    auto axis_q = [](int axis, T angle) {
        const T h = T(0.5) * angle, s = std::sin(h);
        return Q{std::cos(h), axis == 0 ? s : T(0), axis == 1 ? s : T(0), axis == 2 ? s : T(0)};
    };
    auto canonical = [](Q q) {
        const T f = q.w != 0 ? q.w : q.x != 0 ? q.x : q.y != 0 ? q.y : q.z;
        if (f < 0)
            q = Q{-q.w, -q.x, -q.y, -q.z};
        return Q{q.w + T(0), q.x + T(0), q.y + T(0), q.z + T(0)};
    };
    for (int c = 0; c < LQ_EULER_COUNT; ++c) {
        const lq_euler conv = conv_at(c);
        SCOPED_TRACE(lq_euler_name(conv));
        int ax[3];
        ASSERT_EQ(lq_euler_axes(conv, ax), LQ_OK);
        for (int k = 0; k < n; ++k) {
            T a[3];
            random_angles<T>(g, conv, k, a);
            for (int e = 0; e < 3; ++e)
                if ((k >> e) % 3 == 0)
                    a[e] = special[(static_cast<std::size_t>(k) / 3 + static_cast<std::size_t>(e)) % 10];
            const Q q0 = axis_q(ax[0], a[0]), q1 = axis_q(ax[1], a[1]), q2 = axis_q(ax[2], a[2]);
            const Q want = canonical(lq_euler_is_intrinsic(conv) ? Api<T>::q_mul(Api<T>::q_mul(q0, q1), q2)
                                                                 : Api<T>::q_mul(Api<T>::q_mul(q2, q1), q0));
            const Q got = Api<T>::q_from_euler(a, conv);
            ASSERT_EQ(0, std::memcmp(&got, &want, sizeof got))
                << a[0] << " " << a[1] << " " << a[2] << ": " << got.w << " " << got.x << " " << got.y << " " << got.z
                << " vs " << want.w << " " << want.x << " " << want.y << " " << want.z;
        }
    }
}
