/* moves_sse2.c — rotate's data movement in the SSE2 lane shim (moves_body.inc). */
#include "moves.h"

#include "lanes_sse2.h"

#define LQ_MOVES_FN lq_moves_rotate_sse2
#include "moves_body.inc"
