"""``walker plot {transient,maps}``: single figures of the papers' hexapod results, written to
``--plot FILE`` (PNG/PDF/SVG by suffix; required: these commands have no other output file).

``transient``  the section-4 isotropic six-leg model (hexapod.md §5.5, §8): a step force on one
               leg, the full model (1.6) against the forced slow model (§4.2), and the 1/λ
               (Tikhonov) convergence of the stiff family (2.1) (:func:`walker.plot.transient`);
``maps``       stability maps over the foot position (reach × depth) (§6, §12): by default the
               section-5 MSU machine, one panel per elasticity model (``--sensor``); with
               ``--model`` one panel for any machine ``walker hexapod map`` accepts (a built-in
               name or a physical-hexapod model file) (:func:`walker.plot.stability_maps`).

An existing ``--plot`` file is overwritten only if walker wrote it (the metadata mark of
:func:`walker.plot.save`) or with ``--force``. ``--xlim a:b`` / ``--ylim a:b`` set the axes'
ranges (transient: of every panel; maps: reach and depth in units of l2).
"""
from __future__ import annotations

import argparse
import math

import numpy as np

from .. import hexapod
from .common import (
    FIGURE_NOTE,
    CliError,
    Progress,
    add_figure_options,
    figure_limits,
    require_figure_path,
    save_figure,
)
from . import printed as P
from .reproduce import DEFAULT_LEG_MASS, section4_leg, section4_model

_SENSORS = {"joints": dict(sensor="joints"), "shank": dict(sensor="shank"),
            "shank-axial-soft": dict(sensor="shank", axial_ratio=0.25),
            "shank-axial-stiff": dict(sensor="shank", axial_ratio=4.0)}


def _map_variants(args: argparse.Namespace):
    """label -> (machine, stance legs or None) of the panels, and the figure's title."""
    if args.model is not None:
        from .. import models

        for opt, value in (("--sensor", args.sensor), ("--tau", args.tau), ("--knee", args.knee)):
            if value is not None:
                raise CliError(f"{opt}: varies the built-in MSU machine; with --model the model "
                               "(file) defines the machine")
        loaded = models.load(args.model)
        if not isinstance(loaded, models.HexapodFile):
            raise CliError(f"--model: `walker plot maps` needs a physical hexapod (a built-in "
                           f"machine or kind = \"physical_hexapod\"), got '{args.model}'")
        machine = loaded.machine
        if args.stance is None:
            stance = loaded.stance_legs
        else:
            stance = None if args.stance == "six" else list(machine.tripod)
        legs = "all legs" if stance is None else f"legs {', '.join(str(i) for i in stance)}"
        return {loaded.name: (machine, stance)}, f"{loaded.name}: {legs}"
    tau = P.MSU_TAU.value if args.tau is None else args.tau
    if not (math.isfinite(tau) and tau > 0):
        raise CliError(f"--tau: must be finite and > 0, got {tau:g}")
    knee = args.knee or "up"
    stance_name = args.stance or "six"
    stance = None if stance_name == "six" else list(hexapod.msu_hexapod().tripod)
    panels = {s: (hexapod.msu_hexapod(tau=tau, knee=knee, **_SENSORS[s]), stance)
              for s in (args.sensor or ["shank", "joints"])}
    return panels, f"{stance_name} stance, τ = {tau:g} s, knee {knee}"


def cmd_plot_maps(args: argparse.Namespace) -> int:
    from .. import plot

    require_figure_path(args)
    xlim, ylim = figure_limits(args)
    if not 2 <= args.grid <= 400:
        raise CliError(f"--grid: points per axis must be in 2 .. 400, got {args.grid}")
    if args.threads < 0:
        raise CliError(f"--threads: must be >= 0 (0: all cores), got {args.threads}")
    if not math.isfinite(args.k):
        raise CliError(f"--k: must be finite, got {args.k:g}")
    panels, title = _map_variants(args)
    variants = {}
    for name, (machine, stance) in panels.items():
        reach, depth = hexapod.workspace_grid(machine, args.grid, args.grid)
        with Progress(f"map ({name}, k = {args.k:g})", total=args.grid * args.grid, unit="pt") as bar:
            variants[name] = hexapod.stability_map(machine, reach, depth, gains=[args.k], stance_legs=stance,
                                                   threads=args.threads,
                                                   outputs=plot.stability_map_outputs(args.color),
                                                   progress=bar.points())
    fig = plot.stability_maps(variants, title=title, color=args.color, xlim=xlim, ylim=ylim)
    for name, m in variants.items():
        v = np.asarray(getattr(m, args.color))[0][np.asarray(m.workspace) == 1]
        v = v[np.isfinite(v)]
        if v.size:
            print(f"{name}: {args.color} from {v.min():.3g} to {v.max():.3g} 1/s")
    save_figure(fig, args.plot)
    return 0


def cmd_plot_transient(args: argparse.Namespace) -> int:
    from .. import plot

    require_figure_path(args)
    xlim, ylim = figure_limits(args)
    for name, v in (("--k", args.k), ("--step-force", args.step_force), ("--t-end", args.t_end)):
        if not math.isfinite(v):
            raise CliError(f"{name}: must be finite, got {v}")
    if not args.t_end > 0:
        raise CliError(f"--t-end: must be a positive duration [s], got {args.t_end:g}")
    iso = section4_model(section4_leg(args.leg_mass, args.sensor_damping))
    lambdas = (1, 3, 10, 30, 100)
    # progress (one step per lambda of the stiff family) only on a terminal: Progress is silent otherwise
    with Progress("stiff family", total=len(lambdas), unit="lambda") as bar:
        fig, res = plot.transient(iso, args.k, (0.0, 0.0, args.step_force), t_end=args.t_end,
                                  progress=lambda s: bar.update(1, s), lambdas=lambdas,
                                  xlim=xlim, ylim=ylim)
    print(f"full model: {res['steps']} CVODE steps over {args.t_end:g} s; Tikhonov error "
          f"slope over lambda = {res['slope']:.2f} (theory: -1)")
    save_figure(fig, args.plot)
    return 0


def _renamed_out(option_strings, dest, **kw):  # noqa: ANN001  (argparse action factory)
    class RenamedOut(argparse.Action):
        def __call__(self, parser, namespace, values, option_string=None):
            parser.error("--out: renamed to --plot FILE (as in every other walker command)")   # exit 2

    return RenamedOut(option_strings, dest, **kw)


def register(sub) -> None:
    """Add the `plot` subcommand and its figures."""
    plot = sub.add_parser("plot", help="single figures: the section-4 transient, section-5 maps",
                          description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    plot_sub = plot.add_subparsers(dest="figure", required=True)
    tr = plot_sub.add_parser(
        "transient",
        help="section-4 hexapod: step force on one leg, full vs slow (Tikhonov) model, and the "
             "1/lambda convergence of the stiff family",
        description="The section-4 isotropic six-leg model (built in; the stiff family (2.1) needs "
                    "an isotropic model, so there is no --model). Writes --plot FILE (required). "
                    + FIGURE_NOTE)
    add_figure_options(tr, "the figure file to write (required)")
    tr.add_argument("--out", action=_renamed_out, help=argparse.SUPPRESS)
    k = P.ESTIMATE_K.value   # the printed case of section 4
    tr.add_argument("--k", type=float, default=k, help=f"force-feedback gain (default {k:g})")
    tr.add_argument("--step-force", type=float, default=-500.0, metavar="N",
                    help="vertical step force on leg 0 [N] (default -500)")
    tr.add_argument("--t-end", type=float, default=3.0, help="duration [s] (default 3)")
    tr.add_argument("--leg-mass", type=float, default=DEFAULT_LEG_MASS)
    tr.add_argument("--sensor-damping", type=float, default=None)
    tr.set_defaults(func=cmd_plot_transient)
    mp = plot_sub.add_parser(
        "maps", help="stability maps over the foot position (reach x depth): the section-5 MSU "
                     "machine per elasticity model, or --model",
        description="Stability maps over the foot position. Writes --plot FILE (required). "
                    + FIGURE_NOTE)
    add_figure_options(mp, "the figure file to write (required)")
    mp.add_argument("--out", action=_renamed_out, help=argparse.SUPPRESS)
    mp.add_argument("--model", default=None, metavar="NAME|FILE",
                    help="one panel for this machine: a built-in name (msu, msu-tripod) or a physical "
                         "hexapod model file FILE.toml, as `walker hexapod map` accepts (default: the "
                         "MSU machine, one panel per --sensor)")
    k = P.CLAIM_FAST_K_SIX.value   # the six-leg claim (i) of section 5
    mp.add_argument("--k", type=float, default=k, help=f"force-feedback gain (default {k:g})")
    mp.add_argument("--stance", choices=["six", "tripod"], default=None,
                    help="legs in stance (default six; with --model the model's)")
    mp.add_argument("--sensor", nargs="+", default=None,
                    choices=["shank", "shank-axial-soft", "shank-axial-stiff", "joints"],
                    help="MSU elasticity models, one panel each (default shank joints; not with --model)")
    tau = P.MSU_TAU.value   # as printed
    mp.add_argument("--tau", type=float, default=None,
                    help=f"MSU sensor damping time B = tau C [s] (default {tau:g}; not with --model)")
    mp.add_argument("--knee", choices=["up", "down"], default=None, help="MSU knee (default up; not with --model)")
    mp.add_argument("--grid", type=int, default=40, help="points per axis (default 40)")
    mp.add_argument("--threads", type=int, default=0, help="threads (default: all cores)")
    mp.add_argument("--color", choices=["stability_degree", "fast_degree", "slow_degree"], default="fast_degree",
                    help="the filled quantity: stability degree of the full system or of a reduced problem")
    mp.set_defaults(func=cmd_plot_maps)
