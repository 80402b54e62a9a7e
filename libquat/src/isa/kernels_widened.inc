/*
 * kernels_widened.inc — float kernels that run their double kernel: the
 * float scalar function computes in double to keep its accuracy, so the
 * batch kernel widens its inputs to double, runs this ISA's double SIMD
 * kernel on them and rounds the results to float. Included by
 * simd_table.inc, after both precision passes of kernels.inc (so the
 * static double kernels exist), in every table.
 *
 * angular_distance: lq_quatf_angular_distance converts to double and
 * calls lq_quatd_angular_distance; the double kernel is within 4ε_d·out of
 * that (batch.h), so the float results equal the scalar function's or are
 * one float ulp from it, where the double value lies that close to a
 * rounding boundary.
 */
/* Elements per widened chunk: 5 KiB of doubles on the stack. */
#define LQ_WIDEN_CHUNK 128

static void k_angular_distance_f(const float *a, size_t as, const float *b, size_t bs, float *o, size_t n)
{
    double wa[4 * LQ_WIDEN_CHUNK], wb[4 * LQ_WIDEN_CHUNK], wo[LQ_WIDEN_CHUNK];
    size_t i = 0;
    while (i < n) {
        const size_t m = n - i < LQ_WIDEN_CHUNK ? n - i : LQ_WIDEN_CHUNK;
        size_t j, c;
        for (j = 0; j < m; ++j)
            for (c = 0; c < 4; ++c) {
                wa[4 * j + c] = (double)a[(i + j) * as + c];
                wb[4 * j + c] = (double)b[(i + j) * bs + c];
            }
        k_angular_distance_d(wa, 4, wb, 4, wo, m);
        for (j = 0; j < m; ++j)
            o[i + j] = (float)wo[j];
        i += m;
    }
}

#undef LQ_WIDEN_CHUNK

