/* isa_scalar.c — the scalar table: kernels.inc over the width-1 lane
 * shim, so every op's per-element body is inlined plain C, with the same
 * results as the SIMD ISAs without fused multiply-add (bit-identical to
 * the core for the exact kernels, within batch.h's bounds for the
 * polynomial ones). from_euler alone keeps the core's operations, in a
 * loop specialised per convention (lq_ks_*, scalar_loops.c): at width 1
 * libm's sin and cos and the core's product along the sequence's axes
 * are faster than its general kernel (13.7 against 24.6 ns per element
 * at n = 1000, measured).
 * Always compiled. */
#include "libquat/libquat.h"

#include "kernels.h"
#include "lanes_scalar.h"

/* from_euler is the core's loop (above; simd_table.inc). */
#define LQ_KERNELS_FROM_EULER_CORE

#define LQ_PRECISION_FLOAT
#include "real.h"
#include "prec_bind.h"
#include "lanes_bind.h"
#include "kernels.inc"
#undef LQ_PRECISION_FLOAT

#define LQ_PRECISION_DOUBLE
#include "real.h"
#include "prec_bind.h"
#include "lanes_bind.h"
#include "kernels.inc"
#undef LQ_PRECISION_DOUBLE

#define LQ_TABLE_NAME lq_kernels_scalar
#define LQ_TABLE_ISA LQ_ISA_SCALAR
#include "simd_table.inc"
