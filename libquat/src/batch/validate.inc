/* validate.inc — argument checks shared by every batch entry point: stride
 * resolution and the overlap test between an output and another array.
 * Included once by batch_api.c, so the checks inline into the entry
 * points (as calls they took a third of a 16-element rotate). */
#include <stdint.h>

#include "libquat/status.h"

/* One array argument of a batch call, in bytes, for the overlap test:
 * n elements of `elem` bytes, `stride` bytes apart. */
typedef struct lq_array_ {
    const void *p;
    size_t elem;
    size_t stride;
    size_t n;
} lq_array_;

/* Resolves *stride (0 → count numbers) and checks it: LQ_ERR_BAD_ARGUMENT
 * when it is smaller than the element or the span (n − 1)·stride + count
 * numbers of real_size bytes overflows size_t; else LQ_OK. */
static lq_status lq_check_stride(size_t *stride, size_t count, size_t n, size_t real_size)
{
    size_t s = *stride == 0 ? count : *stride;
    if (s < count)
        return LQ_ERR_BAD_ARGUMENT;
    /* The span (n − 1)·s + count numbers, in bytes, must be representable. */
    if (n > 1 && (n - 1) > (SIZE_MAX / real_size - count) / s)
        return LQ_ERR_BAD_ARGUMENT;
    *stride = s;
    return LQ_OK;
}

/* Two arrays of n elements with the same element size E and stride S
 * (bytes) share a byte iff some difference D + k·S between an element of
 * one and an element of the other (|k| <= n − 1, D >= 0 the distance of
 * the base addresses) is shorter than E. With q = D / S and r = D mod S
 * only the two candidates nearest zero, r (k = −q) and S − r
 * (k = −q − 1), need checking. */
static int lq_same_layout_conflict_(uintptr_t d, size_t e, size_t s, size_t n)
{
    uintptr_t q = d / s, r = d % s;
    if (r < e && q <= n - 1)
        return 1;
    if (r != 0 && s - r < e && q + 1 <= n - 1)
        return 1;
    return 0;
}

static uintptr_t lq_span_(lq_array_ a)
{
    return (uintptr_t)((a.n - 1) * a.stride + a.elem);
}

/* 1 when `out` and `in` share a byte, else 0. Exact in-place use (same
 * address, element size, stride and count) is no conflict when
 * allow_exact is 1. */
static int lq_arrays_conflict(lq_array_ out, lq_array_ in, int allow_exact)
{
    uintptr_t a = (uintptr_t)out.p, b = (uintptr_t)in.p;
    if (out.n == 0 || in.n == 0)
        return 0;
    /* Disjoint byte ranges: no conflict whatever the layouts. */
    if (a + lq_span_(out) <= b || b + lq_span_(in) <= a)
        return 0;
    if (out.elem == in.elem && out.stride == in.stride && out.n == in.n) {
        if (a == b)
            return !allow_exact;
        return lq_same_layout_conflict_(a > b ? a - b : b - a, out.elem, out.stride, out.n);
    }
    /* Different layouts whose ranges overlap: rejected, conservatively. */
    return 1;
}
