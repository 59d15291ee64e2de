"""The reproduction verdicts: every value the two papers print (biped.md §14, hexapod.md §12;
defined once in :mod:`walker.cli.printed`), the number walker computes for it, the equation it
comes from and a verdict.

Verdicts:
``reproduces``          the computed value equals the printed one (to the digits the
                        closed form has) or the printed qualitative statement holds;
``rounded``             the printed number is the computed one rounded (or a '~'/'≈' statement
                        of the same order, within a factor 1.5);
``does not reproduce``  neither; the ``why`` column says what the paper got wrong or what the
                        model lacks.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence

import numpy as np

from .. import biped, hexapod, poly
from . import printed as PR

REPRODUCES = "reproduces"
ROUNDED = "rounded"
DOES_NOT = "does not reproduce"
ORDER_FACTOR = 1.5  # a '~' statement holds when computed/printed is within this factor


@dataclass(frozen=True)
class Verdict:
    """One printed value of a paper beside walker's computation."""

    paper: str        # "biped" (Beletsky) or "hexapod" (Gorinevsky & Shneider)
    key: str          # a stable identifier (tests use it)
    quantity: str
    printed: str
    computed: str
    equation: str
    verdict: str      # REPRODUCES, ROUNDED or DOES_NOT
    why: str = ""


def rounds_to(computed: float, printed: float, decimals: int) -> bool:
    """True when `computed` rounded to `decimals` decimals is `printed`."""
    return abs(computed - printed) <= 0.5 * 10.0 ** (-decimals) * (1 + 1e-12)


def _order(computed: float, printed: float) -> bool:
    r = computed / printed
    return 1.0 / ORDER_FACTOR <= r <= ORDER_FACTOR


def _case(n0: float, n1: float) -> str:
    return f"n0 = n1 = {n0:g}" if n0 == n1 else f"n0 = {n0:g}, n1 = {n1:g}"


def _g(x: float, digits: int = 6) -> str:
    return f"{x:.{digits}g}"


# ------------------------------------------------------------------ biped (biped.md §14)

def biped_verdicts(n0: float = PR.BIPED_CASE["n0"], n1: float = PR.BIPED_CASE["n1"],
                   K0: float = PR.BIPED_CASE["K0"]) -> List[Verdict]:
    from scipy.integrate import quad

    out: List[Verdict] = []
    P = "biped"
    # (4.5): the parabola of the periodic momentum, closed form on τ ∈ [0, 2].
    t = np.linspace(0.0, 2.0, 200001)
    lx, ly = biped.delta_l(t)
    lx0, ly0 = biped.delta_l(np.array([0.0, 2.0]))
    (x0, y0), (x1, y1) = PR.PARABOLA_ENDS.value
    ends_err = max(abs(lx0[0] - x0), abs(lx0[1] - x1), abs(ly0[0] - y0), abs(ly0[1] - y1))
    out.append(Verdict(P, "parabola_ends", "ends of the Δl parabola (Fig. 2)", PR.PARABOLA_ENDS.text,
                       f"({lx0[0]:.15g}, {ly0[0]:.15g}) to ({lx0[1]:.15g}, {ly0[1]:.15g})", "(4.5)",
                       REPRODUCES if ends_err < 1e-14 else DOES_NOT))
    i = int(np.argmin(ly))
    x_min, y_min = PR.PARABOLA_MIN.value
    out.append(Verdict(P, "parabola_min", "minimum of Δl_y", PR.PARABOLA_MIN.text,
                       f"{ly[i]:.12g} at Δl_x = {lx[i]:.2g}", "(4.5)",
                       REPRODUCES if abs(ly[i] - y_min) < 1e-12 and abs(lx[i] - x_min) < 1e-4 else DOES_NOT))
    # zeros of Δl_y: where the sampled curve changes sign, refined linearly
    s = np.nonzero(np.diff(np.sign(ly)))[0]
    zeros = [lx[j] - ly[j] * (lx[j + 1] - lx[j]) / (ly[j + 1] - ly[j]) for j in s]
    zerr = max(abs(abs(z) - PR.PARABOLA_ZEROS.value) for z in zeros) if len(zeros) == 2 else math.inf
    out.append(Verdict(P, "parabola_zeros", "zeros of Δl_y", PR.PARABOLA_ZEROS.text,
                       ", ".join(f"{z:.8f}" for z in zeros), "(4.5)",
                       REPRODUCES if zerr < 1e-8 else DOES_NOT))

    gait = biped.find_periodic_gait(n0, n1, K0)
    tau = np.unique(np.concatenate([np.linspace(0.0, 2.0, 4001), [1 - 3 ** -0.5, 1 + 3 ** -0.5]]))
    ex = gait.sample(tau)
    th1, ps1 = biped.theta_first(tau, n0), biped.psi_first(tau, n1)
    th2 = biped.theta_second_correction(tau, n0, n1)
    ps2 = biped.psi_second_correction(tau, n0, n1)
    amax = lambda a: float(np.max(np.abs(a)))  # noqa: E731
    resummed = biped.ly0_first_resummed(n1)
    first = biped.ly0_first(n1)
    out.append(Verdict(
        P, "ly0", f"mean momentum l_y⁰ (n1 = {n1:g})", f"≈ {PR.LY0_RESUMMED.text} ≈ {PR.LY0_FIRST.text}",
        f"exact {_g(gait.ly0)}; −(2/315)n1²/(1 − n1²/15) = {_g(resummed)}; −(2/315)n1² = {_g(first)}",
        "(4.8), (4.10)", ROUNDED if _order(gait.ly0, resummed) else DOES_NOT,
        f"an approximation: the exact periodic solution differs by "
        f"{100 * abs(gait.ly0 / resummed - 1):.1f} % from the resummed formula"))
    out.append(Verdict(P, "psi0", "initial tilt ψ0 of the natural solution (θ0 = 0)", PR.PSI0.text,
                       f"{gait.psi0:.2e} (Newton residual {gait.residual:.1e})", "(4.8), §10",
                       REPRODUCES if abs(gait.psi0 - PR.PSI0.value) < 1e-10 else DOES_NOT))
    m = amax(ps1)
    out.append(Verdict(P, "max_psi1", "max|ψ1| (Fig. 4, first approximation)", PR.MAX_PSI1.text, _g(m, 15), "(4.10)",
                       REPRODUCES if abs(m - PR.MAX_PSI1.value) < 1e-12 else DOES_NOT))
    m = amax(th1)
    t1, d1 = PR.MAX_THETA1.value, PR.MAX_THETA1.decimals
    if rounds_to(m, t1, d1):
        v, why = ROUNDED, ""
    elif math.trunc(m * 10 ** d1) == round(t1 * 10 ** d1):
        v, why = ROUNDED, (f"truncated, not rounded: 1/(9√3) = {m:.6f} rounds to {round(m, d1):g} "
                           "(the paper prints √(1/3), biped.md §13.15)")
    else:
        v, why = DOES_NOT, ""
    out.append(Verdict(P, "max_theta1", "max|θ1| (Fig. 4)", PR.MAX_THETA1.text, f"{m:.6f} = 1/(9√3)", "(4.10)", v, why))
    m2 = amax(ps2)
    out.append(Verdict(P, "max_psi2", "max|ψ2| (second approximation)",
                       f"{PR.MAX_PSI2.text}, i.e. {PR.MAX_PSI2_SHARE.text} of max|ψ1|",
                       f"{m2:.6f} = 1/1728 ({100 * m2 / amax(ps1):.2f} %); exact max|ψ − ψ1| = "
                       f"{amax(ex.psi - ps1):.6f}", "(4.11)",
                       ROUNDED if _order(m2, PR.MAX_PSI2.value) else DOES_NOT, "a '~' statement of the right order"))
    mt2 = amax(th2)
    out.append(Verdict(P, "max_theta2", "max|θ2| (second approximation)",
                       f"{PR.MAX_THETA2.text}, i.e. {PR.MAX_THETA2_SHARE.text} of max|θ1|",
                       f"{mt2:.6f} ({100 * mt2 / amax(th1):.1f} %); exact max|θ − θ1| = {amax(ex.theta - th1):.6f}",
                       "(4.11)", ROUNDED if _order(mt2, PR.MAX_THETA2.value) else DOES_NOT,
                       f"somewhat larger than printed: about 6 %, not {PR.MAX_THETA2_SHARE.text}"))
    # The 1748 -> 1728 coefficient: psi2 = n0 ∫ Δl_y θ1 ψ1 dτ evaluated by quadrature at τ = 1.
    integrand = lambda s: float(biped.delta_l(np.array([s]))[1][0] * biped.theta_first(np.array([s]), n0)[0]  # noqa: E731
                                * biped.psi_first(np.array([s]), n1)[0])
    q, _ = quad(integrand, 0.0, 1.0, epsabs=1e-15, epsrel=1e-13)
    q *= n0
    coeff = 1.0 / abs(q) * n0 ** 2 * n1
    out.append(Verdict(P, "psi2_coefficient", "the coefficient of ψ2 = n0²n1/C · τ³(τ−2)³(3τ−4)(3τ−2)",
                       PR.PSI2_COEFFICIENT.text, f"C = {coeff:.10g} (n0 ∫₀¹ Δl_y θ1 ψ1 dτ by quadrature)", "(4.11)",
                       DOES_NOT if abs(coeff - PR.PSI2_COEFFICIENT.value) > 0.5 else REPRODUCES,
                       "a misprint: the integral gives 1728 = 12³ (biped.md §11, §13)"))
    df = biped.delta_phi_approx(n0, n1, K0)
    out.append(Verdict(P, "delta_phi", f"spin per step Δφ ({_case(n0, n1)}, K0 = {K0:g}, Fig. 5)", PR.DELTA_PHI.text,
                       f"exact periodic solution {gait.delta_phi:.6f}; formula (2/45)n0n1(1 − 2K0) = {df:.6f}",
                       "(4.7), (4.12)",
                       ROUNDED if rounds_to(gait.delta_phi, PR.DELTA_PHI.value, PR.DELTA_PHI.decimals) else DOES_NOT,
                       "the printed number is the exact solution's; the formula gives −2/15 = −0.1333"))
    out.append(Verdict(P, "delta_phi_formula", "Δφ formula", PR.DELTA_PHI_FORMULA.text,
                       f"{df:.6f} vs exact {gait.delta_phi:.6f} ({100 * abs(df / gait.delta_phi - 1):.1f} %)",
                       "(4.12)", ROUNDED if _order(df, gait.delta_phi) else DOES_NOT,
                       f"first order in n0 n1: the exact spin is {100 * (gait.delta_phi / df - 1):.1f} % larger in "
                       f"magnitude at {_case(n0, n1)}" if abs(df / gait.delta_phi - 1) < 0.05 else ""))
    return out


# ------------------------------------------------------------------ hexapod (hexapod.md §12)

def hexapod_verdicts(leg: "hexapod.IsotropicLeg", M: float,
                     stance_scan: Optional[Dict[str, object]] = None,
                     section5_claims: Optional[Sequence[object]] = None) -> List[Verdict]:
    """Section 4 (isotropic legs), the experiment, section 2 and section 5 (claims computed by
    walker.cli.section5, passed in as `section5_claims`)."""
    P = "hexapod"
    out: List[Verdict] = []
    k = PR.ESTIMATE_K.value   # the printed case
    est = hexapod.section4_estimates(leg, M, k)
    printed_gamma = hexapod.IsotropicLeg(m=leg.m, m0=leg.m0, c=leg.c, beta=leg.beta, beta0=leg.beta0,
                                         gamma=PR.SECTION4_GAMMA.value)
    e_bad = hexapod.section4_estimates(printed_gamma, M, k)
    fast, slow_hz, xi = PR.FAST_HZ, PR.SLOW_HZ, PR.XI
    out.append(Verdict(P, "gamma", "leg-contact stiffness γ (section 4)", PR.SECTION4_GAMMA.with_unit,
                       f"with {PR.times_ten(PR.SECTION4_GAMMA.value)} the slow frequency at k = {k:g} is "
                       f"{e_bad.slow_hz:.1f} Hz, not {slow_hz.with_unit}; "
                       f"with {PR.times_ten(leg.gamma)} ({PR.GAMMA_OVER_C.text}) it is {est.slow_hz:.3f} Hz",
                       "ν_slow = [γ/(m0 + kM)]^½/2π", DOES_NOT,
                       f"a misprint for {PR.times_ten(PR.SECTION4['gamma'])} N/m: the text says "
                       f"γ = {PR.GAMMA_OVER_C.text} (hexapod.md §11.14)"))
    out.append(Verdict(P, "fast_hz", f"fast frequency at k = {k:g}", fast.with_unit,
                       f"(kc/m0)^½/2π = {est.fast_hz:.4f} Hz", "§4, (3.6)",
                       ROUNDED if rounds_to(est.fast_hz, fast.value, fast.decimals) else DOES_NOT))
    out.append(Verdict(P, "slow_hz", f"slow frequency at k = {k:g}", slow_hz.with_unit,
                       f"[γ/(m0 + kM)]^½/2π = {est.slow_hz:.4f} Hz (γ = {PR.times_ten(leg.gamma)})", "§4, (3.5)",
                       ROUNDED if rounds_to(est.slow_hz, slow_hz.value, slow_hz.decimals) else DOES_NOT))
    out.append(Verdict(P, "xi", f"damping at k = {k:g}", f"ξ = β0[γ(m0 + kM)]^−½ {xi.text}",
                       f"ξ = {est.xi_paper:.4f} (= 2ζ; the damping ratio of (3.5) is ζ = {est.zeta_rigid:.4f})",
                       "§4", ROUNDED if xi.value / 3 <= est.xi_paper <= xi.value * 3 else DOES_NOT,
                       f"'{xi.text}' is an order of magnitude; ξ is twice the standard damping ratio (hexapod.md §11.14)"))
    ratio = est.fast_hz / est.slow_hz
    out.append(Verdict(P, "fast_slow_ratio", "fast vs slow frequency", PR.FAST_SLOW.text,
                       f"ratio {ratio:.2f}", "§4", REPRODUCES if 5 <= ratio <= 50 else DOES_NOT))
    # (3.6) stable for all k >= 0 (the isotropic claim of §5.3)
    p0, p1 = hexapod.isotropic_quartic_affine(leg, M)
    gs = poly.stable_gain_intervals(p0, p1, 0.0, 1e6)
    whole = len(gs.intervals) == 1 and gs.intervals[0].lower == 0.0 and gs.intervals[0].upper == 1e6
    out.append(Verdict(P, "isotropic_all_k", "isotropic legs: stability", PR.ISOTROPIC_STABLE.text,
                       "stable gain set on [0, 10⁶]: " + ", ".join(f"[{iv.lower:g}, {iv.upper:g}]" for iv in gs.intervals),
                       "(3.6), Hurwitz", REPRODUCES if whole else DOES_NOT))
    # Experiment: measured natural frequency ~1 Hz, ζ ~ 1; larger k lowers the HF amplitude.
    rts = poly.roots(hexapod.isotropic_quartic(leg, M, k))
    slow = min((z for z in rts if z.imag > 0), key=abs)
    f_slow, zeta = abs(slow) / (2 * math.pi), -slow.real / abs(slow)
    out.append(Verdict(P, "experiment_slow", "measured body natural frequency and damping",
                       f"{PR.EXPERIMENT_SLOW_HZ.text}, {PR.EXPERIMENT_ZETA.text}",
                       f"slow pair of (3.6) at k = {k:g}: {f_slow:.3f} Hz, ζ = {zeta:.3f}",
                       "(3.6)", ROUNDED if _order(f_slow, PR.EXPERIMENT_SLOW_HZ.value) and zeta > 0.3 else DOES_NOT,
                       "" if zeta > 1 / ORDER_FACTOR else
                       f"the frequency is of the printed order; ζ = {zeta:.2f} is 'strongly damped' only if ξ = 2ζ is meant"))
    amp = hf_amplitudes(leg, M)
    dec = all(a > b for a, b in zip(amp, amp[1:]))
    lo, hi, excess = hf_band(leg, M)
    out.append(Verdict(P, "experiment_hf", "high-frequency response amplitude vs k", PR.EXPERIMENT_HF.text,
                       f"peak |H| above 5 Hz for k = {_gains(PR.EXPERIMENT_GAINS.value)}: "
                       + ", ".join(f"{a:.3e}" for a in amp) + " m/N",
                       "(3.8), H(iω) of (1.6)", REPRODUCES if dec else DOES_NOT,
                       f"the peak falls with k; pointwise |H| falls with k from {lo:.3g} to {hi:.3g} Hz, and above "
                       f"that larger k is up to {100 * excess:.0f} % higher (the curves cross near the leg resonances)"))
    if stance_scan is not None:
        out.append(_self_excitation_verdict(stance_scan))
    # Section 2: instability possible only for fast motions (the slow problem (2.10) is stable).
    if stance_scan is not None and "slow_stable" in stance_scan:
        ok = stance_scan["slow_stable"]
        out.append(Verdict(P, "section2_slow", "where instability can occur", PR.SECTION2_FAST.text,
                           f"slow problem (2.10) of the MSU model stable at k = {_gains(PR.EXPERIMENT_GAINS.value)} in "
                           f"{ok[0]} of {ok[1]} stances", "(2.10)",
                           REPRODUCES if ok[0] == ok[1] else DOES_NOT))
    if stance_scan is not None and "slow_freqs" in stance_scan:
        f = stance_scan["slow_freqs"]
        out.append(Verdict(P, "six_slow_freqs", "section-5 model: the six slow frequencies",
                           PR.SIX_SLOW_RATIO.text,
                           f"{f.min():.3f} … {f.max():.3f} Hz at k = {k:g} (ratio {f.max() / f.min():.2f})", "(2.10)",
                           REPRODUCES if f.max() / f.min() < PR.SIX_SLOW_RATIO.value else DOES_NOT))
    for c in section5_claims or ():
        verdict = REPRODUCES if c.verdict.startswith("reproduces") else DOES_NOT
        out.append(Verdict(P, "section5_" + c.label.split(")")[0].strip("("), "section 5 claim " + c.label,
                           c.printed, c.computed, "(2.7), (2.12)", verdict, c.verdict))
    return out


def _gains(gains: Sequence[float]) -> str:
    return ", ".join(f"{k:g}" for k in gains)


def hf_amplitudes(leg: "hexapod.IsotropicLeg", M: float,
                  gains: Sequence[float] = PR.EXPERIMENT_GAINS.value) -> List[float]:
    """Peak |H| above 5 Hz of the isotropic six-leg model's vertical response to a vertical
    foot force (the experiment figure's 'high-frequency' part), one per gain."""
    from .reproduce import section4_model

    model = section4_model(leg, M).to_small_motion_model()
    w = 2 * math.pi * np.geomspace(5.0, 100.0, 400)
    return [float(np.max(np.abs(hexapod.frequency_response(model, k, w).response[2, 2]))) for k in gains]


def hf_band(leg: "hexapod.IsotropicLeg", M: float, gains: Sequence[float] = PR.EXPERIMENT_GAINS.value):
    """The band around 5 Hz where the vertical response |H| falls strictly with k, and the
    largest relative excess of a larger k's |H| over 80's at frequencies above it (to 100 Hz)."""
    from .reproduce import section4_model

    model = section4_model(leg, M).to_small_motion_model()
    f = np.geomspace(0.5, 100.0, 2000)
    a = np.array([np.abs(hexapod.frequency_response(model, k, 2 * math.pi * f).response[2, 2]) for k in gains])
    ok = np.all(np.diff(a, axis=0) < 0, axis=0)
    i0 = int(np.searchsorted(f, 5.0))
    lo = hi = i0
    while lo > 0 and ok[lo - 1]:
        lo -= 1
    while hi + 1 < len(f) and ok[hi + 1]:
        hi += 1
    above = slice(hi + 1, None)
    excess = float(np.max(a[1:, above] / a[0, above] - 1.0)) if hi + 1 < len(f) else 0.0
    return float(f[lo]), float(f[hi]), max(excess, 0.0)


def _self_excitation_verdict(scan: Dict[str, object]) -> Verdict:
    """The experiment's self-excited ~10 Hz leg oscillations at k ≈ 200 'for some configurations':
    the MSU model over the stance grid, with the printed τ = 0.6 s and with τ = 10⁻³ s."""
    per_tau = scan["crossings"]  # {tau: list of (k, f_hz) first destabilising crossings}
    K, F = PR.SELF_EXCITATION_K.value, PR.SELF_EXCITATION_HZ.value   # found: within a factor 2 of both
    parts, found = [], False
    for tau, cs in per_tau.items():
        if cs:
            ks = [k for k, _ in cs]
            fs = [f for _, f in cs]
            parts.append(f"τ = {tau:g} s: first loss of stability at k = {min(ks):.4g} … {max(ks):.4g}, "
                         f"{min(fs):.3g} … {max(fs):.3g} Hz in {len(cs)} of {scan['stances']} stances")
            found = found or any(K / 2 <= k <= 2 * K and F / 2 <= f <= 2 * F for k, f in cs)
        else:
            parts.append(f"τ = {tau:g} s: stable for all k ∈ [0, {scan['kmax']:g}] in all {scan['stances']} stances")
    return Verdict("hexapod", "experiment_self_excitation", "self-excited leg oscillations",
                   f"{PR.SELF_EXCITATION_HZ.text} at {PR.SELF_EXCITATION_K.text} for some configurations",
                   "; ".join(parts), "imaginary-axis crossings of (1.6)", ROUNDED if found else DOES_NOT,
                   f"a crossing near {PR.SELF_EXCITATION_K.text} at {F / 2:g}–{2 * F:g} Hz exists" if found else
                   f"with the printed τ = {PR.MSU_TAU.value:g} s the model never loses stability for k ≥ 0; with a "
                   "structural τ = 10⁻³ s (hexapod.md §11.14) some stances lose it, in the printed k range but at "
                   f"several times the measured ~{F:g} Hz (the model has no drive or sensor dynamics beyond §6)")


def stance_scan(n: int = 5, kmax: float = 1000.0, taus: Sequence[float] = (PR.MSU_TAU.value, 1e-3),
                progress=None) -> Dict[str, object]:
    """The MSU machine over an n × n stance grid: first destabilising crossing in [0, kmax] per τ,
    the slow problem's stability at the experiment's gains, and the six slow frequencies (k = 160)
    at the mid stance."""
    from .. import locus

    reaches = np.linspace(0.10, 0.24, n)
    depths = np.linspace(0.06, 0.22, n)
    out: Dict[str, object] = {"kmax": kmax, "crossings": {}}
    for tau in taus:
        m = hexapod.msu_hexapod(tau=tau)
        sb = locus.stance_boundaries(m, reaches, depths, 0.0, kmax, progress=progress)
        cs = []
        for row in sb.crossings:
            for cr in row:
                if cr:
                    first = min((c for c in cr if c["direction"] == "destabilising"), key=lambda c: c["p"], default=None)
                    if first is not None:
                        cs.append((first["p"], first["omega"] / (2 * math.pi)))
        out["crossings"][tau] = cs
        out["stances"] = int(sb.workspace.sum())
        if tau == PR.MSU_TAU.value:
            ok = total = 0
            for d in depths:
                for r in reaches:
                    try:
                        model = hexapod.build_model(m, r, d)["model"]
                    except ValueError:
                        continue
                    total += 1
                    ok += all(np.all(hexapod.slow_reduced(model, k).roots.real < 0) for k in PR.EXPERIMENT_GAINS.value)
            out["slow_stable"] = (ok, total)
            model = hexapod.build_model(m, 0.162, 0.1507)["model"]
            s = hexapod.slow_reduced(model, PR.ESTIMATE_K.value)
            out["slow_freqs"] = np.abs(s.roots[s.roots.imag > 0]) / (2 * math.pi)
    return out


def summary_markdown(verdicts: Sequence[Verdict]) -> str:
    """The verdict table, one row per printed value."""
    esc = lambda s: s.replace("|", "\\|")  # noqa: E731
    lines = ["| paper | quantity | printed | walker computes | equation | verdict | why |",
             "|---|---|---|---|---|---|---|"]
    for v in verdicts:
        lines.append(f"| {v.paper} | {esc(v.quantity)} | {esc(v.printed)} | {esc(v.computed)} | {esc(v.equation)} "
                     f"| **{v.verdict}** | {esc(v.why)} |")
    counts = {k: sum(v.verdict == k for v in verdicts) for k in (REPRODUCES, ROUNDED, DOES_NOT)}
    lines.append("")
    lines.append(f"{len(verdicts)} printed values: {counts[REPRODUCES]} reproduce, {counts[ROUNDED]} reproduce "
                 f"as rounded, {counts[DOES_NOT]} do not reproduce (each with the reason).")
    return "\n".join(lines) + "\n"
