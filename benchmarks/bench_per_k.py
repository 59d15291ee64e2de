"""The per-gain solve of a root-locus sweep and the two routes to a faster one: the ratio table
from bench_per_k's google-benchmark JSON (one run; see the header of bench_per_k.cpp).

  python benchmarks/bench_per_k.py --cpp-json build/bench/bench_per_k.json [--out FILE]

Rows, for the six-leg MSU machine (48 roots) and a random 14-leg model (96 roots):
* walker's eigenvalues-only QEP solve (companion assembly, scaling, balancing, QR) against
  Eigen's EigenSolver on the prebuilt companion (the peer);
* route (b), a small-matrix Hessenberg-QR: the Hessenberg reduction's share of the peer's solve
  and its Gflop/s, against this core's peak (printed from the CPU flags and clock);
* route (a), the block-arrow structure: one Newton correction of det Q(z) (tr Q^-1 Q') by the
  Schur complement against a dense complex LU, the cost of one Ehrlich-Aberth sweep (one
  correction per root) against the whole dense solve, and the measured warm-started Aberth step
  (evaluations per gain, accuracy, tracking failures) against the dense solve.
"""
from __future__ import annotations

import argparse
import os
import sys
from typing import Optional

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_common import emit, environment, fmt, google_benchmark_table, load_google_benchmark  # noqa: E402


def peak_gflops() -> Optional[tuple[float, str]]:
    """Double-precision peak of one core from /proc/cpuinfo: clock x flops per cycle (FMA on
    two 256-bit pipes: 16; AVX without FMA: 8; SSE2: 4). None when the file is unreadable."""
    try:
        with open("/proc/cpuinfo") as f:
            info = f.read()
    except OSError:
        return None
    mhz = [float(line.split(":")[1]) for line in info.splitlines() if line.startswith("cpu MHz")]
    flags = next((line for line in info.splitlines() if line.startswith("flags")), "")
    if not mhz:
        return None
    per_cycle = 16 if " fma" in flags and " avx2" in flags else (8 if " avx" in flags else 4)
    return mhz[0] / 1e3 * per_cycle, f"{mhz[0] / 1e3:.2f} GHz x {per_cycle} flops/cycle"


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cpp-json", required=True)
    ap.add_argument("--out")
    a = ap.parse_args(argv)
    t = {name: (sec, c) for name, sec, c in load_google_benchmark(a.cpp_json)}
    lines = ["# The per-gain solve and the two routes to a faster one (bench_per_k)", ""]
    lines += environment("unchanged")
    peak = peak_gflops()
    if peak:
        lines.append(f"- one core's double-precision peak: {peak[0]:.1f} Gflop/s ({peak[1]})")
    lines += ["", "| roots | ratio | value |", "|---:|---|---:|"]
    for n in (48, 96):
        def get(name: str, *args: int):
            key = "/".join([name, str(n), *map(str, args)])
            return t.get(key, (float("nan"), {}))
        walker_s, _ = get("BM_WalkerQepValues")
        eig_s, _ = get("BM_EigenSolverCompanion")
        hess_s, hess_c = get("BM_HessenbergReduction")
        arrow_s, arrow_c = get("BM_ArrowNewtonCorrection")
        dense_s, _ = get("BM_DenseNewtonCorrection")
        lines.append(f"| {n} | Eigen `EigenSolver` (companion, values) / walker `compute_affine` (values) | "
                     f"{eig_s / walker_s:.2f} ({fmt(eig_s)} vs {fmt(walker_s)}) |")
        gf = hess_c.get("flops", float("nan")) / 1e9
        share = f"{hess_s / eig_s:.0%} of the peer's solve, {gf:.1f} Gflop/s"
        if peak:
            share += f" = {gf / peak[0]:.0%} of peak"
        lines.append(f"| {n} | route (b): Hessenberg reduction ({fmt(hess_s)}) | {share} |")
        lines.append(f"| {n} | route (b): the QR iterations, the rest of the peer's solve | {fmt(eig_s - hess_s)} |")
        lines.append(f"| {n} | route (a): dense complex LU / arrow Schur complement, one Newton correction | "
                     f"{dense_s / arrow_s:.1f} ({fmt(dense_s)} vs {fmt(arrow_s)}; rel. deviation "
                     f"{arrow_c.get('max_rel_dev_vs_dense', float('nan')):.1e}) |")
        lines.append(f"| {n} | route (a): one Aberth sweep ({n} corrections) / walker's whole solve | "
                     f"{n * arrow_s / walker_s:.2f} |")
        for stride in (1, 10):
            ab_s, ab_c = get("BM_ArrowAberthStep", stride)
            lines.append(
                f"| {n} | route (a): warm-started Aberth, gain step {0.1 * stride:g} / walker's solve | "
                f"{ab_s / walker_s:.2f} ({fmt(ab_s)}; {ab_c.get('evals_per_gain', float('nan')):.0f} corrections "
                f"per gain, max rel. deviation {ab_c.get('max_rel_dev', float('nan')):.1e}, "
                f"{ab_c.get('mismatched', float('nan')):.0f} dense roots missed over the sample) |")
    lines += google_benchmark_table(a.cpp_json, "every entry")
    emit(lines, a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
