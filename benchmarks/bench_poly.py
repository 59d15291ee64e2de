#!/usr/bin/env python3
"""walker.poly against numpy, measured in one run; prints a markdown table of ratios.

    .venv/bin/python benchmarks/bench_poly.py [--blas-threads 1|default] [--out FILE]
                                              [--cpp-json FILE] [--repeat N]

Rows: single polynomials of degree 4, 12, 48 (walker.roots per call from Python vs
numpy.roots per call; time and the worst normwise backward error |p(z)|/sum|a_i||z|^i,
evaluated in longdouble), and 10^5 random quartics (walker.roots_batch with threads=0 and
threads=1 vs a numpy.roots loop and vs the fastest numpy way, numpy.linalg.eigvals on the
stacked (n, 4, 4) companion matrices). Times are medians of repeats (timeit style).

With --cpp-json FILE (from `build/cpp/benchmarks/bench_poly --benchmark_format=json`) the
C++ degree-4 time is compared with numpy.roots per call from Python as well.

numpy's eigenvalue path goes through LAPACK; the BLAS thread count is reported (threadpoolctl)
and can be limited in-process with --blas-threads 1. The whole script takes < ~2 minutes.
"""
from __future__ import annotations

import argparse
import re
import statistics
import time
from typing import Callable, Optional

import numpy as np

from bench_common import blas_limiter, emit, environment, fmt, load_google_benchmark, median_time
from walker import poly

EPS = float(np.finfo(np.float64).eps)


# --------------------------------------------------------------------------- measurement


def median_once(fn: Callable[[], object], *, repeat: int) -> float:
    """Median seconds of one call of a long-running fn (no inner loop)."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def backward_error_rows(C: np.ndarray, Z: np.ndarray) -> np.ndarray:
    """Worst per-root normwise backward error |p(z)|/sum|a_i||z|^i of each row, in longdouble
    (so that the float64 rounding of the evaluation does not mask the roots' error)."""
    Cl = np.asarray(C, dtype=np.longdouble)
    Zl = np.asarray(Z, dtype=np.clongdouble)
    az = np.abs(Zl)
    val = np.zeros_like(Zl)
    mag = np.zeros(Zl.shape, dtype=np.longdouble)
    for j in range(Cl.shape[1]):
        a = Cl[:, j:j + 1]
        val = val * Zl + a
        mag = mag * az + np.abs(a)
    return np.asarray(np.max(np.abs(val) / mag, axis=1), dtype=np.float64)


def companion_stack(C: np.ndarray) -> np.ndarray:
    """(n, d, d) companion matrices of the rows of C (descending), as numpy.roots builds them."""
    n, d1 = C.shape
    d = d1 - 1
    A = np.zeros((n, d, d))
    A[:, 0, :] = -C[:, 1:] / C[:, :1]
    idx = np.arange(1, d)
    A[:, idx, idx - 1] = 1.0
    return A


def random_polys(rng: np.random.Generator, n: int, degree: int) -> np.ndarray:
    C = rng.standard_normal((n, degree + 1))
    C[:, 0] = np.sign(C[:, 0]) * (0.5 + np.abs(C[:, 0]))
    return C


# --------------------------------------------------------------------------- C++ results


def load_cpp_degree4(path: str, pattern: str) -> list[tuple[str, float, Optional[float]]]:
    """(name, seconds per polynomial, max_backward_error counter in eps or None) of every
    google-benchmark entry whose name matches pattern."""
    rx = re.compile(pattern)
    return [(name, t, c.get("max_backward_error"))
            for name, t, c in load_google_benchmark(path, per_item=True) if rx.search(name)]


# --------------------------------------------------------------------------- main


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--blas-threads", choices=["1", "default"], default="default",
                    help="limit BLAS/LAPACK threads in-process with threadpoolctl (default: leave)")
    ap.add_argument("--cpp-json", metavar="FILE",
                    help="google-benchmark JSON of build/cpp/benchmarks/bench_poly")
    ap.add_argument("--cpp-name", default=r"^BM_Roots(Quartic|FreeFunctionQuartic)(/|$)",
                    help="regex selecting the C++ degree-4 single-polynomial benchmarks "
                         "(default: RootSolver::solve and roots() on quartics)")
    ap.add_argument("--out", metavar="FILE", help="also write the markdown report here")
    ap.add_argument("--repeat", type=int, default=5, help="timeit repeats (median reported)")
    ap.add_argument("--batch", type=int, default=100_000, help="number of quartics in the batch")
    args = ap.parse_args(argv)

    limiter = blas_limiter(args.blas_threads)

    t_start = time.perf_counter()
    rng = np.random.default_rng(12345)
    out: list[str] = []
    with limiter:
        out.append("# walker.poly vs numpy")
        out.append("")
        out.extend(environment(args.blas_threads))
        out.append(f"- times: median of {args.repeat} repeats; backward error = worst "
                   "|p(z)|/sum|a_i||z|^i over roots (and rows), in units of eps")
        out.append("")
        out.append("| case | walker | numpy | numpy / walker | walker bw [eps] | numpy bw [eps] |")
        out.append("|---|---:|---:|---:|---:|---:|")

        single_np: dict[int, float] = {}
        for degree in (4, 12, 48):
            polys = random_polys(rng, 64, degree)
            i = [0]

            def w_call() -> None:
                poly.roots(polys[i[0] & 63])
                i[0] += 1

            def n_call() -> None:
                np.roots(polys[i[0] & 63])
                i[0] += 1

            tw = median_time(w_call, repeat=args.repeat)
            tn = median_time(n_call, repeat=args.repeat)
            single_np[degree] = tn
            Zw = np.array([poly.roots(c) for c in polys])
            Zn = np.array([np.roots(c) for c in polys])
            bw, bn = backward_error_rows(polys, Zw).max(), backward_error_rows(polys, Zn).max()
            out.append(f"| degree {degree}, one call from Python (roots vs numpy.roots) | "
                       f"{fmt(tw)} | {fmt(tn)} | {tn / tw:.1f} | {bw / EPS:.2f} | {bn / EPS:.2f} |")

        n = args.batch
        C = random_polys(rng, n, 4)
        t_b0 = median_once(lambda: poly.roots_batch(C, threads=0), repeat=args.repeat)
        t_b1 = median_once(lambda: poly.roots_batch(C, threads=1), repeat=args.repeat)
        t_loop = median_once(lambda: [np.roots(c) for c in C], repeat=max(1, min(3, args.repeat)))
        t_eig = median_once(lambda: np.linalg.eigvals(companion_stack(C)), repeat=args.repeat)
        Zb = poly.roots_batch(C)
        Ze = np.linalg.eigvals(companion_stack(C))
        bw_b = backward_error_rows(C, Zb).max()
        bw_e = backward_error_rows(C, Ze).max()
        bw_l = backward_error_rows(C[:2000], np.array([np.roots(c) for c in C[:2000]])).max()
        bw_b2 = backward_error_rows(C[:2000], Zb[:2000]).max()
        out.append(f"| {n} quartics: roots_batch(threads=0) vs numpy.roots loop | {fmt(t_b0)} | "
                   f"{fmt(t_loop)} | {t_loop / t_b0:.1f} | {bw_b2 / EPS:.2f} | "
                   f"{bw_l / EPS:.2f} (first 2000) |")
        out.append(f"| {n} quartics: roots_batch(threads=1) vs numpy.roots loop | {fmt(t_b1)} | "
                   f"{fmt(t_loop)} | {t_loop / t_b1:.1f} | {bw_b2 / EPS:.2f} | "
                   f"{bw_l / EPS:.2f} (first 2000) |")
        out.append(f"| {n} quartics: roots_batch(threads=0) vs eigvals(stacked companions) | "
                   f"{fmt(t_b0)} | {fmt(t_eig)} | {t_eig / t_b0:.1f} | {bw_b / EPS:.2f} | "
                   f"{bw_e / EPS:.2f} |")
        out.append(f"| {n} quartics: roots_batch(threads=1) vs eigvals(stacked companions) | "
                   f"{fmt(t_b1)} | {fmt(t_eig)} | {t_eig / t_b1:.1f} | {bw_b / EPS:.2f} | "
                   f"{bw_e / EPS:.2f} |")
        out.append(f"| {n} quartics: per polynomial, roots_batch(threads=1) vs eigvals | "
                   f"{fmt(t_b1 / n)} | {fmt(t_eig / n)} | {t_eig / t_b1:.1f} | | |")

        if args.cpp_json:
            found = load_cpp_degree4(args.cpp_json, args.cpp_name)
            if not found:
                out.append(f"| C++ degree 4: no benchmark in {args.cpp_json} matches "
                           f"{args.cpp_name!r} | | | | | |")
            for name, tc, bwc in found:
                bws = f"{bwc:.2f} (C++ sample)" if bwc is not None else ""
                out.append(f"| C++ `{name}` (degree 4, per polynomial) vs numpy.roots per call "
                           f"from Python | {fmt(tc)} | {fmt(single_np[4])} | "
                           f"{single_np[4] / tc:.1f} | {bws} | |")
        out.append("")
        out.append(f"numpy / walker > 1 means walker is faster. Total benchmark time: "
                   f"{time.perf_counter() - t_start:.1f} s.")

    emit(out, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
