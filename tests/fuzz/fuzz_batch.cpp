// Fuzz target: every batch operation against the scalar core, on arbitrary
// values, lengths, strides and ISAs. The input picks the precision, the
// operation, an ISA the CPU supports (forced, and checked to be active), n
// up to 3·16 + 3 and the strides; the rest fills the arrays with bit
// patterns. Each output element must match the scalar function on the same
// element: NaN where the scalar gives NaN, otherwise within 64 ε of the
// element's magnitude (far looser than the stated bounds, so a failure is
// a semantic difference — a lost guard, a lane mix-up — not rounding).
#include "core_api.h"
#include "fuzz_input.h"

#include <libquat/libquat.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <initializer_list>
#include <vector>

namespace {

using lqfuzz::Api;
using lqfuzz::Input;

template <class T>
struct Batch;

#define LQFUZZ_BATCH(T, S)                                                                          \
    template <>                                                                                     \
    struct Batch<T> {                                                                               \
        using quat = typename Api<T>::quat;                                                         \
        static lq_status rotate(quat q, const T* v, size_t vs, T* o, size_t os, size_t n) {         \
            return lq_batch##S##_rotate(q, v, vs, o, os, n);                                        \
        }                                                                                           \
        static lq_status rotate_each(const T* q, size_t qs, const T* v, size_t vs, T* o, size_t os, \
                                     size_t n) {                                                    \
            return lq_batch##S##_rotate_each(q, qs, v, vs, o, os, n);                               \
        }                                                                                           \
        static lq_status mul(const T* a, size_t as, const T* b, size_t bs, T* o, size_t os, size_t n) { \
            return lq_batch##S##_mul(a, as, b, bs, o, os, n);                                       \
        }                                                                                           \
        static lq_status normalize(const T* q, size_t qs, T* o, size_t os, size_t n) {              \
            return lq_batch##S##_normalize(q, qs, o, os, n);                                        \
        }                                                                                           \
        static lq_status inverse(const T* q, size_t qs, T* o, size_t os, size_t n) {                \
            return lq_batch##S##_inverse(q, qs, o, os, n);                                          \
        }                                                                                           \
        static lq_status slerp(const T* a, size_t as, const T* b, size_t bs, const T* t, T* o,      \
                               size_t os, size_t n) {                                               \
            return lq_batch##S##_slerp(a, as, b, bs, t, o, os, n);                                  \
        }                                                                                           \
        static lq_status nlerp(const T* a, size_t as, const T* b, size_t bs, const T* t, T* o,      \
                               size_t os, size_t n) {                                               \
            return lq_batch##S##_nlerp(a, as, b, bs, t, o, os, n);                                  \
        }                                                                                           \
        static lq_status to_mat3(const T* q, size_t qs, T* o, size_t os, size_t n) {                \
            return lq_batch##S##_to_mat3(q, qs, o, os, n);                                          \
        }                                                                                           \
        static lq_status mat3_to_quat(const T* m, size_t ms, T* o, size_t os, size_t n) {           \
            return lq_batch##S##_mat3_to_quat(m, ms, o, os, n);                                     \
        }                                                                                           \
        static lq_status from_euler(const T* a, size_t as, lq_euler c, T* o, size_t os, size_t n) { \
            return lq_batch##S##_from_euler(a, as, c, o, os, n);                                    \
        }                                                                                           \
        static lq_status angular_distance(const T* a, size_t as, const T* b, size_t bs, T* o,       \
                                          size_t n) {                                               \
            return lq_batch##S##_angular_distance(a, as, b, bs, o, n);                              \
        }                                                                                           \
        static T angular_distance1(quat a, quat b) { return lq_quat##S##_angular_distance(a, b); }  \
        static lq_status to_euler(const T* q, size_t qs, lq_euler c, T* a, size_t as, int* g,       \
                                  size_t n) {                                                       \
            return lq_batch##S##_to_euler(q, qs, c, a, as, g, n);                                   \
        }                                                                                           \
        static lq_status track(const T* kt, const T* k, size_t nk, lq_track_interp m, const T* t,   \
                               T* o, size_t os, size_t n) {                                         \
            return lq_batch##S##_sample_track(kt, k, nk, m, t, o, os, n);                           \
        }                                                                                           \
    };
LQFUZZ_BATCH(float, f)
LQFUZZ_BATCH(double, d)
#undef LQFUZZ_BATCH

// The inputs of the element being checked, printed when it fails.
thread_local std::vector<double> g_inputs;

template <class T>
void note_inputs(std::initializer_list<const T*> arrays, std::initializer_list<int> widths) {
    g_inputs.clear();
    auto w = widths.begin();
    for (const T* a : arrays) {
        for (int k = 0; k < *w; ++k) g_inputs.push_back(double(a[k]));
        ++w;
    }
}

template <class T>
void expect_close(const T* got, const T* want, int count, const char* op, size_t i, T scale = 1) {
    T mag = scale;
    for (int k = 0; k < count; ++k)
        if (std::isfinite(want[k])) mag = std::fmax(mag, std::fabs(want[k]));
    const T tol = 64 * std::numeric_limits<T>::epsilon() * mag;  // mag >= scale >= 1
    for (int k = 0; k < count; ++k) {
        const bool ok = std::isnan(want[k]) ? std::isnan(got[k])
                        : std::isinf(want[k]) ? got[k] == want[k]
                                              : std::fabs(got[k] - want[k]) <= tol;
        if (!ok) {
            std::fprintf(stderr, "%s (%s, %s): element %zu component %d: batch %.9g, scalar %.9g\n", op,
                         sizeof(T) == 4 ? "float" : "double", lq_isa_name(lq_isa_active()), i, k,
                         double(got[k]), double(want[k]));
            std::fprintf(stderr, "inputs:");
            for (double x : g_inputs) std::fprintf(stderr, " %a", x);
            std::fprintf(stderr, "\n");
            std::abort();
        }
    }
}

template <class T>
typename Api<T>::quat load_q(const T* p) {
    return {p[0], p[1], p[2], p[3]};
}

template <class T>
void run(Input& in) {
    using A = Api<T>;
    using B = Batch<T>;
    const int op = in.byte() % 13;
    const size_t n = in.byte() % 52;
    const size_t extra = in.byte() % 3;  // 0: packed, else padding per element
    auto stride = [&](size_t width) { return extra ? width + extra : 0; };
    auto filled = [&](size_t width) {
        std::vector<T> a((n ? n : 1) * (width + extra));
        for (auto& x : a) x = in.number<T>();
        return a;
    };
    auto at = [&](const std::vector<T>& a, size_t width, size_t i) { return &a[i * (width + extra)]; };
    std::vector<T> out((n ? n : 1) * (16 + extra), T(0));
    auto out_at = [&](size_t width, size_t i) { return &out[i * (width + extra)]; };
    const char* names[] = {"rotate", "rotate_each", "mul", "normalize", "inverse", "slerp",
                           "nlerp", "to_mat3", "mat3_to_quat", "from_euler", "angular_distance",
                           "to_euler", "sample_track"};
    lq_status st = LQ_OK;
    switch (op) {
        case 0: {
            const auto q = load_q(filled(4).data());
            const auto v = filled(3);
            st = B::rotate(q, v.data(), stride(3), out.data(), stride(3), n);
            for (size_t i = 0; i < n && st == LQ_OK; ++i) {
                const T* p = at(v, 3, i);
                const auto r = A::rotate_by_matrix(q, {p[0], p[1], p[2]});
                const T want[3] = {r.x, r.y, r.z};
                expect_close(out_at(3, i), want, 3, names[op], i);
            }
            break;
        }
        case 1: {
            const auto q = filled(4), v = filled(3);
            st = B::rotate_each(q.data(), stride(4), v.data(), stride(3), out.data(), stride(3), n);
            for (size_t i = 0; i < n && st == LQ_OK; ++i) {
                const T* p = at(v, 3, i);
                const auto r = A::rotate(load_q(at(q, 4, i)), {p[0], p[1], p[2]});
                const T want[3] = {r.x, r.y, r.z};
                expect_close(out_at(3, i), want, 3, names[op], i);
            }
            break;
        }
        case 2: case 5: case 6: case 10: {
            const auto a = filled(4), b = filled(4), t = filled(1);
            std::vector<T> tt(n ? n : 1);
            for (size_t i = 0; i < n; ++i) tt[i] = *at(t, 1, i);
            if (op == 2) st = B::mul(a.data(), stride(4), b.data(), stride(4), out.data(), stride(4), n);
            if (op == 5) st = B::slerp(a.data(), stride(4), b.data(), stride(4), tt.data(), out.data(), stride(4), n);
            if (op == 6) st = B::nlerp(a.data(), stride(4), b.data(), stride(4), tt.data(), out.data(), stride(4), n);
            if (op == 10) st = B::angular_distance(a.data(), stride(4), b.data(), stride(4), out.data(), n);
            for (size_t i = 0; i < n && st == LQ_OK; ++i) {
                const auto qa = load_q(at(a, 4, i)), qb = load_q(at(b, 4, i));
                note_inputs<T>({at(a, 4, i), at(b, 4, i), &tt[i]}, {4, 4, 1});
                if (op == 10) {
                    const T want = B::angular_distance1(qa, qb);
                    expect_close(&out[i], &want, 1, names[op], i);
                    continue;
                }
                const auto r = op == 2 ? A::mul(qa, qb) : op == 5 ? A::slerp(qa, qb, tt[i]) : A::nlerp(qa, qb, tt[i]);
                const T want[4] = {r.w, r.x, r.y, r.z};
                // Extrapolating to t amplifies a one-ulp difference in the
                // angle by |t|: the tolerance scales with it.
                const T scale = op == 2 || !std::isfinite(tt[i]) ? T(1) : std::fmax(T(1), std::fabs(tt[i]));
                expect_close(out_at(4, i), want, 4, names[op], i, scale);
            }
            break;
        }
        case 3: case 4: case 7: {
            const auto q = filled(4);
            if (op == 3) st = B::normalize(q.data(), stride(4), out.data(), stride(4), n);
            if (op == 4) st = B::inverse(q.data(), stride(4), out.data(), stride(4), n);
            if (op == 7) st = B::to_mat3(q.data(), stride(4), out.data(), stride(9), n);
            for (size_t i = 0; i < n && st == LQ_OK; ++i) {
                const auto qi = load_q(at(q, 4, i));
                if (op == 7) {
                    const auto m = A::to_mat3(qi);
                    expect_close(out_at(9, i), &m.m[0][0], 9, names[op], i);
                    continue;
                }
                typename A::quat r;
                if constexpr (sizeof(T) == 4) r = op == 3 ? lq_quatf_normalize(qi) : lq_quatf_inverse(qi);
                else r = op == 3 ? lq_quatd_normalize(qi) : lq_quatd_inverse(qi);
                const T want[4] = {r.w, r.x, r.y, r.z};
                expect_close(out_at(4, i), want, 4, names[op], i);
            }
            break;
        }
        case 8: {
            const auto m = filled(9);
            st = B::mat3_to_quat(m.data(), stride(9), out.data(), stride(4), n);
            for (size_t i = 0; i < n && st == LQ_OK; ++i) {
                typename A::mat3 mi;
                for (int k = 0; k < 9; ++k) mi.m[k / 3][k % 3] = at(m, 9, i)[k];
                const auto r = A::mat3_to_quat(mi);
                const T want[4] = {r.w, r.x, r.y, r.z};
                expect_close(out_at(4, i), want, 4, names[op], i);
            }
            break;
        }
        case 11: {
            // Angles compared modulo 2π (batch.h: an angle at ±π may come
            // out as the other end); gimbal flags and the status exactly.
            const auto conv = static_cast<lq_euler>(in.byte() % 24);
            const auto q = filled(4);
            std::vector<int> flags(n ? n : 1, -1);
            st = B::to_euler(q.data(), stride(4), conv, out.data(), stride(3), flags.data(), n);
            lq_status first = LQ_OK;
            for (size_t i = 0; i < n; ++i) {
                T want[3];
                int want_flag = -1;
                const lq_status s = A::to_euler(load_q(at(q, 4, i)), conv, want, &want_flag);
                if (s != LQ_OK && first == LQ_OK) first = s;
                note_inputs<T>({at(q, 4, i)}, {4});
                const T* got = out_at(3, i);
                for (int k = 0; k < 3; ++k) {
                    const bool ok = std::isnan(want[k])
                                        ? std::isnan(got[k])
                                        : std::fabs(std::remainder(double(got[k]) - double(want[k]), 2 * M_PI)) <=
                                              64 * std::numeric_limits<T>::epsilon() * M_PI;
                    if (!ok) {
                        const T w1[1] = {want[k]};
                        expect_close(&got[k], w1, 1, names[op], i);
                    }
                }
                LQFUZZ_CHECK(flags[i] == want_flag, "to_euler: the batch gimbal flag is the scalar one");
            }
            LQFUZZ_CHECK(st == first, "to_euler: the batch status is the first scalar failure");
            st = LQ_OK;
            break;
        }
        case 12: {
            // Against the scalar ISA (the same kernels one lane wide; the
            // simd tier holds both within batch.h's bounds of the core, 24ε
            // each, inside the 64ε here): any keys, any times, 1 to 6 keys
            // at increasing times.
            const size_t nk = 1 + in.byte() % 6;
            const auto method = static_cast<lq_track_interp>(in.byte() % 3);
            std::vector<T> kt(nk), keys(4 * nk);
            T time = in.number<T>();
            if (!std::isfinite(time) || std::fabs(time) > T(1e6)) time = 0;
            for (size_t j = 0; j < nk; ++j) {
                kt[j] = time;
                time += T(0.25) + T(in.byte() % 16) * T(0.25);
            }
            for (auto& x : keys) x = in.number<T>();
            const auto t = filled(1);
            std::vector<T> tt(n ? n : 1), want((n ? n : 1) * 4);
            for (size_t i = 0; i < n; ++i) tt[i] = *at(t, 1, i);
            st = B::track(kt.data(), keys.data(), nk, method, tt.data(), out.data(), stride(4), n);
            const lq_isa forced = lq_isa_active();
            LQFUZZ_CHECK(lq_isa_force(LQ_ISA_SCALAR) == LQ_OK, "lq_isa_force(LQ_ISA_SCALAR)");
            const lq_status ws = B::track(kt.data(), keys.data(), nk, method, tt.data(), want.data(), 0, n);
            LQFUZZ_CHECK(lq_isa_force(forced) == LQ_OK, "lq_isa_force back");
            LQFUZZ_CHECK(st == ws, "sample_track: the status under every ISA is the scalar one");
            for (size_t i = 0; i < n && st == LQ_OK; ++i) {
                note_inputs<T>({&tt[i]}, {1});
                expect_close(out_at(4, i), &want[4 * i], 4, names[op], i);
            }
            break;
        }
        default: {
            const auto conv = static_cast<lq_euler>(in.byte() % 24);
            const auto a = filled(3);
            st = B::from_euler(a.data(), stride(3), conv, out.data(), stride(4), n);
            for (size_t i = 0; i < n && st == LQ_OK; ++i) {
                const auto r = A::from_euler(at(a, 3, i), conv);
                const T want[4] = {r.w, r.x, r.y, r.z};
                expect_close(out_at(4, i), want, 4, names[op], i);
            }
            break;
        }
    }
    LQFUZZ_CHECK(st == LQ_OK, "batch call on valid arguments returns LQ_OK");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Input in(data, size);
    // An ISA this CPU supports, forced and confirmed.
    const unsigned supported = lq_isa_supported();
    int isa = in.byte() % 5;
    while (!(supported & (1u << isa))) isa = (isa + 1) % 5;
    LQFUZZ_CHECK(lq_isa_force(static_cast<lq_isa>(isa)) == LQ_OK, "lq_isa_force of a supported ISA");
    LQFUZZ_CHECK(lq_isa_active() == isa, "the forced ISA is active");
    if (in.byte() & 1) run<double>(in);
    else run<float>(in);
    return 0;
}
