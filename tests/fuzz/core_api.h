// The scalar core's float and double functions behind one name per
// precision, so each contract check is written once as a template.
#pragma once

#include <libquat/libquat.h>

namespace lqfuzz {

template <class T>
struct Api;

#define LQFUZZ_API(T, S, Q, V, M)                                                              \
    template <>                                                                                \
    struct Api<T> {                                                                            \
        using quat = Q;                                                                        \
        using vec3 = V;                                                                        \
        using mat3 = M;                                                                        \
        static quat from_axis_angle(vec3 a, T t) { return lq_quat##S##_from_axis_angle(a, t); } \
        static quat from_rotvec(vec3 r) { return lq_quat##S##_from_rotvec(r); }                \
        static vec3 to_rotvec(quat q) { return lq_quat##S##_to_rotvec(q); }                    \
        static void to_axis_angle(quat q, vec3* a, T* t) { lq_quat##S##_to_axis_angle(q, a, t); } \
        static mat3 to_mat3(quat q) { return lq_quat##S##_to_mat3(q); }                        \
        static quat mat3_to_quat(mat3 m) { return lq_mat3##S##_to_quat(m); }                   \
        static quat mat3_to_quat_orthonormalize(mat3 m) {                                      \
            return lq_mat3##S##_to_quat_orthonormalize(m);                                     \
        }                                                                                      \
        static lq_status mat3_to_quat_checked(mat3 m, T tol, quat* q) {                        \
            return lq_mat3##S##_to_quat_checked(m, tol, q);                                    \
        }                                                                                      \
        static quat from_euler(const T a[3], lq_euler c) { return lq_quat##S##_from_euler(a, c); } \
        static lq_status to_euler(quat q, lq_euler c, T a[3], int* lock) {                     \
            return lq_quat##S##_to_euler(q, c, a, lock);                                       \
        }                                                                                      \
        static quat slerp(quat a, quat b, T t) { return lq_quat##S##_slerp(a, b, t); }         \
        static quat nlerp(quat a, quat b, T t) { return lq_quat##S##_nlerp(a, b, t); }         \
        static quat exp(quat q) { return lq_quat##S##_exp(q); }                                \
        static quat log(quat q) { return lq_quat##S##_log(q); }                                \
        static quat pow(quat q, T t) { return lq_quat##S##_pow(q, t); }                        \
        static quat from_two_vectors(vec3 u, vec3 v) { return lq_quat##S##_from_two_vectors(u, v); } \
        static quat normalize(quat q) { return lq_quat##S##_normalize(q); }                    \
        static quat mul(quat a, quat b) { return lq_quat##S##_mul(a, b); }                     \
        static vec3 rotate(quat q, vec3 v) { return lq_quat##S##_rotate(q, v); }               \
        static vec3 rotate_by_matrix(quat q, vec3 v) {                                         \
            return lq_mat3##S##_mul_vec3(lq_quat##S##_to_mat3(q), v);                          \
        }                                                                                      \
    };

LQFUZZ_API(float, f, lq_quatf, lq_vec3f, lq_mat3f)
LQFUZZ_API(double, d, lq_quatd, lq_vec3d, lq_mat3d)
#undef LQFUZZ_API

}  // namespace lqfuzz
