"""``walker plot {transient,maps}``: single figures of the papers' hexapod results, written to
``--out`` (PNG/PDF/SVG by suffix).

``transient``  the section-4 isotropic six-leg model (hexapod.md §5.5, §8): a step force on one
               leg, the full model (1.6) against the forced slow model (§4.2), and the 1/λ
               (Tikhonov) convergence of the stiff family (2.1) (:func:`walker.plot.transient`);
``maps``       the section-5 MSU machine (§6, §12): stability maps over the foot position
               (reach × depth), one panel per elasticity model (:func:`walker.plot.stability_maps`).
"""
from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from .. import hexapod
from .common import CliError, Progress, check_figure_path, save_figure
from . import printed as P
from .reproduce import DEFAULT_LEG_MASS, section4_leg, section4_model


def cmd_plot_maps(args: argparse.Namespace) -> int:
    from .. import plot

    check_figure_path(args.out, "--out")
    if not 2 <= args.grid <= 400:
        raise CliError(f"--grid: points per axis must be in 2 .. 400, got {args.grid}")
    if args.threads < 0:
        raise CliError(f"--threads: must be >= 0 (0: all cores), got {args.threads}")
    if not (math.isfinite(args.k) and math.isfinite(args.tau) and args.tau > 0):
        raise CliError(f"--k/--tau: must be finite (and tau > 0), got k = {args.k:g}, tau = {args.tau:g}")
    stance = None if args.stance == "six" else list(hexapod.msu_hexapod().tripod)
    variants = {}
    for sensor in args.sensor:
        kw = {"joints": dict(sensor="joints"), "shank": dict(sensor="shank"),
              "shank-axial-soft": dict(sensor="shank", axial_ratio=0.25),
              "shank-axial-stiff": dict(sensor="shank", axial_ratio=4.0)}[sensor]
        machine = hexapod.msu_hexapod(tau=args.tau, knee=args.knee, **kw)
        reach, depth = hexapod.workspace_grid(machine, args.grid, args.grid)
        with Progress(f"map ({sensor}, k = {args.k:g})", total=args.grid * args.grid, unit="pt") as bar:
            variants[sensor] = hexapod.stability_map(machine, reach, depth, gains=[args.k], stance_legs=stance,
                                                     threads=args.threads,
                                                     outputs=plot.stability_map_outputs(args.color),
                                                     progress=bar.points())
    fig = plot.stability_maps(variants, title=f"{args.stance} stance, τ = {args.tau:g} s, knee {args.knee}",
                              color=args.color)
    for name, m in variants.items():
        v = np.asarray(getattr(m, args.color))[0][np.asarray(m.workspace) == 1]
        v = v[np.isfinite(v)]
        if v.size:
            print(f"{name}: {args.color} from {v.min():.3g} to {v.max():.3g} 1/s")
    save_figure(fig, args.out, "--out")
    return 0


def cmd_plot_transient(args: argparse.Namespace) -> int:
    from .. import plot

    check_figure_path(args.out, "--out")
    for name, v in (("--k", args.k), ("--force", args.force), ("--t-end", args.t_end)):
        if not math.isfinite(v):
            raise CliError(f"{name}: must be finite, got {v}")
    if not args.t_end > 0:
        raise CliError(f"--t-end: must be a positive duration [s], got {args.t_end:g}")
    iso = section4_model(section4_leg(args.leg_mass, args.sensor_damping))
    fig, res = plot.transient(iso, args.k, (0.0, 0.0, args.force), t_end=args.t_end,
                              progress=lambda s: print(f"[walker plot transient] {s}", file=sys.stderr, flush=True))
    print(f"full model: {res['steps']} CVODE steps over {args.t_end:g} s; Tikhonov error "
          f"slope over lambda = {res['slope']:.2f} (theory: -1)")
    save_figure(fig, args.out, "--out")
    return 0


def register(sub) -> None:
    """Add the `plot` subcommand and its figures."""
    plot = sub.add_parser("plot", help="figures of the time-domain results")
    plot_sub = plot.add_subparsers(dest="figure", required=True)
    tr = plot_sub.add_parser(
        "transient",
        help="section-4 hexapod: step force on one leg, full vs slow (Tikhonov) model, and the "
             "1/lambda convergence of the stiff family")
    tr.add_argument("--out", default="transient.png", help="output file (png, pdf, svg)")
    k = P.ESTIMATE_K.value   # the printed case of section 4
    tr.add_argument("--k", type=float, default=k, help=f"force-feedback gain (default {k:g})")
    tr.add_argument("--force", type=float, default=-500.0,
                    help="vertical step force on leg 0 [N] (default -500)")
    tr.add_argument("--t-end", type=float, default=3.0, help="duration [s] (default 3)")
    tr.add_argument("--leg-mass", type=float, default=DEFAULT_LEG_MASS)
    tr.add_argument("--sensor-damping", type=float, default=None)
    tr.set_defaults(func=cmd_plot_transient)
    mp = plot_sub.add_parser(
        "maps", help="section-5 MSU hexapod: stability maps over the foot position (reach x depth), "
                     "one panel per elasticity model")
    mp.add_argument("--out", default="maps.png", help="output file (png, pdf, svg)")
    k = P.CLAIM_FAST_K_SIX.value   # the six-leg claim (i) of section 5
    mp.add_argument("--k", type=float, default=k, help=f"force-feedback gain (default {k:g})")
    mp.add_argument("--stance", choices=["six", "tripod"], default="six")
    mp.add_argument("--sensor", nargs="+", default=["shank", "joints"],
                    choices=["shank", "shank-axial-soft", "shank-axial-stiff", "joints"])
    tau = P.MSU_TAU.value   # as printed
    mp.add_argument("--tau", type=float, default=tau, help=f"sensor damping time B = tau C [s] (default {tau:g})")
    mp.add_argument("--knee", choices=["up", "down"], default="up")
    mp.add_argument("--grid", type=int, default=40, help="points per axis (default 40)")
    mp.add_argument("--threads", type=int, default=0, help="threads (default: all cores)")
    mp.add_argument("--color", choices=["stability_degree", "fast_degree", "slow_degree"], default="fast_degree",
                    help="the filled quantity: stability degree of the full system or of a reduced problem")
    mp.set_defaults(func=cmd_plot_maps)
