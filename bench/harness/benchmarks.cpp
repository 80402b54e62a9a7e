// benchmarks.cpp — the libquat, peer and memory-limit benchmarks.
#include "benchmarks.h"

#include "inputs.h"
#include "lq_calls.h"
#include "peer_calls.h"

#include <benchmark/benchmark.h>
#include <libquat/libquat.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace lqbench {

namespace {

template <typename T> const char *prec_name();
template <> const char *prec_name<float>() { return "f"; }
template <> const char *prec_name<double>() { return "d"; }

// The timing loop around one batch call. ClobberMemory keeps the
// compiler from assuming anything about the arrays between calls.
template <typename Call> void time_calls(benchmark::State &st, std::size_t n, std::size_t bytes, Call &&call)
{
    for (auto _ : st) {
        call();
        benchmark::ClobberMemory();
    }
    st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(n));
    st.SetBytesProcessed(std::int64_t(st.iterations()) * std::int64_t(bytes));
    st.counters["n"] = double(n);
}

template <typename T> std::size_t op_bytes(Op op, std::size_t n)
{
    const OpInfo &info = op_info(op);
    return std::size_t(info.reals_in + info.reals_out) * sizeof(T) * n;
}

template <typename T> void run_libquat(benchmark::State &st, Op op, lq_isa isa, std::size_t n)
{
    if (lq_isa_force(isa) != LQ_OK || lq_isa_active() != isa) {
        st.SkipWithError("could not force the ISA");
        return;
    }
    Inputs<T> &in = inputs_for<T>(op, n);
    with_lq_call(op, in, [&](auto call) {
        if (call() != LQ_OK) {
            st.SkipWithError("the batch call did not return LQ_OK");
            return;
        }
        time_calls(st, n, op_bytes<T>(op, n), call);
    });
}

template <typename T> void run_peer(benchmark::State &st, Op op, const Peer<T> *peer, std::size_t n)
{
    Inputs<T> &in = inputs_for<T>(op, n);
    with_peer_call(op, *peer, in, [&](auto call) { time_calls(st, n, op_bytes<T>(op, n), call); });
}

// Buffers of the memory-limit benchmark, kept between its repetitions.
Array<unsigned char> g_src, g_dst;

template <typename T> void run_memcpy(benchmark::State &st, Op op, std::size_t n)
{
    release_inputs();
    // The operation reads reals_in and writes reals_out numbers per
    // element; memcpy of half their sum reads and writes that many bytes.
    const std::size_t bytes = op_bytes<T>(op, n) / 2;
    if (g_src.size() != bytes) {
        g_src = Array<unsigned char>();
        g_dst = Array<unsigned char>();
        g_src = Array<unsigned char>(bytes);
        g_dst = Array<unsigned char>(bytes);
        std::memset(g_src.data(), 0x5a, bytes);
    }
    unsigned char *dst = g_dst.data();
    const unsigned char *src = g_src.data();
    time_calls(st, n, 2 * bytes, [=] { std::memcpy(dst, src, bytes); });
}

} // namespace

template <typename T> void register_group(Op op, std::size_t n, bool with_peers)
{
    const std::string tail = std::string("/") + op_info(op).name + "/" + prec_name<T>() + "/";
    const std::string ns = std::to_string(n);
    const unsigned supported = lq_isa_supported();
    for (int i = 0; i < LQ_ISA_COUNT; ++i) {
        if (!(supported & (1u << i)))
            continue;
        lq_isa isa = static_cast<lq_isa>(i);
        std::string name = "lq" + tail + lq_isa_name(isa) + "/" + ns;
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State &st) { run_libquat<T>(st, op, isa, n); })
            ->UseRealTime();
    }
    const Peer<T> *list[kMaxPeers];
    int count = with_peers ? peers<T>(list) : 0;
    for (int k = 0; k < count; ++k) {
        const Peer<T> *p = list[k];
        // Register only what the peer has ("—" in the table otherwise).
        if (!has_peer_op(op, *p))
            continue;
        std::string name = std::string("peer/") + p->name + tail + ns;
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State &st) { run_peer<T>(st, op, p, n); })
            ->UseRealTime();
    }
#ifdef LQ_BENCH_MOVES
    if constexpr (std::is_same_v<T, float>)
        register_traffic(op, n);
#endif
    std::string name = "memcpy" + tail + ns;
    benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State &st) { run_memcpy<T>(st, op, n); })
        ->UseRealTime();
}

// Every peer of precision suffix sfx, in benchmark order (peer_calls.h).
#define LQ_BENCH_ALL_PEERS(sfx)                                                                                  \
    {                                                                                                            \
        lq_peer_plainc_##sfx(), lq_peer_eigen_##sfx(), lq_peer_glm_##sfx(), lq_peer_cglm_##sfx(),                \
            lq_peer_plainc_scalar_##sfx(), lq_peer_eigen_scalar_##sfx(), lq_peer_glm_scalar_##sfx(),             \
            lq_peer_cglm_scalar_##sfx(), lq_peer_plainc_base_##sfx(), lq_peer_eigen_base_##sfx(),                \
            lq_peer_glm_base_##sfx(), lq_peer_cglm_base_##sfx()                                                  \
    }

// The non-NULL entries of `all` into `out`; returns their count.
template <typename T> static int present_peers(const Peer<T> *const (&all)[kMaxPeers], const Peer<T> *out[kMaxPeers])
{
    int k = 0;
    for (const Peer<T> *p : all)
        if (p)
            out[k++] = p;
    return k;
}

template <> int peers<float>(const Peer<float> *out[kMaxPeers])
{
    const Peer<float> *const all[kMaxPeers] = LQ_BENCH_ALL_PEERS(f);
    return present_peers<float>(all, out);
}

template <> int peers<double>(const Peer<double> *out[kMaxPeers])
{
    const Peer<double> *const all[kMaxPeers] = LQ_BENCH_ALL_PEERS(d);
    return present_peers<double>(all, out);
}

template void register_group<float>(Op, std::size_t, bool);
template void register_group<double>(Op, std::size_t, bool);

} // namespace lqbench
