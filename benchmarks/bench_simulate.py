#!/usr/bin/env python3
"""walker.hexapod.simulate (CVODE BDF, analytic Jacobian, C++) against
scipy.integrate.solve_ivp (BDF with the same analytic Jacobian, and RK45) on the same stiff
system, driven from Python, measured in one run; prints a markdown table.

    .venv/bin/python benchmarks/bench_simulate.py [--lam 1000] [--rtol 1e-8] [--out FILE]

The system: a six-leg model (n = 24 DOF, 48 first-order states) of the stiff family (2.1),
C_i = lam^2 C_i^1, B_i = lam B_i^1, at gain k, released from a body displacement, over a
transient of several slow periods. SciPy integrates x' = A x with the first-order matrix
built from the same walker matrices (model.matrices(k), symmetric form); both at the same
rtol and atol. Steps: walker's CVODE counter; SciPy's len(sol.t) - 1 (t_eval=None). The final
states are compared (a check that both solved the same problem).
"""
from __future__ import annotations

import argparse
import time

import numpy as np
import scipy
import scipy.integrate

from bench_common import emit, environment, fmt
from walker import hexapod

SEED = 424242


def spd(rng: np.random.Generator, n: int, scale: float, cond: float) -> np.ndarray:
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    X = (Q * (scale * np.exp(rng.uniform(0.0, np.log(cond), n)))) @ Q.T
    return 0.5 * (X + X.T)


def stiff_model(rng: np.random.Generator, lam: float,
                damping: float = 1.0) -> hexapod.SmallMotionModel:
    """Six legs on a rough 0.7 m x 0.5 m rectangle; C^1 ~ 1e4 N/m, B^1 ~ 30 N s/m x damping."""
    Q, _ = np.linalg.qr(rng.standard_normal((6, 6)))
    A = (Q * np.concatenate([rng.uniform(8, 12, 3), rng.uniform(0.1, 1, 3)])) @ Q.T
    feet = np.array([[x, s * 0.25, -0.2] for x in (0.35, 0.0, -0.35) for s in (1.0, -1.0)])
    feet += 0.03 * rng.standard_normal(feet.shape)
    legs = [hexapod.Leg(r=r, A=spd(rng, 3, 0.1, 3), A0=spd(rng, 3, 2, 3),
                        A_star=np.zeros((3, 6)), B=damping * lam * spd(rng, 3, 20, 3),
                        B0=spd(rng, 3, 60, 3), C=lam**2 * spd(rng, 3, 1e4, 3),
                        G=spd(rng, 3, 2e3, 3)) for r in feet]
    return hexapod.SmallMotionModel(0.5 * (A + A.T), legs)


def run_case(args: argparse.Namespace, damping: float) -> list[str]:
    rng = np.random.default_rng(SEED)
    model = stiff_model(rng, args.lam, damping)
    k = args.k
    cr = hexapod.characteristic_roots(model, k)
    if not cr.stable:
        raise SystemExit(f"model unstable at k = {k}: choose another --k")
    slow = min(abs(z) for z in cr.values)
    T = args.periods * 2 * np.pi / slow
    n = model.dimension
    M, D, K = model.matrices(k, form="symmetric")
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ D]])
    q0 = np.array([0.003, -0.002, 0.004, 0.01, -0.005, 0.002])
    x0 = np.concatenate([q0, np.zeros(2 * n - 6)])
    # the same absolute tolerances as walker's (velocities: atol * omega_c, see simulate.hpp)
    wc = np.sqrt(np.min(np.linalg.eigvals(np.linalg.solve(M, model.matrices(0.0, form="symmetric")[2])).real))
    atol = np.concatenate([np.full(n, args.atol), np.full(n, args.atol * wc)])

    out = [f"## leg damping B^1 x {damping:g}", ""]
    out.append(f"- six legs, n = {n} DOF ({2 * n} states), lambda = {args.lam:g}, k = {k:g}, "
               f"transient {T:.3g} s = {args.periods:g} slow periods, rtol {args.rtol:g}, "
               f"atol {args.atol:g} (positions)")
    fast = max(abs(z) for z in cr.values)
    zf = cr.values[np.abs(cr.values) > 100 * slow]
    zeta = float(np.min(-zf.real / np.abs(zf))) if zf.size else float("nan")
    out.append(f"- |z| from {slow:.3g} to {fast:.3g} 1/s (stiffness ratio {fast / slow:.2g}); "
               f"smallest damping ratio of the fast roots {zeta:.3f}")
    out.append("")

    def timed(fn, repeat: int):
        best, res = np.inf, None
        for _ in range(repeat):
            t0 = time.perf_counter()
            res = fn()
            best = min(best, time.perf_counter() - t0)
        return best, res

    t_w, tr = timed(lambda: hexapod.simulate(model, k, [0.0, T], q0=q0, rtol=args.rtol,
                                             atol=args.atol), 5)
    xw = np.concatenate([tr.q[-1], tr.y[-1], tr.qdot[-1], tr.ydot[-1]])
    t_b, sb = timed(lambda: scipy.integrate.solve_ivp(lambda _t, x: A @ x, (0.0, T), x0,
                                                      method="BDF", jac=A, rtol=args.rtol,
                                                      atol=atol), 1)
    rows = [("walker.hexapod.simulate (CVODE BDF, analytic Jacobian)", t_w, tr.stats.steps, xw)]
    rows.append(("scipy solve_ivp BDF (analytic Jacobian)", t_b, len(sb.t) - 1, sb.y[:, -1]))
    if not args.skip_rk45:
        t_r, sr = timed(lambda: scipy.integrate.solve_ivp(lambda _t, x: A @ x, (0.0, T), x0,
                                                          method="RK45", rtol=args.rtol,
                                                          atol=atol), 1)
        rows.append(("scipy solve_ivp RK45", t_r, len(sr.t) - 1, sr.y[:, -1]))
    scale = np.max(np.abs(xw)) + 1e-300
    out.append("| integrator | wall time | steps | time / walker | steps / walker | "
               "final-state difference to walker (rel. to max) |")
    out.append("|---|---:|---:|---:|---:|---:|")
    for name, t, steps, xf in rows:
        out.append(f"| {name} | {fmt(t)} | {steps} | {t / t_w:.1f} | {steps / tr.stats.steps:.1f} "
                   f"| {np.max(np.abs(xf - xw)) / scale:.1e} |")
    out.append("")
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lam", type=float, default=1e3, help="stiffness parameter lambda of (2.1)")
    ap.add_argument("--k", type=float, default=2.0, help="force-feedback gain")
    ap.add_argument("--rtol", type=float, default=1e-8)
    ap.add_argument("--atol", type=float, default=1e-10,
                    help="absolute tolerance of the positions [m, rad] (amplitudes are ~1e-2)")
    ap.add_argument("--periods", type=float, default=4.0, help="transient length in slow periods")
    ap.add_argument("--skip-rk45", action="store_true", help="skip the (slow) RK45 run")
    ap.add_argument("--damping", type=float, nargs="+", default=[1.0, 50.0],
                    help="leg-damping multipliers of B^1 (default: 1 = lightly damped fast "
                         "modes, 50 = well damped)")
    ap.add_argument("--out", metavar="FILE", help="also write the markdown report here")
    args = ap.parse_args(argv)

    out = ["# walker.hexapod.simulate vs scipy.integrate.solve_ivp", ""]
    out += environment("n/a", f", scipy {scipy.__version__}")
    for damping in args.damping:
        out += run_case(args, damping)
    out.append("Targets of the CVODE issue: walker >= 30x faster than solve_ivp BDF; "
               ">= 100x fewer steps than RK45.")
    emit(out, args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
