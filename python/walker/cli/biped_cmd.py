"""``walker biped {gait,periodic,torques}``: Beletsky's balancer on the comfortable gait for a
built-in model (``--model beletsky``, the default) or a TOML model file (``--model FILE.toml``,
``kind = "biped"``; schema in docs/guides/model-files.md).

``gait``      the comfortable gait of the model (biped.md §8–§10): n0, n1, K0 of (4.7), the
              feasibility condition (4.4) Δ0 = −VT/4, the natural periodic solution, and the
              3-D balancer (1.4) simulated from it over some periods with the reactions'
              feasibility (§5: no lift-off, friction cone (2.1), push (2.2), reach), each
              condition's first violation and worst margin (rows: one per condition).
``periodic``  the natural periodic solution of (4.7) (§10) for the model's or the given
              n0, n1, K0, θ0; any of them may be a range (``--n1 0.5:2:7``), one row per
              combination: l_y⁰, ψ0, Δφ, iterations, residual, the Floquet multipliers of
              the monodromy matrix Φ(4) = (SΦ(2))².
``torques``   the joint torques (2.3) u^i = (r^i − r_ν) × R_ν of both legs over the simulated
              periods (biped.md §6): max |u| per joint (text, and JSON meta), rows of t and the
              torque components with --json/--csv.
"""
from __future__ import annotations

import argparse
import itertools
import math
import sys
from typing import Any, Dict, List

import numpy as np

from .. import NumericalError, SolverError, biped
from .common import (
    CliError,
    Progress,
    Table,
    add_output_options,
    apply_limits,
    emit,
    parse_range,
    save_figure,
)

DEFAULT_MODEL = "beletsky"


# ------------------------------------------------------------------ helpers

def _model(args: argparse.Namespace):
    from .. import models

    m = models.load(args.model)
    if not isinstance(m, models.BipedFile):
        raise CliError(f"--model: '{args.model}' is a {type(m).__name__.replace('File', '').lower()} model, "
                       "not a biped (kind = \"biped\")")
    return m


def _positive(text: str, option: str) -> float:
    v = parse_range(text, option)
    if v.size != 1:
        raise CliError(f"{option}: one value expected, got {v.size}")
    x = float(v[0])
    if not x > 0:
        raise CliError(f"{option}: must be > 0, got {x:g}")
    return x


def _count(text: str, option: str, minimum: int = 2) -> int:
    try:
        n = int(text)
    except ValueError:
        raise CliError(f"{option}: '{text}' is not an integer") from None
    if n < minimum or n > 100_000:
        raise CliError(f"{option}: must be in {minimum} .. 100000, got {n}")
    return n


def _figure(width: float = 7.0, height: float = 4.5):
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def _floquet(gait: biped.PeriodicGait) -> np.ndarray:
    """Floquet multipliers of the axis equation e' = Ω × e over one period (§10), sorted by
    argument then modulus so that rows of a sweep are comparable."""
    mu = biped.floquet_multipliers(biped.monodromy_matrix(gait.params, taylor=gait.taylor))
    return np.array(sorted(mu, key=lambda z: (round(math.atan2(z.imag, z.real), 12), abs(z))))


def _simulation_options(p: argparse.ArgumentParser, periods: float) -> None:
    p.add_argument("--periods", default=str(periods), metavar="N",
                   help=f"simulated gait periods T (default {periods:g})")
    p.add_argument("--samples", default="48", metavar="N", help="output samples per period (default 48)")


def _simulate(m, args: argparse.Namespace):
    periods = _positive(args.periods, "--periods")
    if periods > 1000:
        raise CliError(f"--periods: at most 1000, got {periods:g}")
    samples = _count(args.samples, "--samples")
    gait = m.periodic_gait()
    motion, track, times = m.simulate(periods, samples, gait)
    return gait, motion, track, times


# ------------------------------------------------------------------ gait

def cmd_gait(args: argparse.Namespace) -> int:
    m = _model(args)
    p = m.parameters()
    with Progress("comfortable gait", total=2) as bar:
        gait, motion, track, times = _simulate(m, args)
        bar.update(1, "feasibility")
        feas = m.feasibility(motion, track)
        bar.update(1)
    feasible_offset = biped.feasible_offset(m.V, m.T)
    cond44 = biped.is_feasible(m.offset, m.V, m.T)
    names = {"lift_off": "no lift-off n·R > 0", "friction": "friction cone (2.1)",
             "push_condition": "push (2.2)", "reach": "reach |r0 − r_ν| ≤ l0 + l1"}
    table = Table(columns=["condition", "satisfied", "first_violation_s", "worst_margin", "worst_time_s"],
                  title=f"comfortable gait of '{m.name}' (biped.md §8–§10; 3-D balancer (1.4), §5)")
    for key, label in names.items():
        c = feas[key]
        if key == "push_condition" and not m.require_push:
            label += " (not required)"
        table.rows.append([label, bool(c["satisfied"]), c["first_violation"], c["worst_margin"], c["worst_time"]])
    table.meta.update({
        "model": m.name, "source": m.source,
        "n0": p.n0, "n1": p.n1, "K0": p.K0,
        "Delta0_m": m.offset, "feasible_Delta0_m": feasible_offset, "condition_4_4": bool(cond44),
        "ly0": gait.ly0, "psi0_rad": gait.psi0, "theta0_rad": gait.theta0, "delta_phi_rad": gait.delta_phi,
        "periods": float(times[-1] / m.T), "samples": int(times.size),
        "max_abs_theta_rad": float(np.max(np.abs(motion.theta))),
        "max_abs_psi_rad": float(np.max(np.abs(motion.psi))),
        "max_abs_L": float(np.max(np.linalg.norm(motion.L, axis=1))),
        "friction": m.friction,
        "feasible": bool(feas["feasible"]),
    })
    emit(table, args)
    if args.plot:
        fig = _figure()
        ax = fig.add_subplot(2, 1, 1)
        ax.plot(times, motion.theta, label="θ (pitch)")
        ax.plot(times, motion.psi, label="ψ (lateral tilt)")
        ax.plot(times, motion.phi - motion.phi[0], label="φ − φ0 (spin)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("angle [rad]")
        ax.set_title(f"{m.name}: n0 = {p.n0:.3g}, n1 = {p.n1:.3g}, K0 = {p.K0:.3g}")
        ax.legend(fontsize="small")
        ax.grid(alpha=0.3)
        ax2 = fig.add_subplot(2, 1, 2)
        for j in range(2):
            ax2.plot(times, feas["friction_margin"][:, j], label=f"friction margin, leg {j}")
            ax2.plot(times, feas["normal_force"][:, j], "--", label=f"normal force, leg {j}")
        ax2.set_xlabel("t [s]")
        ax2.set_ylabel("[N]")
        ax2.legend(fontsize="small")
        ax2.grid(alpha=0.3)
        apply_limits(fig, args)
        save_figure(fig, args.plot)
    return 0


# ------------------------------------------------------------------ periodic

PERIODIC_COLUMNS = ["n0", "n1", "K0", "theta0", "ly0", "psi0", "delta_phi", "iterations", "residual",
                    "mu1_re", "mu1_im", "mu2_re", "mu2_im", "mu3_re", "mu3_im", "status"]


def periodic_row(n0: float, n1: float, K0: float, theta0: float, method: str) -> List[Any]:
    """One row of ``walker biped periodic``: find_periodic_gait (§10) and its Floquet multipliers."""
    g = biped.find_periodic_gait(n0, n1, K0, theta0, method=method)
    mu = _floquet(g)
    return [n0, n1, K0, theta0, g.ly0, g.psi0, g.delta_phi, g.iterations, g.residual,
            mu[0].real, mu[0].imag, mu[1].real, mu[1].imag, mu[2].real, mu[2].imag, "ok"]


def cmd_periodic(args: argparse.Namespace) -> int:
    given = {k: getattr(args, k) for k in ("n0", "n1", "K0", "theta0")}
    if all(v is not None for v in given.values()) and args.model == DEFAULT_MODEL:
        defaults: Dict[str, float] = {}
        source = "the options"
    else:
        m = _model(args)
        p = m.parameters()
        defaults = {"n0": p.n0, "n1": p.n1, "K0": p.K0, "theta0": m.theta0}
        source = m.name
    values: Dict[str, np.ndarray] = {}
    for k, text in given.items():
        opt = f"--{k}"
        values[k] = np.array([defaults[k]]) if text is None else parse_range(text, opt)
    for k in ("n0", "n1"):
        if np.any(values[k] < 0):
            raise CliError(f"--{k}: must be >= 0, got {values[k].min():g}")
    if np.any(values["K0"] <= 0):
        raise CliError(f"--K0: must be > 0, got {values['K0'].min():g}")
    if np.any(np.abs(values["theta0"]) >= math.pi / 2):
        raise CliError("--theta0: must satisfy |theta0| < pi/2 (the Euler-angle singularity)")
    count = math.prod(len(values[k]) for k in ("n0", "n1", "K0", "theta0"))   # before building them
    if count > 100_000:
        raise CliError(f"--n0/--n1/--K0/--theta0: the ranges give {count} combinations (at most 100000)")
    combos = list(itertools.product(values["n0"], values["n1"], values["K0"], values["theta0"]))
    table = Table(columns=list(PERIODIC_COLUMNS),
                  title=f"natural periodic solution of (4.7) (biped.md §10), parameters from {source}")
    failed = 0
    with Progress("periodic solutions", total=len(combos), unit="solution") as bar:
        for n0, n1, K0, th0 in combos:
            point = [float(n0), float(n1), float(K0), float(th0)]
            try:
                table.rows.append(periodic_row(*point, args.method))
            except (NumericalError, SolverError) as exc:
                if len(combos) == 1:
                    raise
                # in a sweep, a point where the solution does not exist or the search fails
                # is a row of NaNs with the reason; the other points are still computed
                failed += 1
                nan = float("nan")
                table.rows.append(point + [nan] * 11 + [f"failed: {exc}"])
            bar.update(1)
    if failed == len(combos):
        raise NumericalError(f"no periodic solution found at any of the {failed} parameter points "
                             f"(first: {table.rows[0][-1]})")
    if failed:
        print(f"walker: {failed} of {len(combos)} points failed (rows with status 'failed: ...')",
              file=sys.stderr)
    table.meta.update({"method": args.method, "solutions": len(combos) - failed, "failed": failed,
                       "ly0_first_approximation": "−(2/315) n1² (biped.md §11)"})
    if len(combos) == 1:
        table.meta["ly0_first"] = biped.ly0_first(float(combos[0][1]))
        table.meta["delta_phi_approx"] = biped.delta_phi_approx(float(combos[0][0]), float(combos[0][1]),
                                                                float(combos[0][2]))
    emit(table, args)
    if args.plot:
        fig = _figure()
        swept = [k for k in ("n0", "n1", "K0", "theta0") if values[k].size > 1]
        if not swept:
            n0, n1, K0, th0 = (float(x) for x in combos[0])
            g = biped.find_periodic_gait(n0, n1, K0, th0, method=args.method)
            tau = np.linspace(0.0, 4.0, 401)
            r = g.sample(tau)
            ax = fig.add_subplot(1, 2, 1)
            ax.plot(r.psi, r.theta)
            ax.set_xlabel("ψ [rad]")
            ax.set_ylabel("θ [rad]")
            ax.set_title("θ(ψ) over one period")
            ax.grid(alpha=0.3)
            ax2 = fig.add_subplot(1, 2, 2)
            ax2.plot(tau, r.phi - r.phi[0])
            ax2.set_xlabel("τ = t / T0")
            ax2.set_ylabel("φ − φ0 [rad]")
            ax2.set_title(f"spin, Δφ = {g.delta_phi:.4g}")
            ax2.grid(alpha=0.3)
        else:
            key = swept[0]
            col = PERIODIC_COLUMNS.index(key)
            x = np.array([r[col] for r in table.rows])
            ax = fig.add_subplot(1, 2, 1)
            ax.plot(x, [r[4] for r in table.rows], "o-")  # failed points (NaN) leave gaps
            ax.set_xlabel(key)
            ax.set_ylabel("l_y⁰")
            ax.grid(alpha=0.3)
            ax2 = fig.add_subplot(1, 2, 2)
            ax2.plot(x, [r[6] for r in table.rows], "o-")
            ax2.set_xlabel(key)
            ax2.set_ylabel("Δφ [rad]")
            ax2.grid(alpha=0.3)
            if len(swept) > 1:
                fig.suptitle(f"rows in sweep order; x axis {key} (several parameters swept)")
        apply_limits(fig, args)
        save_figure(fig, args.plot)
    return 0


# ------------------------------------------------------------------ torques

JOINTS = ("hip", "knee", "ankle")


def cmd_torques(args: argparse.Namespace) -> int:
    m = _model(args)
    with Progress("joint torques", total=3) as bar:
        gait, motion, track, times = _simulate(m, args)
        bar.update(1)
        legs = []
        for j in range(2):
            legs.append(m.leg_motion(motion, track, j))
            bar.update(1)
    joints = JOINTS[:len(m.leg_lengths)]
    columns = ["t"]
    for j in range(2):
        columns += [f"leg{j}_loaded"] + [f"leg{j}_{jt}_{c}" for jt in joints for c in "xyz"]
    summary = Table(columns=["leg", "joint", "max_abs_torque_Nm", "at_time_s"],
                    title=f"joint torques (2.3) of '{m.name}' over {times[-1] / m.T:g} periods "
                          "(biped.md §6)")
    maxima: Dict[str, float] = {}
    for j, lm in enumerate(legs):
        for jt in joints:
            norms = np.linalg.norm(lm[f"{jt}_torque"], axis=1)
            i = int(np.argmax(norms))
            summary.rows.append([j, jt, float(norms[i]), float(times[i])])
            maxima[f"leg{j}_{jt}"] = float(norms[i])
    rows = []
    for i, t in enumerate(times):
        row: List[Any] = [float(t)]
        for lm in legs:
            row.append(int(lm["loaded"][i]))
            for jt in joints:
                row += [float(v) for v in lm[f"{jt}_torque"][i]]
        rows.append(row)
    meta = {"model": m.name, "source": m.source, "leg_lengths_m": list(m.leg_lengths), "knee": m.knee,
            "max_abs_torque_Nm": maxima, "weight_N": m.weight, "samples": int(times.size)}
    if args.json or args.csv:
        emit(Table(columns=columns, rows=rows, meta=meta, title=summary.title), args)
    else:
        summary.meta.update({k: v for k, v in meta.items() if k != "max_abs_torque_Nm"})
        emit(summary, args)
    if args.plot:
        fig = _figure()
        for j, lm in enumerate(legs):
            ax = fig.add_subplot(2, 1, j + 1)
            for jt in joints:
                ax.plot(times, np.linalg.norm(lm[f"{jt}_torque"], axis=1), label=f"|u| {jt}")
            ax.set_ylabel(f"leg {j}: torque [N m]")
            ax.set_xlabel("t [s]")
            ax.legend(fontsize="small")
            ax.grid(alpha=0.3)
        apply_limits(fig, args)
        save_figure(fig, args.plot)
    return 0


# ------------------------------------------------------------------ registration

def _add_model_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", default=DEFAULT_MODEL, metavar="NAME|FILE",
                   help="built-in 'beletsky' (default; n0 = n1 = 1, K0 = 2) or a TOML file with "
                        "kind = \"biped\" (docs/guides/model-files.md)")


def register(sub) -> None:
    """Add the `biped` subcommand (gait, periodic, torques) to the top-level subparsers."""
    p = sub.add_parser("biped", help="Beletsky's biped: comfortable gait, periodic solution, joint torques",
                       description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    bs = p.add_subparsers(dest="biped_command", required=True, metavar="SUBCOMMAND")

    g = bs.add_parser("gait", help="the comfortable gait: n0, n1, K0, (4.4), 3-D simulation and feasibility")
    _add_model_option(g)
    _simulation_options(g, 2.0)
    add_output_options(g)
    g.set_defaults(func=cmd_gait)

    q = bs.add_parser("periodic", help="the natural periodic solution of (4.7); ranges sweep it")
    _add_model_option(q)
    for k, what, example in (("n0", "n0 = P V T0³ / A (>= 0)", "--n0 0.5:2:4"),
                             ("n1", "n1 = P y0 T0² / A (>= 0)", "--n1 0.5:2:4"),
                             ("K0", "K0 = A / C (> 0)", "--K0 1,2,3"),
                             ("theta0", "initial pitch θ0 [rad], |θ0| < π/2",
                              "--theta0=-0.2:0.2:3 (a value starting with '-' needs the = form)")):
        q.add_argument(f"--{k}", default=None, metavar="VALUES",
                       help=f"{what}: a value, a list x,y,z or a range a:b:n (default: the model's; "
                            f"e.g. {example})")
    q.add_argument("--method", default="newton", choices=("newton", "fixed_point"),
                   help="Newton with the exact Jacobian (default) or the paper's fixed-point iteration (4.8)")
    add_output_options(q)
    q.set_defaults(func=cmd_periodic)

    t = bs.add_parser("torques", help="joint torques (2.3) of both legs over one period")
    _add_model_option(t)
    _simulation_options(t, 1.0)
    add_output_options(t)
    t.set_defaults(func=cmd_torques)
