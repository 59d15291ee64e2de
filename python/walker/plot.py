"""The project's figures: functions that draw into matplotlib Axes or Figures.

Conventions (the same for every function):

* A function that draws one axes (:func:`theta_psi`, :func:`spin`, :func:`root_locus`) takes
  ``ax=None``: it draws into the given :class:`matplotlib.axes.Axes` (adding a colour bar
  beside it when it has one) and creates a new figure only when `ax` is None; it returns the
  Axes (``ax.figure`` is its figure). A function that draws several axes
  (:func:`momentum_parabola`, :func:`periodic_dependence`, :func:`frequency_responses`,
  :func:`stability_maps`, :func:`stance_boundary`, :func:`transient`) takes ``fig=None``
  (an empty :class:`matplotlib.figure.Figure` or SubFigure to draw into) and returns the Figure.
* Every function takes ``xlim=`` and ``ylim=`` (a ``(low, high)`` pair; for several axes one
  pair for all of them or one pair or None per axes) that override the default limits. The
  defaults frame the data, except :func:`root_locus`, whose default frames the dominant
  region (the roots nearest the imaginary axis), never a far real root.
* The result objects of the computations are accepted directly: a
  :class:`walker.hexapod.StabilityMap` (or a mapping label → map) for :func:`stability_maps`,
  a :class:`walker.locus.RootLocus` and the crossings of
  :func:`walker.locus.imaginary_axis_crossings` for :func:`root_locus`, a
  :class:`walker.locus.StanceBoundaries` for :func:`stance_boundary`.

No pyplot and no global state: a new figure is a ``matplotlib.figure.Figure`` built directly;
drawing happens inside one :func:`matplotlib.rc_context` of this module's private style (the
same fonts, line widths, colour cycle and grid for every figure). :func:`save` writes a Figure
(or an Axes' figure; PNG/PDF/SVG by suffix — ``Figure.savefig`` needs no pyplot and no
display) and marks the file as walker's in its metadata (PNG ``Software``, PDF/SVG
``Creator``: ``"walker <version> (walker.plot.save)"``), which is how the ``walker`` command
recognises a figure it may overwrite. matplotlib is imported when a function is called, not
when this module is.

Beletsky's biped (``biped.md``)
    :func:`momentum_parabola` — Fig. 2, the periodic part of the angular momentum (4.5);
    :func:`theta_psi` — Fig. 4, θ(ψ) of the first (4.10), second (4.11) approximation and the
    exact natural periodic solution of (4.7); :func:`spin` — Fig. 5, φ − φ0 over several
    steps for several n1; :func:`periodic_dependence` — Figs. 6, 7, l_y⁰, Δφ, max|θ|, max|ψ|
    of the exact periodic solution against n0 or n1 beside the first approximations.

Gorinevsky & Shneider's hexapod (``hexapod.md``)
    :func:`frequency_responses` — the section-4 experiment (§5.6, §8, §12): response
    amplitudes against frequency for several gains k; :func:`stability_maps` — section-5
    maps over the foot position (§6, (2.7), (2.10), (2.12)); :func:`root_locus` — tracked
    root-locus branches with the imaginary-axis crossings; :func:`stance_boundary` — the
    stability boundary in k over a stance grid; :func:`transient` — a step drive force on
    one leg, the full model (1.6) against the forced slow model (§4.2) and the Tikhonov
    convergence of the stiff family (2.1).

Every function computes with the walker API from the data or the model parameters it is
given; lines carry a ``gid`` naming what they show (e.g. ``"exact"``, ``"first"``,
``"full k=160"``), so the plotted numbers can be read back from the axes. Bad arguments
raise :class:`walker.InvalidArgumentError` (a :class:`ValueError`) naming the function and
the argument.
"""
from __future__ import annotations

import functools
import math
from pathlib import Path
from typing import Any, Callable, Dict, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import InvalidArgumentError, __version__, biped, hexapod

__all__ = [
    "momentum_parabola",
    "theta_psi",
    "spin",
    "periodic_dependence",
    "frequency_responses",
    "stability_maps",
    "stability_map_outputs",
    "root_locus",
    "locus_limits",
    "stance_boundary",
    "transient",
    "stiff_family",
    "save",
]

# The colour cycle, given to matplotlib as explicit colours: "C<n>" strings are resolved
# against the rcParams current at draw time, which would lose the style outside rc_context.
_PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf")


def _c(i: int) -> str:
    """Colour `i` of the style's cycle (as a hex string)."""
    return _PALETTE[i % len(_PALETTE)]


# The one style of every walker figure (applied with matplotlib.rc_context around each
# function's drawing and around save()).
_STYLE: Dict[str, Any] = {
    "font.size": 9.0,
    "axes.titlesize": 10.0,
    "axes.labelsize": 9.0,
    "figure.titlesize": 11.0,
    "legend.fontsize": 8.0,
    "legend.framealpha": 0.85,
    "xtick.labelsize": 8.0,
    "ytick.labelsize": 8.0,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.6,
    "lines.linewidth": 1.4,
    "lines.markersize": 5.0,
    "axes.prop_cycle": "cycler('color', " + repr(list(_PALETTE)) + ")",
    "image.cmap": "viridis",
    "figure.dpi": 100.0,
    "savefig.dpi": 120.0,
}
_DPI = 120
_FORMATS = (".png", ".pdf", ".svg")
_DIMLESS = "(dimensionless)"


def _styled(func: Callable) -> Callable:
    """Run `func` inside the module's rc_context (the one style of every figure), then pin
    the style on the returned figure (:func:`_pin_style`)."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        import matplotlib

        with matplotlib.rc_context(_STYLE):
            result = func(*args, **kwargs)
            drawn = result[0] if isinstance(result, tuple) else result
            if drawn is not None and hasattr(drawn, "axes"):
                _pin_style(drawn)
            return result

    return wrapper


def _pin_style(drawn: Any) -> None:
    """Store on every axes of a Figure (or on one Axes) the tick and grid properties that
    matplotlib reads from rcParams only when it creates ticks at draw time, so that a figure
    looks the same whether it is saved with :func:`save` or with a plain ``fig.savefig``
    outside the style's context."""
    from matplotlib.axes import Axes

    for ax in ([drawn] if isinstance(drawn, Axes) else drawn.axes):
        for axis, key in ((ax.xaxis, "xtick"), (ax.yaxis, "ytick")):
            axis.set_tick_params(which="both", labelsize=_STYLE[f"{key}.labelsize"],
                                 grid_alpha=_STYLE["grid.alpha"],
                                 grid_linewidth=_STYLE["grid.linewidth"])


def _bad(function: str, argument: str, reason: str) -> InvalidArgumentError:
    return InvalidArgumentError(f"walker.plot.{function}: argument '{argument}': {reason}")


def _finite(function: str, argument: str, value: Any) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise _bad(function, argument, f"must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise _bad(function, argument, f"must be finite, got {x!r}")
    return x


def _vector(function: str, argument: str, values: Any, *, positive: bool = False,
            increasing: bool = False) -> np.ndarray:
    try:
        a = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise _bad(function, argument, "must be a sequence of numbers") from None
    if a.ndim != 1 or a.size == 0:
        raise _bad(function, argument, f"must be a non-empty 1-D sequence, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise _bad(function, argument, "must be finite (NaN or Inf given)")
    if positive and np.any(a <= 0):
        raise _bad(function, argument, f"must be > 0 (got {a.min():g})")
    if increasing and np.any(np.diff(a) <= 0):
        raise _bad(function, argument, "must be strictly increasing")
    return a


def _new_figure(figsize: Tuple[float, float], nrows: int = 1, ncols: int = 1,
                fig: Any = None, fn: str = "", **subplot_kw: Any) -> Tuple[Any, np.ndarray]:
    """An (nrows, ncols) array of axes in `fig` (a given Figure or SubFigure), or in a new
    pyplot-free Figure with constrained layout when `fig` is None."""
    from matplotlib.figure import Figure, FigureBase

    if fig is None:
        fig = Figure(figsize=figsize, layout="constrained")
    elif not isinstance(fig, FigureBase):
        raise _bad(fn, "fig", f"must be a matplotlib Figure or SubFigure, got {type(fig).__name__}")
    axes = fig.subplots(nrows, ncols, squeeze=False, **subplot_kw)
    return fig, axes


def _one_axes(fn: str, ax: Any, figsize: Tuple[float, float]) -> Any:
    """The given Axes, or the axes of a new pyplot-free Figure (constrained layout)."""
    from matplotlib.axes import Axes

    if ax is None:
        return _new_figure(figsize)[1][0, 0]
    if not isinstance(ax, Axes):
        raise _bad(fn, "ax", f"must be a matplotlib Axes, got {type(ax).__name__}")
    return ax


def _pair(fn: str, argument: str, value: Any) -> Tuple[float, float]:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise _bad(fn, argument, f"must be a (low, high) pair of numbers, got {value!r}") from None
    if a.shape != (2,):
        raise _bad(fn, argument, f"must be a (low, high) pair of numbers, got {value!r}")
    if not np.all(np.isfinite(a)):
        raise _bad(fn, argument, f"must be finite, got {value!r}")
    if not a[0] < a[1]:
        raise _bad(fn, argument, f"needs low < high, got ({a[0]:g}, {a[1]:g})")
    return float(a[0]), float(a[1])


def _limits(fn: str, argument: str, value: Any, n: int) -> list:
    """`value` (None, one (low, high) pair, or one pair or None per axes) as a list of `n`
    entries, each None or a (low, high) pair."""
    if value is None:
        return [None] * n
    try:
        items = list(value)
    except TypeError:
        raise _bad(fn, argument, f"must be a (low, high) pair, got {value!r}") from None
    if len(items) == 2 and all(isinstance(v, (int, float, np.integer, np.floating)) for v in items):
        return [_pair(fn, argument, items)] * n
    if len(items) != n:
        raise _bad(fn, argument, f"must be one (low, high) pair, or {n} pairs (or None), one per "
                                 f"axes; got {len(items)} entries")
    return [None if v is None else _pair(fn, f"{argument}[{i}]", v) for i, v in enumerate(items)]


def _set_limits(ax: Any, xl: Optional[Tuple[float, float]], yl: Optional[Tuple[float, float]],
                y_inverted: bool = False) -> None:
    if xl is not None:
        ax.set_xlim(*xl)
    if yl is not None:
        ax.set_ylim(*(yl[::-1] if y_inverted else yl))


def _fmt(values: Sequence[float]) -> str:
    return ", ".join(f"{v:g}" for v in values)


# what save() writes into the file's metadata (PNG "Software", PDF/SVG "Creator") and how a
# walker figure is recognised (the walker command overwrites only those without --force)
_SIGNATURE = "(walker.plot.save)"


def _metadata(suffix: str) -> Dict[str, str]:
    text = f"walker {__version__} {_SIGNATURE}"
    return {"Software": text} if suffix == ".png" else {"Creator": text}


def _written_by_walker(path: Union[str, Path]) -> bool:
    """Whether the file at `path` is a figure written by :func:`save` (its metadata carries
    the signature: a PNG tEXt ``Software``, a PDF or SVG ``Creator``)."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError:
        return False
    sig = _SIGNATURE.strip("()").encode("ascii")   # PDF escapes the parentheses
    if data.startswith(b"\x89PNG\r\n\x1a\n"):
        pos = 8
        while pos + 8 <= len(data):   # the PNG chunks: length, type, data, CRC
            n = int.from_bytes(data[pos:pos + 4], "big")
            kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
            if kind == b"tEXt" and body.startswith(b"Software\x00") and sig in body:
                return True
            if kind == b"IEND":
                break
            pos += 12 + n
        return False
    if data.startswith(b"%PDF"):
        return b"/Creator (walker " in data and sig in data
    if b"<svg" in data[:2000]:
        return b"<dc:title>walker " in data and sig in data
    return False


@_styled
def save(fig: Any, path: Union[str, Path], dpi: int = _DPI) -> Path:
    """Write `fig` (a Figure, or an Axes: its figure) to `path` (format by suffix: .png, .pdf
    or .svg; parent folders are created) with the module's style at `dpi` dots per inch,
    marked as walker's in the file's metadata (PNG ``Software``, PDF/SVG ``Creator``:
    ``"walker <version> (walker.plot.save)"``); returns the path as a Path."""
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    if isinstance(fig, Axes):
        fig = fig.figure
    if not isinstance(fig, Figure):
        raise _bad("save", "fig", f"must be a matplotlib.figure.Figure or Axes, got {type(fig).__name__}")
    p = Path(path)
    if p.suffix.lower() not in _FORMATS:
        raise _bad("save", "path", f"suffix must be one of {', '.join(_FORMATS)}, got {p.name!r}")
    d = _finite("save", "dpi", dpi)
    if d <= 0:
        raise _bad("save", "dpi", f"must be > 0, got {d:g}")
    p.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(p, dpi=d, metadata=_metadata(p.suffix.lower()))
    return p


# ============================================================ Beletsky's biped (biped.md)

_TAU_LABEL = "τ = (t − t_i)/T0, T0 = T/4 " + _DIMLESS


@_styled
def momentum_parabola(*, points: int = 801, title: Optional[str] = None, fig: Any = None,
                      xlim: Any = None, ylim: Any = None) -> Any:
    """Fig. 2 of Beletsky: the periodic part (Δl_x, Δl_y) of the dimensionless angular
    momentum of the comfortable gait, (4.5) (biped.md §8, §14), from
    :func:`walker.biped.delta_l` over one period τ ∈ [0, 4] (`points` samples).

    Left: Δl_y against Δl_x — the parabola Δl_y = −1/6 + Δl_x²/2, run from (−1, 1/3) to
    (1, 1/3) on 0 ≤ τ < 2 and back on 2 ≤ τ < 4, with the points the paper prints marked:
    the ends (±1, 1/3), the minimum −1/6 at Δl_x = 0, the zeros Δl_x = ±1/√3. Right: Δl_x
    and Δl_y against τ (kinks at the support changes, even τ). Δl_x = ΔL_x/(P y0 T0),
    Δl_y = ΔL_y/(P V T0²) are dimensionless; τ = (t − t_i)/T0, T0 = T/4 (T the period of
    the gait). `fig`: an empty Figure (or SubFigure) to draw into (default a new one);
    `xlim`, `ylim`: one (low, high) pair for both panels, or one pair or None per panel. Returns the Figure (line gids
    "delta_l", "delta_lx", "delta_ly", "printed_ends", "printed_minimum", "printed_zeros")."""
    if not isinstance(points, (int, np.integer)) or points < 5:
        raise _bad("momentum_parabola", "points", f"must be an integer >= 5, got {points!r}")
    xls = _limits("momentum_parabola", "xlim", xlim, 2)
    yls = _limits("momentum_parabola", "ylim", ylim, 2)
    tau = np.linspace(0.0, 4.0, int(points))
    dlx, dly = biped.delta_l(tau)
    fig, ax = _new_figure((9.6, 4.0), 1, 2, fig=fig, fn="momentum_parabola")
    a, b = ax[0]
    a.plot(dlx, dly, color=_c(0), gid="delta_l",
           label="(4.5) over one period τ ∈ [0, 4] (there and back)")
    s = 1.0 / math.sqrt(3.0)
    a.plot([-1.0, 1.0], [1.0 / 3.0, 1.0 / 3.0], "o", color=_c(1), gid="printed_ends",
           label="ends (±1, 1/3), τ = 0, 2")
    a.plot([0.0], [-1.0 / 6.0], "s", color=_c(2), gid="printed_minimum",
           label="minimum −1/6 at Δl_x = 0, τ = 1, 3")
    a.plot([-s, s], [0.0, 0.0], "^", color=_c(3), gid="printed_zeros",
           label="Δl_y = 0 at Δl_x = ±1/√3")
    a.axhline(0.0, color="k", lw=0.6)
    a.axvline(0.0, color="k", lw=0.6)
    for x, y, text, dy in ((-1.0, 1 / 3, "(−1, 1/3)", -14), (1.0, 1 / 3, "(1, 1/3)", -14),
                           (0.0, -1 / 6, "−1/6", 8), (-s, 0.0, "−1/√3", 8), (s, 0.0, "1/√3", 8)):
        a.annotate(text, (x, y), textcoords="offset points", xytext=(0, dy), ha="center",
                   fontsize=8)
    a.set_xlabel("Δl_x = ΔL_x/(P y0 T0) " + _DIMLESS)
    a.set_ylabel("Δl_y = ΔL_y/(P V T0²) " + _DIMLESS)
    a.set_title("Fig. 2: Δl_y = −1/6 + Δl_x²/2")
    a.legend(loc="upper center")
    b.plot(tau, dlx, color=_c(0), gid="delta_lx", label="Δl_x")
    b.plot(tau, dly, color=_c(1), gid="delta_ly", label="Δl_y")
    for t in (0.0, 2.0, 4.0):
        b.axvline(t, color="k", lw=0.6, ls=":")
    b.set_xlabel(_TAU_LABEL)
    b.set_ylabel("Δl " + _DIMLESS)
    b.set_title("(4.5) against τ; support changes at τ = 0, 2, 4")
    b.legend(loc="lower right")
    for axes, xl, yl in zip((a, b), xls, yls):
        _set_limits(axes, xl, yl)
    fig.suptitle(title or "Comfortable gait: periodic part of the angular momentum (4.5)")
    return fig


@_styled
def theta_psi(n0: Any = 1.0, n1: float = 1.0, K0: float = 2.0, *, points: int = 801,
              title: Optional[str] = None, ax: Any = None, xlim: Optional[Sequence[float]] = None,
              ylim: Optional[Sequence[float]] = None) -> Any:
    """Fig. 4 of Beletsky: the pitch θ against the lateral tilt ψ over one period τ ∈ [0, 4]
    of the comfortable gait (biped.md §10, §11, §14), for

    * 1 — the first approximation (4.10) (:func:`walker.biped.theta_first`, ``psi_first``),
    * 2 — the second approximation (4.11) (``theta_second``, ``psi_second``, with the
      corrected 1728),
    * 3 — the exact natural periodic solution of (4.7) with θ0 = 0
      (``find_periodic_gait(n0, n1, K0).sample(tau)``),

    with the closed-form extrema of (4.10) as reference lines: max|θ1| = n0/(9√3) (printed
    ≈ 0.0641 for n0 = 1) and max|ψ1| = n1/2 (printed 0.5). n0 = PVT0³/A, n1 = Py0T0²/A,
    K0 = A/C are the dimensionless parameters of (4.7) (K0 affects only φ); θ, ψ in rad;
    sampled at τ = linspace(0, 4, `points`). `n0` may be a :class:`walker.biped.PeriodicGait`
    (a result of ``find_periodic_gait``): its n0, n1, K0 are used (then leave `n1`, `K0` at
    their defaults). `ax`: the Axes to draw into (default: a new figure); `xlim` (ψ),
    `ylim` (θ): (low, high) [rad] overriding the data limits. Returns the Axes (line gids
    "first", "second", "exact")."""
    if isinstance(n0, biped.PeriodicGait):
        n0, n1, K0 = n0.params.n0, n0.params.n1, n0.params.K0
    n0 = _finite("theta_psi", "n0", n0)
    n1 = _finite("theta_psi", "n1", n1)
    K0 = _finite("theta_psi", "K0", K0)
    if not isinstance(points, (int, np.integer)) or points < 5:
        raise _bad("theta_psi", "points", f"must be an integer >= 5, got {points!r}")
    xl = None if xlim is None else _pair("theta_psi", "xlim", xlim)
    yl = None if ylim is None else _pair("theta_psi", "ylim", ylim)
    tau = np.linspace(0.0, 4.0, int(points))
    gait = biped.find_periodic_gait(n0, n1, K0)
    ex = gait.sample(tau)
    a = _one_axes("theta_psi", ax, (7.2, 6.0))
    a.plot(biped.psi_first(tau, n1), biped.theta_first(tau, n0), "--", color=_c(0), gid="first",
           label="1: first approximation (4.10)", zorder=3)
    a.plot(ex.psi, ex.theta, "-", color=_c(1), lw=2.2, gid="exact",
           label=f"3: exact periodic solution of (4.7), l_y⁰ = {gait.ly0:.5g}", zorder=2)
    a.plot(biped.psi_second(tau, n0, n1), biped.theta_second(tau, n0, n1), "-.", color=_c(2),
           lw=1.1, gid="second", label="2: second approximation (4.11)", zorder=4)
    a.plot([ex.psi[0]], [ex.theta[0]], "o", color=_c(1), ms=4, gid="start", label="τ = 0, 4")
    th_max, ps_max = abs(n0) / (9.0 * math.sqrt(3.0)), abs(n1) / 2.0
    for y in (-th_max, th_max):
        a.axhline(y, color="0.4", lw=0.7, ls=":")
    for x in (-ps_max, ps_max):
        a.axvline(x, color="0.4", lw=0.7, ls=":")
    a.plot([], [], color="0.4", lw=0.7, ls=":",
           label=f"max|θ1| = n0/(9√3) = {th_max:.5f}, max|ψ1| = n1/2 = {ps_max:.4g}")
    a.set_xlabel("ψ (lateral tilt about x) [rad]")
    a.set_ylabel("θ (pitch about y) [rad]")
    handles, labels = a.get_legend_handles_labels()
    order = sorted(range(len(labels)), key=lambda i: labels[i])  # 1, 2, 3, then the references
    a.legend([handles[i] for i in order], [labels[i] for i in order], loc="upper center",
             bbox_to_anchor=(0.5, -0.13), ncol=2)
    a.set_title(title or f"Fig. 4: θ(ψ) over one period τ ∈ [0, 4]; n0 = {n0:g}, n1 = {n1:g}, "
                         f"K0 = {K0:g}")
    _set_limits(a, xl, yl)
    return a


def _step_grid(steps: int, per_step: int) -> np.ndarray:
    """τ on [0, 2·steps] with the support changes 2, 4, … exactly on the grid."""
    base = np.linspace(0.0, 2.0, per_step)
    return np.concatenate([base] + [2.0 * j + base[1:] for j in range(1, steps)])


@_styled
def spin(n0: float = 1.0, n1_values: Sequence[float] = (0.5, 1.0, 1.5, 2.0), K0: float = 2.0,
         steps: int = 3, *, points_per_step: int = 201, approximation: bool = True,
         title: Optional[str] = None, ax: Any = None, xlim: Optional[Sequence[float]] = None,
         ylim: Optional[Sequence[float]] = None) -> Any:
    """Fig. 5 of Beletsky: the spin φ − φ0 about the body axis against τ over `steps` steps
    (one step = 2 units of τ) of the exact natural periodic solutions of (4.7)
    (``find_periodic_gait(n0, n1, K0).sample(tau)``, θ0 = 0) for each n1 in `n1_values`
    (biped.md §10, §11, §14), with the spin per step Δφ = φ(2) − φ0 marked at τ = 2 and, if
    `approximation`, the approximation (4.12) continued by (4.13)
    (:func:`walker.biped.phi_approx`, Δφ ≈ (2/45) n0 n1 (1 − 2K0)) dashed. The paper prints
    Δφ = −0.136 for n0 = n1 = 1, K0 = 2 (K0 of Fig. 5 not stated; presumably 2). n0, n1, K0
    dimensionless; φ in rad; `points_per_step` samples per step (τ = 2j + linspace(0, 2,
    points_per_step), the support changes exactly on the grid). `ax`: the Axes to draw into
    (default: a new figure); `xlim` (τ), `ylim` (φ − φ0 [rad]): (low, high) overriding the
    data limits. Returns the Axes (line gids "exact n1=<n1>", "approx n1=<n1>",
    "delta_phi n1=<n1>")."""
    n0 = _finite("spin", "n0", n0)
    K0 = _finite("spin", "K0", K0)
    n1s = _vector("spin", "n1_values", n1_values)
    if not isinstance(steps, (int, np.integer)) or steps < 1:
        raise _bad("spin", "steps", f"must be an integer >= 1, got {steps!r}")
    if not isinstance(points_per_step, (int, np.integer)) or points_per_step < 3:
        raise _bad("spin", "points_per_step", f"must be an integer >= 3, got {points_per_step!r}")
    xl = None if xlim is None else _pair("spin", "xlim", xlim)
    yl = None if ylim is None else _pair("spin", "ylim", ylim)
    tau = _step_grid(int(steps), int(points_per_step))
    a = _one_axes("spin", ax, (8.0, 5.4))
    for i, n1 in enumerate(n1s):
        gait = biped.find_periodic_gait(n0, float(n1), K0)
        s = gait.sample(tau)
        c = _c(i)
        a.plot(tau, s.phi - gait.phi0, "-", color=c, gid=f"exact n1={n1:g}",
               label=f"n1 = {n1:g}: Δφ = {gait.delta_phi:.4f}")
        a.plot([2.0], [gait.delta_phi], "o", color=c, ms=4, gid=f"delta_phi n1={n1:g}")
        if approximation:
            a.plot(tau, biped.phi_approx(tau, n0, float(n1), K0), "--", color=c, lw=0.9,
                   gid=f"approx n1={n1:g}")
    if approximation:
        a.plot([], [], "--", color="0.3", lw=0.9, label="(4.12), (4.13)")
    for t in range(0, 2 * int(steps) + 1, 2):
        a.axvline(float(t), color="k", lw=0.6, ls=":")
    a.axhline(0.0, color="k", lw=0.6)
    a.set_xlabel("τ = (t − t_i)/T0, T0 = T/4 (dimensionless; one step = 2)")
    a.set_ylabel("φ − φ0 (spin about the body axis) [rad]")
    a.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3)
    a.set_title(title or f"Fig. 5: spin over {steps} steps, exact periodic solutions of (4.7); "
                         f"n0 = {n0:g}, K0 = {K0:g}")
    _set_limits(a, xl, yl)
    return a


_DEPENDENCE_FIG = {"n0": "Fig. 6", "n1": "Fig. 7"}


@_styled
def periodic_dependence(parameter: str = "n0", values: Optional[Sequence[float]] = None,
                        fixed: float = 1.0, K0: float = 2.0, *, points: int = 1001,
                        title: Optional[str] = None, fig: Any = None, xlim: Any = None,
                        ylim: Any = None) -> Any:
    """Figs. 6, 7 of Beletsky: how the exact natural periodic solution of (4.7) (θ0 = 0,
    :func:`walker.biped.find_periodic_gait`) depends on n0 (``parameter="n0"``, at
    n1 = `fixed`; Fig. 6, printed at n1 = 1) or on n1 (``parameter="n1"``, at n0 = `fixed`;
    Fig. 7) (biped.md §10, §11, §14). Four panels against the parameter (`values`, default
    0.1 … 2.0 in 20 steps): the mean momentum l_y⁰, the spin per step Δφ = φ(2) − φ0 [rad],
    max|θ| and max|ψ| [rad] over the period (sampled at `points` τ in [0, 2] plus the
    extremal points 1, 1 ± 1/√3 of (4.10); by the symmetries θ(τ + 2) = θ(τ),
    ψ(τ + 2) = −ψ(τ) the half period gives the maxima of the whole). Dashed, the first
    approximations: l_y⁰ ≈ −(2/315) n1² (``ly0_first``), Δφ ≈ (2/45) n0 n1 (1 − 2K0) (4.12)
    (``delta_phi_approx``), max|θ1| = n0/(9√3), max|ψ1| = n1/2 (4.10); dotted,
    −(2/315) n1²/(1 − n1²/15) (``ly0_first_resummed``) and the maxima of the second
    approximation (4.11). n0, n1, K0 dimensionless. `fig`: an empty Figure (or SubFigure)
    to draw into (default a new one); `xlim`, `ylim`: one (low, high) pair for the four
    panels, or one pair or None per panel (l_y⁰, Δφ, max|θ|, max|ψ|), overriding the data
    limits. Returns the Figure (line gids "ly0",
    "delta_phi", "max_theta", "max_psi" for the exact values, with suffixes " first" and
    " second"/" resummed" for the approximations). A value where the periodic search fails
    raises its walker.SolverError / NumericalError."""
    if parameter not in _DEPENDENCE_FIG:
        raise _bad("periodic_dependence", "parameter", f"must be 'n0' or 'n1', got {parameter!r}")
    vals = (np.linspace(0.1, 2.0, 20) if values is None
            else _vector("periodic_dependence", "values", values))
    fixed = _finite("periodic_dependence", "fixed", fixed)
    K0 = _finite("periodic_dependence", "K0", K0)
    if not isinstance(points, (int, np.integer)) or points < 5:
        raise _bad("periodic_dependence", "points", f"must be an integer >= 5, got {points!r}")
    xls = _limits("periodic_dependence", "xlim", xlim, 4)
    yls = _limits("periodic_dependence", "ylim", ylim, 4)
    s3 = 1.0 / math.sqrt(3.0)
    tau = np.unique(np.concatenate([np.linspace(0.0, 2.0, int(points)), [1.0 - s3, 1.0, 1.0 + s3]]))
    ly0, dphi, mth, mps = [], [], [], []
    ly0_1, ly0_r, dphi_1, mth_1, mps_1, mth_2, mps_2 = [], [], [], [], [], [], []
    for v in vals:
        n0, n1 = (float(v), fixed) if parameter == "n0" else (fixed, float(v))
        gait = biped.find_periodic_gait(n0, n1, K0)
        s = gait.sample(tau)
        ly0.append(gait.ly0)
        dphi.append(gait.delta_phi)
        mth.append(float(np.max(np.abs(s.theta))))
        mps.append(float(np.max(np.abs(s.psi))))
        ly0_1.append(biped.ly0_first(n1))
        ly0_r.append(biped.ly0_first_resummed(n1) if n1 * n1 < 15.0 else np.nan)
        dphi_1.append(biped.delta_phi_approx(n0, n1, K0))
        mth_1.append(abs(n0) / (9.0 * math.sqrt(3.0)))
        mps_1.append(abs(n1) / 2.0)
        mth_2.append(float(np.max(np.abs(biped.theta_second(tau, n0, n1)))))
        mps_2.append(float(np.max(np.abs(biped.psi_second(tau, n0, n1)))))
    other = "n1" if parameter == "n0" else "n0"
    xlabel = {"n0": "n0 = P V T0³/A " + _DIMLESS, "n1": "n1 = P y0 T0²/A " + _DIMLESS}[parameter]
    fig, ax = _new_figure((9.6, 7.0), 2, 2, fig=fig, fn="periodic_dependence")
    panels = (
        (ax[0, 0], "ly0", ly0, ly0_1, "−(2/315) n1²", ("resummed", ly0_r, "−(2/315) n1²/(1 − n1²/15)"),
         "mean momentum l_y⁰ = L_y⁰/(P V T0²) " + _DIMLESS),
        (ax[0, 1], "delta_phi", dphi, dphi_1, "(2/45) n0 n1 (1 − 2K0) (4.12)", None,
         "Δφ = φ(2) − φ0, spin per step [rad]"),
        (ax[1, 0], "max_theta", mth, mth_1, "n0/(9√3) (4.10)", ("second", mth_2, "second approx. (4.11)"),
         "max|θ| (pitch) [rad]"),
        (ax[1, 1], "max_psi", mps, mps_1, "n1/2 (4.10)", ("second", mps_2, "second approx. (4.11)"),
         "max|ψ| (lateral tilt) [rad]"),
    )
    for (a, gid, exact, first, first_label, extra, ylabel), xl, yl in zip(panels, xls, yls):
        a.plot(vals, exact, "o-", color=_c(1), ms=3.5, gid=gid, label="exact periodic solution")
        a.plot(vals, first, "--", color=_c(0), gid=f"{gid} first", label=f"first approx.: {first_label}")
        if extra is not None:
            a.plot(vals, extra[1], ":", color=_c(2), gid=f"{gid} {extra[0]}", label=extra[2])
        a.set_xlabel(xlabel)
        a.set_ylabel(ylabel)
        a.legend(loc="best")
        _set_limits(a, xl, yl)
    fig.suptitle(title or f"{_DEPENDENCE_FIG[parameter]}: the natural periodic solution of (4.7) "
                          f"against {parameter} ({other} = {fixed:g}, K0 = {K0:g})")
    return fig


# ============================================================ the hexapod (hexapod.md)

_BODY_COORDS = (("x (surge)", "m"), ("y (sway)", "m"), ("z (heave)", "m"),
                ("roll", "rad"), ("pitch", "rad"), ("yaw", "rad"))


def _coordinate(model: "hexapod.SmallMotionModel", index: int) -> Tuple[str, str]:
    """(name, unit) of state coordinate `index` of z = (q, y_1, ..., y_N)."""
    if index < 6:
        name, unit = _BODY_COORDS[index]
        return f"body {name} q_{index}", unit
    leg, axis = divmod(index - 6, 3)
    return f"foot {leg} deflection y_{leg},{'xyz'[axis]}", "m"


@_styled
def frequency_responses(model: Union["hexapod.IsotropicModel", "hexapod.SmallMotionModel"],
                        gains: Sequence[float] = (80.0, 160.0, 320.0),
                        freq_hz: Optional[Sequence[float]] = None, *,
                        forces: Optional[Any] = None, output: int = 2,
                        mode: Optional[int] = None, title: Optional[str] = None,
                        fig: Any = None, xlim: Any = None, ylim: Any = None) -> Any:
    """The frequency responses of the section-4 experiment (hexapod.md §5.6, §8, §12: "larger
    k lowers the high-frequency response amplitude") for each gain k in `gains`, log-log
    against the frequency f [Hz] (`freq_hz`, default 400 points log-spaced over 0.1–100 Hz;
    ω = 2πf).

    Panel (a), any model: the amplitude |ẑ_output| of the full model (1.6) under harmonic
    foot forces f_i = `forces`[i] e^{iωt}, ẑ = H(iω) f with H from
    :func:`walker.hexapod.frequency_response` ((−ω²M + iωD + K(k))⁻¹ on the leg-force
    inputs, paper form). `forces`: (N, 3) (or 3N) amplitudes [N], default (0, 0, 1/N) on
    every foot (a total vertical force of 1 N); `output`: the state coordinate of
    z = (q, y_1, …, y_N) (default 2, the body heave q_z; 0–5 body, [m] or [rad], then the
    foot deflections y_i [m]), so the amplitude is in m/N (rad/N for a rotation).

    Panel (b), only for a :class:`walker.hexapod.IsotropicModel` (e.g. the section-4 model
    A = M·L of §5.5): normal mode `mode` (default the heaviest, max M_n, which governs the
    stability degree (3.7)): |ξ_n/Φ_n| of (3.8) in the full model
    (:func:`walker.hexapod.mode_response`) solid, the rigid-leg limit W_n(ω) of (3.10)
    (:func:`walker.hexapod.rigid_leg_amplitude`) dashed, and the §5.5 estimates of the slow
    frequency ν_s = [γ/(m0 + kM_n)]^½/2π and the fast one ν_f = (kc/m0)^½/2π as dotted
    verticals (:meth:`IsotropicModel.section4_estimates`), [m/N] with R'LR = E.

    `fig`: an empty Figure (or SubFigure) to draw into (default a new one); `xlim` [Hz],
    `ylim` [m/N]: one (low, high) pair for every panel, or one pair or None per panel,
    overriding the data limits. Returns the Figure (line gids "full k=<k>", "mode k=<k>",
    "rigid k=<k>")."""
    fn = "frequency_responses"
    iso = model if isinstance(model, hexapod.IsotropicModel) else None
    if iso is not None:
        sm = iso.to_small_motion_model()
    elif isinstance(model, hexapod.SmallMotionModel):
        sm = model
    else:
        raise _bad(fn, "model", "must be a walker.hexapod.IsotropicModel or SmallMotionModel, "
                                f"got {type(model).__name__}")
    ks = _vector(fn, "gains", gains)
    f = (np.geomspace(0.1, 100.0, 400) if freq_hz is None
         else _vector(fn, "freq_hz", freq_hz, positive=True, increasing=True))
    N = sm.num_legs
    if forces is None:
        fvec = np.tile([0.0, 0.0, 1.0 / N], N).astype(complex)
    else:
        fa = np.asarray(forces, dtype=complex)
        if fa.shape not in ((N, 3), (3 * N,)):
            raise _bad(fn, "forces", f"must have shape ({N}, 3) or ({3 * N},) for {N} legs, "
                                     f"got {fa.shape}")
        if not np.all(np.isfinite(fa)):
            raise _bad(fn, "forces", "must be finite (NaN or Inf given)")
        fvec = fa.reshape(-1)
    if not isinstance(output, (int, np.integer)) or not 0 <= output < sm.dimension:
        raise _bad(fn, "output", f"must be an integer in [0, {sm.dimension}), got {output!r}")
    if iso is not None:
        _, Mn = iso.normal_modes()
        Mn = np.asarray(Mn).reshape(-1)
        if mode is None:
            mode = int(np.argmax(Mn))
        elif not isinstance(mode, (int, np.integer)) or not 0 <= mode < 6:
            raise _bad(fn, "mode", f"must be an integer in [0, 6), got {mode!r}")
    elif mode is not None:
        raise _bad(fn, "mode", "needs an IsotropicModel (normal modes of §5.2)")
    npanels = 2 if iso is not None else 1
    xls, yls = _limits(fn, "xlim", xlim, npanels), _limits(fn, "ylim", ylim, npanels)
    omega = 2.0 * np.pi * f
    name, unit = _coordinate(sm, int(output))
    fig, ax = _new_figure((11.0 if iso is not None else 6.4, 4.6), 1, npanels, fig=fig, fn=fn)
    a = ax[0, 0]
    for j, k in enumerate(ks):
        H = hexapod.frequency_response(sm, float(k), omega).response  # (outputs, inputs, freq)
        amp = np.abs(fvec @ H[int(output)])
        a.loglog(f, amp, color=_c(j), gid=f"full k={k:g}", label=f"k = {k:g}")
    a.set_xlabel("frequency f = ω/2π [Hz]")
    a.set_ylabel(f"|{name}| per unit forcing [{unit}/N]")
    total = np.real(fvec.reshape(N, 3).sum(axis=0))
    a.set_title(f"(a) full model (1.6), {N} legs; Σ f_i = ({_fmt(np.round(total, 6))}) N",
                fontsize=9)
    a.legend(loc="lower left")
    if iso is not None:
        b = ax[0, 1]
        Mmode = float(Mn[mode])
        for j, k in enumerate(ks):
            c = _c(j)
            b.loglog(f, np.abs(hexapod.mode_response(iso, float(k), omega)[:, mode]), "-", color=c,
                     gid=f"mode k={k:g}", label=f"k = {k:g}: (3.8)")
            b.loglog(f, hexapod.rigid_leg_amplitude(iso, float(k), omega)[:, mode], "--", color=c,
                     lw=0.9, gid=f"rigid k={k:g}")
            est = iso.section4_estimates(float(k), Mmode)
            for nu in (est.slow_hz, est.fast_hz):
                if f[0] <= nu <= f[-1]:
                    b.axvline(nu, color=c, lw=0.7, ls=":")
        b.plot([], [], "--", color="0.3", lw=0.9, label="rigid legs (3.10)")
        b.plot([], [], ":", color="0.3", lw=0.7, label="§5.5: ν_s = [γ/(m0+kM_n)]^½/2π, ν_f = (kc/m0)^½/2π")
        b.set_xlabel("frequency f = ω/2π [Hz]")
        b.set_ylabel(f"|ξ_n/Φ_n| of mode n = {mode} [m/N] (R'LR = E)")
        b.set_title(f"(b) normal mode n = {mode}, M_n = {Mmode:.4g} kg", fontsize=9)
        b.legend(loc="lower left")
    for axes, xl, yl in zip(ax[0], xls, yls):
        _set_limits(axes, xl, yl)
    fig.suptitle(title or f"Frequency responses for k = {_fmt(ks)} (hexapod.md §5.6, §12)")
    return fig


_MAP_COLOURS = {"stability_degree": ("full system", " [1/s]"),
                "fast_degree": ("fast problem (2.4)", " (scaled time of (2.2), z = λw)"),
                "slow_degree": ("slow problem (2.10)", " [1/s]")}


def _map_field(fn: str, m: Any, gain_index: int, color: str) -> np.ndarray:
    if color not in _MAP_COLOURS:
        raise _bad(fn, "color", f"must be one of {', '.join(_MAP_COLOURS)}, got {color!r}")
    n = len(m.gains)
    if not isinstance(gain_index, (int, np.integer)) or not -n <= gain_index < n:
        raise _bad(fn, "gain_index", f"must be an integer in [0, {n}) for gains {list(m.gains)}, "
                                     f"got {gain_index!r}")
    return np.where(m.workspace == 1, np.asarray(getattr(m, color))[gain_index], np.nan)


# what stability_maps() draws besides the colour: the boundaries of (2.7), (2.12) and (2.10)
_MAP_CONTOURS = (("fast_rho", 1.0, "tab:red", "(2.7) holds"),
                 ("slow_rho_scalar", 1.0, "tab:orange", "(2.12) scalar holds"),
                 ("slow_degree", 0.0, "tab:cyan", "(2.10) stable"))


def stability_map_outputs(color: str = "fast_degree") -> Tuple[str, ...]:
    """The outputs of :func:`walker.hexapod.stability_map` that :func:`stability_maps` reads
    with this `color`: pass them as ``outputs=`` to compute nothing else."""
    if color not in _MAP_COLOURS:
        raise _bad("stability_map_outputs", "color", f"must be one of {', '.join(_MAP_COLOURS)}, got {color!r}")
    return tuple(dict.fromkeys((color,) + tuple(c[0] for c in _MAP_CONTOURS)))


def _as_maps(fn: str, maps: Any) -> Dict[str, Any]:
    """label → StabilityMap from one map, a mapping label → map, or a sequence of maps."""
    if isinstance(maps, hexapod.StabilityMap):
        return {"stability map": maps}
    if isinstance(maps, Mapping):
        out = dict(maps)
    elif isinstance(maps, (list, tuple)):
        out = {f"map {i}": m for i, m in enumerate(maps)}
    else:
        raise _bad(fn, "maps", "must be a walker.hexapod.StabilityMap, a mapping label -> "
                               f"StabilityMap or a sequence of them, got {type(maps).__name__}")
    for label, m in out.items():
        if not isinstance(m, hexapod.StabilityMap):
            raise _bad(fn, "maps", f"entry {label!r} must be a walker.hexapod.StabilityMap, "
                                   f"got {type(m).__name__}")
    return out


@_styled
def stability_maps(maps: Any, gain_index: int = 0, color: str = "fast_degree",
                   l2: Optional[float] = None, title: Optional[str] = None, *, fig: Any = None,
                   xlim: Any = None, ylim: Any = None) -> Any:
    """Filled stability maps of the physical hexapod (hexapod.md §6, §12), one panel per
    map: `maps` is one :class:`walker.hexapod.StabilityMap` (the result of
    :func:`walker.hexapod.stability_map`), a mapping label → StabilityMap (e.g. one per
    elasticity model) or a sequence of them (labels "map 0", ...). Colour = the stability degree δ at gains[`gain_index`] of the full system
    (``color="stability_degree"`` [1/s]; with τ = 0.6 s it is pinned near 1/τ by the sensor
    relaxation roots, §11.14), of the fast reduced problem (2.4) (``"fast_degree"``, in the
    scaled time of (2.2)) or of the slow problem (2.10) (``"slow_degree"`` [1/s]), masked
    outside the workspace; with the workspace boundary and the boundaries of the regions
    where (2.7) (matrix form, ρ < 1), (2.12) (printed scalar form) hold and where (2.10) is
    stable (δ = 0). Axes: reach ρ and depth h of the foot in units of `l2` (default each
    map's shank length l2). The colour range runs from the 3rd percentile (a root of (2.10)
    through infinity, §4.2, gives huge negative δ). The maps need the outputs
    :func:`stability_map_outputs` (`color`) names. `fig`: an empty Figure (or SubFigure) to
    draw into (default a new one); `xlim` (reach), `ylim` (depth; the depth axis stays
    inverted), in the axes' units: one (low, high) pair for every panel, or one pair or None
    per panel, overriding the map's extent. Returns the Figure (the filled values: each axes'
    first QuadMesh)."""
    from matplotlib.lines import Line2D

    fn = "stability_maps"
    maps = _as_maps(fn, maps)
    if not maps:
        raise _bad(fn, "maps", "must hold at least one StabilityMap")
    labels = list(maps)
    xls, yls = _limits(fn, "xlim", xlim, len(labels)), _limits(fn, "ylim", ylim, len(labels))
    fields = {label: _map_field(fn, maps[label], gain_index, color) for label in labels}
    if l2 is not None:
        l2 = _finite(fn, "l2", l2)
        if l2 <= 0:
            raise _bad(fn, "l2", f"must be > 0, got {l2:g}")
    fig, axes = _new_figure((4.4 * len(labels), 4.3), 1, len(labels), fig=fig, fn=fn)
    what, unit = _MAP_COLOURS[color]
    for ax, label, xl, yl in zip(axes[0], labels, xls, yls):
        m = maps[label]
        unit_len = l2 if l2 is not None else m.l2
        R, H = np.meshgrid(np.asarray(m.reach) / unit_len, np.asarray(m.depth) / unit_len)
        ws = np.asarray(m.workspace) == 1
        delta = fields[label]
        lo, hi = (np.nanpercentile(delta, [3, 100]) if np.any(np.isfinite(delta)) else (0.0, 1.0))
        pc = ax.pcolormesh(R, H, delta, shading="nearest", cmap="viridis", vmin=lo, vmax=hi)
        fig.colorbar(pc, ax=ax, label=f"δ of the {what}{unit}")
        ax.grid(False)
        ax.contour(R, H, ws.astype(float), levels=[0.5], colors="k", linewidths=1.5)
        handles = [Line2D([], [], color="k", lw=1.5, label="workspace")]
        for field, level, colour, name in _MAP_CONTOURS:
            z = np.where(ws, np.asarray(getattr(m, field))[gain_index], np.nan)
            if np.any(np.isfinite(z)) and np.nanmax(z) > level > np.nanmin(z):
                ax.contour(R, H, z, levels=[level], colors=colour, linewidths=1.2, linestyles="--")
            handles.append(Line2D([], [], color=colour, lw=1.2, ls="--", label=name))
        ax.set_xlabel("reach ρ / l2 " + _DIMLESS)
        ax.set_ylabel("depth h / l2 " + _DIMLESS)
        ax.invert_yaxis()
        _set_limits(ax, xl, yl, y_inverted=True)
        ax.set_title(f"{label}\nk = {m.gains[gain_index]:g}", fontsize=9)
        ax.legend(handles=handles, fontsize=7, loc="lower right")
    fig.suptitle(title or f"Stability maps: δ of the {what} over the foot position")
    return fig


# the default Re range of root_locus(): down to _LOCUS_SPAN times the median distance of
# the branches' rightmost points from the imaginary axis
_LOCUS_SPAN = 5.0


def locus_limits(locus: Any, crossings: Optional[Sequence[Mapping[str, Any]]] = None
                 ) -> Tuple[Tuple[float, float], Tuple[float, float]]:
    """The default ``(xlim, ylim)`` of :func:`root_locus`: the dominant region of the locus.

    Each branch (a column of ``locus.roots``) has a rightmost point b_j = max Re z over the
    parameter; with s the median of |b_j| over the branches (robust: far real roots, e.g. of
    stiff sensors at Re z ≈ −10⁴, are a minority and do not move it), the Re range is
    [min(−5 s, 1.5 max_j b_j), max(0, max Re z)] plus a 5 % margin on the right, so it always
    contains the imaginary axis and the dominant (rightmost) roots and never stretches to a far
    real root; the Im range is symmetric, 1.1 × the largest |Im z| of the roots inside the Re
    range and of the crossings ±ω."""
    fn = "root_locus"
    z, p = _locus_arrays(fn, locus)
    finite = np.isfinite(z)
    if not finite.any():
        return (-1.0, 1.0), (-1.0, 1.0)
    re = np.where(finite, z.real, -np.inf)
    b = re.max(axis=0)
    b = b[np.isfinite(b)]
    s = float(np.median(np.abs(b)))
    b1 = float(b.max())
    if s == 0.0:
        s = max(float(np.abs(b).max()), 1.0)
    lo = min(-_LOCUS_SPAN * s, 1.5 * b1)
    hi = max(0.0, float(z.real[finite].max()))
    hi += 0.05 * (hi - lo)
    top = _visible_top(z, lo, hi, crossings)
    return (lo, hi), (-top, top)


def _visible_top(z: np.ndarray, lo: float, hi: float,
                 crossings: Optional[Sequence[Mapping[str, Any]]]) -> float:
    vis = z[np.isfinite(z) & (z.real >= lo) & (z.real <= hi)]
    om = [abs(float(c["omega"])) for c in (crossings or [])]
    top = max([float(np.abs(vis.imag).max()) if vis.size else 0.0] + om)
    return 1.1 * top if top > 0 else 1.0


def _locus_arrays(fn: str, locus: Any) -> Tuple[np.ndarray, np.ndarray]:
    if not (hasattr(locus, "roots") and hasattr(locus, "p")):
        raise _bad(fn, "locus", "must be a walker.locus.RootLocus (the result of "
                                f"walker.locus.root_locus), got {type(locus).__name__}")
    z = np.asarray(locus.roots)
    p = np.asarray(locus.p, dtype=float)
    if z.ndim != 2 or z.shape[0] != p.size or p.size < 2:
        raise _bad(fn, "locus", f"roots must be (len(p), branches) with len(p) >= 2, got roots "
                                f"{z.shape} and p {p.shape}")
    return z, p


def _crossing_list(fn: str, crossings: Any) -> list:
    if crossings is None:
        return []
    try:
        cr = list(crossings)
    except TypeError:
        raise _bad(fn, "crossings", "must be the list of walker.locus.imaginary_axis_crossings "
                                    f"(dicts with 'omega'), got {type(crossings).__name__}") from None
    for c in cr:
        if not (isinstance(c, Mapping) and "omega" in c):
            raise _bad(fn, "crossings", "every crossing must be a dict with key 'omega' (as "
                                        f"walker.locus.imaginary_axis_crossings returns), got {c!r}")
    return cr


@_styled
def root_locus(locus: Any, crossings: Optional[Sequence[Mapping[str, Any]]] = None,
               xlim: Optional[Sequence[float]] = None, title: Optional[str] = None, *,
               parameter: str = "k", ax: Any = None,
               ylim: Optional[Sequence[float]] = None) -> Any:
    """Root locus (hexapod.md §3): each tracked branch of `locus` (a
    :class:`walker.locus.RootLocus` from :func:`walker.locus.root_locus`: a column of
    ``locus.roots`` over ``locus.p``) drawn in the complex plane as one line collection
    coloured by the parameter (colour bar), the roots at the first parameter value marked ×,
    the imaginary-axis crossings (the list :func:`walker.locus.imaginary_axis_crossings`
    returns, dicts with key "omega" [rad/s]) marked at ±iω. `ax`: the Axes to draw into
    (default: a new figure). Default limits: the dominant region (:func:`locus_limits`: the
    roots nearest the imaginary axis, never a far real root); `xlim` (Re z [1/s]) overrides the
    Re range (the Im range then is symmetric over the roots inside it), `ylim` (Im z [rad/s])
    the Im range. Axes Re z [1/s], Im z [rad/s]. Returns the Axes (the branches are its
    LineCollections, in branch order)."""
    from matplotlib.collections import LineCollection
    from matplotlib.colors import Normalize

    fn = "root_locus"
    z, p = _locus_arrays(fn, locus)
    cr = _crossing_list(fn, crossings)
    xl = None if xlim is None else _pair(fn, "xlim", xlim)
    yl = None if ylim is None else _pair(fn, "ylim", ylim)
    a = _one_axes(fn, ax, (7.0, 5.0))
    norm = Normalize(float(p.min()), float(p.max()))
    lc = None
    for br in range(z.shape[1]):
        pts = np.stack([z[:, br].real, z[:, br].imag], axis=1)
        ok = np.all(np.isfinite(pts), axis=1)
        keep = ok[:-1] & ok[1:]
        seg = np.stack([pts[:-1], pts[1:]], axis=1)[keep]
        lc = LineCollection(seg, cmap="viridis", norm=norm, linewidths=1.2, gid=f"branch {br}")
        lc.set_array(p[:-1][keep])
        a.add_collection(lc)
    a.plot(z[0].real, z[0].imag, "kx", ms=4, gid="start", label=f"{parameter} = {p[0]:g}")
    if cr:
        om = np.array([float(c["omega"]) for c in cr])
        a.plot(np.zeros(2 * om.size), np.concatenate([om, -om]), "o", color="tab:red", ms=6,
               mfc="none", gid="crossings", label="imaginary-axis crossing")
    a.axvline(0.0, color="k", lw=0.6)
    (x0, x1), (y0, y1) = locus_limits(locus, cr)
    if xl is not None:
        x0, x1 = xl
        top = _visible_top(z, x0, x1, cr)
        y0, y1 = -top, top
    if yl is not None:
        y0, y1 = yl
    a.set_xlim(x0, x1)
    a.set_ylim(y0, y1)
    if lc is not None:
        a.figure.colorbar(lc, ax=a, label=parameter)
    a.set_xlabel("Re z [1/s]")
    a.set_ylabel("Im z [rad/s]")
    a.set_title(title or "root locus (tracked branches)")
    a.legend(fontsize=8, loc="best")
    return a


@_styled
def stance_boundary(sb: Any, l2: Optional[float] = None, title: Optional[str] = None, *,
                    fig: Any = None, xlim: Any = None, ylim: Any = None) -> Any:
    """The stability boundary in the gain k over a stance grid
    (:func:`walker.locus.stance_boundaries`, a :class:`walker.locus.StanceBoundaries`): left
    the nearest imaginary-axis crossing below k_ref (the positive-feedback gain margin),
    right the nearest above, each masked outside the workspace; dotted hatching where no
    crossing lies in [kmin, kmax], slanted where the model is unstable at k_ref. Axes: reach
    and depth of the feet [m], or in units of `l2` when given. `fig`: an empty Figure (or
    SubFigure) to draw into (default a new one); `xlim` (reach), `ylim` (depth), in the axes'
    units: one (low, high) pair for both panels, or one pair or None per panel, overriding
    the grid's extent. Returns the Figure (the drawn boundaries: each axes' QuadMesh)."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Rectangle

    fn = "stance_boundary"
    if not all(hasattr(sb, a) for a in ("reaches", "depths", "lower_boundary", "upper_boundary")):
        raise _bad(fn, "sb", "must be a walker.locus.StanceBoundaries (the result of "
                             f"walker.locus.stance_boundaries), got {type(sb).__name__}")
    xls, yls = _limits(fn, "xlim", xlim, 2), _limits(fn, "ylim", ylim, 2)
    if l2 is not None:
        l2 = _finite(fn, "l2", l2)
        if l2 <= 0:
            raise _bad(fn, "l2", f"must be > 0, got {l2:g}")
    unit = l2 if l2 is not None else 1.0
    R, H = np.meshgrid(np.asarray(sb.reaches) / unit, np.asarray(sb.depths) / unit)
    ws = np.asarray(sb.workspace, dtype=bool)
    stable = np.asarray(sb.stable_at_ref, dtype=bool)
    fig, axes = _new_figure((10.0, 4.4), 1, 2, fig=fig, fn=fn)
    for ax, name, data, label in (
            (axes[0, 0], "lower", sb.lower_boundary, f"nearest crossing below k = {sb.k_ref:g}"),
            (axes[0, 1], "upper", sb.upper_boundary, f"nearest crossing above k = {sb.k_ref:g}")):
        data = np.asarray(data, dtype=float)
        vals = np.where(ws, data, np.nan)
        finite = np.isfinite(vals)
        ax.grid(False)
        if finite.any():
            pc = ax.pcolormesh(R, H, vals, shading="nearest", cmap="viridis")
            fig.colorbar(pc, ax=ax, label="boundary gain k")
        none_in_range = ws & stable & ~np.isfinite(data)
        if none_in_range.any():
            ax.contourf(R, H, none_in_range.astype(float), levels=[0.5, 1.5], colors="none",
                        hatches=[".."])
        unstable = ws & ~stable
        if unstable.any():
            ax.contourf(R, H, unstable.astype(float), levels=[0.5, 1.5], colors="none",
                        hatches=["//"])
        ax.contour(R, H, ws.astype(float), levels=[0.5], colors="k", linewidths=1.5)
        ax.set_title(label + ("" if finite.any() else f": none in [{sb.kmin:g}, {sb.kmax:g}]"),
                     fontsize=9)
        ax.set_xlabel("reach / l2 " + _DIMLESS if l2 is not None else "reach [m]")
        ax.set_ylabel("depth / l2 " + _DIMLESS if l2 is not None else "depth [m]")
    for ax, xl, yl in zip(axes[0], xls, yls):
        _set_limits(ax, xl, yl)
    handles = [Line2D([], [], color="k", lw=1.5, label="workspace"),
               Rectangle((0, 0), 1, 1, fill=False, hatch="..",
                         label=f"no crossing in [{sb.kmin:g}, {sb.kmax:g}]"),
               Rectangle((0, 0), 1, 1, fill=False, hatch="//", label=f"unstable at k = {sb.k_ref:g}")]
    fig.legend(handles=handles, loc="outside lower center", ncol=3, fontsize=8)
    fig.suptitle(title or "Stability boundary in k over the stance grid")
    return fig


def stiff_family(iso: "hexapod.IsotropicModel", lam: float) -> "hexapod.SmallMotionModel":
    """The full model of `iso` with stiff legs (2.1): C_i → λ² C_i, B_i → λ B_i (λ = `lam`)."""
    lam = _finite("stiff_family", "lam", lam)
    if lam <= 0:
        raise _bad("stiff_family", "lam", f"must be > 0, got {lam:g}")
    base = iso.to_small_motion_model()
    legs = [hexapod.Leg(r=leg.r, A=leg.A, A0=leg.A0, A_star=leg.A_star, B=lam * leg.B,
                        B0=leg.B0, C=lam * lam * leg.C, G=leg.G) for leg in base.legs]
    return hexapod.SmallMotionModel(base.A, legs)


@_styled
def transient(iso: "hexapod.IsotropicModel", k: float, force: Sequence[float],
              t_end: float = 3.0, progress: Optional[Callable[[str], None]] = None, *,
              lambdas: Sequence[float] = (1, 3, 10, 30, 100), boundary_layer: float = 0.3,
              samples: int = 1501, fig: Any = None, xlim: Any = None,
              ylim: Any = None) -> Tuple[Any, Dict[str, Any]]:
    """A step drive force f_0 = `force` [N] (3 components) on leg 0 ((1.5): added to Q_0) at
    t = 0 from rest, gain `k`, over [0, `t_end`] s (`samples` points) (hexapod.md §3, §4):

    * top: the body heave q_z [mm] of the full model (1.6) (:func:`walker.hexapod.simulate`)
      and of the forced slow model of §4.2 (2.10) (:func:`walker.hexapod.simulate_slow`);
    * middle: the support-reaction deviations F_z = (C_i y_i)_z [N] of every leg;
    * bottom: the Tikhonov error max_{t ≥ boundary_layer} |q_full − q_slow| [m, rad] over the
      stiff family (2.1) (:func:`stiff_family`, C = λ²C¹, B = λB¹) against λ in `lambdas`,
      log-log with the fitted slope and the 1/λ reference.

    `progress(message)` is called once per λ. `fig`: an empty Figure (or SubFigure) to draw
    into (default a new one); `xlim`, `ylim`: one (low, high) pair for the three panels, or
    one pair or None per panel (top: t [s], q_z [mm]; middle: t [s], F_z [N]; bottom: λ,
    error), overriding the data limits. Returns (Figure, info) with info = {"t", "q_full",
    "q_slow", "F", "lambdas", "errors", "slope", "steps"} (the plotted numbers; "steps" the
    CVODE steps of the full model)."""
    fn = "transient"
    if not isinstance(iso, hexapod.IsotropicModel):
        raise _bad(fn, "iso", f"must be a walker.hexapod.IsotropicModel, got {type(iso).__name__}")
    k = _finite(fn, "k", k)
    fvec = _vector(fn, "force", force)
    if fvec.size != 3:
        raise _bad(fn, "force", f"must have 3 components [N], got {fvec.size}")
    t_end = _finite(fn, "t_end", t_end)
    if t_end <= 0:
        raise _bad(fn, "t_end", f"must be > 0, got {t_end:g}")
    lams = _vector(fn, "lambdas", lambdas, positive=True)
    if lams.size < 2:
        raise _bad(fn, "lambdas", "needs at least two values (a slope is fitted)")
    boundary_layer = _finite(fn, "boundary_layer", boundary_layer)
    if not 0.0 <= boundary_layer < t_end:
        raise _bad(fn, "boundary_layer", f"must lie in [0, t_end = {t_end:g}), got {boundary_layer:g}")
    if not isinstance(samples, (int, np.integer)) or samples < 3:
        raise _bad(fn, "samples", f"must be an integer >= 3, got {samples!r}")
    xls, yls = _limits(fn, "xlim", xlim, 3), _limits(fn, "ylim", ylim, 3)
    t = np.linspace(0.0, t_end, int(samples))
    f = [hexapod.Forcing.step(0, fvec, 0.0)]
    model = iso.to_small_motion_model()
    full = hexapod.simulate(model, k, t, forces=f, rtol=1e-9, atol=1e-13)
    slow = hexapod.simulate_slow(model, k, t, forces=f, rtol=1e-9, atol=1e-13)
    errors = []
    late = t >= boundary_layer
    for i, lam in enumerate(lams):
        if progress:
            progress(f"stiff family: lambda = {lam:g} ({i + 1}/{lams.size})")
        m = stiff_family(iso, float(lam))
        a = hexapod.simulate(m, k, t, forces=f, rtol=1e-10, atol=1e-14)
        b = hexapod.simulate_slow(m, k, t, forces=f, rtol=1e-10, atol=1e-14)
        errors.append(float(np.max(np.abs(a.q[late] - b.q[late]))))
    slope = float(np.polyfit(np.log(lams), np.log(errors), 1)[0])

    fig, ax = _new_figure((7.5, 9.0), 3, 1, fig=fig, fn=fn)
    a0, a1, a2 = ax[:, 0]
    a0.plot(t, 1e3 * full.q[:, 2], color=_c(0), gid="q_full", label="full model (1.6)")
    a0.plot(t, 1e3 * slow.q[:, 2], "--", color=_c(1), gid="q_slow", label="slow model (2.10), forced")
    a0.set_xlabel("t [s]")
    a0.set_ylabel("body heave q_z [mm]")
    a0.set_title(f"step drive force f_0 = ({_fmt(fvec)}) N on leg 0 (1.5), k = {k:g}")
    a0.legend()
    for i in range(iso.num_legs):
        a1.plot(t, full.F[:, 3 * i + 2], color=_c(i), gid=f"F leg {i}", label=f"leg {i}")
    a1.set_ylabel("support-reaction deviation F_z = (C y)_z [N]")
    a1.set_xlabel("t [s]")
    a1.legend(ncol=3, fontsize="small")
    a2.loglog(lams, errors, "o-", color=_c(0), gid="tikhonov_error",
              label=f"max |q_full − q_slow|, t ≥ {boundary_layer:g} s (slope {slope:.2f})")
    a2.loglog(lams, errors[0] * lams[0] / lams, ":", color="0.3", gid="one_over_lambda", label="1/λ")
    a2.set_xlabel("λ (C = λ²C¹, B = λB¹) " + _DIMLESS)
    a2.set_ylabel("Tikhonov error [m, rad]")
    a2.legend()
    for axes, xl, yl in zip((a0, a1, a2), xls, yls):
        _set_limits(axes, xl, yl)
    fig.suptitle("Full model against the forced slow model (hexapod.md §4.2)")
    info = {"t": t, "q_full": full.q, "q_slow": slow.q, "F": full.F, "lambdas": list(lambdas),
            "errors": errors, "slope": slope, "steps": full.stats.steps}
    return fig, info
