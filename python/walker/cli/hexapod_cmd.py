"""``walker hexapod {roots,locus,map,freq,simulate}``: the small-motion analyses of
Gorinevsky & Shneider (hexapod.md) for a built-in machine (``--model msu``,
``--model msu-tripod``) or a model file (``--model FILE.toml``, schema in
docs/guides/model-files.md).
"""
from __future__ import annotations

import argparse
import math
from typing import Tuple

import numpy as np

from .. import hexapod
from .common import (
    CliError,
    Progress,
    Table,
    add_output_options,
    apply_limits,
    emit,
    figure_limits,
    increasing,
    parse_range,
    save_figure,
)

BODY_COORDS = ("x", "y", "z", "rx", "ry", "rz")  # the body's six small displacements (§1)


# ------------------------------------------------------------------ the model option

def load_model(args: argparse.Namespace):
    """The model file or built-in named by --model, with --reach/--depth applied."""
    from .. import models

    loaded = models.load(args.model)
    if isinstance(loaded, models.BipedFile):
        raise CliError(f"--model: '{args.model}' is a biped model; `walker hexapod` needs a hexapod "
                       "(kind = \"physical_hexapod\" or \"matrix\")")
    if args.reach is not None or args.depth is not None:
        if not isinstance(loaded, models.HexapodFile):
            raise CliError("--reach/--depth: only a physical hexapod model has a stance to move")
        import dataclasses

        loaded = dataclasses.replace(
            loaded, reach=loaded.reach if args.reach is None else args.reach,
            depth=loaded.depth if args.depth is None else args.depth)
        try:
            loaded.small_motion_model()
        except models.ModelFileError as exc:
            raise CliError(f"--reach/--depth: {exc.reason}") from None
    return loaded


def _physical(loaded, command: str):
    from .. import models

    if not isinstance(loaded, models.HexapodFile):
        raise CliError(f"--model: `walker hexapod {command}` needs a physical hexapod "
                       "(kind = \"physical_hexapod\"), not a matrix model")
    return loaded


def _add_model_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", default="msu",
                   help="built-in machine (msu, msu-tripod) or a model file FILE.toml (default msu)")
    p.add_argument("--reach", type=float, default=None,
                   help="physical hexapod: foot reach from the suspension point [m] (overrides the file)")
    p.add_argument("--depth", type=float, default=None,
                   help="physical hexapod: foot depth below the suspension point [m] (overrides the file)")


def _gains(args: argparse.Namespace, default: str) -> np.ndarray:
    return parse_range(args.k if args.k is not None else default, "--k")


def _model_meta(loaded) -> dict:
    meta = {"model": loaded.name}
    if hasattr(loaded, "reach"):
        meta.update(reach_m=loaded.reach, depth_m=loaded.depth,
                    stance_legs=("all" if loaded.stance_legs is None else list(loaded.stance_legs)))
    return meta


# ------------------------------------------------------------------ roots

def cmd_roots(args: argparse.Namespace) -> int:
    loaded = load_model(args)
    model = loaded.small_motion_model()
    ks = _gains(args, "160")
    if ks.size == 1:
        k = float(ks[0])
        cr = hexapod.characteristic_roots(model, k, eigenvectors=True)  # for the backward errors
        table = Table(
            ["re", "im", "freq_hz", "damping_ratio", "backward_error"],
            title=f"characteristic roots of det(M z^2 + D z + K(k)) (hexapod.md §3), k = {k:g}",
            meta=dict(_model_meta(loaded), k=k, legs=model.num_legs, roots=len(cr),
                      stable=bool(cr.stable), stability_degree_per_s=cr.stability_degree,
                      method=cr.method))
        # the API's order (walker.poly): real part descending, a conjugate pair adjacent with
        # the positive imaginary part first
        for i in range(len(cr.values)):
            z = cr.values[i]
            a = abs(z)
            table.rows.append([z.real, z.imag, a / (2 * math.pi), (-z.real / a) if a > 0 else float("nan"),
                               float(cr.backward_error[i])])
    else:
        table = Table(["k", "stable", "stability_degree_per_s", "dominant_re", "dominant_im"],
                      title="stability over the gain k (hexapod.md §3)", meta=_model_meta(loaded))
        with Progress("roots", total=ks.size, unit="k") as bar:
            for k in ks:
                cr = hexapod.characteristic_roots(model, float(k))
                z = cr.values[int(np.argmax(cr.values.real))]
                table.rows.append([float(k), bool(cr.stable), cr.stability_degree, z.real, abs(z.imag)])
                bar.update()
    emit(table, args)
    if args.plot:
        fig = _roots_figure(table, ks)
        apply_limits(fig, args)
        save_figure(fig, args.plot)
    return 0


def _roots_figure(table: Table, ks: np.ndarray):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.8))
    ax = fig.add_subplot()
    if ks.size == 1:
        re = [r[0] for r in table.rows]
        im = [r[1] for r in table.rows]
        ax.scatter(re, im, marker="x", color="C0")
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_xlabel("Re z [1/s]")
        ax.set_ylabel("Im z [rad/s]")
        ax.set_title(f"characteristic roots, k = {ks[0]:g}")
    else:
        ax.plot(ks, [r[2] for r in table.rows], color="C0")
        ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("force-feedback gain k [-]")
        ax.set_ylabel("stability degree -max Re z [1/s]")
        ax.set_title("stability degree over k")
    ax.grid(True, alpha=0.3)
    return fig


# ------------------------------------------------------------------ locus

def cmd_locus(args: argparse.Namespace) -> int:
    from .. import locus

    loaded = load_model(args)
    model = loaded.small_motion_model()
    ks = increasing(_gains(args, "0:1000:401"), "--k")
    if ks.size < 2:
        raise CliError("--k: a root locus needs at least two gains (e.g. 0:1000:401)")
    # one sweep: the certified grid locus, the crossings bracketed on it, the intervals from them
    L = locus.root_locus(model, ks)
    crossings = locus.imaginary_axis_crossings(model, float(ks[0]), float(ks[-1]), locus=L)
    intervals = locus.stable_intervals(model, float(ks[0]), float(ks[-1]), crossings=crossings)
    stable_text = ["{}{:.10g}, {:.10g}{}".format("[" if lo_c else "(", lo, hi, "]" if hi_c else ")")
                   for lo, hi, lo_c, hi_c in intervals]
    meta = dict(_model_meta(loaded), k_from=float(ks[0]), k_to=float(ks[-1]), points=len(L.p),
                branches=L.roots.shape[1], crossings=len(crossings),
                stable_for_k_in=stable_text or ["nowhere"])
    if args.branches:
        table = Table(["k", "branch", "re", "im"], meta=meta,
                      title="root locus: tracked branches over k (walker.locus)")
        for i, k in enumerate(L.p):
            for b in range(L.roots.shape[1]):
                z = L.roots[i, b]
                table.rows.append([float(k), b, z.real, z.imag])
    else:
        table = Table(["k", "omega_rad_s", "direction", "multiplicity"], meta=meta,
                      title="imaginary-axis crossings of the root locus (stability boundaries)")
        for c in crossings:
            table.rows.append([c["p"], c["omega"], c["direction"], c.get("multiplicity", 1)])
    emit(table, args)
    if args.plot:
        from .. import plot

        xlim, ylim = figure_limits(args)
        ax = plot.root_locus(L, crossings=crossings, xlim=xlim, ylim=ylim,
                             title=f"{loaded.name}: k in [{ks[0]:g}, {ks[-1]:g}]")
        save_figure(ax, args.plot)
    return 0


# ------------------------------------------------------------------ map

MAP_COLUMNS = ["reach_m", "depth_m", "in_workspace", "stability_degree_per_s", "fast_degree_per_s",
               "slow_degree_per_s", "rho_2_7", "rho_2_12", "rho_2_12_scalar"]
MAP_FIELDS = ("stability_degree", "fast_degree", "slow_degree", "fast_rho", "slow_rho", "slow_rho_scalar")


def cmd_map(args: argparse.Namespace) -> int:
    loaded = _physical(load_model(args), "map")
    ks = _gains(args, "40")
    reach = increasing(parse_range(args.reach_range, "--reach-range"), "--reach-range")
    depth = increasing(parse_range(args.depth_range, "--depth-range"), "--depth-range")
    if args.threads < 0:
        raise CliError(f"--threads: must be >= 0 (0: all cores), got {args.threads}")
    with Progress("stability map", total=reach.size * depth.size, unit="pt") as bar:
        # only what the table and the figure show (MAP_FIELDS covers every colour and contour
        # of plot.stability_maps): no exact per-eigenvector tests
        maps = hexapod.stability_map(loaded.machine, reach, depth, gains=[float(k) for k in ks],
                                     stance_legs=loaded.stance_legs, threads=args.threads,
                                     outputs=MAP_FIELDS, progress=bar.points())
    ws = np.asarray(maps.workspace) == 1
    table = Table(["k"] + MAP_COLUMNS,
                  meta=dict(model=loaded.name, gains=[float(k) for k in ks], l2_m=maps.l2,
                            length_unit_m=maps.length_unit, points=int(reach.size * depth.size),
                            in_workspace=int(np.count_nonzero(ws)),
                            note="(2.7) / (2.12) hold where rho > 1; values are NaN outside the workspace"),
                  title="stability map over the foot position (hexapod.md §6.5)")
    arrays = [np.asarray(getattr(maps, f)) for f in MAP_FIELDS]   # (gain, depth, reach)
    for g, k in enumerate(ks):
        for j, d in enumerate(depth):
            for i, r in enumerate(reach):
                inside = bool(ws[j, i])
                table.rows.append([float(k), float(r), float(d), inside] +
                                  [float(a[g, j, i]) if inside else float("nan") for a in arrays])
    emit(table, args)
    if args.plot:
        from .. import plot

        xlim, ylim = figure_limits(args)
        fig = plot.stability_maps({loaded.name: maps}, color=args.color, title=f"{loaded.name}, k = {ks[0]:g}",
                                  xlim=xlim, ylim=ylim)
        save_figure(fig, args.plot)
    return 0


# ------------------------------------------------------------------ freq

def _output_index(name: str, n: int) -> int:
    if name in BODY_COORDS:
        return BODY_COORDS.index(name)
    try:
        i = int(name)
    except ValueError:
        raise CliError(f"--output: '{name}' is neither a body coordinate ({', '.join(BODY_COORDS)}) "
                       f"nor a coordinate index 0..{n - 1}") from None
    if not 0 <= i < n:
        raise CliError(f"--output: coordinate index {i} is outside 0..{n - 1}")
    return i


def _leg_axis(text: str, legs: int, option: str) -> Tuple[int, int]:
    parts = text.split(":")
    if len(parts) != 2 or parts[1] not in ("x", "y", "z"):
        raise CliError(f"{option}: '{text}' is not LEG:AXIS (e.g. 0:z)")
    try:
        leg = int(parts[0])
    except ValueError:
        raise CliError(f"{option}: leg '{parts[0]}' is not an integer") from None
    if not 0 <= leg < legs:
        raise CliError(f"{option}: leg {leg} is outside 0..{legs - 1} (the model's stance legs)")
    return leg, "xyz".index(parts[1])


def cmd_freq(args: argparse.Namespace) -> int:
    loaded = load_model(args)
    model = loaded.small_motion_model()
    ks = _gains(args, "80,160,320")
    f = parse_range(args.f, "--f")
    if np.any(f < 0):
        raise CliError("--f: frequencies must be >= 0 Hz")
    leg, axis = _leg_axis(args.input, model.num_legs, "--input")
    out = _output_index(args.output, model.dimension)
    col = 3 * leg + axis
    table = Table(["k", "f_hz", "amplitude_m_per_N", "phase_deg"],
                  title=f"frequency response: force on leg {leg} along {'xyz'[axis]} -> "
                        f"coordinate {args.output} (hexapod.md §5.5)",
                  meta=dict(_model_meta(loaded), input=args.input, output=args.output))
    curves = []
    for k in ks:
        H = hexapod.frequency_response(model, float(k), 2 * math.pi * f).response[out, col]
        curves.append(H)
        for fi, h in zip(f, H):
            table.rows.append([float(k), float(fi), abs(h), math.degrees(np.angle(h))])
    emit(table, args)
    if args.plot:
        from matplotlib.figure import Figure

        fig = Figure(figsize=(6.4, 4.8))
        ax = fig.add_subplot()
        for k, H in zip(ks, curves):
            ax.loglog(f, np.abs(H), label=f"k = {k:g}")
        ax.set_xlabel("frequency f [Hz]")
        ax.set_ylabel("|H| [m/N]" if out < 3 or out >= 6 else "|H| [rad/N]")
        ax.set_title(f"{loaded.name}: leg {leg} {'xyz'[axis]}-force -> {args.output}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
        apply_limits(fig, args)
        save_figure(fig, args.plot)
    return 0


# ------------------------------------------------------------------ simulate

def cmd_simulate(args: argparse.Namespace) -> int:
    loaded = load_model(args)
    model = loaded.small_motion_model()
    k = parse_range(args.k if args.k is not None else "160", "--k")
    if k.size != 1:
        raise CliError("--k: simulate takes one gain")
    k = float(k[0])
    if not (math.isfinite(args.t_end) and args.t_end > 0):
        raise CliError(f"--t-end: must be a positive duration [s], got {args.t_end:g}")
    if args.samples < 2:
        raise CliError(f"--samples: at least 2, got {args.samples}")
    leg, axis = _leg_axis(args.force_on, model.num_legs, "--force-on")
    if not math.isfinite(args.step_force):
        raise CliError("--step-force: must be finite")
    F = np.zeros(3)
    F[axis] = args.step_force
    times = np.linspace(0.0, args.t_end, args.samples)
    tr = hexapod.simulate(model, k, times, forces=[hexapod.Forcing.step(leg, F)], rtol=args.rtol)
    q = np.asarray(tr.q)
    table = Table(["t_s"] + [f"body_{c}" for c in BODY_COORDS],
                  title=f"step force {args.step_force:g} N on leg {leg} along {'xyz'[axis]} at t = 0, k = {k:g} "
                        "(the (1.6) system on CVODE BDF)",
                  meta=dict(_model_meta(loaded), k=k, cvode_steps=int(tr.stats.steps),
                            final_body=[float(v) for v in q[-1, :6]]))
    for t, row in zip(times, q):
        table.rows.append([float(t)] + [float(v) for v in row[:6]])
    emit(table, args)
    if args.plot:
        from matplotlib.figure import Figure

        fig = Figure(figsize=(6.4, 4.8))
        ax = fig.add_subplot()
        for c in range(3):
            ax.plot(times, 1e3 * q[:, c], label=f"body {BODY_COORDS[c]}")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("body displacement [mm]")
        ax.set_title(f"{loaded.name}: step force on leg {leg}, k = {k:g}")
        ax.grid(True, alpha=0.3)
        ax.legend()
        apply_limits(fig, args)
        save_figure(fig, args.plot)
    return 0


# ------------------------------------------------------------------ parser

def register(sub) -> None:
    """Add the `hexapod` subcommand and its five analyses."""
    hp = sub.add_parser("hexapod", help="small-motion stability of a hexapod (Gorinevsky & Shneider)",
                        description="Small-motion analyses of a walking machine with force feedback "
                                    "(hexapod.md). Gains and grids: a:b:n, log:a:b:n or x,y,z.")
    hsub = hp.add_subparsers(dest="analysis", required=True, metavar="ANALYSIS")

    p = hsub.add_parser("roots", help="characteristic roots and stability at one or several gains k")
    _add_model_options(p)
    p.add_argument("--k", default=None, help="gain(s) k (default 160; a range gives one row per k)")
    add_output_options(p)
    p.set_defaults(func=cmd_roots)

    p = hsub.add_parser("locus", help="root locus over k and its imaginary-axis crossings")
    _add_model_options(p)
    p.add_argument("--k", default=None, help="gain grid (default 0:1000:401)")
    p.add_argument("--branches", action="store_true", help="rows are the tracked branch points, not the crossings")
    add_output_options(p)
    p.set_defaults(func=cmd_locus)

    p = hsub.add_parser("map", help="stability map over the foot position (physical hexapod, §6.5)")
    _add_model_options(p)
    p.add_argument("--k", default=None, help="gain(s) (default 40)")
    p.add_argument("--reach-range", default="0.08:0.26:19", help="reach grid [m] (default 0.08:0.26:19)")
    p.add_argument("--depth-range", default="0.04:0.24:21", help="depth grid [m] (default 0.04:0.24:21)")
    p.add_argument("--threads", type=int, default=0, help="threads (default: all cores)")
    p.add_argument("--color", choices=["stability_degree", "fast_degree", "slow_degree"], default="fast_degree",
                   help="the filled quantity of --plot")
    add_output_options(p)
    p.set_defaults(func=cmd_map)

    p = hsub.add_parser("freq", help="frequency response from a leg force to a body coordinate")
    _add_model_options(p)
    p.add_argument("--k", default=None, help="gain(s) (default 80,160,320: the experiment's)")
    p.add_argument("--f", default="log:0.1:100:121", help="frequencies [Hz] (default log:0.1:100:121)")
    p.add_argument("--input", default="0:z", help="LEG:AXIS of the force (default 0:z)")
    p.add_argument("--output", default="z", help="body coordinate x y z rx ry rz or an index (default z)")
    add_output_options(p)
    p.set_defaults(func=cmd_freq)

    p = hsub.add_parser("simulate", help="transient after a step force on one leg (CVODE)")
    _add_model_options(p)
    p.add_argument("--k", default=None, help="gain (default 160)")
    p.add_argument("--force-on", default="0:z", help="LEG:AXIS of the step force (default 0:z)")
    p.add_argument("--step-force", type=float, default=-500.0, metavar="N",
                   help="step force [N] (default -500)")
    p.add_argument("--t-end", type=float, default=3.0, help="duration [s] (default 3)")
    p.add_argument("--samples", type=int, default=301, help="output times (default 301)")
    p.add_argument("--rtol", type=float, default=1e-8, help="CVODE relative tolerance (default 1e-8)")
    add_output_options(p)
    p.set_defaults(func=cmd_simulate)
