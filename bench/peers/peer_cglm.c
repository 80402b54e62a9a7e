/* peer_cglm.c — cglm 0.8.8 (float only) as its users write it: the
 * glm_quat_* / glm_mat* functions in a plain loop. Quaternions (versor)
 * are x, y, z, w; matrices column-major. cglm takes non-const arrays, so
 * inputs are passed through a cast; it does not write them. cglm has no
 * quaternion ↔ Euler functions and no SoA forms. */
#include "peer_api.h"

#ifdef LQ_PEER_SCALAR_BUILD
/* cglm's scalar code (peer_api.h): it has no switch of its own and
 * chooses its SSE/AVX paths from these macros alone. */
#  undef __SSE__
#  undef __SSE2__
#  undef __SSE3__
#  undef __SSSE3__
#  undef __SSE4_1__
#  undef __SSE4_2__
#  undef __AVX__
#  undef __AVX2__
#  undef __FMA__
#endif
#include <cglm/cglm.h>

#define CG(p) ((float *)(size_t)(p)) /* drop const for cglm's signatures */

static void cglm_rotate(const float *q, const float *v, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_quat_rotatev(CG(q), CG(v + 3 * i), out + 3 * i);
}

static void cglm_rotate_each(const float *q, const float *v, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_quat_rotatev(CG(q + 4 * i), CG(v + 3 * i), out + 3 * i);
}

static void cglm_mul(const float *a, const float *b, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_quat_mul(CG(a + 4 * i), CG(b + 4 * i), out + 4 * i);
}

static void cglm_normalize(const float *q, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_quat_normalize_to(CG(q + 4 * i), out + 4 * i);
}

static void cglm_slerp(const float *a, const float *b, const float *t, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_quat_slerp(CG(a + 4 * i), CG(b + 4 * i), t[i], out + 4 * i);
}

static void cglm_nlerp(const float *a, const float *b, const float *t, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_quat_nlerp(CG(a + 4 * i), CG(b + 4 * i), t[i], out + 4 * i);
}

static void cglm_sample_track(const float *key_times, const float *keys, size_t n_keys, const float *times,
                              float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        float t = times[i], u;
        size_t lo = 0, hi = n_keys - 1;
        if (t <= key_times[0]) {
            hi = 1;
        } else if (t >= key_times[n_keys - 1]) {
            lo = n_keys - 2;
        } else {
            while (hi - lo > 1) {
                size_t mid = (lo + hi) / 2;
                if (key_times[mid] <= t)
                    lo = mid;
                else
                    hi = mid;
            }
        }
        hi = lo + 1;
        u = glm_clamp((t - key_times[lo]) / (key_times[hi] - key_times[lo]), 0.0f, 1.0f);
        glm_quat_slerp(CG(keys + 4 * lo), CG(keys + 4 * hi), u, out + 4 * i);
    }
}

static void cglm_to_mat3(const float *q, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_quat_mat3(CG(q + 4 * i), (vec3 *)(void *)(out + 9 * i));
}

static void cglm_mat3_to_quat(const float *m, float *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        glm_mat3_quat((vec3 *)(void *)CG(m + 9 * i), out + 4 * i);
}

static void cglm_transform_points(const float *m, const float *p, float *out, size_t n)
{
    size_t i;
    vec4 *tf = (vec4 *)(void *)CG(m);
    for (i = 0; i < n; ++i)
        glm_mat4_mulv3(tf, CG(p + 3 * i), 1.0f, out + 3 * i);
}

static const lq_peer_f cglm_table_f = {
    LQ_PEER_NAME("cglm"), 1, 1, LQ_BENCH_EULER_EXTRINSIC_XYZ, LQ_BENCH_EULER_EXTRINSIC_XYZ,
    cglm_rotate, NULL, cglm_rotate_each, cglm_mul, NULL, cglm_normalize, cglm_slerp, cglm_nlerp,
    cglm_sample_track, cglm_to_mat3, cglm_mat3_to_quat, NULL, NULL, cglm_transform_points,
};

LQ_PEER_API const lq_peer_f *LQ_PEER_ENTRY(cglm, f)(void)
{
    return &cglm_table_f;
}

LQ_PEER_API const lq_peer_d *LQ_PEER_ENTRY(cglm, d)(void)
{
    return NULL;
}
