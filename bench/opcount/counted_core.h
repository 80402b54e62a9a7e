// counted_core.h — libquat's scalar core compiled over the counting type
// (counted_core.cpp): the functions the operation-count tables call.
// Types mirror libquat's (w, x, y, z; row-major) with Real components.
#ifndef LQ_BENCH_COUNTED_CORE_H
#define LQ_BENCH_COUNTED_CORE_H

#include "counted_real.h"

namespace lqcount {

struct CQuat { Real w, x, y, z; };
struct CVec3 { Real x, y, z; };
struct CMat3 { Real m[3][3]; };
struct CMat4 { Real m[4][4]; };

// Names as in libquat with lq_quatd_ → cq_quat_ and so on (see the shim
// in counted_core.cpp).
CQuat cq_quat_make(Real w, Real x, Real y, Real z);
CQuat cq_quat_mul(CQuat a, CQuat b);
CVec3 cq_quat_rotate(CQuat q, CVec3 v);
CVec3 cq_quat_rotate_sandwich(CQuat q, CVec3 v);
CMat3 cq_quat_to_mat3(CQuat q);
CMat3 cq_mat3_mul(CMat3 a, CMat3 b);
CVec3 cq_mat3_mul_vec3(CMat3 m, CVec3 v);

} // namespace lqcount

#endif
