// benchmarks.h — registration of the benchmarks and the peer check.
#ifndef LQ_BENCH_BENCHMARKS_H
#define LQ_BENCH_BENCHMARKS_H

#include "ops.h"

#include <cstddef>
#include <string>

namespace lqbench {

// Registers, in this order (which is the run order): libquat's batch call
// for `op` at every ISA lq_isa_supported() reports, each peer that has
// the operation (when with_peers), its streamed traffic (float, n = kTrafficN,
// register_traffic), and memcpy of the bytes the operation moves. Names:
//   lq/<op>/<f|d>/<isa>/<n>   peer/<peer>/<op>/<f|d>/<n>   memcpy/<op>/<f|d>/<n>
template <typename T> void register_group(Op op, std::size_t n, bool with_peers);

// Registers the divider's throughput (limits/divider.cpp): ns per scalar
// division and square root, float and double, as
//   limit/<divide|sqrt>/<f|d>/<operations per pass>
void register_divider();

// Registers rotate's data movement alone (limits/moves.cpp, x86 builds
// with LQ_BENCH_MOVES): ns per float vector of its loads, transposes and
// stores at every SIMD ISA the CPU has, as
//   limit/moves/rotate/f/<isa>/<n>
// and, where the CPU has AVX2, ns per 256-bit operation issued
// (limits/pipes_avx2.c: arithmetic, in-lane shuffles, or both mixed), as
//   limit/pipes/avx2/<arith|shuffle|mixed>/<operations per pass>
void register_moves();

// The size of the streamed-traffic rows.
inline constexpr std::size_t kTrafficN = 10000000;

// Registers op's memory traffic alone (limits/traffic.cpp, x86 builds
// with LQ_BENCH_MOVES) when op is one of the streamed operations and n is
// kTrafficN: the arrays of op's float rows read and its output streamed,
// with no arithmetic, as
//   limit/traffic/<op>/f/<n>
// register_group calls it after op's float peers, while their arrays are
// alive.
void register_traffic(Op op, std::size_t n);

// Runs every operation of every peer on a small input and compares it
// with libquat (orientations up to sign; Euler angles through libquat's
// from_euler of the peer's convention). Returns "ok" or a list of the
// disagreements, so a peer computing something else than libquat is not
// silently compared.
std::string check_peers();

} // namespace lqbench

#endif
