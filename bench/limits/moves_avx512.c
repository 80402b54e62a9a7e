/* moves_avx512.c — rotate's data movement in the AVX512 lane shim (moves_body.inc). */
#include "moves.h"

#include "lanes_avx512.h"

#define LQ_MOVES_FN lq_moves_rotate_avx512
#include "moves_body.inc"
