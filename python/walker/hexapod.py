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
import dataclasses as _dataclasses

import numpy as np

from ._core import InvalidArgumentError as _InvalidArgumentError
from ._core.hexapod import build_model as _build_model
from ._core.hexapod import frequency_response as _frequency_response
from ._core.hexapod import is_stable as _is_stable
from ._core.hexapod import stability_degree as _stability_degree
from ._core.hexapod import stability_map as _stability_map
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
    leg_stance,
    msu_hexapod,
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
    "FrequencyResponse",
    "coordinate_labels",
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


_BODY_LABELS = ("q_x", "q_y", "q_z", "q_roll", "q_pitch", "q_yaw")
_BODY_UNITS = ("m", "m", "m", "rad", "rad", "rad")


def coordinate_labels(model: "SmallMotionModel") -> tuple[tuple[str, ...], tuple[str, ...]]:
    """Names and units of the coordinates z = (q, y_1, ..., y_N) of `model`, a
    :class:`SmallMotionModel` (hexapod.md §1): the body's translation q_x, q_y, q_z [m] and small rotation q_roll, q_pitch,
    q_yaw [rad] about the body axes, then the foot deflections y_{i,x}, y_{i,y}, y_{i,z} [m] of
    legs i = 0 .. N-1 (labels ``y_0x`` ...). Returns ``(labels, units)``."""
    if not isinstance(model, SmallMotionModel):
        raise _InvalidArgumentError("coordinate_labels: argument 'model' must be a "
                                    f"walker.hexapod.SmallMotionModel, got {type(model).__name__}")
    n = model.num_legs
    labels = _BODY_LABELS + tuple(f"y_{i}{a}" for i in range(n) for a in "xyz")
    units = _BODY_UNITS + ("m",) * (3 * n)
    return labels, units


def _force_labels(n: int) -> tuple[str, ...]:
    return tuple(f"f_{i}{a}" for i in range(n) for a in "xyz")


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.array(a, copy=True)
    a.setflags(write=False)
    return a


@_dataclasses.dataclass(frozen=True, repr=False, eq=False)
class FrequencyResponse:
    """The frequency response H(iω) = (−ω²M + iωD + K(k))⁻¹ B of a :class:`SmallMotionModel`
    at gain k from the leg forces f = (f_0, ..., f_{N−1}) [N] to the coordinates
    z = (q, y_1, ..., y_N) (hexapod.md §5.6), laid out as python-control's frequency responses:

    - ``omega``: the angular frequencies ω [rad/s], shape (n_freq,);
    - ``response``: complex H, shape (outputs, inputs, n_freq) = (6 + 3N, 3N, n_freq)
      [m/N for translations and deflections, rad/N for rotations];
    - ``magnitude``, ``phase``: |H| and its angle [rad] (numpy.angle, in (−π, π]), same shape;
    - ``output_labels``/``output_units`` (:func:`coordinate_labels`), ``input_labels``
      (``f_0x``, ``f_0y``, ``f_0z``, ...; unit N); ``k``: the gain.

    ``fr.response[o, i, j]`` is output o per unit force i at ``omega[j]``; :meth:`to_control`
    gives python-control's ``FrequencyResponseData`` (needs ``pip install walker-dynamics[control]``).
    The arrays are read-only."""

    omega: np.ndarray
    response: np.ndarray
    k: float
    output_labels: tuple[str, ...]
    output_units: tuple[str, ...]
    input_labels: tuple[str, ...]

    @property
    def magnitude(self) -> np.ndarray:
        """|H(iω)|, shape (outputs, inputs, n_freq)."""
        return np.abs(self.response)

    @property
    def phase(self) -> np.ndarray:
        """arg H(iω) [rad] in (−π, π] (numpy.angle; numpy.unwrap along the last axis for a
        continuous phase), shape (outputs, inputs, n_freq)."""
        return np.angle(self.response)

    @property
    def frequency_hz(self) -> np.ndarray:
        """ω/2π [Hz]."""
        return self.omega / (2.0 * np.pi)

    def output_index(self, label: str) -> int:
        """Index of the output named `label` (e.g. ``"q_z"``, ``"y_2x"``)."""
        return _label_index(self.output_labels, label, "output")

    def input_index(self, label: str) -> int:
        """Index of the input named `label` (e.g. ``"f_0z"``)."""
        return _label_index(self.input_labels, label, "input")

    def to_control(self):
        """python-control's ``FrequencyResponseData`` with the same response, frequencies and
        signal names (needs the ``control`` package: ``pip install walker-dynamics[control]``)."""
        control = _import_extra("control", "control", "FrequencyResponse.to_control")
        return control.FrequencyResponseData(np.array(self.response), np.array(self.omega),
                                             inputs=list(self.input_labels),
                                             outputs=list(self.output_labels))

    def __repr__(self) -> str:
        n_out, n_in, n_f = self.response.shape
        span = (f"[{self.omega[0]:.6g}, {self.omega[-1]:.6g}] rad/s" if n_f else "[]")
        return (f"FrequencyResponse(k={self.k:.6g}, outputs={n_out}, inputs={n_in}, "
                f"omega={n_f} values in {span})")


def _label_index(labels: tuple[str, ...], label: str, what: str) -> int:
    try:
        return labels.index(label)
    except ValueError:
        raise _InvalidArgumentError(f"FrequencyResponse.{what}_index: no {what} named {label!r} "
                                    f"(the {what}s are {', '.join(labels)})") from None


def _import_extra(module: str, extra: str, where: str):
    import importlib
    try:
        return importlib.import_module(module)
    except ImportError as exc:
        raise ImportError(f"{where} needs the '{module}' package: "
                          f"pip install walker-dynamics[{extra}]") from exc


def frequency_response(model: "SmallMotionModel", k: float, omega) -> FrequencyResponse:
    """H(iω) = (−ω²M + iωD + K(k))⁻¹ on the leg-force inputs of the :class:`SmallMotionModel`
    `model` at gain k (hexapod.md §5.6) at the angular frequencies `omega` [rad/s] (a scalar or
    a 1-D array, ω >= 0). Returns a :class:`FrequencyResponse` (response shape
    (6 + 3N, 3N, len(omega))). Releases the GIL for the solves.

    Bad arguments raise :class:`walker.InvalidArgumentError`, naming the argument."""
    if not isinstance(model, SmallMotionModel):
        raise _InvalidArgumentError("frequency_response: argument 'model' must be a "
                                    f"walker.hexapod.SmallMotionModel, got {type(model).__name__}")
    try:
        kf = float(k)
    except (TypeError, ValueError):
        raise _InvalidArgumentError(f"frequency_response: argument 'k' must be a real number, "
                                    f"got {k!r}") from None
    try:
        w = np.asarray(omega, dtype=float)
    except (TypeError, ValueError):
        raise _InvalidArgumentError(f"frequency_response: argument 'omega' must be a real number "
                                    f"or a 1-D array of them, got {omega!r}") from None
    if w.ndim > 1:
        raise _InvalidArgumentError(f"frequency_response: argument 'omega' must be a scalar or "
                                    f"1-D, got shape {w.shape}")
    w = np.atleast_1d(w)
    H = _frequency_response(model, kf, w)              # (n_freq, n, 3N)
    labels, units = coordinate_labels(model)
    return FrequencyResponse(_readonly(w), _readonly(np.moveaxis(H, 0, -1)), kf, labels, units,
                             _force_labels(model.num_legs))


def _state_space(self: "SmallMotionModel", k: float):
    """The first-order form of (1.6) at gain k: x = (z, ż), input the leg forces f [N], output z:
    ẋ = A x + B f, z = C x + D f with A = [[0, E], [−M⁻¹K(k), −M⁻¹D]], B = [[0], [M⁻¹B_f]],
    C = [E, 0], D = 0 (M, D, K in the symmetric form of :meth:`matrices`, B_f =
    :meth:`input_matrix`). Returns ``(A, B, C, D)`` as numpy arrays of shapes (2n, 2n),
    (2n, 3N), (n, 2n), (n, 3N); C (iωE − A)⁻¹ B equals :func:`frequency_response`."""
    try:
        kf = float(k)
    except (TypeError, ValueError):
        raise _InvalidArgumentError(f"SmallMotionModel.state_space: argument 'k' must be a real "
                                    f"number, got {k!r}") from None
    if not math.isfinite(kf):
        raise _InvalidArgumentError(f"SmallMotionModel.state_space: argument 'k' must be finite, "
                                    f"got {kf!r}")
    M, D, K = self.matrices(kf, "symmetric")
    Bf = self.input_matrix("symmetric")
    n, m = Bf.shape
    Minv = np.linalg.solve(M, np.hstack([K, D, Bf]))  # M is SPD in the symmetric form
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -Minv[:, :n]
    A[n:, n:] = -Minv[:, n:2 * n]
    B = np.zeros((2 * n, m))
    B[n:, :] = Minv[:, 2 * n:]
    C = np.hstack([np.eye(n), np.zeros((n, n))])
    return A, B, C, np.zeros((n, m))


def _state_labels(model: "SmallMotionModel") -> tuple[str, ...]:
    labels, _ = coordinate_labels(model)
    return labels + tuple(f"d{l}" for l in labels)


def _to_control(self: "SmallMotionModel", k: float):
    """python-control's ``StateSpace`` of :meth:`state_space` at gain k, with named states
    (z then ż as ``d<label>``), inputs (``f_0x`` ...) and outputs (:func:`coordinate_labels`);
    needs ``pip install walker-dynamics[control]``."""
    control = _import_extra("control", "control", "SmallMotionModel.to_control")
    A, B, C, D = _state_space(self, k)
    labels, _ = coordinate_labels(self)
    return control.ss(A, B, C, D, states=list(_state_labels(self)),
                      inputs=list(_force_labels(self.num_legs)), outputs=list(labels))


def _to_scipy(self: "SmallMotionModel", k: float):
    """scipy.signal's ``StateSpace`` of :meth:`state_space` at gain k (continuous time)."""
    from scipy import signal
    return signal.StateSpace(*_state_space(self, k))


SmallMotionModel.state_space = _state_space
SmallMotionModel.to_control = _to_control
SmallMotionModel.to_scipy = _to_scipy


def _real_array(fn: str, name: str, value) -> np.ndarray:
    """`value` as a float array (a 0-d array for a scalar); strings, booleans, complex numbers and
    other objects raise InvalidArgumentError naming the argument."""
    try:
        a = np.asarray(value)
    except (TypeError, ValueError):
        a = None
    if a is None or a.dtype.kind not in "iuf":
        raise _InvalidArgumentError(f"{fn}: argument '{name}' must be a real number or an array of "
                                    f"real numbers, got {value!r}")
    return a.astype(float, copy=False)


def _model_arg(fn: str, model) -> None:
    if not isinstance(model, SmallMotionModel):
        raise _InvalidArgumentError(f"{fn}: argument 'model' must be a walker.hexapod.SmallMotionModel, "
                                    f"got {type(model).__name__}")


def _over_gains(fn: str, func, model, k, dtype):
    _model_arg(fn, model)
    a = _real_array(fn, "k", k)
    if a.ndim == 0:
        return func(model, float(a))
    out = np.empty(a.shape, dtype=dtype)
    for idx, v in np.ndenumerate(a):
        out[idx] = func(model, float(v))
    return out


def stability_degree(model: "SmallMotionModel", k):
    """The stability degree δ = −max Re z [1/s] over the roots of the :class:`SmallMotionModel`
    `model` (1.6) at gain `k`: a float for a scalar k, an array of k's shape for an array of
    gains (one eigenproblem per gain, the GIL released for each). Bad arguments raise
    :class:`walker.InvalidArgumentError` naming the argument."""
    return _over_gains("stability_degree", _stability_degree, model, k, float)


def is_stable(model: "SmallMotionModel", k):
    """True where every root of the :class:`SmallMotionModel` `model` (1.6) at gain `k` has
    Re z < 0 (stability degree > 0): a bool for a scalar k, a bool array of k's shape for an
    array of gains. Bad arguments raise :class:`walker.InvalidArgumentError` naming the
    argument."""
    return _over_gains("is_stable", _is_stable, model, k, bool)


def stability_map(machine: "PhysicalHexapod", reach, depth, *, gains=(40.0,), stance_legs=None,
                  threads: int = 0, length_unit=None, outputs=None, progress=None) -> "StabilityMap":
    """Stability map (§6.5) of `machine` over the grid `reach` × `depth` [m] (1-D axes) for each
    gain in `gains` (a scalar or a 1-D array): the full system's stability degree, the reduced
    fast/slow degrees, the Metelitsyn margins (2.7), (2.12) (matrix and scalar forms, and the
    exact per-eigenvector tests), λmin sym(A_q + k A_F), the distances to the singular sets.
    Runs in C++ threads with the GIL released; progress(done, total) is called from the calling
    thread (Ctrl-C cancels).

    stance_legs: 0-based legs on the ground (None: all); threads: worker threads (0: all cores);
    length_unit, outputs: as the C++ map (see :class:`StabilityMap`). Returns a
    :class:`StabilityMap`; bad arguments raise :class:`walker.InvalidArgumentError` naming the
    argument."""
    fn = "stability_map"
    if not isinstance(machine, PhysicalHexapod):
        raise _InvalidArgumentError(f"{fn}: argument 'machine' must be a walker.hexapod.PhysicalHexapod, "
                                    f"got {type(machine).__name__}")
    r = _real_array(fn, "reach", reach)
    h = _real_array(fn, "depth", depth)
    g = _real_array(fn, "gains", gains)
    return _stability_map(machine, np.atleast_1d(r), np.atleast_1d(h), gains=np.atleast_1d(g),
                          stance_legs=stance_legs, threads=threads, length_unit=length_unit,
                          outputs=outputs, progress=progress)


def build_model(machine: "PhysicalHexapod", reach: float, depth: float, stance_legs=None) -> dict:
    """The small-motion model (1.6) of `machine` with every leg at (`reach`, `depth`) [m] (§6.2;
    left/right mirror images) and the given `stance_legs` (0-based indices of the legs on the
    ground; None: all; swing legs rigid with the body): a dict with 'model'
    (:class:`SmallMotionModel`), 'A', 'stances' (per machine leg), 'd_axis', 'd_out', 'd_in'
    (minima). The matrices follow §6.3–§6.4. Bad arguments raise
    :class:`walker.InvalidArgumentError` naming the argument (unreachable or near-singular
    stances too, with the distance)."""
    fn = "build_model"
    if not isinstance(machine, PhysicalHexapod):
        raise _InvalidArgumentError(f"{fn}: argument 'machine' must be a walker.hexapod.PhysicalHexapod, "
                                    f"got {type(machine).__name__}")
    vals = []
    for name, v in (("reach", reach), ("depth", depth)):
        a = _real_array(fn, name, v)
        if a.ndim != 0:
            raise _InvalidArgumentError(f"{fn}: argument '{name}' must be a real number, got an array "
                                        f"of shape {a.shape}")
        vals.append(float(a))
    return _build_model(machine, vals[0], vals[1], stance_legs)


# StabilityMap.to_xarray: (name in StabilityMap, units, long name)
_MAP_VARIABLES = {
    "stability_degree": ("1/s", "stability degree δ = −max Re z of the full system (1.6) (> 0: stable)"),
    "fast_degree": ("1/s", "−max Re w of the fast problem (2.4)"),
    "slow_degree": ("1/s", "−max Re z of the slow problem (2.10) (finite roots)"),
    "fast_rho": ("1", "ρ of the fast Metelitsyn condition (2.7), matrix form (> 1: holds)"),
    "fast_rho_scalar": ("1", "ρ_scalar of (2.7) (> 1: holds)"),
    "slow_rho": ("1", "ρ of the slow Metelitsyn condition (2.12) with the length unit ℓ (> 1: holds)"),
    "slow_rho_scalar": ("1", "ρ_scalar of (2.12) (> 1: holds)"),
    "fast_exact": ("1", "1 where every eigenvector passes the exact per-eigenvector test of (2.7)"),
    "slow_exact": ("1", "1 where every eigenvector passes the exact per-eigenvector test of (2.12)"),
    "Ps_min_eig": ("kg", "λ_min sym(A_q + k A_F), rotations scaled by the length unit ℓ"),
}
_MAP_DISTANCES = {
    "d_axis": "distance of the foot to the joint-1 axis (minimum over legs)",
    "d_out": "l1 + l2 − s, distance to the stretched knee (minimum over legs)",
    "d_in": "s − |l1 − l2|, distance to the folded knee (minimum over legs)",
}


def _map_to_xarray(self: "StabilityMap"):
    """The map as an ``xarray.Dataset`` indexed like the call, ``[gain, reach, depth]``:
    coordinates ``gain`` (k, dimensionless), ``reach`` and ``depth`` [m] (hexapod.md §6.2);
    one variable per computed output (:attr:`outputs`: the stability degrees [1/s], the
    Metelitsyn ratios, the exact tests, λ_min) with ``units`` and ``long_name`` attributes,
    ``workspace`` (bool, [reach, depth]) and the distances ``d_axis``, ``d_out``, ``d_in`` in
    metres ([reach, depth]; the map's own arrays are in units of l2). NaN outside the workspace.
    Needs ``pip install walker-dynamics[xarray]``."""
    xr = _import_extra("xarray", "xarray", "StabilityMap.to_xarray")
    coords = {
        "gain": ("gain", np.asarray(self.gains, dtype=float), {"units": "1", "long_name": "force-feedback gain k"}),
        "reach": ("reach", np.asarray(self.reach, dtype=float), {"units": "m", "long_name": "foot reach ρ"}),
        "depth": ("depth", np.asarray(self.depth, dtype=float), {"units": "m", "long_name": "foot depth h"}),
    }
    data = {}
    for name in self.outputs:
        units, long_name = _MAP_VARIABLES[name]
        arr = np.asarray(getattr(self, name), dtype=float)          # (gains, depth, reach)
        data[name] = (("gain", "reach", "depth"), np.transpose(arr, (0, 2, 1)),
                      {"units": units, "long_name": long_name})
    data["workspace"] = (("reach", "depth"), np.asarray(self.workspace).astype(bool).T,
                         {"long_name": "stance built (inside the workspace)"})
    for name, long_name in _MAP_DISTANCES.items():
        metres = np.asarray(getattr(self, name), dtype=float).T * float(self.l2)
        data[name] = (("reach", "depth"), metres, {"units": "m", "long_name": long_name})
    return xr.Dataset(data, coords=coords,
                      attrs={"title": "walker stability map (hexapod.md §6.5)",
                             "length_unit_m": float(self.length_unit),
                             "failed_points": int(self.failed_points)})


StabilityMap.to_xarray = _map_to_xarray
