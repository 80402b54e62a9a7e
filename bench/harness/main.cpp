// main.cpp — lq_bench: libquat's batch kernels × ISA × size against the
// peers and the memory limit, as Google Benchmark runs. bench/make_table.py
// turns the JSON output into the table.
//
//   lq_bench [--quick | --full] [Google Benchmark flags...]
//
// Modes (also LQ_BENCH_MODE=quick|full; the flag wins): quick (default)
// runs n = 1000 and 100000, a few minutes; full adds n = 10000000, where
// five repetitions of the scalar-only kernels (slerp, track sampling,
// Euler angles) at every ISA take most of half an hour on a loaded
// two-core machine.
// Defaults passed to Google Benchmark unless given on the command line:
// 5 repetitions, aggregates only (the table reads the medians), and a
// short minimum time per repetition (the medians of five short runs are
// steadier on a shared machine than one long run).
#include "benchmarks.h"
#include "build_info.h"
#include "ops.h"

#include <benchmark/benchmark.h>
#include <libquat/libquat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>


namespace {

bool starts_with(const char *s, const char *prefix)
{
    return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

// The peers are compiled for x86-64-v3; on a CPU without it they would
// fault, so they are left out (and the table prints "—").
bool cpu_runs_peers()
{
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    __builtin_cpu_init();
    // The x86-64-v3 features both gcc and clang can query (every CPU with
    // these has the rest of the level: F16C, LZCNT, MOVBE).
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
           __builtin_cpu_supports("bmi2");
#else
    return true;
#endif
}

std::string isa_list()
{
    std::string s;
    unsigned m = lq_isa_supported();
    for (int i = 0; i < LQ_ISA_COUNT; ++i)
        if (m & (1u << i))
            s += std::string(s.empty() ? "" : " ") + lq_isa_name(static_cast<lq_isa>(i));
    return s;
}

} // namespace

int main(int argc, char **argv)
{
    bool quick = true;
    if (const char *mode = std::getenv("LQ_BENCH_MODE")) {
        if (std::strcmp(mode, "full") == 0) {
            quick = false;
        } else if (std::strcmp(mode, "quick") != 0 && *mode) {
            std::fprintf(stderr, "lq_bench: LQ_BENCH_MODE must be quick or full, not \"%s\"\n", mode);
            return 2;
        }
    }
    std::vector<char *> args = {argv[0]};
    std::vector<std::string> defaults = {"--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true",
                                         "--benchmark_min_time=0.05"};
    std::vector<char *> user;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--quick") == 0) {
            quick = true;
        } else if (std::strcmp(argv[i], "--full") == 0) {
            quick = false;
        } else {
            user.push_back(argv[i]);
            for (std::string &d : defaults)
                if (!d.empty() && starts_with(argv[i], d.substr(0, d.find('=')).c_str()))
                    d.clear();
        }
    }
    for (std::string &d : defaults)
        if (!d.empty())
            args.push_back(&d[0]);
    args.insert(args.end(), user.begin(), user.end());
    int bargc = int(args.size());
    args.push_back(nullptr);
    benchmark::Initialize(&bargc, args.data());
    if (benchmark::ReportUnrecognizedArguments(bargc, args.data()))
        return 2;

    const bool with_peers = cpu_runs_peers();
    std::string check = with_peers ? lqbench::check_peers() : "skipped (the CPU lacks x86-64-v3)";
    std::fprintf(stderr, "peer check: %s\n", check.c_str());

    benchmark::AddCustomContext("lq_mode", quick ? "quick" : "full");
    benchmark::AddCustomContext("lq_libquat_flags", LQ_BENCH_LIBQUAT_FLAGS);
    benchmark::AddCustomContext("lq_peer_flags", LQ_BENCH_PEER_FLAGS);
    benchmark::AddCustomContext("lq_compilers", LQ_BENCH_COMPILERS);
    benchmark::AddCustomContext("lq_isa_supported", isa_list());
    benchmark::AddCustomContext("lq_peer_check", check);
    benchmark::AddCustomContext("lq_peers", with_peers ? "yes" : "no");

    std::vector<std::size_t> sizes = {1000, 100000};
    if (!quick)
        sizes.push_back(10000000);
    const lq_isa initial = lq_isa_active();
    for (std::size_t n : sizes)
        for (const lqbench::OpInfo &op : lqbench::kOps) {
            lqbench::register_group<float>(op.op, n, with_peers);
            lqbench::register_group<double>(op.op, n, with_peers);
        }
    lqbench::register_divider();
#ifdef LQ_BENCH_MOVES
    lqbench::register_moves();
#endif
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    (void)lq_isa_force(initial);
    return 0;
}
