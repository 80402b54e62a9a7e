// inputs.h — the arrays one benchmark works on, generated once per
// (operation, precision, n) and kept while the benchmarks of that group
// run (libquat at every ISA, then each peer), so that no benchmark pays
// for generation or page faults and all of them read the same numbers.
//
// Inputs are deterministic (fixed-seed generator): unit quaternions,
// vectors in [−1, 1]³, t in [0, 1], Euler angles in the canonical ranges,
// rotation matrices of random unit quaternions, a 64-key track sampled at
// n evenly spaced times, and one affine transform.
//
// Layouts. The arrays start in libquat's layout (quaternions w, x, y, z;
// matrices row-major). A peer asks for its own layout and the array is
// converted IN PLACE (keeping one copy of 10⁷ elements, not two); the
// benchmark order puts libquat and the plain C loop (libquat's layout)
// before the x, y, z, w / column-major peers, so each array is converted
// at most once per group.
#ifndef LQ_BENCH_INPUTS_H
#define LQ_BENCH_INPUTS_H

#include "ops.h"

#include <cstddef>
#include <memory>

namespace lqbench {

// A 64-byte aligned array of n numbers, zero-filled (so its pages are
// faulted in before any timing). Successive arrays start at different
// offsets modulo 4 KiB (a stagger of 5 cache lines): a load whose address
// matches a recent store's modulo 4 KiB waits for it (4K aliasing), and
// where malloc happened to place an input and an output that way every
// library's time rose by about 30 % (rotate, n = 1000).
template <typename T> class Array {
public:
    Array() = default;
    explicit Array(std::size_t n);
    T *data() { return p_.get(); }
    const T *data() const { return p_.get(); }
    std::size_t size() const { return n_; }
    bool empty() const { return n_ == 0; }

private:
    struct Free {
        void *block = nullptr; // what was allocated; the array lies inside it
        void operator()(T *p) const;
    };
    std::unique_ptr<T, Free> p_;
    std::size_t n_ = 0;
};

enum class QuatLayout { wxyz, xyzw };
enum class MatLayout { row_major, col_major };

template <typename T> class Inputs {
public:
    explicit Inputs(std::size_t n) : n_(n) {}
    std::size_t n() const { return n_; }

    // Packed arrays of n elements, created on first use.
    T *quats_a(QuatLayout l) { return quats(a_, a_layout_, 1, l); }
    T *quats_b(QuatLayout l) { return quats(b_, b_layout_, 2, l); }
    T *vecs();
    T *t();
    T *euler();
    T *mats(MatLayout l);
    T *times();
    // n_keys = kTrackKeys keys and their times 0, 1, ...
    T *keys(QuatLayout l) { return quats_n(keys_, keys_layout_, 3, kTrackKeys, l); }
    T *key_times();
    // One rotation (4 numbers) and one affine 4×4 transform (16 numbers).
    const T *one_quat(QuatLayout l);
    const T *transform(MatLayout l);
    // SoA copies of vecs() / quats_a() / quats_b(): component arrays.
    T *const *vecs_soa();
    T *const *quats_a_soa();
    T *const *quats_b_soa();
    // Output arrays: `reals` numbers per element (AoS), or SoA components.
    T *out(int reals);
    T *const *out_soa(int components);

private:
    T *quats(Array<T> &a, QuatLayout &cur, unsigned seed, QuatLayout want)
    {
        return quats_n(a, cur, seed, n_, want);
    }
    T *quats_n(Array<T> &a, QuatLayout &cur, unsigned seed, std::size_t count, QuatLayout want);
    T *const *soa(Array<T> (&comp)[4], T *(&ptr)[4], int ncomp, const T *aos, int stride);

    std::size_t n_;
    Array<T> a_, b_, keys_, vecs_, t_, euler_, mats_, times_, key_times_, out_;
    QuatLayout a_layout_ = QuatLayout::wxyz, b_layout_ = QuatLayout::wxyz, keys_layout_ = QuatLayout::wxyz;
    MatLayout mats_layout_ = MatLayout::row_major;
    Array<T> vsoa_[4], asoa_[4], bsoa_[4], osoa_[4];
    T *vsoa_p_[4] = {}, *asoa_p_[4] = {}, *bsoa_p_[4] = {}, *osoa_p_[4] = {};
    // Aligned: cglm loads a versor and a mat4 with aligned SSE loads.
    alignas(64) T one_[4] = {};
    alignas(64) T tf_[16] = {};
    int out_reals_ = 0;
};

// The inputs of (op, n) in precision T. A call with another key (or the
// other precision) frees the previous group first, so at most one group
// is alive at a time.
template <typename T> Inputs<T> &inputs_for(Op op, std::size_t n);

// Frees the current group (before the memory-limit benchmark, which
// allocates its own buffers).
void release_inputs();

} // namespace lqbench

#endif
