/* batch_api.c — the batch entry points (batch.h) in float and double; the
 * body is batch_api.inc, compiled once per precision. */
#include <stdint.h>

#include "libquat/libquat.h"

#include "batch_internal.h"
#include "validate.inc"

#define LQ_PRECISION_FLOAT
#include "real.h"
#include "prec_bind.h"
#include "batch_api.inc"
#undef LQ_PRECISION_FLOAT

#define LQ_PRECISION_DOUBLE
#include "real.h"
#include "prec_bind.h"
#include "batch_api.inc"
#undef LQ_PRECISION_DOUBLE
