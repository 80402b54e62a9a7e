/* pipes_avx2.c — how many 256-bit operations the core issues per unit of
 * time, of the kinds libquat's AVX2 kernels are made of: multiplications
 * and additions (vmulps, vaddps) and in-lane shuffles (vshufps,
 * vunpcklps). Each pass is 12 independent operations that read two
 * registers nothing writes, so no operation waits for another and the
 * time is the issue rate alone. If shuffles had execution units of their
 * own, the mixed pass (8 arithmetic, 4 shuffles) would take the time of
 * its 8 arithmetic operations; where they share the arithmetic's units
 * (as on Zen 5), it takes that of all 12, and a kernel's floor is its
 * arithmetic plus its transposes' shuffles over that rate. */
#include "moves.h"

#if !defined(__AVX2__)
#  error "pipes_avx2.c must be compiled with -mavx2 (bench/CMakeLists.txt)"
#endif

#define LQ_PIPES_CLOBBERS \
    "xmm0", "xmm1", "xmm2", "xmm3", "xmm4", "xmm5", "xmm6", "xmm7", "xmm8", "xmm9", "xmm10", "xmm11"

static void pass_arith(size_t passes)
{
    size_t i;
    for (i = 0; i < passes; ++i)
        __asm__ volatile("vmulps %%ymm14, %%ymm15, %%ymm0\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm1\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm2\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm3\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm4\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm5\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm6\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm7\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm8\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm9\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm10\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm11\n\t" ::
                             : LQ_PIPES_CLOBBERS);
}

static void pass_shuffle(size_t passes)
{
    size_t i;
    for (i = 0; i < passes; ++i)
        __asm__ volatile("vshufps $0x4e, %%ymm14, %%ymm15, %%ymm0\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm1\n\t"
                         "vshufps $0x4e, %%ymm14, %%ymm15, %%ymm2\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm3\n\t"
                         "vshufps $0x4e, %%ymm14, %%ymm15, %%ymm4\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm5\n\t"
                         "vshufps $0x4e, %%ymm14, %%ymm15, %%ymm6\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm7\n\t"
                         "vshufps $0x4e, %%ymm14, %%ymm15, %%ymm8\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm9\n\t"
                         "vshufps $0x4e, %%ymm14, %%ymm15, %%ymm10\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm11\n\t" ::
                             : LQ_PIPES_CLOBBERS);
}

static void pass_mixed(size_t passes)
{
    size_t i;
    for (i = 0; i < passes; ++i)
        __asm__ volatile("vmulps %%ymm14, %%ymm15, %%ymm0\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm1\n\t"
                         "vshufps $0x4e, %%ymm14, %%ymm15, %%ymm2\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm3\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm4\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm5\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm6\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm7\n\t"
                         "vshufps $0x4e, %%ymm14, %%ymm15, %%ymm8\n\t"
                         "vmulps %%ymm14, %%ymm15, %%ymm9\n\t"
                         "vaddps %%ymm14, %%ymm15, %%ymm10\n\t"
                         "vunpcklps %%ymm14, %%ymm15, %%ymm11\n\t" ::
                             : LQ_PIPES_CLOBBERS);
}

void lq_pipes_avx2(int kind, size_t passes)
{
    if (kind == LQ_PIPES_ARITH)
        pass_arith(passes);
    else if (kind == LQ_PIPES_SHUFFLE)
        pass_shuffle(passes);
    else
        pass_mixed(passes);
}
