// traffic.cpp — the memory traffic of the streamed operations alone, at
// n = 10⁷ (arrays far beyond the caches): each input array read, the
// output written with whole-line streaming stores as libquat's AVX-512
// kernels write large outputs (traffic_avx512.c), and no arithmetic
// beyond one addition per register. memcpy of the same bytes (the `mem`
// column) reads half and writes half; these rows read and write what the
// operation does, so they are the floor a streamed kernel can approach.
// Registered where the CPU has AVX-512 (lq_isa_supported).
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
    const char *op;
    std::vector<int> in; // floats per element of each input array
    int out;             // floats per element of the output
};

// The arrays of the pattern last run, kept between its repetitions as the
// operations' inputs are (freshly zeroed arrays took longer on the first
// passes, with the zeroing's lines still being written back).
const Pattern *g_pattern = nullptr;
std::vector<Array<float>> g_in;
Array<float> g_out;

void run_traffic(benchmark::State &st, const Pattern &pat, std::size_t n)
{
    if (g_pattern != &pat) {
        release_inputs();
        g_in.clear();
        g_out = Array<float>();
        for (int s : pat.in)
            g_in.emplace_back(std::size_t(s) * n);
        g_out = Array<float>(std::size_t(pat.out) * n);
        g_pattern = &pat;
    }
    std::vector<const float *> ptr;
    for (const Array<float> &a : g_in)
        ptr.push_back(a.data());
    for (auto _ : st) {
        lq_traffic_avx512(int(ptr.size()), ptr.data(), pat.in.data(), g_out.data(), pat.out, n);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
    st.counters["n"] = double(n);
}

} // namespace

void register_traffic(std::size_t n)
{
    static const Pattern patterns[] = {{"rotate", {3}, 3},       {"rotate_each", {4, 3}, 3},
                                       {"mul", {4, 4}, 4},       {"normalize", {4}, 4},
                                       {"nlerp", {4, 4, 1}, 4},  {"to_mat3", {4}, 9}};
    if (!(lq_isa_supported() & (1u << LQ_ISA_AVX512)) || n % 16 != 0)
        return;
    for (const Pattern &p : patterns) {
        const std::string name = std::string("limit/traffic/") + p.op + "/f/" + std::to_string(n);
        benchmark::RegisterBenchmark(name.c_str(), [&p, n](benchmark::State &st) { run_traffic(st, p, n); })
            ->UseRealTime();
    }
}

} // namespace lqbench
