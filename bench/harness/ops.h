// ops.h — the benchmarked operations: one list, used by the libquat and
// peer benchmarks, the memory-limit benchmark and the peer check.
#ifndef LQ_BENCH_OPS_H
#define LQ_BENCH_OPS_H

#include <cstddef>

namespace lqbench {

// X(name, reals read per element, reals written per element). The counts
// are the bytes an element moves (in units of the real type), the basis
// of the memory-limit comparison.
#define LQ_BENCH_OPS(X)          \
    X(rotate, 3, 3)              \
    X(rotate_soa, 3, 3)          \
    X(rotate_each, 7, 3)         \
    X(mul, 8, 4)                 \
    X(mul_soa, 8, 4)             \
    X(normalize, 4, 4)           \
    X(slerp, 9, 4)               \
    X(nlerp, 9, 4)               \
    X(sample_track, 1, 4)        \
    X(to_mat3, 4, 9)             \
    X(mat3_to_quat, 9, 4)        \
    X(from_euler, 3, 4)          \
    X(to_euler, 4, 3)            \
    X(transform_points, 3, 3)

enum class Op {
#define LQ_BENCH_OP_ENUM(name, in, out) name,
    LQ_BENCH_OPS(LQ_BENCH_OP_ENUM)
#undef LQ_BENCH_OP_ENUM
};

struct OpInfo {
    Op op;
    const char *name;
    int reals_in;
    int reals_out;
};

inline constexpr OpInfo kOps[] = {
#define LQ_BENCH_OP_INFO(name, in, out) {Op::name, #name, in, out},
    LQ_BENCH_OPS(LQ_BENCH_OP_INFO)
#undef LQ_BENCH_OP_INFO
};

inline const OpInfo &op_info(Op op)
{
    return kOps[static_cast<int>(op)];
}

// Keyframes of the sample_track benchmark (times 0, 1, ..., kTrackKeys−1).
inline constexpr std::size_t kTrackKeys = 64;

// Euler convention of the from_euler / to_euler benchmarks: the one all
// peers that have Euler functions can express.
inline constexpr int kEulerConv = 0; // LQ_EULER_EXTRINSIC_XYZ

} // namespace lqbench

#endif
