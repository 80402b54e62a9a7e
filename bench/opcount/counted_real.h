// counted_real.h — a number type that counts the arithmetic done with it.
//
// Real wraps a double and increments a counter on every +, −, ×, ÷, √,
// comparison and library call it takes part in. Negation is a sign flip
// and is not counted (as in the paper's tables); fabs, copysign and
// floor are counted apart ("other"), as are sin, cos, atan2, exp, log and
// hypot ("transcendental"). The value is computed in double with the
// operations in the order written, so a body compiled over Real returns
// bit for bit what the same body compiled over double returns (built
// with -ffp-contract=off, as the library is).
#ifndef LQ_BENCH_COUNTED_REAL_H
#define LQ_BENCH_COUNTED_REAL_H

#include <cmath>

namespace lqcount {

struct Tally {
    unsigned long long add = 0, mul = 0, div = 0, sqrt = 0, cmp = 0, transcendental = 0, other = 0;
};

// The counters every Real operation adds to (one thread).
extern Tally g_tally;

struct Real {
    double v;
    Real() = default; // uninitialised, like a C local
    Real(double x) : v(x) {} // literals and casts: (R)NAN, RC(1.0)
    explicit operator double() const { return v; }
};

inline Real operator+(Real a, Real b) { ++g_tally.add; return Real(a.v + b.v); }
inline Real operator-(Real a, Real b) { ++g_tally.add; return Real(a.v - b.v); }
inline Real operator*(Real a, Real b) { ++g_tally.mul; return Real(a.v * b.v); }
inline Real operator/(Real a, Real b) { ++g_tally.div; return Real(a.v / b.v); }
inline Real operator-(Real a) { return Real(-a.v); }
inline Real &operator+=(Real &a, Real b) { return a = a + b; }
inline Real &operator-=(Real &a, Real b) { return a = a - b; }
inline Real &operator*=(Real &a, Real b) { return a = a * b; }
inline Real &operator/=(Real &a, Real b) { return a = a / b; }

inline bool operator<(Real a, Real b) { ++g_tally.cmp; return a.v < b.v; }
inline bool operator>(Real a, Real b) { ++g_tally.cmp; return a.v > b.v; }
inline bool operator<=(Real a, Real b) { ++g_tally.cmp; return a.v <= b.v; }
inline bool operator>=(Real a, Real b) { ++g_tally.cmp; return a.v >= b.v; }
inline bool operator==(Real a, Real b) { ++g_tally.cmp; return a.v == b.v; }
inline bool operator!=(Real a, Real b) { ++g_tally.cmp; return a.v != b.v; }

inline Real r_sqrt(Real a) { ++g_tally.sqrt; return Real(std::sqrt(a.v)); }
inline Real r_sin(Real a) { ++g_tally.transcendental; return Real(std::sin(a.v)); }
inline Real r_cos(Real a) { ++g_tally.transcendental; return Real(std::cos(a.v)); }
inline Real r_atan2(Real a, Real b) { ++g_tally.transcendental; return Real(std::atan2(a.v, b.v)); }
inline Real r_exp(Real a) { ++g_tally.transcendental; return Real(std::exp(a.v)); }
inline Real r_log(Real a) { ++g_tally.transcendental; return Real(std::log(a.v)); }
inline Real r_hypot(Real a, Real b) { ++g_tally.transcendental; return Real(std::hypot(a.v, b.v)); }
inline Real r_fabs(Real a) { ++g_tally.other; return Real(std::fabs(a.v)); }
inline Real r_copysign(Real a, Real b) { ++g_tally.other; return Real(std::copysign(a.v, b.v)); }
inline Real r_floor(Real a) { ++g_tally.other; return Real(std::floor(a.v)); }
// fmax is a comparison (and NaN handling): counted as one.
inline Real r_fmax(Real a, Real b) { ++g_tally.cmp; return Real(std::fmax(a.v, b.v)); }

} // namespace lqcount

#endif
