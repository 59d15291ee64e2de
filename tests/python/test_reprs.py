"""Reprs show what an object holds (invariant over the result and model classes): a str that
starts with the class name, contains the object's key numbers (read back from the repr and
compared with the attributes to 6 significant digits, the precision the reprs print), shows
arrays by their shape, and has no object address."""
from __future__ import annotations

import inspect
import math
import re

import numpy as np
import pytest

from walker import biped, hexapod, linalg, locus, ode, poly

MODULES = [poly, ode, linalg, hexapod, biped, locus]
_NUM = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?|[-+]?inf|nan")


def has_number(text: str, x) -> bool:
    """Whether `text` prints the number x (a complex: both parts) to 6 significant digits."""
    if isinstance(x, (complex, np.complexfloating)):
        return has_number(text, float(np.real(x))) and has_number(text, float(np.imag(x)))
    x = float(x)
    if math.isnan(x):
        return "nan" in text
    tokens = [float(t) for t in _NUM.findall(text)]
    return any(t == x or abs(t - x) <= 5e-6 * abs(x) for t in tokens)


def check(obj, *numbers, shapes=(), name: str | None = None) -> str:
    r = repr(obj)
    name = name or type(obj).__name__
    assert isinstance(r, str)
    assert r.startswith(name + "("), r
    assert "0x" not in r and " object at " not in r, r
    for x in numbers:
        assert has_number(r, x), (x, r)
    for s in shapes:
        assert str(tuple(s)) in r, (s, r)
    return r


def test_number_reader_against_known_strings() -> None:
    """The helper itself (independent check on literal strings)."""
    assert has_number("X(a=5.73912, b=(-0.5+1.2j))", 5.739123)
    assert has_number("X(b=(-0.5+1.2j))", complex(-0.5, 1.2))
    assert not has_number("X(a=5.74)", 5.739123)
    assert has_number("X(a=1e-07)", 1e-7) and has_number("X(a=nan)", float("nan"))


# ---------------------------------------------------------------- every class has a repr

def test_every_public_class_defines_its_own_repr() -> None:
    missing = []
    for mod in MODULES:
        for name in mod.__all__:
            obj = getattr(mod, name)
            if inspect.isclass(obj) and not issubclass(obj, BaseException):
                own = any("__repr__" in vars(k) for k in obj.__mro__
                          if k.__module__.startswith("walker"))
                if not own:
                    missing.append(f"{mod.__name__}.{name}")
    assert not missing, missing


# ---------------------------------------------------------------- poly, linalg, ode

def test_poly_reprs() -> None:
    p = poly.Polynomial([1.0, -3.0, 2.0])
    check(p, 1.0, -3.0, 2.0)
    check(poly.routh_count([1.0, 3.0, 3.0, 1.0]), 3, 0)
    # s^3 + 2 s^2 + s + k is Hurwitz exactly for 0 < k < 2 (crossings at k = 0 and k = 2, w = 1)
    s = poly.stable_gain_intervals([1.0, 2.0, 1.0, 0.0], [1.0], 0.0, 10.0)
    check(s, 0.0, 2.0)
    check(s.intervals[0], 0.0, 2.0)
    c = [x for x in s.crossings if x.kind == 1][0]
    check(c, c.k, c.omega, 1)


def test_linalg_reprs() -> None:
    r = linalg.quadratic_eigen(np.eye(2), 0.1 * np.eye(2), np.diag([1.0, 4.0]), eigenvectors=True)
    text = check(r, len(r.values), r.mass_rcond, r.values[0], shapes=[(4,), (2, 4)])
    assert "method='companion'" in text
    s = linalg.QuadraticEigenSolver()
    s.set_mass_damping(np.eye(2), np.zeros((2, 2)))
    check(s, 2, s.mass_rcond)


def test_ode_reprs() -> None:
    times = np.linspace(0.0, 1.0, 5)
    tr = ode.solve_linear(np.array([[0.0, 1.0], [-1.0, 0.0]]), np.array([1.0, 0.0]), times)
    check(tr, tr.steps, tr.rhs_evals, times[0], times[1], shapes=[(5,), (2, 5)])
    # y' = -1 from y = 1: the event y = 0 at t = 1 stops the integration
    sol = ode.solve(lambda t, y: np.array([-1.0]), np.linspace(0.0, 2.0, 3), np.array([1.0]),
                    events=lambda t, y: y, n_events=1, on_event=lambda e: "stop")
    text = check(sol, sol.t_final, sol.stats.steps)
    assert "stopped_by_event=True" in text and "events=1" in text and "status=1" in text
    check(sol.events[0], sol.events[0].t)
    st = sol.stats
    check(st, st.steps, st.rhs_evals, st.last_order, st.last_step)


# ---------------------------------------------------------------- hexapod

@pytest.fixture(scope="module")
def msu():
    machine = hexapod.msu_hexapod()
    built = hexapod.build_model(machine, 0.162, 0.1507)
    return machine, built["model"]


def test_hexapod_model_and_leg_reprs(msu) -> None:
    machine, model = msu
    check(machine, machine.body_mass, machine.sensor_tau, machine.length_unit, len(machine.legs))
    pl = machine.legs[0]
    check(pl, pl.l0, pl.l1, pl.l2, pl.gamma0, pl.b0, *pl.suspension)
    check(model, model.num_legs, model.dimension, model.A[0, 0])
    leg = model.legs[0]
    check(leg, *leg.r, np.trace(leg.C), np.trace(leg.G))
    iso_leg = hexapod.IsotropicLeg(m=16.0 / 6.0, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
    check(iso_leg, iso_leg.m, iso_leg.m0, iso_leg.c, iso_leg.beta, iso_leg.beta0, iso_leg.gamma)
    est = hexapod.section4_estimates(iso_leg, 16.0, 160.0)
    check(est, est.fast_hz, est.slow_hz, est.xi_paper, est.zeta_rigid)
    feet = np.array([[0.3, 0.2, 0.0], [0.3, -0.2, 0.0], [-0.3, 0.2, 0.0], [-0.3, -0.2, 0.0]])
    A = np.diag([16.0, 16.0, 16.0, 1.0, 2.0, 3.0])
    iso = hexapod.IsotropicModel(A, feet, iso_leg)
    check(iso, iso.num_legs, iso.dimension, iso_leg.gamma)
    f = hexapod.Forcing.step(2, [0.0, 0.0, 5.0], t0=0.25)
    text = check(f, 2, 5.0, 0.25)
    assert "kind='step'" in text


def test_hexapod_result_reprs(msu) -> None:
    _, model = msu
    k = 40.0
    cr = hexapod.characteristic_roots(model, k)
    text = check(cr, len(cr.values), cr.stability_degree, cr.values[0], shapes=[(len(cr.values),)])
    assert f"stable={cr.stable}" in text
    assert f"{cr.stability_degree:.4g}" in text
    mp = cr.modes[0]
    check(mp, mp.root, mp.natural_frequency_hz, mp.damping_ratio)
    fr = hexapod.fast_reduced(model, k)
    check(fr, fr.roots[0], shapes=[fr.Lambda.shape])
    sr = hexapod.slow_reduced(model, k)
    check(sr, sr.min_eig_Ps, sr.det_Ps, sr.roots[0])
    sp = hexapod.split_roots(model, k)
    check(sp, sp.separation, len(sp.fast), len(sp.slow), np.max(sp.fast_match_error))
    mg = hexapod.fast_metelitsyn(model, k)
    check(mg, mg.rho, mg.rho_scalar, mg.mu)
    times = np.linspace(0.0, 0.01, 3)
    tr = hexapod.simulate(model, k, times, forces=hexapod.Forcing.step(0, [0.0, 0.0, 1.0]))
    check(tr, tr.stats.steps, times[1], shapes=[(3,), (3, 6), (3, 18)])
    sl = hexapod.simulate_slow(model, k, times, forces=hexapod.Forcing.step(0, [0.0, 0.0, 1.0]))
    check(sl, sl.stats.steps, shapes=[(3, 6)])


def test_stability_map_repr(msu) -> None:
    machine, _ = msu
    sm = hexapod.stability_map(machine, [0.15, 0.162], [0.1507], gains=[40.0, 80.0], threads=1)
    text = check(sm, 0.15, 0.162, 0.1507, 40.0, 80.0, sm.length_unit, sm.l2, shapes=[(2,), (1,)])
    assert f"workspace_points={int(np.sum(sm.workspace))}" in text
    assert f"failed_points={sm.failed_points}" in text


# ---------------------------------------------------------------- biped

def test_biped_balancer_reprs() -> None:
    M, G, V, T, y0 = 70.0, 9.81, 1.2, 1.2, 0.1
    body = biped.Body.symmetric(M, G, 10.0, 4.0)
    check(body, M, G, 10.0, 4.0)
    traj = biped.comfortable_line(0.0, 0.9, V)
    check(traj)
    track = biped.comfortable_gait_track(V, T, y0, steps=3)
    check(track, len(track), track.start, shapes=[(3, 3)])
    st = biped.BalancerState.from_euler(0.01, 0.02, 0.0)
    check(st, *st.q, shapes=[(4,), (3,)])
    t = np.linspace(0.0, 1.0, 6)
    m = biped.simulate_balancer(body, traj, track, biped.BalancerState(), t)
    check(m, m.psi[-1], m.theta[-1], m.phi[-1], m.steps, len(m.phases), shapes=[(6,)])
    ph = m.phases[0]
    check(ph, ph.t_begin, ph.t_end, ph.rear, ph.front)


def test_biped_reduced_model_reprs() -> None:
    gp = biped.GaitPhysical(P=686.7, V=1.2, T=1.2, y0=0.1, A=10.0, C=4.0)
    check(gp, gp.P, gp.V, gp.T, gp.y0, gp.A, gp.C)
    g = biped.dimensionless_parameters(gp)
    check(g, g.n0, g.n1, g.K0)
    rp = biped.ReducedParams(1.0, 1.0, 2.0, ly0=-0.01)
    check(rp, rp.n0, rp.n1, rp.K0, rp.ly0)
    to = biped.TaylorOptions()
    check(to, to.tolerance, to.rho_max, to.max_order)
    po = biped.PeriodicOptions(tolerance=1e-12)
    assert "method='newton'" in check(po, po.tolerance, po.max_iterations)
    gait = biped.find_periodic_gait(1.0, 1.0, 2.0)
    check(gait, gait.params.n0, gait.theta0, gait.ly0, gait.psi0, gait.delta_phi, gait.iterations)
    taus = np.linspace(0.0, 2.0, 9)
    tr = biped.sample(gait, taus)
    check(tr, tr.theta[-1], tr.psi[-1], tr.phi[-1], shapes=[(9,), (9, 3)])
    hr = biped.half_period_residual(gait.params, gait.theta0, gait.psi0)
    check(hr, *hr.e2, shapes=[(2,), (2, 2), (3,)])


# ---------------------------------------------------------------- locus

def test_locus_reprs(msu) -> None:
    _, model = msu
    fam = locus.gain_family(model)
    check(fam, fam.M0.shape[0])
    ps = np.linspace(0.0, 100.0, 5)
    L = locus.root_locus(fam, ps)
    check(L, 5, L.roots.shape[1], 0.0, 100.0, L.forced_steps, shapes=[L.roots.shape])
    # the crossings are plain dicts (their repr is the dict's): the numbers are there
    M = np.eye(1)
    q = locus.AffineQep(M, np.array([[1.0]]), np.array([[1.0]]), D1=np.array([[-1.0]]))
    cr = locus.imaginary_axis_crossings(q, 0.0, 3.0)   # z^2 + (1 - p) z + 1: crossing at p = 1
    assert len(cr) == 1 and has_number(repr(cr), cr[0]["p"]) and "0x" not in repr(cr)
    sb = locus.stance_boundaries(hexapod.msu_hexapod(), [0.162], [0.1507], 0.0, 200.0, threads=1)
    check(sb, 0.162, 0.1507, 0.0, 200.0)
