#!/usr/bin/env python3
"""walker.locus (root locus) against the same computation written with numpy/scipy,
on the six-leg MSU hexapod (n = 24, 48 roots), ratios measured in one run; prints a markdown
table.

    .venv/bin/python benchmarks/bench_locus.py [--quick] [--repeat N] [--peer-sample N]
        [--blas-threads 1|default] [--sigma S] [--tol T] [--check-points N] [--out FILE]

The model: walker.hexapod.build_model(msu_hexapod(), reach 0.162, depth 0.15) (all six legs in
stance), swept in the force-feedback gain k: M, D fixed, K(k) = K0 + k K1 (symmetric form,
walker.locus.gain_family).

1. Grid sweep: all 48 roots at 10^4 values of k in [0, 1000], as tracked branches.
   walker: locus.root_locus(model, ks, threads=1 and 2) (median of --repeat runs).
   peer: a Python loop of scipy.linalg.eigvals on the 2n x 2n companion matrix
   [[0, E], [-M^-1 K, -M^-1 D]] (M^-1 computed once outside the loop, K = K0 + k K1 and
   -M^-1 K formed per k; dgeev, which balances), then python-control's greedy root sorting
   (control.rlocus._RLSortRoots when python-control is importable, else the reimplementation
   below of the same code: row by row, each new root takes the nearest still-free slot of the
   previous row). Timed on the whole grid (median of --repeat), or with --quick on the first
   --peer-sample points of the grid (same step) and scaled per point (the output says so).

2. "Locus to a given accuracy and all imaginary-axis crossings located to 1e-10 relative in k".
   The MSU hexapod is asymptotically stable at every gain in [0, 1000] at every stance tried
   (reach 0.12..0.22, depth 0.08..0.2; stability degree ~1.67 1/s throughout), so it has no
   crossings. The family used instead is the same model shifted by sigma (--sigma, default 14):
   z = w - sigma, Q_sigma(w; k) = M w^2 + (D - 2 sigma M) w + (K0 - sigma D + sigma^2 M) + k K1
   (still affine in k: locus.AffineQep(M, D - 2 sigma M, K0 - sigma D + sigma^2 M, K1=K1)), whose
   roots are those of the model plus sigma: its imaginary-axis crossings are the gains where a
   branch of the physical locus has decay rate exactly sigma (Re z = -sigma).
   walker: L = locus.root_locus(family, (0, 1000), tol=TOL) + locus.imaginary_axis_crossings(
   family, 0, 1000, crossing_rtol=1e-10, locus=L) (the crossings bracketed on that locus: one
   sweep), timed together (threads=1 and 2); 2': the crossings with their own bracketing sweep
   (no locus=, two sweeps), and whether both give the same crossings.
   peer: the dense 10^4-point grid of benchmark 1 on this family (eigvals loop + greedy sort,
   timed for real on this family), then for every sign change of Re on a sorted column (the
   conjugate mirror, both ends Im < 0, skipped as walker does) a bisection in k with scipy
   eigvals (at the midpoint the root nearest the mean of the bracket's end roots is taken)
   until the bracket is <= 1e-10 max(|k|, 1e-3 span) (walker's definition of crossing_rtol).
   Accuracy: both loci, interpolated linearly in k per branch, are compared at --check-points
   random gains (half uniform on [0, 1000], half on [0, 50] where the roots move fastest, fixed
   seed) with the direct eigvals roots there: per branch min_j |z_b - z_j| / (1 + |z_b|)
   (nearest-root matching; the relative measure of walker's tol), max over branches and gains.
   TOL (--tol auto, the default): the largest of 1e-1, 3e-2, 1e-2, ..., 1e-5 whose measured
   accuracy is at least the peer grid's (equal accuracy); a number: that tol.
   Crossings: both lists are merged as walker does (coincident roots at the same k counted as
   one crossing with a multiplicity; only the Im >= 0 root of a conjugate pair), then matched by
   k; max |dk|/k over the matches and every crossing found by one side only are printed.

Cross-checks (printed, not asserted): threads=1 and threads=2 loci bit for bit; walker's grid
roots against the peer's (as multisets per gain); every crossing either side reports, against
the change of the number of right-half-plane roots (pairs once) across k (1 -/+ 1e-7) by direct
eigvals (independent of both trackers); and that count on the peer's 10^4-point grid (which
needs no sorting) against the net signed multiplicity of walker's crossings in each step.
BLAS/LAPACK is limited to one thread by default (--blas-threads 1: 48 x 48 eigenproblems).
The whole script takes about a minute on 2 cores (--quick: about 30 s).
"""
from __future__ import annotations

import argparse
import inspect
import os
import time
from typing import Callable, Optional

import numpy as np
import scipy
import scipy.linalg as sla

from bench_common import blas_limiter, emit, environment, fmt, median_time
from walker import hexapod, locus

REACH, DEPTH = 0.162, 0.15
KMIN, KMAX = 0.0, 1000.0
N_GRID = 10_000
CROSSING_RTOL = 1e-10
SEED = 20240707
TOL_LADDER = (1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5)
TARGET_GRID_1, TARGET_GRID_2, TARGET_CROSS = 1.2, 2.2, 50.0

# --------------------------------------------------------------------------- the peer


def _rl_sort_roots(mymat: np.ndarray) -> np.ndarray:
    """python-control's control.rlocus._RLSortRoots (0.9.x / 0.10.x), verbatim in substance:
    greedy nearest-neighbour sorting of the rows."""
    sorted_ = np.zeros_like(mymat)
    for n, row in enumerate(mymat):
        if n == 0:
            sorted_[n, :] = row
        else:
            # sort the current row by finding the element with the smallest absolute distance
            # to each root in the previous row
            available = list(range(len(prevrow)))
            for elem in row:
                evect = elem - prevrow[available]
                ind1 = abs(evect).argmin()
                ind = available.pop(ind1)
                sorted_[n, ind] = elem
        prevrow = sorted_[n, :]
    return sorted_


def greedy_sorter() -> tuple[Callable[[np.ndarray], np.ndarray], str]:
    """python-control's _RLSortRoots if importable, else the reimplementation; and a label."""
    try:
        import control
        from control.rlocus import _RLSortRoots
    except Exception:  # not installed, or the private function moved
        return _rl_sort_roots, ("python-control not importable: reimplementation of "
                                "control.rlocus._RLSortRoots (greedy nearest neighbour, in numpy)")
    if len(inspect.signature(_RLSortRoots).parameters) == 1:
        return _RLSortRoots, f"control.rlocus._RLSortRoots of python-control {control.__version__}"
    return (lambda m: _RLSortRoots(None, m)), (f"control.rlocus._RLSortRoots of python-control "
                                               f"{control.__version__}")


class Peer:
    """The numpy/scipy side for the family det(M z^2 + D z + K0 + k K1) = 0."""

    def __init__(self, M, D, K0, K1, sorter):
        n = M.shape[0]
        self.n = n
        self.Minv = np.linalg.inv(M)               # once, outside the loops
        self.K0, self.K1 = K0, K1
        self.T = np.zeros((2 * n, 2 * n))
        self.T[:n, n:] = np.eye(n)
        self.T[n:, n:] = -self.Minv @ D
        self.sorter = sorter

    def eigvals(self, k: float) -> np.ndarray:
        n = self.n
        C = self.T.copy()
        C[n:, :n] = -self.Minv @ (self.K0 + k * self.K1)
        return sla.eigvals(C, overwrite_a=True, check_finite=False)

    def locus(self, ks: np.ndarray) -> np.ndarray:
        """(len(ks), 2n) greedy-sorted roots."""
        return self.sorter(np.vstack([self.eigvals(float(k)) for k in ks]))

    def crossings(self, ks: np.ndarray, R: np.ndarray, rtol: float) -> tuple[list, int]:
        """Bisection of every sign change of Re on a sorted column: [(k, z, column)], eigvals."""
        pscale = 1e-3 * abs(ks[-1] - ks[0])
        side = R.real >= 0
        rows, cols = np.nonzero(side[1:] != side[:-1])
        out, count = [], 0
        for i, b in zip(rows, cols):
            a, c = float(ks[i]), float(ks[i + 1])
            za, zc = R[i, b], R[i + 1, b]
            if za.imag < 0 and zc.imag < 0:
                continue                            # the conjugate mirror of the +Im branch
            sa = za.real >= 0
            while c - a > rtol * max(abs(0.5 * (a + c)), pscale):
                m = 0.5 * (a + c)
                ev = self.eigvals(m)
                count += 1
                zm = ev[np.argmin(np.abs(ev - 0.5 * (za + zc)))]
                if (zm.real >= 0) == sa:
                    a, za = m, zm
                else:
                    c, zc = m, zm
            z = za if abs(za.real) <= abs(zc.real) else zc
            out.append((0.5 * (a + c), z, int(b)))
        return out, count


def merge(cr: list, rtol: float, pscale: float) -> list:
    """walker's (C3) merge: [(k, z, multiplicity)], Im z >= 0 only, coincident ones counted."""
    kept = sorted((c for c in cr if c[1].imag >= 0), key=lambda c: (c[0], c[2]))
    out: list = []
    for k, z, _ in kept:
        if out:
            k0, z0, m0 = out[-1]
            if (abs(k - k0) <= 1e3 * rtol * max(abs(k), pscale) + 1e-9 * pscale
                    and abs(z - z0) <= 1e-7 * (1 + abs(z))):
                out[-1] = (k0, z0, m0 + 1)
                continue
        out.append((k, z, 1))
    return out


def match_crossings(ours: list, theirs: list) -> tuple[list, list, list]:
    """Greedy matching by k (nearest first, within 1e-6 relative): (pairs, ours only, theirs
    only); pairs are (ours, theirs)."""
    cand = sorted(((abs(a[0] - b[0]) / max(abs(a[0]), 1e-300), i, j)
                   for i, a in enumerate(ours) for j, b in enumerate(theirs)))
    used_i, used_j, pairs = set(), set(), []
    for d, i, j in cand:
        if d > 1e-6:
            break
        if i in used_i or j in used_j:
            continue
        used_i.add(i)
        used_j.add(j)
        pairs.append((ours[i], theirs[j]))
    return (sorted(pairs, key=lambda p: p[0][0]),
            [o for i, o in enumerate(ours) if i not in used_i],
            [t for j, t in enumerate(theirs) if j not in used_j])


def locus_error(p: np.ndarray, R: np.ndarray, kc: np.ndarray, ref: list) -> tuple[float, float]:
    """(max, median) over the check gains of the max over branches of min_j |z_b - z_j| /
    (1 + |z_b|), z_b the locus interpolated linearly in k, z_j the direct roots at that gain."""
    per_gain = []
    for k, zr in zip(kc, ref):
        i = min(max(int(np.searchsorted(p, k, side="right")) - 1, 0), len(p) - 2)
        t = (k - p[i]) / (p[i + 1] - p[i])
        z = (1 - t) * R[i] + t * R[i + 1]
        e = np.min(np.abs(z[:, None] - zr[None, :]), axis=1) / (1 + np.abs(z))
        per_gain.append(float(e.max()))
    return max(per_gain), float(np.median(per_gain))


def n_right(z: np.ndarray) -> int:
    """Roots with Re z > 0 (a conjugate pair counts 2: unchanged by real-axis collisions)."""
    return int(np.sum(z.real > 0))


def multiset_diff(A: np.ndarray, B: np.ndarray, rows: np.ndarray) -> float:
    """Max relative difference of the roots of A and B as multisets per row (optimal matching)."""
    from scipy.optimize import linear_sum_assignment
    worst = 0.0
    for i in rows:
        a, b = A[i], B[i]
        r, c = linear_sum_assignment(np.abs(a[:, None] - b[None, :]))
        worst = max(worst, float(np.max(np.abs(a[r] - b[c]) / (1 + np.abs(a[r])))))
    return worst


# --------------------------------------------------------------------------- main


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help="one repeat, the grid peer on --peer-sample points (scaled)")
    ap.add_argument("--repeat", type=int, default=3, help="timeit repeats (median reported)")
    ap.add_argument("--peer-sample", type=int, default=2000,
                    help="with --quick: grid points the benchmark-1 peer is timed on (default 2000)")
    ap.add_argument("--blas-threads", choices=["1", "default"], default="1",
                    help="limit BLAS/LAPACK threads in-process (default 1)")
    ap.add_argument("--sigma", type=float, default=14.0,
                    help="shift of the crossing family (benchmark 2), 1/s (default 14)")
    ap.add_argument("--tol", default="auto",
                    help="walker's adaptive tol in benchmark 2: 'auto' (equal measured accuracy "
                         "to the peer's grid, default) or a number")
    ap.add_argument("--check-points", type=int, default=200,
                    help="random gains for the accuracy measurement (default 200)")
    ap.add_argument("--out", metavar="FILE", help="also write the markdown report here")
    args = ap.parse_args(argv)
    repeat = 1 if args.quick else args.repeat

    t_start = time.perf_counter()
    out: list[str] = []
    sorter, sorter_label = greedy_sorter()
    with blas_limiter(args.blas_threads):
        model = hexapod.build_model(hexapod.msu_hexapod(), REACH, DEPTH)["model"]
        fam = locus.gain_family(model)
        M, D, K0, K1 = (np.array(x) for x in (fam.M0, fam.D0, fam.K0, fam.K1))
        n = M.shape[0]
        ks = np.linspace(KMIN, KMAX, N_GRID)
        load0 = os.getloadavg()

        # ---- 1. grid sweep
        g1 = locus.root_locus(model, ks, threads=1)
        g2 = locus.root_locus(model, ks, threads=2)
        bitwise = (np.array_equal(g1.roots, g2.roots, equal_nan=True)
                   and np.array_equal(g1.p, g2.p))
        t_g1 = median_time(lambda: locus.root_locus(model, ks, threads=1), repeat=repeat)
        t_g2 = median_time(lambda: locus.root_locus(model, ks, threads=2), repeat=repeat)
        peer1 = Peer(M, D, K0, K1, sorter)
        ks_peer = ks if not args.quick else ks[:min(args.peer_sample, N_GRID)]
        Rp1: dict = {}
        t_p1 = median_time(lambda: Rp1.__setitem__("R", peer1.locus(ks_peer)), repeat=repeat,
                           min_time=0.0) / len(ks_peer) * N_GRID
        check_rows = np.linspace(0, len(ks_peer) - 1, 200).round().astype(int)
        agree1 = multiset_diff(np.asarray(g1.roots), Rp1["R"], check_rows)

        # ---- 2. the shifted family: locus to an accuracy + crossings to 1e-10
        s = args.sigma
        M2, D2, K02 = M, D - 2 * s * M, K0 - s * D + s * s * M
        fam2 = locus.AffineQep(M2, D2, K02, K1=K1)
        peer2 = Peer(M2, D2, K02, K1, sorter)
        t0 = time.perf_counter()
        R2 = peer2.locus(ks)
        t_p2_grid = time.perf_counter() - t0
        t0 = time.perf_counter()
        pc_raw, n_bis = peer2.crossings(ks, R2, CROSSING_RTOL)
        t_p2_bis = time.perf_counter() - t0
        t_p2 = t_p2_grid + t_p2_bis

        rng = np.random.default_rng(SEED)
        half = args.check_points // 2
        kc = np.sort(np.concatenate([rng.uniform(KMIN, KMAX, args.check_points - half),
                                     rng.uniform(KMIN, 50.0, half)]))
        ref = [peer2.eigvals(float(k)) for k in kc]
        e_peer, e_peer_med = locus_error(ks, R2, kc, ref)

        tried = []
        if args.tol == "auto":
            for tol in TOL_LADDER:
                L = locus.root_locus(fam2, (KMIN, KMAX), tol=tol, threads=2)
                e = locus_error(np.asarray(L.p), np.asarray(L.roots), kc, ref)
                tried.append((tol, e, L.p.size))
                if e[0] <= e_peer:
                    break
            TOL = tried[-1][0]
        else:
            TOL = float(args.tol)
            L = locus.root_locus(fam2, (KMIN, KMAX), tol=TOL, threads=2)
            tried.append((TOL, locus_error(np.asarray(L.p), np.asarray(L.roots), kc, ref),
                          L.p.size))
        (e_ours, e_ours_med), n_ours = tried[-1][1], tried[-1][2]

        def ours2(threads: int):  # one sweep: the crossings bracketed on the locus (locus=L)
            L = locus.root_locus(fam2, (KMIN, KMAX), tol=TOL, threads=threads)
            cr = locus.imaginary_axis_crossings(fam2, KMIN, KMAX, threads=threads,
                                                crossing_rtol=CROSSING_RTOL, locus=L)
            return L, cr

        _, wc1 = ours2(1)
        _, wc2 = ours2(2)
        cross_same_threads = ([(c["p"], c["multiplicity"]) for c in wc1]
                              == [(c["p"], c["multiplicity"]) for c in wc2])
        t_c1 = median_time(lambda: ours2(1), repeat=repeat)
        t_c2 = median_time(lambda: ours2(2), repeat=repeat)

        def ours_two_sweeps(threads: int):  # the crossings' own bracketing sweep (sweep_tol)
            L = locus.root_locus(fam2, (KMIN, KMAX), tol=TOL, threads=threads)
            cr = locus.imaginary_axis_crossings(fam2, KMIN, KMAX, threads=threads,
                                                crossing_rtol=CROSSING_RTOL)
            return L, cr

        _, wc_two = ours_two_sweeps(1)
        # the same crossings: the same number, multiplicities and directions, and the gains
        # within the tolerance both were refined to (each within crossing_rtol of the true one)
        pscale_c = min(1e-3 * (KMAX - KMIN), 1.0)
        one_sweep_same = (len(wc_two) == len(wc1) and all(
            a["multiplicity"] == b["multiplicity"] and a["direction"] == b["direction"]
            and abs(a["p"] - b["p"]) <= 2 * CROSSING_RTOL * max(abs(b["p"]), pscale_c)
            for a, b in zip(wc_two, wc1)))
        one_sweep_dk = max((abs(a["p"] - b["p"]) / abs(b["p"]) for a, b in zip(wc_two, wc1)),
                           default=0.0)
        t_c1_two = median_time(lambda: ours_two_sweeps(1), repeat=repeat)

        pscale = 1e-3 * (KMAX - KMIN)
        ours_cr = [(c["p"], c["z"], c["multiplicity"]) for c in wc1]
        peer_cr = merge(pc_raw, CROSSING_RTOL, pscale)
        pairs, only_ours, only_peer = match_crossings(ours_cr, peer_cr)
        dk = max((abs(a[0] - b[0]) / abs(a[0]) for a, b in pairs), default=float("nan"))
        mult_diff = [(a, b) for a, b in pairs if a[2] != b[2]]

        # direct check of every reported crossing, independent of both trackers: the change of
        # the number of right-half-plane roots across k (1 -/+ 1e-7), halved for a complex pair
        def true_mult(k: float, omega: float) -> int:
            d = 1e-7 * max(abs(k), pscale)
            dn = n_right(peer2.eigvals(k + d)) - n_right(peer2.eigvals(k - d))
            return dn // 2 if omega > 0 else dn

        truth = {c[0]: true_mult(c[0], abs(c[1].imag)) for c in ours_cr + peer_cr}
        # sort-independent scan: the grid steps where that count changes, against the net signed
        # multiplicity of walker's crossings inside each step
        nr = np.array([n_right(z) for z in R2])
        sign = {"destabilising": 1, "stabilising": -1}
        net = np.zeros(N_GRID - 1, dtype=int)
        for c in wc1:
            i = min(max(int(np.searchsorted(ks, c["p"], side="right")) - 1, 0), N_GRID - 2)
            net[i] += sign[c["direction"]] * c["multiplicity"] * (2 if c["omega"] > 0 else 1)
        bad_steps = [(ks[i], ks[i + 1], int(nr[i + 1] - nr[i]), int(net[i]))
                     for i in np.nonzero(np.diff(nr) != net)[0]]
        base_cr = locus.imaginary_axis_crossings(model, KMIN, KMAX, threads=2)
        load1 = os.getloadavg()

    # ---- report
    out.append("# walker.locus vs numpy/scipy: root locus of the six-leg MSU hexapod")
    out.append("")
    out.extend(environment(args.blas_threads, f", scipy {scipy.__version__}"))
    out.append(f"- load average before the runs: {load0[0]:.2f} {load0[1]:.2f} {load0[2]:.2f}; "
               f"at the end: {load1[0]:.2f} {load1[1]:.2f} {load1[2]:.2f}")
    out.append(f"- model: build_model(msu_hexapod(), reach {REACH}, depth {DEPTH}), six legs in "
               f"stance, n = {n}, {2 * n} roots, swept in k (K = K0 + k K1, symmetric form)")
    out.append(f"- peer roots: Python loop of scipy.linalg.eigvals on the companion matrix "
               f"[[0, E], [-M⁻¹K, -M⁻¹D]] (M⁻¹ once, K = K0 + k K1 per k); branch sorting: "
               f"{sorter_label}")
    out.append(f"- times: median of {repeat} run(s)"
               + ("" if not args.quick else
                  f"; grid peer (case 1) timed on the first {len(ks_peer)} grid points and "
                  f"scaled per point to {N_GRID} (an ESTIMATE)"))
    out.append(f"- case 2 family: the model shifted by σ = {s:g} 1/s, z = w − σ: "
               f"AffineQep(M, D − 2σM, K0 − σD + σ²M, K1 = K1); its imaginary-axis crossings "
               f"are the gains where a branch of the model has Re z = −σ (the unshifted model: "
               f"{len(base_cr)} crossings on [0, 1000] by imaginary_axis_crossings). walker: "
               f"root_locus(tol={TOL:g}) + imaginary_axis_crossings(crossing_rtol=1e-10, locus=L: "
               f"bracketed on that locus, one sweep; 2': with its own bracketing sweep at the "
               f"default sweep_tol 1e-2); "
               f"peer: the {N_GRID}-point grid on this family ({fmt(t_p2_grid)}, measured) + "
               f"{n_bis} eigvals in bisections of the sign changes ({fmt(t_p2_bis)}, measured)")
    out.append(f"- locus accuracy (max over branches, then max / median over {len(kc)} random "
               f"gains, half on [0, 1000], half on [0, 50], of min_j |z_b − z_j| / (1 + |z_b|) "
               f"against direct eigvals; loci interpolated linearly in k): peer {N_GRID}-point "
               f"grid {e_peer:.2e} / {e_peer_med:.1e}, walker adaptive tol={TOL:g} ({n_ours} "
               f"points) {e_ours:.2e} / {e_ours_med:.1e}"
               + ("; tol " + ("chosen as the largest reaching the peer grid's max"
                              if args.tol == "auto" else "given")
                  + " (tried: " + ", ".join(f"{t:g} → {e[0]:.2e} ({m} pts)"
                                           for t, e, m in tried) + ")"))
    out.append("")
    out.append("| case | ours | peer | ratio (peer / ours) | target | met? |")
    out.append("|---|---:|---:|---:|---|---|")

    def row(case: str, to: float, tp: float, target: float) -> None:
        r = tp / to
        out.append(f"| {case} | {fmt(to)} | {fmt(tp)}{' (est.)' if est else ''} | {r:.2f} | "
                   f"≥ {target:g} | {'yes' if r >= target else 'not met'} |")

    est = args.quick
    row(f"1. grid sweep, {N_GRID} k in [0, 1000], threads=1", t_g1, t_p1, TARGET_GRID_1)
    row(f"1. grid sweep, {N_GRID} k in [0, 1000], threads=2", t_g2, t_p1, TARGET_GRID_2)
    est = False
    row(f"2. locus (tol {TOL:g}, acc. {e_ours:.1e} vs peer {e_peer:.1e}) + all crossings to "
        f"1e-10, threads=1", t_c1, t_p2, TARGET_CROSS)
    row(f"2. locus (tol {TOL:g}, acc. {e_ours:.1e} vs peer {e_peer:.1e}) + all crossings to "
        f"1e-10, threads=2", t_c2, t_p2, TARGET_CROSS)
    row(f"2'. same, crossings with their own bracketing sweep (two sweeps), threads=1",
        t_c1_two, t_p2, TARGET_CROSS)
    out.append("")
    out.append(f"Crossings bracketed on the locus (2) and by their own sweep (2'): {len(wc1)} and "
               f"{len(wc_two)} found, "
               + ("the same crossings" if one_sweep_same else "NOT the same crossings")
               + f" (multiplicities and directions equal, gains within 2 × crossing_rtol; max "
                 f"|Δk|/k {one_sweep_dk:.1e} over the pairs in order).")
    out.append("")
    n_o = sum(c[2] for c in ours_cr)
    n_p = sum(c[2] for c in peer_cr)
    out.append(f"Crossings (σ = {s:g}, k in [0, 1000]): walker {len(ours_cr)} ({n_o} with "
               f"multiplicity), peer {len(peer_cr)} ({n_p} with multiplicity, from "
               f"{len(pc_raw)} column sign changes incl. conjugate mirrors skipped before "
               f"bisection); {len(pairs)} matched, max |Δk|/k over the matches "
               f"{dk:.1e}; multiplicities differ at {len(mult_diff)} matched crossing(s).")
    out.append("")
    out.append("| k (walker) | ω | multiplicity walker / peer | direct check | |Δk|/k | k (peer) |")
    out.append("|---:|---:|---|---:|---:|---:|")
    rows_ = ([(a[0], a, b) for a, b in pairs] + [(a[0], a, None) for a in only_ours]
             + [(b[0], None, b) for b in only_peer])
    for _, a, b in sorted(rows_, key=lambda r: r[0]):
        ka = f"{a[0]:.12g}" if a else "— (not found)"
        kb = f"{b[0]:.12g}" if b else "— (not found)"
        z = a[1] if a else b[1]
        ma = str(a[2]) if a else "0"
        mb = str(b[2]) if b else "0"
        d = f"{abs(a[0] - b[0]) / abs(a[0]):.1e}" if a and b else ""
        tm = ", ".join(f"{truth[c[0]]:+d}" for c in (a, b) if c)
        out.append(f"| {ka} | {abs(z.imag):.4g} | {ma} / {mb} | {tm} | {d} | {kb} |")
    out.append("")
    out.append("direct check: change of the number of roots with Re z > 0 between "
               "k (1 − 1e-7) and k (1 + 1e-7) by scipy eigvals (halved when ω > 0: a pair), at "
               "the walker k, then the peer k: ± the true multiplicity, 0 = no crossing there. "
               "Independent of both trackers.")
    if bad_steps:
        out.append("Sort-independent scan of the peer's grid (number of roots with Re z > 0 "
                   "per gain, no sorting needed): steps where it changes by a different amount "
                   "than walker's signed crossings inside (pairs count 2): "
                   + "; ".join(f"[{a:.6g}, {b:.6g}]: count {c:+d}, walker {w:+d}"
                               for a, b, c, w in bad_steps) + ".")
    else:
        out.append(f"Sort-independent scan of the peer's {N_GRID}-point grid (number of roots "
                   f"with Re z > 0 per gain, no sorting needed): every change of it is matched "
                   f"by walker's signed crossings in that step (pairs count 2), and no step "
                   f"holds walker crossings of nonzero net sum without one.")
    out.append("")
    out.append(f"Cross-checks: grid loci threads=1 vs threads=2 identical bit for bit: "
               f"{'yes' if bitwise else 'NO'}; crossings threads=1 vs 2 identical: "
               f"{'yes' if cross_same_threads else 'NO'}; walker grid roots vs peer roots "
               f"(multisets at 200 gains) agree to {agree1:.1e} relative.")
    out.append("")
    out.append(f"peer / ours > 1 means walker is faster. Total benchmark time: "
               f"{time.perf_counter() - t_start:.1f} s.")
    emit(out, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
