#!/usr/bin/env python3
"""Turn lq_bench's Google Benchmark JSON output into the benchmark table.

    make_table.py RESULTS.json [--time cpu|real]

Rows: operation x precision x n. Columns: libquat ns/element at every ISA
measured, the best peer (Eigen, GLM, cglm, the plain C loop) and its
ns/element, ratio = best peer / best libquat (> 1: libquat is faster), the
issue's target for that row (PASS/MISS), whether libquat's scalar ISA is no
slower than the best peer's scalar code (the "-scalar" peers: the same
peers built with the compiler's vectorisers off) and than that code at
libquat's own baseline instruction set (the "-base" peers), and the
fraction of the memory limit reached
(memcpy ns/element / best libquat ns/element). Times are medians over the
repetitions, divided by n. Standard library only.
"""
import argparse
import json
import sys

OPS = ["rotate", "rotate_soa", "rotate_each", "mul", "mul_soa", "normalize", "slerp", "nlerp",
       "sample_track", "to_mat3", "mat3_to_quat", "from_euler", "to_euler", "transform_points"]
ISAS = ["scalar", "sse2", "avx2", "avx512", "neon"]
PEERS = ["eigen", "glm", "cglm", "c-loop"]
SCALAR_PEERS = [q + "-scalar" for q in PEERS]
BASE_PEERS = [q + "-base" for q in PEERS]

# The targets: (op, precision) -> list of (kind, bound, sizes or None
# for every n). kind "ratio": best peer / best libquat >= bound; "mem":
# memcpy / libquat >= bound.
TARGETS = {
    ("rotate", "f"): [("ratio", 3.0, {1000}), ("mem", 0.85, {10000000})],
    ("rotate_each", "f"): [("ratio", 2.0, None)],
    ("mul", "f"): [("ratio", 1.5, None)],
    ("mul_soa", "f"): [("ratio", 2.5, None)],
    ("slerp", "f"): [("ratio", 8.0, None)],
    ("nlerp", "f"): [("ratio", 3.0, None)],
    ("to_mat3", "f"): [("ratio", 2.0, None)],
    ("normalize", "f"): [("ratio", 2.0, None)],
    ("from_euler", "f"): [("ratio", 2.0, None)],
    ("rotate", "d"): [("ratio", 1.3, None)],
}


def peer_times(t, names, op, p, n):
    """ns per element of each peer in `names` measured for op/p/n."""
    times = {q: t.get("peer/%s/%s/%s/%d" % (q, op, p, n)) for q in names}
    return {q: v / n for q, v in times.items() if v is not None}


def compare_scalar(op, p, n, scalar, speers, misses):
    """libquat's scalar ISA against the best of `speers` (name -> ns):
    the cell for the table, and the row appended to `misses` when slower."""
    if scalar is None or not speers:
        return "—"
    best = min(speers, key=speers.get)
    if scalar <= speers[best]:
        return "PASS"
    misses.append("%s/%s n=%s (%.2f×)" % (op, p, fmt_n(n), scalar / speers[best]))
    return "MISS (%.2f×)" % (scalar / speers[best])


def limit_rows(t, *prefix):
    """The limit/<prefix...>/<rest...>/<n> rows of t as (rest fields, n,
    ns per element), sorted by name."""
    head = ["limit"] + list(prefix)
    for k in sorted(t):
        f = k.split("/")
        if f[:len(head)] == head and len(f) > len(head) and f[-1].isdigit():
            yield f[len(head):-1], int(f[-1]), t[k] / int(f[-1])


def divider_line(t):
    """The divider's throughput rows (limit/<divide|sqrt>/<f|d>/<ops>) as
    "divide f 0.67, sqrt f 1.21, ...", or "" when none were run."""
    times = {}
    for kind in ("divide", "sqrt"):
        for rest, _, ns in limit_rows(t, kind):
            times[(rest[0], kind)] = ns
    return ", ".join("%s %s %s" % (kind, p, fmt_ns(times[(p, kind)]))
                     for p in ("f", "d") for kind in ("divide", "sqrt") if (p, kind) in times)


def moves_line(t):
    """Rotate's data movement alone (limit/moves/rotate/f/<isa>/<n>) as
    "sse2 0.347, avx2 0.199, ..." ns per vector, or "" when not run."""
    times = {rest[0]: ns for rest, _, ns in limit_rows(t, "moves", "rotate", "f")}
    return ", ".join("%s %s" % (isa, fmt_ns(times[isa])) for isa in ISAS if isa in times)


def pipes_line(t):
    """The issue rate of 256-bit operations (limit/pipes/avx2/<kind>/<n>)
    as "arith 0.070, shuffle 0.070, mixed 0.070" ns per operation, or ""
    when not run."""
    times = {rest[1]: ns for rest, _, ns in limit_rows(t, "pipes") if len(rest) == 2}
    return ", ".join("%s %s" % (k, fmt_ns(times[k])) for k in ("arith", "shuffle", "mixed") if k in times)


def traffic_line(t):
    """The streamed operations' traffic alone (limit/traffic/<op>/f/<n>)
    beside libquat's best time for the same row and, where the row has a
    ratio target, the time that target needs: "" when none were run."""
    parts = []
    for (op, p), n, floor in ((r, n, ns) for r, n, ns in limit_rows(t, "traffic") if len(r) == 2):
        lq = [t[q] / n for q in ("lq/%s/%s/%s/%d" % (op, p, isa, n) for isa in ISAS) if q in t]
        peers = peer_times(t, PEERS, op, p, n)
        s = "%s %s" % (op, fmt_ns(floor))
        if lq:
            s += " (libquat %s, %.0f%%" % (fmt_ns(min(lq)), 100 * floor / min(lq))
            for kind, bound, only in TARGETS.get((op, p), []):
                if kind == "ratio" and (only is None or n in only) and peers:
                    s += "; the ≥%g× target needs %s" % (bound, fmt_ns(min(peers.values()) / bound))
            s += ")"
        parts.append(s)
    return "; ".join(parts)


def load(path, field):
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        sys.exit("make_table.py: cannot read %s: %s" % (path, e.strerror))
    except ValueError as e:
        sys.exit("make_table.py: %s is not Google Benchmark JSON output (%s)" % (path, e))
    if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
        sys.exit("make_table.py: %s is not Google Benchmark JSON output (no \"benchmarks\" list)" % path)
    medians, singles = {}, {}
    for b in data["benchmarks"]:
        if not isinstance(b, dict) or b.get("error_occurred") or "name" not in b:
            continue
        name = b.get("run_name", b["name"])
        if name.endswith("/real_time"):
            name = name[: -len("/real_time")]
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}.get(b.get("time_unit", "ns"))
        if scale is None or not isinstance(b.get(field), (int, float)):
            continue
        t = b[field] * scale
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = t
        else:
            singles.setdefault(name, []).append(t)
    for name, ts in singles.items():  # runs without repetitions
        if name not in medians:
            ts.sort()
            medians[name] = ts[len(ts) // 2]
    return data.get("context", {}), medians


def fmt_ns(x):
    if x is None:
        return "—"
    if x >= 100:
        return "%.0f" % x
    if x >= 10:
        return "%.1f" % x
    if x >= 1:
        return "%.2f" % x
    return "%.3f" % x


def fmt_n(n):
    return {1000: "1e3", 100000: "1e5", 10000000: "1e7"}.get(n, str(n))


def render(rows, headers, out):
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headers)]
    line = "| " + " | ".join(h.ljust(w) for h, w in zip(headers, widths)) + " |"
    out.write(line + "\n")
    out.write("|" + "|".join("-" * (w + 2) for w in widths) + "|\n")
    for r in rows:
        out.write("| " + " | ".join(c.ljust(w) for c, w in zip(r, widths)) + " |\n")


def judge(op, p, n, ratio, frac):
    """The issue's verdicts for one row ("≥3×: PASS", ...) from its ratio
    to the best peer and its fraction of the memory limit."""
    verdicts = []
    for kind, bound, only in TARGETS.get((op, p), []):
        if only is not None and n not in only:
            continue
        if kind == "ratio":
            ok = ratio is not None and ratio >= bound
            verdicts.append("≥%g×: %s" % (bound, "PASS" if ok else "MISS"))
        else:
            ok = frac is not None and frac >= bound
            verdicts.append("≥%d%% mem: %s" % (round(bound * 100), "PASS" if ok else "MISS"))
    return verdicts


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results")
    ap.add_argument("--time", choices=["cpu", "real"], default="cpu",
                    help="which Google Benchmark time to report (default: cpu, robust on a shared machine)")
    args = ap.parse_args()
    ctx, t = load(args.results, "cpu_time" if args.time == "cpu" else "real_time")
    if not t:
        sys.exit("make_table.py: no benchmark results in " + args.results)

    divider = divider_line(t)
    moves = moves_line(t)
    pipes = pipes_line(t)
    traffic = traffic_line(t)
    t = {k: v for k, v in t.items() if k.split("/")[0] in ("lq", "peer", "memcpy") and k.rsplit("/", 1)[-1].isdigit()}
    if not t:
        sys.exit("make_table.py: no lq_bench results in " + args.results)
    sizes = sorted({int(k.rsplit("/", 1)[1]) for k in t})
    isas = [i for i in ISAS if any(k.startswith("lq/") and k.split("/")[3] == i for k in t)]
    out = sys.stdout
    out.write("libquat batch kernels vs peers: ns per element (%s time, median of the repetitions / n)\n"
              % args.time)
    out.write("  mode %s; CPU: %s x %s MHz; load average at start %s\n" % (
        ctx.get("lq_mode", "?"), ctx.get("num_cpus", "?"), ctx.get("mhz_per_cpu", "?"),
        ", ".join("%.1f" % x for x in ctx.get("load_avg", [])) or "?"))
    out.write("  libquat: %s\n" % ctx.get("lq_libquat_flags", "?"))
    out.write("  peers (Eigen 3.4, GLM 0.9.9, cglm 0.8.8, plain C loop): %s, per-target on their files only\n"
              % ctx.get("lq_peer_flags", "?"))
    out.write("  compilers: %s; ISAs measured: %s\n" % (ctx.get("lq_compilers", "?"), " ".join(isas)))
    out.write("  peer check: %s\n" % ctx.get("lq_peer_check", "?"))
    if divider:
        out.write("  divider (ns per scalar operation, independent operations): %s\n" % divider)
    out.write("  ratio = best peer / best libquat (> 1: libquat faster); mem = memcpy of the bytes the op\n"
              "  moves (in + out) / best libquat, i.e. the fraction of the memory-bandwidth limit reached;\n"
              "  sse2→avx2 = SSE2 time / AVX2 time; scalar≤peer: libquat's scalar ISA no slower than the\n"
              "  best peer's scalar code (the peers built with their vectorisers and their own SIMD off,\n"
              "  \"-scalar\"; the factor is libquat scalar / that peer); scalar≤base: the same against that code\n"
              "  built for the baseline x86-64 libquat's scalar ISA runs on (no FMA, no VEX; \"-base\"). Targets (issue): rotate ≥3× at 1e3 and ≥85% mem at 1e7, rotate_each ≥2×,\n"
              "  mul ≥1.5×, mul_soa ≥2.5×, slerp ≥8×, nlerp ≥3×, to_mat3/normalize/from_euler ≥2×,\n"
              "  double rotate ≥1.3× (float unless noted, every n unless noted). — : not measured / none.\n\n")

    headers = ["op", "p", "n"] + isas + ["best peer", "peer ns", "ratio", "target", "scalar≤peer",
                                          "scalar≤base",
                                          "memcpy ns", "mem", "sse2→avx2"]
    rows, peer_rows, misses, soa_notes, scalar_misses, avx2_lines = [], [], [], [], [], []
    base_misses = []
    for op in OPS:
        for p in ("f", "d"):
            for n in sizes:
                lq = {i: t.get("lq/%s/%s/%s/%d" % (op, p, i, n)) for i in isas}
                if all(v is None for v in lq.values()):
                    continue
                lq = {i: (v / n if v is not None else None) for i, v in lq.items()}
                best_lq = min(v for v in lq.values() if v is not None)
                peers = peer_times(t, PEERS, op, p, n)
                mem = t.get("memcpy/%s/%s/%d" % (op, p, n))
                mem = mem / n if mem is not None else None
                best_peer = min(peers, key=peers.get) if peers else None
                speers = peer_times(t, SCALAR_PEERS, op, p, n)
                ratio = peers[best_peer] / best_lq if best_peer else None
                frac = mem / best_lq if mem is not None else None
                verdicts = judge(op, p, n, ratio, frac)
                misses += ["%s/%s n=%s %s" % (op, p, fmt_n(n), v) for v in verdicts if v.endswith("MISS")]
                if lq.get("avx2") is not None and best_lq < lq["avx2"] and best_peer:
                    # What a CPU with AVX2 but not AVX-512 runs (the reference machine).
                    r2 = peers[best_peer] / lq["avx2"]
                    a2 = judge(op, p, n, r2, mem / lq["avx2"] if mem is not None else None)
                    avx2_lines += ["%s/%s n=%s %.2f× %s" % (op, p, fmt_n(n), r2, v) for v in a2]
                scalar = lq.get("scalar")
                scalar_ok = compare_scalar(op, p, n, scalar, speers, scalar_misses)
                bpeers = peer_times(t, BASE_PEERS, op, p, n)
                base_ok = compare_scalar(op, p, n, scalar, bpeers, base_misses)
                sse_avx = "—"
                if lq.get("sse2") and lq.get("avx2"):
                    sse_avx = "%.2f" % (lq["sse2"] / lq["avx2"])
                rows.append([op, p, fmt_n(n)] + [fmt_ns(lq[i]) for i in isas] + [
                    best_peer or "—", fmt_ns(peers.get(best_peer)) if best_peer else "—",
                    "%.2f" % ratio if ratio is not None else "—", ", ".join(verdicts) or "—", scalar_ok, base_ok,
                    fmt_ns(mem), "%.0f%%" % (100 * frac) if frac is not None else "—", sse_avx])
                peer_rows.append([op, p, fmt_n(n)] + [fmt_ns(peers.get(q)) for q in PEERS] + [fmt_ns(best_lq)] +
                                 [fmt_ns(speers.get(q)) for q in SCALAR_PEERS] + [fmt_ns(scalar)] +
                                 [fmt_ns(bpeers.get(q)) for q in BASE_PEERS])
                if op in ("mul_soa", "rotate_soa"):
                    aos = op.replace("_soa", "")
                    aos_peers = [t.get("peer/%s/%s/%s/%d" % (q, aos, p, n)) for q in PEERS]
                    aos_peers = [v / n for v in aos_peers if v is not None]
                    if aos_peers:
                        soa_notes.append("%s/%s n=%s: %.2f× against the best AoS peer (%s ns), which is what "
                                         "users of Eigen/GLM/cglm write" % (op, p, fmt_n(n),
                                                                            min(aos_peers) / best_lq,
                                                                            fmt_ns(min(aos_peers))))
    render(rows, headers, out)
    out.write("\nPeers, ns per element (best libquat for reference), then the peers' scalar code beside\n"
              "libquat's scalar ISA, then that code at the baseline instruction set\n")
    render(peer_rows, ["op", "p", "n"] + PEERS + ["libquat"] + SCALAR_PEERS + ["lq scalar"] + BASE_PEERS, out)
    if soa_notes:
        out.write("\nSoA rows are compared above with the plain C SoA loop (no other peer has SoA forms);\n")
        for s in soa_notes:
            out.write("  " + s + "\n")
    out.write("\nTargets missed: %s\n" % ("none" if not misses else "; ".join(misses)))
    if avx2_lines:
        out.write("Targets with the AVX2 kernels alone (a CPU without AVX-512; ratio to the same peers): %s\n"
                  % "; ".join(avx2_lines))
    if moves:
        best_rotate = min(peer_times(t, PEERS, "rotate", "f", 1000).values(), default=None)
        out.write("Rotate's loads, transposes and stores alone (no arithmetic; float, n = 1024), ns per vector: %s%s\n"
                  % (moves, "" if best_rotate is None else
                     "; the ≥3× target at n = 1e3 needs ≤ %s in all" % fmt_ns(best_rotate / 3)))
    if pipes:
        out.write("256-bit operations issued, independent of each other (vmulps and vaddps; in-lane shuffles; "
                  "the two mixed 2:1), ns per operation: %s\n" % pipes)
    if traffic:
        out.write("Streamed traffic alone (the inputs read, the output written with whole-line streaming stores, "
                  "no arithmetic; float, n = 1e7), ns per element: %s\n" % traffic)
    out.write("Scalar path slower than the best peer's scalar code: %s\n"
              % ("none" if not scalar_misses else "; ".join(scalar_misses)))
    out.write("Scalar path slower than that code at the same (baseline) instruction set: %s\n"
              % ("none" if not base_misses else "; ".join(base_misses)))


if __name__ == "__main__":
    main()
