"""Numerical edge cases with stated behaviour, through the Python API.

Each test pins what the function concerned documents for an input on the edge of its domain:
roots exactly on the imaginary axis (closed forms), repeated roots (error bounds against the
exact roots), a singular or nearly singular M in the QEP (closed forms), a stance 1e-9 from a
singular set of the physical hexapod, impossible CVODE tolerances, and the reduced biped model
(4.7) driven to θ = ±π/2 (closed form θ(τ) of (4.7) with ψ ≡ 0).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import walker
from walker import biped, hexapod, linalg, locus, ode, poly

HALF_PI = math.pi / 2


# ----------------------------------------------------------------------------- imaginary axis


@pytest.mark.parametrize("omega", [0.5, 1.0, 3.0, 1e3])
def test_pair_exactly_at_plus_minus_i_omega_is_on_the_axis_by_the_exact_routh_count(omega) -> None:
    # (z^2 + w^2)(z + 1)(z + 2): roots ±iω exactly, -1, -2 (closed form)
    c = np.polymul([1.0, 0.0, omega * omega], [1.0, 3.0, 2.0])
    rc = poly.routh_count(c)
    assert (rc.left, rc.imaginary, rc.right) == (2, 2, 0)
    assert rc.degenerate
    assert poly.is_hurwitz(c) is False


def test_stability_degree_is_exactly_plus_zero_for_axis_roots_simple_double_and_at_zero() -> None:
    # simple pair ±i (computed real part 0, returned -0.0 before), double pair (z^2+1)^2
    # (computed real parts ±7e-9), double pair (z^2+4)^2 times z^2 (zero roots)
    for c in ([1.0, 3.0, 3.0, 3.0, 2.0],
              np.polymul([1.0, 0.0, 1.0], [1.0, 0.0, 1.0]),
              np.polymul(np.polymul([1.0, 0.0, 4.0], [1.0, 0.0, 4.0]), [1.0, 0.0, 0.0]),
              [1.0, 3.0, 2.0, 0.0]):
        sd = poly.stability_degree(c)
        assert sd == 0.0 and math.copysign(1.0, sd) == 1.0, (c, sd)


def test_axis_pair_with_a_right_half_plane_root_is_unstable_by_its_closed_form() -> None:
    c = np.polymul([1.0, 0.0, 1.0], [1.0, -0.5])  # ±i and +0.5
    rc = poly.routh_count(c)
    assert (rc.imaginary, rc.right) == (2, 1)
    assert abs(poly.stability_degree(c) + 0.5) <= 1e-15


def _isotropic(seed: int, N: int, **leg):
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.standard_normal((6, 6)))
    A = Q @ np.diag(rng.uniform(2.0, 10.0, 6)) @ Q.T
    feet = [np.array([x, y, -0.2]) for x, y in
            [(0.35, 0.3), (0.35, -0.3), (0.0, 0.32), (0.0, -0.31), (-0.36, 0.3), (-0.34, -0.29)][:N]]
    params = dict(m=0.5, m0=20.0, c=5e3, beta=20.0, beta0=200.0, gamma=1e3)
    params.update(leg)
    return hexapod.IsotropicModel(A, feet, hexapod.IsotropicLeg(**params))


def test_hexapod_at_a_computed_crossing_degree_is_zero_to_rounding_and_the_sides_are_decided() -> None:
    model = _isotropic(9301, 3).to_small_motion_model()
    assert hexapod.is_stable(model, 0.0)
    cr = locus.imaginary_axis_crossings(model, -3.0, 0.0)
    assert cr, "the isotropic model loses stability at a negative gain"
    c = cr[-1]
    kc, omega = c["p"], c["omega"]
    delta = hexapod.stability_degree(model, kc)
    assert abs(delta) <= 1e-9 * (1 + omega)
    assert hexapod.is_stable(model, kc) == (delta > 0)  # the stated rule: the sign, no tolerance
    h = 1e-6 * max(1.0, abs(kc))
    assert hexapod.is_stable(model, kc + h) and not hexapod.is_stable(model, kc - h)
    # independent: scipy's QZ on the same matrices has its rightmost root on the axis at ±iω
    import scipy.linalg
    M, D, K = (np.asarray(x) for x in model.matrices(kc))
    n = M.shape[0]
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-K, -D]])
    B = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), M]])
    z = scipy.linalg.eigvals(A, B)
    top = z[np.argmax(z.real)]
    assert abs(top.real) <= 1e-7 * (1 + omega) and abs(abs(top.imag) - omega) <= 1e-6 * (1 + omega)
    # stable_intervals excludes the crossing: the interval through 0 opens at k_c
    iv = locus.stable_intervals(model, -3.0, 0.0)
    lower, upper, lower_closed, upper_closed = iv[-1]
    assert abs(lower - kc) <= 1e-9 * max(1.0, abs(kc)) and lower_closed is False


def test_isotropic_model_at_the_exact_zero_root_crossing_k_minus_1_25_is_not_stable() -> None:
    # gamma / c = 1/4: at k = -1.25 the pair (5.1) (m+m0) z^2 + (β+β0) z + (1+k)c + γ has the
    # constant term exactly 0: a root exactly at z = 0
    iso = _isotropic(9302, 6, c=4e3, gamma=1e3)
    pair = iso.redistribution_quadratic(-1.25)
    assert pair.coeffs[-1] == 0.0
    assert poly.routh_count(pair).imaginary == 1
    assert iso.is_stable(-1.25) is False
    assert iso.stability_degree(-1.25) <= 0.0


# ----------------------------------------------------------------------------- repeated roots


def test_quadruple_root_error_bounds_are_finite_and_contain_the_true_error() -> None:
    # (z + 1)^4: before the fix the bounds were 27, 28, 12 and inf
    z, bound = poly.roots([1.0, 4.0, 6.0, 4.0, 1.0], return_error=True)
    assert np.all(np.isfinite(bound)) and np.all(bound <= 1e-2)
    assert np.all(np.abs(z + 1.0) <= bound)


@pytest.mark.parametrize("factors, exact", [
    ([[1.0, 0.0, 1.0]] * 2, [1j, 1j, -1j, -1j]),                       # (z^2 + 1)^2
    ([[1.0, 2.0, 5.0]] * 2, [-1 + 2j, -1 + 2j, -1 - 2j, -1 - 2j]),     # (z^2 + 2z + 5)^2
    ([[1.0, -1.0]] * 5, [1.0] * 5),                                    # (z - 1)^5
    ([[1.0, 2.0]] * 3 + [[1.0, -3.0]], [-2.0] * 3 + [3.0]),           # (z + 2)^3 (z - 3)
    ([[1.0, 1.0]] * 6 + [[1.0, -2.0]], [-1.0] * 6 + [2.0]),           # (z + 1)^6 (z - 2)
])
def test_repeated_root_error_bounds_contain_the_distance_to_the_exact_roots(factors, exact) -> None:
    c = np.array([1.0])
    for f in factors:
        c = np.polymul(c, f)
    z, bound = poly.roots(c, return_error=True)
    exact = np.asarray(exact, dtype=complex)
    dist = np.min(np.abs(z[:, None] - exact[None, :]), axis=1)
    # the stated contract: every bound finite and >= the distance to the nearest exact root
    assert np.all(np.isfinite(bound)), bound
    assert np.all(dist <= bound), (z, bound)


def test_qep_semisimple_repeated_eigenvalues_are_accurate_and_the_defective_ones_flagged() -> None:
    n = 3
    eye = np.eye(n)
    for method in ("companion", "qz"):
        r = linalg.quadratic_eigen(eye, 3 * eye, 2 * eye, method=method, eigenvectors=True)
        z = np.sort_complex(np.asarray(r.values))
        assert np.allclose(z, [-2] * n + [-1] * n, rtol=0, atol=1e-14)
        assert np.max(r.backward_error) <= 4 * np.finfo(float).eps
        # (z + 1)^2 on every coordinate: defective, ~sqrt(eps) accuracy, large condition
        d = linalg.quadratic_eigen(eye, 2 * eye, eye, method=method, condition_numbers=True)
        assert np.all(np.abs(np.asarray(d.values) + 1) <= 1e-7)
        assert np.max(d.backward_error) <= 1e-14
        assert np.all(np.asarray(d.condition) >= 1e5)


# ----------------------------------------------------------------------------- singular M


def _diag_qep(m2: float):
    return np.diag([1.0, m2]), np.diag([3.0, 1.0]), np.diag([2.0, 2.0])


@pytest.mark.parametrize("m2", [0.0, 1e-300, 1e-20])
def test_qep_singular_or_nearly_singular_M_reports_infinite_eigenvalues_last(m2) -> None:
    # z^2 + 3z + 2 (roots -1, -2) and m2 z^2 + z + 2 (root ~ -2 and ~ -1/m2 or infinite)
    M, D, K = _diag_qep(m2)
    r = linalg.quadratic_eigen(M, D, K, eigenvectors=True)
    assert r.method == "qz"
    z = np.asarray(r.values)
    assert len(z) == 4
    assert np.allclose(z[:3], [-1, -2, -2], rtol=0, atol=1e-11)
    assert z[3] == complex(np.inf, 0)


def test_qep_nearly_singular_M_with_a_representable_huge_root_returns_it_finite() -> None:
    M, D, K = _diag_qep(1e-12)
    big = (-1 - math.sqrt(1 - 8e-12)) / 2e-12
    for method in ("auto", "qz", "companion"):
        z = np.asarray(linalg.quadratic_eigen(M, D, K, method=method).values)
        assert abs(z[3].real - big) <= 1e-8 * abs(big), method


def test_qep_companion_refuses_an_exactly_singular_M() -> None:
    with pytest.raises(walker.NumericalError, match="'M'"):
        linalg.quadratic_eigen(*_diag_qep(0.0), method="companion")


@pytest.mark.parametrize("m2", [1e-300, 1e-20])
def test_qep_companion_refuses_a_numerically_singular_M(m2) -> None:
    # before the fix, m2 = 1e-300 returned the roots 0, 0, -3 for -1, -2, -2
    with pytest.raises(walker.NumericalError, match="numerically singular"):
        linalg.quadratic_eigen(*_diag_qep(m2), method="companion")


def test_massless_legs_A_i_zero_keep_the_companion_path_and_agree_with_qz() -> None:
    rng = np.random.default_rng(9303)
    legs = []
    for x, y in [(0.35, 0.3), (0.35, -0.3), (0.0, 0.32), (0.0, -0.31), (-0.36, 0.3), (-0.34, -0.29)]:
        spd = lambda lo, hi: (lambda Q: Q @ np.diag(rng.uniform(lo, hi, 3)) @ Q.T)(
            np.linalg.qr(rng.standard_normal((3, 3)))[0])
        legs.append(hexapod.Leg(r=np.array([x, y, -0.2]), A=np.zeros((3, 3)), A0=spd(1, 10),
                                A_star=np.zeros((3, 6)), B=spd(0.5, 5), B0=spd(1, 10),
                                C=spd(10, 100), G=spd(5, 50)))
    Q, _ = np.linalg.qr(rng.standard_normal((6, 6)))
    model = hexapod.SmallMotionModel(Q @ np.diag(rng.uniform(2, 20, 6)) @ Q.T, legs)
    for k in (0.0, 5.0, 80.0):
        M, D, K = (np.asarray(x) for x in model.matrices(k, form="symmetric"))
        a = linalg.quadratic_eigen(M, D, K)
        b = linalg.quadratic_eigen(M, D, K, method="qz")
        assert a.method == "companion"
        za, zb = np.sort_complex(np.asarray(a.values)), np.sort_complex(np.asarray(b.values))
        assert len(za) == 2 * (6 + 18) and np.all(np.isfinite(za))
        assert np.allclose(za, zb, rtol=1e-9, atol=1e-9)


# ----------------------------------------------------------------------------- stances


def test_stances_1e_9_from_each_singular_set_are_rejected_naming_leg_stance_and_distance() -> None:
    h = hexapod.msu_hexapod()
    leg = h.legs[1]
    l0, l1, l2 = leg.l0, leg.l1, leg.l2
    assert leg.l0_elevation == 0.0
    for reach, depth, name in [(1e-9, 0.2, "d_axis"), (l0 + l1 + l2 - 1e-9, 0.0, "d_out"),
                               (l0 + abs(l1 - l2) + 1e-9, 0.0, "d_in")]:
        with pytest.raises(walker.InvalidArgumentError) as e:
            hexapod.leg_stance(h, 1, reach, depth, knee="down" if name == "d_in" else "up")
        msg = str(e.value)
        assert "leg 1" in msg and "stance (reach = " in msg and "near-singular" in msg, msg
        assert f"{name} = " in msg and "below the tolerance" in msg, msg
    # build_model names the first leg that fails
    with pytest.raises(walker.InvalidArgumentError, match="leg 0.*near-singular.*d_axis"):
        hexapod.build_model(h, 1e-9, 0.2)


def test_stance_threshold_is_1e_6_times_l1_plus_l2() -> None:
    h = hexapod.msu_hexapod()
    leg = h.legs[1]
    l0, l1, l2 = leg.l0, leg.l1, leg.l2
    tol = 1e-6 * (l1 + l2)
    st = hexapod.leg_stance(h, 1, l0 + l1 + l2 - 1.01 * tol, 0.0)
    assert abs(st["d_out"] - 1.01 * tol) <= 1e-15
    with pytest.raises(walker.InvalidArgumentError, match="near-singular"):
        hexapod.leg_stance(h, 1, l0 + l1 + l2 - 0.99 * tol, 0.0)


def test_stance_exactly_on_a_singular_set_is_singular_not_unreachable() -> None:
    h = hexapod.msu_hexapod()
    with pytest.raises(walker.InvalidArgumentError) as e:
        hexapod.leg_stance(h, 1, 0.0, 0.2)
    assert "singular stance" in str(e.value) and "unreachable" not in str(e.value)


# ----------------------------------------------------------------------------- CVODE tolerances


A_OSC = np.array([[0.0, 1.0], [-1.0, 0.0]])  # y = (cos t, -sin t)


@pytest.mark.parametrize("rtol, atol, name", [(1e-300, 0.0, "atol"), (1e-8, 0.0, "atol"),
                                              (0.0, 1e-10, "rtol"), (-1e-8, 1e-10, "rtol"),
                                              (math.nan, 1e-10, "rtol")])
def test_impossible_tolerances_raise_invalid_argument_naming_the_option(rtol, atol, name) -> None:
    with pytest.raises(walker.InvalidArgumentError, match=f"'{name}'"):
        ode.solve_linear(A_OSC, [1.0, 0.0], [0.0, 1.0], rtol=rtol, atol=atol)
    with pytest.raises(walker.InvalidArgumentError, match=f"'{name}'"):
        ode.solve(lambda t, y: A_OSC @ y, [0.0, 1.0], [1.0, 0.0], rtol=rtol, atol=atol)


@pytest.mark.parametrize("rtol", [1e-300, 1e-30, 1e-17])
def test_tolerances_beyond_double_precision_raise_solver_error_too_much_acc(rtol) -> None:
    with pytest.raises(walker.SolverError, match="CV_TOO_MUCH_ACC"):
        ode.solve_linear(A_OSC, [1.0, 0.0], [0.0, 0.5, 1.0], rtol=rtol, atol=1e-300)


def test_too_much_accuracy_message_names_rtol_and_atol() -> None:
    with pytest.raises(walker.SolverError, match=r"'rtol' = 1e-300, 'atol' = 1e-300; raise rtol or atol"):
        ode.solve_linear(A_OSC, [1.0, 0.0], [0.0, 0.5, 1.0], rtol=1e-300, atol=1e-300)


@pytest.mark.parametrize("rtol", [1e-300, 1e-20, np.finfo(float).eps / 2])
def test_rtol_below_machine_epsilon_with_usable_atol_is_the_absolute_test(rtol) -> None:
    t = np.linspace(0.0, 10.0, 11)
    s = ode.solve_linear(A_OSC, [1.0, 0.0], t, rtol=rtol, atol=1e-11)
    assert np.max(np.abs(np.asarray(s.y)[0] - np.cos(t))) <= 1e-8
    assert s.steps < 100000


# ----------------------------------------------------------------------------- biped θ = ±π/2


TAU1 = 1 - 1 / math.sqrt(3)  # l_y(τ1) = 0 for l_y⁰ = 0: the turning point of θ


def _theta_closed(theta0: float, n0: float, tau: np.ndarray) -> np.ndarray:
    # n1 = 0, l_z = 0, ψ0 = 0: ψ ≡ 0, θ' = n0 l_y, l_y = 1/3 - τ + τ²/2 on [0, 2] (4.5), (4.7)
    return theta0 + n0 * (tau / 3 - tau ** 2 / 2 + tau ** 3 / 6)


def test_axis_within_1e_9_of_the_pole_is_integrated_to_the_closed_form() -> None:
    theta0 = HALF_PI - 1e-9 - _theta_closed(0.0, 1.0, np.array(TAU1))
    p = biped.ReducedParams(1.0, 0.0, 1.3)
    taus = np.array([0.1, 0.3, TAU1, 0.6, 2.0])
    tr = biped.integrate_reduced(p, float(theta0), 0.0, 0.25, taus)
    ang = np.asarray(tr.angles)
    assert np.all(np.isfinite(ang))
    assert np.max(np.abs(ang[:, 0] - _theta_closed(float(theta0), 1.0, taus))) <= 1e-12
    assert np.max(np.abs(ang[:, 1])) <= 1e-15
    assert ang[2, 0] < HALF_PI


def test_axis_through_the_pole_raises_numerical_error_with_tau_not_nan() -> None:
    theta0 = float(HALF_PI + 1e-3 - _theta_closed(0.0, 1.0, np.array(TAU1)))
    p = biped.ReducedParams(1.0, 0.0, 1.0)
    with pytest.raises(walker.NumericalError, match=r"θ reached ±π/2 near τ = "):
        biped.integrate_reduced(p, theta0, 0.0, 0.0, np.linspace(0.0, 2.0, 21))
    with pytest.raises(walker.InvalidArgumentError, match="'theta0'"):
        biped.integrate_reduced(p, HALF_PI, 0.0, 0.0, [1.0])


def test_axis_through_the_pole_message_names_theta_too() -> None:
    theta0 = float(HALF_PI + 1e-3 - _theta_closed(0.0, 1.0, np.array(TAU1)))
    p = biped.ReducedParams(1.0, 0.0, 1.0)
    with pytest.raises(walker.NumericalError, match=r"τ = .*\(θ = "):
        biped.integrate_reduced(p, theta0, 0.0, 0.0, np.linspace(0.0, 2.0, 21))


@pytest.mark.parametrize("args, method", [((5.0, 5.0, 1.0, 1.0), "newton"),
                                          ((3.0, 0.5, 1.0, 1.4), "fixed_point")])
def test_find_periodic_gait_meeting_the_pole_raises_numerical_error_with_tau(args, method) -> None:
    with pytest.raises(walker.NumericalError, match=r"θ reached ±π/2 near τ = "):
        biped.find_periodic_gait(*args, method=method)


@pytest.mark.parametrize("args, method", [((5.0, 5.0, 1.0, 1.0), "newton"),
                                          ((3.0, 0.5, 1.0, 1.4), "fixed_point")])
def test_find_periodic_gait_meeting_the_pole_message_names_theta(args, method) -> None:
    with pytest.raises(walker.NumericalError, match=r"\(θ = "):
        biped.find_periodic_gait(*args, method=method)


def test_find_periodic_gait_regular_at_theta0_1_4_with_newton() -> None:
    g = biped.find_periodic_gait(3.0, 0.5, 1.0, 1.4)
    assert math.isfinite(g.ly0) and math.isfinite(g.psi0) and math.isfinite(g.delta_phi)
    assert g.residual <= 1e-12
