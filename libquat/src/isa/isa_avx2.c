/* isa_avx2.c — the AVX2 kernel table: kernels.inc over lanes_avx2.h.
 * Compiled with -mavx2 -mfma for this file only
 * (libquat/CMakeLists.txt); nothing here runs unless the dispatcher has
 * checked that the CPU and OS support AVX2 and FMA. */
#include "isa_config.h"

#if LQ_HAVE_AVX2

#if !(defined(__AVX2__) && defined(__FMA__))
#  error "isa_avx2.c must be compiled with the AVX2 flags (see libquat/CMakeLists.txt)"
#endif

#include "libquat/libquat.h"

#include "kernels.h"
#include "lanes_avx2.h"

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

#define LQ_TABLE_NAME lq_kernels_avx2
#define LQ_TABLE_ISA LQ_ISA_AVX2
#define LQ_TABLE_CLEAR_UPPER
#include "simd_table.inc"

#else
/* AVX2 is not part of this build; ISO C wants a declaration in every file. */
typedef int lq_isa_avx2_absent_;
#endif
