"""``walker reproduce``: the reproduction report.

Computes what the two papers print (biped.md §14, hexapod.md §12), puts each printed value beside
walker's number with a verdict (walker.cli.verdicts), draws the papers' figures and writes
``report.md``, a self-contained ``report.html`` (figures embedded) and the PNGs into ``--out``.
A second run removes every file the previous one wrote (listed in ``.walker-report.json``)
before writing, so nothing stale survives.
"""
from __future__ import annotations

import argparse
import base64
import html
import json
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Optional

import numpy as np

from .. import __version__, hexapod
from . import printed as P
from . import verdicts as V
from .common import CliError, Progress

MANIFEST = ".walker-report.json"


@dataclass
class Figure:
    file: str
    caption: str


@dataclass
class Report:
    """The report as Markdown blocks and figures (rendered to report.md and report.html)."""

    title: str
    blocks: List[str] = field(default_factory=list)
    figures: List[Figure] = field(default_factory=list)
    verdicts: List[V.Verdict] = field(default_factory=list)

    def markdown(self) -> str:
        return "\n".join(self.blocks)

    def html(self, out: Path) -> str:
        import markdown

        body = markdown.markdown(self.markdown(), extensions=["tables"], output_format="html")

        def embed(m: "re.Match[str]") -> str:
            src = html.unescape(m.group(1))
            data = base64.b64encode((out / src).read_bytes()).decode("ascii")
            return f'src="data:image/png;base64,{data}"'

        body = re.sub(r'src="([^"]+\.png)"', embed, body)
        style = ("body{font-family:system-ui,sans-serif;max-width:75em;margin:2em auto;padding:0 1em;"
                 "line-height:1.4;color:#222}table{border-collapse:collapse;margin:1em 0;font-size:.9em}"
                 "th,td{border:1px solid #ccc;padding:.25em .5em;vertical-align:top}th{background:#f3f3f3}"
                 "img{max-width:100%;border:1px solid #eee}code{background:#f6f6f6}")
        return (f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                f"<title>{html.escape(self.title)}</title>\n<style>{style}</style>\n</head>\n<body>\n"
                f"{body}\n</body>\n</html>\n")


def _remove_previous(out: Path) -> None:
    """Delete the files the previous run listed in its manifest (and the manifest)."""
    man = out / MANIFEST
    if not man.exists():
        return
    try:
        files = json.loads(man.read_text(encoding="utf-8"))["files"]
    except (ValueError, KeyError, TypeError):
        raise CliError(f"--out: {man} is not a walker report manifest; remove it or choose another directory") from None
    for name in files:
        p = out / Path(name).name  # only plain names inside out
        if p.is_file():
            p.unlink()
    man.unlink()


def build_report(args: argparse.Namespace, out: Optional[Path], bar: Optional[Progress] = None) -> Report:
    """Compute everything; figures are written into `out` (None: no figures)."""
    from . import reproduce as R

    step = (lambda note: bar.update(1, note)) if bar is not None else (lambda note: None)
    rep = Report(f"walker {__version__}: reproduction report")
    leg = R.section4_leg(args.leg_mass, args.sensor_damping)
    M = R.SECTION4["M"]

    step("section 4")
    s4 = R.section4_report(leg, M, R.SECTION4_GAINS)
    s4full = R.section4_full_model_report(leg, M, R.SECTION4_GAINS)
    step("biped")
    bip = R.biped_report()
    bv = V.biped_verdicts()
    step("root loci")
    loci_md, loci = R.locus_report()
    claims, maps = [], None
    if args.section5:
        step("section 5 maps")
        from . import section5

        claims, maps = section5.claims(args.grid)
    step("stances")
    scan = V.stance_scan(5)
    hv = V.hexapod_verdicts(leg, M, scan, claims)
    rep.verdicts = bv + hv

    rep.blocks.append(f"# {rep.title}\n")
    rep.blocks.append(
        "Every value the two papers print (biped.md §14, hexapod.md §12) beside the number walker computes, "
        "the equation it comes from and a verdict: **reproduces** (equal, or the printed statement holds), "
        "**rounded** (the printed number is walker's rounded, or a '~' statement of the same order) or "
        "**does not reproduce** (with the reason). Beletsky, *Dynamics of biped walking* (biped); "
        "Gorinevsky & Shneider, *small motions of a walking machine with force feedback* (hexapod).\n")
    rep.blocks.append("## Summary: the printed values\n")
    rep.blocks.append(V.summary_markdown(rep.verdicts))

    if out is not None:
        step("figures")
        _figures(rep, out, leg, M, loci, maps, args)
        rep.blocks.append("## Figures\n")
        for f in rep.figures:
            rep.blocks.append(f"![{f.caption}]({f.file})\n\n*{f.caption}*\n")

    rep.blocks.append("## Details\n")
    rep.blocks += [s4, s4full, bip, loci_md]
    if args.section5:
        from . import section5

        rep.blocks.append(section5.table(claims, args.grid))
    if args.stance_grid > 0:
        step("stance grid")
        from .. import locus

        msu = hexapod.msu_hexapod()
        n = args.stance_grid
        sb = locus.stance_boundaries(msu, np.linspace(0.10, 0.24, n), np.linspace(0.06, 0.22, n),
                                     R.STANCE_K[0], R.STANCE_K[1])
        rep.blocks.append(R.stance_boundary_report(sb))
        if out is not None:
            from .. import plot

            _save(rep, out, "stance_boundary_six_legs.png",
                  plot.stance_boundary(sb, l2=msu.legs[0].l2,
                                       title="MSU hexapod, six legs: stability boundary in k over the stance grid"),
                  "Stability boundary in k over the stance grid (MSU hexapod, six legs; walker.locus.stance_boundaries).",
                  section=True)
    rep.blocks.append(f"\n---\nwalker {__version__}, generated {time.strftime('%Y-%m-%d %H:%M:%S %Z')}.\n")
    return rep


def _save(rep: Report, out: Path, name: str, fig, caption: str, section: bool = False) -> None:
    """Write `fig` (a Figure or, from a one-axes plot function, an Axes) with walker.plot.save."""
    from .. import plot

    plot.save(fig, out / name, dpi=110)
    rep.figures.append(Figure(name, caption))
    if section:
        rep.blocks.append(f"![{caption}]({name})\n\n*{caption}*\n")


def _figures(rep: Report, out: Path, leg, M: float, loci: dict, maps: Optional[dict], args) -> None:
    from .. import plot
    from .reproduce import section4_model

    n0, n1, K0 = (P.BIPED_CASE[x] for x in ("n0", "n1", "K0"))
    case = f"n0 = n1 = {n0:g}" if n0 == n1 else f"n0 = {n0:g}, n1 = {n1:g}"
    _save(rep, out, "fig2_momentum_parabola.png", plot.momentum_parabola(),
          "Fig. 2 (biped): the periodic part of the angular momentum (4.5), Δl_y against Δl_x.")
    _save(rep, out, "fig4_theta_psi.png", plot.theta_psi(n0, n1, K0),
          f"Fig. 4 (biped): θ(ψ) over a period, {case}, K0 = {K0:g}: first (4.10) and second (4.11) "
          "approximations and the exact periodic solution of (4.7).")
    _save(rep, out, "fig5_spin.png", plot.spin(n0, K0=K0),
          f"Fig. 5 (biped): φ − φ0 against τ for n0 = {n0:g} and several n1 (exact periodic solutions, K0 = {K0:g}).")
    _save(rep, out, "fig6_periodic_vs_n0.png", plot.periodic_dependence("n0", fixed=n1, K0=K0),
          f"Fig. 6 (biped): the periodic solution against n0 at n1 = {n1:g} (exact; first approximations dashed).")
    _save(rep, out, "fig7_periodic_vs_n1.png", plot.periodic_dependence("n1", fixed=n0, K0=K0),
          f"Fig. 7 (biped): the periodic solution against n1 at n0 = {n0:g}.")
    gains = P.EXPERIMENT_GAINS.value
    _save(rep, out, "hexapod_frequency_responses.png", plot.frequency_responses(section4_model(leg, M), gains=gains),
          "The experiment (hexapod §4): frequency responses of the isotropic six-leg model for "
          f"k = {', '.join(f'{k:g}' for k in gains)}.")
    for label, (Lc, cr) in loci.items():
        _save(rep, out, f"root_locus_{label.replace(' ', '_')}.png",
              plot.root_locus(Lc, crossings=cr, xlim=(-60, 5), title=f"MSU hexapod, {label}, k in [0, 1000]"),
              f"Root locus of the MSU hexapod ({label}) for 0 ≤ k ≤ 1000 (walker.locus).")
    if maps is not None:
        from . import section5

        six = section5.fast_region_maps(maps, section5.CLAIM_I)
        tri = section5.fast_region_maps(maps, section5.CLAIM_II)
        k6, k3 = P.CLAIM_FAST_K_SIX, P.CLAIM_FAST_K_TRIPOD
        if six:
            _save(rep, out, f"map_six_legs_k{k6.value:g}.png",
                  plot.stability_maps(six, color="fast_degree", title=f"six legs, {k6.text}: elasticity models"),
                  f"Section 5: stability maps over the foot position, six legs, {k6.text} ((2.7) region boundaries).")
        if tri:
            _save(rep, out, f"map_tripod_k{k3.value:g}.png",
                  plot.stability_maps(tri, color="fast_degree", title=f"tripod, {k3.text}: elasticity models"),
                  f"Section 5: tripod, {k3.text}.")
        slow = maps.get(section5.CLAIM_III)
        if slow is not None:
            _save(rep, out, "map_six_legs_slow.png",
                  plot.stability_maps({"six legs (shank c_a = c_l)": slow}, gain_index=len(slow.gains) - 1,
                                      color="slow_degree", title="the slow conditions (2.12), (2.10)"),
                  f"Section 5: the slow conditions (2.12), (2.10), six legs, k = {slow.gains[-1]:g}.")


def summary_text(verdicts, width: int = 110) -> str:
    """The verdict table for a terminal: one wrapped entry per printed value."""
    import textwrap

    lines = []
    for v in verdicts:
        head = f"{v.paper:<8s}{v.verdict.upper():<20s}"
        text = f"{v.quantity} [{v.equation}]: printed {v.printed}; walker: {v.computed}" + (f" — {v.why}" if v.why else "")
        lines += textwrap.wrap(text, width=width, initial_indent=head, subsequent_indent=" " * len(head))
    counts = {k: sum(v.verdict == k for v in verdicts) for k in (V.REPRODUCES, V.ROUNDED, V.DOES_NOT)}
    lines.append("")
    lines.append(f"{len(verdicts)} printed values: {counts[V.REPRODUCES]} reproduce, {counts[V.ROUNDED]} rounded, "
                 f"{counts[V.DOES_NOT]} do not reproduce")
    return "\n".join(lines)


def cmd_reproduce(args: argparse.Namespace) -> int:
    if not (args.leg_mass > 0):
        raise CliError(f"--leg-mass: must be positive, got {args.leg_mass:g}")
    if args.grid < 3:
        raise CliError(f"--grid: at least 3 points per axis, got {args.grid}")
    if args.stance_grid < 0:
        raise CliError(f"--stance-grid: must be >= 0, got {args.stance_grid}")
    out = Path(args.out) if args.out else None
    if out is not None:
        if out.exists() and not out.is_dir():
            raise CliError(f"--out: '{out}' exists and is not a directory")
        out.mkdir(parents=True, exist_ok=True)
        _remove_previous(out)
    stages = 4 + (out is not None) + (args.stance_grid > 0) + bool(args.section5)
    with Progress("walker reproduce", total=stages, unit="stage") as bar:
        rep = build_report(args, out, bar)
    print(f"# {rep.title}\n")
    print("Values printed in the papers, beside walker's computation:\n")
    print(summary_text(rep.verdicts))
    if out is not None:
        md = rep.markdown()
        (out / "report.md").write_text(md, encoding="utf-8")
        (out / "report.html").write_text(rep.html(out), encoding="utf-8")
        files = ["report.md", "report.html"] + [f.file for f in rep.figures]
        (out / MANIFEST).write_text(json.dumps({"walker": __version__, "files": files}, indent=1), encoding="utf-8")
        print(f"\nreport written to {out / 'report.html'} and {out / 'report.md'} ({len(rep.figures)} figures)")
    else:
        print("\n(--out DIR writes report.html, report.md and the figures)")
    return 0
