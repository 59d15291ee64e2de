"""The report's section 5 (``walker reproduce``): Gorinevsky & Shneider's five claims about
the physical hexapod (hexapod.md §12) against what walker's stability maps of the MSU machine give, with
the parameters used and the sensitivity to the modelling choices of §6.6 (τ, the knee branch,
the length unit ℓ of (2.12), the elasticity model, the tripod).

The claims are phrased as regions of foot positions in the leg plane, in units of the shank
length l2; here each is evaluated on a grid over the workspace |l1 − l2| < s < l1 + l2
(:func:`walker.hexapod.workspace_grid`, maps by :func:`walker.hexapod.stability_map`):

* region claims (i), (ii): the set where the fast condition (2.7) (matrix form) holds — its
  bounding-box size in units of l2 (claimed < 0.3 l2), per elasticity model;
* threshold claims (iii), (iv): the smallest distance d from the joint-1 axis such that the
  condition holds at every grid point with d_axis > d and the other distances above the
  claim's margin — for the printed scalar (2.12), its matrix form, the exact per-eigenvector
  test, and the actual stability of the slow problem (2.10);
* (v): the fraction of the workspace where (2.12) holds for k ≤ 320.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .. import hexapod
from . import printed as P

SIX = (0, 1, 2, 3, 4, 5)

# The claims' row labels (also the keys of the maps claims() returns) and the gains of the
# printed range k ≤ 10³ that the threshold claims are evaluated at: walker's samples 40 and
# 160 and the printed bounds 320 (the experiment) and 10³.
CLAIM_I = f"(i) six legs, {P.CLAIM_FAST_K_SIX.text}"
CLAIM_II = f"(ii) tripod, {P.CLAIM_FAST_K_TRIPOD.text}"
CLAIM_III = f"(iii) six legs, k ≤ {P.CLAIM_SLOW_KMAX.value:g}"
CLAIM_IV_TRIPOD = f"(iv) tripod, k ≤ {P.CLAIM_SLOW_KMAX.value:g}"
CLAIM_IV_SIX = f"(iv) six legs, {P.CLAIM_EXPERIMENT_KMAX.text}"
CLAIM_V = f"(v) six legs, {P.CLAIM_EXPERIMENT_KMAX.text}"
SLOW_GAINS = (40.0, 160.0, P.CLAIM_EXPERIMENT_KMAX.value, P.CLAIM_SLOW_KMAX.value)


def region_size(mask: np.ndarray, reach: np.ndarray, depth: np.ndarray, l2: float) -> float:
    """Bounding-box size max(Δρ, Δh)/l2 of the points where mask is true (0 if empty)."""
    if not np.any(mask):
        return 0.0
    ii, jj = np.nonzero(mask)
    dr = reach[jj].max() - reach[jj].min()
    dh = depth[ii].max() - depth[ii].min()
    return float(max(dr, dh) / l2)


def axis_threshold(ok: np.ndarray, maps: "hexapod.StabilityMap", other: float) -> float:
    """The smallest d (units of l2) such that `ok` holds at every workspace point with
    d_axis > d and d_out, d_in > other: the largest d_axis among the failing points."""
    inside = (maps.workspace == 1) & (maps.d_out > other) & (maps.d_in > other)
    fail = inside & ~ok
    return float(maps.d_axis[fail].max()) if np.any(fail) else 0.0


@dataclass
class Claim:
    label: str
    printed: str
    computed: str
    verdict: str


def fast_region_maps(maps: Dict[str, object], label: str) -> Dict[str, "hexapod.StabilityMap"]:
    """The (2.7) maps of the region claim `label` (CLAIM_I or CLAIM_II) that :func:`claims`
    returned, keyed by elasticity model."""
    head = label.split(" ")[0] + "|"
    return {k.split("|")[1]: v for k, v in maps.items() if k.startswith(head)}


# what the claims below and the report's map figures read (not the exact test of (2.7), not
# λmin sym P_s)
MAP_OUTPUTS = ("stability_degree", "fast_degree", "slow_degree", "fast_rho", "slow_rho", "slow_rho_scalar",
               "slow_exact")


def _maps(machine, reach, depth, gains, stance, progress=None, length_unit=None):
    return hexapod.stability_map(machine, reach, depth, gains=list(gains), stance_legs=list(stance),
                                 length_unit=length_unit, outputs=MAP_OUTPUTS, progress=progress)


def claims(n: int = 24, progress: Optional[Callable[[str], None]] = None) -> Tuple[List[Claim], Dict[str, object]]:
    """Evaluate the five section-5 claims; returns the table rows and the maps computed
    (keyed by a short description) for plotting."""
    say = progress or (lambda s: None)
    base = hexapod.msu_hexapod()
    reach, depth = hexapod.workspace_grid(base, n, n)
    l2 = base.legs[0].l2
    tripod = tuple(base.tripod)
    variants = {
        "shank c_a = c_l": dict(sensor="shank", axial_ratio=1.0),
        "shank c_a = c_l/4": dict(sensor="shank", axial_ratio=0.25),
        "shank c_a = 4 c_l": dict(sensor="shank", axial_ratio=4.0),
        "joint compliance": dict(sensor="joints"),
    }
    out: Dict[str, object] = {"reach": reach, "depth": depth, "l2": l2}
    rows: List[Claim] = []

    def fast_region(stance, k, label, printed):
        parts = []
        sizes = []
        for name, kw in variants.items():
            say(f"section 5: (2.7) map, {label}, {name}, k = {k}")
            m = _maps(hexapod.msu_hexapod(**kw), reach, depth, [k], stance)
            out[f"{label.split(' ')[0]}|{name}"] = m
            holds = (m.fast_rho[0] > 1) & (m.workspace == 1)
            size = region_size(holds, reach, depth, l2)
            sizes.append(size)
            frac = holds.sum() / max(1, (m.workspace == 1).sum())
            parts.append(f"{name}: {size:.2f} l2 ({100 * frac:.1f} % of the workspace)")
        # τ sensitivity on the first variant
        m_tau = _maps(hexapod.msu_hexapod(tau=1e-3), reach, depth, [k], stance)
        tau_frac = ((m_tau.fast_rho[0] > 1) & (m_tau.workspace == 1)).sum() / max(1, (m_tau.workspace == 1).sum())
        m_down = _maps(hexapod.msu_hexapod(knee="down"), reach, depth, [k], stance)
        down = region_size((m_down.fast_rho[0] > 1) & (m_down.workspace == 1), reach, depth, l2)
        parts.append(f"τ = 1e-3 s: {100 * tau_frac:.1f} % of the workspace; knee down: {down:.2f} l2")
        if stance != SIX:
            other = tuple(sorted(set(SIX) - set(stance)))
            m_other = _maps(base, reach, depth, [k], other)
            o_frac = ((m_other.fast_rho[0] > 1) & (m_other.workspace == 1)).sum() / max(1, (m_other.workspace == 1).sum())
            parts.append(f"the other tripod {tuple(i + 1 for i in other)}: {100 * o_frac:.1f} % (its mirror image)")
        nonempty = [s for s in sizes if s > 0]
        region = P.CLAIM_FAST_REGION
        if not nonempty:
            verdict = "does not reproduce (no region for any elasticity model)"
        elif all(s < region.value for s in nonempty):
            verdict = f"reproduces (regions smaller than {region.text}, model dependent)"
        else:
            verdict = (f"qualitatively only: small model-dependent regions that vanish for τ = 1e-3 s, but "
                       f"{min(nonempty):.2f}–{max(nonempty):.2f} l2 across, not < {region.text}"
                       if tau_frac == 0 else f"does not reproduce (regions ≥ {region.text}, also for τ = 1e-3 s)")
        rows.append(Claim(label, printed, "; ".join(parts), verdict))

    fast_region(SIX, P.CLAIM_FAST_K_SIX.value, CLAIM_I,
                f"(2.7) holds only in a region smaller than {P.CLAIM_FAST_REGION.text}; shape depends on the "
                "elasticity model")
    fast_region(tripod, P.CLAIM_FAST_K_TRIPOD.value, CLAIM_II, f"the same situation at {P.CLAIM_FAST_K_TRIPOD.text}")

    gains = list(SLOW_GAINS)

    def slow_threshold(stance, kmax, axis, other_claim, label):
        ks = [k for k in gains if k <= kmax]
        other, claimed_axis = other_claim.value, axis.value
        printed = f"(2.12) holds if d_axis > {axis.text} and the other distances > {other_claim.text}"
        say(f"section 5: (2.12) map, {label}")
        m = _maps(base, reach, depth, gains, stance)
        out[label] = m
        idx = [gains.index(k) for k in ks]
        tests = {
            "printed scalar (2.12)": np.all([m.slow_rho_scalar[g] > 1 for g in idx], axis=0),
            "matrix (2.12)": np.all([m.slow_rho[g] > 1 for g in idx], axis=0),
            "exact test": np.all([m.slow_exact[g] == 1 for g in idx], axis=0),
            "slow problem (2.10) stable": np.all([m.slow_degree[g] > 0 for g in idx], axis=0),
            "full system stable": np.all([m.stability_degree[g] > 0 for g in idx], axis=0),
        }
        th = {name: axis_threshold(ok, m, other) for name, ok in tests.items()}
        alt = _maps(base, reach, depth, [max(ks)], stance, length_unit=base.legs[0].l0 + base.legs[0].l1 + l2)
        th_alt = axis_threshold(alt.slow_rho_scalar[0] > 1, alt, other)
        parts = [f"{name}: d_axis > {t:.2f} l2" for name, t in th.items()]
        parts.append(f"scalar (2.12) with ℓ = l0 + l1 + l2: d_axis > {th_alt:.2f} l2")
        verdict_scalar = "reproduces" if th["printed scalar (2.12)"] <= claimed_axis else "does not reproduce"
        t_slow = th["slow problem (2.10) stable"]
        verdict_slow = (f"is consistent with the {claimed_axis} l2 threshold (stable beyond {t_slow:.2f} l2)"
                        if t_slow <= claimed_axis else f"contradicts it (unstable up to {t_slow:.2f} l2)")
        rows.append(Claim(label, printed, "; ".join(parts),
                          f"printed scalar form: {verdict_scalar}; the actual slow stability {verdict_slow}"))
        return m, tests

    kmax, kexp = P.CLAIM_SLOW_KMAX.value, P.CLAIM_EXPERIMENT_KMAX.value
    m6, t6 = slow_threshold(SIX, kmax, P.CLAIM_SIX_AXIS, P.CLAIM_SIX_OTHER, CLAIM_III)
    slow_threshold(tripod, kmax, P.CLAIM_TRIPOD_AXIS, P.CLAIM_TRIPOD_OTHER, CLAIM_IV_TRIPOD)
    slow_threshold(SIX, kexp, P.CLAIM_TRIPOD_AXIS, P.CLAIM_TRIPOD_OTHER, CLAIM_IV_SIX)
    ws = m6.workspace == 1
    idx = [g for g, k in enumerate(gains) if k <= kexp]
    frac_scalar = np.all([m6.slow_rho_scalar[g] > 1 for g in idx], axis=0)[ws].mean()
    frac_slow = np.all([m6.slow_degree[g] > 0 for g in idx], axis=0)[ws].mean()
    rows.append(Claim(CLAIM_V, P.CLAIM_PRACTICALLY_ALL.text,
                      f"printed scalar (2.12) holds on {100 * frac_scalar:.1f} % of the workspace; "
                      f"the slow problem (2.10) is stable on {100 * frac_slow:.1f} %",
                      "reproduces" if frac_scalar > 0.9 else
                      ("does not reproduce for the printed condition; the slow problem is stable almost "
                       "everywhere" if frac_slow > 0.9 else "does not reproduce")))
    return rows, out


def report(n: int = 24, progress: Optional[Callable[[str], None]] = None) -> Tuple[str, Dict[str, object]]:
    """The section-5 claims as a Markdown table (and the maps for the figures)."""
    rows, maps = claims(n, progress)
    return table(rows, n), maps


def table(rows: List[Claim], n: int) -> str:
    """The Markdown table of claims computed by :func:`claims` on an n × n grid."""
    m = hexapod.msu_hexapod()
    lines = [
        "## Hexapod, section 5: the MSU machine's stability claims",
        "",
        f"Model: hexapod.md §6–§7 (τ = {m.sensor_tau:g} s as printed, knee up, tripod legs "
        f"{tuple(i + 1 for i in m.tripod)} (1-based), ℓ = l_d = {m.length_unit:.4g} m); grid {n} × {n} over the "
        f"workspace (reach × depth); distances in units of l2 = {m.legs[0].l2:g} m. Region sizes are bounding boxes of the "
        "grid points where the condition holds; thresholds are the largest distance from the joint-1 axis "
        "among the points where it fails.",
        "",
        "| claim | paper | walker computes | verdict |",
        "|---|---|---|---|",
    ]
    for r in rows:
        lines.append(f"| {r.label} | {r.printed} | {r.computed} | {r.verdict} |")
    return "\n".join(lines) + "\n"
