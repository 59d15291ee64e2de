#!/usr/bin/env python3
"""walker.hexapod / walker.linalg against numpy and scipy, measured in one run; prints a
markdown table of ratios.

    .venv/bin/python benchmarks/bench_hexapod.py [--blas-threads 1|default] [--out FILE]
                                                 [--cpp-json FILE ...] [--repeat N]

One fixed-seed six-leg model (n = 24 degrees of freedom, 48 roots), symmetric form at gain k:

* roots, one call from Python: walker.hexapod.characteristic_roots (eigenvalues only; includes
  assembling the matrices in C++) and walker.linalg.quadratic_eigen on the model's matrices,
  against numpy.linalg.eigvals on the companion matrix [[0, E], [-M^-1 K, -M^-1 D]] (built in
  numpy beforehand, not timed: the cheapest numpy way) and scipy.linalg.eig on the pencil
  [[0, E], [-K, -D]] - z [[E, 0], [0, M]] (QZ), each with its worst QEP backward error
  ||Q(z)x|| / ((|z|^2||M|| + |z|||D|| + ||K||)||x||) (2-norms, longdouble residual; x from
  walker's eigenvectors, from numpy.linalg.eig / scipy on the same linearisation);
* a 200-gain root sweep: walker.linalg.QuadraticEigenSolver.compute_affine (M's LU reused)
  against numpy eigvals of 200 prebuilt companion matrices;
* the isotropic-leg model (hexapod.md §5): IsotropicModel.roots (six quartics + pairs)
  against the full 48-root solve of the same machine (target >= 100x);
* frequency_response for 200 frequencies against a numpy.linalg.solve loop.

With --cpp-json FILE (google-benchmark JSON, e.g. from
`build/cpp/benchmarks/bench_qep --benchmark_format=json` and `.../bench_hexapod`; the option
may be repeated) every C++ entry is listed beside, as time per iteration.

numpy/scipy eigenvalue paths go through LAPACK; the BLAS thread count is reported
(threadpoolctl) and can be limited in-process with --blas-threads 1. Times are medians of
repeats (timeit style). The whole script takes well under 2 minutes.
"""
from __future__ import annotations

import argparse
import time
from typing import Optional

import numpy as np

from bench_common import blas_limiter, emit, environment, fmt, google_benchmark_table, load_google_benchmark, median_time
from walker import hexapod, linalg

EPS = float(np.finfo(np.float64).eps)
SEED = 20240607
K_GAIN = 30.0

# --------------------------------------------------------------------------- the model


def spd(rng: np.random.Generator, n: int, scale: float, cond: float) -> np.ndarray:
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    X = (Q * (scale * np.exp(rng.uniform(0.0, np.log(cond), n)))) @ Q.T
    return 0.5 * (X + X.T)


def six_leg_model(rng: np.random.Generator) -> hexapod.SmallMotionModel:
    """A random admissible six-leg model (the shape of tests/python/conftest.py's generator):
    body ~ 10 kg, legs with a PSD kinetic-energy block (A_i, A_i^*), A_i^0 ~ 3 kg, C_i ~ 1e4,
    B_i ~ 30, B_i^0 ~ 100, G_i ~ 3e3 (SI), feet on a rough 0.7 m x 0.5 m rectangle."""
    Q, _ = np.linalg.qr(rng.standard_normal((6, 6)))
    A = (Q * np.concatenate([rng.uniform(8, 12, 3), rng.uniform(0.1, 1, 3)])) @ Q.T
    rows = np.linspace(0.35, -0.35, 3)
    feet = np.array([[x, s * 0.25, -0.2] for x in rows for s in (1.0, -1.0)])
    feet += 0.03 * rng.standard_normal(feet.shape)
    legs = []
    for r in feet:
        X = rng.standard_normal((9, 9)) * np.sqrt(0.5 / 9)
        W = X @ X.T
        A = A + W[:6, :6]
        legs.append(hexapod.Leg(r=r, A=0.5 * (W[6:, 6:] + W[6:, 6:].T), A0=spd(rng, 3, 2, 3),
                                A_star=0.5 * W[6:, :6], B=spd(rng, 3, 20, 3),
                                B0=spd(rng, 3, 60, 3), C=spd(rng, 3, 1e4, 3),
                                G=spd(rng, 3, 2e3, 3)))
    return hexapod.SmallMotionModel(0.5 * (A + A.T), legs)


def companion(M: np.ndarray, D: np.ndarray, K: np.ndarray) -> np.ndarray:
    n = M.shape[0]
    C = np.zeros((2 * n, 2 * n))
    C[:n, n:] = np.eye(n)
    C[n:, :n] = -np.linalg.solve(M, K)
    C[n:, n:] = -np.linalg.solve(M, D)
    return C


def pencil(M: np.ndarray, D: np.ndarray, K: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    n = M.shape[0]
    E, Z = np.eye(n), np.zeros((n, n))
    return np.block([[Z, E], [-K, -D]]), np.block([[E, Z], [Z, M]])


def backward_error(M: np.ndarray, D: np.ndarray, K: np.ndarray, z: np.ndarray,
                   X: np.ndarray) -> float:
    """Worst ||Q(z)x|| / ((|z|^2||M|| + |z|||D|| + ||K||)||x||), residual in longdouble."""
    nM, nD, nK = (np.linalg.norm(A, 2) for A in (M, D, K))
    Ml, Dl, Kl = (np.asarray(A, dtype=np.longdouble) for A in (M, D, K))
    worst = 0.0
    for j, zj in enumerate(z):
        zl = np.clongdouble(zj)
        x = np.asarray(X[:, j], dtype=np.clongdouble)
        r = ((zl * zl) * Ml + zl * Dl + Kl) @ x
        den = (abs(zj) ** 2 * nM + abs(zj) * nD + nK) * np.linalg.norm(X[:, j])
        worst = max(worst, float(np.sqrt(np.sum(np.abs(r) ** 2))) / den)
    return worst


def best_block(M, D, K, z, V):
    """QEP eigenvectors from a linearisation's eigenvectors [x; zx]: the block (top or bottom)
    of smaller backward error, per column (Higham-Li-Tisseur recovery), for a fair peer."""
    n = M.shape[0]
    top, bot = V[:n], V[n:]
    out = np.empty_like(top)
    for j in range(V.shape[1]):
        bt = backward_error(M, D, K, z[j:j + 1], top[:, j:j + 1])
        bb = backward_error(M, D, K, z[j:j + 1], bot[:, j:j + 1])
        out[:, j] = top[:, j] if bt <= bb else bot[:, j]
    return out


def write_model(path: str, M: np.ndarray, D: np.ndarray, K0: np.ndarray, K1: np.ndarray,
                ks: np.ndarray) -> None:
    """The WALKER_BENCH_MODEL file bench_qep reads: int64 n, M, D, K0, K1 (column-major
    float64), int64 count, the gains."""
    with open(path, "wb") as f:
        np.array([M.shape[0]], dtype=np.int64).tofile(f)
        for X in (M, D, K0, K1):
            np.asfortranarray(X, dtype=np.float64).ravel(order="F").tofile(f)
        np.array([ks.size], dtype=np.int64).tofile(f)
        np.asarray(ks, dtype=np.float64).tofile(f)


# --------------------------------------------------------------------------- main


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--blas-threads", choices=["1", "default"], default="default",
                    help="limit BLAS/LAPACK threads in-process with threadpoolctl (default: leave)")
    ap.add_argument("--cpp-json", metavar="FILE", action="append", default=[],
                    help="google-benchmark JSON of build/cpp/benchmarks/bench_qep or "
                         "bench_hexapod (repeatable)")
    ap.add_argument("--out", metavar="FILE", help="also write the markdown report here")
    ap.add_argument("--repeat", type=int, default=5, help="timeit repeats (median reported)")
    ap.add_argument("--write-model", metavar="FILE",
                    help="only write the model and the sweep gains for bench_qep "
                         "(WALKER_BENCH_MODEL=FILE) and exit")
    args = ap.parse_args(argv)

    limiter = blas_limiter(args.blas_threads)

    import scipy
    import scipy.linalg

    t_start = time.perf_counter()
    rng = np.random.default_rng(SEED)
    out: list[str] = []
    with limiter:
        model = six_leg_model(rng)
        n = model.dimension
        M, D, K = model.matrices(K_GAIN)
        K0, K1 = model.stiffness()
        ks = np.linspace(0.0, 300.0, 200)  # the sweep (and bench_qep's gains)
        if args.write_model:
            write_model(args.write_model, M, D, K0, K1, ks)
            return 0
        C = companion(M, D, K)       # prebuilt, not timed
        PA, PB = pencil(M, D, K)     # prebuilt, not timed

        out.append("# walker.hexapod / walker.linalg vs numpy and scipy")
        out.append("")
        out.extend(environment(args.blas_threads, f", scipy {scipy.__version__}"))
        out.append(f"- model: six legs, seed {SEED}, n = {n} DOF, {2 * n} roots, gain k = "
                   f"{K_GAIN:g}, symmetric form; times: median of {args.repeat} repeats")
        out.append("- bw = worst QEP backward error ||Q(z)x|| / ((|z|²‖M‖ + |z|‖D‖ + ‖K‖)‖x‖) "
                   "over the roots (2-norms, longdouble residual), in units of eps")
        out.append("")
        out.append("| case | walker | peer | peer / walker | walker bw [eps] | peer bw [eps] |")
        out.append("|---|---:|---:|---:|---:|---:|")

        # --- one solve, eigenvalues only
        t_cr = median_time(lambda: hexapod.characteristic_roots(model, K_GAIN), repeat=args.repeat)
        t_qe = median_time(lambda: linalg.quadratic_eigen(M, D, K), repeat=args.repeat)
        t_np = median_time(lambda: np.linalg.eigvals(C), repeat=args.repeat)
        t_sp = median_time(lambda: scipy.linalg.eig(PA, PB, right=False), repeat=args.repeat)

        res = linalg.quadratic_eigen(M, D, K, eigenvectors=True)
        bw_w = backward_error(M, D, K, np.asarray(res.values), np.asarray(res.right))
        zn, Vn = np.linalg.eig(C)
        bw_n = backward_error(M, D, K, zn, best_block(M, D, K, zn, Vn))
        zs, Vs = scipy.linalg.eig(PA, PB)
        bw_s = backward_error(M, D, K, zs, best_block(M, D, K, zs, Vs))
        # the eigenvalues agree (multiset, as a sanity check of the comparison)
        from scipy.optimize import linear_sum_assignment
        zw = np.asarray(res.values)
        r_, c_ = linear_sum_assignment(np.abs(zw[:, None] - zs[None, :]))
        agree = float(np.max(np.abs(zw[r_] - zs[c_]) / np.abs(zw[r_])))

        def row(case: str, tw: float, tp: float, bw: str = "", bp: str = "") -> None:
            out.append(f"| {case} | {fmt(tw)} | {fmt(tp)} | {tp / tw:.2f} | {bw} | {bp} |")

        row("characteristic_roots(model, k) vs numpy.linalg.eigvals(prebuilt companion)",
            t_cr, t_np, f"{bw_w / EPS:.1f}", f"{bw_n / EPS:.1f}")
        row("quadratic_eigen(M, D, K) vs numpy.linalg.eigvals(prebuilt companion)",
            t_qe, t_np, f"{bw_w / EPS:.1f}", f"{bw_n / EPS:.1f}")
        row("characteristic_roots(model, k) vs scipy.linalg.eig(pencil) (QZ)",
            t_cr, t_sp, f"{bw_w / EPS:.1f}", f"{bw_s / EPS:.1f}")
        row("quadratic_eigen(M, D, K) vs scipy.linalg.eig(pencil) (QZ)",
            t_qe, t_sp, f"{bw_w / EPS:.1f}", f"{bw_s / EPS:.1f}")
        t_qz = median_time(lambda: linalg.quadratic_eigen(M, D, K, method="qz"),
                           repeat=args.repeat)
        row("quadratic_eigen(M, D, K, method='qz') vs scipy.linalg.eig(pencil) (QZ)",
            t_qz, t_sp)
        t_vec = median_time(lambda: linalg.quadratic_eigen(M, D, K, eigenvectors=True),
                            repeat=args.repeat)
        t_npv = median_time(lambda: np.linalg.eig(C), repeat=args.repeat)
        row("quadratic_eigen(..., eigenvectors=True) vs numpy.linalg.eig(prebuilt companion)",
            t_vec, t_npv)

        # --- a gain sweep
        solver = linalg.QuadraticEigenSolver(n)
        solver.set_mass_damping(M, D)

        def w_sweep() -> None:
            for k in ks:
                solver.compute_affine(K0, K1, float(k))

        Cs = [companion(M, D, K0 + k * K1) for k in ks]  # prebuilt, not timed

        def n_sweep() -> None:
            for Ck in Cs:
                np.linalg.eigvals(Ck)

        t_ws = median_time(w_sweep, repeat=args.repeat)
        t_ns = median_time(n_sweep, repeat=args.repeat)
        row(f"{len(ks)}-gain sweep: QuadraticEigenSolver.compute_affine vs eigvals of "
            f"{len(ks)} prebuilt companions", t_ws, t_ns)

        # --- isotropic model vs the full solve of the same machine
        leg = hexapod.IsotropicLeg(m=16.0 / 6.0, m0=1e3, c=5e4, beta=50.0, beta0=3e4,
                                   gamma=1.5e5)
        feet = np.array([[x, s * 0.25, -0.2] for x in (0.35, 0.0, -0.35) for s in (1.0, -1.0)])
        iso = hexapod.IsotropicModel(spd(rng, 6, 2.0, 10.0), feet, leg)
        full = iso.to_small_motion_model()
        t_iso = median_time(lambda: iso.roots(160.0), repeat=args.repeat)
        t_full = median_time(lambda: hexapod.characteristic_roots(full, 160.0),
                             repeat=args.repeat)
        row("isotropic model: IsotropicModel.roots (6 quartics + pairs) vs "
            "characteristic_roots of the same 24-DOF model", t_iso, t_full)

        # --- frequency response
        omega = np.logspace(-1, 3, 200)
        Mp, Dp, Kp = model.matrices(K_GAIN, form="paper")
        rhs = np.vstack([np.zeros((6, n - 6)), np.eye(n - 6)])

        def n_fr() -> None:
            for w in omega:
                np.linalg.solve(-w * w * Mp + 1j * w * Dp + Kp, rhs)

        t_fr = median_time(lambda: hexapod.frequency_response(model, K_GAIN, omega),
                           repeat=args.repeat)
        t_nfr = median_time(n_fr, repeat=args.repeat)
        row(f"frequency_response, {len(omega)} ω vs numpy.linalg.solve loop", t_fr, t_nfr)

        cpp: dict[str, float] = {}
        for path in args.cpp_json:
            cpp.update({name: tc for name, tc, _ in load_google_benchmark(path)})
        targets = []
        if "BM_QepSolverAffine" in cpp and "BM_PeerEigenSolver" in cpp:
            targets.append(("C++ assembly + roots (QuadraticEigenSolver::compute_affine) / "
                            "Eigen EigenSolver on the prebuilt companion", "≤ 1.1",
                            cpp["BM_QepSolverAffine"] / cpp["BM_PeerEigenSolver"]))
            targets.append(("numpy.linalg.eigvals(prebuilt companion) from Python / C++ "
                            "compute_affine, per solve, same matrices (WALKER_BENCH_MODEL)",
                            "≥ 1", (t_ns / len(ks)) / cpp["BM_QepSolverAffine"]))
        if "BM_FullQepAffine/6" in cpp and "BM_IsotropicRoots/6" in cpp:
            targets.append(("C++ full 48-root solve / isotropic roots (6 quartics + pairs)",
                            "≥ 100", cpp["BM_FullQepAffine/6"] / cpp["BM_IsotropicRoots/6"]))
        targets.append(("Python characteristic_roots(full) / IsotropicModel.roots", "≥ 100",
                        t_full / t_iso))
        out.append("")
        out.append("Targets of the hexapod issue (ratios measured in this run):")
        out.append("")
        out.append("| ratio | target | measured |")
        out.append("|---|---|---:|")
        for what, target, value in targets:
            out.append(f"| {what} | {target} | {value:.2f} |")

        for path in args.cpp_json:
            out.extend(google_benchmark_table(path, "time per iteration"))

        out.append("")
        out.append(f"peer / walker > 1 means walker is faster. walker and scipy eigenvalues "
                   f"agree to {agree:.1e} (relative, multiset). Total benchmark time: "
                   f"{time.perf_counter() - t_start:.1f} s.")

    emit(out, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
