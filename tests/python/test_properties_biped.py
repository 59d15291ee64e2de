"""Property-based tests of walker.biped (hypothesis; machinery in test_properties_common.py).

Oracles: closed forms (the dimensionless parameters n0 = P V T0^3 / A, n1 = P y0 T0^2 / A,
K0 = A / C with T0 = T/4; the uniform line r = start + v t; is_feasible(feasible_offset(V, T))),
invariants (axis_from_angles is a unit vector and angles_from_axis inverts it; the axis
propagator preserves |e| and equals the fundamental matrix applied to e0, which is a rotation;
the two-link IK reproduces the link lengths; a found periodic gait's half-period residual is
below its tolerance; Floquet multipliers = numpy.linalg.eigvals), the documented shapes (a
float for a float tau, tau's shape for an array tau).
"""
from __future__ import annotations

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import walker
from test_properties_common import (Call, Entry, calls, floats, garbage, layout, matrices, opt,
                                    property_test)
from walker import biped

M_, G_, V_, T_ = 70.0, 9.81, 1.2, 1.2
BODY = biped.Body.symmetric(M_, G_, 10.0, 5.0)
TRACK = biped.comfortable_gait_track(V_, T_, 0.1, steps=3)
TRAJ = biped.comfortable_line(0.0, 0.9, V_)
MOTION = biped.simulate_balancer(BODY, TRAJ, TRACK, biped.BalancerState(), np.linspace(0.0, 0.5, 5))
GAIT = biped.find_periodic_gait(1.0, 1.0, 2.0)

_n = floats(0.05, 5.0)
_K0 = floats(0.1, 10.0)
_tau_scalar = floats(-4.0, 8.0)
_tau = st.one_of(_tau_scalar, hnp.arrays(np.float64, hnp.array_shapes(min_dims=0, max_dims=2, max_side=4),
                                         elements=floats(-4.0, 8.0)).flatmap(layout))
_vec3 = hnp.arrays(np.float64, (3,), elements=floats(-2.0, 2.0))
_unit3 = _vec3.filter(lambda v: np.linalg.norm(v) > 0.1).map(lambda v: v / np.linalg.norm(v))
_params = st.builds(lambda n0, n1, K0, ly0: biped.ReducedParams(n0, n1, K0, ly0=ly0), _n, _n, _K0, floats(-0.1, 0.1))
_taylor = st.one_of(st.none(), st.builds(biped.TaylorOptions, tolerance=st.sampled_from([1e-17, 1e-12]),
                                          rho_max=st.sampled_from([1.0, 3.0]), max_order=st.sampled_from([20, 60])))
# known bugs (regression tests at the end): excluded from the generated garbage meanwhile
NO_SPECIAL = st.one_of(st.none(), st.text(max_size=3), st.just([1.0, 2.0]), st.just(1j))  # axis_from_angles(nan)
# taylor=<not a TaylorOptions>, method=<not a str> (find_periodic_gait): bare RuntimeError from
# the cast: those keywords are not corrupted (corruptible= the positional slots)
# propagate_axis / axis_fundamental_matrix / integrate_reduced over |tau| >> 1: unbounded work (a
# hang at 1e12, bug: test_regression_axis_propagation_long_interval_*): no long intervals drawn
def _long(g) -> bool:
    if isinstance(g, bool):
        return False
    if isinstance(g, (int, float)):
        x = float(g)
        return bool(np.isfinite(x) and abs(x) > 1e3)
    if isinstance(g, np.ndarray) and g.size and g.dtype.kind in "fiub":
        a = np.abs(g.astype(float))
        return bool(np.any(np.isfinite(a) & (a > 1e3)))
    return False


NO_LONG = garbage().filter(lambda g: not _long(g))
NO_HUGE = garbage().filter(lambda g: not (isinstance(g, float) and np.isfinite(g) and abs(g) > 1e150))
_knee = st.sampled_from(["forward", "human", "backward", "bird", "sideways"])


def check_tau_shape(out, call: Call) -> None:
    tau = call.args[0]
    if isinstance(tau, float):
        assert isinstance(out, float), type(out)
    else:
        assert np.shape(out) == np.shape(np.asarray(tau)), (np.shape(out), np.shape(tau))


def check_delta_l(out, call: Call) -> None:
    a, b = out
    assert np.shape(a) == np.shape(b) == np.shape(np.asarray(call.args[0]))


def check_axis(out, call: Call) -> None:
    theta, psi = call.args
    assert out.shape == (3,) and abs(np.linalg.norm(out) - 1.0) <= 1e-14
    if abs(theta) < np.pi / 2 - 1e-6 and abs(psi) < np.pi - 1e-6:
        th, ps = biped.angles_from_axis(out)
        assert abs(th - theta) <= 1e-9 and abs(ps - psi) <= 1e-9, (th, ps, theta, psi)


def check_propagate(out, call: Call) -> None:
    params, tau0, tau1, e0 = call.args
    e0 = np.asarray(e0, dtype=float)
    assert abs(np.linalg.norm(out) - np.linalg.norm(e0)) <= 1e-9 * np.linalg.norm(e0)
    Phi = biped.axis_fundamental_matrix(params, tau0, tau1, **call.kwargs)
    np.testing.assert_allclose(Phi @ e0, out, rtol=0, atol=1e-9)


def check_fundamental(out, call: Call) -> None:
    assert out.shape == (3, 3)
    np.testing.assert_allclose(out.T @ out, np.eye(3), atol=1e-9)  # e' = w x e: a rotation
    assert abs(np.linalg.det(out) - 1.0) <= 1e-9


def check_gait(g, call: Call) -> None:
    opts = call.args[4] if len(call.args) > 4 and call.args[4] is not None else biped.PeriodicOptions()
    assert g.residual <= max(opts.tolerance, 1e-9) * 10, (g.residual, opts.tolerance)
    r = biped.half_period_residual(g.params, g.theta0, g.psi0)
    assert np.max(np.abs(r.F)) <= 1e-8, r.F


def check_floquet(out, call: Call) -> None:
    # sharp and condition-free: each multiplier is an exact eigenvalue of a nearby matrix
    # (sigma_min(A - z I) <= 1e-12 ||A||); then the multiset against numpy, to the accuracy a
    # defective (Jordan) eigenvalue allows (eps^(1/m) for an m-fold one: a 3x3 matrix has m <= 3)
    from conftest import match_roots
    A = np.asarray(call.args[0], dtype=float)
    scale = max(1.0, np.linalg.norm(A, 2))
    for z in np.atleast_1d(out):
        smin = np.linalg.svd(A - z * np.eye(A.shape[0]), compute_uv=False)[-1]
        assert smin <= 1e-12 * scale, (z, smin, scale)
    ref = np.linalg.eigvals(A)
    np.testing.assert_allclose(match_roots(ref, out), ref, rtol=0, atol=1e-4 * scale)


def check_dimensionless(gp, call: Call) -> None:
    g = call.args[0]
    T0 = g.T / 4.0
    np.testing.assert_allclose([gp.n0, gp.n1, gp.K0], [g.P * g.V * T0**3 / g.A, g.P * g.y0 * T0**2 / g.A, g.A / g.C], rtol=1e-14)


def check_uniform(tr, call: Call) -> None:
    start, vel = (np.asarray(x, dtype=float) for x in call.args)
    r, v, a = tr(0.7)
    np.testing.assert_allclose(r, start + 0.7 * vel, rtol=1e-14, atol=1e-14)
    np.testing.assert_array_equal(v, vel)
    np.testing.assert_array_equal(a, np.zeros(3))


def check_traj_eval(tr, call: Call) -> None:
    for t in (0.0, 0.3, 1.7):
        try:
            r, v, a = tr(t)
        except walker.NumericalError:
            assert call.corrupted, call  # (e.g. omega = 1e300: r0'' overflows, reported at evaluation)
            return
        assert np.shape(r) == np.shape(v) == np.shape(a) == (3,)
        assert np.all(np.isfinite(np.concatenate([r, v, a])))


def check_two_link(out, call: Call) -> None:
    hip, foot, l0, l1 = call.args[:4]
    d = np.linalg.norm(np.asarray(foot, dtype=float) - np.asarray(hip, dtype=float))
    if abs(l0 - l1) + 1e-9 < d < l0 + l1 - 1e-9:
        assert abs(np.linalg.norm(out["knee"] - out["hip"]) - l0) <= 1e-9
        assert abs(np.linalg.norm(out["foot"] - out["knee"]) - l1) <= 1e-9


def _is_feasible_roundtrip(V, T):
    d = biped.feasible_offset(V, T)
    assert biped.is_feasible(d, V, T), d
    return d


def _track_ops(footholds, legs, t_end, s, kw):
    tr = biped.FootprintTrack(footholds, legs, **kw)
    assert len(tr) == len(np.asarray(footholds, dtype=float))
    ph = tr.phases(t_end)
    for p in ph:
        assert p.t_begin <= p.t_end
    w = tr.load_weights(s)
    assert np.shape(w) == (3,)
    tr.footholds, tr.legs, tr.start, tr.switch_times, tr.double_support, tr.transfer, tr.timed
    return tr


@st.composite
def track_call(draw) -> Call:
    n = draw(st.integers(1, 4))
    x = np.cumsum(draw(hnp.arrays(np.float64, (n,), elements=floats(0.1, 0.6))))
    feet = np.stack([x, np.where(np.arange(n) % 2 == 0, 0.1, -0.1), np.zeros(n)], axis=1)
    legs = draw(st.one_of(st.none(), st.just([i % 2 for i in range(n)])))
    kw = {}
    if draw(st.booleans()):
        kw["switch_times"] = list(np.cumsum(draw(hnp.arrays(np.float64, (max(n - 1, 0),), elements=floats(0.1, 0.5)))))
    if draw(st.booleans()):
        kw["double_support"] = draw(floats(0.0, 0.1))
    if draw(st.booleans()):
        kw["transfer"] = draw(st.sampled_from([None, "linear", "smoothstep", "cosine", "wobbly"]))
    args = [draw(layout(feet)), legs, draw(floats(0.0, 3.0)), draw(floats(-0.5, 1.5)), kw]
    if draw(st.integers(0, 2)) == 0:
        i = draw(st.integers(0, 4))
        if i == 4:
            kw[draw(st.sampled_from(["switch_times", "double_support", "transfer", "switch_distance", "switch_direction", "start"]))] = draw(garbage())
        else:
            args[i] = draw(garbage())
        return Call(tuple(args), {}, f"arg{i}")
    return Call(tuple(args), {})


def _state_ops(kind, a, b, c):
    if kind == "q":
        s = biped.BalancerState(a, b)
    elif kind == "euler":
        s = biped.BalancerState.from_euler(a, b, c)
    else:
        s = biped.BalancerState.from_momentum(BODY, a, b)
    assert s.q.shape == (4,) and s.omega_body.shape == (3,)
    # plain data, validated where it is used: simulate_balancer rejects a non-unit quaternion
    biped.simulate_balancer(BODY, TRAJ, TRACK, s, [0.0, 0.01])
    assert abs(np.linalg.norm(s.q) - 1.0) <= 1e-12, s.q
    return s


@st.composite
def state_call(draw) -> Call:
    kind = draw(st.sampled_from(["q", "euler", "momentum"]))
    if kind == "q":
        q = draw(hnp.arrays(np.float64, (4,), elements=floats(-1.0, 1.0)))
        args = [kind, q, draw(_vec3), None]
    elif kind == "euler":
        args = [kind, draw(floats(-3.0, 3.0)), draw(floats(-1.5, 1.5)), draw(floats(-3.0, 3.0))]
    else:
        args = [kind, draw(_vec3), draw(_vec3), None]
    if draw(st.integers(0, 2)) == 0:
        i = draw(st.integers(1, 3))
        args[i] = draw(garbage())
        return Call(tuple(args), {}, f"arg{i}")
    return Call(tuple(args), {})


def _body_ops(mass, g, inertia, rho):
    b = biped.Body(mass, g, inertia, rho) if rho is not None else biped.Body(mass, g, inertia)
    assert b.weight == b.mass * b.g
    return b


_spd3 = hnp.arrays(np.float64, (3,), elements=floats(0.1, 20.0))
_body = st.one_of(st.just(BODY), st.builds(biped.Body.symmetric, floats(1.0, 100.0), floats(1.0, 10.0), floats(1.0, 20.0), floats(1.0, 20.0)))
_times = hnp.arrays(np.float64, st.integers(1, 4), elements=floats(0.0, 0.2)).map(lambda t: np.cumsum(t) + np.arange(len(t)) * 1e-3)

REGISTRY = {
    # the 3-D balancer
    "walker.biped.Body": Entry(_body_ops, calls(floats(0.1, 100.0), floats(0.0, 20.0), _spd3.flatmap(layout),
                                                st.one_of(st.none(), _vec3))),
    "walker.biped.uniform_line": Entry(biped.uniform_line, calls(_vec3.flatmap(layout), _vec3.flatmap(layout)), check_uniform),
    "walker.biped.comfortable_line": Entry(biped.comfortable_line, calls(floats(-1.0, 1.0), floats(0.5, 1.5), floats(0.1, 3.0)), check_traj_eval),
    "walker.biped.bobbing_line": Entry(biped.bobbing_line, calls(_vec3, _vec3, _vec3, floats(0.0, 20.0), phase=opt(floats(-3.0, 3.0))), check_traj_eval),
    "walker.biped.spline_trajectory": Entry(biped.spline_trajectory, st.integers(4, 6).flatmap(lambda n: calls(  # (2-3 points: bug, see below)
       
        hnp.arrays(np.float64, (n,), elements=floats(0.05, 0.5)).map(np.cumsum),
        hnp.arrays(np.float64, (n, 3), elements=floats(-1.0, 1.0)).flatmap(layout))), check_traj_eval),
    "walker.biped.FootprintTrack": Entry(_track_ops, track_call()),
    "walker.biped.comfortable_gait_track": Entry(biped.comfortable_gait_track, calls(
        floats(0.1, 3.0), floats(0.2, 3.0), floats(0.0, 0.3), x0=opt(floats(-1.0, 1.0)), steps=opt(st.integers(0, 10)),
        Delta0=opt(st.one_of(st.none(), floats(-0.5, 0.5))), start=opt(floats(0.0, 1.0)),
        double_support=opt(floats(0.0, 0.1)), transfer=opt(st.sampled_from([None, "linear", "cosine", "smoothstep", "x"])))),
    "walker.biped.BalancerState": Entry(_state_ops, state_call()),
    "walker.biped.simulate_balancer": Entry(biped.simulate_balancer, calls(
        _body, st.just(TRAJ), st.just(TRACK), st.just(biped.BalancerState()), _times,
        method=opt(st.sampled_from(["adams", "bdf", "rk4"])), rtol=opt(st.sampled_from([1e-8, 1e-10])),
        atol=opt(st.sampled_from([1e-10, 1e-12])), max_steps=opt(st.sampled_from([100000, 5])),
        min_rcond=opt(st.sampled_from([1e-12, 0.5]))), weight=0.3),
    "walker.biped.balancer_acceleration": Entry(biped.balancer_acceleration, calls(
        _body, _unit3.map(lambda v: np.concatenate([[1.0], 0.3 * v]) / np.linalg.norm(np.concatenate([[1.0], 0.3 * v]))),
        _vec3, st.just(TRAJ), floats(0.0, 1.0), _vec3.map(lambda v: v * [1, 1, 0]), min_rcond=opt(st.sampled_from([1e-12, 1e-10])))),
    "walker.biped.body_rate_from_euler_rates": Entry(biped.body_rate_from_euler_rates, calls(_vec3, _vec3)),
    "walker.biped.euler_rates_from_body_rate": Entry(biped.euler_rates_from_body_rate, calls(_vec3.map(lambda v: v * [1, 0.5, 1]), _vec3)),
    "walker.biped.LoadTransfer": Entry(lambda name, s: biped.LoadTransfer.table(np.linspace(0, 1, 5), np.array(
        [biped.LoadTransfer.shape(name)(x) for x in np.linspace(0, 1, 5)]))(s), calls(
        st.sampled_from(["linear", "smoothstep", "cosine"]), floats(0.0, 1.0), corruptible=(0,))),
    "walker.biped.standing_still_momentum": Entry(biped.standing_still_momentum, calls(
        _body, _vec3.map(lambda v: v + [0, 0, 1.0]), _vec3.map(lambda v: v * [1, 1, 0]), _vec3, floats(0.0, 2.0))),
    "walker.biped.gait_feasibility": Entry(biped.gait_feasibility, calls(
        st.just(MOTION), st.just(TRACK), friction=opt(floats(0.0, 2.0)), normal=opt(_unit3),
        require_push=opt(st.booleans()), leg_lengths=opt(st.one_of(st.none(), st.just([0.6, 0.55]))),
        knee=opt(_knee)), weight=0.3,
        nonfinite_ok=(r"result\['(friction_margin|push|reach_margin|normal_force)'\]",
                      r"result\['\w+'\]\['first_violation'\]",  # NaN: never (documented)
                      r"result\['(reach|push_condition)'\]\['worst_(margin|time)'\]"),  # skipped (leg_lengths=None, require_push=False)
        notes="margins are +-inf/NaN where a foot is not loaded (documented per key)"),
    "walker.biped.friction_margin": Entry(biped.friction_margin, calls(_vec3, _unit3, floats(0.0, 2.0)),
                                          nonfinite_ok=(r"result",)),
    "walker.biped.push_quantity": Entry(biped.push_quantity, calls(_vec3, _vec3, _vec3, _vec3)),
    "walker.biped.two_link_ik": Entry(biped.two_link_ik, calls(_vec3.map(lambda v: v + [0, 0, 1.0]), _vec3 * 0.3 if False else _vec3.map(lambda v: 0.3 * v),
                                                               floats(0.1, 1.0), floats(0.1, 1.0), knee=opt(_knee),
                                                               reference=opt(_unit3)), check_two_link),
    "walker.biped.three_link_ik": Entry(biped.three_link_ik, calls(_vec3.map(lambda v: v + [0, 0, 1.0]), _vec3.map(lambda v: 0.3 * v),
                                                                   floats(0.1, 1.0), floats(0.1, 1.0), floats(0.01, 0.2), _unit3,
                                                                   knee=opt(_knee), reference=opt(_unit3))),
    "walker.biped.leg_motion": Entry(biped.leg_motion, calls(st.just(MOTION), st.just(TRACK), st.integers(-1, 2),
                                                             st.one_of(st.just([0.6, 0.55]), st.just([0.5, 0.4, 0.1])),
                                                             knee=opt(_knee)), weight=0.3,
                                     nonfinite_ok=(r"result\['(hip|knee|ankle|foot)(_torque)?'\]",),
                                     notes="NaN rows where the leg is in swing (documented 'loaded' mask)"),
    "walker.biped.find_periodic_motion": Entry(biped.find_periodic_motion, calls(
        st.just(BODY), st.just(TRAJ), st.just(TRACK), st.just(0.0), st.just(T_),
        st.just(biped.BalancerState()), mirror=opt(st.booleans()), max_iterations=opt(st.sampled_from([1, 2])),
        corruptible=(3, 4, "mirror", "max_iterations")), weight=0.05),
    # the comfortable gait (§8)
    "walker.biped.delta_l": Entry(biped.delta_l, calls(_tau), check_delta_l),
    "walker.biped.delta_l_derivative": Entry(biped.delta_l_derivative, calls(_tau), check_delta_l),
    "walker.biped.feasible_offset": Entry(_is_feasible_roundtrip, calls(floats(0.01, 5.0), floats(0.05, 5.0))),
    "walker.biped.is_feasible": Entry(biped.is_feasible, calls(floats(-1.0, 1.0), floats(0.01, 5.0), floats(0.05, 5.0),
                                                               rel_tol=opt(floats(0.0, 1e-3)))),
    "walker.biped.GaitPhysical": Entry(lambda **kw: biped.dimensionless_parameters(biped.GaitPhysical(**kw)), calls(
        P=floats(10.0, 2000.0), V=floats(0.1, 3.0), T=floats(0.2, 3.0), y0=floats(0.0, 0.3), A=floats(1.0, 100.0), C=floats(0.5, 50.0))),
    "walker.biped.GaitParameters": Entry(lambda n0, n1, K0, kw: biped.GaitParameters(n0=n0, n1=n1, K0=K0).reduced_params(**kw),
                                         calls(_n, _n, _K0, st.fixed_dictionaries({}, optional={"lx0": floats(-1, 1), "ly0": floats(-1, 1), "lz": floats(-1, 1)}),
                                               corruptible=(0, 1, 2))),
    "walker.biped.dimensionless_parameters": Entry(biped.dimensionless_parameters, calls(st.builds(
        biped.GaitPhysical, P=floats(10.0, 2000.0), V=floats(0.1, 3.0), T=floats(0.2, 3.0), y0=floats(0.0, 0.3),
        A=floats(1.0, 100.0), C=floats(0.5, 50.0))), check_dimensionless),
    # the reduced equations (4.7)
    "walker.biped.ReducedParams": Entry(lambda n0, n1, K0, kw: biped.ReducedParams(n0, n1, K0, **kw).replace(n0=n0 * 2),
                                        calls(_n, _n, _K0, st.fixed_dictionaries({}, optional={"lx0": floats(-1, 1), "ly0": floats(-1, 1), "lz": floats(-1, 1)}),
                                               corruptible=(0, 1, 2))),
    "walker.biped.TaylorOptions": Entry(lambda **kw: biped.TaylorOptions(**kw), calls(
        tolerance=opt(floats(1e-20, 1e-3)), rho_max=opt(floats(0.1, 10.0)), max_order=opt(st.integers(1, 100)))),
    "walker.biped.momentum": Entry(biped.momentum, calls(_tau_scalar, _params)),
    "walker.biped.axis_omega": Entry(biped.axis_omega, calls(_tau_scalar, _params)),
    "walker.biped.axis_from_angles": Entry(biped.axis_from_angles, calls(floats(-1.6, 1.6), floats(-3.2, 3.2), bad=NO_SPECIAL), check_axis),
    "walker.biped.angles_from_axis": Entry(biped.angles_from_axis, calls(_unit3.flatmap(layout))),
    "walker.biped.reduced_rhs": Entry(biped.reduced_rhs, calls(_tau_scalar, _vec3.map(lambda v: v * [0.5, 1, 1]), _params)),
    "walker.biped.phi_rate": Entry(biped.phi_rate, calls(_tau_scalar, _unit3, _params)),
    "walker.biped.propagate_axis": Entry(biped.propagate_axis, calls(_params, floats(0.0, 1.0), floats(1.0, 4.0), _unit3,
                                                                     taylor=opt(_taylor), corruptible=(0, 1, 2, 3), bad=NO_LONG), check_propagate, weight=0.5),
    "walker.biped.axis_fundamental_matrix": Entry(biped.axis_fundamental_matrix, calls(_params, floats(0.0, 1.0), floats(1.0, 4.0),
                                                                                       taylor=opt(_taylor), corruptible=(0, 1, 2), bad=NO_LONG), check_fundamental, weight=0.5),
    "walker.biped.integrate_reduced": Entry(biped.integrate_reduced, calls(
        _params, floats(-0.5, 0.5), floats(-0.5, 0.5), floats(-1.0, 1.0),
        hnp.arrays(np.float64, st.integers(1, 5), elements=floats(0.0, 4.0)).map(np.sort), taylor=opt(_taylor), corruptible=(0, 1, 2, 3, 4), bad=NO_LONG), weight=0.5),
    # the natural periodic solution (§10)
    "walker.biped.half_period_residual": Entry(biped.half_period_residual, calls(_params, floats(-0.5, 0.5), floats(-0.5, 0.5),
                                                                                 taylor=opt(_taylor), corruptible=(0, 1, 2)), weight=0.5),
    "walker.biped.PeriodicOptions": Entry(lambda **kw: biped.PeriodicOptions(**kw), calls(
        method=opt(st.sampled_from(["newton", "fixed_point", "secant"])), tolerance=opt(floats(1e-15, 1e-3)),
        max_iterations=opt(st.integers(0, 100)), ly0_guess=opt(st.one_of(st.none(), floats(-1.0, 1.0))),
        psi0_guess=opt(st.one_of(st.none(), floats(-1.0, 1.0))), taylor=opt(_taylor),
        corruptible=("method", "tolerance", "max_iterations"))),  # (the Optional ones: known bug)
    "walker.biped.find_periodic_gait": Entry(biped.find_periodic_gait, calls(
        floats(0.2, 3.0), floats(0.2, 3.0), floats(0.5, 5.0), floats(-0.3, 0.3),
        st.one_of(st.none(), st.builds(biped.PeriodicOptions, method=st.sampled_from(["newton", "fixed_point"]))),
        method=opt(st.sampled_from([None, "newton", "fixed_point"])), corruptible=(0, 1, 2, 3)),
        check_gait, weight=0.4),
    "walker.biped.sample": Entry(biped.sample, calls(st.just(GAIT), _tau.map(lambda t: np.atleast_1d(np.asarray(t, dtype=float)).ravel()))),
    "walker.biped.monodromy_matrix": Entry(biped.monodromy_matrix, calls(_params, taylor=opt(_taylor), corruptible=(0,)), check_fundamental, weight=0.5),
    "walker.biped.floquet_multipliers": Entry(biped.floquet_multipliers, calls(matrices(3).flatmap(layout)), check_floquet),
    # the analytic approximations (§11)
    "walker.biped.theta_first": Entry(biped.theta_first, calls(_tau, _n, opt(floats(-0.5, 0.5)), bad=NO_HUGE), check_tau_shape),
    "walker.biped.psi_first": Entry(biped.psi_first, calls(_tau, _n, opt(floats(-0.5, 0.5)), bad=NO_HUGE), check_tau_shape),
    "walker.biped.ly0_first": Entry(biped.ly0_first, calls(_n, bad=NO_HUGE)),
    "walker.biped.ly0_first_resummed": Entry(biped.ly0_first_resummed, calls(_n, bad=NO_HUGE)),
    "walker.biped.theta_second_correction": Entry(biped.theta_second_correction, calls(_tau, _n, _n, bad=NO_HUGE), check_tau_shape),
    "walker.biped.psi_second_correction": Entry(biped.psi_second_correction, calls(_tau, _n, _n, bad=NO_HUGE), check_tau_shape),
    "walker.biped.theta_second": Entry(biped.theta_second, calls(_tau, _n, _n, bad=NO_HUGE), check_tau_shape),
    "walker.biped.psi_second": Entry(biped.psi_second, calls(_tau, _n, _n, bad=NO_HUGE), check_tau_shape),
    "walker.biped.phi_approx": Entry(biped.phi_approx, calls(_tau, _n, _n, _K0, opt(floats(-1.0, 1.0)), bad=NO_HUGE), check_tau_shape),
    "walker.biped.delta_phi_approx": Entry(biped.delta_phi_approx, calls(_n, _n, _K0, bad=NO_HUGE)),
}

RESULT_TYPES = {
    "walker.biped.SuspensionTrajectory": "walker.biped.uniform_line",
    "walker.biped.Phase": "walker.biped.FootprintTrack",
    "walker.biped.BalancerMotion": "walker.biped.simulate_balancer",
    "walker.biped.BalancerAcceleration": "walker.biped.balancer_acceleration",
    "walker.biped.ReducedTrajectory": "walker.biped.integrate_reduced",
    "walker.biped.HalfPeriodResidual": "walker.biped.half_period_residual",
    "walker.biped.PeriodicGait": "walker.biped.find_periodic_gait",
}

test_property = property_test(REGISTRY)
_ = walker


# --------------------------------------------------------------------------- regression tests
import pytest  # noqa: E402


@pytest.mark.parametrize("n", [2, 3])
def test_regression_spline_trajectory_few_points_interpolates(n):
    times = np.arange(n) * 0.1
    pts = np.array([[0.1 * i, 0.0, 1.0] for i in range(n)])
    try:
        tr = biped.spline_trajectory(times, pts)
    except walker.InvalidArgumentError:
        return  # rejecting at construction is fine too
    r, v, a = tr(0.05)
    np.testing.assert_allclose(r, [0.05, 0.0, 1.0], atol=1e-12)  # the points lie on a line


def test_regression_axis_from_angles_nan_raises():
    with pytest.raises(walker.InvalidArgumentError):
        biped.axis_from_angles(float("nan"), 0.0)


@pytest.mark.parametrize("call", [
    lambda: biped.monodromy_matrix(GAIT.params, taylor=1.0),
    lambda: biped.propagate_axis(GAIT.params, 0.0, 1.0, [0.0, 0.0, 1.0], taylor=1.0),
    lambda: biped.PeriodicOptions(ly0_guess=""),
    lambda: biped.find_periodic_gait(1.0, 1.0, 2.0, 0.0, 1.0),
    lambda: biped.find_periodic_gait(1.0, 1.0, 2.0, method=1.0)],
    ids=["monodromy-taylor", "propagate-taylor", "options-ly0_guess", "gait-options", "gait-method"])
def test_regression_optional_argument_wrong_type_names_argument(call):
    with pytest.raises((TypeError, walker.InvalidArgumentError), match="taylor|ly0_guess|options|method"):
        call()


def test_regression_closed_forms_overflow_raises():
    for call in (lambda: biped.ly0_first(1e200), lambda: biped.phi_approx(-4.0, 5.0, 1.7976931348623157e308, 0.1)):
        try:
            v = call()
        except (walker.InvalidArgumentError, walker.NumericalError):
            continue
        assert np.isfinite(v)


def test_regression_axis_propagation_long_interval_terminates():
    import subprocess
    import sys
    code = ("from walker import biped\n"
            "p = biped.ReducedParams(5.0, 2.97, 0.1)\n"
            "try:\n    biped.propagate_axis(p, 0.0, 1e12, [0.0, 0.0, 1.0])\n"
            "except (ValueError, RuntimeError):\n    pass\n")
    try:
        subprocess.run([sys.executable, "-c", code], timeout=3.0, check=True)
    except subprocess.TimeoutExpired:
        raise AssertionError("propagate_axis(..., 0, 1e12, ...) still running after 3 s")


# the hypothesis fuzz profile's findings: finite arguments whose result overflows,
# and a NaN time that came back as a NaN momentum
def test_regression_gait_physical_huge_speed_raises_not_inf():
    g = biped.GaitPhysical(P=700.0, V=1.7e308, T=0.8, y0=0.1, A=20.0, C=5.0)
    with pytest.raises(walker.NumericalError, match="overflow"):
        biped.dimensionless_parameters(g)


@pytest.mark.parametrize("kw, name", [(dict(t=float("nan")), "t"), (dict(r0=[np.nan, 0, 1]), "r0"),
                                      (dict(L0=[np.inf, 0, 0]), "L0")])
def test_regression_standing_still_momentum_nonfinite_argument_named(kw, name):
    args = dict(body=BODY, r0=[0.1, 0.0, 1.0], r_support=[0.0, 0.0, 0.0], L0=[0.0, 0.0, 0.0], t=1.0)
    args.update(kw)
    with pytest.raises(walker.InvalidArgumentError, match=f"argument '{name}'"):
        biped.standing_still_momentum(**args)
