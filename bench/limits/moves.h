/* moves.h — the hardware-limit kernels built at x86 ISA flags: rotate's
 * data movement alone, per ISA (moves_body.inc: n float vectors loaded,
 * transposed into lanes and back, and stored, whole pairs of blocks only,
 * n rounded down to 2 × the lane count), a streamed operation's memory
 * traffic alone (traffic_avx512.c), and the issue rate of 256-bit
 * arithmetic and shuffles (pipes_avx2.c). */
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

/* pipes_avx2.c: `passes` passes of 12 independent 256-bit operations of
 * one kind: 6 vmulps and 6 vaddps; 12 in-lane shuffles; or 4 vmulps, 4
 * vaddps and 4 shuffles. */
enum { LQ_PIPES_ARITH, LQ_PIPES_SHUFFLE, LQ_PIPES_MIXED };
enum { LQ_PIPES_PER_PASS = 12 };
void lq_pipes_avx2(int kind, size_t passes);

#ifdef __cplusplus
}
#endif

#endif
