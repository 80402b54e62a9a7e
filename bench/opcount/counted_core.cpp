// counted_core.cpp — libquat's scalar core bodies (libquat/src/core/
// quat_ops.inc, convert.inc, transform.inc), compiled as they are, with
// the real type bound to the counting type Real.
//
// libquat compiles each body once per precision against the macros of
// real.h (R, Q, V3, M3, M4, QF(name), ...). This file defines the same
// macros (the shim below, in place of real.h) and includes the bodies
// unchanged, so the operations counted are the ones the library executes.
// The shim needs only three things real.h does not do:
//   - LOCAL(name) is one suffix for the three bodies, which share the
//     file-static helpers of helpers.inc (guarded once per precision, as
//     in libquat's own single unit, src/scalar_unit.c);
//   - a few functions are called before their definition or across
//     bodies (libquat declares them in its public headers), so they are
//     declared before the bodies;
//   - R_IS_FLOAT is 0: Real carries a double, and the float-only branch
//     (angular_distance in double) would call the uncounted library.
#include <libquat/status.h>

#include <cfloat>
#include <cmath>
#include <cstddef>

#include "counted_core.h"

// Defined in libquat (src/core/eigen_sym4.c), used by the orthonormalising
// matrix → quaternion conversion of convert.inc; not counted (it works in
// double) and not called by the tables.
extern "C" double lq_internal_sym4_max_eigen(const double a[4][4], double vec[4], int *converged);

namespace lqcount {

Tally g_tally;

#define R Real
#define Q CQuat
#define V3 CVec3
#define M3 CMat3
#define M4 CMat4
#define QF(name) cq_quat_##name
#define V3F(name) cq_vec3_##name
#define M3F(name) cq_mat3_##name
#define M4F(name) cq_mat4_##name
#define RC(x) (x)
#define RSQRT r_sqrt
#define RSIN r_sin
#define RCOS r_cos
#define RATAN2 r_atan2
#define RFABS r_fabs
#define REXP r_exp
#define RLOG r_log
#define RHYPOT r_hypot
#define RCOPYSIGN r_copysign
#define RFMAX r_fmax
#define RFLOOR r_floor
#define R_EPS DBL_EPSILON
#define R_MIN_NORMAL DBL_MIN
#define R_MAX DBL_MAX
#define R_IS_FLOAT 0
#define R_PI RC(3.14159265358979323846264338327950288)

// Calls to functions defined later or in another body, declared as
// libquat's public headers declare them.
Q QF(make)(R w, R x, R y, R z);
Q QF(neg)(Q q);
R QF(norm)(Q q);
Q QF(normalize)(Q q);
M3 M3F(identity)(void);
R M3F(det)(M3 m);
M3 M4F(get_mat3)(M4 m);

#define LOCAL(name) name##_counted
#include "quat_ops.inc"
#include "convert.inc"
#include "transform.inc"
#undef LOCAL

} // namespace lqcount
