/* isa_avx512.c — the AVX-512 kernel table: kernels.inc over lanes_avx512.h.
 * Compiled with -mavx512f -mavx512vl -mavx512dq -mavx512bw -mfma for this file only
 * (libquat/CMakeLists.txt); nothing here runs unless the dispatcher has
 * checked that the CPU and OS support AVX-512 (F, VL, DQ, BW). */
#include "isa_config.h"

#if LQ_HAVE_AVX512

#if !(defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__AVX512BW__))
#  error "isa_avx512.c must be compiled with the AVX-512 flags (see libquat/CMakeLists.txt)"
#endif

#include "libquat/libquat.h"

#include "kernels.h"
#include "lanes_avx512.h"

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

#define LQ_TABLE_NAME lq_kernels_avx512
#define LQ_TABLE_ISA LQ_ISA_AVX512
#define LQ_TABLE_CLEAR_UPPER
#include "simd_table.inc"

#else
/* AVX-512 is not part of this build; ISO C wants a declaration in every file. */
typedef int lq_isa_avx512_absent_;
#endif
