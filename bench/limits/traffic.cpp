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

// The arrays the operation's own rows read and write (lq_calls.h), with
// the floats per element of each input, for the streamed operations;
// false for the others. The output holds op_info(op).reals_out floats per
// element. Shared with those rows, the arrays carry the same numbers at
// the same addresses while the group is alive. The floor moved with the
// allocation and the arrays' contents here (to_mat3, separate runs: 0.65
// to 1.6 ns per element), so one measured on arrays of its own, as these
// rows were, was not the kernel's. in = nullptr: only whether op is one.
bool op_arrays(Op op, Inputs<float> *in, std::vector<const float *> &ptr, std::vector<int> &sizes)
{
    constexpr auto W = QuatLayout::wxyz;
    switch (op) {
    case Op::rotate:
        sizes = {3};
        if (in)
            ptr = {in->vecs()};
        return true;
    case Op::rotate_each:
        sizes = {4, 3};
        if (in)
            ptr = {in->quats_a(W), in->vecs()};
        return true;
    case Op::mul:
        sizes = {4, 4};
        if (in)
            ptr = {in->quats_a(W), in->quats_b(W)};
        return true;
    case Op::normalize:
    case Op::to_mat3:
        sizes = {4};
        if (in)
            ptr = {in->quats_a(W)};
        return true;
    case Op::nlerp:
        sizes = {4, 4, 1};
        if (in)
            ptr = {in->quats_a(W), in->quats_b(W), in->t()};
        return true;
    default:
        return false;
    }
}

void run_traffic(benchmark::State &st, Op op, std::size_t n)
{
    Inputs<float> &in = inputs_for<float>(op, n);
    std::vector<const float *> ptr;
    std::vector<int> sizes;
    op_arrays(op, &in, ptr, sizes);
    const int out_size = op_info(op).reals_out;
    float *out = in.out(out_size);
    for (auto _ : st) {
        lq_traffic_avx512(int(ptr.size()), ptr.data(), sizes.data(), out, out_size, n);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
    st.counters["n"] = double(n);
}

} // namespace

void register_traffic(Op op, std::size_t n)
{
    std::vector<const float *> ptr;
    std::vector<int> sizes;
    if (n != kTrafficN || !(lq_isa_supported() & (1u << LQ_ISA_AVX512)) || !op_arrays(op, nullptr, ptr, sizes))
        return;
    const std::string name = std::string("limit/traffic/") + op_info(op).name + "/f/" + std::to_string(n);
    benchmark::RegisterBenchmark(name.c_str(), [op, n](benchmark::State &st) { run_traffic(st, op, n); })
        ->UseRealTime();
}

} // namespace lqbench
