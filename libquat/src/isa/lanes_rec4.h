/*
 * lanes_rec4.h — the record order of packed float quaternions (stride 4),
 * for the shims whose registers are several 128-bit lanes (lanes_avx2.h,
 * lanes_avx512.h; each includes it after its lqf_tr4_).
 *
 * Four plain loads of whole records and the shim's 4×4 transpose within
 * each 128-bit lane, in-lane shuffles only: lane 4L + j then holds element
 * (LQF_W / 4)·j + L of the block (L in 0…LQF_W/4 − 1, j in 0…3), not
 * element 4L + j. ld4r, st4r and the shim's own loadr (one number per
 * element into that order) agree on it, and the kernels that use them
 * (kernels.inc, k_ld4o) have every input and output per element, so only
 * the transposes' cost changes.
 */
#ifndef LIBQUAT_LANES_REC4_H
#define LIBQUAT_LANES_REC4_H

#define LQF_REC4 1

static inline void lqf_ld4r(const float *p, lqf_v *w, lqf_v *x, lqf_v *y, lqf_v *z)
{
    lqf_tr4_(lqf_loadu(p), lqf_loadu(p + LQF_W), lqf_loadu(p + 2 * LQF_W), lqf_loadu(p + 3 * LQF_W), w, x, y, z);
}

static inline void lqf_st4r(float *p, lqf_v w, lqf_v x, lqf_v y, lqf_v z)
{
    lqf_v r0, r1, r2, r3;
    lqf_tr4_(w, x, y, z, &r0, &r1, &r2, &r3);
    lqf_storeu(p, r0);
    lqf_storeu(p + LQF_W, r1);
    lqf_storeu(p + 2 * LQF_W, r2);
    lqf_storeu(p + 3 * LQF_W, r3);
}

#endif /* LIBQUAT_LANES_REC4_H */
