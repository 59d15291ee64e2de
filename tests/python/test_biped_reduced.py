"""walker.biped, the reduced model of the comfortable gait (biped.md §8–§11, §14): the periodic
gait against an independent SciPy DOP853 integration and shooting of the equations (4.7)
written here from the theory page (biped.md §9.1), the paper's printed values, the closed forms
of the approximations (4.10)–(4.13) against their expanded polynomials, and the error contract."""
from __future__ import annotations

import math
import threading

import numpy as np
import pytest
import scipy.integrate
import scipy.optimize

import walker
from walker import biped

SQRT3 = math.sqrt(3.0)
RTOL, ATOL = 1e-12, 1e-14  # the SciPy reference integrations (DOP853)
LY0_CPP = -0.00664846573057  # the C++ value for n0 = n1 = 1, K0 = 2 (regression only)


# --------------------------------------------------------------------------- independent (4.7)


def dl_spec(tau: float, branch: int) -> tuple[float, float]:
    """(Δl_x, Δl_y) of (4.5) on the branch 0 (0 <= τ < 2) or 1 (2 <= τ < 4) of one period."""
    if branch == 0:
        return tau - 1.0, 1.0 / 3.0 + 0.5 * tau * tau - tau
    x = tau - 2.0
    return 3.0 - tau, 1.0 / 3.0 + 0.5 * x * x - x


def rhs_spec(tau: float, y: np.ndarray, n0: float, n1: float, K0: float, lx0: float,
             ly0: float, lz: float, branch: int) -> list[float]:
    """(θ', ψ', φ') of (4.7), general form with l_z, as printed in biped.md §9."""
    theta, psi = y[0], y[1]
    dx, dy = dl_spec(tau, branch)
    lx, ly = lx0 + dx, ly0 + dy
    st, ct, sp, cp = math.sin(theta), math.cos(theta), math.sin(psi), math.cos(psi)
    return [
        n0 * (ly * cp + lz * sp),
        n1 * lx + n0 * (ly * sp - lz * cp) * math.tan(theta),
        n1 * (K0 - 1) * lx * st + n0 * (lz * cp - ly * sp) * (st * st + K0 * ct * ct) / ct,
    ]


def scipy_reduced(n0: float, n1: float, K0: float, ly0: float, y0, taus: np.ndarray, *,
                  lx0: float = 0.0, lz: float = 0.0) -> np.ndarray:
    """(θ, ψ, φ) at taus (within [0, 4]) by solve_ivp DOP853, restarting at τ = 2 with the
    second branch of (4.5); rows follow taus."""
    taus = np.asarray(taus, dtype=float)
    out = np.empty((len(taus), 3))
    y = np.asarray(y0, dtype=float)
    for branch, (a, b) in enumerate(((0.0, 2.0), (2.0, 4.0))):
        sol = scipy.integrate.solve_ivp(
            rhs_spec, (a, b), y, method="DOP853", rtol=RTOL, atol=ATOL, dense_output=True,
            args=(n0, n1, K0, lx0, ly0, lz, branch))
        assert sol.success
        sel = (taus <= b) if branch == 0 else (taus > a)
        out[sel] = sol.sol(taus[sel]).T
        y = sol.y[:, -1]
        if taus.max() <= b:
            break
    return out


def scipy_half_period_residual(x: np.ndarray, n0: float, n1: float, theta0: float) -> np.ndarray:
    """F = (θ(2) − θ0, ψ(2) + ψ0) at x = (l_y⁰, ψ0) by DOP853 on the (θ, ψ) lines of (4.7)."""
    ly0, psi0 = x
    sol = scipy.integrate.solve_ivp(
        lambda t, y: rhs_spec(t, y, n0, n1, 2.0, 0.0, ly0, 0.0, 0)[:2], (0.0, 2.0),
        [theta0, psi0], method="DOP853", rtol=RTOL, atol=ATOL)
    th, ps = sol.y[:, -1]
    return np.array([th - theta0, ps + psi0])


def scipy_shooting(n0: float, n1: float, theta0: float) -> np.ndarray:
    """(l_y⁰, ψ0) of the natural periodic gait by scipy.optimize.root (hybr) on the
    DOP853 half-period residual, from the paper's start (−(2/315) n1², 0)."""
    res = scipy.optimize.root(scipy_half_period_residual, [-2.0 / 315.0 * n1 * n1, 0.0],
                              args=(n0, n1, theta0), method="hybr", tol=1e-12)
    assert np.max(np.abs(res.fun)) < 1e-12, res.message
    return res.x


@pytest.fixture(scope="module")
def gait() -> biped.PeriodicGait:
    return biped.find_periodic_gait(1.0, 1.0, 2.0)


# --------------------------------------------------------------------------- the periodic gait


def test_periodic_gait_n0_n1_1_K0_2_agrees_with_scipy_dop853_integration_of_4_7(gait) -> None:
    taus = np.linspace(0.0, 4.0, 81)
    tau, theta, psi, phi = gait.sample(taus)
    ref = scipy_reduced(1.0, 1.0, 2.0, gait.ly0, [gait.theta0, gait.psi0, gait.phi0], taus)
    np.testing.assert_array_equal(tau, taus)
    got = np.column_stack([theta, psi, phi])
    assert np.max(np.abs(got - ref)) < 1e-10  # measured ~4e-13 (φ), ~1e-13 (θ, ψ)
    # natural periodicity: θ(τ + 2) = θ(τ), ψ(τ + 2) = −ψ(τ), φ(4) = φ0 (both computations)
    for s in (got, ref):
        assert np.max(np.abs(s[40:, 0] - s[:41, 0])) < 1e-9
        assert np.max(np.abs(s[40:, 1] + s[:41, 1])) < 1e-9
        assert abs(s[-1, 2] - s[0, 2]) < 1e-9


def test_newton_residual_below_1e_12_and_the_scipy_residual_at_the_solution_is_tiny(gait) -> None:
    assert gait.method == "newton"
    assert gait.residual < 1e-12
    assert 1 <= gait.iterations <= 6
    r = biped.half_period_residual(gait.params, gait.theta0, gait.psi0)
    assert np.max(np.abs(r.F)) < 1e-12
    F = scipy_half_period_residual(np.array([gait.ly0, gait.psi0]), 1.0, 1.0, 0.0)
    assert np.max(np.abs(F)) < 1e-10


def test_ly0_and_psi0_agree_with_scipy_root_shooting_on_dop853(gait) -> None:
    ly0, psi0 = scipy_shooting(1.0, 1.0, 0.0)
    assert abs(gait.ly0 - ly0) < 1e-11  # measured ~1e-15
    assert abs(psi0) < 1e-11 and abs(gait.psi0) < 1e-14  # θ0 = 0 ⇒ ψ0 = 0 (§10)
    assert gait.ly0 == pytest.approx(LY0_CPP, abs=1e-13)  # regression against the C++ value
    # θ0 ≠ 0: ψ0 ≠ 0 and the same l_y⁰ (l_y⁰ does not depend on θ0, §10)
    g = biped.find_periodic_gait(1.0, 1.0, 2.0, 0.2)
    ly0_b, psi0_b = scipy_shooting(1.0, 1.0, 0.2)
    assert abs(g.psi0) > 1e-3
    assert abs(g.psi0 - psi0_b) < 1e-11
    assert abs(g.ly0 - ly0_b) < 1e-11
    assert abs(g.ly0 - gait.ly0) < 1e-13


def test_delta_phi_matches_the_printed_minus_0_136_while_the_formula_gives_minus_2_15(gait) -> None:
    assert abs(gait.delta_phi - (-0.136)) < 5e-4
    ref = scipy_reduced(1.0, 1.0, 2.0, gait.ly0, [0.0, gait.psi0, 0.0], np.array([0.0, 2.0]))
    assert abs(gait.delta_phi - (ref[1, 2] - ref[0, 2])) < 1e-10
    formula = biped.delta_phi_approx(1.0, 1.0, 2.0)
    assert formula == pytest.approx(-2.0 / 15.0, rel=1e-15)
    assert abs(formula - (-0.136)) > 2e-3  # the printed −0.136 is not the formula value (§13)
    assert biped.phi_approx(2.0, 1.0, 1.0, 2.0) == pytest.approx(formula, abs=1e-15)


def test_fixed_point_method_gives_the_newton_solution_theta0_0_1() -> None:
    g = biped.find_periodic_gait(1.0, 1.0, 2.0, 0.1)
    h = biped.find_periodic_gait(1.0, 1.0, 2.0, 0.1, biped.PeriodicOptions(max_iterations=200),
                                 method="fixed_point")
    assert h.method == "fixed_point"
    assert abs(h.ly0 - g.ly0) < 1e-12
    assert abs(h.psi0 - g.psi0) < 1e-12
    assert h.residual < 1e-12
    assert abs(h.delta_phi - g.delta_phi) < 1e-11


def test_monodromy_is_the_identity_at_the_natural_ly0_and_the_axis_matrix_matches_scipy(gait) -> None:
    M = biped.monodromy_matrix(gait.params)
    assert np.max(np.abs(M - np.eye(3))) < 1e-12
    np.testing.assert_allclose(biped.floquet_multipliers(M), np.ones(3), atol=1e-12)
    # Φ(2, 0) of e' = Ω × e against DOP853 on the linear system (Ω written from biped.md §9.3)
    def axis_rhs(t, y):
        dx, dy = dl_spec(t, 0)
        Om = np.array([1.0 * dx, 1.0 * (gait.ly0 + dy), 0.0])
        return np.cross(Om, y.reshape(3, 3).T).T.ravel()
    sol = scipy.integrate.solve_ivp(axis_rhs, (0.0, 2.0), np.eye(3).ravel(), method="DOP853",
                                    rtol=RTOL, atol=ATOL)
    Phi = biped.axis_fundamental_matrix(gait.params, 0.0, 2.0)
    assert np.max(np.abs(Phi - sol.y[:, -1].reshape(3, 3))) < 1e-10
    # off the natural l_y⁰ the multipliers stay on the unit circle but leave 1
    z = biped.floquet_multipliers(biped.monodromy_matrix(gait.params.replace(ly0=gait.ly0 + 0.05)))
    np.testing.assert_allclose(np.abs(z), 1.0, atol=1e-12)
    assert np.max(np.abs(z - 1.0)) > 1e-3


def test_integrate_reduced_random_parameters_with_lx0_and_lz_against_scipy() -> None:
    rng = np.random.default_rng(5)
    taus = np.linspace(0.0, 4.0, 17)
    for _ in range(3):
        n0, n1, K0 = rng.uniform(0.2, 1.5), rng.uniform(0.2, 1.5), rng.uniform(0.5, 3.0)
        lx0, ly0, lz = rng.uniform(-0.2, 0.2, 3)
        y0 = rng.uniform(-0.3, 0.3, 3)
        p = biped.ReducedParams(n0, n1, K0, lx0=lx0, ly0=ly0, lz=lz)
        s = biped.integrate_reduced(p, *y0, taus)
        ref = scipy_reduced(n0, n1, K0, ly0, y0, taus, lx0=lx0, lz=lz)
        assert np.max(np.abs(s.angles - ref)) < 1e-9
        # reduced_rhs is the same (4.7)
        for t, row in zip(taus[:8], s.angles[:8]):
            np.testing.assert_allclose(biped.reduced_rhs(t, row, p),
                                       rhs_spec(t, row, n0, n1, K0, lx0, ly0, lz, 0),
                                       rtol=1e-14, atol=1e-15)


# --------------------------------------------------------------------------- printed / closed forms


def test_first_approximation_max_psi1_is_0_5_and_max_theta1_is_1_over_9_sqrt3() -> None:
    t = np.linspace(0.0, 4.0, 4001)
    assert np.max(np.abs(biped.psi_first(t, 1.0))) == 0.5
    assert biped.psi_first(1.0, 1.0) == -0.5
    m = 1.0 / (9.0 * SQRT3)
    assert np.max(np.abs(biped.theta_first(t, 1.0))) <= m * (1 + 1e-15)
    assert biped.theta_first(1 - 1 / SQRT3, 1.0) == pytest.approx(m, rel=1e-14)
    assert biped.theta_first(1 + 1 / SQRT3, 1.0) == pytest.approx(-m, rel=1e-14)
    assert m == pytest.approx(SQRT3 / 27, rel=1e-15)
    assert round(m, 4) == 0.0642  # the paper prints 0.0641: truncated, not rounded (§14)
    # (4.10) symmetries for θ0 = ψ0 = 0
    s = np.linspace(0.0, 1.0, 11)
    np.testing.assert_allclose(biped.theta_first(1 + s, 0.7), -biped.theta_first(1 - s, 0.7),
                               atol=1e-16)
    np.testing.assert_allclose(biped.psi_first(1 + s, 0.7), biped.psi_first(1 - s, 0.7), atol=1e-16)


def test_approximations_equal_their_expanded_polynomials_of_section_11() -> None:
    rng = np.random.default_rng(11)
    xi = np.linspace(0.0, 2.0, 401)[:-1]  # one half period [0, 2)
    for _ in range(5):
        n0, n1, K0 = rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5), rng.uniform(0.5, 4.0)
        th0, ps0, ph0 = rng.uniform(-0.2, 0.2, 3)
        x = xi
        th1 = n0 * (x**3 - 3 * x**2 + 2 * x) / 6 + th0
        ps1 = n1 * (x**2 - 2 * x) / 2 + ps0
        th2 = n0 * n1**2 * (-x**7 / 112 + x**6 / 16 - 19 * x**5 / 120 + x**4 / 6 - x**3 / 18
                            - 2 * x / 315)
        ps2 = n0**2 * n1 * (x**8 / 192 - x**7 / 24 + 7 * x**6 / 54 - 7 * x**5 / 36
                            + 5 * x**4 / 36 - x**3 / 27)
        ph = n0 * n1 / 180 * ((-3 * K0 - 6) * x**5 + (15 * K0 + 30) * x**4
                              + (-20 * K0 - 50) * x**3 + 30 * x**2)
        tol = 1e-14  # measured worst ~3.4e-15 (ψ2)
        for shift in (0.0, 4.0, -8.0):  # period 4
            t1, t2 = x + shift, x + 2.0 + shift  # first and second half periods
            assert np.max(np.abs(biped.theta_first(t1, n0, th0) - th1)) < tol
            assert np.max(np.abs(biped.psi_first(t1, n1, ps0) - ps1)) < tol
            assert np.max(np.abs(biped.theta_second_correction(t1, n0, n1) - th2)) < tol
            assert np.max(np.abs(biped.psi_second_correction(t1, n0, n1) - ps2)) < tol
            assert np.max(np.abs(biped.theta_second(t1, n0, n1) - (th1 - th0 + th2))) < tol
            assert np.max(np.abs(biped.psi_second(t1, n0, n1) - (ps1 - ps0 + ps2))) < tol
            assert np.max(np.abs(biped.phi_approx(t1, n0, n1, K0, ph0) - (ph + ph0))) < tol
            # continuation (§11): θ(τ) → θ(ξ), ψ(τ) → −ψ(ξ), φ by (4.13)
            assert np.max(np.abs(biped.theta_first(t2, n0, th0) - th1)) < tol
            assert np.max(np.abs(biped.psi_first(t2, n1, ps0) + ps1)) < tol
            assert np.max(np.abs(biped.theta_second_correction(t2, n0, n1) - th2)) < tol
            assert np.max(np.abs(biped.psi_second_correction(t2, n0, n1) + ps2)) < tol
            dphi = biped.delta_phi_approx(n0, n1, K0)
            assert np.max(np.abs(biped.phi_approx(t2, n0, n1, K0, ph0) - (ph0 + dphi - ph))) < tol
        # Δφ = (2/45) n0 n1 (1 − 2K0) and φ' = n0 n1 τ(τ−2)[K0 − (K0+2)(τ−1)²]/12
        assert biped.delta_phi_approx(n0, n1, K0) == pytest.approx(
            2 / 45 * n0 * n1 * (1 - 2 * K0), rel=1e-14)
        dph = np.polyder(n0 * n1 / 180 * np.array([-3 * K0 - 6, 15 * K0 + 30, -20 * K0 - 50,
                                                   30.0, 0.0, 0.0]))
        spec = n0 * n1 * x * (x - 2) * (K0 - (K0 + 2) * (x - 1) ** 2) / 12
        assert np.max(np.abs(np.polyval(dph, x) - spec)) < tol
    # max|ψ2| = n0²n1/1728 at τ = 1, other extrema −n0²n1/2916 at 1 ± 1/√3 (corrected 1728)
    assert biped.psi_second_correction(1.0, 1.0, 1.0) == pytest.approx(1 / 1728, rel=1e-14)
    for t in (1 - 1 / SQRT3, 1 + 1 / SQRT3):
        assert biped.psi_second_correction(t, 1.0, 1.0) == pytest.approx(-1 / 2916, rel=1e-13)
    assert biped.ly0_first(1.0) == pytest.approx(-2 / 315, rel=1e-15)
    assert biped.ly0_first_resummed(1.0) == pytest.approx(-2 / 315 / (1 - 1 / 15), rel=1e-15)


def test_delta_l_4_5_vectorised_against_the_spec_and_the_parabola() -> None:
    t = np.linspace(-4.0, 8.0, 240).reshape(3, -1)  # any shape
    dx, dy = biped.delta_l(t)
    assert dx.shape == t.shape and dy.shape == t.shape
    for (i, j), s in np.ndenumerate(t):
        r = s % 4.0
        ex, ey = dl_spec(r, 0 if r < 2 else 1)
        assert dx[i, j] == pytest.approx(ex, abs=1e-14)
        assert dy[i, j] == pytest.approx(ey, abs=1e-14)
    np.testing.assert_allclose(dy, -1 / 6 + 0.5 * dx**2, atol=1e-15)  # the parabola (§8)
    assert biped.delta_l(1.0) == (0.0, pytest.approx(-1 / 6, rel=1e-15))
    assert isinstance(biped.delta_l(0.5)[0], float)
    assert biped.theta_first(np.float64(0.5), 1.0) == biped.theta_first(0.5, 1.0)
    ddx, ddy = biped.delta_l_derivative([0.5, 2.5])
    np.testing.assert_array_equal(ddx, [1.0, -1.0])
    np.testing.assert_allclose(ddy, [-0.5, -0.5], atol=1e-16)


def test_dimensionless_parameters_and_feasibility_against_the_formulas() -> None:
    g = biped.GaitPhysical(P=700.0, V=1.2, T=0.8, y0=0.1, A=20.0, C=5.0)
    q = biped.dimensionless_parameters(g)
    T0 = 0.2
    assert q.n0 == pytest.approx(700 * 1.2 * T0**3 / 20, rel=1e-14)
    assert q.n1 == pytest.approx(700 * 0.1 * T0**2 / 20, rel=1e-14)
    assert q.K0 == pytest.approx(4.0, rel=1e-15)
    p = q.reduced_params(ly0=-0.01)
    assert (p.n0, p.n1, p.K0, p.lx0, p.ly0, p.lz) == (q.n0, q.n1, q.K0, 0.0, -0.01, 0.0)
    assert biped.feasible_offset(1.2, 0.8) == pytest.approx(-0.24, rel=1e-15)
    assert biped.is_feasible(-0.24, 1.2, 0.8) and not biped.is_feasible(-0.2, 1.2, 0.8)


# --------------------------------------------------------------------------- errors, threads


def test_theta_reaching_pi_over_2_raises_numerical_error_a_runtime_error() -> None:
    p = biped.ReducedParams(1.0, 1.0, 2.0)
    with pytest.raises(walker.NumericalError, match="θ reached ±π/2 at τ = 0.75"):
        biped.reduced_rhs(0.75, [math.pi / 2, 0.0, 0.0], p)
    steep = biped.ReducedParams(20.0, 0.0, 2.0, ly0=1.0)  # the pitch runs through the pole
    with pytest.raises(RuntimeError, match="θ reached ±π/2"):
        biped.integrate_reduced(steep, 0.0, 0.0, 0.0, [0.0, 0.5, 1.0])
    assert issubclass(walker.NumericalError, RuntimeError)


@pytest.mark.parametrize("call, name", [
    (lambda: biped.find_periodic_gait(math.nan, 1.0, 2.0), "n0"),
    (lambda: biped.find_periodic_gait(1.0, 1.0, -2.0), "K0"),
    (lambda: biped.find_periodic_gait(1.0, 1.0, 0.0), "K0"),
    (lambda: biped.find_periodic_gait(1.0, 1.0, 2.0, 2.0), "theta0"),
    (lambda: biped.ReducedParams(1.0, 1.0, 2.0, ly0=math.nan), "ly0"),
    (lambda: biped.ReducedParams(1.0, 1.0, 2.0).replace(K0=-1.0), "K0"),
    (lambda: biped.dimensionless_parameters(
        biped.GaitPhysical(P=-700.0, V=1.2, T=0.8, y0=0.1, A=20.0, C=5.0)), "P"),
    (lambda: biped.dimensionless_parameters(
        biped.GaitPhysical(P=700.0, V=-1.2, T=0.8, y0=0.1, A=20.0, C=5.0)), "V"),
    (lambda: biped.feasible_offset(1.0, -0.8), "T"),
    (lambda: biped.delta_l([0.0, math.nan]), "tau"),
    (lambda: biped.theta_first(math.nan, 1.0), "tau"),
    (lambda: biped.phi_approx(1.0, 1.0, 1.0, -2.0), "K0"),
    (lambda: biped.ly0_first_resummed(4.0), "n1"),
    (lambda: biped.integrate_reduced(biped.ReducedParams(1, 1, 2), 0, 0, 0, [0.0, 1.0, 0.5]),
     "taus"),
    (lambda: biped.integrate_reduced(biped.ReducedParams(1, 1, 2), 0, 0, 0, [-1.0, 1.0]), "taus"),
    (lambda: biped.PeriodicOptions(method="secant"), "method"),
    (lambda: biped.PeriodicOptions(tolerance=0.0), "tolerance"),
    (lambda: biped.PeriodicOptions(ly0_guess=math.nan), "ly0_guess"),
    (lambda: biped.TaylorOptions(rho_max=-1.0), "rho_max"),
    (lambda: biped.find_periodic_gait(1.0, 1.0, 2.0, method="bisection"), "method"),
])
def test_bad_input_raises_invalid_argument_a_value_error_naming_the_argument(call, name) -> None:
    with pytest.raises(walker.InvalidArgumentError, match=f"'{name}'") as info:
        call()
    assert isinstance(info.value, ValueError)


def test_wrong_shapes_raise_dimension_errors_and_newton_failure_a_solver_error() -> None:
    p = biped.ReducedParams(1.0, 1.0, 2.0)
    with pytest.raises(walker.DimensionError, match="'e0'"):
        biped.propagate_axis(p, 0.0, 1.0, [1.0, 0.0])
    with pytest.raises(walker.DimensionError, match="'taus'"):
        biped.integrate_reduced(p, 0.0, 0.0, 0.0, np.zeros((2, 2)))
    with pytest.raises(walker.DimensionError, match="'monodromy'"):
        biped.floquet_multipliers(np.eye(2))
    with pytest.raises(walker.InvalidArgumentError, match="'tau'"):
        biped.delta_l("one")
    o = biped.PeriodicOptions(max_iterations=1, ly0_guess=0.5, psi0_guess=0.3)
    with pytest.raises(walker.SolverError, match="did not converge in 1 iterations.*residual"):
        biped.find_periodic_gait(1.0, 1.0, 2.0, 0.0, o)


def test_searches_from_several_python_threads_give_the_serial_results() -> None:
    cases = [(1.0, 1.0, 2.0, 0.0), (1.2, 0.8, 2.0, 0.1), (0.5, 1.3, 3.0, -0.2), (0.9, 0.9, 1.5, 0.3)]
    serial = [biped.find_periodic_gait(*c) for c in cases]
    out: list = [None] * len(cases)

    def work(i: int) -> None:
        out[i] = biped.find_periodic_gait(*cases[i])

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(cases))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    for a, b in zip(serial, out):
        assert (a.ly0, a.psi0, a.delta_phi, a.residual) == (b.ly0, b.psi0, b.delta_phi, b.residual)


