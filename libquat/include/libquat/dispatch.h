/*
 * libquat/dispatch.h — which instruction set the batch functions use.
 *
 * Only the batch functions (batch.h) dispatch; every single-element
 * function is plain C and gives the same result on every CPU.
 *
 * The active ISA is resolved once, on the first batch call or the first
 * call of a function below: the environment variable LIBQUAT_ISA
 * ("scalar", "sse2", "avx2", "avx512", "neon") selects an ISA when it is
 * set to one that lq_isa_supported() contains; an unknown name, or an ISA
 * that is not supported, selects scalar (nothing is printed, nothing
 * aborts). Without LIBQUAT_ISA, or with it set to the empty string, the
 * best supported ISA is used (avx512, avx2, neon, sse2, scalar in that
 * order). The names are exact and lower case.
 * lq_isa_force changes the choice later. Resolving and forcing are
 * thread-safe (an atomic pointer to the kernel table); a batch call reads
 * the table once, so a force that races with a call affects only later
 * calls.
 *
 * Built with LIBQUAT_DISPATCH=OFF (embedded use) the library does not
 * query the CPU: an ISA is compiled in, and supported, only when the
 * compiler flags of the whole build already enable it (e.g. -mavx2 -mfma
 * for AVX2), and the best of those is the default.
 */
#ifndef LIBQUAT_DISPATCH_H
#define LIBQUAT_DISPATCH_H

#include "libquat/export.h"
#include "libquat/status.h"

LQ_BEGIN_DECLS

/* Instruction sets. Values are stable ABI (bit positions of the mask). */
typedef enum lq_isa {
    LQ_ISA_SCALAR = 0, /* plain C, one element at a time: always there */
    LQ_ISA_SSE2 = 1,   /* x86 SSE2, 4 float / 2 double lanes */
    LQ_ISA_AVX2 = 2,   /* x86 AVX2 + FMA, 8 float / 4 double lanes */
    LQ_ISA_AVX512 = 3, /* x86 AVX-512 F+VL+DQ+BW, 16 float / 8 double lanes */
    LQ_ISA_NEON = 4    /* AArch64 Advanced SIMD, 4 float / 2 double lanes */
} lq_isa;

#define LQ_ISA_COUNT 5

/* The ISA the batch functions use now (resolving it on first use). */
LQ_API lq_isa lq_isa_active(void);

/* Bit mask, bit (1u << isa) set for every ISA that is compiled into this
 * build AND usable on this CPU and OS (for AVX2/AVX-512: CPUID feature
 * bits and the OS enabling the YMM/ZMM register state, checked with
 * XGETBV). Bit 0 (scalar) is always set. */
LQ_API unsigned lq_isa_supported(void);

/* Make `isa` the active ISA for all later batch calls in the process.
 * Returns LQ_OK, or LQ_ERR_UNSUPPORTED (and changes nothing) when isa is
 * not in lq_isa_supported() or is not an lq_isa value. */
LQ_API lq_status lq_isa_force(lq_isa isa);

/* "scalar", "sse2", "avx2", "avx512", "neon"; "unknown" for a value that
 * is not an lq_isa. Never NULL. */
LQ_API const char *lq_isa_name(lq_isa isa);

/* The ISA named `name` (exactly one of the names above, lower case).
 * Returns LQ_OK, LQ_ERR_NULL_POINTER (name or out NULL) or
 * LQ_ERR_BAD_ARGUMENT for any other string (*out untouched). Parsing
 * does not check that the ISA is supported. */
LQ_API lq_status lq_isa_parse(const char *name, lq_isa *out);

LQ_END_DECLS

#endif /* LIBQUAT_DISPATCH_H */
