/* isa_scalar.c — the scalar table. The ops kernels.inc has an exact kernel
 * for run it over the width-1 lane shim, so their per-element body is
 * inlined; the others are the loops over the scalar core (lq_ks_*,
 * scalar_loops.c). Bit-identical to the core either way. Always compiled. */
#include "libquat/libquat.h"

#include "kernels.h"
#include "lanes_scalar.h"

/* Only the kernels that are bit-identical to the core (kernels.inc). */
#define LQ_KERNELS_EXACT_ONLY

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
