/*
 * moves_body.inc — the data movement of libquat's packed rotate kernel
 * (kernels.inc, k_rotate) with its arithmetic taken out: two blocks of
 * vectors loaded and transposed into lanes (the shim's ld3), an empty asm
 * statement so the compiler cannot fold the transposes away, and the
 * transposes back and stores (st3). Its time is the floor of that kernel
 * at n = 1000, where the arrays sit in L1: what the loads, shuffles and
 * stores take before any multiplication. Included once per ISA file,
 * after its lane shim, with LQ_MOVES_FN the function's name.
 */
#include <stddef.h>

#define LQ_MOVES_KEEP(v) __asm__ volatile("" : "+v"(v))

void LQ_MOVES_FN(const float *v, float *o, size_t n)
{
    size_t i;
    for (i = 0; i + 2 * LQF_W <= n; i += 2 * LQF_W) {
        lqf_v x, y, z, x2, y2, z2;
        lqf_ld3(v + 3 * i, &x, &y, &z);
        lqf_ld3(v + 3 * (i + LQF_W), &x2, &y2, &z2);
        LQ_MOVES_KEEP(x);
        LQ_MOVES_KEEP(y);
        LQ_MOVES_KEEP(z);
        LQ_MOVES_KEEP(x2);
        LQ_MOVES_KEEP(y2);
        LQ_MOVES_KEEP(z2);
        lqf_st3(o + 3 * i, x, y, z);
        lqf_st3(o + 3 * (i + LQF_W), x2, y2, z2);
    }
}
