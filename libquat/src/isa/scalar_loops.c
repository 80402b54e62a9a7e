/* scalar_loops.c — the loops over the scalar core (scalar_kernels.inc,
 * lq_ks_*): what the kernels of every table hand to the core in whole
 * blocks, and the scalar table's from_euler (isa_scalar.c). Compiled
 * in one unit with the core (libquat/CMakeLists.txt), so that the core's
 * functions inline into the loops instead of being called per element. */
#include "libquat/libquat.h"

#include "kernels.h"

#define LQ_PRECISION_FLOAT
#include "real.h"
#include "prec_bind.h"
#include "scalar_kernels.inc"
#undef LQ_PRECISION_FLOAT

#define LQ_PRECISION_DOUBLE
#include "real.h"
#include "prec_bind.h"
#include "scalar_kernels.inc"
#undef LQ_PRECISION_DOUBLE
