/*
 * batch_internal.h — declarations shared by the batch entry points, the
 * dispatcher and CPU detection (internal, not exported).
 */
#ifndef LIBQUAT_BATCH_INTERNAL_H
#define LIBQUAT_BATCH_INTERNAL_H

#include <stddef.h>

#include "kernels.h"

/* The active kernel table, resolved on first use (dispatch.c). */
const lq_kernels *lq_dispatch_table(void);

/* x86: bit (1u << isa) for SSE2, AVX2 (+FMA) and AVX-512 (F, VL, DQ, BW)
 * when the CPU has the instructions and the OS saves the registers they
 * use (cpu_x86.c). 0 on other architectures. */
unsigned lq_cpu_x86_isa_mask(void);

#endif /* LIBQUAT_BATCH_INTERNAL_H */
