// divider.cpp — the hardware limit of the scalar rows that divide: how
// many scalar divisions and square roots the core completes per ns when
// nothing waits for them (throughput, not latency). The scalar path's
// normalize, nlerp, to_mat3 and mat3_to_quat divide where the peers
// multiply by a reciprocal or assume a unit quaternion (bench/README,
// "The divider"); these rows say what each extra division costs here.
//
// kChains independent chains, x <- c / x and x <- sqrt(x + c), so that
// every operation's input is ready long before the unit is free. An empty
// asm statement per value keeps it a scalar register the compiler cannot
// pack into vector division (this file is also built without math errno,
// so sqrt is one instruction, as in libquat).
#include "benchmarks.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <string>

namespace lqbench {

namespace {

constexpr int kChains = 8;
constexpr int kSteps = 1000;

template <typename T> inline void keep_in_register(T &x)
{
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
    __asm__ volatile("" : "+x"(x));
#elif defined(__GNUC__) && defined(__aarch64__)
    __asm__ volatile("" : "+w"(x));
#else
    benchmark::DoNotOptimize(x);
#endif
}

// Root: the chains take square roots, else divisions (a template
// parameter, so the timed loop holds one kind of operation).
template <typename T, bool Root> void run_divider(benchmark::State &st)
{
    T x[kChains];
    const T c = T(1.7);
    for (int k = 0; k < kChains; ++k)
        x[k] = T(1.25) + T(k) / T(16);
    for (auto _ : st) {
        for (int s = 0; s < kSteps; ++s) {
            for (int k = 0; k < kChains; ++k) {
                // c / x alternates between two values; sqrt(x + c) tends
                // to an irrational fixed point: full-width operands.
                x[k] = Root ? std::sqrt(x[k] + c) : c / x[k];
                keep_in_register(x[k]);
            }
        }
    }
    for (int k = 0; k < kChains; ++k)
        benchmark::DoNotOptimize(x[k]);
    st.SetItemsProcessed(std::int64_t(st.iterations()) * kSteps * kChains);
    st.counters["n"] = double(kSteps * kChains);
}

} // namespace

void register_divider()
{
    const std::string n = std::to_string(kSteps * kChains);
    const struct {
        const char *name;
        void (*run)(benchmark::State &);
    } rows[] = {{"divide/f/", run_divider<float, false>},
                {"sqrt/f/", run_divider<float, true>},
                {"divide/d/", run_divider<double, false>},
                {"sqrt/d/", run_divider<double, true>}};
    for (const auto &r : rows)
        benchmark::RegisterBenchmark(("limit/" + std::string(r.name) + n).c_str(), r.run)->UseRealTime();
}

} // namespace lqbench
