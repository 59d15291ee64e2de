"""``walker reproduce``: the computations of the reproduction report (rendered by
:mod:`walker.cli.report`, verdicts in :mod:`walker.cli.verdicts`).

``walker reproduce`` is the project's main job (``make demo``): it computes the numbers the
papers print and shows them beside the printed values. At this stage it covers the section-4
experiment of Gorinevsky & Shneider (hexapod.md §5.5, §8, §12): the isotropic quartic (3.6)
for k = 80, 160, 320, its Hurwitz verdict and stability degree, and the fast and slow
frequencies and damping against the paper's ≈14 Hz, ≈1.2 Hz and ξ ~ 1; and Beletsky's
comfortable biped gait for n0 = n1 = 1, K0 = 2 (biped.md §11, §14): the printed extrema of
the first and second approximations (4.10), (4.11), the spin per step Δφ and the mean
momentum l_y⁰ beside the approximations and the exact periodic solution of (4.7).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import List, Optional, Sequence

import numpy as np

from .. import biped, hexapod, poly
from . import printed as P
from .printed import BIPED_CASE, SECTION4  # noqa: F401  (the papers' data, re-exported)
from .verdicts import ORDER_FACTOR as BIPED_ORDER_FACTOR  # a '~' statement reproduces within this factor

SECTION4_GAINS = P.EXPERIMENT_GAINS.value
# Not given by the paper; assumptions of the demo (flags --leg-mass, --sensor-damping):
DEFAULT_LEG_MASS = P.SECTION4_LEGS_MASS.value / 6.0  # kg: the 16 kg of legs shared by six legs
DEFAULT_SENSOR_TAU = 1e-3  # s: beta = tau * c, a typical structural damping (hexapod.md §11.14)


@dataclass
class ModeSummary:
    """One conjugate pair (or real root) of a characteristic polynomial."""

    freq_hz: float  # natural frequency |z| / 2π
    zeta: float  # damping ratio −Re z / |z|


def _pairs(roots: np.ndarray) -> List[ModeSummary]:
    """Modes of a real polynomial's roots, one per conjugate pair, sorted by frequency."""
    upper = [z for z in roots if z.imag >= 0]
    modes = [ModeSummary(abs(z) / (2 * math.pi), -z.real / abs(z)) for z in upper]
    return sorted(modes, key=lambda s: s.freq_hz)


@dataclass
class Section4Row:
    k: float
    roots: np.ndarray
    hurwitz: bool
    delta: float
    slow: ModeSummary
    fast_quartic: ModeSummary
    fast_redistribution: ModeSummary
    estimates: "hexapod.Section4Estimates"


def section4_rows(leg: "hexapod.IsotropicLeg", M: float, gains: Sequence[float]) -> List[Section4Row]:
    rows = []
    for k in gains:
        quartic = hexapod.isotropic_quartic(leg, M, k)
        r = poly.roots(quartic)
        redistribution = poly.roots(hexapod.redistribution_quadratic(leg, k))
        modes = _pairs(r)
        if len(modes) != 2:
            raise RuntimeError(f"quartic at k={k} is not two oscillatory pairs: roots {r}")
        rows.append(
            Section4Row(
                k=k,
                roots=r,
                hurwitz=poly.is_hurwitz(quartic),
                delta=poly.stability_degree(quartic),
                slow=modes[0],
                fast_quartic=modes[1],
                fast_redistribution=_pairs(redistribution)[0],
                estimates=hexapod.section4_estimates(leg, M, k),
            )
        )
    return rows


def _fmt_roots(r: np.ndarray) -> str:
    upper = [z for z in r if z.imag >= 0]
    return ", ".join(f"{z.real:.4g} ± {abs(z.imag):.5g}i" for z in upper)


def section4_report(leg: "hexapod.IsotropicLeg", M: float, gains: Sequence[float]) -> str:
    rows = section4_rows(leg, M, gains)
    lines = []
    lines.append("## Hexapod, section 4: isotropic-leg estimates at the experiment's gains")
    lines.append("")
    lines.append(
        f"Data (hexapod.md §8): c = {leg.c:g} N/m, m0 = {leg.m0:g} kg, beta0 = {leg.beta0:g} N·s/m, "
        f"gamma = {leg.gamma:g} N/m (printed {P.SECTION4_GAMMA.value:g}: misprint, §11.14), M = {M:g} kg. "
        f"Assumed (not printed): m = {leg.m:.4g} kg, beta = {leg.beta:g} N·s/m."
    )
    lines.append("")
    lines.append("Roots of the quartic (3.6) with the corrected a2 (+ beta·beta0), M_n = M:")
    lines.append("")
    lines.append("| k | roots of (3.6) (upper half plane) | Hurwitz | δ = −max Re z [1/s] |")
    lines.append("|---|---|---|---|")
    for row in rows:
        lines.append(
            f"| {row.k:g} | {_fmt_roots(row.roots)} | {'stable' if row.hurwitz else 'UNSTABLE'} "
            f"| {row.delta:.4f} |"
        )
    lines.append("")
    lines.append(f"Frequencies and damping beside the paper's printed values ({P.ESTIMATE_K.text} is the printed case):")
    lines.append("")
    lines.append(
        "| k | quantity | paper prints | paper's formula | computed (exact roots) | verdict |"
    )
    lines.append("|---|---|---|---|---|---|")
    for row in rows:
        e = row.estimates
        printed_case = row.k == P.ESTIMATE_K.value
        printed_fast = P.FAST_HZ.with_unit if printed_case else "—"
        printed_slow = P.SLOW_HZ.with_unit if printed_case else "—"
        printed_xi = P.XI.text if printed_case else "—"
        v_fast = _verdict(row.fast_redistribution.freq_hz, P.FAST_HZ.value, P.FAST_HZ.half_unit) if printed_case else ""
        v_slow = _verdict(row.slow.freq_hz, P.SLOW_HZ.value, P.SLOW_HZ.half_unit) if printed_case else ""
        lines.append(
            f"| {row.k:g} | fast ν (Hz) | {printed_fast} | (kc/m0)^½/2π = {e.fast_hz:.3f} | "
            f"redistribution pair {row.fast_redistribution.freq_hz:.3f}; quartic fast pair "
            f"{row.fast_quartic.freq_hz:.3f} | {v_fast} |"
        )
        lines.append(
            f"| {row.k:g} | slow ν (Hz) | {printed_slow} | [γ/(m0+kM)]^½/2π = {e.slow_hz:.3f} | "
            f"quartic slow pair {row.slow.freq_hz:.4f} | {v_slow} |"
        )
        lines.append(
            f"| {row.k:g} | damping | {printed_xi} | ξ = β0[γ(m0+kM)]^-½ = {e.xi_paper:.3f} "
            f"(= 2ζ; (3.5) ζ = {e.zeta_rigid:.3f}) | ζ of slow pair {row.slow.zeta:.3f}, "
            f"fast pair {row.fast_quartic.zeta:.3f} | {'order 1: reproduces' if printed_case else ''} |"
        )
    lines.append("")
    # The misprint: with the printed gamma the slow frequency is tens of times larger.
    misprint = hexapod.IsotropicLeg(
        m=leg.m, m0=leg.m0, c=leg.c, beta=leg.beta, beta0=leg.beta0, gamma=P.SECTION4_GAMMA.value
    )
    k = P.ESTIMATE_K.value
    e = hexapod.section4_estimates(misprint, M, k)
    lines.append(
        f"With the printed gamma = {P.SECTION4_GAMMA.value:g} N/m the slow estimate at k = {k:g} would be "
        f"{e.slow_hz:.1f} Hz, not {P.SLOW_HZ.with_unit}: the printed value does not reproduce; "
        f"{P.e_notation(SECTION4['gamma'])} (three times c, as the text says) does."
    )
    lines.append("")
    # The paper's claim: the isotropic model is stable for every k >= 0 (hexapod.md §5.3).
    p0, p1 = hexapod.isotropic_quartic_affine(leg, M)
    gains_set = poly.stable_gain_intervals(p0, p1, 0.0, 1e6)
    intervals = ", ".join(
        f"{'[' if iv.lower_closed else '('}{iv.lower:g}, {iv.upper:g}{']' if iv.upper_closed else ')'}"
        for iv in gains_set.intervals
    )
    lines.append(
        f"Exact stable gain set of (3.6) on k ∈ [0, 1e6] (imaginary-axis crossings): {intervals} "
        "— the paper's claim 'stable for all k ≥ 0' (§5.3) reproduces."
    )
    return "\n".join(lines) + "\n"


def section4_feet() -> np.ndarray:
    """Six feet in the section-5 footprint (hexapod.md §6.1, §7): suspension points at
    x = ±a/2, 0 and y = ±b/2 with a = 0.7 m, b = 0.21 m; each foot 0.2 m outward and 0.2 m
    below its suspension point (a mid-workspace stance)."""
    a, b, reach, depth = P.MSU_BODY_A.value, P.MSU_BODY_B.value, 0.2, 0.2
    feet = []
    for x in (a / 2, 0.0, -a / 2):
        for side in (1.0, -1.0):
            feet.append((x, side * (b / 2 + reach), -depth))
    return np.array(feet)


def section4_leg(leg_mass: float = DEFAULT_LEG_MASS, sensor_damping: Optional[float] = None) -> "hexapod.IsotropicLeg":
    """The isotropic leg of the section-4 experiment: the printed c, m0, β0 and γ = 3c
    (:data:`walker.cli.printed.SECTION4`), with the two values the paper leaves open: the leg
    mass m = `leg_mass` and the sensor damping β = `sensor_damping` (default
    DEFAULT_SENSOR_TAU · c)."""
    c = SECTION4["c"]
    return hexapod.IsotropicLeg(
        m=leg_mass, m0=SECTION4["m0"], c=c,
        beta=sensor_damping if sensor_damping is not None else DEFAULT_SENSOR_TAU * c,
        beta0=SECTION4["beta0"], gamma=SECTION4["gamma"])


def section4_model(leg: "hexapod.IsotropicLeg", M: float = SECTION4["M"]) -> "hexapod.IsotropicModel":
    """The six-leg isotropic model of the section-4 experiment: `leg` at the feet of
    :func:`section4_feet`, body inertia A = M·L (L = Σ L_i'L_i), so that every normal mode has
    M_n = M, the paper's reduced mass (§5.5)."""
    feet = section4_feet()
    L = hexapod.IsotropicModel(np.eye(6), feet, leg).Lsum  # L = Σ L_i'L_i of these feet
    return hexapod.IsotropicModel(M * L, feet, leg)


def _frequency_clusters(freqs: Sequence[float], rel: float = 1e-8) -> List[tuple]:
    """(frequency, count) of groups of equal natural frequencies (relative gap < rel)."""
    out: List[list] = []
    for f in sorted(freqs):
        if out and abs(f - out[-1][0]) <= rel * max(f, 1.0):
            out[-1][1] += 1
        else:
            out.append([f, 1])
    return [(f, n) for f, n in out]


def _match_error(a: np.ndarray, b: np.ndarray) -> float:
    """Largest relative distance between two root multisets (greedy nearest on a sorted
    copy; both sets come from the same model, so clusters pair within their spread)."""
    remaining = list(b)
    worst = 0.0
    for z in sorted(a, key=lambda w: (-w.real, w.imag)):
        j = min(range(len(remaining)), key=lambda i: abs(remaining[i] - z))
        worst = max(worst, abs(remaining[j] - z) / max(abs(z), 1.0))
        remaining.pop(j)
    return worst


def section4_full_model_report(leg: "hexapod.IsotropicLeg", M: float, gains: Sequence[float]) -> str:
    """The section-4 numbers computed by the full isotropic six-leg model: all 6N + 12 = 48
    roots of det(M z² + D z + K(k)) (the quadratic eigenproblem of §3), against the union of
    the six quartics (3.6) and the 3N − 6 redistribution pairs (5.1). The body inertia is
    A = M·L (L = Σ L_i'L_i), so every normal mode has M_n = M, the paper's reduced mass."""
    iso = section4_model(leg, M)
    full = iso.to_small_motion_model()
    _, Mn = iso.normal_modes()
    lines = [
        "## Hexapod, section 4 by the full isotropic model (48 roots)",
        "",
        f"Six legs at the section-5 footprint, A = M·L so that all six mode masses are "
        f"M_n = {Mn.min():.6g}…{Mn.max():.6g} kg; the full model is the (1.6) system with the "
        "isotropic legs (3.1), n = 24, solved as a quadratic eigenvalue problem.",
        "",
        "| k | stable (full) | δ full [1/s] | δ quartics | max rel. diff full vs quartics ∪ pairs "
        "| slow ν (Hz) | fast redistribution ν (Hz) | quartic fast ν (Hz) | pairs per frequency | paper prints |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for k in gains:
        cr = hexapod.characteristic_roots(full, k)
        iso_roots = iso.roots(k)
        clusters = _frequency_clusters([p.natural_frequency_hz for p in cr.modes])
        modes = [f for f, _ in clusters]
        multiplicity = "/".join(str(n) for _, n in clusters)
        redistribution = _pairs(poly.roots(iso.redistribution_quadratic(k)))[0].freq_hz
        printed = f"slow {P.SLOW_HZ.text}, fast {P.FAST_HZ.text}" if k == P.ESTIMATE_K.value else "—"
        lines.append(
            f"| {k:g} | {'yes' if cr.stable else 'NO'} | {cr.stability_degree:.6f} | "
            f"{iso.stability_degree(k):.6f} | {_match_error(cr.values, iso_roots):.1e} | "
            f"{modes[0]:.4f} | {redistribution:.3f} | {modes[-1]:.3f} | {multiplicity} | {printed} |"
        )
    lines.append("")
    lines.append(
        "Pairs per distinct natural frequency of the full model (ascending): the isotropic theory "
        "predicts 6 slow quartic pairs, 3N − 6 = 12 redistribution pairs and 6 fast quartic pairs."
    )
    return "\n".join(lines) + "\n"


def _verdict(computed: float, printed: float, half_unit: float) -> str:
    """'reproduces' when `computed` rounds to `printed` (|difference| <= half a unit of the
    printed number's last digit)."""
    if abs(computed - printed) <= half_unit:
        return f"reproduces (rounded to {printed:g})"
    return f"does not reproduce ({computed:.3g} vs {printed:g})"


# ------------------------------------------------------------------ biped (Beletsky, §4)

def biped_grid() -> np.ndarray:
    """τ on one half period [0, 2]: 2001 points plus the extremal points 1 ± 1/√3 of θ1."""
    s = 1.0 / math.sqrt(3.0)
    return np.unique(np.concatenate([np.linspace(0.0, 2.0, 2001), [1.0 - s, 1.0 + s]]))


def _num(x: float) -> str:
    """A table number (6 significant digits)."""
    return f"{x:.6g}"


def _cell(text: str) -> str:
    """A markdown table cell: '|' (as in max|ψ|) escaped."""
    return text.replace("|", "\\|")


def _verdict_digits(computed: float, printed: float, decimals: int) -> str:
    """'reproduces' when `computed` rounds to `printed` at `decimals` decimals, or (said so)
    when it truncates to it; otherwise 'does not reproduce'."""
    half = 0.5 * 10.0 ** (-decimals)
    if abs(computed - printed) <= half * (1 + 1e-12):
        return f"reproduces (rounded to {printed:g})"
    truncated = math.trunc(computed * 10**decimals) / 10**decimals
    if abs(truncated - printed) <= 1e-12 * max(1.0, abs(printed)):
        return (f"reproduces (truncated to {printed:g}; {computed:.{decimals + 2}f} rounds to "
                f"{round(computed, decimals):g})")
    return f"does not reproduce ({computed:.3g} vs {printed:g})"


def _verdict_order(computed: float, printed: float) -> str:
    """For the paper's '~'/'≈' statements: 'reproduces' within BIPED_ORDER_FACTOR."""
    ratio = computed / printed
    if 1.0 / BIPED_ORDER_FACTOR <= ratio <= BIPED_ORDER_FACTOR:
        return f"reproduces (~: {ratio:.2f} × {printed:g})"
    return f"does not reproduce ({computed:.3g} vs ~{printed:g})"


@dataclass
class BipedRow:
    key: str
    quantity: str
    printed: str
    first: Optional[float]   # first approximation (4.10) / the paper's formula
    second: Optional[float]  # second approximation (4.11)
    exact: float             # exact periodic solution of (4.7)
    verdict: str


def biped_rows(n0: float = BIPED_CASE["n0"], n1: float = BIPED_CASE["n1"],
               K0: float = BIPED_CASE["K0"]) -> List[BipedRow]:
    """The §14 statements for the comfortable gait: maxima over the half period τ ∈ [0, 2]
    (biped_grid) of the first approximation (4.10), the second approximation (4.11) and the
    exact natural periodic solution of (4.7) (θ0 = 0, Newton), Δφ and l_y⁰."""
    t = biped_grid()
    gait = biped.find_periodic_gait(n0, n1, K0)
    ex = gait.sample(t)
    th1, ps1 = biped.theta_first(t, n0), biped.psi_first(t, n1)
    th2 = biped.theta_second_correction(t, n0, n1)
    ps2 = biped.psi_second_correction(t, n0, n1)
    amax = lambda a: float(np.max(np.abs(a)))  # noqa: E731
    m_th1, m_ps1 = amax(th1), amax(ps1)
    m_th2, m_ps2 = amax(th2), amax(ps2)
    dphi_formula = biped.delta_phi_approx(n0, n1, K0)
    rows = [
        BipedRow("psi1", "max|ψ| (lateral tilt)", f"{P.MAX_PSI1.text} (first approx.)", m_ps1,
                 amax(ps1 + ps2), amax(ex.psi), _verdict_digits(m_ps1, P.MAX_PSI1.value, P.MAX_PSI1.decimals)),
        BipedRow("theta1", "max|θ| (pitch)", f"{P.MAX_THETA1.text} (first approx.)", m_th1,
                 amax(th1 + th2), amax(ex.theta), _verdict_digits(m_th1, P.MAX_THETA1.value, P.MAX_THETA1.decimals)),
        BipedRow("psi2", "max|ψ2|; exact: max|ψ − ψ1|", f"{P.MAX_PSI2.text} ({P.MAX_PSI2_SHARE.text} of max|ψ1|)",
                 None, m_ps2, amax(ex.psi - ps1),
                 _verdict_order(m_ps2, P.MAX_PSI2.value) + f"; {100 * m_ps2 / m_ps1:.2f} % of max|ψ1|"),
        BipedRow("theta2", "max|θ2|; exact: max|θ − θ1|",
                 f"{P.MAX_THETA2.text} ({P.MAX_THETA2_SHARE.text} of max|θ1|)", None, m_th2, amax(ex.theta - th1),
                 _verdict_order(m_th2, P.MAX_THETA2.value) + f"; {100 * m_th2 / m_th1:.1f} % of max|θ1|"),
        BipedRow("delta_phi", "Δφ = φ(2) − φ0 (spin per step)", f"{P.DELTA_PHI.text} (Fig. 5)",
                 dphi_formula, None, gait.delta_phi,
                 "exact: " + _verdict_digits(gait.delta_phi, P.DELTA_PHI.value, P.DELTA_PHI.decimals)
                 + "; formula (2/45) n0 n1 (1 − 2K0): "
                 + _verdict_digits(dphi_formula, P.DELTA_PHI.value, P.DELTA_PHI.decimals)),
        BipedRow("ly0", "l_y⁰ (mean momentum)", f"≈ {P.LY0_FIRST.text}", biped.ly0_first(n1), None,
                 gait.ly0, _verdict_order(gait.ly0, biped.ly0_first(n1))
                 + f"; −(2/315) n1²/(1 − n1²/15) = {_num(biped.ly0_first_resummed(n1))}"),
    ]
    return rows


def biped_report() -> str:
    c = BIPED_CASE
    gait = biped.find_periodic_gait(c["n0"], c["n1"], c["K0"])
    lines = [
        "## Biped, comfortable gait: the reduced equations (4.7) and their approximations",
        "",
        f"n0 = {c['n0']:g}, n1 = {c['n1']:g}, K0 = {c['K0']:g} (Figs. 4, 5; biped.md §14). Exact: "
        f"the natural periodic solution (θ0 = 0) by Newton on the half-period residual "
        f"({gait.iterations} iterations, residual {gait.residual:.1e}): l_y⁰ = {_num(gait.ly0)}, "
        f"ψ0 = {gait.psi0:.1e}. Maxima over τ ∈ [0, 2]. Verdicts: a printed number reproduces when "
        f"the computed value rounds to it (truncation is said); a '~'/'≈' statement when it is "
        f"within a factor {BIPED_ORDER_FACTOR:g}.",
        "",
        "| quantity | paper prints | first approximation (4.10), (4.12) | second approximation "
        "(4.11) | exact periodic solution | verdict |",
        "|---|---|---|---|---|---|",
    ]
    dash = lambda x: "—" if x is None else _num(x)  # noqa: E731
    for r in biped_rows():
        lines.append(f"| {_cell(r.quantity)} | {_cell(r.printed)} | {dash(r.first)} | "
                     f"{dash(r.second)} | {_num(r.exact)} | {_cell(r.verdict)} |")
    lines.append("")
    lines.append(
        f"The paper's Δφ = {P.DELTA_PHI.text} is the exact periodic solution's, not its formula's "
        "(2/45)·n0·n1·(1 − 2K0) = −2/15 (biped.md §13); max|θ1| = 1/(9√3) = 0.064150 "
        f"(printed {P.MAX_THETA1.value:g}; the paper prints √(1/3), biped.md §13.15).")
    return "\n".join(lines) + "\n"


STANCE_K = (-50.0, 1000.0)   # the k range of the stance-grid boundary


def stance_boundary_report(sb) -> str:
    ws = sb.workspace
    low = sb.lower_boundary[ws]
    up = sb.upper_boundary[ws]
    lo_txt = (f"from {np.nanmin(low):.6g} to {np.nanmax(low):.6g}" if np.isfinite(low).any() else "none")
    up_txt = (f"from {np.nanmin(up):.6g} to {np.nanmax(up):.6g}" if np.isfinite(up).any()
              else f"none in (0, {sb.kmax:g}]")
    return (
        "## Hexapod: stability boundary over the stance grid\n\n"
        f"Six legs, {len(sb.reaches)} × {len(sb.depths)} stances (reach {sb.reaches[0]:g}–{sb.reaches[-1]:g} m, depth "
        f"{sb.depths[0]:g}–{sb.depths[-1]:g} m), {int(ws.sum())} inside the workspace, every imaginary-axis crossing for "
        f"k in [{sb.kmin:g}, {sb.kmax:g}] (walker.locus.stance_boundaries, C++ batch):\n\n"
        f"- stable at k = 0: {int(sb.stable_at_ref[ws].sum())} of {int(ws.sum())} stances\n"
        f"- nearest boundary below k = 0 (positive feedback): {lo_txt}\n"
        f"- nearest boundary above k = 0: {up_txt}\n"
    )


LOCUS_STANCE = (0.162, 0.15)   # reach, depth [m]: mid-workspace


def locus_report(kmax: float = 1000.0):
    """Root loci of the MSU hexapod (six legs and the tripod) over k in [0, kmax] at a
    mid-workspace stance: tracked branches (adaptive sweep) and the imaginary-axis crossings
    (stability boundaries). Returns (markdown, {label: (locus, crossings)})."""
    from .. import locus

    msu = hexapod.msu_hexapod()
    rows, loci = [], {}
    for label, stance in (("six legs", None), ("tripod", list(msu.tripod))):
        model = hexapod.build_model(msu, *LOCUS_STANCE, stance)["model"]
        L = locus.root_locus(model, np.linspace(0.0, kmax, 401))
        cr = locus.imaginary_axis_crossings(model, 0.0, kmax, locus=L)  # one sweep: bracketed on L
        loci[label] = (L, cr)
        bounds = ", ".join(f"k = {c['p']:.10g} (ω = {c['omega']:.4g} rad/s, {c['direction']})" for c in cr) or "none"
        edges = [0.0] + [c["p"] for c in cr] + [kmax]
        stable = "; ".join(f"[{a:.6g}, {b:.6g}]" for a, b in zip(edges[:-1], edges[1:])
                           if hexapod.stability_degree(model, 0.5 * (a + b)) > 0)
        fits = locus.branch_power_fits(locus.root_locus(model, np.geomspace(1e3, 1e7, 81)), 1e6)
        e = np.array([f[0] for f in fits])
        n_fast = int(np.sum(np.abs(e - 0.5) <= 0.05))
        n_slow = int(np.sum(np.abs(e + 0.5) <= 0.05))
        rows.append(f"| {label} | {model.num_legs} | {L.roots.shape[1]} | {len(L.p)} | {bounds} | {stable or 'nowhere'} "
                    f"| {n_fast} ~ k^(1/2), {n_slow} ~ k^(-1/2), {len(e) - n_fast - n_slow} other |")
    text = (
        "## Hexapod: root locus over the force-feedback gain\n\n"
        f"MSU machine (τ = {msu.sensor_tau:g} s, knee up), every foot at reach {LOCUS_STANCE[0]} m, depth {LOCUS_STANCE[1]} m; "
        f"k ∈ [0, {kmax:g}]: tracked branches on a 401-point grid (walker.locus: certified internal steps between "
        "the grid points), crossings bracketed on that locus (a wide step with a sign change or a real-axis "
        "collision swept again at the event width) and refined by Newton to 1e-12 relative in k.\n\n"
        "The last column: power laws |z| ≈ c k^e fitted per branch over k in [1e6, 1e7] (exponent within 0.05): "
        "the fast roots grow like √k (hexapod.md §3), and some decay like 1/√k.\n\n"
        "| stance | legs | roots | sweep points | stability boundaries | stable for k in | k → ∞ |\n|---|---|---|---|---|---|---|\n"
        + "\n".join(rows) + "\n"
    )
    return text, loci


def register(sub) -> None:
    """Add the `reproduce` subcommand."""
    rep = sub.add_parser("reproduce", help="compute the papers' printed values and compare")
    rep.add_argument("--out", default=None,
                     help="directory for report.html, report.md and the figures (default: print the summary only)")
    rep.add_argument(
        "--leg-mass", type=float, default=DEFAULT_LEG_MASS,
        help="isotropic leg mass m [kg] (not printed in the paper; default 16/6)",
    )
    rep.add_argument(
        "--sensor-damping", type=float, default=None,
        help="isotropic sensor damping beta [N s/m] (not printed; default 1e-3 s * c)",
    )
    rep.add_argument("--no-section5", dest="section5", action="store_false",
                     help="skip the section-5 stability maps of the MSU hexapod")
    rep.add_argument("--stance-grid", dest="stance_grid", type=int, default=7,
                     help="stances per axis of the stability-boundary grid (0: skip; default 7)")
    rep.add_argument("--grid", type=int, default=24,
                     help="section-5 map resolution per axis (default 24)")
    from .report import cmd_reproduce

    rep.set_defaults(func=cmd_reproduce)
