// moves.cpp — registers rotate's data movement alone (moves_body.inc) at
// every x86 SIMD ISA the CPU has, at n = 1000 (the arrays in L1, where
// the table's rotate target is set): the floor under the kernel's time
// before any arithmetic; and, where the CPU has AVX2, the issue rate of
// 256-bit arithmetic and shuffles (pipes_avx2.c), in ns per operation.
#include "benchmarks.h"
#include "inputs.h"
#include "moves.h"

#include <benchmark/benchmark.h>
#include <libquat/libquat.h>

#include <cstdint>
#include <string>

namespace lqbench {

namespace {

using MovesFn = void (*)(const float *, float *, std::size_t);

void run_moves(benchmark::State &st, MovesFn fn, std::size_t n)
{
    Array<float> in(3 * n), out(3 * n);
    for (std::size_t i = 0; i < 3 * n; ++i)
        in.data()[i] = float(i % 97) * 0.01f;
    for (auto _ : st) {
        fn(in.data(), out.data(), n);
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
    st.counters["n"] = double(n);
}

void run_pipes(benchmark::State &st, int kind, std::size_t passes)
{
    for (auto _ : st)
        lq_pipes_avx2(kind, passes);
    st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(LQ_PIPES_PER_PASS * passes));
    st.counters["n"] = double(LQ_PIPES_PER_PASS * passes);
}

} // namespace

void register_moves()
{
    const std::size_t n = 1024; // whole pairs of blocks at every ISA
    const struct {
        lq_isa isa;
        MovesFn fn;
    } kinds[] = {{LQ_ISA_SSE2, lq_moves_rotate_sse2},
                 {LQ_ISA_AVX2, lq_moves_rotate_avx2},
                 {LQ_ISA_AVX512, lq_moves_rotate_avx512}};
    for (const auto &k : kinds) {
        if (!(lq_isa_supported() & (1u << k.isa)))
            continue;
        const std::string name = std::string("limit/moves/rotate/f/") + lq_isa_name(k.isa) + "/" + std::to_string(n);
        const MovesFn fn = k.fn;
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State &st) { run_moves(st, fn, n); })
            ->UseRealTime();
    }
    if (!(lq_isa_supported() & (1u << LQ_ISA_AVX2)))
        return;
    const std::size_t passes = 1000;
    const struct {
        const char *name;
        int kind;
    } mixes[] = {{"arith", LQ_PIPES_ARITH}, {"shuffle", LQ_PIPES_SHUFFLE}, {"mixed", LQ_PIPES_MIXED}};
    for (const auto &m : mixes) {
        const std::string name = std::string("limit/pipes/avx2/") + m.name + "/" + std::to_string(LQ_PIPES_PER_PASS * passes);
        const int kind = m.kind;
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State &st) { run_pipes(st, kind, passes); })
            ->UseRealTime();
    }
}

} // namespace lqbench
