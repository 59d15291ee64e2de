"""Figures of walker's results written to files (the ``walker`` command's interface).

Thin wrappers over :mod:`walker.plot`, which builds the figures (pyplot-free
``matplotlib.figure.Figure`` objects in one style) and computes with the walker API: each
function here draws with the matching :mod:`walker.plot` function, writes the figure to
``out`` (PNG/PDF/SVG by suffix, parent folders created) and returns the numbers it always
returned. No display is needed.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Optional, Sequence

from . import hexapod
from . import plot as _plot
from .plot import stiff_family  # noqa: F401  (kept here: it was defined in this module)


def transient_figure(iso: "hexapod.IsotropicModel", k: float, force: Sequence[float],
                     out: Path, *, t_end: float = 3.0, lambdas: Sequence[float] = (1, 3, 10, 30, 100),
                     boundary_layer: float = 0.3,
                     progress: Optional[Callable[[str], None]] = None) -> dict:
    """Step drive force f_0 = `force` [N] on leg 0 ((1.5): added to Q_0) at t = 0 from rest: the
    body heave of the full model (1.6) and of the forced slow model (§4.2), the support
    reactions F_i = C_i y_i, and the Tikhonov error max_t>bl |q_full − q_slow| against lam
    (stiff family (2.1)), log-log with the 1/lam reference (:func:`walker.plot.transient`).
    Writes `out` (PNG/PDF/SVG by suffix) at 120 dpi; returns the numbers plotted (t, q_full,
    q_slow, F, lambdas, errors, slope, steps)."""
    fig, info = _plot.transient(iso, k, force, t_end=t_end, progress=progress, lambdas=lambdas,
                                boundary_layer=boundary_layer)
    _plot.save(fig, out, dpi=120)
    return info


def stability_maps_figure(maps: "dict", out: Path, *, gain_index: int = 0, l2: Optional[float] = None,
                          title: Optional[str] = None, color: str = "stability_degree") -> dict:
    """Filled stability maps of the physical hexapod, one panel per entry of `maps` (label →
    :class:`walker.hexapod.StabilityMap`): colour = the stability degree δ at
    gains[gain_index] of the full system (color="stability_degree") or of the reduced fast
    (2.4) / slow (2.10) problem (color="fast_degree" / "slow_degree"), masked outside the
    workspace, with the boundaries of the regions where (2.7), (2.12) hold and where (2.10)
    is stable (:func:`walker.plot.stability_maps`). Axes: reach ρ and depth h of the foot in
    units of l2. Writes `out` at 110 dpi; returns {label: (δ min, δ max)} over the workspace."""
    fig = _plot.stability_maps(maps, gain_index=gain_index, color=color, l2=l2, title=title)
    _plot.save(fig, out, dpi=110)
    return _plot._stability_map_ranges(maps, gain_index, color)


def root_locus_figure(locus: "object", out: Path, *, crossings: Optional[Sequence[dict]] = None,
                      title: Optional[str] = None, parameter: str = "k",
                      xlim: Optional[Sequence[float]] = None) -> int:
    """Root locus: each tracked branch (a column of ``locus.roots``) drawn as one curve coloured
    by the parameter, the imaginary-axis crossings marked (:func:`walker.plot.root_locus`).
    Writes `out` at 110 dpi; returns the number of branches drawn."""
    fig = _plot.root_locus(locus, crossings=crossings, xlim=xlim, title=title, parameter=parameter)
    _plot.save(fig, out, dpi=110)
    return int(locus.roots.shape[1])


def stance_boundary_figure(sb: "object", out: Path, *, l2: Optional[float] = None,
                           title: Optional[str] = None) -> dict:
    """The stability boundary in k over a stance grid (:func:`walker.locus.stance_boundaries`):
    left the nearest crossing below k_ref, right the nearest above, masked outside the
    workspace (:func:`walker.plot.stance_boundary`). Writes `out` at 110 dpi; returns
    {"lower": (min, max), "upper": (min, max)} of the drawn values."""
    fig = _plot.stance_boundary(sb, l2=l2, title=title)
    _plot.save(fig, out, dpi=110)
    return _plot._stance_boundary_ranges(sb)
