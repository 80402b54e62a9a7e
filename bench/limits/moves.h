/* moves.h — the hardware-limit kernels built at x86 ISA flags: rotate's
 * data movement alone, per ISA (moves_body.inc: n float vectors loaded,
 * transposed into lanes and back, and stored, whole pairs of blocks only,
 * n rounded down to 2 × the lane count), and a streamed operation's
 * memory traffic alone (traffic_avx512.c). */
#ifndef LQ_BENCH_MOVES_H
#define LQ_BENCH_MOVES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

void lq_moves_rotate_sse2(const float *v, float *o, size_t n);
void lq_moves_rotate_avx2(const float *v, float *o, size_t n);
void lq_moves_rotate_avx512(const float *v, float *o, size_t n);

/* traffic_avx512.c: k input arrays (sizes[j] floats per element) read,
 * so floats per element streamed to o; 64-byte aligned arrays, n a
 * multiple of 16. */
void lq_traffic_avx512(int k, const float *const *in, const int *sizes, float *o, int so, size_t n);

#ifdef __cplusplus
}
#endif

#endif
