"""The values the two papers print, each defined once with where it is printed.

``walker reproduce`` (:mod:`walker.cli.reproduce`, :mod:`walker.cli.report`), the verdicts
(:mod:`walker.cli.verdicts`) and the section-5 claims (:mod:`walker.cli.section5`) read every
printed number from here. Each is a :class:`Printed`: the value, the text as the paper writes
it (its notation: ``≈``, ``~``, the minus sign ``−``) and its source: the paper's equation,
figure or section, and the section of the theory page that lists it (``biped.md §14``,
``hexapod.md §8``, ``§12``; misprints ``biped.md §13``, ``hexapod.md §11``).

* ``biped``: Beletsky, *Dynamics of biped walking*: Fig. 2's momentum parabola (4.5), the
  comfortable gait of Figs. 4, 5 (n0 = n1 = 1, K0 = 2), the extrema of the first and second
  approximations (4.10), (4.11), l_y⁰, ψ0 and the spin per step Δφ (4.12).
* ``hexapod``: Gorinevsky & Shneider, *small motions of a walking machine with force
  feedback*: the section-4 data and estimates, the experiment, section 2, the section-5
  machine's printed parameters and the five section-5 claims.

Not here, because the papers do not print them: walker's assumptions (the isotropic leg's mass
share and sensor damping, the mid-workspace stance, the structural τ = 10⁻³ s of the
sensitivity runs), the grids and ranges of the computations and the verdict rules.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Optional

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


@dataclass(frozen=True)
class Printed:
    """One value as a paper prints it."""

    value: Any                      # the number (a tuple for several; None for a formula or a statement)
    text: str                       # as printed, without the unit
    source: str                     # where the paper prints it (and the theory-page section listing it)
    unit: str = ""
    decimals: Optional[int] = None  # decimals printed (for the rounding verdicts)

    @property
    def with_unit(self) -> str:
        """The text with its unit (``≈ 14 Hz``)."""
        return f"{self.text} {self.unit}" if self.unit else self.text

    @property
    def half_unit(self) -> float:
        """Half a unit of the printed last digit: the rounding tolerance."""
        return 0.5 * 10.0 ** (-self.decimals)


def e_notation(x: float) -> str:
    """``1.5e5`` for 150000.0 (the shortest mantissa)."""
    mantissa, exponent = f"{x:e}".split("e")
    return f"{mantissa.rstrip('0').rstrip('.')}e{int(exponent)}"


def times_ten(x: float) -> str:
    """``1.5·10⁵`` for 150000.0 (the papers' notation)."""
    mantissa, exponent = e_notation(x).split("e")
    return f"{mantissa}·10{exponent.translate(_SUPERSCRIPT)}"


# ============================================================ biped (biped.md §14)

BIPED_N0 = Printed(1.0, "n0 = 1", "Figs. 4, 5 (biped.md §14)")
BIPED_N1 = Printed(1.0, "n1 = 1", "Figs. 4, 5; Fig. 6 at n1 = 1 (biped.md §14)")
BIPED_K0 = Printed(2.0, "K0 = 2", "Fig. 5's Δφ (not stated for the curves; presumably 2, biped.md §14)")
#: the comfortable gait of Figs. 4, 5
BIPED_CASE = dict(n0=BIPED_N0.value, n1=BIPED_N1.value, K0=BIPED_K0.value)

PARABOLA_ENDS = Printed(((-1.0, 1.0 / 3.0), (1.0, 1.0 / 3.0)), "(−1, 1/3) to (1, 1/3)",
                        "(4.5), Fig. 2: (Δl_x, Δl_y) at τ = 0 and τ = 2 (biped.md §14)")
PARABOLA_MIN = Printed((0.0, -1.0 / 6.0), "−1/6 at Δl_x = 0",
                       "(4.5), Fig. 2: (Δl_x, Δl_y) of the minimum (biped.md §14)")
PARABOLA_ZEROS = Printed(1.0 / math.sqrt(3.0), "Δl_x = ±1/√3 (±0.57735)",
                         "(4.5), Fig. 2: |Δl_x| where Δl_y = 0 (biped.md §14)")
LY0_FIRST = Printed(None, "−(2/315) n1²", "(4.10): the mean momentum l_y⁰, first approximation (biped.md §14)")
LY0_RESUMMED = Printed(None, "−(2/315) n1² / (1 − n1²/15)", "(4.8), (4.10): l_y⁰ (biped.md §14)")
PSI0 = Printed(0.0, "ψ0 = 0", "(4.8): the initial tilt of the natural solution for θ0 = 0 (biped.md §14)")
MAX_PSI1 = Printed(0.5, "0.5", "Fig. 4: max|ψ| of the first approximation (4.10) (biped.md §14)", decimals=1)
MAX_THETA1 = Printed(0.0641, "≈ 0.0641", "Fig. 4: max|θ| of the first approximation (4.10) "
                     "(the paper prints √(1/3), biped.md §13.15)", decimals=4)
MAX_PSI2 = Printed(0.0005, "~ 0.0005", "Fig. 4 text: max|ψ2| of the second approximation (4.11) (biped.md §14)")
MAX_PSI2_SHARE = Printed(0.1, "~ 0.1 %", "Fig. 4 text: max|ψ2| in per cent of max|ψ1| (biped.md §14)")
MAX_THETA2 = Printed(0.003, "~ 0.003", "Fig. 4 text: max|θ2| of the second approximation (4.11) (biped.md §14)")
MAX_THETA2_SHARE = Printed(5.0, "5 %", "Fig. 4 text: max|θ2| in per cent of max|θ1| (biped.md §14)")
PSI2_COEFFICIENT = Printed(1748.0, "C = 1748", "(4.11): ψ2 = n0²n1/C · τ³(τ−2)³(3τ−4)(3τ−2); a misprint "
                           "for 1728 (biped.md §13)")
DELTA_PHI = Printed(-0.136, "−0.136",
                    "after (4.13), Fig. 5: the spin per step at n0 = n1 = 1, K0 = 2 (biped.md §13, §14)", decimals=3)
DELTA_PHI_FORMULA = Printed(None, "Δφ = (2/45) n0 n1 (1 − 2K0)", "(4.12) (biped.md §14)")

# ============================================================ hexapod (hexapod.md §8, §12)

# section 4: the isotropic estimates
SECTION4_C = Printed(5e4, "c ≈ 5·10⁴", "section 4 (hexapod.md §8)", unit="N/m")
SECTION4_M0 = Printed(1e3, "m0 ~ 10³", "section 4 (hexapod.md §8)", unit="kg")
SECTION4_BETA0 = Printed(3e4, "β0 ≈ 3·10⁴", "section 4 (hexapod.md §8)", unit="N·s/m")
SECTION4_GAMMA = Printed(1.5e8, "γ ≈ 1.5·10⁸", "section 4, as printed: a misprint for 1.5·10⁵ (hexapod.md §11.14)",
                         unit="N/m")
GAMMA_OVER_C = Printed(3.0, "3c", "section 4 text: the contact stiffness γ is three times c (hexapod.md §11.14)")
SECTION4_M = Printed(10.0, "M ~ 10", "section 4: the reduced mass with fixed feet (hexapod.md §8)", unit="kg")
SECTION4_LEGS_MASS = Printed(16.0, "legs 16", "section 4: the mass of the six legs (hexapod.md §8)", unit="kg")
EXPERIMENT_GAINS = Printed((80.0, 160.0, 320.0), "k ≈ 80, 160, 320", "section 4 and the experiment (hexapod.md §8)")
ESTIMATE_K = Printed(160.0, "k = 160", "section 4: the gain of the printed estimates (hexapod.md §12)")
FAST_HZ = Printed(14.0, "≈ 14", "section 4 at k = 160: ν = (kc/m0)^½/2π (hexapod.md §12)", unit="Hz", decimals=0)
SLOW_HZ = Printed(1.2, "≈ 1.2", "section 4 at k = 160: ν = [γ/(m0 + kM)]^½/2π (hexapod.md §12)", unit="Hz",
                  decimals=1)
XI = Printed(1.0, "~ 1", "section 4 at k = 160: ξ = β0[γ(m0 + kM)]^−½ (= 2ζ, hexapod.md §11.14)")
FAST_SLOW = Printed(None, "differ by an order of magnitude", "section 4: the fast and slow frequencies (hexapod.md §12)")
ISOTROPIC_STABLE = Printed(None, "stable for every k ≥ 0", "section 4: isotropic legs, (3.6) (hexapod.md §5.3)")
SIX_SLOW_RATIO = Printed(2.0, "differ by less than a factor of two",
                         "section 4: the six slow frequencies of the section-5 model (hexapod.md §12)")
# the experiment
SELF_EXCITATION_HZ = Printed(10.0, "about 10 Hz", "the experiment: self-excited leg oscillations (hexapod.md §12)")
SELF_EXCITATION_K = Printed(200.0, "k ≈ 200", "the experiment: the gain of the self-excitation, for some "
                            "configurations (hexapod.md §12)")
EXPERIMENT_SLOW_HZ = Printed(1.0, "about 1 Hz", "the experiment: the measured natural frequency (hexapod.md §12)")
EXPERIMENT_ZETA = Printed(1.0, "ζ ~ 1", "the experiment: the measured damping (hexapod.md §12)")
EXPERIMENT_HF = Printed(None, "larger k lowers it",
                        "the experiment: the high-frequency response amplitude (hexapod.md §12)")
# section 2
SECTION2_FAST = Printed(None, "only in the fast motions", "section 2: where instability is possible with the "
                        "gains used (hexapod.md §12)")
# section 5: the machine (hexapod.md §7)
MSU_TAU = Printed(0.6, "B_i = 0.6 s · C_i", "section 5 parameters: the sensor damping time τ (hexapod.md §7; "
                  "implausible as structural damping, §11.14)", unit="s")
MSU_BODY_A = Printed(0.7, "a = 0.7", "section 5 parameters: the body's suspension-point spacing along x "
                     "(hexapod.md §7)", unit="m")
MSU_BODY_B = Printed(0.21, "b = 0.21", "section 5 parameters: the body width (hexapod.md §7)", unit="m")
# section 5: the claims (hexapod.md §12), distances in units of the shank length l2
CLAIM_FAST_K_SIX = Printed(40.0, "k = 40", "section 5, claim (i): six-leg stance (hexapod.md §12)")
CLAIM_FAST_REGION = Printed(0.3, "0.3 l2", "section 5, claim (i): (2.7) holds only in a region of size less "
                            "than 0.3 l2, its shape depending on the elasticity model (hexapod.md §12)")
CLAIM_FAST_K_TRIPOD = Printed(240.0, "k = 240", "section 5, claim (ii): the tripod, the same situation (hexapod.md §12)")
CLAIM_SLOW_KMAX = Printed(1000.0, "k ≤ 10³", "section 5, claims (iii), (iv): the gain range (hexapod.md §12)")
CLAIM_SIX_AXIS = Printed(0.35, "0.35 l2", "section 5, claim (iii): six legs, (2.12) holds beyond this distance "
                         "from the joint-1 axis (hexapod.md §12)")
CLAIM_SIX_OTHER = Printed(0.03, "0.03 l2", "section 5, claim (iii): and beyond this from the other workspace "
                          "boundaries (hexapod.md §12)")
CLAIM_TRIPOD_AXIS = Printed(0.06, "0.06 l2", "section 5, claim (iv): tripod with k ≤ 10³, six legs with "
                            "k ≤ 320: the distance from the joint-1 axis (hexapod.md §12)")
CLAIM_TRIPOD_OTHER = Printed(0.02, "0.02 l2",
                             "section 5, claim (iv): the distance from the other boundaries (hexapod.md §12)")
CLAIM_EXPERIMENT_KMAX = Printed(320.0, "k ≤ 320", "section 5, claims (iv), (v): the experimental gains (hexapod.md §12)")
CLAIM_PRACTICALLY_ALL = Printed(None, "(2.12) holds for practically all configurations",
                                "section 5, claim (v): for the experimental k ≤ 320 (hexapod.md §12)")

#: The section-4 data as walker uses them: the printed c, m0, β0, M and γ = 3c (the printed
#: 1.5·10⁸ is a misprint, hexapod.md §11.14).
SECTION4 = dict(c=SECTION4_C.value, m0=SECTION4_M0.value, beta0=SECTION4_BETA0.value,
                gamma=GAMMA_OVER_C.value * SECTION4_C.value, M=SECTION4_M.value)
