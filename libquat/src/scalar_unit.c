/*
 * scalar_unit.c — the scalar core (core/) and the loops over it
 * (isa/scalar_loops.c), compiled as one translation unit.
 *
 * Why one unit: the modules call each other's small functions per element
 * — slerp calls lq_quat?_add, _sub, _dot and _norm, Euler conversion calls
 * lq_quat?_mul, every scalar kernel calls a core function — and a call is
 * inlined only within one unit. Across units each call also passes and
 * returns its quaternion by value in two halves, which costs more than
 * the arithmetic. The modules stay separate files; this one is what the
 * build compiles (libquat/CMakeLists.txt), and the order below is only
 * that of the headers' topics: each module declares what it uses through
 * the public headers, and helpers.inc is guarded once per precision.
 *
 * The unit is compiled without the straight-line (SLP) vectoriser: it
 * packs the four components of a quaternion into one vector register,
 * and unpacking them again for a call or a scalar step goes through the
 * stack, where the load of a vector from narrower stores waits for them
 * to retire. Scalar code is faster here (slerp by half, measured).
 */
#include "core/status.c"
#include "core/version.c"
#include "core/quat_ops.c"
#include "core/convert.c"
#include "core/transform.c"
#include "core/euler.c"
#include "core/euler_names.c"
#include "core/interp.c"
#include "core/decompose.c"
#include "core/eigen_sym4.c"
#include "isa/scalar_loops.c"
