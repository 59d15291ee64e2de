"""Figures of walker's results (matplotlib, imported lazily; files are written with the Agg
backend, so no display is needed)."""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Optional, Sequence

import numpy as np

from . import hexapod


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def stiff_family(iso: "hexapod.IsotropicModel", lam: float) -> "hexapod.SmallMotionModel":
    """The full model of `iso` with stiff legs (2.1): C_i = lam² C_i, B_i = lam B_i."""
    base = iso.to_small_motion_model()
    legs = [hexapod.Leg(r=leg.r, A=leg.A, A0=leg.A0, A_star=leg.A_star, B=lam * leg.B,
                        B0=leg.B0, C=lam * lam * leg.C, G=leg.G) for leg in base.legs]
    return hexapod.SmallMotionModel(base.A, legs)


def transient_figure(iso: "hexapod.IsotropicModel", k: float, force: Sequence[float],
                     out: Path, *, t_end: float = 3.0, lambdas: Sequence[float] = (1, 3, 10, 30, 100),
                     boundary_layer: float = 0.3,
                     progress: Optional[Callable[[str], None]] = None) -> dict:
    """Step drive force f_0 = `force` [N] on leg 0 ((1.5): added to Q_0) at t = 0 from rest: the body heave of the full model
    (1.6) and of the forced slow model (§4.2), the support reactions F_i = C_i y_i, and the
    Tikhonov error max_t>bl |q_full − q_slow| against lam (stiff family (2.1)), log-log with
    the 1/lam reference. Writes `out` (PNG/PDF/SVG by suffix); returns the numbers plotted."""
    plt = _pyplot()
    t = np.linspace(0.0, t_end, 1501)
    f = [hexapod.Forcing.step(0, np.asarray(force, dtype=float), 0.0)]
    full = hexapod.simulate(iso.to_small_motion_model(), k, t, forces=f, rtol=1e-9, atol=1e-13)
    slow = hexapod.simulate_slow(iso.to_small_motion_model(), k, t, forces=f, rtol=1e-9,
                                 atol=1e-13)
    errors = []
    late = t >= boundary_layer
    for i, lam in enumerate(lambdas):
        if progress:
            progress(f"stiff family: lambda = {lam:g} ({i + 1}/{len(lambdas)})")
        m = stiff_family(iso, lam)
        a = hexapod.simulate(m, k, t, forces=f, rtol=1e-10, atol=1e-14)
        b = hexapod.simulate_slow(m, k, t, forces=f, rtol=1e-10, atol=1e-14)
        errors.append(float(np.max(np.abs(a.q[late] - b.q[late]))))
    slope = float(np.polyfit(np.log(lambdas), np.log(errors), 1)[0])

    fig, ax = plt.subplots(3, 1, figsize=(7.5, 9.0), constrained_layout=True)
    ax[0].plot(t, 1e3 * full.q[:, 2], label="full model (1.6)")
    ax[0].plot(t, 1e3 * slow.q[:, 2], "--", label="slow model (2.10), forced")
    ax[0].set_ylabel("body heave q_z [mm]")
    ax[0].set_title(f"Step drive force f_0 = {tuple(force)} N on leg 0 (1.5), k = {k:g}")
    ax[0].legend()
    for i in range(iso.num_legs):
        ax[1].plot(t, full.F[:, 3 * i + 2], label=f"leg {i}")
    ax[1].set_ylabel("support-reaction deviation F_z = (C y)_z [N]")
    ax[1].set_xlabel("t [s]")
    ax[1].legend(ncol=3, fontsize="small")
    ax[2].loglog(lambdas, errors, "o-", label=f"max |q_full − q_slow|, t ≥ {boundary_layer:g} s "
                                              f"(slope {slope:.2f})")
    ax[2].loglog(lambdas, errors[0] * lambdas[0] / np.asarray(lambdas, dtype=float), ":",
                 label="1/λ")
    ax[2].set_xlabel("λ (C = λ²C¹, B = λB¹)")
    ax[2].set_ylabel("[m, rad]")
    ax[2].legend()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return {"t": t, "q_full": full.q, "q_slow": slow.q, "F": full.F, "lambdas": list(lambdas),
            "errors": errors, "slope": slope, "steps": full.stats.steps}


def stability_maps_figure(maps: "dict", out: Path, *, gain_index: int = 0, l2: Optional[float] = None,
                          title: Optional[str] = None, color: str = "stability_degree") -> dict:
    """Filled stability maps of the physical hexapod, one panel per entry of `maps` (label →
    :class:`walker.hexapod.StabilityMap`, e.g. one per stiffness variant): colour = the
    stability degree δ at gains[gain_index] of the full system (color="stability_degree"; with
    τ = 0.6 s it is pinned near 1/τ by the sensor relaxation roots, §11.14) or of the reduced
    fast (2.4) / slow (2.10) problem (color="fast_degree" / "slow_degree"), masked outside the workspace,
    with the workspace boundary and the boundaries of the regions where (2.7) (matrix form),
    (2.12) (printed scalar form) hold and where the slow problem (2.10) is stable. Axes: reach
    ρ and depth h of the foot in units of l2. Writes `out`; returns {label: (δ min, δ max)}."""
    plt = _pyplot()
    labels = list(maps)
    fig, axes = plt.subplots(1, len(labels), figsize=(4.2 * len(labels), 3.9), squeeze=False)
    ranges = {}
    for ax, label in zip(axes[0], labels):
        m = maps[label]
        unit = l2 if l2 is not None else m.l2
        R, H = np.meshgrid(m.reach / unit, m.depth / unit)
        ws = m.workspace == 1
        delta = np.where(ws, getattr(m, color)[gain_index], np.nan)
        # robust colour range: a root of (2.10) through infinity (§4.2) gives huge negative δ
        lo, hi = np.nanpercentile(delta, [3, 100]) if np.any(np.isfinite(delta)) else (0.0, 1.0)
        pc = ax.pcolormesh(R, H, delta, shading="nearest", cmap="viridis", vmin=lo, vmax=hi)
        what = {"stability_degree": "full system", "fast_degree": "fast problem (2.4)",
                "slow_degree": "slow problem (2.10)"}[color]
        fig.colorbar(pc, ax=ax, label=f"δ of the {what}" + (" [1/s]" if color != "fast_degree" else ""))
        ax.contour(R, H, ws.astype(float), levels=[0.5], colors="k", linewidths=1.5)
        handles = [plt.Line2D([], [], color="k", lw=1.5, label="workspace")]
        for field, level, colour, name in (("fast_rho", 1.0, "tab:red", "(2.7) holds"),
                                           ("slow_rho_scalar", 1.0, "tab:orange", "(2.12) scalar holds"),
                                           ("slow_degree", 0.0, "w", "(2.10) stable")):
            z = np.where(ws, getattr(m, field)[gain_index], np.nan)
            if np.nanmax(z) > level > np.nanmin(z):
                ax.contour(R, H, z, levels=[level], colors=colour, linewidths=1.2, linestyles="--")
            handles.append(plt.Line2D([], [], color=colour, lw=1.2, ls="--", label=name))
        ax.set_xlabel("reach ρ / l2")
        ax.set_ylabel("depth h / l2")
        ax.invert_yaxis()
        ax.set_title(f"{label}\nk = {m.gains[gain_index]:g}", fontsize=9)
        ax.legend(handles=handles, fontsize=7, loc="lower right")
        ranges[label] = (float(np.nanmin(delta)), float(np.nanmax(delta)))
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return ranges


def root_locus_figure(locus: "object", out: Path, *, crossings: Optional[Sequence[dict]] = None,
                      title: Optional[str] = None, parameter: str = "k",
                      xlim: Optional[Sequence[float]] = None) -> int:
    """Root locus: each tracked branch (a column of ``locus.roots``) drawn as one curve coloured
    by the parameter (colour bar), the imaginary-axis crossings marked. Writes `out`; returns
    the number of branches drawn."""
    plt = _pyplot()
    from matplotlib.collections import LineCollection

    z = np.asarray(locus.roots)
    p = np.asarray(locus.p)
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    norm = plt.Normalize(float(p.min()), float(p.max()))
    lc = None
    for b in range(z.shape[1]):
        pts = np.stack([z[:, b].real, z[:, b].imag], axis=1)
        ok = np.all(np.isfinite(pts), axis=1)
        seg = np.stack([pts[:-1], pts[1:]], axis=1)[ok[:-1] & ok[1:]]
        lc = LineCollection(seg, cmap="viridis", norm=norm, linewidths=1.2)
        lc.set_array(p[:-1][ok[:-1] & ok[1:]])
        ax.add_collection(lc)
    ax.plot(z[0].real, z[0].imag, "kx", ms=4, label=f"{parameter} = {p[0]:g}")
    for c in crossings or []:
        ax.plot([0, 0], [c["omega"], -c["omega"]], "ro", ms=6, mfc="none")
    if crossings:
        ax.plot([], [], "ro", mfc="none", label="imaginary-axis crossing")
    ax.axvline(0, color="k", lw=0.6)
    ax.autoscale_view()
    if xlim is not None:
        ax.set_xlim(*xlim)
        vis = z[np.isfinite(z) & (z.real >= xlim[0]) & (z.real <= xlim[1])]
        if vis.size:
            top = 1.1 * max(1.0, float(np.abs(vis.imag).max()))
            ax.set_ylim(-top, top)
    if lc is not None:
        fig.colorbar(lc, ax=ax, label=parameter)
    ax.set_xlabel("Re z [1/s]")
    ax.set_ylabel("Im z [rad/s]")
    ax.set_title(title or "root locus (tracked branches)")
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return int(z.shape[1])


def stance_boundary_figure(sb: "object", out: Path, *, l2: Optional[float] = None,
                           title: Optional[str] = None) -> dict:
    """The stability boundary in k over a stance grid (:func:`walker.locus.stance_boundaries`):
    left the nearest crossing below k_ref (the positive-feedback gain margin), right the nearest
    above, each masked outside the workspace, white where no crossing lies in [kmin, kmax],
    hatched where the model is unstable at k_ref. Axes: reach and depth (in units of l2 when
    given). Writes `out`; returns {"lower": (min, max), "upper": (min, max)} of the drawn values."""
    plt = _pyplot()
    unit = l2 if l2 is not None else 1.0
    R, H = np.meshgrid(np.asarray(sb.reaches) / unit, np.asarray(sb.depths) / unit)
    fig, axes = plt.subplots(1, 2, figsize=(9.6, 4.0), squeeze=False)
    ranges = {}
    for ax, name, data, label in ((axes[0][0], "lower", sb.lower_boundary, f"nearest crossing below k = {sb.k_ref:g}"),
                                  (axes[0][1], "upper", sb.upper_boundary, f"nearest crossing above k = {sb.k_ref:g}")):
        vals = np.where(sb.workspace, data, np.nan)
        finite = vals[np.isfinite(vals)]
        ranges[name] = (float(finite.min()), float(finite.max())) if finite.size else (np.nan, np.nan)
        if finite.size:
            pc = ax.pcolormesh(R, H, vals, shading="nearest", cmap="viridis")
            fig.colorbar(pc, ax=ax, label="k")
        none_in_range = sb.workspace & sb.stable_at_ref & ~np.isfinite(data)
        if none_in_range.any():
            ax.contourf(R, H, none_in_range.astype(float), levels=[0.5, 1.5], colors="none", hatches=[".."])
        unstable = sb.workspace & ~sb.stable_at_ref
        if unstable.any():
            ax.contourf(R, H, unstable.astype(float), levels=[0.5, 1.5], colors="none", hatches=["//"])
        ax.contour(R, H, sb.workspace.astype(float), levels=[0.5], colors="k", linewidths=1.5)
        ax.set_title(label + ("" if finite.size else f": none in [{sb.kmin:g}, {sb.kmax:g}]"), fontsize=9)
        ax.set_xlabel("reach" + (" / l2" if l2 is not None else " [m]"))
        ax.set_ylabel("depth" + (" / l2" if l2 is not None else " [m]"))
    handles = [plt.Line2D([], [], color="k", lw=1.5, label="workspace"),
               plt.Rectangle((0, 0), 1, 1, fill=False, hatch="..", label=f"no crossing in [{sb.kmin:g}, {sb.kmax:g}]"),
               plt.Rectangle((0, 0), 1, 1, fill=False, hatch="//", label=f"unstable at k = {sb.k_ref:g}")]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8)
    fig.suptitle(title or "stability boundary in k over the stance grid", fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return ranges
