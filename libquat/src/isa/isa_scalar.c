/* isa_scalar.c — the scalar table. scalar_kernels.inc holds the loops
 * over the scalar core (lq_ks_*: the fallback entry of every SIMD table
 * for the ops it has no kernel for); the ops kernels.inc has a kernel for
 * run it over the width-1 lane shim, so their per-element body is inlined
 * rather than a call into the core per element. Bit-identical to the core
 * either way. Always compiled. */
#include "libquat/libquat.h"

#include "kernels.h"
#include "lanes_scalar.h"

/* Only the kernels that are bit-identical to the core (kernels.inc). */
#define LQ_KERNELS_EXACT_ONLY

#define LQ_PRECISION_FLOAT
#include "real.h"
#include "prec_bind.h"
#include "scalar_kernels.inc"
#include "lanes_bind.h"
#include "kernels.inc"
#undef LQ_PRECISION_FLOAT

#define LQ_PRECISION_DOUBLE
#include "real.h"
#include "prec_bind.h"
#include "scalar_kernels.inc"
#include "lanes_bind.h"
#include "kernels.inc"
#undef LQ_PRECISION_DOUBLE

#define LQ_TABLE_NAME lq_kernels_scalar
#define LQ_TABLE_ISA LQ_ISA_SCALAR
#include "simd_table.inc"
