/* moves.h — rotate's data movement alone, per x86 ISA (moves_body.inc):
 * n float vectors loaded, transposed into lanes and back, and stored,
 * whole pairs of blocks only (n rounded down to 2 × the lane count). */
#ifndef LQ_BENCH_MOVES_H
#define LQ_BENCH_MOVES_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

void lq_moves_rotate_sse2(const float *v, float *o, size_t n);
void lq_moves_rotate_avx2(const float *v, float *o, size_t n);
void lq_moves_rotate_avx512(const float *v, float *o, size_t n);

#ifdef __cplusplus
}
#endif

#endif
