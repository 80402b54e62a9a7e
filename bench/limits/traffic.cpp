// traffic.cpp — the memory traffic of the streamed operations alone, at
// n = 10⁷ (arrays far beyond the caches): each input array read, the
// output written with whole-line streaming stores as libquat's AVX-512
// kernels write large outputs (traffic_avx512.c), and no arithmetic
// beyond one addition per register. memcpy of the same bytes (the `mem`
// column) reads half and writes half; these rows read and write what the
// operation does, on the operation's own arrays, so they are the floor a
// streamed kernel can approach. Registered within the operation's group
// (benchmarks.cpp), where the CPU has AVX-512 (lq_isa_supported).
#include "benchmarks.h"
#include "inputs.h"
#include "moves.h"

#include <benchmark/benchmark.h>
#include <libquat/libquat.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lqbench {

namespace {

struct Pattern {
    Op op;
    std::vector<int> in; // floats per element of each input array
    int out;             // floats per element of the output
};

const Pattern kPatterns[] = {{Op::rotate, {3}, 3},         {Op::rotate_each, {4, 3}, 3}, {Op::mul, {4, 4}, 4},
                             {Op::normalize, {4}, 4},      {Op::nlerp, {4, 4, 1}, 4},    {Op::to_mat3, {4}, 9}};

// The arrays the operation's own rows read and write (lq_calls.h), in
// the order of the pattern's inputs: the same numbers at the same
// addresses, while its group is alive. The floor moved with the
// allocation and the arrays' contents here (to_mat3, separate runs: 0.65
// to 1.6 ns per element), so one measured on arrays of its own, as these
// rows were, was not the kernel's.
void op_arrays(const Pattern &pat, Inputs<float> &in, std::vector<const float *> &ptr, float *&out)
{
    constexpr auto W = QuatLayout::wxyz;
    switch (pat.op) {
    case Op::rotate:
        ptr = {in.vecs()};
        break;
    case Op::rotate_each:
        ptr = {in.quats_a(W), in.vecs()};
        break;
    case Op::mul:
        ptr = {in.quats_a(W), in.quats_b(W)};
        break;
    case Op::normalize:
        ptr = {in.quats_a(W)};
        break;
    case Op::nlerp:
        ptr = {in.quats_a(W), in.quats_b(W), in.t()};
        break;
    default: // to_mat3
        ptr = {in.quats_a(W)};
        break;
    }
    out = in.out(pat.out);
}

void run_traffic(benchmark::State &st, const Pattern &pat, std::size_t n)
{
    Inputs<float> &in = inputs_for<float>(pat.op, n);
    std::vector<const float *> ptr;
    float *out = nullptr;
    op_arrays(pat, in, ptr, out);
    for (auto _ : st) {
        lq_traffic_avx512(int(ptr.size()), ptr.data(), pat.in.data(), out, pat.out, n);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
    st.counters["n"] = double(n);
}

} // namespace

void register_traffic(Op op, std::size_t n)
{
    if (n != kTrafficN || !(lq_isa_supported() & (1u << LQ_ISA_AVX512)))
        return;
    for (const Pattern &p : kPatterns) {
        if (p.op != op)
            continue;
        const std::string name = std::string("limit/traffic/") + op_info(op).name + "/f/" + std::to_string(n);
        benchmark::RegisterBenchmark(name.c_str(), [&p, n](benchmark::State &st) { run_traffic(st, p, n); })
            ->UseRealTime();
    }
}

} // namespace lqbench
