"""walker.hexapod's isotropic-leg model (hexapod.md §5) against named references: numpy.roots
of the quartics (3.6) and pairs (5.1) built in numpy from the leg parameters and the modal
masses of scipy.linalg.eigh(A, L); scipy.linalg.eig (QZ) on the full model's matrices; the
paper's printed section-4 values; the closed forms (3.8), (3.10); numpy.linalg.solve for the
frequency response; and bit-identical results from concurrent Python threads.
"""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import scipy.linalg

import walker
from walker import hexapod, poly
from conftest import L_of, match_roots, random_spd, rectangle_feet, scipy_qep

SECTION4 = dict(m=16.0 / 6.0, m0=1e3, c=5e4, beta=50.0, beta0=3e4, gamma=1.5e5)
MODERATE = dict(m=0.5, m0=5.0, c=1e5, beta=20.0, beta0=50.0, gamma=2e3)
# stiff legs relative to the servo (c >> gamma, the Tikhonov regime of (3.9)-(3.10)), lightly
# damped sensor so that the fast resonance is visible
STIFF = dict(m=0.5, m0=5.0, c=1e6, beta=2.0, beta0=100.0, gamma=2e3)


def foot_inertia(feet: np.ndarray) -> np.ndarray:
    return sum(L_of(r).T @ L_of(r) for r in feet)


def iso_cases(seed: int, count: int, leg: dict = MODERATE):
    rng = np.random.default_rng(seed)
    for i in range(count):
        N = (3, 6)[i % 2]
        feet = rectangle_feet(rng, N)
        A = random_spd(rng, 6, 2.0, 10.0)
        yield A, feet, hexapod.IsotropicModel(A, feet, hexapod.IsotropicLeg(**leg))


def numpy_quartic(p: dict, Mn: float, k: float, printed: bool = False) -> np.ndarray:
    """(3.6) coefficients, highest degree first (corrected a2 unless printed=True)."""
    m, m0, c, b, b0, g = (p[x] for x in ("m", "m0", "c", "beta", "beta0", "gamma"))
    a2 = g * (Mn + m) + c * (Mn + m0) + k * c * Mn + (0.0 if printed else b * b0)
    return np.array([Mn * (m + m0) + m * m0, b * (Mn + m0) + b0 * (Mn + m), a2,
                     c * b0 + g * b, c * g])


def numpy_isotropic_roots(p: dict, Mn: np.ndarray, N: int, k: float,
                          printed: bool = False) -> np.ndarray:
    """Union of numpy.roots of the six quartics and 3N - 6 copies of the pair (5.1)."""
    quart = [np.roots(numpy_quartic(p, mn, k, printed)) for mn in Mn]
    pair = np.roots([p["m"] + p["m0"], p["beta"] + p["beta0"], (1 + k) * p["c"] + p["gamma"]])
    return np.concatenate(quart + [pair] * (3 * N - 6))


# --------------------------------------------------------------------------- normal modes


def test_normal_modes_against_scipy_eigh_of_A_and_L() -> None:
    for A, feet, iso in iso_cases(10, 6):
        R, Mn = iso.normal_modes()
        L = foot_inertia(feet)
        assert np.allclose(iso.foot_inertia, L, rtol=0, atol=1e-14 * np.abs(L).max())
        assert np.array_equal(iso.Lsum, iso.foot_inertia)
        w, V = scipy.linalg.eigh(A, L)
        assert np.allclose(Mn, w, rtol=1e-12)
        assert np.allclose(R.T @ L @ R, np.eye(6), atol=1e-12)
        assert np.allclose(R.T @ A @ R, np.diag(Mn), atol=1e-12 * Mn.max())
        assert np.all(np.diff(Mn) >= 0)
        assert iso.num_legs == len(feet) and iso.dimension == 6 + 3 * len(feet)
        assert iso.num_roots == 6 * len(feet) + 12
        assert np.array_equal(iso.feet, feet)


# --------------------------------------------------------------------------- roots


@pytest.mark.parametrize("k", [0.0, 80.0, 160.0, 320.0, 1e3])
def test_full_roots_are_the_six_quartics_and_the_redistribution_pairs(k: float) -> None:
    for _, feet, iso in iso_cases(20 + int(k), 4):
        N = len(feet)
        _, Mn = iso.normal_modes()
        ref = numpy_isotropic_roots(MODERATE, Mn, N, k)
        z_iso = iso.roots(k)
        assert z_iso.shape == (6 * N + 12,)
        got = match_roots(ref, z_iso)
        assert np.all(np.abs(got - ref) <= 1e-10 * np.abs(ref))
        # the full (6 + 3N)-DOF model of the same machine: walker's QEP and scipy's QZ
        # 1e-10 relative on well-conditioned roots; the slow roots at large k are very badly
        # conditioned (kappa ~ 1e9 at k = 1e3), there the first-order bound eps * kappa
        # (kappa: walker's condition numbers of the full roots)
        model = iso.to_small_motion_model()
        cr = hexapod.characteristic_roots(model, k, condition_numbers=True)
        zc, kappa = np.asarray(cr.values), np.asarray(cr.condition)
        tol = np.abs(zc) * np.maximum(1e-10, np.finfo(float).eps * kappa)
        got = match_roots(zc, ref)
        assert np.all(np.abs(got - zc) <= tol), np.max(np.abs(got - zc) / tol)
        # scipy (QZ on the scaled pencil) on the same matrices, same bound
        got = match_roots(zc, scipy_qep(*model.matrices(k)))
        assert np.all(np.abs(got - zc) <= 10 * tol), np.max(np.abs(got - zc) / tol)
        # the walker quartics are the (3.6) formula
        for q, mn in zip(iso.quartics(k), Mn):
            assert np.allclose(q.coeffs, numpy_quartic(MODERATE, mn, k), rtol=1e-14)


def test_the_printed_a2_without_beta_beta0_does_not_reproduce_the_full_roots() -> None:
    worst = []
    for _, feet, iso in iso_cases(30, 4, leg=SECTION4):
        k = 160.0
        _, Mn = iso.normal_modes()
        z_full = np.asarray(hexapod.characteristic_roots(iso.to_small_motion_model(), k).values)
        printed = numpy_isotropic_roots(SECTION4, Mn, len(feet), k, printed=True)
        err = np.abs(match_roots(z_full, printed) - z_full) / np.abs(z_full)
        corrected = numpy_isotropic_roots(SECTION4, Mn, len(feet), k)
        ok = np.abs(match_roots(z_full, corrected) - z_full) / np.abs(z_full)
        assert ok.max() <= 1e-10
        assert err.max() > 1e-2, err.max()  # the misprint moves roots by percents
        # walker's printed_quartics are exactly that formula
        for q, mn in zip(iso.printed_quartics(k), Mn):
            assert np.allclose(q.coeffs, numpy_quartic(SECTION4, mn, k, printed=True), rtol=1e-14)
        worst.append(err.max())
    print(f"printed a2: relative root error {min(worst):.3f} .. {max(worst):.3f}")


def test_isotropic_models_are_stable_for_all_gains_stable_gain_intervals_on_0_1e8() -> None:
    for legp in (MODERATE, SECTION4, STIFF):
        leg = hexapod.IsotropicLeg(**legp)
        for _, _, iso in iso_cases(40, 2, leg=legp):
            _, Mn = iso.normal_modes()
            for mn, (q0, q1) in zip(Mn, iso.quartics_affine()):
                p0, p1 = hexapod.isotropic_quartic_affine(leg, mn)
                assert np.array_equal(p0.coeffs, q0.coeffs) and np.array_equal(p1.coeffs, q1.coeffs)
                s = poly.stable_gain_intervals(p0, p1, 0.0, 1e8)
                assert len(s.intervals) == 1, s
                g = s.intervals[0]
                assert g.lower == 0.0 and g.upper == 1e8 and g.lower_closed and g.upper_closed
            for k in (0.0, 1.0, 1e2, 1e4, 1e6):
                assert iso.is_stable(k) and all(iso.mode_hurwitz(k))
                assert iso.stability_degree(k) == pytest.approx(-iso.roots(k).real.max(), rel=0)
                assert iso.stability_degree(k) > 0


def test_stability_degree_approaches_3_7_like_1_over_k() -> None:
    for _, _, iso in iso_cases(50, 2):
        errs = []
        for k in (1e3, 1e4, 1e5):
            exact = iso.stability_degree(k)
            errs.append(abs(iso.stability_degree_asymptote(k) - exact) / exact)
        r1, r2 = errs[1] / errs[0], errs[2] / errs[1]
        assert 0.07 <= r1 <= 0.13 and 0.07 <= r2 <= 0.13, errs
        # (3.7) itself: (c beta0 + gamma beta) / (2 k c max Mn)
        _, Mn = iso.normal_modes()
        p = MODERATE
        assert iso.stability_degree_asymptote(1e4) == pytest.approx(
            (p["c"] * p["beta0"] + p["gamma"] * p["beta"]) / (2e4 * p["c"] * Mn.max()), rel=1e-14)


def test_section4_the_papers_printed_14_hz_and_1_2_hz_at_k_160() -> None:
    # A = M_n L makes every modal mass M_n = 10 kg (the paper's M ~ 10 kg)
    rng = np.random.default_rng(60)
    feet = rectangle_feet(rng, 6)
    A = 10.0 * foot_inertia(feet)
    leg = hexapod.IsotropicLeg(**SECTION4)
    iso = hexapod.IsotropicModel(A, feet, leg)
    _, Mn = iso.normal_modes()
    assert np.allclose(Mn, 10.0, rtol=1e-12)
    k = 160.0
    pair = poly.roots(iso.redistribution_quadratic(k))
    fast_hz = abs(pair[0]) / (2 * np.pi)
    assert round(fast_hz) == 14, fast_hz
    quartic = poly.roots(iso.quartics(k)[0])
    slow_hz = np.abs(quartic).min() / (2 * np.pi)
    assert round(slow_hz, 1) == 1.2, slow_hz
    # the same from the full model's modes, and from the closed-form estimates of §5.5
    model = iso.to_small_motion_model()
    modes = hexapod.characteristic_roots(model, k).modes
    assert modes[0].natural_frequency_hz == pytest.approx(slow_hz, rel=1e-9)
    assert any(abs(m.natural_frequency_hz - fast_hz) <= 1e-9 * fast_hz for m in modes)
    est = iso.section4_estimates(k, 10.0)
    assert round(est.fast_hz) == 14 and round(est.slow_hz, 1) == 1.2
    # the printed gamma = 1.5e8 does not give 1.2 Hz
    bad = hexapod.IsotropicModel(A, feet, hexapod.IsotropicLeg(**dict(SECTION4, gamma=1.5e8)))
    slow_bad = np.abs(poly.roots(bad.quartics(k)[0])).min() / (2 * np.pi)
    assert round(slow_bad, 1) != 1.2, slow_bad


# --------------------------------------------------------------------------- responses (§5.6)


def test_mode_response_full_reproduces_3_8_without_cross_coupling() -> None:
    omega = np.logspace(-2, np.log10(500.0), 120)
    for _, _, iso in iso_cases(70, 4, leg=STIFF):
        for k in (0.0, 10.0, 160.0):
            X = hexapod.mode_response(iso, k, omega)
            F = hexapod.mode_response_full(iso, k, omega)
            assert X.shape == F.shape == (len(omega), 6)
            assert np.all(np.abs(F - X) <= 1e-10 * np.abs(X))
            T = hexapod.modal_transfer_full(iso, k, omega)
            assert T.shape == (len(omega), 6, 6)
            assert np.array_equal(np.diagonal(T, axis1=1, axis2=2), F)
            off = T.copy()
            off[:, np.arange(6), np.arange(6)] = 0
            # |xi_m| <= 1e-10 |xi_n| for forcing of mode n (column n)
            assert np.all(np.abs(off) <= 1e-10 * np.abs(F)[:, None, :])


def test_mode_response_against_the_closed_form_of_3_8() -> None:
    # xi_n / Phi_n = -(m z^2 + beta z + c) / S_n(z) at z = i omega (Cramer on (3.4))
    omega = np.logspace(-1, 3, 50)
    for _, _, iso in iso_cases(75, 2, leg=STIFF):
        _, Mn = iso.normal_modes()
        k = 20.0
        X = hexapod.mode_response(iso, k, omega)
        z = 1j * omega
        p = STIFF
        for n, mn in enumerate(Mn):
            ref = -(p["m"] * z**2 + p["beta"] * z + p["c"]) / np.polyval(numpy_quartic(p, mn, k), z)
            assert np.allclose(X[:, n], ref, rtol=1e-12, atol=0)


def test_rigid_leg_3_10_close_below_the_slow_frequency_and_wrong_near_the_fast_one() -> None:
    omega = np.logspace(-2, 4, 800)
    for _, _, iso in iso_cases(80, 4, leg=STIFF):
        k = 10.0
        X = np.abs(hexapod.mode_response(iso, k, omega))
        W = hexapod.rigid_leg_amplitude(iso, k, omega)
        _, Mn = iso.normal_modes()
        p = STIFF
        # (3.10) itself
        ref = 1.0 / np.sqrt((p["gamma"] - omega[:, None] ** 2 * (Mn * (1 + k) + p["m0"])) ** 2
                            + p["beta0"] ** 2 * omega[:, None] ** 2)
        assert np.allclose(W, ref, rtol=1e-13)
        rel = np.abs(W - X) / X
        for n, q in enumerate(iso.quartics(k)):
            r = np.abs(poly.roots(q))
            slow, fast = r.min(), r.max()
            assert rel[omega < slow, n].max() <= 0.05
            near_fast = (omega > 0.5 * fast) & (omega < 2.0 * fast)
            assert rel[near_fast, n].max() > 0.5


def test_frequency_response_residual_identity_against_numpy_solve() -> None:
    from conftest import make_model, random_model_data

    rng = np.random.default_rng(90)
    omega = np.array([0.0, 0.3, 2.0, 15.0, 120.0, 900.0])
    for N in (3, 6):
        model = make_model(random_model_data(rng, N))
        k = 30.0
        H = np.moveaxis(hexapod.frequency_response(model, k, omega).response, -1, 0)  # (freq, out, in)
        n = model.dimension
        assert H.shape == (len(omega), n, 3 * N)
        M, D, K = model.matrices(k, form="paper")
        rhs = np.vstack([np.zeros((6, 3 * N)), np.eye(3 * N)])
        for j, w in enumerate(omega):
            Z = -w * w * M + 1j * w * D + K
            res = np.linalg.norm(Z @ H[j] - rhs) / (np.linalg.norm(Z) * np.linalg.norm(H[j]))
            assert res <= 1e-14, (w, res)
            ref = np.linalg.solve(Z, rhs)
            assert np.allclose(H[j], ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
        # omega = 0: the K^-1 columns of the leg inputs
        assert np.allclose(H[0].real, np.linalg.inv(K)[:, 6:], rtol=1e-9,
                           atol=1e-12 * np.abs(H[0]).max())
        assert np.all(H[0].imag == 0)


def test_concurrent_python_threads_give_bit_identical_results() -> None:
    from conftest import make_model, random_model_data

    rng = np.random.default_rng(95)
    model = make_model(random_model_data(rng, 6))
    A = random_spd(rng, 6, 2.0, 10.0)
    iso = hexapod.IsotropicModel(A, rectangle_feet(rng, 6), hexapod.IsotropicLeg(**STIFF))
    omega = np.logspace(-1, 3, 60)
    ks = [0.0, 3.0, 30.0, 300.0]

    def job(i: int):
        k = ks[i % len(ks)]
        cr = hexapod.characteristic_roots(model, k, eigenvectors=True)
        H = hexapod.frequency_response(model, k, omega).response
        F = hexapod.mode_response_full(iso, k, omega)
        return (np.array(cr.values), np.array(cr.right), H, F, iso.roots(k))

    serial = [job(i) for i in range(32)]
    with ThreadPoolExecutor(max_workers=8) as ex:
        threaded = list(ex.map(job, range(32)))
    for a, b in zip(serial, threaded):
        for x, y in zip(a, b):
            assert np.array_equal(x, y)


# --------------------------------------------------------------------------- bad input


def test_isotropic_model_bad_input_names_the_argument() -> None:
    rng = np.random.default_rng(99)
    feet = rectangle_feet(rng, 6)
    A = random_spd(rng, 6, 2.0, 10.0)
    leg = hexapod.IsotropicLeg(**MODERATE)
    line = np.array([[0.1 * i, 0.2 * i, -0.2] for i in range(4)])
    with pytest.raises(walker.InvalidArgumentError, match="'feet'.*collinear"):
        hexapod.IsotropicModel(A, line, leg)
    with pytest.raises(walker.DimensionError, match="'feet'"):
        hexapod.IsotropicModel(A, feet[:, :2], leg)
    with pytest.raises(walker.InvalidArgumentError, match="'feet'"):
        hexapod.IsotropicModel(A, feet[:2], leg)
    with pytest.raises(walker.InvalidArgumentError, match="'A'"):
        hexapod.IsotropicModel(-A, feet, leg)
    with pytest.raises(walker.InvalidArgumentError, match="'c'"):
        hexapod.IsotropicLeg(**dict(MODERATE, c=-1.0))
    with pytest.raises(walker.InvalidArgumentError, match="'gamma'"):
        hexapod.IsotropicLeg(**dict(MODERATE, gamma=np.nan))
    iso = hexapod.IsotropicModel(A, feet, leg)
    for fn in (hexapod.mode_response, hexapod.rigid_leg_amplitude, hexapod.mode_response_full):
        with pytest.raises(walker.InvalidArgumentError, match="'omega'.*negative"):
            fn(iso, 1.0, np.array([1.0, -2.0]))
        with pytest.raises(walker.InvalidArgumentError, match="'omega'.*not finite"):
            fn(iso, 1.0, np.array([np.nan]))
        with pytest.raises(walker.DimensionError, match="'omega'"):
            fn(iso, 1.0, np.ones((2, 2)))
    model = iso.to_small_motion_model()
    with pytest.raises(walker.InvalidArgumentError, match="'omega'.*negative"):
        hexapod.frequency_response(model, 1.0, [-1.0])
    with pytest.raises(walker.InvalidArgumentError, match="'k'"):
        iso.roots(np.inf)
