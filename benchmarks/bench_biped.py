#!/usr/bin/env python3
"""walker.biped (the Taylor axis integrator and the periodic search, C++ via the binding)
against scipy.integrate.solve_ivp DOP853 on the same reduced equations (4.7), measured in one
run at equal achieved accuracy; prints a markdown table.

    .venv/bin/python benchmarks/bench_biped.py [--repeat N] [--out FILE] [--cpp-json FILE]

Case (as benchmarks/bench_biped.cpp): n0 = n1 = 1, K0 = 2 at the natural l_y⁰, start
θ0 = 0.1, ψ0 = 0.05, φ0 = 0.

* one reduced half step τ ∈ [0, 2]: (θ, ψ) by walker.biped.propagate_axis (the axis form
  e' = Ω × e, Taylor series) against DOP853 on the (θ, ψ) lines of (4.7); and (θ, ψ, φ) by
  walker.biped.integrate_reduced (φ by Gauss–Legendre quadrature) against DOP853 on all
  three lines. DOP853 runs at a sweep of rtol (atol = rtol·1e-2); "equal accuracy" is the
  cheapest DOP853 run whose achieved error is <= walker's, or, when none is (DOP853 stops at
  rtol = 100·eps), its most accurate run — the ratio is then a lower bound.
* the whole natural-periodic-solution search for θ0 = 0.1 (unknowns l_y⁰, ψ0):
  walker.biped.find_periodic_gait (Newton, tolerance 1e-12; it also computes Δφ) against
  scipy.optimize.root (hybr, xtol 1e-13) on the DOP853 half-period residual.

Achieved error: max |Δθ|, |Δψ| (|Δφ|) at τ = 2, and max |Δl_y⁰|, |Δψ0| for the search,
against a reference independent of walker and SciPy: classical RK4 in numpy.longdouble
(80-bit on x86-64) with two Richardson extrapolations (2000/4000/8000 steps; the spread of the
two extrapolations is printed as its error estimate). The search reference is walker's search
at tolerance 1e-14 with a refined Taylor integrator, whose half-period residual is
recomputed by that longdouble RK4 (printed).

Times are medians of timeit repeats (bench_common.median_time) of one call from Python, so
walker's times include the binding call (argument conversion, GIL release, result array):
the overhead is measured separately (a zero-length propagate_axis) and printed; with
--cpp-json (google-benchmark JSON of build/cpp/benchmarks/bench_biped) the pure C++ times
are listed beside.
"""
from __future__ import annotations

import argparse
import math
import time
import warnings
from typing import Callable, Optional

import numpy as np
import scipy
import scipy.integrate
import scipy.optimize

from bench_common import emit, environment, fmt, google_benchmark_table, load_google_benchmark, median_time
from walker import biped

N0, N1, K0 = 1.0, 1.0, 2.0
THETA0, PSI0, PHI0 = 0.1, 0.05, 0.0
RTOLS = (1e-8, 1e-10, 1e-12, 1e-13, 2.3e-14)  # 2.3e-14 ≈ 100·eps, DOP853's floor in SciPy
LD = np.longdouble


# --------------------------------------------------------------------------- (4.7), branch 0


def rhs47(t: float, y, ly0: float, with_phi: bool):
    """(θ', ψ'[, φ']) of (4.7) (l_x⁰ = l_z = 0) on 0 <= τ < 2, written from biped.md §9."""
    th, ps = y[0], y[1]
    lx, ly = t - 1.0, ly0 + 1.0 / 3.0 + 0.5 * t * t - t
    st, ct, sp, cp = math.sin(th), math.cos(th), math.sin(ps), math.cos(ps)
    d = [N0 * ly * cp, N1 * lx + N0 * ly * sp * st / ct]
    if with_phi:
        d.append(N1 * (K0 - 1) * lx * st - N0 * ly * sp * (st * st + K0 * ct * ct) / ct)
    return d


def rk4_longdouble(ly0: float, y0, steps: int, with_phi: bool) -> np.ndarray:
    """Classical RK4 in numpy.longdouble on [0, 2] with `steps` equal steps."""
    one, third = LD(1), LD(1) / LD(3)
    n0, n1, k0, l0 = LD(N0), LD(N1), LD(K0), LD(ly0)

    def f(t, th, ps):
        lx, ly = t - one, l0 + third + t * t / 2 - t
        st, ct, sp, cp = np.sin(th), np.cos(th), np.sin(ps), np.cos(ps)
        return (n0 * ly * cp, n1 * lx + n0 * ly * sp * st / ct,
                n1 * (k0 - one) * lx * st - n0 * ly * sp * (st * st + k0 * ct * ct) / ct)

    h = LD(2) / LD(steps)
    th, ps, ph = (LD(v) for v in y0)
    for i in range(steps):
        t = h * i
        a = f(t, th, ps)
        b = f(t + h / 2, th + h / 2 * a[0], ps + h / 2 * a[1])
        c = f(t + h / 2, th + h / 2 * b[0], ps + h / 2 * b[1])
        d = f(t + h, th + h * c[0], ps + h * c[1])
        th += h / 6 * (a[0] + 2 * b[0] + 2 * c[0] + d[0])
        ps += h / 6 * (a[1] + 2 * b[1] + 2 * c[1] + d[1])
        ph += h / 6 * (a[2] + 2 * b[2] + 2 * c[2] + d[2])
    out = np.array([th, ps, ph], dtype=LD)
    return out if with_phi else out[:2]


def reference(ly0: float, y0) -> tuple[np.ndarray, float]:
    """(θ, ψ, φ)(2) by RK4-longdouble with two Richardson steps, and its error estimate."""
    y1, y2, y4 = (rk4_longdouble(ly0, y0, n, True) for n in (2000, 4000, 8000))
    r1, r2 = y2 + (y2 - y1) / 15, y4 + (y4 - y2) / 15
    return r2, float(np.max(np.abs(r2 - r1)))


def dop853(ly0: float, y0, rtol: float, with_phi: bool):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "rtol too small" at the floor
        return scipy.integrate.solve_ivp(rhs47, (0.0, 2.0), y0, method="DOP853", rtol=rtol,
                                         atol=rtol * 1e-2, args=(ly0, with_phi))


def scipy_search(rtol: float) -> tuple[np.ndarray, int]:
    """(l_y⁰, ψ0) by scipy.optimize.root (hybr) on the DOP853 half-period residual."""
    def F(x):
        s = dop853(x[0], [THETA0, x[1]], rtol, False)
        return [s.y[0, -1] - THETA0, s.y[1, -1] + x[1]]

    r = scipy.optimize.root(F, [biped.ly0_first(N1), 0.0], method="hybr", tol=1e-13)
    return r.x, int(r.nfev)


# --------------------------------------------------------------------------- main


def main(argv: Optional[list[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5, help="timeit repeats (median reported)")
    ap.add_argument("--cpp-json", metavar="FILE", action="append", default=[],
                    help="google-benchmark JSON of build/cpp/benchmarks/bench_biped (repeatable)")
    ap.add_argument("--out", metavar="FILE", help="also write the markdown report here")
    args = ap.parse_args(argv)
    rep = args.repeat
    t_start = time.perf_counter()

    gait = biped.find_periodic_gait(N0, N1, K0)
    p = gait.params
    ly0 = p.ly0
    y0 = [THETA0, PSI0, PHI0]
    e0 = biped.axis_from_angles(THETA0, PSI0)
    ref3, ref_est = reference(ly0, y0)
    ref2 = ref3[:2]

    def err(y, r) -> float:
        return float(np.max(np.abs(np.asarray(y, dtype=LD) - r)))

    out = ["# walker.biped vs scipy.integrate.solve_ivp DOP853 (reduced equations (4.7))", ""]
    out += environment("n/a", f", scipy {scipy.__version__}")
    out.append(f"- case: n0 = n1 = {N0:g}, K0 = {K0:g}, natural l_y⁰ = {ly0:.14g}, start θ0 = "
               f"{THETA0:g}, ψ0 = {PSI0:g}; times: median of {rep} timeit repeats, one call "
               "from Python each")
    out.append(f"- reference: RK4 in longdouble + 2 Richardson steps, error estimate "
               f"{ref_est:.1e}")

    # --- binding call overhead
    t_ovh = median_time(lambda: biped.propagate_axis(p, 0.0, 0.0, e0), repeat=rep)
    t_call = median_time(lambda: biped.ly0_first(1.0), repeat=rep)
    out.append(f"- binding call overhead: zero-length propagate_axis (converts e0, releases the "
               f"GIL, returns a (3,) array) {fmt(t_ovh)}; a scalar binding call (ly0_first) "
               f"{fmt(t_call)}")
    out.append("")

    rows: list[tuple[str, str, float, float, str]] = []  # task, method, time, error, work

    # --- one half step, (θ, ψ)
    t_w = median_time(lambda: biped.propagate_axis(p, 0.0, 2.0, e0), repeat=rep)
    e_w = err(biped.angles_from_axis(biped.propagate_axis(p, 0.0, 2.0, e0)), ref2)
    rows.append(("half step (θ, ψ)", "walker propagate_axis (Taylor)", t_w, e_w, "—"))
    half = sweep("half step (θ, ψ)", lambda r: dop853(ly0, y0[:2], r, False), ref2, err, rep)
    rows += [r[:5] for r in half]

    # --- one half step with φ
    taus = np.array([0.0, 2.0])
    t_w3 = median_time(lambda: biped.integrate_reduced(p, THETA0, PSI0, PHI0, taus), repeat=rep)
    e_w3 = err(biped.integrate_reduced(p, THETA0, PSI0, PHI0, taus).angles[-1], ref3)
    rows.append(("half step (θ, ψ, φ)", "walker integrate_reduced (Taylor + Gauss–Legendre φ)",
                 t_w3, e_w3, "—"))
    half3 = sweep("half step (θ, ψ, φ)", lambda r: dop853(ly0, y0, r, True), ref3, err, rep)
    rows += [r[:5] for r in half3]

    # --- the periodic search
    fine = biped.TaylorOptions(rho_max=0.25, tolerance=1e-20)
    gref = biped.find_periodic_gait(N0, N1, K0, THETA0,
                                    biped.PeriodicOptions(tolerance=1e-14, taylor=fine))
    xref = np.array([gref.ly0, gref.psi0], dtype=LD)
    r_ld = rk4_longdouble(gref.ly0, [THETA0, gref.psi0, 0.0], 8000, False)
    r_ld2 = rk4_longdouble(gref.ly0, [THETA0, gref.psi0, 0.0], 4000, False)
    r_ld = r_ld + (r_ld - r_ld2) / 15
    ref_res = float(max(abs(r_ld[0] - LD(THETA0)), abs(r_ld[1] + LD(gref.psi0))))
    opt = biped.PeriodicOptions(tolerance=1e-12)
    t_ps = median_time(lambda: biped.find_periodic_gait(N0, N1, K0, THETA0, opt), repeat=rep)
    g = biped.find_periodic_gait(N0, N1, K0, THETA0, opt)
    e_ps = err([g.ly0, g.psi0], xref)
    rows.append(("periodic search θ0 = 0.1", f"walker find_periodic_gait (Newton, {g.iterations} "
                 f"iterations, residual {g.residual:.1e})", t_ps, e_ps, "—"))
    search = []
    for rtol in (1e-10, 1e-12, 2.3e-14):
        t_s = median_time(lambda: scipy_search(rtol), repeat=max(3, rep // 2), min_time=0.1)
        x, nfev = scipy_search(rtol)
        search.append(("periodic search θ0 = 0.1", f"scipy root hybr on DOP853 rtol {rtol:g}",
                       t_s, err(x, xref), f"{nfev} residuals"))
    rows += search

    out.append("| task | method | time | achieved error | work | time / walker |")
    out.append("|---|---|---:|---:|---:|---:|")
    base = {"half step (θ, ψ)": t_w, "half step (θ, ψ, φ)": t_w3, "periodic search θ0 = 0.1": t_ps}
    for task, method, t, e, work in rows:
        out.append(f"| {task} | {method} | {fmt(t)} | {e:.1e} | {work} | {t / base[task]:.1f} |")
    out.append("")

    # --- the targets
    def equal_accuracy(sw, t_walker, e_walker):
        ok = [r for r in sw if r[3] <= e_walker]
        if ok:
            best = min(ok, key=lambda r: r[2])
            return best[2] / t_walker, f"{best[1]} (error {best[3]:.1e} <= walker's {e_walker:.1e})"
        best = min(sw, key=lambda r: r[3])
        return best[2] / t_walker, (f"lower bound: no DOP853 run reaches walker's {e_walker:.1e}; "
                                    f"its most accurate ({best[1]}) has {best[3]:.1e}")

    r2, why2 = equal_accuracy(half, t_w, e_w)
    r3, why3 = equal_accuracy(half3, t_w3, e_w3)
    rs, whys = equal_accuracy(search, t_ps, e_ps)
    out.append("Targets of the biped issue (ratios measured in this run, DOP853 time / walker "
               "time at equal achieved accuracy):")
    out.append("")
    out.append("| target | measured | met | basis |")
    out.append("|---|---:|---|---|")
    out.append(f"| one reduced half step (θ, ψ) ≥ 20× faster than DOP853 | {r2:.0f}× | "
               f"{'yes' if r2 >= 20 else 'NO'} | {why2} |")
    out.append(f"| (informative, not an issue target) the same with φ by integrate_reduced, "
               f"≥ 20× | {r3:.0f}× | {'yes' if r3 >= 20 else 'no'} | {why3} |")
    conv = g.residual <= 1e-12
    out.append(f"| periodic search converged to 1e-12 in under 2 ms | {fmt(t_ps)}, residual "
               f"{g.residual:.1e} | {'yes' if (t_ps < 2e-3 and conv) else 'NO'} | "
               f"error {e_ps:.1e} vs the reference; scipy root/DOP853 {rs:.0f}× slower ({whys}) |")
    out.append("")
    out.append(f"Search reference: l_y⁰ = {gref.ly0:.16g}, ψ0 = {gref.psi0:.16g}; its half-period "
               f"residual by the longdouble RK4 is {ref_res:.1e}.")

    cpp: dict[str, float] = {}
    for path in args.cpp_json:
        cpp.update({name: tc for name, tc, _ in load_google_benchmark(path)})
    pairs = [("half step (θ, ψ): propagate_axis", t_w, "BM_half_step_taylor"),
             ("periodic search (Newton)", t_ps, "BM_periodic_search_newton")]
    measured = [(w, t, cpp[k]) for w, t, k in pairs if k in cpp]
    if measured:
        out.append("")
        out.append("Binding call overhead: the same call timed from Python (this run) and in C++ "
                   "(--cpp-json):")
        out.append("")
        out.append("| call | from Python | C++ | overhead |")
        out.append("|---|---:|---:|---:|")
        for what, t_py, t_cpp in measured:
            out.append(f"| {what} | {fmt(t_py)} | {fmt(t_cpp)} | {fmt(t_py - t_cpp)} |")

    for path in args.cpp_json:
        out.extend(google_benchmark_table(path, "time per iteration (no binding)"))

    out.append("")
    out.append(f"time / walker > 1 means walker is faster. Total benchmark time: "
               f"{time.perf_counter() - t_start:.1f} s.")
    emit(out, args.out)
    return 0


def sweep(task: str, run: Callable[[float], object], ref: np.ndarray,
          err: Callable[[object, np.ndarray], float], rep: int) -> list:
    """DOP853 at every rtol of RTOLS: (task, method, time, error, work)."""
    rows = []
    for rtol in RTOLS:
        t = median_time(lambda: run(rtol), repeat=rep, min_time=0.1)
        s = run(rtol)
        rows.append((task, f"scipy DOP853 rtol {rtol:g}", t, err(s.y[:, -1], ref),
                     f"{s.nfev} rhs, {len(s.t) - 1} steps"))
    return rows


if __name__ == "__main__":
    raise SystemExit(main())
