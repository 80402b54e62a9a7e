// inputs.cpp — generation and layout conversion of the benchmark inputs.
#include "inputs.h"

#include <libquat/libquat.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

namespace lqbench {

namespace {

// splitmix64 (Steele, Lea, Flood 2014): fast, and good enough to make
// inputs without patterns a branch predictor could learn.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : s_(seed * 0x9E3779B97F4A7C15ull + 1) {}
    std::uint64_t next()
    {
        std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1p-53; }

private:
    std::uint64_t s_;
};

// A random unit quaternion (uniform in the cube, then normalised; the
// distribution need not be uniform on S³ for timing).
lq_quatd random_unit(Rng &rng)
{
    for (;;) {
        lq_quatd q = lq_quatd_make(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1),
                                   rng.uniform(-1, 1));
        double n2 = lq_quatd_norm2(q);
        if (n2 > 0.01 && n2 <= 1.0)
            return lq_quatd_normalize(q);
    }
}

template <typename T> void store_quat(const lq_quatd &q, QuatLayout l, T *p)
{
    if (l == QuatLayout::wxyz) {
        p[0] = T(q.w), p[1] = T(q.x), p[2] = T(q.y), p[3] = T(q.z);
    } else {
        p[0] = T(q.x), p[1] = T(q.y), p[2] = T(q.z), p[3] = T(q.w);
    }
}

template <typename T> void convert_quats(T *p, std::size_t count, QuatLayout from, QuatLayout to)
{
    if (from == to)
        return;
    for (std::size_t i = 0; i < count; ++i) {
        T *q = p + 4 * i;
        if (to == QuatLayout::xyzw) { // w x y z → x y z w
            T w = q[0];
            q[0] = q[1], q[1] = q[2], q[2] = q[3], q[3] = w;
        } else { // x y z w → w x y z
            T w = q[3];
            q[3] = q[2], q[2] = q[1], q[1] = q[0], q[0] = w;
        }
    }
}

// Current group. Only one precision is alive at a time.
Op g_op{};
std::size_t g_n = 0;
std::unique_ptr<Inputs<float>> g_f;
std::unique_ptr<Inputs<double>> g_d;

template <typename T> std::unique_ptr<Inputs<T>> &slot();
template <> std::unique_ptr<Inputs<float>> &slot<float>() { return g_f; }
template <> std::unique_ptr<Inputs<double>> &slot<double>() { return g_d; }

} // namespace

template <typename T> Array<T>::Array(std::size_t n) : n_(n)
{
    static std::size_t next_color = 0;
    const std::size_t offset = (next_color++ % 12) * 320; // bytes; 12 × 5 lines < 4 KiB
    const std::size_t bytes = (n * sizeof(T) + 63) / 64 * 64;
    const std::size_t total = (offset + (bytes ? bytes : 64) + 4095) / 4096 * 4096;
    void *block = std::aligned_alloc(4096, total);
    if (!block)
        throw std::bad_alloc();
    T *p = reinterpret_cast<T *>(static_cast<unsigned char *>(block) + offset);
    std::memset(p, 0, bytes);
    p_ = std::unique_ptr<T, Free>(p, Free{block});
}

template <typename T> void Array<T>::Free::operator()(T *) const
{
    std::free(block);
}

template <typename T>
T *Inputs<T>::quats_n(Array<T> &a, QuatLayout &cur, unsigned seed, std::size_t count, QuatLayout want)
{
    if (a.empty()) {
        a = Array<T>(4 * count);
        Rng rng(seed);
        for (std::size_t i = 0; i < count; ++i)
            store_quat(random_unit(rng), want, a.data() + 4 * i);
        cur = want;
    }
    convert_quats(a.data(), count, cur, want);
    cur = want;
    return a.data();
}

template <typename T> T *Inputs<T>::vecs()
{
    if (vecs_.empty()) {
        vecs_ = Array<T>(3 * n_);
        Rng rng(4);
        for (std::size_t i = 0; i < 3 * n_; ++i)
            vecs_.data()[i] = T(rng.uniform(-1, 1));
    }
    return vecs_.data();
}

template <typename T> T *Inputs<T>::t()
{
    if (t_.empty()) {
        t_ = Array<T>(n_);
        Rng rng(5);
        for (std::size_t i = 0; i < n_; ++i)
            t_.data()[i] = T(rng.uniform(0, 1));
    }
    return t_.data();
}

template <typename T> T *Inputs<T>::euler()
{
    if (euler_.empty()) {
        euler_ = Array<T>(3 * n_);
        Rng rng(6);
        const double pi = 3.14159265358979323846;
        for (std::size_t i = 0; i < n_; ++i) {
            euler_.data()[3 * i] = T(rng.uniform(-pi, pi));
            euler_.data()[3 * i + 1] = T(rng.uniform(-pi / 2, pi / 2));
            euler_.data()[3 * i + 2] = T(rng.uniform(-pi, pi));
        }
    }
    return euler_.data();
}

template <typename T> T *Inputs<T>::mats(MatLayout l)
{
    if (mats_.empty()) {
        mats_ = Array<T>(9 * n_);
        Rng rng(7);
        for (std::size_t i = 0; i < n_; ++i) {
            lq_mat3d m = lq_quatd_to_mat3(random_unit(rng));
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    mats_.data()[9 * i + 3 * r + c] = T(m.m[r][c]);
        }
        mats_layout_ = MatLayout::row_major;
    }
    if (mats_layout_ != l) { // a 3×3 transpose is its own inverse
        for (std::size_t i = 0; i < n_; ++i) {
            T *m = mats_.data() + 9 * i;
            std::swap(m[1], m[3]);
            std::swap(m[2], m[6]);
            std::swap(m[5], m[7]);
        }
        mats_layout_ = l;
    }
    return mats_.data();
}

template <typename T> T *Inputs<T>::key_times()
{
    if (key_times_.empty()) {
        key_times_ = Array<T>(kTrackKeys);
        for (std::size_t k = 0; k < kTrackKeys; ++k)
            key_times_.data()[k] = T(k);
    }
    return key_times_.data();
}

// Evenly spaced over the track, a little past both ends (so the clamped
// segments are exercised too), in order, as when an animation is sampled
// frame by frame.
template <typename T> T *Inputs<T>::times()
{
    if (times_.empty()) {
        times_ = Array<T>(n_);
        double lo = -0.5, hi = double(kTrackKeys - 1) + 0.5;
        for (std::size_t i = 0; i < n_; ++i)
            times_.data()[i] = T(lo + (hi - lo) * double(i) / double(n_ > 1 ? n_ - 1 : 1));
    }
    return times_.data();
}

template <typename T> const T *Inputs<T>::one_quat(QuatLayout l)
{
    Rng rng(8);
    store_quat(random_unit(rng), l, one_);
    return one_;
}

template <typename T> const T *Inputs<T>::transform(MatLayout l)
{
    Rng rng(9);
    lq_vec3d t = {rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5)};
    lq_mat4d m = lq_mat4d_from_quat_translation(random_unit(rng), t);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            tf_[l == MatLayout::row_major ? 4 * r + c : 4 * c + r] = T(m.m[r][c]);
    return tf_;
}

template <typename T> T *const *Inputs<T>::soa(Array<T> (&comp)[4], T *(&ptr)[4], int ncomp, const T *aos, int stride)
{
    if (comp[0].empty()) {
        for (int c = 0; c < ncomp; ++c) {
            comp[c] = Array<T>(n_);
            ptr[c] = comp[c].data();
            for (std::size_t i = 0; i < n_; ++i)
                ptr[c][i] = aos[std::size_t(stride) * i + std::size_t(c)];
        }
    }
    return ptr;
}

template <typename T> T *const *Inputs<T>::vecs_soa()
{
    return soa(vsoa_, vsoa_p_, 3, vecs(), 3);
}

template <typename T> T *const *Inputs<T>::quats_a_soa()
{
    return soa(asoa_, asoa_p_, 4, quats_a(QuatLayout::wxyz), 4);
}

template <typename T> T *const *Inputs<T>::quats_b_soa()
{
    return soa(bsoa_, bsoa_p_, 4, quats_b(QuatLayout::wxyz), 4);
}

template <typename T> T *Inputs<T>::out(int reals)
{
    if (out_.empty() || out_reals_ < reals) {
        out_ = Array<T>(std::size_t(reals) * n_);
        out_reals_ = reals;
    }
    return out_.data();
}

template <typename T> T *const *Inputs<T>::out_soa(int components)
{
    for (int c = 0; c < components; ++c)
        if (osoa_[c].empty()) {
            osoa_[c] = Array<T>(n_);
            osoa_p_[c] = osoa_[c].data();
        }
    return osoa_p_;
}

template <typename T> Inputs<T> &inputs_for(Op op, std::size_t n)
{
    auto &mine = slot<T>();
    if (!mine || g_op != op || g_n != n) {
        release_inputs();
        mine.reset(new Inputs<T>(n));
        g_op = op;
        g_n = n;
    }
    return *mine;
}

void release_inputs()
{
    g_f.reset();
    g_d.reset();
}

template class Array<float>;
template class Array<double>;
template class Array<unsigned char>;
template class Inputs<float>;
template class Inputs<double>;
template Inputs<float> &inputs_for<float>(Op, std::size_t);
template Inputs<double> &inputs_for<double>(Op, std::size_t);

} // namespace lqbench
