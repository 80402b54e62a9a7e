/* moves_avx2.c — rotate's data movement in the AVX2 lane shim (moves_body.inc). */
#include "moves.h"

#include "lanes_avx2.h"

#define LQ_MOVES_FN lq_moves_rotate_avx2
#include "moves_body.inc"
