"""walker.urdf against named references: an independent numpy
implementation of hexapod.md §6.3 written here (rods and point masses, the 9x9 leg mass
matrix, the coordinate change, swing legs rigid), Pinocchio's own kinetic energy
(computeKineticEnergy, forward kinematics, not the CRBA), Pinocchio's frame velocity and a
central finite difference of the foot position (pinocchio.integrate), and the armature
terms of pinocchio.crba. Skipped as a whole without Pinocchio (pip install walker-dynamics[urdf]).
"""
from __future__ import annotations

import sys

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from walker import urdf  # noqa: E402
from walker.urdf import MSU_PARAMETERS as P  # noqa: E402

from conftest import L_of  # noqa: E402

TOL = 1e-10
SIX = (1, 2, 3, 4, 5, 6)
TRIPOD = (1, 4, 5)
# (reach rho, depth h), all inside |l1 - l2| < s < l1 + l2 with (u, v) = (rho - l0, -h):
# s = 0.195, 0.125, 0.212, 0.2305, 0.205 (workspace (0.074, 0.274)).
STANCES = [(0.2, 0.15), (0.15, 0.1), (0.25, 0.12), (0.3, 0.05), (0.12, 0.2)]


# --------------------------------------------------------------------------- numpy §6.3


def numpy_leg_geometry(leg: int, rho: float, h: float, knee: str, elev: float = 0.0) -> dict:
    """§6.1/§6.2 geometry of a 1-based leg: s, sigma, e_o, e_0, n, p2, p3, f, angles."""
    l0, l1, l2, a, b = P["l0"], P["l1"], P["l2"], P["a"], P["b"]
    x0 = {1: a / 2, 2: a / 2, 3: 0.0, 4: 0.0, 5: -a / 2, 6: -a / 2}[leg]
    sig = 1.0 if leg in (1, 3, 5) else -1.0
    s = np.array([x0, sig * b / 2, 0.0])
    ez = np.array([0.0, 0.0, 1.0])
    eo = np.array([0.0, sig, 0.0])
    e0 = np.cos(elev) * eo + np.sin(elev) * ez
    n = np.array([sig, 0.0, 0.0])
    p2 = s + l0 * e0
    u, v = rho - l0 * np.cos(elev), -h - l0 * np.sin(elev)
    dist = np.hypot(u, v)
    assert abs(l1 - l2) < dist < l1 + l2
    psi = np.arctan2(v, u)
    beta = np.arccos((l1**2 + dist**2 - l2**2) / (2 * l1 * dist))
    th2 = psi + beta if knee == "up" else psi - beta
    p3 = p2 + l1 * (np.cos(th2) * eo + np.sin(th2) * ez)
    f = s + rho * eo - h * ez
    assert abs(np.linalg.norm(f - p3) - l2) < 1e-14
    return dict(s=s, sig=sig, eo=eo, e0=e0, ez=ez, n=n, p2=p2, p3=p3, f=f, th2=th2)


def numpy_leg_mass_matrix(g: dict) -> np.ndarray:
    """M_leg (9x9) of §6.3 in nu = (R', phi', theta_1..3): bodies rod m1 and point M2
    (joint 1), rod m2 and point M3 (joints 1, 2), rod m3 (joints 1, 2, 3)."""
    axes = [(g["ez"], g["s"]), (g["n"], g["p2"]), (g["n"], g["p3"])]
    l0, l1, l2 = P["l0"], P["l1"], P["l2"]

    def rod(m, p, q, length):
        e = (q - p) / length
        return m, 0.5 * (p + q), m * length**2 / 12.0 * (np.eye(3) - np.outer(e, e))

    bodies = [
        (*rod(P["m1"], g["s"], g["p2"], l0), 1),
        (P["M2"], g["p2"], np.zeros((3, 3)), 1),
        (*rod(P["m2"], g["p2"], g["p3"], l1), 2),
        (P["M3"], g["p3"], np.zeros((3, 3)), 2),
        (*rod(P["m3"], g["p3"], g["f"], l2), 3),
    ]
    M = np.zeros((9, 9))
    for m, c, I, nj in bodies:
        Jv = np.zeros((3, 9))
        Jw = np.zeros((3, 9))
        Jv[:, :6] = L_of(c)
        Jw[:, 3:6] = np.eye(3)
        for j in range(nj):
            aj, oj = axes[j]
            Jv[:, 6 + j] = np.cross(aj, c - oj)
            Jw[:, 6 + j] = aj
        M += m * Jv.T @ Jv + Jw.T @ I @ Jw
    return M


def numpy_foot_jacobian(g: dict) -> np.ndarray:
    f = g["f"]
    return np.column_stack([np.cross(g["ez"], f - g["s"]), np.cross(g["n"], f - g["p2"]),
                            np.cross(g["n"], f - g["p3"])])


def numpy_model(rho: float, h: float, knee: str, stance, elev: float = 0.0) -> dict:
    """A, and per stance leg A_i, A_star, A0, J_f, r, by hexapod.md §6.3 in numpy."""
    c = np.array([0.0, 0.0, P["d"]])
    Lc = L_of(c)
    S = np.hstack([np.zeros((3, 3)), np.eye(3)])
    A = P["Mc"] * Lc.T @ Lc + S.T @ np.diag([P["Ix"], P["Iy"], P["Iz"]]) @ S
    legs = []
    for leg in SIX:
        g = numpy_leg_geometry(leg, rho, h, knee, elev)
        Ls = L_of(g["s"])
        A = A + P["M1"] * Ls.T @ Ls
        Mleg = numpy_leg_mass_matrix(g)
        if leg not in stance:
            A = A + Mleg[:6, :6]
            continue
        Jf = numpy_foot_jacobian(g)
        Ji = np.linalg.inv(Jf)
        L = L_of(g["f"])
        T = np.zeros((9, 9))
        T[:6, :6] = np.eye(6)
        T[6:, :6] = -Ji @ L
        T[6:, 6:] = Ji
        Mqy = T.T @ Mleg @ T
        A = A + Mqy[:6, :6]
        rot = np.diag(np.array([P["n1"], P["n2"], P["n3"]]) ** 2 * P["J"])
        A0 = Ji.T @ rot @ Ji
        legs.append(dict(r=g["f"], J_f=Jf, A=0.5 * (Mqy[6:, 6:] + Mqy[6:, 6:].T),
                         A_star=Mqy[6:, :6], A0=0.5 * (A0 + A0.T), th2=g["th2"]))
    return dict(A=0.5 * (A + A.T), legs=legs)


def rel(X: np.ndarray, Y: np.ndarray) -> float:
    """max |X - Y| / max(1, max |Y|)."""
    return float(np.max(np.abs(X - Y)) / max(1.0, float(np.max(np.abs(Y)))))


def pin_model(**kw):
    model = pin.buildModelFromXML(urdf.msu_hexapod_urdf(**kw), pin.JointModelFreeFlyer())
    return model, model.createData()


def leg_vidx(model, leg: int) -> list[int]:
    return [model.joints[model.getJointId(n)].idx_v for n in urdf.msu_leg_names(leg)["joints"]]


CASES = [(rho, h, knee, stance) for (rho, h) in STANCES for knee in ("up", "down")
         for stance in (SIX, TRIPOD)]


# --------------------------------------------------------------------------- (a) vs numpy §6.3


@pytest.mark.parametrize("rho,h,knee,stance", CASES)
def test_urdf_matches_numpy_section_6_3(rho, h, knee, stance):
    got = urdf.msu_model(rho, h, knee, stance)
    ref = numpy_model(rho, h, knee, stance)
    errs = {"A": rel(got["A"], ref["A"])}
    assert len(got["legs"]) == len(stance)
    for g, r in zip(got["legs"], ref["legs"]):
        for key in ("r", "J_f", "A", "A_star", "A0"):
            name = "A_i" if key == "A" else key
            errs[name] = max(errs.get(name, 0.0), rel(g[key], r[key]))
    print(f"rho={rho} h={h} knee={knee} N={len(stance)} rel err", errs)
    assert max(errs.values()) < TOL, errs
    # blocks between different legs' y vanish (each leg's joints couple only to the base)
    assert got["cross_max"] == 0.0
    assert got["L_max_dev"] < 1e-15


def test_urdf_matches_numpy_with_elevated_l0():
    """The l0_elevation option (§6.6 "orientation of link l_0") against the same numpy
    recipe with e_0 = cos(eps) e_o + sin(eps) e_z."""
    for knee in ("up", "down"):
        got = urdf.msu_model(0.2, 0.15, knee, TRIPOD, l0_elevation=0.3)
        ref = numpy_model(0.2, 0.15, knee, TRIPOD, elev=0.3)
        assert rel(got["A"], ref["A"]) < TOL
        for g, r in zip(got["legs"], ref["legs"]):
            for key in ("r", "A", "A_star", "A0"):
                assert rel(g[key], r[key]) < TOL, key


@pytest.mark.parametrize("knee", ["up", "down"])
def test_stance_ik_puts_feet_at_target(knee):
    """§6.2: the URDF foot frames at msu_stance_configuration are at s_i + rho e_o - h e_z,
    all legs with the same angles, and theta_2 is the femur elevation of hexapod.md §6.2."""
    model, data = pin_model()
    for rho, h in STANCES:
        q = urdf.msu_stance_configuration(rho, h, knee)
        pin.framesForwardKinematics(model, data, q)
        for leg in SIX:
            g = numpy_leg_geometry(leg, rho, h, knee)
            f = data.oMf[model.getFrameId(urdf.msu_leg_names(leg)["foot"])].translation
            assert np.max(np.abs(f - g["f"])) < 1e-15
        assert abs(urdf.msu_leg_angles(rho, h, knee)[1] - g["th2"]) < 1e-15


def test_urdf_total_mass_and_structure():
    model, _ = pin_model()
    assert model.nq == 7 + 18 and model.nv == 6 + 18
    total = P["Mc"] + 6 * sum(P[k] for k in ("m1", "m2", "m3", "M1", "M2", "M3"))
    assert abs(sum(Y.mass for Y in model.inertias) - total) < 1e-13
    assert urdf.msu_model(0.2, 0.15)["total_mass"] == pytest.approx(total, abs=1e-13)


# --------------------------------------------------------------------------- (b) energy (1.2)


@pytest.mark.parametrize("stance", [SIX, TRIPOD])
@pytest.mark.parametrize("knee", ["up", "down"])
def test_kinetic_energy_equals_pinocchio(stance, knee):
    """Pinocchio's computeKineticEnergy (swing joints at rest) plus the rotor energy
    1/2 sum n_j^2 J theta_j^2 equals (1.2) with the model's A, A_i, A_i^*, A_i^0 for
    random rates."""
    rng = np.random.default_rng(6)
    model, data = pin_model()
    rot = np.array([P["n1"], P["n2"], P["n3"]]) ** 2 * P["J"]
    worst = 0.0
    for rho, h in STANCES:
        q = urdf.msu_stance_configuration(rho, h, knee)
        out = urdf.msu_model(rho, h, knee, stance)
        for _ in range(5):
            v = np.zeros(model.nv)
            v[:6] = rng.standard_normal(6)
            T12 = 0.0
            qd = v[:6]
            T12 += 0.5 * qd @ out["A"] @ qd
            T_rot = 0.0
            for leg, g in zip(stance, out["legs"]):
                th = rng.standard_normal(3)
                v[leg_vidx(model, leg)] = th
                xd = g["J_f"] @ th
                yd = xd + L_of(g["r"]) @ qd
                T12 += 0.5 * xd @ g["A0"] @ xd + 0.5 * yd @ g["A"] @ yd + yd @ g["A_star"] @ qd
                T_rot += 0.5 * th @ (rot * th)
            T_pin = pin.computeKineticEnergy(model, data, q, v) + T_rot
            worst = max(worst, abs(T_pin - T12) / T_pin)
    print(f"stance N={len(stance)} knee={knee}: max relative energy error {worst:.3g}")
    assert worst < TOL


# --------------------------------------------------------------------------- (c) foot velocity


@pytest.mark.parametrize("knee", ["up", "down"])
def test_foot_velocity_identity(knee):
    """y_i' = J_f theta' + L_i q' against Pinocchio's frame velocity (LOCAL_WORLD_ALIGNED)
    and a central difference of the foot position along pinocchio.integrate; swing feet
    move with the body (y' = L q')."""
    rng = np.random.default_rng(60)
    model, data = pin_model()
    worst_v, worst_fd = 0.0, 0.0
    for rho, h in STANCES:
        q = urdf.msu_stance_configuration(rho, h, knee)
        out = urdf.msu_model(rho, h, knee, TRIPOD)
        v = np.zeros(model.nv)
        v[:6] = rng.standard_normal(6)
        ths = {}
        for leg in TRIPOD:
            ths[leg] = rng.standard_normal(3)
            v[leg_vidx(model, leg)] = ths[leg]
        pin.forwardKinematics(model, data, q, v)
        pin.updateFramePlacements(model, data)
        dt = 1e-6
        qp, qm = pin.integrate(model, q, v * dt), pin.integrate(model, q, -v * dt)
        for leg in SIX:
            fid = model.getFrameId(urdf.msu_leg_names(leg)["foot"])
            if leg in TRIPOD:
                g = out["legs"][TRIPOD.index(leg)]
                yd = g["J_f"] @ ths[leg] + L_of(g["r"]) @ v[:6]
            else:
                r = data.oMf[fid].translation
                yd = L_of(r) @ v[:6]
            vp = pin.getFrameVelocity(model, data, fid, pin.LOCAL_WORLD_ALIGNED).linear
            worst_v = max(worst_v, float(np.max(np.abs(vp - yd)) / np.max(np.abs(yd))))
            d2 = model.createData()
            pin.framesForwardKinematics(model, d2, qp)
            xp = d2.oMf[fid].translation.copy()
            pin.framesForwardKinematics(model, d2, qm)
            xm = d2.oMf[fid].translation.copy()
            fd = (xp - xm) / (2 * dt)
            worst_fd = max(worst_fd, float(np.max(np.abs(fd - yd)) / np.max(np.abs(yd))))
    print(f"knee={knee}: frame velocity rel err {worst_v:.3g}, central difference {worst_fd:.3g}")
    assert worst_v < 1e-13
    assert worst_fd < 1e-8


# --------------------------------------------------------------------------- armature, A[0,0]


def test_armature_carries_rotor_inertia():
    """crba with model.armature = n_j^2 J minus crba without is exactly diag(n_j^2 J) on the
    leg joints (zero elsewhere), and J_f^-T (that block) J_f^-1 reproduces A_i^0."""
    model, data = pin_model()
    q = urdf.msu_stance_configuration(0.2, 0.15, "up")
    M0 = pin.crba(model, data, q).copy()
    rot = np.array([P["n1"], P["n2"], P["n3"]]) ** 2 * P["J"]
    arm = np.zeros(model.nv)
    for leg in SIX:
        arm[leg_vidx(model, leg)] = rot
    model.armature = arm
    data = model.createData()
    M1 = pin.crba(model, data, q).copy()
    err = float(np.max(np.abs(M1 - M0 - np.diag(arm))))
    print(f"crba(armature) - crba - diag(n^2 J): max {err:.3g} (diag entries up to {rot.max():.3g})")
    assert err <= 4 * np.finfo(float).eps * np.max(np.abs(M1))
    out = urdf.msu_model(0.2, 0.15, "up", SIX)
    for leg, g in zip(SIX, out["legs"]):
        idx = leg_vidx(model, leg)
        Ji = np.linalg.inv(g["J_f"])
        A0 = Ji.T @ (M1 - M0)[np.ix_(idx, idx)] @ Ji
        assert rel(A0, g["A0"]) < TOL


@pytest.mark.parametrize("stance", [SIX, TRIPOD])
def test_translational_mass_with_feet_fixed(stance):
    """A[0,0] (translational mass with the feet fixed, §10: the paper's M ~ 10 kg) lies in
    3..30 kg, below the total 22 kg (feet fixed remove part of the leg mass)."""
    for rho, h in STANCES:
        for knee in ("up", "down"):
            A00 = urdf.msu_model(rho, h, knee, stance)["A"][0, 0]
            print(f"N={len(stance)} rho={rho} h={h} knee={knee}: A[0,0] = {A00:.4f} kg")
            assert 3.0 < A00 < 30.0
            assert np.all(np.linalg.eigvalsh(urdf.msu_model(rho, h, knee, stance)["A"]) > 0)


# --------------------------------------------------------------------------- API details


def test_per_leg_rotor_data_broadcast():
    """gear / rotor_inertia given per joint (3,) or per leg and joint (6, 3) agree."""
    names = [urdf.msu_leg_names(i) for i in SIX]
    args = (urdf.msu_hexapod_urdf(), urdf.msu_stance_configuration(0.2, 0.15),
            [x["foot"] for x in names], [0, 3, 4], [x["joints"] for x in names])
    n = np.array([P["n1"], P["n2"], P["n3"]])
    a = urdf.model_from_urdf(*args, n, P["J"])
    b = urdf.model_from_urdf(*args, np.tile(n, (6, 1)), np.full((6, 3), P["J"]))
    for ga, gb in zip(a["legs"], b["legs"]):
        assert np.array_equal(ga["A0"], gb["A0"])
    with pytest.raises(ValueError, match="broadcast"):
        urdf.model_from_urdf(*args, np.ones(4), P["J"])


def test_bad_input_raises():
    names = [urdf.msu_leg_names(i) for i in SIX]
    u, q = urdf.msu_hexapod_urdf(), urdf.msu_stance_configuration(0.2, 0.15)
    feet, joints = [x["foot"] for x in names], [x["joints"] for x in names]
    with pytest.raises(ValueError, match="not in the URDF"):
        urdf.model_from_urdf(u, q, feet, [0], [["nope", "a", "b"]] + joints[1:], 1.0, 1.0)
    with pytest.raises(ValueError, match="identity"):
        q2 = q.copy()
        q2[3:7] = [0.0, 0.0, np.sin(0.1), np.cos(0.1)]
        urdf.model_from_urdf(u, q2, feet, [0], joints, 1.0, 1.0)
    with pytest.raises(ValueError, match="workspace"):
        urdf.msu_stance_configuration(0.5, 0.2)


def test_missing_pinocchio_message(monkeypatch):
    monkeypatch.setitem(sys.modules, "pinocchio", None)
    with pytest.raises(ImportError, match=r"pip install walker-dynamics\[urdf\]"):
        urdf.msu_model(0.2, 0.15)


# --------------------------------------------------------------------------- C++ cross-check


@pytest.mark.parametrize("rho,h,knee,stance", CASES)
def test_urdf_matches_cpp_builder(rho, h, knee, stance):
    """The C++ section-5 builder (walker.hexapod.build_model) and the URDF path through
    Pinocchio's CRBA (an independent multibody implementation) give the same A, A_i, A_i^*,
    A_i^0 (and foot positions) to 1e-10."""
    from walker import hexapod

    ref = urdf.msu_model(rho, h, knee, stance)
    built = hexapod.build_model(hexapod.msu_hexapod(knee=knee), rho, h, [i - 1 for i in stance])
    assert rel(built["A"], ref["A"]) < TOL
    assert rel(built["model"].A, ref["A"]) < TOL
    legs = built["model"].legs
    assert len(legs) == len(ref["legs"])
    for cpp, r in zip(legs, ref["legs"]):
        assert rel(cpp.r, r["r"]) < TOL
        assert rel(cpp.A, r["A"]) < TOL
        assert rel(cpp.A_star, r["A_star"]) < TOL
        assert rel(cpp.A0, r["A0"]) < TOL
