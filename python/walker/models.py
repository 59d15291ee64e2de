"""Model files: walking machines described in TOML (schema: ``docs/guides/model-files.md``).

A model file is a TOML document whose top-level ``kind`` selects one of three schemas:

``kind = "physical_hexapod"``
    The physical machine of ``hexapod.md`` §6–§7: ``[body]`` (mass, centre of mass, central
    inertia), ``[leg_defaults]`` (link lengths and masses shared by every leg) and one
    ``[[legs]]`` table per leg (suspension point, side, per-leg overrides), ``[drives]`` (gear
    ratios, rotor inertia, servo stiffness γ0, motor damping b0; §6.4), ``[sensors]`` (the force
    sensor: model ``"shank"`` with c_a, c_l or ``"joints"`` with κ, and τ of B_i = τ C_i; §6.4),
    ``[stance]`` (reach ρ and depth h of §6.2, the stance legs, the knee branch, the tripod,
    the length unit ℓ of (2.12)). Loads into :class:`HexapodFile`
    (a :class:`walker.hexapod.PhysicalHexapod` plus the stance).
``kind = "matrix"``
    The generic small-motion model (1.6) (``hexapod.md`` §1–§3): ``[body] A`` (6×6, symmetric
    positive definite) and N >= 3 ``[[legs]]`` with the foot position ``r`` (or an explicit
    3×6 ``L``) and the 3×3 matrices ``A``, ``A0``, ``B``, ``B0``, ``C``, ``G`` and the 3×6
    ``A_star``, shared ones in ``[leg_defaults]``. Loads into :class:`MatrixFile`.
``kind = "biped"``
    Beletsky's balancer on the comfortable gait (``biped.md`` §1, §5, §6, §8): ``[body]``
    (mass M, g, inertia tensor about O, ρ), ``[trajectory]`` (V, T, z0, x0 of (4.1)),
    ``[track]`` (y0, Δ0 of (4.2)/(4.4), double support), ``[legs]`` (link lengths, knee),
    ``[contact]`` (friction coefficient K of (2.1), push condition (2.2), normal),
    ``[gait]`` (θ0 of the natural periodic solution). Loads into :class:`BipedFile`.

:func:`load` reads a file (or a built-in name from :data:`BUILTIN`: ``"msu"``,
``"msu-tripod"``, ``"beletsky"``), :func:`loads` a string, :func:`dumps` writes a loaded
model back as TOML (``loads(dumps(m))`` gives the same model). Every problem raises
:class:`ModelFileError` (a :class:`walker.InvalidArgumentError`, hence a :class:`ValueError`)
whose message reads ``FILE: KEY: REASON`` with the dotted key path (``legs[2].l1``,
``sensors.tau``): a missing or unknown key, a wrong type (a bool is not a number), a
non-finite number, a wrong matrix shape, a matrix that must be symmetric positive definite
and is not, an unreachable stance, TOML syntax errors (with tomllib's line and column), and
the library's own validation errors, re-raised naming the key they came from.
"""
from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import InvalidArgumentError, NumericalError, biped, hexapod

if sys.version_info >= (3, 11):
    import tomllib as _toml
else:  # pragma: no cover - Python < 3.11
    import tomli as _toml

__all__ = [
    "ModelFileError",
    "HexapodFile",
    "MatrixFile",
    "BipedFile",
    "BUILTIN",
    "load",
    "loads",
    "dumps",
]

BUILTIN: Dict[str, str] = {
    "msu": "the MSU hexapod of the paper's section 5 (hexapod.md §7 table, "
           "walker.hexapod.msu_hexapod()), six legs standing at reach 0.162 m, depth 0.15 m",
    "msu-tripod": "the MSU hexapod on the tripod of legs 0, 3, 4 (1-based 1, 4, 5; hexapod.md §6.4), "
                  "same stance",
    "beletsky": "Beletsky's balancer on the comfortable gait with n0 = n1 = 1, K0 = 2 "
                "(biped.md §14, Figs. 4, 5): M = 70 kg, V = 1.2 m/s, T = 1.2 s",
}

KINDS = ("physical_hexapod", "matrix", "biped")


class ModelFileError(InvalidArgumentError):
    """A model file is invalid. ``str(e) == f"{file}: {key}: {reason}"``.

    Attributes: ``file`` (the path or source name, or None), ``key`` (the dotted key path,
    e.g. ``"legs[2].l1"``, ``"sensors.tau"``; ``""`` for the whole document) and ``reason``.
    """

    def __init__(self, file: Optional[str], key: str, reason: str) -> None:
        super().__init__(f"{file}: {key}: {reason}")
        self.file = file
        self.key = key
        self.reason = reason

    def __reduce__(self):  # picklable with its attributes
        return (type(self), (self.file, self.key, self.reason))


# ------------------------------------------------------------------ validated reading

_MISSING = object()


class _Table:
    """One TOML table being read: typed getters that name the key path; :meth:`expect`
    rejects unknown keys."""

    def __init__(self, file: str, path: str, data: Any) -> None:
        self.file, self.path = file, path
        if not isinstance(data, dict):
            raise ModelFileError(file, path or "(document)", f"must be a table, got {_type_name(data)}")
        self.data = data
        self.used: set = set()

    def key(self, name: str) -> str:
        # a key that is not a bare TOML key ("" or "a b") is written quoted, as in the file
        part = name if re.fullmatch(r"[A-Za-z0-9_-]+", name) else _fmt(name)
        return f"{self.path}.{part}" if self.path else part

    def error(self, name: str, reason: str) -> ModelFileError:
        return ModelFileError(self.file, self.key(name), reason)

    def has(self, name: str) -> bool:
        return name in self.data

    def raw(self, name: str, default: Any = _MISSING) -> Any:
        if name not in self.data:
            if default is _MISSING:
                raise self.error(name, "missing key")
            return default
        self.used.add(name)
        return self.data[name]

    def table(self, name: str, required: bool = True) -> Optional["_Table"]:
        v = self.raw(name, _MISSING if required else None)
        if v is None:
            return None
        if not isinstance(v, dict):
            raise self.error(name, f"must be a table, got {_type_name(v)}")
        return _Table(self.file, self.key(name), v)

    def tables(self, name: str) -> List["_Table"]:
        v = self.raw(name)
        if not isinstance(v, list) or not all(isinstance(x, dict) for x in v):
            raise self.error(name, f"must be an array of tables ([[{name}]]), got {_type_name(v)}")
        return [_Table(self.file, f"{self.key(name)}[{i}]", x) for i, x in enumerate(v)]

    def number(self, name: str, default: Any = _MISSING, *, positive: bool = False,
               nonnegative: bool = False) -> float:
        v = self.raw(name, default)
        if v is default and default is not _MISSING:
            return v
        return _number(v, self.file, self.key(name), positive=positive, nonnegative=nonnegative)

    def integer(self, name: str, default: Any = _MISSING, *, minimum: Optional[int] = None) -> int:
        v = self.raw(name, default)
        if v is default and default is not _MISSING:
            return v
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.error(name, f"must be an integer, got {_type_name(v)}")
        if minimum is not None and v < minimum:
            raise self.error(name, f"must be at least {minimum}, got {v}")
        return v

    def string(self, name: str, default: Any = _MISSING, *, choices: Optional[Sequence[str]] = None) -> str:
        v = self.raw(name, default)
        if v is default and default is not _MISSING:
            return v
        if not isinstance(v, str):
            raise self.error(name, f"must be a string, got {_type_name(v)}")
        if choices is not None and v not in choices:
            raise self.error(name, f"must be one of {', '.join(repr(c) for c in choices)}, got {v!r}")
        return v

    def boolean(self, name: str, default: Any = _MISSING) -> bool:
        v = self.raw(name, default)
        if not isinstance(v, bool):
            raise self.error(name, f"must be true or false, got {_type_name(v)}")
        return v

    def vector(self, name: str, n: int, default: Any = _MISSING, **kw) -> np.ndarray:
        v = self.raw(name, default)
        if v is default and default is not _MISSING:
            return np.asarray(v, dtype=float)
        return _vector(v, n, self.file, self.key(name), **kw)

    def matrix(self, name: str, rows: int, cols: int, default: Any = _MISSING, *,
               definite: Optional[str] = None) -> np.ndarray:
        v = self.raw(name, default)
        if v is default and default is not _MISSING:
            return np.asarray(v, dtype=float)
        return _matrix(v, rows, cols, self.file, self.key(name), definite=definite)

    def leg_indices(self, name: str, n_legs: int, default: Any = _MISSING, *, minimum: int = 0) -> Any:
        v = self.raw(name, default)
        if v is default and default is not _MISSING:
            return v
        key = self.key(name)
        if not isinstance(v, list):
            raise ModelFileError(self.file, key, f"must be an array of leg indices, got {_type_name(v)}")
        out: List[int] = []
        for j, x in enumerate(v):
            if isinstance(x, bool) or not isinstance(x, int):
                raise ModelFileError(self.file, f"{key}[{j}]", f"must be an integer leg index, got {_type_name(x)}")
            if not 0 <= x < n_legs:
                raise ModelFileError(self.file, f"{key}[{j}]",
                                     f"leg index {x} out of range 0 .. {n_legs - 1} (legs are numbered from 0)")
            if x in out:
                raise ModelFileError(self.file, f"{key}[{j}]", f"leg {x} listed twice")
            out.append(x)
        if len(out) < minimum:
            raise ModelFileError(self.file, key, f"at least {minimum} legs are needed, got {len(out)}")
        return out

    def expect(self, *known: str) -> "_Table":
        """Reject every key not in `known` (typos are errors, never silently ignored)."""
        for k in self.data:
            if k not in known:
                raise self.error(k, "unknown key" + _suggest(k, known))
        return self


def _suggest(k: str, known: Sequence[str]) -> str:
    import difflib

    close = difflib.get_close_matches(k, list(known), n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _type_name(v: Any) -> str:
    if isinstance(v, bool):
        return f"a boolean ({str(v).lower()})"
    if isinstance(v, (int, float)):
        return f"a number ({v!r})"
    if isinstance(v, str):
        return f"a string ({v!r})"
    if isinstance(v, list):
        return f"an array of {len(v)}"
    if isinstance(v, dict):
        return "a table"
    return type(v).__name__


def _number(v: Any, file: str, key: str, *, positive: bool = False, nonnegative: bool = False) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ModelFileError(file, key, f"must be a number, got {_type_name(v)}")
    try:
        x = float(v)
    except OverflowError:  # an integer beyond the float range (TOML integers are unbounded)
        raise ModelFileError(file, key, f"must be finite, got an integer of {len(str(abs(v)))} digits") from None
    if not math.isfinite(x):
        raise ModelFileError(file, key, f"must be finite, got {x!r}")
    if positive and not x > 0:
        raise ModelFileError(file, key, f"must be > 0, got {x!r}")
    if nonnegative and not x >= 0:
        raise ModelFileError(file, key, f"must be >= 0, got {x!r}")
    return x


def _vector(v: Any, n: int, file: str, key: str, *, positive: bool = False,
            nonnegative: bool = False) -> np.ndarray:
    if not isinstance(v, list):
        raise ModelFileError(file, key, f"must be an array of {n} numbers, got {_type_name(v)}")
    if len(v) != n:
        raise ModelFileError(file, key, f"must have {n} entries, got {len(v)}")
    return np.array([_number(x, file, f"{key}[{i}]", positive=positive, nonnegative=nonnegative)
                     for i, x in enumerate(v)])


def _matrix(v: Any, rows: int, cols: int, file: str, key: str, *,
            definite: Optional[str] = None) -> np.ndarray:
    """A rows×cols matrix: nested arrays (one per row) or, for a square matrix, an array of
    `rows` numbers meaning the diagonal. definite: None, "spd" (symmetric > 0) or "psd" (>= 0)."""
    square = rows == cols
    if isinstance(v, list) and v and not isinstance(v[0], list) and square:
        M = np.diag(_vector(v, rows, file, key))
    else:
        if not isinstance(v, list) or not all(isinstance(r, list) for r in v):
            hint = f" or an array of {rows} diagonal entries" if square else ""
            raise ModelFileError(file, key, f"must be a {rows}x{cols} matrix (an array of {rows} rows)"
                                            f"{hint}, got {_type_name(v)}")
        if len(v) != rows or any(len(r) != cols for r in v):
            lens = sorted({len(r) for r in v})
            got = f"{len(v)}x{lens[0]}" if len(lens) == 1 else f"{len(v)} rows of lengths {lens}"
            raise ModelFileError(file, key, f"must be a {rows}x{cols} matrix, got {got}")
        M = np.array([[_number(x, file, f"{key}[{i}][{j}]") for j, x in enumerate(r)]
                      for i, r in enumerate(v)])
    if definite is not None:
        # the checks on M / max|M_ij| (no overflow for entries near the float limit); the
        # eigenvalues are scaled back for the messages
        scale = float(np.max(np.abs(M))) if M.size else 0.0
        S = M / scale if scale > 0 else M
        asym = np.linalg.norm(S - S.T)
        if asym > 1e-12 * max(np.linalg.norm(S), np.finfo(float).tiny):
            raise ModelFileError(file, key, f"must be symmetric, got ||M - M'|| = {asym * (scale or 1.0):.3g}")
        lam = np.linalg.eigvalsh(0.5 * (S + S.T))  # the signs and ratios below are scale-free
        lam0 = float(lam[0]) * (scale or 1.0)
        if definite == "spd" and not lam[0] > 0:
            raise ModelFileError(file, key, "must be symmetric positive definite, "
                                            f"smallest eigenvalue {lam0:.6g}")
        if definite == "psd" and lam[0] < -1e-12 * max(abs(lam[-1]), np.finfo(float).tiny):
            raise ModelFileError(file, key, "must be symmetric positive semidefinite, "
                                            f"smallest eigenvalue {lam0:.6g}")
    return M


def _library_key(exc: Exception, keymap: Dict[str, str], fallback: str) -> str:
    """The file key a library validation message refers to ("argument 'X'", "'field'")."""
    msg = str(exc)
    for pattern in (r"leg (\d+): '(\w+)'", r"argument '(\w+)'", r"'(\w+)'"):
        m = re.search(pattern, msg)
        if m:
            token = ":".join(m.groups())
            if token in keymap:
                return keymap[token]
            if m.groups()[-1] in keymap:
                return keymap[m.groups()[-1]]
    return fallback


# ------------------------------------------------------------------ the three kinds

@dataclass(frozen=True)
class HexapodFile:
    """A physical hexapod file (``kind = "physical_hexapod"``; hexapod.md §6–§7).

    ``name`` is the file's ``name`` (default: the file stem), ``source`` the path or built-in
    name it came from (used in error messages);
    ``machine`` is the :class:`walker.hexapod.PhysicalHexapod` (its knee branch, tripod and
    length unit from ``[stance]``); ``reach`` ρ and ``depth`` h [m] the stance of §6.2 (every
    foot at f = s_i + ρ e_o − h e_z); ``stance_legs`` the 0-based legs on the ground (None: all).
    """

    name: str
    machine: hexapod.PhysicalHexapod
    reach: float
    depth: float
    stance_legs: Optional[List[int]]
    source: str

    def build(self) -> Dict[str, Any]:
        """:func:`walker.hexapod.build_model` at the file's stance (§6.3–§6.4); an unreachable
        stance raises :class:`ModelFileError` with key ``stance.reach``, a near-singular one
        (foot Jacobian) ``stance``, bad stance legs ``stance.legs``."""
        try:
            return hexapod.build_model(self.machine, self.reach, self.depth, self.stance_legs)
        except NumericalError as exc:
            raise ModelFileError(self.source, "stance", f"near-singular stance (reach {self.reach:g} m, depth "
                                                        f"{self.depth:g} m): {exc}") from exc
        except InvalidArgumentError as exc:
            key = "stance.legs" if "stance_legs" in str(exc) else "stance.reach"
            raise ModelFileError(self.source, key, f"stance (reach {self.reach:g} m, depth {self.depth:g} m) "
                                                   f"rejected: {exc}") from exc

    def small_motion_model(self) -> hexapod.SmallMotionModel:
        """The small-motion model (1.6): ``build_model(machine, reach, depth, stance_legs)["model"]``."""
        return self.build()["model"]


@dataclass(frozen=True)
class MatrixFile:
    """A generic small-motion model file (``kind = "matrix"``; hexapod.md §1–§3, (1.6)):
    ``name``, the validated ``model`` (:class:`walker.hexapod.SmallMotionModel`) and the
    ``source`` it was read from."""

    name: str
    model: hexapod.SmallMotionModel
    source: str

    def small_motion_model(self) -> hexapod.SmallMotionModel:
        """The model itself."""
        return self.model


@dataclass(frozen=True)
class BipedFile:
    """A biped file (``kind = "biped"``; biped.md §1, §5, §6, §8, §10).

    Fields (SI): ``name`` and ``source`` (as :class:`HexapodFile`); ``body`` (:class:`walker.biped.Body`: mass M [kg], g [m/s²], inertia about O
    [kg m²], ρ [m]); the suspension point's line (4.1) r0 = (x0 + V t, 0, z0): ``V`` [m/s],
    ``z0``, ``x0`` [m]; the gait period ``T`` [s] (two steps, T0 = T/4); the track (4.2):
    ``y0`` [m] (half track width), ``Delta0`` [m] (None: the feasible Δ0 = −VT/4 of (4.4)),
    ``double_support`` [s], ``transfer`` (load-transfer shape of (1.5) or None);
    the legs (§6): ``leg_lengths`` (2 or 3 links, hip first) [m], ``knee``, ``reference``
    (leg-plane direction), ``ankle_direction`` (3-link legs); the contact (§5): ``friction``
    K of (2.1), ``require_push`` ((2.2)), ``normal``; ``theta0`` [rad] of the natural
    periodic solution (§10).
    """

    name: str
    body: biped.Body
    V: float
    T: float
    z0: float
    x0: float
    y0: float
    Delta0: Optional[float]
    double_support: float
    transfer: Optional[str]
    leg_lengths: Tuple[float, ...]
    knee: str
    reference: Tuple[float, float, float]
    ankle_direction: Tuple[float, float, float]
    friction: float
    require_push: bool
    normal: Tuple[float, float, float]
    theta0: float
    source: str

    @property
    def weight(self) -> float:
        """P = M g [N]."""
        return self.body.mass * self.body.g

    @property
    def offset(self) -> float:
        """Δ0 = x0 − x_ν⁰ [m]: the file's value or the feasible −VT/4 of (4.4)."""
        return biped.feasible_offset(self.V, self.T) if self.Delta0 is None else self.Delta0

    def symmetric_inertia(self) -> Tuple[float, float]:
        """(A, C) of I = diag(A, A, C), which the comfortable-gait reduction (4.7) needs; any
        other inertia raises :class:`ModelFileError` with key ``body.inertia``."""
        I = self.body.inertia
        A, B, C = I[0, 0], I[1, 1], I[2, 2]
        off = np.abs(I - np.diag(np.diag(I))).max()
        if off > 1e-12 * abs(C) or abs(A - B) > 1e-12 * abs(A):
            raise ModelFileError(self.source, "body.inertia",
                                 "the reduced model (4.7) needs a dynamically symmetric body, "
                                 f"I = diag(A, A, C); got diagonal ({A:g}, {B:g}, {C:g}), largest "
                                 f"off-diagonal {off:g}")
        return float(A), float(C)

    def gait_physical(self) -> biped.GaitPhysical:
        """The physical data P, V, T, y0, A, C of the comfortable gait (biped.md §8)."""
        A, C = self.symmetric_inertia()
        return biped.GaitPhysical(P=self.weight, V=self.V, T=self.T, y0=self.y0, A=A, C=C)

    def parameters(self) -> biped.GaitParameters:
        """n0 = PVT0³/A, n1 = Py0T0²/A, K0 = A/C of (4.7)."""
        return biped.dimensionless_parameters(self.gait_physical())

    def trajectory(self) -> biped.SuspensionTrajectory:
        """The line (4.1) r0 = (x0 + V t, 0, z0)."""
        return biped.comfortable_line(self.x0, self.z0, self.V)

    def track(self, steps: int) -> biped.FootprintTrack:
        """The footprint track (4.2) of `steps` steps (step i from t_i = iT/2 on
        (x0 − Δ0 + V t_i, (−1)^i y0, 0); step length VT/2)."""
        return biped.comfortable_gait_track(self.V, self.T, self.y0, x0=self.x0, steps=steps,
                                            Delta0=self.Delta0, double_support=self.double_support,
                                            transfer=self.transfer)

    def periodic_gait(self, theta0: Optional[float] = None) -> biped.PeriodicGait:
        """The natural periodic solution of (4.7) for the file's n0, n1, K0 (§10)."""
        p = self.parameters()
        return biped.find_periodic_gait(p.n0, p.n1, p.K0, self.theta0 if theta0 is None else theta0)

    def initial_state(self, gait: biped.PeriodicGait) -> biped.BalancerState:
        """The 3-D state at t = 0 that corresponds to the reduced solution `gait` (biped.md §10,
        "link to the 3-D model"): Q0 = Q(ψ0, θ0, φ0), ω_b = I⁻¹Q0ᵀL(0),
        L(0) = (P y0 T0 (l_x⁰ − 1), P V T0² (l_y⁰ + 1/3), P V T0² l_z)."""
        P, T0 = self.weight, self.T / 4
        p = gait.params
        L0 = [P * self.y0 * T0 * (p.lx0 - 1.0), P * self.V * T0**2 * (p.ly0 + 1.0 / 3.0),
              P * self.V * T0**2 * p.lz]
        Q0 = _rotation_xyz(gait.psi0, gait.theta0, gait.phi0)
        return biped.BalancerState.from_momentum(self.body, Q0, L0)

    def simulate(self, periods: float = 2.0, samples_per_period: int = 48,
                 gait: Optional[biped.PeriodicGait] = None, **options: Any):
        """Simulate the 3-D balancer (1.4) from the natural periodic state over `periods`
        gait periods (:func:`walker.biped.simulate_balancer`); returns (motion, track, times)."""
        gait = self.periodic_gait() if gait is None else gait
        n = max(2, int(round(samples_per_period * periods)) + 1)
        times = np.linspace(0.0, periods * self.T, n)
        steps = int(math.ceil(2 * periods)) + 1
        track = self.track(steps)
        motion = biped.simulate_balancer(self.body, self.trajectory(), track, self.initial_state(gait),
                                         times, **options)
        return motion, track, times

    def feasibility(self, motion: biped.BalancerMotion, track: biped.FootprintTrack) -> Dict[str, Any]:
        """:func:`walker.biped.gait_feasibility` with the file's contact and legs (§5)."""
        return biped.gait_feasibility(motion, track, friction=self.friction, normal=list(self.normal),
                                      require_push=self.require_push, leg_lengths=list(self.leg_lengths),
                                      knee=self.knee, reference=list(self.reference),
                                      ankle_direction=list(self.ankle_direction))

    def leg_motion(self, motion: biped.BalancerMotion, track: biped.FootprintTrack, leg: int) -> Dict[str, Any]:
        """:func:`walker.biped.leg_motion`: joints and joint torques (2.3) of leg 0 or 1."""
        return biped.leg_motion(motion, track, leg, list(self.leg_lengths), knee=self.knee,
                                reference=list(self.reference), ankle_direction=list(self.ankle_direction))


def _rotation_xyz(psi: float, theta: float, phi: float) -> np.ndarray:
    """Q = R_x(ψ) R_y(θ) R_z(φ) (biped.md §2)."""
    cx, sx, cy, sy, cz, sz = (math.cos(psi), math.sin(psi), math.cos(theta), math.sin(theta),
                              math.cos(phi), math.sin(phi))
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rx @ Ry @ Rz


ModelFile = Union[HexapodFile, MatrixFile, BipedFile]

# ------------------------------------------------------------------ physical hexapod

_LEG_GEOMETRY = ("l0", "l1", "l2", "m1", "m2", "m3", "M1", "M2", "M3", "l0_elevation")
_DRIVE_KEYS = ("gear", "rotor_inertia", "gamma0", "b0")
_LEG_ONLY = ("suspension", "side")


def _leg_value(file: str, i: int, name: str, leg: _Table, sources: List[Tuple[_Table, str]]) -> Tuple[Any, str]:
    """(value, key path) of leg field `name`: legs[i].name, else the shared tables in order."""
    if leg.has(name):
        return leg.raw(name), leg.key(name)
    for t, _ in sources:
        if t is not None and t.has(name):
            return t.raw(name), t.key(name)
    where = " or ".join([leg.key(name)] + [f"{nm}.{name}" for _, nm in sources])
    raise ModelFileError(file, leg.key(name), f"missing key (give {where})")


def _parse_physical_hexapod(doc: _Table, name: str) -> HexapodFile:
    f = doc.file
    body = doc.table("body")
    body.expect(*("mass", "com", "inertia"))
    mass = body.number("mass", positive=True)
    com = body.vector("com", 3)
    inertia = body.matrix("inertia", 3, 3, definite="spd")

    shared = doc.table("leg_defaults", required=False)
    if shared is not None:
        for k in shared.data:
            if k in _DRIVE_KEYS:
                raise shared.error(k, "drive keys belong in [drives] (or in one leg's [[legs]] table)")
            if k in _LEG_ONLY:
                raise shared.error(k, "is per leg: give it in each [[legs]] table")
        shared.expect(*_LEG_GEOMETRY)
    drives = doc.table("drives", required=False)
    if drives is not None:
        drives.expect(*_DRIVE_KEYS)
    legs = doc.tables("legs")
    if len(legs) < 3:
        raise ModelFileError(f, "legs", f"at least 3 legs are needed, got {len(legs)}")

    leg_states = []
    keymap: Dict[str, str] = {}
    xs = []
    for i, leg in enumerate(legs):
        leg.expect(*_LEG_ONLY + _LEG_GEOMETRY + _DRIVE_KEYS)
        s = leg.vector("suspension", 3)
        if leg.has("side"):
            side = leg.number("side")
            if side not in (1.0, -1.0):
                raise leg.error("side", f"must be +1 (left, outward +y) or -1 (right), got {side:g}")
        else:
            if s[1] == 0:
                raise leg.error("side", "missing key (the suspension point has y = 0, so its side "
                                        "cannot be taken from the sign of y)")
            side = 1.0 if s[1] > 0 else -1.0
        vals: Dict[str, Any] = {}
        for k in _LEG_GEOMETRY:
            if k == "l0_elevation" and not (leg.has(k) or (shared is not None and shared.has(k))):
                vals[k], key = 0.0, leg.key(k)
            else:
                raw, key = _leg_value(f, i, k, leg, [(shared, "leg_defaults")])
                vals[k] = _number(raw, f, key, positive=k in ("l1", "l2"),
                                  nonnegative=k in ("l0", "m1", "m2", "m3", "M1", "M2", "M3"))
                if k == "l0_elevation" and not abs(vals[k]) < math.pi / 2:
                    raise ModelFileError(f, key, f"must satisfy |l0_elevation| < pi/2 rad, got {vals[k]:g}")
            keymap[f"{i}:{k}"] = key
        for k in _DRIVE_KEYS:
            raw, key = _leg_value(f, i, k, leg, [(drives, "drives")])
            vals[k] = (_vector(raw, 3, f, key, positive=True) if k == "gear"
                       else _number(raw, f, key, positive=True))
            keymap[f"{i}:{k}"] = key
        keymap[f"{i}:suspension"] = leg.key("suspension")
        keymap[f"{i}:side"] = leg.key("side")
        xs.append(abs(s[0]))
        leg_states.append((s, side, vals["l0"], vals["l1"], vals["l2"], vals["m1"], vals["m2"], vals["m3"],
                           vals["M1"], vals["M2"], vals["M3"], vals["gear"], vals["rotor_inertia"],
                           vals["gamma0"], vals["b0"], vals["l0_elevation"]))

    sensors = doc.table("sensors")
    sensors.expect(*("model", "c_axial", "c_lateral", "joint_stiffness", "tau"))
    model = sensors.string("model", choices=("shank", "joints"))
    need_shank = model == "shank"
    c_a = sensors.number("c_axial", _MISSING if need_shank else 0.0, positive=True)
    c_l = sensors.number("c_lateral", _MISSING if need_shank else 0.0, positive=True)
    kappa = sensors.number("joint_stiffness", 0.0 if need_shank else _MISSING, positive=True)
    tau = sensors.number("tau", positive=True)

    stance = doc.table("stance")
    stance.expect(*("reach", "depth", "legs", "knee", "tripod", "length_unit"))
    reach = stance.number("reach", positive=True)
    depth = stance.number("depth")
    n = len(legs)
    stance_legs = stance.leg_indices("legs", n, None, minimum=3)
    knee = stance.string("knee", "up", choices=("up", "down"))
    tripod = stance.leg_indices("tripod", n, [])
    default_unit = leg_states[0][2] + leg_states[0][3] + max(xs)  # l_d = l0 + l1 + a/2 (§6.4)
    length_unit = stance.number("length_unit", default_unit, positive=True)

    state = (mass, com, inertia, [tuple(s) for s in leg_states], 0 if model == "shank" else 1,
             c_a, c_l, kappa, tau, 0 if knee == "up" else 1, length_unit, list(tripod))
    machine = hexapod.PhysicalHexapod.__new__(hexapod.PhysicalHexapod)
    keymap.update({"body": "body", "mass": "body.mass", "com": "body.com", "inertia": "body.inertia",
                   "c_axial": "sensors.c_axial", "c_lateral": "sensors.c_lateral",
                   "joint_stiffness": "sensors.joint_stiffness", "tau": "sensors.tau",
                   "sensor": "sensors", "length_unit": "stance.length_unit", "tripod": "stance.tripod",
                   "legs": "legs"})
    try:
        machine.__setstate__(state)
    except InvalidArgumentError as exc:
        raise ModelFileError(f, _library_key(exc, keymap, "legs"), str(exc)) from exc
    hf = HexapodFile(name=name, machine=machine, reach=reach, depth=depth, stance_legs=stance_legs,
                     source=f)
    hf.build()  # the stance must be reachable and regular (raises ModelFileError)
    return hf


# ------------------------------------------------------------------ generic matrix model

_LEG_MATRICES = {"A": (3, 3, "psd"), "A0": (3, 3, "spd"), "B": (3, 3, "spd"), "B0": (3, 3, "spd"),
                 "C": (3, 3, "spd"), "G": (3, 3, "spd"), "A_star": (3, 6, None)}


def _parse_matrix(doc: _Table, name: str) -> MatrixFile:
    f = doc.file
    body = doc.table("body")
    body.expect(*("A",))
    A = body.matrix("A", 6, 6, definite="spd")
    opts = {}
    for k in ("symmetry_tol", "rank_tol"):
        if doc.has(k):
            opts[k] = doc.number(k, positive=True)
    shared = doc.table("leg_defaults", required=False)
    if shared is not None:
        for k in shared.data:
            if k in ("r", "L"):
                raise shared.error(k, "is per leg: give it in each [[legs]] table")
        shared.expect(*tuple(_LEG_MATRICES))
    legs = doc.tables("legs")
    if len(legs) < 3:
        raise ModelFileError(f, "legs", f"at least 3 legs are needed, got {len(legs)}")
    built = []
    for i, leg in enumerate(legs):
        leg.expect(*("r", "L") + tuple(_LEG_MATRICES))
        kw: Dict[str, Any] = {}
        if leg.has("r") == leg.has("L"):
            raise leg.error("r", "give exactly one of 'r' (foot position, L = [E, -[r]x]) and 'L' "
                                 "(explicit 3x6)" + (", not both" if leg.has("r") else ""))
        if leg.has("r"):
            kw["r"] = leg.vector("r", 3)
        else:
            kw["L"] = leg.matrix("L", 3, 6)
        keys = {}
        for k, (r, c, definite) in _LEG_MATRICES.items():
            raw, key = _leg_value(f, i, k, leg, [(shared, "leg_defaults")])
            kw[k] = _matrix(raw, r, c, f, key, definite=definite)
            keys[k] = key
        try:
            built.append(hexapod.Leg(**kw))
        except InvalidArgumentError as exc:
            raise ModelFileError(f, _library_key(exc, keys, leg.path), str(exc)) from exc
    try:
        model = hexapod.SmallMotionModel(A, built, **opts)
    except InvalidArgumentError as exc:
        raise ModelFileError(f, _library_key(exc, {"A": "body.A", "legs": "legs"}, "legs"), str(exc)) from exc
    return MatrixFile(name=name, model=model, source=f)


# ------------------------------------------------------------------ biped

_KNEES = ("forward", "human", "backward", "bird")
_TRANSFER = ("linear", "smoothstep", "cosine")


def _parse_biped(doc: _Table, name: str) -> BipedFile:
    f = doc.file
    body = doc.table("body")
    body.expect(*("mass", "g", "inertia", "rho"))
    mass = body.number("mass", positive=True)
    g = body.number("g", 9.81, positive=True)
    inertia = body.matrix("inertia", 3, 3, definite="spd")
    rho = body.vector("rho", 3, [0.0, 0.0, 0.0])
    try:
        b = biped.Body(mass, g, inertia, rho=rho)
    except InvalidArgumentError as exc:
        raise ModelFileError(f, _library_key(exc, {"mass": "body.mass", "g": "body.g", "inertia": "body.inertia",
                                                   "rho": "body.rho"}, "body"), str(exc)) from exc

    tr = doc.table("trajectory")
    tr.expect(*("V", "T", "z0", "x0"))
    V = tr.number("V", nonnegative=True)
    T = tr.number("T", positive=True)
    z0 = tr.number("z0", positive=True)
    x0 = tr.number("x0", 0.0)

    tk = doc.table("track")
    tk.expect(*("y0", "Delta0", "double_support", "transfer"))
    y0 = tk.number("y0", nonnegative=True)
    Delta0 = tk.number("Delta0", None)
    ds = tk.number("double_support", 0.0, nonnegative=True)
    if not ds < T / 2:
        raise tk.error("double_support", f"must be shorter than a step T/2 = {T / 2:g} s, got {ds:g}")
    transfer = tk.string("transfer", None, choices=_TRANSFER)

    lg = doc.table("legs")
    lg.expect(*("lengths", "knee", "reference", "ankle_direction"))
    raw = lg.raw("lengths")
    if not isinstance(raw, list) or len(raw) not in (2, 3):
        raise lg.error("lengths", "must be an array of 2 (thigh, shank) or 3 (thigh, shank, foot) link "
                                  f"lengths, got {_type_name(raw)}")
    lengths = tuple(float(x) for x in _vector(raw, len(raw), f, lg.key("lengths"), positive=True))
    knee = lg.string("knee", "forward", choices=_KNEES)
    reference = tuple(float(x) for x in lg.vector("reference", 3, [1.0, 0.0, 0.0]))
    ankle = tuple(float(x) for x in lg.vector("ankle_direction", 3, [0.0, 0.0, 1.0]))
    for k, v in (("reference", reference), ("ankle_direction", ankle)):
        if not np.linalg.norm(v) > 0:
            raise lg.error(k, "must be a non-zero direction")

    ct = doc.table("contact")
    ct.expect(*("friction", "require_push", "normal"))
    friction = ct.number("friction", nonnegative=True)
    push = ct.boolean("require_push", True)
    normal = tuple(float(x) for x in ct.vector("normal", 3, [0.0, 0.0, 1.0]))
    if not np.linalg.norm(normal) > 0:
        raise ct.error("normal", "must be a non-zero direction")

    gt = doc.table("gait", required=False)
    theta0 = 0.0
    if gt is not None:
        gt.expect(*("theta0",))
        theta0 = gt.number("theta0", 0.0)
        if not abs(theta0) < math.pi / 2:
            raise gt.error("theta0", f"must satisfy |theta0| < pi/2 (the Euler-angle singularity), got {theta0:g}")

    bf = BipedFile(name=name, body=b, V=V, T=T, z0=z0, x0=x0, y0=y0, Delta0=Delta0, double_support=ds,
                   transfer=transfer, leg_lengths=lengths, knee=knee, reference=reference,
                   ankle_direction=ankle, friction=friction, require_push=push, normal=normal,
                   theta0=theta0, source=f)
    try:
        bf.track(3)
    except InvalidArgumentError as exc:
        key = _library_key(exc, {"double_support": "track.double_support", "y0": "track.y0", "V": "trajectory.V",
                                 "T": "trajectory.T", "Delta0": "track.Delta0", "transfer": "track.transfer"},
                           "track")
        raise ModelFileError(f, key, str(exc)) from exc
    return bf


# ------------------------------------------------------------------ public entry points

_TOP_LEVEL = {"physical_hexapod": ("body", "leg_defaults", "legs", "drives", "sensors", "stance"),
              "matrix": ("body", "leg_defaults", "legs", "symmetry_tol", "rank_tol"),
              "biped": ("body", "trajectory", "track", "legs", "contact", "gait")}
_PARSERS = {"physical_hexapod": _parse_physical_hexapod, "matrix": _parse_matrix, "biped": _parse_biped}


def loads(text: str, source: str = "<string>") -> ModelFile:
    """Parse a model file from the string `text`; `source` names it in error messages.

    Returns a :class:`HexapodFile`, :class:`MatrixFile` or :class:`BipedFile` according to
    the top-level ``kind``. Raises :class:`ModelFileError` (key path and reason).
    """
    if not isinstance(text, str):
        raise ModelFileError(source, "", f"the model text must be a string, got {type(text).__name__}")
    try:
        data = _toml.loads(text)
    except _toml.TOMLDecodeError as exc:
        raise ModelFileError(source, "(syntax)", f"invalid TOML: {exc}") from exc
    except ValueError as exc:  # tomllib's int(): more than sys.get_int_max_str_digits() digits
        raise ModelFileError(source, "(syntax)", f"invalid TOML value: {exc}") from exc
    except RecursionError:  # tomllib parses nested arrays and inline tables recursively
        raise ModelFileError(source, "(syntax)", "invalid TOML: arrays or inline tables nested too deeply") from None
    doc = _Table(source, "", data)
    kind = doc.string("kind", choices=KINDS)
    doc.expect("kind", "name", "description", *_TOP_LEVEL[kind])
    name = doc.string("name", Path(source).stem if not source.startswith("<") else source)
    if doc.has("description"):
        doc.string("description")
    return _PARSERS[kind](doc, name)


def load(source: Union[str, Path]) -> ModelFile:
    """Load a model: ``source`` is a built-in name (:data:`BUILTIN`: ``"msu"``,
    ``"msu-tripod"``, ``"beletsky"``) or the path (str or Path) of a TOML model file.
    Raises :class:`ModelFileError`."""
    if isinstance(source, str) and source in BUILTIN:
        return _builtin(source)
    if not isinstance(source, (str, Path)):
        raise ModelFileError(None, "", f"a model is a built-in name or a file path, got {type(source).__name__}")
    p = Path(source)
    try:
        is_file = p.is_file()
    except OSError as exc:  # e.g. ENAMETOOLONG: is_file() reports only "does not exist" as False
        raise ModelFileError(str(source), "", f"cannot read: {exc.strerror or exc}") from exc
    if not is_file:
        names = ", ".join(BUILTIN)
        raise ModelFileError(str(source), "", f"no such file (and not a built-in model: {names})")
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ModelFileError(str(source), "", f"cannot read: {exc}") from exc
    return loads(text, str(source))


# ------------------------------------------------------------------ built-in models

MSU_STANCE = (0.162, 0.15)  # reach, depth [m]: mid-workspace (the report's root-locus stance)


# The paper (biped.md) prints no physical data of its biped, only the dimensionless
# n0 = n1 = 1, K0 = 2 of Figs. 4 and 5 (§14). The built-in "beletsky" computes the physical
# data from them (examples/models/beletsky_biped.toml writes the same numbers in decimal):
# a 70 kg body, g = 9.81 m/s², V = 1.2 m/s, T = 1.2 s, hip height 0.9 m, legs 0.6 + 0.55 m,
# friction K = 0.5 (the last three are not in the paper).
BELETSKY = dict(n0=1.0, n1=1.0, K0=2.0, mass=70.0, g=9.81, V=1.2, T=1.2, z0=0.9,
                leg_lengths=(0.6, 0.55), friction=0.5)


def _beletsky() -> BipedFile:
    c = BELETSKY
    P, T0 = c["mass"] * c["g"], c["T"] / 4
    A = P * c["V"] * T0**3 / c["n0"]          # n0 = P V T0³ / A
    C = A / c["K0"]                            # K0 = A / C
    y0 = c["n1"] * A / (P * T0**2)             # n1 = P y0 T0² / A
    return BipedFile(name="beletsky", body=biped.Body.symmetric(c["mass"], c["g"], A, C), V=c["V"], T=c["T"],
                     z0=c["z0"], x0=0.0, y0=y0, Delta0=None, double_support=0.0, transfer=None,
                     leg_lengths=tuple(c["leg_lengths"]), knee="forward", reference=(1.0, 0.0, 0.0),
                     ankle_direction=(0.0, 0.0, 1.0), friction=c["friction"], require_push=True,
                     normal=(0.0, 0.0, 1.0), theta0=0.0, source="builtin:beletsky")


def _builtin(name: str) -> ModelFile:
    src = f"builtin:{name}"
    if name in ("msu", "msu-tripod"):
        machine = hexapod.msu_hexapod()
        legs = [0, 3, 4] if name == "msu-tripod" else None
        hf = HexapodFile(name=name, machine=machine, reach=MSU_STANCE[0], depth=MSU_STANCE[1],
                         stance_legs=legs, source=src)
        hf.build()
        return hf
    if name == "beletsky":
        return _beletsky()
    raise ModelFileError(src, "", f"no built-in model {name!r} (have {', '.join(BUILTIN)})")


# ------------------------------------------------------------------ writing

def _fmt(x: Any) -> str:
    if isinstance(x, (bool, np.bool_)):
        return "true" if x else "false"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    if isinstance(x, (float, np.floating)):
        return repr(float(x))
    if isinstance(x, str):  # a TOML basic string: control characters as \uXXXX escapes
        return '"' + "".join("\\\\" if c == "\\" else '\\"' if c == '"' else
                             f"\\u{ord(c):04x}" if (ord(c) < 0x20 and c != "\t") or ord(c) == 0x7F else c
                             for c in x) + '"'
    a = np.asarray(x)
    if a.ndim == 1:
        return "[" + ", ".join(_fmt(v) for v in a.tolist()) + "]"
    if a.ndim == 2:
        return "[" + ", ".join(_fmt(r) for r in a) + "]"
    raise TypeError(f"cannot write {type(x).__name__}")


def dumps(model: ModelFile) -> str:
    """The TOML text of a loaded model (every key explicit; numbers with full precision), so
    that ``loads(dumps(m))`` builds the same model."""
    out: List[str] = []

    def table(title: str, items: Sequence[Tuple[str, Any]]) -> None:
        out.append(f"\n{title}")
        for k, v in items:
            if v is not None:
                out.append(f"{k} = {_fmt(v)}")

    if isinstance(model, HexapodFile):
        h = model.machine
        out += ['kind = "physical_hexapod"', f"name = {_fmt(model.name)}"]
        table("[body]", [("mass", h.body_mass), ("com", h.body_com), ("inertia", h.body_inertia)])
        for leg in h.legs:
            table("[[legs]]", [("suspension", leg.suspension), ("side", int(leg.side))]
                  + [(k, getattr(leg, k)) for k in _LEG_GEOMETRY + _DRIVE_KEYS])
        table("[sensors]", [("model", h.sensor), ("c_axial", h.sensor_c_axial or None),
                            ("c_lateral", h.sensor_c_lateral or None),
                            ("joint_stiffness", h.sensor_joint_stiffness or None), ("tau", h.sensor_tau)])
        table("[stance]", [("reach", model.reach), ("depth", model.depth), ("legs", model.stance_legs),
                           ("knee", h.knee), ("tripod", list(h.tripod)), ("length_unit", h.length_unit)])
    elif isinstance(model, MatrixFile):
        m = model.model
        out += ['kind = "matrix"', f"name = {_fmt(model.name)}"]
        table("[body]", [("A", m.A)])
        for leg in m.legs:
            geo = ("r", leg.r) if not leg.has_L else ("L", leg.L)
            table("[[legs]]", [geo] + [(k, getattr(leg, k)) for k in _LEG_MATRICES])
    elif isinstance(model, BipedFile):
        b = model.body
        out += ['kind = "biped"', f"name = {_fmt(model.name)}"]
        table("[body]", [("mass", b.mass), ("g", b.g), ("inertia", b.inertia), ("rho", b.rho)])
        table("[trajectory]", [("V", model.V), ("T", model.T), ("z0", model.z0), ("x0", model.x0)])
        table("[track]", [("y0", model.y0), ("Delta0", model.Delta0), ("double_support", model.double_support),
                          ("transfer", model.transfer)])
        table("[legs]", [("lengths", list(model.leg_lengths)), ("knee", model.knee),
                         ("reference", list(model.reference)), ("ankle_direction", list(model.ankle_direction))])
        table("[contact]", [("friction", model.friction), ("require_push", model.require_push),
                            ("normal", list(model.normal))])
        table("[gait]", [("theta0", model.theta0)])
    else:
        raise InvalidArgumentError(f"dumps: argument 'model': not a loaded model file, got {type(model).__name__}")
    return "\n".join(out) + "\n"
