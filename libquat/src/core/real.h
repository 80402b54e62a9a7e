/*
 * real.h — precision macros for the scalar core.
 *
 * Each core module is written once, in a body file (*.inc), against the
 * names below, and compiled twice: the module's .c file includes the body
 * after `#define LQ_PRECISION_FLOAT` + this header, then again after
 * `#define LQ_PRECISION_DOUBLE` + this header. The header undefines the
 * previous set each time it is included, so the two passes do not leak.
 *
 *   R            the real type (float / double)
 *   Q, V3, M3, M4  lq_quatf / lq_quatd etc.
 *   QF(name)     lq_quatf_name / lq_quatd_name
 *   V3F, M3F, M4F  likewise for lq_vec3?, lq_mat3?, lq_mat4?
 *   LOCAL(name)  name_f / name_d, for file-static helpers
 *   RSQRT, RSIN, RCOS, RATAN2, RFABS, REXP, RLOG, RHYPOT, RCOPYSIGN, RFMAX
 *   R_EPS, R_MIN_NORMAL, R_PI, R_MAX  constants of the type
 *   RC(x)        a literal of the type (1.5 → 1.5f / 1.5)
 */
#undef R
#undef Q
#undef V3
#undef M3
#undef M4
#undef QF
#undef V3F
#undef M3F
#undef M4F
#undef LOCAL
#undef RC
#undef RSQRT
#undef RSIN
#undef RCOS
#undef RATAN2
#undef RFABS
#undef REXP
#undef RLOG
#undef RHYPOT
#undef RCOPYSIGN
#undef RFMAX
#undef RFLOOR
#undef R_EPS
#undef R_MIN_NORMAL
#undef R_MAX
#undef R_PI
#undef R_IS_FLOAT

#include <float.h>
#include <math.h>

#if defined(LQ_PRECISION_FLOAT) && !defined(LQ_PRECISION_DOUBLE)
#  define R float
#  define Q lq_quatf
#  define V3 lq_vec3f
#  define M3 lq_mat3f
#  define M4 lq_mat4f
#  define QF(name) lq_quatf_##name
#  define V3F(name) lq_vec3f_##name
#  define M3F(name) lq_mat3f_##name
#  define M4F(name) lq_mat4f_##name
#  define LOCAL(name) name##_f
#  define RC(x) x##f
#  define RSQRT sqrtf
#  define RSIN sinf
#  define RCOS cosf
#  define RATAN2 atan2f
#  define RFABS fabsf
#  define REXP expf
#  define RLOG logf
#  define RHYPOT hypotf
#  define RCOPYSIGN copysignf
#  define RFMAX(a, b) LOCAL(fmax)(a, b) /* helpers.inc */
#  define RFLOOR floorf
#  define R_EPS FLT_EPSILON
#  define R_MIN_NORMAL FLT_MIN
#  define R_MAX FLT_MAX
#  define R_IS_FLOAT 1
#elif defined(LQ_PRECISION_DOUBLE) && !defined(LQ_PRECISION_FLOAT)
#  define R double
#  define Q lq_quatd
#  define V3 lq_vec3d
#  define M3 lq_mat3d
#  define M4 lq_mat4d
#  define QF(name) lq_quatd_##name
#  define V3F(name) lq_vec3d_##name
#  define M3F(name) lq_mat3d_##name
#  define M4F(name) lq_mat4d_##name
#  define LOCAL(name) name##_d
#  define RC(x) x
#  define RSQRT sqrt
#  define RSIN sin
#  define RCOS cos
#  define RATAN2 atan2
#  define RFABS fabs
#  define REXP exp
#  define RLOG log
#  define RHYPOT hypot
#  define RCOPYSIGN copysign
#  define RFMAX(a, b) LOCAL(fmax)(a, b) /* helpers.inc */
#  define RFLOOR floor
#  define R_EPS DBL_EPSILON
#  define R_MIN_NORMAL DBL_MIN
#  define R_MAX DBL_MAX
#  define R_IS_FLOAT 0
#else
#  error "define exactly one of LQ_PRECISION_FLOAT / LQ_PRECISION_DOUBLE before real.h"
#endif

#define R_PI RC(3.14159265358979323846264338327950288)
