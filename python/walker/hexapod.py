"""Small motions of a walking machine with force feedback (C++ ``walker::hexapod``).

Gorinevsky & Shneider; equations as corrected in ``hexapod.md``.

The generic model (hexapod.md §1–§3)
    :class:`Leg` (foot position ``r`` or an explicit 3×6 ``L``; 3×3 ``A``, ``A0``, ``B``,
    ``B0``, ``C``, ``G`` and the 3×6 ``A_star``) and :class:`SmallMotionModel` (body inertia
    ``A`` and ``N >= 3`` legs), validated once at construction — messages name the leg and
    the matrix. :meth:`SmallMotionModel.matrices` gives ``(M, D, K)`` at gain ``k`` in the
    symmetric or the paper form (the §3 tables), :meth:`SmallMotionModel.stiffness` the
    affine split ``K = K0 + k K1``.

Roots and stability
    :func:`characteristic_roots` (all ``6N + 12`` roots via
    :func:`walker.linalg.quadratic_eigen`, with :class:`ModePair` summaries, the stability
    degree ``-max Re z`` and stability), :func:`stability_degree`, :func:`is_stable`,
    :func:`mode_pairs`, :func:`dominant_roots`.

Stiff legs (§4)
    :func:`fast_reduced` (2.4)–(2.5), :func:`slow_reduced` (2.10), :func:`split_roots`, and
    the Metelitsyn sufficient conditions :func:`metelitsyn`, :func:`fast_metelitsyn` (2.7),
    :func:`slow_metelitsyn` (2.12).

Isotropic legs (§5)
    :class:`IsotropicModel` (six quartics (3.6) and the redistribution pair (5.1) instead of
    the full eigenproblem), the scalar helpers :func:`isotropic_quartic`,
    :func:`redistribution_quadratic`, :func:`rigid_leg_quadratic` (3.5),
    :func:`stability_degree_asymptote` (3.7), :func:`section4_estimates`, and the frequency
    responses :func:`frequency_response`, :func:`mode_response` (3.8),
    :func:`rigid_leg_amplitude` (3.10), :func:`mode_response_full` and
    :func:`modal_transfer_full` (the full model forced mode by mode, §5.6).

The physical machine (§6–§7)
    :func:`msu_hexapod` — the paper's section-5 machine (:class:`PhysicalHexapod`,
    :class:`PhysicalLeg`) with the §6.6 modelling choices as parameters (τ, knee branch,
    sensor model, tripod, elevation of link l0, length unit ℓ); :func:`leg_stance` (§6.2
    inverse kinematics, foot Jacobian, distances to the singular sets); :func:`build_model`
    (§6.3 kinetic-energy decomposition, §6.4 drives and sensor → :class:`SmallMotionModel`);
    a stance with a distance d to a singular set (reach 0, stretched or folded knee) is
    rejected when d < 1e-6 (l1 + l2) (``near-singular``; d = 0: ``singular stance``; d < 0:
    ``unreachable``), the message naming the leg, the stance and the distance;
    :func:`stability_map` — over a reach × depth grid and a list of k, in C++ threads: the
    stability degree of the full system, the reduced fast/slow degrees, the Metelitsyn margins
    (2.7), (2.12), the definiteness indicator, the workspace mask
    (:class:`StabilityMap`); :func:`workspace_grid` — reach and depth axes covering a leg's
    workspace, for the map. URDF robots through Pinocchio: :mod:`walker.urdf`.

At a gain exactly at an imaginary-axis crossing, :func:`is_stable` is the sign of the computed
stability degree (which is 0 there to rounding, so either answer may come);
:func:`walker.locus.stable_intervals` excludes the crossings (open ends).

Arrays are numpy arrays in and out; root order is walker.poly's (real part descending,
conjugate pairs adjacent, ``+imag`` first). Bad input raises
:class:`walker.InvalidArgumentError` (:class:`walker.DimensionError` for shapes), numerical
failure :class:`walker.NumericalError`. Analyses release the GIL; models are immutable, so
several Python threads may analyse the same model at once.
"""
import math
import operator

import numpy as np

from ._core import InvalidArgumentError as _InvalidArgumentError
from ._core.hexapod import (  # noqa: F401
    CharacteristicRoots,
    FastReduced,
    Forcing,
    IsotropicLeg,
    IsotropicModel,
    Leg,
    MetelitsynMargins,
    PhysicalHexapod,
    PhysicalLeg,
    StabilityMap,
    build_model,
    leg_stance,
    msu_hexapod,
    stability_map,
    ModePair,
    RootSplit,
    Section4Estimates,
    SlowReduced,
    SlowTransient,
    SmallMotionModel,
    Transient,
    characteristic_roots,
    dominant_roots,
    fast_metelitsyn,
    fast_reduced,
    frequency_response,
    is_stable,
    isotropic_quartic,
    isotropic_quartic_affine,
    metelitsyn,
    modal_transfer_full,
    mode_pairs,
    mode_response,
    mode_response_full,
    printed_quartic,
    redistribution_quadratic,
    rigid_leg_amplitude,
    rigid_leg_quadratic,
    section4_estimates,
    simulate,
    simulate_slow,
    slow_metelitsyn,
    slow_reduced,
    split_roots,
    stability_degree,
    stability_degree_asymptote,
)

__all__ = [
    "IsotropicLeg",
    "Section4Estimates",
    "isotropic_quartic",
    "isotropic_quartic_affine",
    "printed_quartic",
    "redistribution_quadratic",
    "rigid_leg_quadratic",
    "section4_estimates",
    "stability_degree_asymptote",
    "Leg",
    "SmallMotionModel",
    "ModePair",
    "CharacteristicRoots",
    "characteristic_roots",
    "stability_degree",
    "is_stable",
    "mode_pairs",
    "dominant_roots",
    "FastReduced",
    "SlowReduced",
    "RootSplit",
    "fast_reduced",
    "slow_reduced",
    "split_roots",
    "MetelitsynMargins",
    "metelitsyn",
    "fast_metelitsyn",
    "slow_metelitsyn",
    "IsotropicModel",
    "frequency_response",
    "mode_response",
    "rigid_leg_amplitude",
    "modal_transfer_full",
    "mode_response_full",
    "Forcing",
    "Transient",
    "SlowTransient",
    "simulate",
    "simulate_slow",
    "PhysicalLeg",
    "PhysicalHexapod",
    "msu_hexapod",
    "leg_stance",
    "build_model",
    "StabilityMap",
    "stability_map",
    "workspace_grid",
]

_MAX_GRID = 1_000_000  # points per axis of workspace_grid


def workspace_grid(machine: "PhysicalHexapod", n_reach: int = 24, n_depth: int = 24,
                   margin: float = 0.01) -> "tuple[np.ndarray, np.ndarray]":
    """Reach ρ and depth h axes [m] covering the workspace of the first leg of `machine`
    (hexapod.md §6.2), for :func:`stability_map`: `n_reach` values of ρ from `margin`·l2 to
    l0 + l1 + l2 and `n_depth` values of h from `margin`·l2 to l1 + l2 (foot below the
    suspension point), both equally spaced (numpy.linspace). Returns ``(reach, depth)``, two
    1-D float arrays; the grid's corners may lie outside the workspace (the map masks them).

    Bad arguments raise :class:`walker.InvalidArgumentError`: `machine` not a
    :class:`PhysicalHexapod`, a count that is not an integer in 1 .. 10⁶, `margin` not a real
    number in [0, 1)."""
    def bad(argument: str, reason: str) -> _InvalidArgumentError:
        return _InvalidArgumentError(f"workspace_grid: argument '{argument}': {reason}")

    if not isinstance(machine, PhysicalHexapod):
        raise bad("machine", f"must be a walker.hexapod.PhysicalHexapod, got {type(machine).__name__}")
    counts = []
    for name, n in (("n_reach", n_reach), ("n_depth", n_depth)):
        try:
            if isinstance(n, bool):
                raise TypeError
            n = operator.index(n)
        except TypeError:
            raise bad(name, f"must be an integer, got {n!r}") from None
        if not 1 <= n <= _MAX_GRID:
            raise bad(name, f"must be in 1 .. {_MAX_GRID}, got {n}")
        counts.append(n)
    try:
        a = np.asarray(margin)
    except (TypeError, ValueError):
        a = None
    if a is None or a.ndim != 0 or a.dtype.kind not in "iuf":
        raise bad("margin", f"must be a real number, got {margin!r}")
    m = float(a)
    if not (math.isfinite(m) and 0.0 <= m < 1.0):
        raise bad("margin", f"must be in [0, 1) (a fraction of l2), got {m!r}")
    leg = machine.legs[0]
    l0, l1, l2 = leg.l0, leg.l1, leg.l2
    reach = np.linspace(m * l2, l0 + l1 + l2, counts[0])
    depth = np.linspace(m * l2, l1 + l2, counts[1])
    return reach, depth
