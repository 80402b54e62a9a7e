/* peer_plainc.c — the plain C loop peer in float and double; the body is
 * peer_plainc.inc, compiled once per precision. */
#include <math.h>

#include "peer_api.h"

#define T float
#define SFX(name) plainc_##name##_f
#define TABLE lq_peer_f
#define SQRT sqrtf
#define SIN sinf
#define COS cosf
#define ACOS acosf
#define ASIN asinf
#define ATAN2 atan2f
#include "peer_plainc.inc"
#undef T
#undef SFX
#undef TABLE
#undef SQRT
#undef SIN
#undef COS
#undef ACOS
#undef ASIN
#undef ATAN2

#define T double
#define SFX(name) plainc_##name##_d
#define TABLE lq_peer_d
#define SQRT sqrt
#define SIN sin
#define COS cos
#define ACOS acos
#define ASIN asin
#define ATAN2 atan2
#include "peer_plainc.inc"

LQ_PEER_API const lq_peer_f *LQ_PEER_ENTRY(plainc, f)(void)
{
    return &plainc_table_f;
}

LQ_PEER_API const lq_peer_d *LQ_PEER_ENTRY(plainc, d)(void)
{
    return &plainc_table_d;
}
