/* traffic_avx512.c — the memory traffic of a streamed operation alone
 * (traffic.cpp): k input arrays of sizes[j] floats per element read, an
 * output of so floats per element written with whole-line streaming
 * stores, as libquat's AVX-512 kernels write large outputs (partial-line
 * streaming stores, 16 or 32 bytes, measured slower on the machine the
 * table was made on). Blocks of 16 elements: whole 64-byte lines of every
 * array, which must be 64-byte aligned; n a multiple of 16. */
#include "moves.h"

#include <immintrin.h>

void lq_traffic_avx512(int k, const float *const *in, const int *sizes, float *o, int so, size_t n)
{
    size_t i;
    int j, m;
    for (i = 0; i < n; i += 16) {
        __m512 acc = _mm512_setzero_ps();
        float *q = o + (size_t)so * i;
        for (j = 0; j < k; ++j) {
            const float *p = in[j] + (size_t)sizes[j] * i;
            for (m = 0; m < sizes[j]; ++m)
                acc = _mm512_add_ps(acc, _mm512_load_ps(p + 16 * m));
        }
        for (m = 0; m < so; ++m)
            _mm512_stream_ps(q + 16 * m, acc);
    }
    _mm_sfence();
}
