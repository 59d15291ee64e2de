"""Small-motion hexapod data for any legged robot given as a URDF (optional extra ``walker-dynamics[urdf]``).

The kinetic-energy decomposition of hexapod.md §6.3 — body matrix ``A`` and, per stance leg,
``A_i``, ``A_i^*``, ``A_i^0`` of (1.2) — computed from a URDF with Pinocchio (PyPI ``pin``)
instead of the built-in section-5 geometry:

1. ``pinocchio.crba`` gives the joint-space mass matrix ``M(q)`` at the stance configuration
   (free-flyer base: the first six velocities are the velocity of the base origin and the
   angular velocity, both in the base frame, which at identity base orientation is the fixed
   frame — exactly the ``q̇ = (Ṙ', φ̇')'`` of hexapod.md §1).
2. ``M`` is restricted to the base and the stance legs' joints; every other joint (swing legs,
   any joint not listed in a stance leg) is frozen, i.e. rigid with the body.
3. Foot Jacobians (``LOCAL_WORLD_ALIGNED``, linear part): the leg-joint columns are ``J_f,i``,
   the base columns ``L_i = [E, −[r_i]×]``.
4. The coordinate change ``θ̇_i = J_f,i^{-1}(ẏ_i − L_i q̇)`` (the matrix ``𝐓`` of §6.3 for all
   stance legs at once) turns ``M`` into the kinetic-energy matrix in ``(q̇, ẏ_1, …, ẏ_N)``;
   ``A``, ``A_i``, ``A_i^*`` are its blocks. Blocks between different legs vanish (the joints
   of two legs have no common descendant body, so ``M`` has zero blocks between them; the
   coordinate change keeps those zeros) — :func:`model_from_urdf` returns the largest
   magnitude found there as ``cross_max``.
5. Rotors (not part of the URDF): ``A_i^0 = J_f^{-T} diag(n_j² J_j) J_f^{-1}`` from the gear
   ratios ``n_j`` and rotor inertias ``J_j``; rotor inertia is excluded from ``A``, ``A_i``,
   ``A_i^*`` (as in §1).

:func:`msu_hexapod_urdf` writes the built-in section-5 machine (§6.1, parameters §7) as a
URDF, :func:`msu_stance_configuration` gives its stance configuration from the IK of §6.2,
and :func:`msu_model` chains the two with :func:`model_from_urdf`.

Pinocchio is imported lazily: importing this module works without it; the functions that
need it raise :class:`ImportError` ("pip install walker-dynamics[urdf]").
"""
from __future__ import annotations

from typing import Any, Mapping, Sequence

import numpy as np

__all__ = [
    "MSU_PARAMETERS",
    "msu_hexapod_urdf",
    "msu_stance_configuration",
    "msu_leg_angles",
    "msu_leg_names",
    "msu_model",
    "model_from_urdf",
]

#: hexapod.md §7, SI (lengths m, masses kg, inertias kg m², J = rotor inertia kg m²).
MSU_PARAMETERS: dict[str, float] = {
    "l0": 0.075, "l1": 0.1, "l2": 0.174, "a": 0.7, "b": 0.21, "d": 0.05,
    "Mc": 4.0, "Ix": 0.02, "Iy": 0.16, "Iz": 0.18,
    "m1": 0.3, "m2": 0.3, "m3": 0.3, "M1": 0.7, "M2": 0.7, "M3": 0.7,
    "n1": 1e3, "n2": 2e3, "n3": 1.5e3, "J": 2.9e-6,
}

_INSTALL_HINT = "walker.urdf needs Pinocchio: pip install walker-dynamics[urdf]  (PyPI package 'pin')"


def _pinocchio():
    try:
        import pinocchio  # noqa: PLC0415
    except ImportError as exc:  # pragma: no cover - exercised with a monkeypatched import
        raise ImportError(_INSTALL_HINT) from exc
    return pinocchio


def _params(params: Mapping[str, float] | None) -> dict[str, float]:
    p = dict(MSU_PARAMETERS)
    if params:
        unknown = set(params) - set(p)
        if unknown:
            raise ValueError(f"unknown hexapod parameter(s) {sorted(unknown)}; "
                             f"known: {sorted(p)}")
        p.update({k: float(v) for k, v in params.items()})
    return p


def msu_leg_names(leg: int) -> dict[str, Any]:
    """Names used by :func:`msu_hexapod_urdf` for leg ``leg`` (1-based, 1..6):
    ``{'joints': [j1, j2, j3], 'foot': frame}``."""
    if not 1 <= leg <= 6:
        raise ValueError(f"leg must be 1..6, got {leg}")
    return {"joints": [f"leg{leg}_j{j}" for j in (1, 2, 3)], "foot": f"leg{leg}_foot"}


def _suspension(leg: int, p: Mapping[str, float]) -> tuple[np.ndarray, float]:
    """(s_i, σ_i) of hexapod.md §6.1 for a 1-based leg index."""
    x0 = (p["a"] / 2, p["a"] / 2, 0.0, 0.0, -p["a"] / 2, -p["a"] / 2)[leg - 1]
    sigma = 1.0 if leg % 2 == 1 else -1.0
    return np.array([x0, sigma * p["b"] / 2, 0.0]), sigma


def _f(x: float) -> str:
    return repr(float(x)) if x != 0 else "0"


def _vec(v: Sequence[float]) -> str:
    return " ".join(_f(x) for x in v)


def _inertial(mass: float, com: Sequence[float], inertia: np.ndarray) -> str:
    I = inertia
    return (f'    <inertial>\n      <origin xyz="{_vec(com)}" rpy="0 0 0"/>\n'
            f'      <mass value="{_f(mass)}"/>\n'
            f'      <inertia ixx="{_f(I[0, 0])}" ixy="{_f(I[0, 1])}" ixz="{_f(I[0, 2])}" '
            f'iyy="{_f(I[1, 1])}" iyz="{_f(I[1, 2])}" izz="{_f(I[2, 2])}"/>\n'
            f'    </inertial>\n')


def _rod(mass: float, length: float, e: np.ndarray) -> str:
    """Uniform rod from the link origin along unit e: CoM at l e/2, central inertia
    (m l²/12)(E − e e') (hexapod.md §6.3)."""
    return _inertial(mass, 0.5 * length * e, mass * length**2 / 12.0 * (np.eye(3) - np.outer(e, e)))


def _point(mass: float) -> str:
    return _inertial(mass, (0.0, 0.0, 0.0), np.zeros((3, 3)))


def _link(name: str, body: str = "") -> str:
    return f'  <link name="{name}">\n{body}  </link>\n'


def _joint(name: str, kind: str, parent: str, child: str, xyz: Sequence[float],
           axis: Sequence[float] | None = None) -> str:
    s = (f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n'
         f'    <child link="{child}"/>\n    <origin xyz="{_vec(xyz)}" rpy="0 0 0"/>\n')
    if axis is not None:
        s += (f'    <axis xyz="{_vec(axis)}"/>\n'
              '    <limit lower="-3.14159" upper="3.14159" effort="100" velocity="10"/>\n')
    return s + "  </joint>\n"


def msu_hexapod_urdf(*, l0_elevation: float = 0.0,
                     params: Mapping[str, float] | None = None) -> str:
    """The section-5 hexapod of hexapod.md §6.1 with the §7 parameters as a URDF string.

    Links: ``body`` (the floating base: mass ``M_c``, CoM ``(0, 0, d)``, central inertia
    ``diag(I_x, I_y, I_z)``; frame = the body frame of §6.1, origin at the body centre,
    ``x`` along the body, ``z`` up) and per leg ``i = 1..6`` (``s_i``, ``σ_i`` as §6.1):

    * ``leg{i}_j1`` revolute at ``s_i`` about ``e_z`` → link ``leg{i}_l0`` (rod ``m_1``, length
      ``l_0``, along ``e_0 = cos ε e_o + sin ε e_z``, ``ε = l0_elevation``; ``ε = 0`` is the
      horizontal ``l_0`` of hexapod.md §6.1);
    * ``leg{i}_j2`` revolute at ``p_2 = s_i + l_0 e_0`` about ``n = (σ_i, 0, 0)`` → link
      ``leg{i}_l1`` (rod ``m_2``, length ``l_1``);
    * ``leg{i}_j3`` revolute at ``p_3`` about ``n`` → link ``leg{i}_l2`` (rod ``m_3``, length
      ``l_2``), fixed frame ``leg{i}_foot`` at the foot end;
    * point masses (massless-inertia links on fixed joints): ``leg{i}_M1`` at ``s_i`` on the
      body, ``leg{i}_M2`` at ``p_2`` on ``leg{i}_l0`` (carried by joint 1),
      ``leg{i}_M3`` at ``p_3`` on ``leg{i}_l1`` (carried by joints 1, 2).

    All link frames are parallel to the body frame at zero joint angles; the zero
    configuration has ``l_1`` and ``l_2`` straight out along ``e_o`` (horizontal), so the
    URDF angles are exactly §6.2's ``θ_1``, ``θ_2`` (femur elevation above the horizontal)
    and ``θ_3`` (knee angle relative to the femur); positive angles about ``n`` lift the link
    (``n × e_o = e_z``). Rod inertias are written as full tensors in the link frame.

    ``params`` overrides entries of :data:`MSU_PARAMETERS` (the rotor entries ``n1..n3``,
    ``J`` are not part of the URDF).
    """
    p = _params(params)
    ez = np.array([0.0, 0.0, 1.0])
    out = ['<?xml version="1.0"?>\n<robot name="msu_hexapod">\n',
           _link("body", _inertial(p["Mc"], (0.0, 0.0, p["d"]),
                                   np.diag([p["Ix"], p["Iy"], p["Iz"]])))]
    for leg in range(1, 7):
        s, sigma = _suspension(leg, p)
        eo = np.array([0.0, sigma, 0.0])
        e0 = np.cos(l0_elevation) * eo + np.sin(l0_elevation) * ez
        n = (sigma, 0.0, 0.0)
        pre = f"leg{leg}_"
        out += [
            _link(pre + "M1", _point(p["M1"])),
            _joint(pre + "M1_fixed", "fixed", "body", pre + "M1", s),
            _link(pre + "l0", _rod(p["m1"], p["l0"], e0)),
            _joint(pre + "j1", "revolute", "body", pre + "l0", s, ez),
            _link(pre + "M2", _point(p["M2"])),
            _joint(pre + "M2_fixed", "fixed", pre + "l0", pre + "M2", p["l0"] * e0),
            _link(pre + "l1", _rod(p["m2"], p["l1"], eo)),
            _joint(pre + "j2", "revolute", pre + "l0", pre + "l1", p["l0"] * e0, n),
            _link(pre + "M3", _point(p["M3"])),
            _joint(pre + "M3_fixed", "fixed", pre + "l1", pre + "M3", p["l1"] * eo),
            _link(pre + "l2", _rod(p["m3"], p["l2"], eo)),
            _joint(pre + "j3", "revolute", pre + "l1", pre + "l2", p["l1"] * eo, n),
            _link(pre + "foot"),
            _joint(pre + "foot_fixed", "fixed", pre + "l2", pre + "foot", p["l2"] * eo),
        ]
    out.append("</robot>\n")
    return "".join(out)


def msu_leg_angles(reach: float, depth: float, knee: str = "up", *, l0_elevation: float = 0.0,
                   params: Mapping[str, float] | None = None) -> np.ndarray:
    """(θ_1, θ_2, θ_3) of hexapod.md §6.2 for the foot at ``f = s_i + ρ e_o − h e_z``
    (``reach = ρ``, ``depth = h``), in :func:`msu_hexapod_urdf`'s joint convention.

    ``knee='up'``: ``θ_2 = ψ + β`` (§6.2); ``knee='down'``: ``θ_2 = ψ − β`` (the mirror
    branch, knee below the line joint 2 – foot, also hexapod.md §6.2).
    Raises ValueError outside the open workspace ``|l_1 − l_2| < s < l_1 + l_2``.
    """
    p = _params(params)
    l0, l1, l2 = p["l0"], p["l1"], p["l2"]
    u = reach - l0 * np.cos(l0_elevation)
    v = -depth - l0 * np.sin(l0_elevation)
    s = float(np.hypot(u, v))
    if not abs(l1 - l2) < s < l1 + l2:
        raise ValueError(f"stance (reach={reach}, depth={depth}) outside the workspace: "
                         f"s = {s:.6g} not in ({abs(l1 - l2):.6g}, {l1 + l2:.6g})")
    if knee not in ("up", "down"):
        raise ValueError(f"knee must be 'up' or 'down', got {knee!r}")
    psi = np.arctan2(v, u)
    beta = np.arccos(np.clip((l1**2 + s**2 - l2**2) / (2 * l1 * s), -1.0, 1.0))
    th2 = psi + beta if knee == "up" else psi - beta
    alpha = np.arctan2(v - l1 * np.sin(th2), u - l1 * np.cos(th2))
    return np.array([0.0, th2, alpha - th2])


def msu_stance_configuration(reach: float, depth: float, knee: str = "up", *,
                             l0_elevation: float = 0.0,
                             params: Mapping[str, float] | None = None) -> np.ndarray:
    """Pinocchio configuration vector (``nq = 7 + 18``) of :func:`msu_hexapod_urdf`'s model
    built with a free-flyer root: base at identity (``[0, 0, 0, 0, 0, 0, 1]``), every leg at
    :func:`msu_leg_angles` (all legs share the angles: left/right are mirror images).

    The joint order is the URDF's depth-first order leg1_j1, leg1_j2, leg1_j3, leg2_j1, …,
    which is Pinocchio's order for this file; :func:`model_from_urdf` looks joints up by name
    and does not rely on it.
    """
    th = msu_leg_angles(reach, depth, knee, l0_elevation=l0_elevation, params=params)
    return np.concatenate([[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], np.tile(th, 6)])


def _per_joint(value: Any, shape: tuple[int, int], what: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    try:
        out = np.broadcast_to(arr, shape).astype(float)
    except ValueError:
        raise ValueError(f"{what} of shape {arr.shape} does not broadcast to (legs, joints) "
                         f"= {shape}") from None
    if not np.all(np.isfinite(out)) or np.any(out < 0):
        raise ValueError(f"{what} must be finite and >= 0")
    return out


def _skew(r: np.ndarray) -> np.ndarray:
    x, y, z = r
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def model_from_urdf(urdf: str, q: Any, foot_frames: Sequence[str], stance_legs: Sequence[int],
                    leg_joints: Sequence[Sequence[str]], gear: Any, rotor_inertia: Any,
                    ) -> dict[str, Any]:
    """Kinetic-energy data (1.2) of a legged robot from a URDF (hexapod.md §6.3 recipe with
    Pinocchio's CRBA instead of the built-in geometry).

    Parameters
    ----------
    urdf
        URDF text; its root link is the body and gets a free-flyer joint.
    q
        Pinocchio configuration (``model.nq``) of the stance; the base must have identity
        orientation (the body frame is the fixed frame, §6.1). A base translation is allowed:
        ``q̇``'s ``R`` is the velocity of the base origin and ``r_i`` are relative to it.
    foot_frames, leg_joints
        Per leg (all legs, stance and swing; index = leg number, **0-based**): the foot frame
        name (the point ``r_i`` whose velocity is ``ẏ_i``) and the names of its three
        single-DOF joints.
    stance_legs
        0-based indices into ``foot_frames`` of the stance legs, ``N >= 1`` (the output order).
        All other joints are frozen at ``q`` (rigid with the body).
    gear, rotor_inertia
        Gear ratios ``n_j`` and rotor inertias ``J_j`` broadcastable to ``(legs, 3)``
        (scalar, per-joint ``(3,)`` shared by all legs, or per leg and joint).

    Returns
    -------
    dict with ``A`` (6×6, symmetrised), ``legs`` (one dict per stance leg, in ``stance_legs``
    order: ``r`` (3), ``A`` (= A_i, 3×3, symmetrised), ``A_star`` (3×6), ``A0`` (3×3,
    symmetrised), ``J_f`` (3×3), ``L`` (3×6, from the Jacobian's base columns),
    ``leg`` (its index), ``foot_frame``), ``M_qy`` (the full ``(6+3N)²`` kinetic-energy matrix
    in ``(q̇, ẏ_1, …)``, unsymmetrised), ``cross_max`` (largest ``|M_qy|`` entry in the
    blocks between different legs' ``ẏ``, exactly 0 for tree-structured legs),
    ``L_max_dev`` (largest deviation of the Jacobian's base columns from
    ``[E, −[r_i]×]``), ``total_mass`` and ``nv_kept`` (the velocity indices kept).
    """
    pin = _pinocchio()
    model = pin.buildModelFromXML(urdf, pin.JointModelFreeFlyer())
    data = model.createData()
    q = np.asarray(q, dtype=float).reshape(-1)
    if q.shape != (model.nq,):
        raise ValueError(f"q has {q.size} entries, the model has nq = {model.nq}")
    quat = q[3:7]
    if not np.allclose(quat / np.linalg.norm(quat), [0.0, 0.0, 0.0, 1.0], atol=1e-12, rtol=0):
        raise ValueError("the base orientation in q must be the identity (quaternion "
                         "[0, 0, 0, 1]): the body frame at equilibrium is the fixed frame")
    nlegs = len(foot_frames)
    if len(leg_joints) != nlegs:
        raise ValueError(f"{len(leg_joints)} joint lists for {nlegs} foot frames")
    stance = [int(i) for i in stance_legs]
    if not stance or len(set(stance)) != len(stance) or not all(0 <= i < nlegs for i in stance):
        raise ValueError(f"stance_legs must be distinct 0-based indices < {nlegs}, got {stance}")
    if any(len(j) != 3 for j in leg_joints):
        raise ValueError("every leg needs exactly three joints (J_f must be 3x3)")
    n_gear = _per_joint(gear, (nlegs, 3), "gear")
    J_rot = _per_joint(rotor_inertia, (nlegs, 3), "rotor_inertia")

    def vindex(name: str) -> int:
        if not model.existJointName(name):
            raise ValueError(f"joint {name!r} not in the URDF")
        jm = model.joints[model.getJointId(name)]
        if jm.nv != 1:
            raise ValueError(f"joint {name!r} has {jm.nv} DOF; leg joints must have one")
        return int(jm.idx_v)

    leg_v = [[vindex(n) for n in joints] for joints in leg_joints]
    flat = [v for vs in leg_v for v in vs]
    if len(set(flat)) != len(flat):
        raise ValueError("a joint appears in more than one leg")
    frame_ids = []
    for name in foot_frames:
        if not model.existFrame(name):
            raise ValueError(f"frame {name!r} not in the URDF")
        frame_ids.append(model.getFrameId(name))

    M_full = pin.crba(model, data, q)
    M_full = np.triu(M_full) + np.triu(M_full, 1).T  # crba fills the upper triangle
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    base = q[:3]

    keep = list(range(6)) + [v for i in stance for v in leg_v[i]]
    M = M_full[np.ix_(keep, keep)]
    N = len(stance)
    n = 6 + 3 * N
    T = np.zeros((n, n))
    T[:6, :6] = np.eye(6)
    legs_out = []
    L_dev = 0.0
    for k, i in enumerate(stance):
        J6 = pin.getFrameJacobian(model, data, frame_ids[i], pin.LOCAL_WORLD_ALIGNED)
        Jf = J6[:3, leg_v[i]]
        L = J6[:3, :6]
        r = data.oMf[frame_ids[i]].translation - base
        L_dev = max(L_dev, float(np.max(np.abs(L - np.hstack([np.eye(3), -_skew(r)])))))
        if np.linalg.cond(Jf) > 1e12:
            raise ValueError(f"leg {i}: foot Jacobian is singular at q (cond = "
                             f"{np.linalg.cond(Jf):.3g})")
        Jinv = np.linalg.inv(Jf)
        s = slice(6 + 3 * k, 9 + 3 * k)
        T[s, :6] = -Jinv @ L
        T[s, s] = Jinv
        R = np.diag(n_gear[i] ** 2 * J_rot[i])
        A0 = Jinv.T @ R @ Jinv
        legs_out.append({"leg": i, "foot_frame": foot_frames[i], "r": r.copy(), "J_f": Jf.copy(),
                         "L": L.copy(), "A0": 0.5 * (A0 + A0.T)})
    Mqy = T.T @ M @ T
    cross = 0.0
    for k in range(N):
        for m in range(N):
            if k != m:
                blk = Mqy[6 + 3 * k:9 + 3 * k, 6 + 3 * m:9 + 3 * m]
                cross = max(cross, float(np.max(np.abs(blk))))
    for k, leg in enumerate(legs_out):
        s = slice(6 + 3 * k, 9 + 3 * k)
        Ai = Mqy[s, s]
        leg["A"] = 0.5 * (Ai + Ai.T)
        leg["A_star"] = Mqy[s, :6].copy()
    A = Mqy[:6, :6]
    return {"A": 0.5 * (A + A.T), "legs": legs_out, "M_qy": Mqy, "cross_max": cross,
            "L_max_dev": L_dev, "total_mass": float(sum(Y.mass for Y in model.inertias)),
            "nv_kept": keep}


def msu_model(reach: float, depth: float, knee: str = "up", stance_legs: Sequence[int] = (
        1, 2, 3, 4, 5, 6), *, l0_elevation: float = 0.0,
        params: Mapping[str, float] | None = None) -> dict[str, Any]:
    """:func:`model_from_urdf` on :func:`msu_hexapod_urdf` at
    :func:`msu_stance_configuration` with the §7 rotor data. ``stance_legs`` here are
    **1-based** leg numbers as in hexapod.md §6.1 (tripod: ``(1, 4, 5)``, §6.4)."""
    p = _params(params)
    names = [msu_leg_names(i) for i in range(1, 7)]
    return model_from_urdf(
        msu_hexapod_urdf(l0_elevation=l0_elevation, params=params),
        msu_stance_configuration(reach, depth, knee, l0_elevation=l0_elevation, params=params),
        [x["foot"] for x in names], [int(i) - 1 for i in stance_legs],
        [x["joints"] for x in names], [p["n1"], p["n2"], p["n3"]], p["J"])
